/* The depthwise convolution layer against OpenCV's own convolution on the
 * same random weights and inputs: every kernel size, stride, padding,
 * dilation and bias NanoTrack uses and a few it does not (OpenCV's takes
 * only padding equal at both ends); the layer is used
 * only inside its scope and only for depthwise convolutions; and in the
 * NanoTrack backbone it takes over the depthwise layers and keeps the
 * network's output. */
#include "depthwise-conv.h"
#include "network-layers.h"
#include "test-network-layers.h"

extern "C" {
#include "test-common.h"
}

#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>
#include <opencv2/dnn/all_layers.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace {

struct Case {
  int channels, multiplier, kernel_h, kernel_w, stride, dilation;
  int pad_top, pad_left, pad_bottom, pad_right;
  int height, width;
  bool bias;
};

cv::dnn::LayerParams
conv_params (const Case &c, cv::RNG &rng)
{
  cv::dnn::LayerParams p;
  int out = c.channels * c.multiplier;
  cv::Mat w ({ out, 1, c.kernel_h, c.kernel_w }, CV_32F);
  rng.fill (w, cv::RNG::UNIFORM, -1.0, 1.0);
  p.blobs.push_back (w);
  if (c.bias) {
    cv::Mat b (1, out, CV_32F);
    rng.fill (b, cv::RNG::UNIFORM, -1.0, 1.0);
    p.blobs.push_back (b);
  }
  int kernel[2] = { c.kernel_h, c.kernel_w }, stride[2] = { c.stride, c.stride };
  int dilation[2] = { c.dilation, c.dilation };
  int pad[4] = { c.pad_top, c.pad_left, c.pad_bottom, c.pad_right };
  p.set ("kernel_size", cv::dnn::DictValue::arrayInt (kernel, 2));
  p.set ("stride", cv::dnn::DictValue::arrayInt (stride, 2));
  p.set ("dilation", cv::dnn::DictValue::arrayInt (dilation, 2));
  p.set ("pad", cv::dnn::DictValue::arrayInt (pad, 4));
  p.set ("group", c.channels);
  p.set ("num_output", out);
  p.name = "conv";
  p.type = "Convolution";
  return p;
}

cv::Mat
run_conv (const cv::dnn::LayerParams &p, const cv::Mat &input, bool *ours)
{
  return test_run_layer (p, { input }, mcvt_is_depthwise_conv_layer, ours);
}

void
test_against_opencv (const Case &c)
{
  cv::RNG rng (c.channels * 131 + c.kernel_h * 7 + c.stride);
  cv::dnn::LayerParams p = conv_params (c, rng);
  cv::Mat input ({ 2, c.channels, c.height, c.width }, CV_32F);
  rng.fill (input, cv::RNG::UNIFORM, -2.0, 2.0);

  bool ours_outside, ours_inside;
  cv::Mat expected = run_conv (p, input, &ours_outside);
  cv::Mat got;
  {
    McvtNetworkLayersScope scope;
    McvtNetworkLayersScope nested;
    got = run_conv (p, input, &ours_inside);
  }
  bool ours_after;
  run_conv (p, input, &ours_after);

  std::printf ("  %d ch x%d, %dx%d kernel, stride %d, dilation %d, pads %d %d %d %d, %dx%d%s\n",
      c.channels, c.multiplier, c.kernel_h, c.kernel_w, c.stride, c.dilation, c.pad_top,
      c.pad_left, c.pad_bottom, c.pad_right, c.height, c.width, c.bias ? ", bias" : "");
  CHECK (!ours_outside && !ours_after);
  CHECK (ours_inside == (c.multiplier == 1));
  CHECK (got.dims == 4 && expected.dims == 4);
  if (got.dims != 4 || expected.dims != 4)
    return;
  for (int i = 0; i < 4; i++)
    CHECK (got.size[i] == expected.size[i]);
  if (got.total () == expected.total ())
    CHECK_NEAR (cv::norm (got, expected, cv::NORM_INF), 0.0, 1e-4);
}

/* The backbone loaded inside a scope runs its depthwise layers with ours,
 * also after the scope and on the other crop size, keeps OpenCV's other
 * convolutions and gives OpenCV's output. */
void
test_backbone (void)
{
  cv::Mat crop ({ 1, 3, 255, 255 }, CV_32F), small ({ 1, 3, 127, 127 }, CV_32F);
  cv::RNG rng (7);
  rng.fill (crop, cv::RNG::UNIFORM, 0.0, 255.0);
  rng.fill (small, cv::RNG::UNIFORM, 0.0, 255.0);
  cv::dnn::Net ours;
  int depthwise = test_network_against_opencv ("models/nanotrackv2/nanotrack_backbone_sim.onnx",
      { "" }, { crop }, { small }, mcvt_is_depthwise_conv_layer, &ours);
  int convolutions = 0;
  for (const std::string &name : ours.getLayerNames ())
    convolutions += !ours.getLayer (name).dynamicCast<cv::dnn::ConvolutionLayer> ().empty ();
  std::printf ("  backbone: %d depthwise layers of ours, %d of OpenCV's convolutions\n",
      depthwise, convolutions);
  CHECK (depthwise == 8);
  CHECK (convolutions > 0);
}

} // namespace

int
main (void)
{
  const Case cases[] = {
    /* NanoTrack v2's: backbone 3x3 and 5x5 at strides 1 and 2, head 3x3 */
    { 16, 1, 3, 3, 2, 1, 1, 1, 1, 1, 64, 64, true },
    { 88, 1, 3, 3, 1, 1, 1, 1, 1, 1, 32, 32, true },
    { 96, 1, 5, 5, 2, 1, 2, 2, 2, 2, 32, 32, true },
    { 240, 1, 5, 5, 1, 1, 2, 2, 2, 2, 16, 16, true },
    { 96, 1, 3, 3, 1, 1, 1, 1, 1, 1, 16, 16, true },
    /* odd sizes, no padding, padding unlike the kernel's, dilation, no bias, 7x3 */
    { 5, 1, 3, 3, 2, 1, 0, 0, 0, 0, 17, 13, false },
    { 3, 1, 5, 5, 2, 1, 1, 2, 1, 2, 9, 11, true },
    { 4, 1, 3, 3, 1, 2, 2, 2, 2, 2, 10, 7, true },
    { 2, 1, 7, 3, 3, 1, 3, 1, 3, 1, 15, 8, false },
    /* two filters per channel: OpenCV's own */
    { 4, 2, 3, 3, 1, 1, 1, 1, 1, 1, 8, 8, true },
  };
  for (const Case &c : cases)
    test_against_opencv (c);
  test_backbone ();
  return test_finish ();
}
