/* The matrix product layer against OpenCV's two-input InnerProduct on the
 * same random inputs: NanoTrack v2's shape, ranks 2 to 4 with several
 * slices, sizes that leave the sixteen- and four-column loops a remainder;
 * the layer is used only inside its scope and only for a product of two
 * inputs (a fully connected layer with weights stays OpenCV's); and in the
 * NanoTrack v2 head it takes over both products and keeps the network's
 * outputs. */
#include "matmul.h"
#include "network-layers.h"
#include "test-network-layers.h"

extern "C" {
#include "test-common.h"
}

#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace {

/* A network whose one layer is OpenCV's "InnerProduct" of its two inputs,
 * as OpenCV 4.6's ONNX importer makes of a MatMul. */
cv::Mat
run_product (const cv::Mat &a, const cv::Mat &b, bool *ours)
{
  cv::dnn::LayerParams p;
  p.name = "product";
  p.type = "InnerProduct";
  p.set ("bias_term", false);
  p.set ("axis", 1);
  return test_run_layer (p, { a, b }, mcvt_is_matmul_layer, ours);
}

void
test_against_opencv (const std::vector<int> &lead, int m, int k, int n)
{
  std::vector<int> sa = lead, sb = lead;
  sa.insert (sa.end (), { m, k });
  sb.insert (sb.end (), { k, n });
  cv::Mat a ((int) sa.size (), sa.data (), CV_32F), b ((int) sb.size (), sb.data (), CV_32F);
  cv::RNG rng (m * 131 + k * 17 + n);
  rng.fill (a, cv::RNG::UNIFORM, -2.0, 2.0);
  rng.fill (b, cv::RNG::UNIFORM, -2.0, 2.0);

  bool ours_outside, ours_inside;
  cv::Mat expected = run_product (a, b, &ours_outside), got;
  {
    McvtNetworkLayersScope scope;
    got = run_product (a, b, &ours_inside);
  }
  std::printf ("  rank %zu, %d x %d by %d x %d\n", sa.size (), m, k, k, n);
  CHECK (!ours_outside && ours_inside);
  CHECK (got.dims == expected.dims && got.total () == expected.total ());
  if (got.total () == expected.total () && got.dims == expected.dims) {
    for (int i = 0; i < got.dims; i++)
      CHECK (got.size[i] == expected.size[i]);
    CHECK_NEAR (cv::norm (got, expected, cv::NORM_INF), 0.0, 1e-4);
  }
}

/* A fully connected layer (weights, bias) inside the scope is OpenCV's. */
void
test_fully_connected_stays_opencv (void)
{
  cv::dnn::LayerParams p;
  cv::Mat w (5, 8, CV_32F), bias (1, 5, CV_32F);
  cv::randu (w, -1, 1);
  cv::randu (bias, -1, 1);
  p.blobs = { w, bias };
  p.name = "fc";
  p.type = "InnerProduct";
  p.set ("num_output", 5);
  p.set ("bias_term", true);
  cv::dnn::Net net;
  {
    McvtNetworkLayersScope scope;
    net.addLayerToPrev (p.name, p.type, p);
    cv::Mat x (1, 8, CV_32F);
    cv::randu (x, -1, 1);
    net.setInput (x);
    cv::Mat y = net.forward ();
    CHECK (y.total () == 5);
  }
  CHECK (!mcvt_is_matmul_layer (net.getLayer (p.name)));
}

/* The head loaded inside a scope runs both of its products with ours and
 * gives OpenCV's outputs. */
void
test_head (void)
{
  cv::Mat z ({ 1, 48, 8, 8 }, CV_32F), x ({ 1, 48, 16, 16 }, CV_32F);
  cv::RNG rng (11);
  rng.fill (z, cv::RNG::UNIFORM, -1.0, 3.0);
  rng.fill (x, cv::RNG::UNIFORM, -1.0, 3.0);
  int products = test_network_against_opencv ("models/nanotrackv2/nanotrack_head_sim_ocv46.onnx",
      { "input1", "input2" }, { z, x }, { z, x }, mcvt_is_matmul_layer);
  std::printf ("  head: %d matrix products of ours\n", products);
  CHECK (products == 2);
}

} // namespace

int
main (void)
{
  test_against_opencv ({ 1 }, 64, 64, 256);  /* NanoTrack v2's correlation */
  test_against_opencv ({}, 7, 5, 37);         /* 16 + 16 + 4 + 1 columns */
  test_against_opencv ({ 3 }, 4, 9, 3);       /* fewer than four columns */
  test_against_opencv ({ 2, 3 }, 5, 6, 20);
  test_fully_connected_stays_opencv ();
  test_head ();
  return test_finish ();
}
