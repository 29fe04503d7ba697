/* The registration of depthwise-conv's and matmul's layers in OpenCV's layer
 * factory, for as long as a scope lives. */
#include "network-layers.h"

#include "depthwise-conv.h"
#include "global-pool.h"
#include "hardswish.h"
#include "matmul.h"

#include <opencv2/dnn/all_layers.hpp>
#include <opencv2/dnn/layer.details.hpp>

#include <mutex>

namespace {

const char *const CONVOLUTION = "Convolution";
const char *const INNER_PRODUCT = "InnerProduct";
const char *const HARDSWISH = "HardSwish";
const char *const POOLING = "Pooling";

/* The layer OpenCV's "Convolution" type is built with: one of ours where it
 * computes the convolution, OpenCV's own for every other. */
cv::Ptr<cv::dnn::Layer>
create_convolution (cv::dnn::LayerParams &p)
{
  if (mcvt_is_depthwise_conv (p))
    return mcvt_depthwise_conv_create (p);
  return cv::dnn::ConvolutionLayer::create (p);
}

/* Likewise for "InnerProduct": ours for a product of two inputs, OpenCV's
 * for a fully connected layer. */
cv::Ptr<cv::dnn::Layer>
create_inner_product (cv::dnn::LayerParams &p)
{
  if (mcvt_is_matmul (p))
    return mcvt_matmul_create (p);
  return cv::dnn::InnerProductLayer::create (p);
}

/* And for "Pooling": ours for a global average, OpenCV's for the rest. */
cv::Ptr<cv::dnn::Layer>
create_pooling (cv::dnn::LayerParams &p)
{
  if (mcvt_is_global_average_pool (p))
    return mcvt_global_average_pool_create (p);
  return cv::dnn::PoolingLayer::create (p);
}

/* OpenCV refuses to register a constructor twice in a row, so the scopes of
 * all threads share one registration. */
std::mutex scope_lock;
int scopes_alive = 0;

} // namespace

McvtNetworkLayersScope::McvtNetworkLayersScope ()
{
  std::lock_guard<std::mutex> hold (scope_lock);
  if (scopes_alive++ == 0) {
    cv::dnn::LayerFactory::registerLayer (CONVOLUTION, create_convolution);
    cv::dnn::LayerFactory::registerLayer (INNER_PRODUCT, create_inner_product);
    cv::dnn::LayerFactory::registerLayer (HARDSWISH, mcvt_hardswish_create);
    cv::dnn::LayerFactory::registerLayer (POOLING, create_pooling);
  }
}

/* The factory keeps a stack of constructors per type: this pops ours and
 * OpenCV's own is the one used again. */
McvtNetworkLayersScope::~McvtNetworkLayersScope ()
{
  std::lock_guard<std::mutex> hold (scope_lock);
  if (--scopes_alive == 0) {
    cv::dnn::LayerFactory::unregisterLayer (CONVOLUTION);
    cv::dnn::LayerFactory::unregisterLayer (INNER_PRODUCT);
    cv::dnn::LayerFactory::unregisterLayer (HARDSWISH);
    cv::dnn::LayerFactory::unregisterLayer (POOLING);
  }
}
