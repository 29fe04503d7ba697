/* The product of two inputs A [..., m, k] and B [..., k, n] over their last
 * two axes, for each index of the leading ones, as OpenCV 4.6's two-input
 * InnerProduct computes it. See matmul.h for why. */
#include "matmul.h"

#include "layer-mats.h"

#include <opencv2/core.hpp>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/dnn/all_layers.hpp>

#include <string>
#include <vector>

namespace {

class MatMulLayer : public cv::dnn::Layer {
public:
  explicit MatMulLayer (const cv::dnn::LayerParams &p) : cv::dnn::Layer (p) {}

  bool
  getMemoryShapes (const std::vector<cv::dnn::MatShape> &inputs, int, std::vector<cv::dnn::MatShape> &outputs,
      std::vector<cv::dnn::MatShape> &) const override
  {
    if (inputs.size () != 2 || inputs[0].size () != inputs[1].size () || inputs[0].size () < 2)
      CV_Error (cv::Error::StsBadSize, "matrix product " + name + " needs two inputs of one rank");
    const cv::dnn::MatShape &a = inputs[0], &b = inputs[1];
    size_t d = a.size ();
    for (size_t i = 0; i + 2 < d; i++)
      if (a[i] != b[i])
        CV_Error (cv::Error::StsBadSize, "matrix product " + name + ": leading axes differ");
    if (a[d - 1] != b[d - 2])
      CV_Error (cv::Error::StsBadSize, "matrix product " + name + ": inner sizes differ");
    cv::dnn::MatShape out = a;
    out[d - 1] = b[d - 1];
    outputs.assign (1, out);
    return false;
  }

  void
  forward (cv::InputArrayOfArrays inputs_arr, cv::OutputArrayOfArrays outputs_arr, cv::OutputArrayOfArrays) override
  {
    std::vector<cv::Mat> inputs, outputs;
    mcvt_layer_mats (inputs_arr, outputs_arr, inputs, outputs);
    const cv::Mat &a = inputs[0], &b = inputs[1];
    cv::Mat &out = outputs[0];
    int d = a.dims;
    int m = a.size[d - 2], k = a.size[d - 1], n = b.size[d - 1];
    size_t slices = a.total () / ((size_t) m * k);
    for (size_t s = 0; s < slices; s++)
      multiply (a.ptr<float> () + s * m * k, b.ptr<float> () + s * k * n, m, k, n,
          out.ptr<float> () + s * m * n);
  }

private:
  /* c (m x n) = a (m x k) b (k x n), row-major: each row of c as the sum of
   * b's rows weighted by that row of a, sixteen columns at a time (each
   * weight broadcast once for four vector registers), then four, then one. */
  static void
  multiply (const float *a, const float *b, int m, int k, int n, float *c)
  {
    for (int i = 0; i < m; i++) {
      const float *ai = a + (size_t) i * k;
      float *ci = c + (size_t) i * n;
      int j = 0;
      for (; j + 16 <= n; j += 16)
        sixteen_columns (ai, b + j, k, n, ci + j);
      for (; j + 4 <= n; j += 4) {
        cv::v_float32x4 sum = cv::v_setzero_f32 ();
        for (int p = 0; p < k; p++)
          sum = cv::v_fma (cv::v_setall_f32 (ai[p]), cv::v_load (b + (size_t) p * n + j), sum);
        cv::v_store (ci + j, sum);
      }
      for (; j < n; j++) {
        float sum = 0.f;
        for (int p = 0; p < k; p++)
          sum += ai[p] * b[(size_t) p * n + j];
        ci[j] = sum;
      }
    }
  }

  static void
  sixteen_columns (const float *ai, const float *b, int k, int n, float *ci)
  {
    cv::v_float32x4 s0 = cv::v_setzero_f32 (), s1 = s0, s2 = s0, s3 = s0;
    for (int p = 0; p < k; p++) {
      const float *bp = b + (size_t) p * n;
      cv::v_float32x4 w = cv::v_setall_f32 (ai[p]);
      s0 = cv::v_fma (w, cv::v_load (bp), s0);
      s1 = cv::v_fma (w, cv::v_load (bp + 4), s1);
      s2 = cv::v_fma (w, cv::v_load (bp + 8), s2);
      s3 = cv::v_fma (w, cv::v_load (bp + 12), s3);
    }
    cv::v_store (ci, s0);
    cv::v_store (ci + 4, s1);
    cv::v_store (ci + 8, s2);
    cv::v_store (ci + 12, s3);
  }
};

} // namespace

bool
mcvt_is_matmul (const cv::dnn::LayerParams &p)
{
  return p.blobs.empty () && !p.get<bool> ("bias_term", false) && !p.get<bool> ("transA", false)
      && !p.get<bool> ("transB", false);
}

cv::Ptr<cv::dnn::Layer>
mcvt_matmul_create (const cv::dnn::LayerParams &p)
{
  return cv::makePtr<MatMulLayer> (p);
}

bool
mcvt_is_matmul_layer (const cv::Ptr<cv::dnn::Layer> &layer)
{
  return !layer.dynamicCast<MatMulLayer> ().empty ();
}
