/* The registration of depthwise-conv's and matmul's layers in OpenCV's layer
 * factory, for as long as a scope lives. */
#include "network-layers.h"

#include "depthwise-conv.h"
#include "matmul.h"

#include <opencv2/dnn/layer.details.hpp>

#include <mutex>

namespace {

const char *const CONVOLUTION = "Convolution";
const char *const INNER_PRODUCT = "InnerProduct";

/* OpenCV refuses to register a constructor twice in a row, so the scopes of
 * all threads share one registration. */
std::mutex scope_lock;
int scopes_alive = 0;

} // namespace

McvtNetworkLayersScope::McvtNetworkLayersScope ()
{
  std::lock_guard<std::mutex> hold (scope_lock);
  if (scopes_alive++ == 0) {
    cv::dnn::LayerFactory::registerLayer (CONVOLUTION, mcvt_create_convolution);
    cv::dnn::LayerFactory::registerLayer (INNER_PRODUCT, mcvt_create_inner_product);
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
  }
}
