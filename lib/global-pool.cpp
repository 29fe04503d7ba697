/* Each channel's mean over its map, four running sums at a time. See
 * global-pool.h for why. */
#include "global-pool.h"

#include "layer-mats.h"

#include <opencv2/core.hpp>
#include <opencv2/core/hal/intrin.hpp>

#include <cctype>
#include <string>
#include <vector>

namespace {

class GlobalAveragePoolLayer : public cv::dnn::Layer {
public:
  explicit GlobalAveragePoolLayer (const cv::dnn::LayerParams &p) : cv::dnn::Layer (p) {}

  bool
  getMemoryShapes (const std::vector<cv::dnn::MatShape> &inputs, int, std::vector<cv::dnn::MatShape> &outputs,
      std::vector<cv::dnn::MatShape> &) const override
  {
    if (inputs.size () != 1 || inputs[0].size () < 3)
      CV_Error (cv::Error::StsBadSize, "global average pooling " + name + " needs one input of rank 3 or more");
    cv::dnn::MatShape out = inputs[0];
    for (size_t i = 2; i < out.size (); i++)
      out[i] = 1;
    outputs.assign (1, out);
    return false;
  }

  void
  forward (cv::InputArrayOfArrays inputs_arr, cv::OutputArrayOfArrays outputs_arr, cv::OutputArrayOfArrays) override
  {
    std::vector<cv::Mat> inputs, outputs;
    mcvt_layer_mats (inputs_arr, outputs_arr, inputs, outputs);
    const cv::Mat &in = inputs[0];
    cv::Mat &out = outputs[0];
    size_t planes = (size_t) in.size[0] * in.size[1];
    size_t area = in.total () / planes;
    const float *src = in.ptr<float> ();
    float *dst = out.ptr<float> ();
    for (size_t p = 0; p < planes; p++)
      dst[p] = (float) (plane_sum (src + p * area, area) / (double) area);
  }

private:
  static float
  plane_sum (const float *v, size_t n)
  {
    cv::v_float32x4 sum = cv::v_setzero_f32 ();
    size_t i = 0;
    for (; i + 4 <= n; i += 4)
      sum += cv::v_load (v + i);
    float total = cv::v_reduce_sum (sum);
    for (; i < n; i++)
      total += v[i];
    return total;
  }
};

} // namespace

bool
mcvt_is_global_average_pool (const cv::dnn::LayerParams &p)
{
  std::string pool = p.get<std::string> ("pool", "max");
  for (char &c : pool)
    c = (char) std::tolower ((unsigned char) c);
  return pool == "ave" && p.get<bool> ("global_pooling", false) && !p.has ("axes")
      && !p.has ("global_pooling_h") && !p.has ("global_pooling_w") && !p.has ("global_pooling_d");
}

cv::Ptr<cv::dnn::Layer>
mcvt_global_average_pool_create (const cv::dnn::LayerParams &p)
{
  return cv::makePtr<GlobalAveragePoolLayer> (p);
}

bool
mcvt_is_global_average_pool_layer (const cv::Ptr<cv::dnn::Layer> &layer)
{
  return !layer.dynamicCast<GlobalAveragePoolLayer> ().empty ();
}
