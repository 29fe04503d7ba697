/* Depthwise convolution for OpenCV DNN: one k x k filter per channel, run as
 * a direct loop over a zero-padded copy of each channel, so that the loop
 * over the kernel's taps has no bounds checks, eight outputs at a time. See
 * depthwise-conv.h for why. */
#include "depthwise-conv.h"

#include "layer-mats.h"

#include <opencv2/core.hpp>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/dnn/all_layers.hpp>

#include <algorithm>
#include <vector>

namespace {

constexpr size_t STRIDED_SLACK = 8;

/* A 2-D parameter given as one value or two (h, w); @fallback when absent. */
void
pair_param (const cv::dnn::LayerParams &p, const char *name, int fallback, int *h, int *w)
{
  *h = *w = fallback;
  if (!p.has (name))
    return;
  const cv::dnn::DictValue &v = p.get (name);
  *h = v.get<int> (0);
  *w = v.size () > 1 ? v.get<int> (1) : *h;
}

class DepthwiseConvLayer : public cv::dnn::Layer {
public:
  explicit DepthwiseConvLayer (const cv::dnn::LayerParams &p) : cv::dnn::Layer (p)
  {
    weights_ = p.blobs[0];
    channels_ = weights_.size[0];
    kh_ = weights_.size[2];
    kw_ = weights_.size[3];
    for (size_t i = 0; i < weights_.total (); i++)
      taps_.push_back (cv::v_setall_f32 (weights_.ptr<float> ()[i]));
    if (p.blobs.size () > 1)
      bias_ = p.blobs[1].reshape (1, 1);
    pair_param (p, "stride", 1, &sh_, &sw_);
    pair_param (p, "dilation", 1, &dh_, &dw_);
    /* "pad" is one value, (h, w), or ONNX's (h begin, w begin, h end, w end),
     * equal at both ends (is_depthwise() takes no other) */
    pair_param (p, "pad", 0, &pad_h_, &pad_w_);
  }

  bool
  getMemoryShapes (const std::vector<cv::dnn::MatShape> &inputs, int, std::vector<cv::dnn::MatShape> &outputs,
      std::vector<cv::dnn::MatShape> &) const override
  {
    const cv::dnn::MatShape &in = inputs[0];
    if (in.size () != 4 || in[1] != channels_)
      CV_Error (cv::Error::StsBadSize, "depthwise convolution " + name + " of "
          + std::to_string (channels_) + " channels given an input of another shape");
    int oh = output_side (in[2], 2 * pad_h_, kh_, sh_, dh_);
    int ow = output_side (in[3], 2 * pad_w_, kw_, sw_, dw_);
    if (oh <= 0 || ow <= 0)
      CV_Error (cv::Error::StsBadSize, "depthwise convolution " + name + ": input too small for its kernel");
    outputs.assign (1, cv::dnn::MatShape { in[0], in[1], oh, ow });
    return false;
  }

  void
  forward (cv::InputArrayOfArrays inputs_arr, cv::OutputArrayOfArrays outputs_arr, cv::OutputArrayOfArrays) override
  {
    std::vector<cv::Mat> inputs, outputs;
    mcvt_layer_mats (inputs_arr, outputs_arr, inputs, outputs);
    const cv::Mat &in = inputs[0];
    cv::Mat &out = outputs[0];
    int planes = in.size[0] * channels_;
    /* The zero-padded copy of a channel, its border zeroed once for all the
     * channels a thread convolves (only the inside is copied over), and
     * STRIDED_SLACK zeros after it: the last stride-2 load of a row reads
     * one value past its window. */
    size_t padded_size = (size_t) (in.size[2] + 2 * pad_h_) * (in.size[3] + 2 * pad_w_)
        + STRIDED_SLACK;
    cv::parallel_for_ (cv::Range (0, planes), [&] (const cv::Range &r) {
      std::vector<float> padded (padded_size, 0.0f);
      for (int plane = r.start; plane < r.end; plane++)
        convolve_plane (in, out, plane, padded);
    });
  }

private:
  static int
  output_side (int side, int pad, int k, int stride, int dilation)
  {
    return (side + pad - dilation * (k - 1) - 1) / stride + 1;
  }

  /* One channel of one image: its copy inside @padded's zero border, then
   * each output row eight values at a time at strides 1 and 2, their sums
   * over the kernel's taps kept in two vector registers (OpenCV's universal
   * intrinsics: SSE on x86-64, NEON on arm64), the others one at a time. */
  void
  convolve_plane (const cv::Mat &in, cv::Mat &out, int plane, std::vector<float> &padded) const
  {
    const int h = in.size[2], w = in.size[3];
    const int oh = out.size[2], ow = out.size[3];
    const int pw = w + 2 * pad_w_;
    const int ph = h + 2 * pad_h_;
    const int c = plane % channels_;
    const float *src = in.ptr<float> () + (size_t) plane * h * w;
    float *dst = out.ptr<float> () + (size_t) plane * oh * ow;
    const float *k = weights_.ptr<float> () + (size_t) c * kh_ * kw_;

    CV_Assert (padded.size () == (size_t) ph * pw + STRIDED_SLACK);
    for (int y = 0; y < h; y++)
      std::copy (src + (size_t) y * w, src + (size_t) (y + 1) * w,
          padded.begin () + (size_t) (y + pad_h_) * pw + pad_w_);

    const float bias = bias_.empty () ? 0.0f : bias_.at<float> (c);
    const cv::v_float32x4 *kv = &taps_[(size_t) c * kh_ * kw_];
    for (int y = 0; y < oh; y++) {
      const float *rows = padded.data () + (size_t) y * sh_ * pw;
      float *d = dst + (size_t) y * ow;
      int x = 0;
      if (sw_ == 1)
        x = row_outputs<1> (rows, pw, ow, kv, bias, d);
      else if (sw_ == 2)
        x = row_outputs<2> (rows, pw, ow, kv, bias, d);
      for (; x < ow; x++)
        d[x] = one_output (rows + (size_t) x * sw_, pw, k, bias);
    }
  }

  /* The outputs of one row eight at a time; returns how many were written.
   * NanoTrack's 3 x 3 and 5 x 5 kernels get their tap loops unrolled at
   * compile time: the loop's own counting and branching cost as much as its
   * multiply-adds. */
  template <int STRIDE>
  int
  row_outputs (const float *rows, int pw, int ow, const cv::v_float32x4 *kv, float bias,
      float *d) const
  {
    int x = 0;
    bool dense = dh_ == 1 && dw_ == 1;
    if (dense && kh_ == 3 && kw_ == 3)
      for (; x + 8 <= ow; x += 8)
        eight_outputs_fixed<STRIDE, 3> (rows + (size_t) x * STRIDE, pw, kv, bias, d + x);
    else if (dense && kh_ == 5 && kw_ == 5)
      for (; x + 8 <= ow; x += 8)
        eight_outputs_fixed<STRIDE, 5> (rows + (size_t) x * STRIDE, pw, kv, bias, d + x);
    else
      for (; x + 8 <= ow; x += 8)
        eight_outputs<STRIDE> (rows + (size_t) x * STRIDE, pw, kv, bias, d + x);
    return x;
  }

  /* eight_outputs for a K x K kernel without dilation. */
  template <int STRIDE, int K>
  static void
  eight_outputs_fixed (const float *s, int pw, const cv::v_float32x4 *kv, float bias, float *d)
  {
    cv::v_float32x4 lo = cv::v_setall_f32 (bias), hi = lo;
    for (int ky = 0; ky < K; ky++) {
      const float *row = s + (size_t) ky * pw;
      for (int kx = 0; kx < K; kx++) {
        const cv::v_float32x4 weight = kv[ky * K + kx];
        lo = cv::v_fma (load4<STRIDE> (row + kx), weight, lo);
        hi = cv::v_fma (load4<STRIDE> (row + kx + 4 * STRIDE), weight, hi);
      }
    }
    cv::v_store (d, lo);
    cv::v_store (d + 4, hi);
  }

  /* d[0..7]: the outputs whose kernel windows start at s, s + STRIDE, ...,
   * in two vector registers, each tap's weight loaded once for both. */
  template <int STRIDE>
  void
  eight_outputs (const float *s, int pw, const cv::v_float32x4 *kv, float bias, float *d) const
  {
    cv::v_float32x4 lo = cv::v_setall_f32 (bias), hi = lo;
    for (int ky = 0; ky < kh_; ky++) {
      const float *row = s + (size_t) ky * dh_ * pw;
      for (int kx = 0; kx < kw_; kx++) {
        const float *t = row + kx * dw_;
        const cv::v_float32x4 weight = kv[ky * kw_ + kx];
        lo = cv::v_fma (load4<STRIDE> (t), weight, lo);
        hi = cv::v_fma (load4<STRIDE> (t + 4 * STRIDE), weight, hi);
      }
    }
    cv::v_store (d, lo);
    cv::v_store (d + 4, hi);
  }

  /* t[0], t[STRIDE], t[2 STRIDE], t[3 STRIDE] (stride 1 or 2) */
  template <int STRIDE>
  static cv::v_float32x4
  load4 (const float *t)
  {
    if (STRIDE == 1)
      return cv::v_load (t);
    cv::v_float32x4 even, odd;
    cv::v_load_deinterleave (t, even, odd);
    return even;
  }

  float
  one_output (const float *s, int pw, const float *k, float bias) const
  {
    float sum = bias;
    for (int ky = 0; ky < kh_; ky++)
      for (int kx = 0; kx < kw_; kx++)
        sum += s[(size_t) ky * dh_ * pw + kx * dw_] * k[ky * kw_ + kx];
    return sum;
  }

  cv::Mat weights_, bias_;
  std::vector<cv::v_float32x4> taps_; /* each weight in all four lanes */
  int channels_, kh_, kw_, sh_, sw_, dh_, dw_;
  int pad_h_, pad_w_;
};

/* Whether "pad" is the same at both ends of each axis: OpenCV's
 * convolution refuses other padding (its ONNX importer puts a padding layer
 * before such a convolution), and so does this file by leaving it to OpenCV. */
bool
symmetric_padding (const cv::dnn::LayerParams &p)
{
  if (!p.has ("pad") || p.get ("pad").size () != 4)
    return true;
  const cv::dnn::DictValue &v = p.get ("pad");
  return v.get<int> (0) == v.get<int> (2) && v.get<int> (1) == v.get<int> (3);
}

} // namespace

/* A one-filter-per-channel convolution of float weights [C, 1, kh, kw] with
 * explicit, symmetric padding: what DepthwiseConvLayer computes. */
bool
mcvt_is_depthwise_conv (const cv::dnn::LayerParams &p)
{
  if (p.blobs.empty () || p.blobs[0].dims != 4 || p.blobs[0].type () != CV_32F)
    return false;
  const cv::Mat &w = p.blobs[0];
  int group = p.get<int> ("group", 1);
  return group > 1 && w.size[0] == group && w.size[1] == 1 && !p.has ("pad_mode")
      && !p.has ("adj") && symmetric_padding (p)
      && (p.blobs.size () == 1 || (int) p.blobs[1].total () == group);
}

cv::Ptr<cv::dnn::Layer>
mcvt_depthwise_conv_create (const cv::dnn::LayerParams &p)
{
  return cv::makePtr<DepthwiseConvLayer> (p);
}

bool
mcvt_is_depthwise_conv_layer (const cv::Ptr<cv::dnn::Layer> &layer)
{
  return !layer.dynamicCast<DepthwiseConvLayer> ().empty ();
}
