#include "test-network-layers.h"

#include "network-layers.h"

extern "C" {
#include "test-common.h"
}

cv::Mat
test_run_layer (cv::dnn::LayerParams p, const std::vector<cv::Mat> &inputs,
    TestLayerPredicate is_ours, bool *ours)
{
  cv::dnn::Net net;
  std::vector<cv::String> names;
  for (size_t i = 0; i < inputs.size (); i++)
    names.push_back ("input" + std::to_string (i));
  net.setInputsNames (names);
  int id = net.addLayer (p.name, p.type, p);
  for (size_t i = 0; i < inputs.size (); i++)
    net.connect (0, (int) i, id, (int) i);
  net.setPreferableBackend (cv::dnn::DNN_BACKEND_OPENCV);
  for (size_t i = 0; i < inputs.size (); i++)
    net.setInput (inputs[i], names[i]);
  cv::Mat out = net.forward ().clone ();
  *ours = is_ours (net.getLayer (p.name));
  return out;
}

static std::vector<cv::Mat>
run (cv::dnn::Net &net, const std::vector<std::string> &names, const std::vector<cv::Mat> &inputs)
{
  std::vector<cv::Mat> out;
  for (size_t i = 0; i < inputs.size (); i++)
    net.setInput (inputs[i], names[i]);
  net.forward (out, net.getUnconnectedOutLayersNames ());
  for (cv::Mat &m : out)
    m = m.clone ();
  return out;
}

int
test_network_against_opencv (const char *file, const std::vector<std::string> &names,
    const std::vector<cv::Mat> &inputs, const std::vector<cv::Mat> &first_inputs,
    TestLayerPredicate is_ours, cv::dnn::Net *built)
{
  const char *path = test_assets_path (file);
  cv::dnn::Net theirs = cv::dnn::readNetFromONNX (path), ours;
  {
    McvtNetworkLayersScope scope;
    ours = cv::dnn::readNetFromONNX (path);
    run (ours, names, first_inputs);
  }
  std::vector<cv::Mat> expected = run (theirs, names, inputs), got = run (ours, names, inputs);
  CHECK (!got.empty () && got.size () == expected.size ());
  for (size_t i = 0; i < got.size () && i < expected.size (); i++) {
    CHECK (got[i].total () == expected[i].total ());
    if (got[i].total () == expected[i].total ())
      CHECK_NEAR (cv::norm (got[i], expected[i], cv::NORM_INF)
          / cv::norm (expected[i], cv::NORM_INF), 0.0, 1e-4);
  }
  int count = 0;
  for (const std::string &name : ours.getLayerNames ())
    count += is_ours (ours.getLayer (name));
  if (built)
    *built = ours;
  return count;
}
