/* A HardSwish layer for OpenCV DNN (internal, C++).
 *
 * NanoTrack's backbone (MobileNetV3 blocks) applies HardSwish,
 * x max(0, min(1, x / 6 + 1/2)), after its first convolution and in its
 * later blocks. OpenCV 4.6 takes 1.65 ms here for the first one alone
 * (16 x 128 x 128 values, 6 ns a value), fused into the convolution or not:
 * a quarter of the backbone once its depthwise convolutions are ours. This
 * layer computes the same expression, the same IEEE operations in the same
 * order, with OpenCV's universal intrinsics, and is an ActivationLayer, so
 * that OpenCV's convolutions still fuse it. */
#pragma once

#include <opencv2/dnn.hpp>

/* The layer OpenCV's "HardSwish" type is built with inside a
 * McvtNetworkLayersScope (network-layers.h). */
cv::Ptr<cv::dnn::Layer> mcvt_hardswish_create (cv::dnn::LayerParams &params);

/* Whether @layer is this file's HardSwish (for tests). */
bool mcvt_is_hardswish_layer (const cv::Ptr<cv::dnn::Layer> &layer);
