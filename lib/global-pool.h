/* A global average pooling layer for OpenCV DNN (internal, C++).
 *
 * The squeeze-and-excitation blocks of NanoTrack's backbone and head average
 * each channel over its whole map (ONNX GlobalAveragePool), which OpenCV 4.6
 * runs through its general pooling: 0.28 ms of the backbone's 4.1 ms here
 * for about 0.25 M values. This layer sums each channel's plane with
 * OpenCV's universal intrinsics; the means equal OpenCV's up to float
 * rounding. */
#pragma once

#include <opencv2/dnn.hpp>

/* Whether this file's layer computes the Pooling of @params: the average
 * over each channel's whole map. */
bool mcvt_is_global_average_pool (const cv::dnn::LayerParams &params);

/* The layer for @params, which mcvt_is_global_average_pool() accepts. */
cv::Ptr<cv::dnn::Layer> mcvt_global_average_pool_create (const cv::dnn::LayerParams &params);

/* Whether @layer is this file's (for tests). */
bool mcvt_is_global_average_pool_layer (const cv::Ptr<cv::dnn::Layer> &layer);
