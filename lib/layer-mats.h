/* The inputs and outputs OpenCV hands a forward() of the project's layers
 * (network-layers.h), as Mats (internal, C++). */
#pragma once

#include <opencv2/core.hpp>

#include <vector>

/* @inputs and @outputs of a layer's forward(), each checked to be float
 * and continuous, which the layers' loops take for granted. */
inline void
mcvt_layer_mats (cv::InputArrayOfArrays inputs_arr, cv::OutputArrayOfArrays outputs_arr,
    std::vector<cv::Mat> &inputs, std::vector<cv::Mat> &outputs)
{
  inputs_arr.getMatVector (inputs);
  outputs_arr.getMatVector (outputs);
  for (const std::vector<cv::Mat> *mats : { &inputs, &outputs })
    for (const cv::Mat &m : *mats)
      CV_Assert (m.type () == CV_32F && m.isContinuous ());
}
