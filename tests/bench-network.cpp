/* Benchmark (meson test --benchmark network-speed): NanoTrack v2's backbone
 * on the 255 x 255 search crop and its head, each built twice in one process,
 * with OpenCV 4.6's own layers and with lib/network-layers' (depthwise
 * convolutions, matrix products, HardSwish),
 * run alternately on one thread so that the machine's load falls on both
 * alike. Prints the mean times and their ratio. */
#include "network-layers.h"

extern "C" {
#include "test-common.h"
}

#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/dnn.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace {

constexpr int RUNS = 50;

struct Inputs {
  std::vector<std::string> names;
  std::vector<cv::Mat> blobs;
};

double
run_once (cv::dnn::Net &net, const Inputs &in, const std::vector<cv::String> &outputs)
{
  std::vector<cv::Mat> out;
  int64 start = cv::getTickCount ();
  for (size_t i = 0; i < in.blobs.size (); i++)
    net.setInput (in.blobs[i], in.names[i]);
  net.forward (out, outputs);
  return (cv::getTickCount () - start) * 1000.0 / cv::getTickFrequency ();
}

/* The network of @file built with OpenCV's layers and with ours. */
void
compare (const char *what, const char *file, const Inputs &in)
{
  const char *path = test_assets_path (file);
  cv::dnn::Net theirs = cv::dnn::readNetFromONNX (path), ours;
  std::vector<cv::String> outputs = theirs.getUnconnectedOutLayersNames ();
  {
    McvtNetworkLayersScope scope;
    ours = cv::dnn::readNetFromONNX (path);
    run_once (ours, in, outputs);
  }
  run_once (theirs, in, outputs);
  double t_theirs = 0, t_ours = 0;
  for (int i = 0; i < RUNS; i++) {
    t_theirs += run_once (theirs, in, outputs);
    t_ours += run_once (ours, in, outputs);
  }
  std::printf ("%-28s OpenCV's layers %6.2f ms, ours %6.2f ms: %.2f times as fast\n", what,
      t_theirs / RUNS, t_ours / RUNS, t_theirs / t_ours);
  CHECK (t_ours > 0);
}

cv::Mat
random_blob (std::vector<int> shape, double high)
{
  cv::Mat m (shape, CV_32F);
  cv::randu (m, 0.0, high);
  return m;
}

} // namespace

int
main (void)
{
  cv::setNumThreads (1);
  compare ("backbone, 255 x 255 crop", "models/nanotrackv2/nanotrack_backbone_sim.onnx",
      Inputs { { "" }, { random_blob ({ 1, 3, 255, 255 }, 255.0) } });
  compare ("backbone, 127 x 127 crop", "models/nanotrackv2/nanotrack_backbone_sim.onnx",
      Inputs { { "" }, { random_blob ({ 1, 3, 127, 127 }, 255.0) } });
  compare ("head", "models/nanotrackv2/nanotrack_head_sim_ocv46.onnx",
      Inputs { { "input1", "input2" },
          { random_blob ({ 1, 48, 8, 8 }, 1.0), random_blob ({ 1, 48, 16, 16 }, 1.0) } });
  return test_finish ();
}
