/* The HardSwish layer against OpenCV's on the same inputs (both sides of
 * the -3 and 3 bends, zero, large values; lengths that leave the four-value
 * loop a remainder); the layer is used only inside its scope; and in the
 * NanoTrack backbone it takes over every HardSwish, fused into OpenCV's
 * convolutions or not, and keeps the network's output. */
#include "hardswish.h"
#include "network-layers.h"
#include "test-network-layers.h"

extern "C" {
#include "test-common.h"
}

#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>
#include <opencv2/dnn/all_layers.hpp>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace {

cv::Mat
run_hardswish (const cv::Mat &input, bool *ours)
{
  cv::dnn::LayerParams p;
  p.name = "hs";
  p.type = "HardSwish";
  return test_run_layer (p, { input }, mcvt_is_hardswish_layer, ours);
}

void
test_against_opencv (int channels, int height, int width)
{
  cv::Mat input ({ 1, channels, height, width }, CV_32F);
  cv::RNG rng (channels * 100 + width);
  rng.fill (input, cv::RNG::UNIFORM, -8.0, 8.0);
  float *v = input.ptr<float> ();
  const float special[] = { -3.f, 3.f, 0.f, -0.f, 1e6f, -1e6f, 2.999f, -2.999f };
  for (size_t i = 0; i < sizeof special / sizeof special[0] && i < input.total (); i++)
    v[i] = special[i];

  bool ours_outside, ours_inside;
  cv::Mat expected = run_hardswish (input, &ours_outside), got;
  {
    McvtNetworkLayersScope scope;
    got = run_hardswish (input, &ours_inside);
  }
  std::printf ("  %d x %d x %d\n", channels, height, width);
  CHECK (!ours_outside && ours_inside);
  CHECK (got.total () == expected.total ());
  if (got.total () == expected.total ())
    CHECK_NEAR (cv::norm (got, expected, cv::NORM_INF), 0.0, 1e-6);
}

void
test_backbone (void)
{
  cv::Mat crop ({ 1, 3, 255, 255 }, CV_32F);
  cv::RNG rng (5);
  rng.fill (crop, cv::RNG::UNIFORM, 0.0, 255.0);
  int hardswish = test_network_against_opencv ("models/nanotrackv2/nanotrack_backbone_sim.onnx",
      { "" }, { crop }, { crop }, mcvt_is_hardswish_layer);
  std::printf ("  backbone: %d HardSwish layers of ours\n", hardswish);
  CHECK (hardswish == 11);
}

/* A convolution that fused the layer splits a small plane into one stripe
 * per thread, and with more threads than stripes of values hands the last
 * ones a length of 0 or less: they write nothing (a negative length once
 * ran the loop over the heap). */
void
test_empty_slices (void)
{
  cv::dnn::LayerParams p;
  p.name = "hs";
  p.type = "HardSwish";
  cv::Ptr<cv::dnn::ActivationLayer> layer
      = mcvt_hardswish_create (p).dynamicCast<cv::dnn::ActivationLayer> ();
  CHECK (!layer.empty ());
  if (layer.empty ())
    return;
  std::vector<float> src (4 * 64, 1.f), dst (4 * 64, -1.f);
  layer->forwardSlice (src.data (), dst.data (), 0, 64, 0, 4);
  layer->forwardSlice (src.data (), dst.data (), -8, 64, 0, 4);
  CHECK (std::count (dst.begin (), dst.end (), -1.f) == (long) dst.size ());
  layer->forwardSlice (src.data (), dst.data (), 5, 64, 1, 3);
  CHECK (std::count (dst.begin (), dst.end (), -1.f) == (long) dst.size () - 10);
}

/* The backbone with 16 of OpenCV's threads, more than its last planes (8 x
 * 8 values of the template) have stripes: OpenCV's output. */
void
test_backbone_many_threads (void)
{
  int threads = cv::getNumThreads ();
  cv::setNumThreads (16);
  CHECK (cv::getNumThreads () >= 16);  /* an OpenCV without a thread pool would test nothing */
  cv::Mat crop ({ 1, 3, 127, 127 }, CV_32F);
  cv::RNG rng (9);
  rng.fill (crop, cv::RNG::UNIFORM, 0.0, 255.0);
  int hardswish = test_network_against_opencv ("models/nanotrackv2/nanotrack_backbone_sim.onnx",
      { "" }, { crop }, { crop }, mcvt_is_hardswish_layer);
  CHECK (hardswish == 11);
  cv::setNumThreads (threads);
}

} // namespace

int
main (void)
{
  test_against_opencv (16, 128, 128);  /* the backbone's first */
  test_against_opencv (3, 5, 7);       /* 105 values: a remainder of one */
  test_against_opencv (1, 1, 3);
  test_empty_slices ();
  test_backbone ();
  test_backbone_many_threads ();
  return test_finish ();
}
