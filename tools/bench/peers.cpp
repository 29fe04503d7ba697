// OpenCV's trackers behind the C API of peers.h. The two OpenCV tracker
// interfaces (cv::Tracker with integer boxes, cv::legacy::Tracker with
// double boxes) are hidden behind one small class each.
#include "peers.h"

#include "error.h"

#include <opencv2/core.hpp>
#include <opencv2/tracking.hpp>
#include <opencv2/tracking/tracking_legacy.hpp>
#include <opencv2/video/tracking.hpp>

#include <cstring>
#include <limits>
#include <memory>

namespace {

class Peer
{
public:
  virtual ~Peer () = default;
  virtual bool init (const cv::Mat &image, const BenchBox &box) = 0;
  virtual bool update (const cv::Mat &image, BenchBox &box) = 0;
};

// cv::Tracker (CSRT, KCF, MIL): init() returns nothing and throws on error.
class ModernPeer : public Peer
{
public:
  explicit ModernPeer (cv::Ptr<cv::Tracker> tracker) : tracker_ (std::move (tracker)) {}

  bool init (const cv::Mat &image, const BenchBox &box) override
  {
    cv::Rect rect (cvRound (box.x), cvRound (box.y),
        std::max (1, cvRound (box.w)), std::max (1, cvRound (box.h)));
    tracker_->init (image, rect);
    return true;
  }

  bool update (const cv::Mat &image, BenchBox &box) override
  {
    cv::Rect rect;
    if (!tracker_->update (image, rect))
      return false;
    box = BenchBox { (double) rect.x, (double) rect.y, (double) rect.width, (double) rect.height };
    return true;
  }

private:
  cv::Ptr<cv::Tracker> tracker_;
};

// cv::legacy::Tracker (MOSSE, MedianFlow): boxes in doubles, init() and
// update() report failure by returning false.
class LegacyPeer : public Peer
{
public:
  explicit LegacyPeer (cv::Ptr<cv::legacy::Tracker> tracker) : tracker_ (std::move (tracker)) {}

  bool init (const cv::Mat &image, const BenchBox &box) override
  {
    return tracker_->init (image, cv::Rect2d (box.x, box.y, box.w, box.h));
  }

  bool update (const cv::Mat &image, BenchBox &box) override
  {
    cv::Rect2d rect;
    if (!tracker_->update (image, rect))
      return false;
    box = BenchBox { rect.x, rect.y, rect.width, rect.height };
    return true;
  }

private:
  cv::Ptr<cv::legacy::Tracker> tracker_;
};

Peer *
create (const char *name)
{
  if (std::strcmp (name, "csrt") == 0)
    return new ModernPeer (cv::TrackerCSRT::create ());
  if (std::strcmp (name, "kcf") == 0)
    return new ModernPeer (cv::TrackerKCF::create ());
  if (std::strcmp (name, "kcf-ungated") == 0) {
    // OpenCV's KCF reports a loss when the response peak is below
    // detect_thresh (0.5) and then stops moving for good; the published KCF
    // has no such check. No threshold lets it track on as published.
    cv::TrackerKCF::Params params;
    params.detect_thresh = -std::numeric_limits<float>::infinity ();
    return new ModernPeer (cv::TrackerKCF::create (params));
  }
  if (std::strcmp (name, "mil") == 0)
    return new ModernPeer (cv::TrackerMIL::create ());
  if (std::strcmp (name, "mosse") == 0)
    return new LegacyPeer (cv::legacy::TrackerMOSSE::create ());
  if (std::strcmp (name, "medianflow") == 0)
    return new LegacyPeer (cv::legacy::TrackerMedianFlow::create ());
  return nullptr;
}

// A view of the frame's pixels; nothing is copied.
cv::Mat
mat_of (const BenchFrame *frame)
{
  return cv::Mat (frame->height, frame->width, CV_8UC3,
      const_cast<uint8_t *> (frame->data), (size_t) frame->stride);
}

} // namespace

struct _BenchPeer
{
  std::unique_ptr<Peer> impl;
  char *name;
};

BenchPeer *
bench_peer_new (const char *name, GError **error)
{
  Peer *impl;
  try {
    impl = create (name);
  } catch (const cv::Exception &e) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_TRACKER,
        "OpenCV tracker %s: cannot create it: %s", name, e.what ());
    return nullptr;
  }
  if (!impl) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_TRACKER,
        "no OpenCV tracker named \"%s\"", name);
    return nullptr;
  }
  BenchPeer *peer = new _BenchPeer;
  peer->impl.reset (impl);
  peer->name = g_strdup (name);
  return peer;
}

bool
bench_peer_init (BenchPeer *peer, const BenchFrame *frame,
    const BenchBox *box, GError **error)
{
  try {
    if (peer->impl->init (mat_of (frame), *box))
      return true;
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_TRACKER,
        "OpenCV tracker %s: init refused the first box", peer->name);
  } catch (const cv::Exception &e) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_TRACKER,
        "OpenCV tracker %s: init failed: %s", peer->name, e.what ());
  }
  return false;
}

bool
bench_peer_update (BenchPeer *peer, const BenchFrame *frame, BenchBox *box,
    GError **error)
{
  try {
    return peer->impl->update (mat_of (frame), *box);
  } catch (const cv::Exception &e) {
    // A throw mid-sequence counts as a failed frame, like a lost target.
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_TRACKER,
        "OpenCV tracker %s: update failed: %s", peer->name, e.what ());
    return false;
  }
}

void
bench_peer_free (BenchPeer *peer)
{
  if (!peer)
    return;
  g_free (peer->name);
  delete peer;
}
