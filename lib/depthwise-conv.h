/* A depthwise convolution layer for OpenCV DNN (internal, C++).
 *
 * NanoTrack's backbone and head are MobileNet blocks: most of their time in
 * OpenCV 4.6 goes into the depthwise convolutions (one k x k filter per
 * channel), which its generic convolution runs slowly (on one thread here
 * they took 7.6 of the backbone's 12.5 ms on a 255 x 255 crop, 1.5 M
 * multiply-adds in 2 ms for one 5 x 5 layer; OpenCV 4.7 rewrote that path).
 * This layer computes them directly, which makes the backbone about 1.6 and
 * the head about 1.9 times as fast. It is a numerical twin of OpenCV's: the
 * same output, up to float rounding, for any kernel, stride, padding
 * (equal at both ends, as OpenCV's) and dilation. */
#pragma once

#include <opencv2/dnn.hpp>

/* While an instance lives, OpenCV's layer factory builds every depthwise
 * convolution with this layer and every other convolution with OpenCV's own.
 * OpenCV creates a network's layers on its first forward, so the scope must
 * cover cv::dnn::readNet...() and that first forward. Scopes nest and may
 * live in several threads at once; the factory is global to the process, so another user of OpenCV DNN in
 * another thread meanwhile may get the layer too (it computes the same). */
class McvtDepthwiseConvScope {
public:
  McvtDepthwiseConvScope ();
  ~McvtDepthwiseConvScope ();
  McvtDepthwiseConvScope (const McvtDepthwiseConvScope &) = delete;
  McvtDepthwiseConvScope &operator= (const McvtDepthwiseConvScope &) = delete;
};

/* Whether @layer is this file's depthwise convolution (for tests). */
bool mcvt_is_depthwise_conv_layer (const cv::Ptr<cv::dnn::Layer> &layer);
