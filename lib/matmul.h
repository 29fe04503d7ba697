/* A matrix product layer for OpenCV DNN (internal, C++).
 *
 * NanoTrack v2's head correlates the template with the search crop as two
 * matrix products of its features (ONNX MatMul, 64 x 64 by 64 x 256), which
 * OpenCV 4.6 imports as an InnerProduct layer with two inputs and runs
 * through cv::gemm's generic loops: about 8.5 M instructions a network run
 * for 2 M multiply-adds, a tenth of the head. This layer computes the same
 * product, up to float rounding, with OpenCV's universal intrinsics. */
#pragma once

#include <opencv2/dnn.hpp>

/* Whether this file's layer computes the InnerProduct of @params: one of two
 * inputs, no weights, no bias, neither input transposed (a fully connected
 * layer with weights is not). */
bool mcvt_is_matmul (const cv::dnn::LayerParams &params);

/* The layer for @params, which mcvt_is_matmul() accepts. */
cv::Ptr<cv::dnn::Layer> mcvt_matmul_create (const cv::dnn::LayerParams &params);

/* Whether @layer is this file's matrix product (for tests). */
bool mcvt_is_matmul_layer (const cv::Ptr<cv::dnn::Layer> &layer);
