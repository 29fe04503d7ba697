/* A depthwise convolution layer for OpenCV DNN (internal, C++).
 *
 * NanoTrack's backbone and head are MobileNet blocks: most of their time in
 * OpenCV 4.6 goes into the depthwise convolutions (one k x k filter per
 * channel), which its generic convolution runs slowly (on one thread here
 * they took 7.6 of the backbone's 12.5 ms on a 255 x 255 crop, 1.5 M
 * multiply-adds in 2 ms for one 5 x 5 layer; OpenCV 4.7 rewrote that path).
 * This layer computes them directly (NanoTrack's 3 x 3 and 5 x 5 kernels
 * unrolled). It is a
 * numerical twin of OpenCV's: the same output, up to float rounding, for any
 * kernel, stride, padding (equal at both ends, as OpenCV's) and dilation.
 * With the project's other layers (network-layers.h) the backbone runs about
 * 2.5 and the head 3 times as fast as with OpenCV's own. */
#pragma once

#include <opencv2/dnn.hpp>

/* Whether this file's layer computes the convolution of @params: one filter
 * per channel, float weights [C, 1, kh, kw], padding equal at both ends. */
bool mcvt_is_depthwise_conv (const cv::dnn::LayerParams &params);

/* The layer for @params, which mcvt_is_depthwise_conv() accepts. */
cv::Ptr<cv::dnn::Layer> mcvt_depthwise_conv_create (const cv::dnn::LayerParams &params);

/* Whether @layer is this file's depthwise convolution (for tests). */
bool mcvt_is_depthwise_conv_layer (const cv::Ptr<cv::dnn::Layer> &layer);
