/* OpenCV DNN layers of our own for NanoTrack (internal, C++).
 *
 * OpenCV 4.6 runs four of NanoTrack's kinds of layer slowly: its depthwise
 * convolutions (depthwise-conv.h), the head's matrix products (matmul.h),
 * HardSwish (hardswish.h) and the squeeze-and-excitation blocks' global
 * average pooling (global-pool.h). While a McvtNetworkLayersScope lives,
 * OpenCV's layer factory builds those with this project's layers and every
 * other layer with OpenCV's own. OpenCV creates a network's layers on its
 * first forward, so the scope must cover cv::dnn::readNet...() and that
 * first forward. Scopes nest and may live in several threads at once; the
 * factory is global to the process, so another user of OpenCV DNN in
 * another thread meanwhile may get the layers too
 * (they compute the same). */
#pragma once

class McvtNetworkLayersScope {
public:
  McvtNetworkLayersScope ();
  ~McvtNetworkLayersScope ();
  McvtNetworkLayersScope (const McvtNetworkLayersScope &) = delete;
  McvtNetworkLayersScope &operator= (const McvtNetworkLayersScope &) = delete;
};
