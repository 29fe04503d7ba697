/* The global average pooling layer against OpenCV's pooling on the same
 * random inputs (NanoTrack's map sizes, one that leaves the four-value loop
 * a remainder, two images); global max pooling and windowed average
 * pooling stay OpenCV's; and NanoTrack's backbone and head, loaded inside a
 * scope, take it for every squeeze-and-excitation block. */
#include "global-pool.h"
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

cv::Mat
run_pool (cv::dnn::LayerParams p, const cv::Mat &input, bool *ours)
{
  p.name = "pool";
  p.type = "Pooling";
  return test_run_layer (p, { input }, mcvt_is_global_average_pool_layer, ours);
}

void
compare (const char *what, const cv::dnn::LayerParams &p, int n, int c, int h, int w, bool taken)
{
  cv::Mat input ({ n, c, h, w }, CV_32F);
  cv::RNG rng (c * 31 + h * w);
  rng.fill (input, cv::RNG::UNIFORM, -4.0, 6.0);
  bool ours_outside, ours_inside;
  cv::Mat expected = run_pool (p, input, &ours_outside), got;
  {
    McvtNetworkLayersScope scope;
    got = run_pool (p, input, &ours_inside);
  }
  std::printf ("  %s, %d x %d x %d x %d: %s\n", what, n, c, h, w, ours_inside ? "ours" : "OpenCV's");
  CHECK (!ours_outside && ours_inside == taken);
  CHECK (got.total () == expected.total () && got.dims == expected.dims);
  if (got.total () == expected.total () && got.dims == expected.dims) {
    for (int i = 0; i < got.dims; i++)
      CHECK (got.size[i] == expected.size[i]);
    CHECK_NEAR (cv::norm (got, expected, cv::NORM_INF), 0.0, 1e-5);
  }
}

} // namespace

int
main (void)
{
  cv::dnn::LayerParams global_ave;
  global_ave.set ("pool", "AVE");
  global_ave.set ("global_pooling", true);
  compare ("global average", global_ave, 1, 240, 16, 16, true);
  compare ("global average", global_ave, 1, 72, 32, 32, true);
  compare ("global average", global_ave, 2, 5, 3, 7, true);  /* 21 values a plane */

  cv::dnn::LayerParams global_max = global_ave;
  global_max.set ("pool", "MAX");
  compare ("global max", global_max, 1, 8, 6, 6, false);

  cv::dnn::LayerParams windowed;
  int kernel[2] = { 2, 2 }, stride[2] = { 2, 2 };
  windowed.set ("pool", "AVE");
  windowed.set ("kernel_size", cv::dnn::DictValue::arrayInt (kernel, 2));
  windowed.set ("stride", cv::dnn::DictValue::arrayInt (stride, 2));
  compare ("2 x 2 average", windowed, 1, 8, 6, 6, false);

  cv::Mat crop ({ 1, 3, 255, 255 }, CV_32F), z ({ 1, 48, 8, 8 }, CV_32F), x ({ 1, 48, 16, 16 }, CV_32F);
  cv::randu (crop, 0, 255);
  cv::randu (z, -1, 3);
  cv::randu (x, -1, 3);
  int backbone = test_network_against_opencv ("models/nanotrackv2/nanotrack_backbone_sim.onnx",
      { "" }, { crop }, { crop }, mcvt_is_global_average_pool_layer);
  int head = test_network_against_opencv ("models/nanotrackv2/nanotrack_head_sim_ocv46.onnx",
      { "input1", "input2" }, { z, x }, { z, x }, mcvt_is_global_average_pool_layer);
  std::printf ("  global average poolings of ours: backbone %d, head %d\n", backbone, head);
  CHECK (backbone == 6);
  CHECK (head == 2);
  return test_finish ();
}
