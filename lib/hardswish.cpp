/* HardSwish, four values at a time. See hardswish.h for why. */
#include "hardswish.h"

#include "layer-mats.h"

#include <opencv2/core.hpp>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/dnn/all_layers.hpp>

#include <algorithm>
#include <vector>

namespace {

class HardSwishLayer : public cv::dnn::ActivationLayer {
public:
  explicit HardSwishLayer (const cv::dnn::LayerParams &p) { setParamsFrom (p); }

  /* In place, as OpenCV's own activations: its memory planning counts on
   * that for the activations it fuses into convolutions. */
  bool
  getMemoryShapes (const std::vector<cv::dnn::MatShape> &inputs, int required, std::vector<cv::dnn::MatShape> &outputs,
      std::vector<cv::dnn::MatShape> &) const override
  {
    outputs.assign (std::max (required, (int) inputs.size ()), inputs[0]);
    return true;
  }

  void
  forward (cv::InputArrayOfArrays inputs_arr, cv::OutputArrayOfArrays outputs_arr, cv::OutputArrayOfArrays) override
  {
    std::vector<cv::Mat> inputs, outputs;
    mcvt_layer_mats (inputs_arr, outputs_arr, inputs, outputs);
    for (size_t i = 0; i < inputs.size (); i++) {
      CV_Assert (inputs[i].total () == outputs[i].total ());
      apply (inputs[i].ptr<float> (), outputs[i].ptr<float> (), inputs[i].total ());
    }
  }

  /* What a convolution that fused this layer calls on its output: @len
   * values of channels cn0 .. cn1 - 1, planes @plane apart. With more
   * threads than a small plane has stripes, OpenCV hands the last threads
   * stripes of no values or fewer (@len 0 or negative): nothing to do. */
  void
  forwardSlice (const float *src, float *dst, int len, size_t plane, int cn0, int cn1) const override
  {
    if (len <= 0)
      return;
    for (int c = cn0; c < cn1; c++, src += plane, dst += plane)
      apply (src, dst, (size_t) len);
  }

private:
  static float
  hardswish (float x)
  {
    return x * std::max (0.f, std::min (1.f, x / 6.f + 0.5f));
  }

  static void
  apply (const float *src, float *dst, size_t n)
  {
    const cv::v_float32x4 zero = cv::v_setzero_f32 (), one = cv::v_setall_f32 (1.f);
    const cv::v_float32x4 six = cv::v_setall_f32 (6.f), half = cv::v_setall_f32 (0.5f);
    size_t i = 0;
    for (; i + 4 <= n; i += 4) {
      cv::v_float32x4 x = cv::v_load (src + i);
      cv::v_store (dst + i, x * cv::v_max (zero, cv::v_min (one, x / six + half)));
    }
    for (; i < n; i++)
      dst[i] = hardswish (src[i]);
  }
};

} // namespace

cv::Ptr<cv::dnn::Layer>
mcvt_hardswish_create (cv::dnn::LayerParams &p)
{
  return cv::makePtr<HardSwishLayer> (p);
}

bool
mcvt_is_hardswish_layer (const cv::Ptr<cv::dnn::Layer> &layer)
{
  return !layer.dynamicCast<HardSwishLayer> ().empty ();
}
