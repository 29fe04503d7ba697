/* The matrix product layer against OpenCV's two-input InnerProduct on the
 * same random inputs: NanoTrack v2's shape, ranks 2 to 4 with several
 * slices, sizes that leave the sixteen- and four-column loops a remainder;
 * the layer is used only inside its scope and only for a product of two
 * inputs (a fully connected layer with weights stays OpenCV's); and in the
 * NanoTrack v2 head it takes over both products and keeps the network's
 * outputs. */
#include "matmul.h"
#include "network-layers.h"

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
 * as OpenCV 4.6's ONNX importer makes of a MatMul; its output, and whether
 * the layer was ours. */
cv::Mat
run_product (const cv::Mat &a, const cv::Mat &b, bool *ours)
{
  cv::dnn::Net net;
  cv::dnn::LayerParams p;
  p.name = "product";
  p.type = "InnerProduct";
  p.set ("bias_term", false);
  p.set ("axis", 1);
  int id = net.addLayer (p.name, p.type, p);
  net.setInputsNames ({ "a", "b" });
  net.connect (0, 0, id, 0);
  net.connect (0, 1, id, 1);
  net.setPreferableBackend (cv::dnn::DNN_BACKEND_OPENCV);
  net.setInput (a, "a");
  net.setInput (b, "b");
  cv::Mat out = net.forward ().clone ();
  *ours = mcvt_is_matmul_layer (net.getLayer (p.name));
  return out;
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
  const char *path = test_assets_path ("models/nanotrackv2/nanotrack_head_sim_ocv46.onnx");
  cv::Mat z ({ 1, 48, 8, 8 }, CV_32F), x ({ 1, 48, 16, 16 }, CV_32F);
  cv::RNG rng (11);
  rng.fill (z, cv::RNG::UNIFORM, -1.0, 3.0);
  rng.fill (x, cv::RNG::UNIFORM, -1.0, 3.0);

  cv::dnn::Net theirs = cv::dnn::readNetFromONNX (path), ours;
  std::vector<cv::String> names = theirs.getUnconnectedOutLayersNames ();
  std::vector<cv::Mat> expected, got;
  {
    McvtNetworkLayersScope scope;
    ours = cv::dnn::readNetFromONNX (path);
    ours.setInput (z, "input1");
    ours.setInput (x, "input2");
    ours.forward (got, names);
  }
  theirs.setInput (z, "input1");
  theirs.setInput (x, "input2");
  theirs.forward (expected, names);

  int products = 0;
  for (const std::string &name : ours.getLayerNames ())
    products += mcvt_is_matmul_layer (ours.getLayer (name));
  std::printf ("  head: %d matrix products of ours\n", products);
  CHECK (products == 2);
  CHECK (got.size () == expected.size () && !got.empty ());
  for (size_t i = 0; i < got.size () && i < expected.size (); i++) {
    CHECK (got[i].total () == expected[i].total ());
    if (got[i].total () == expected[i].total ())
      CHECK_NEAR (cv::norm (got[i], expected[i], cv::NORM_INF)
          / cv::norm (expected[i], cv::NORM_INF), 0.0, 1e-4);
  }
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
