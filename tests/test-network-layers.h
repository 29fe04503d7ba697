/* What the tests of lib/network-layers' layers share (C++): one layer run
 * alone, and a NanoTrack network built with the project's layers against
 * the same network with OpenCV's. */
#pragma once

#include <opencv2/dnn.hpp>

#include <string>
#include <vector>

typedef bool (*TestLayerPredicate) (const cv::Ptr<cv::dnn::Layer> &layer);

/* A network of the one layer @p over @inputs, connected in order, run on
 * OpenCV's backend: its output, and in @ours whether @is_ours takes the
 * layer. */
cv::Mat test_run_layer (cv::dnn::LayerParams p, const std::vector<cv::Mat> &inputs,
    TestLayerPredicate is_ours, bool *ours);

/* The network in the assets file @file, built once with OpenCV's layers and
 * once inside a McvtNetworkLayersScope (its first forward there on
 * @first_inputs, which may be of other sizes), then both run on @inputs
 * (named @names): checks that their outputs agree to 1e-4 of the largest
 * value. Returns how many layers of ours @is_ours finds in it; the network
 * built inside the scope in @built when given. */
int test_network_against_opencv (const char *file, const std::vector<std::string> &names,
    const std::vector<cv::Mat> &inputs, const std::vector<cv::Mat> &first_inputs,
    TestLayerPredicate is_ours, cv::dnn::Net *built = nullptr);
