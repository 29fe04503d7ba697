// Frame decoding through cv::imread, and OpenCV's thread setting.
#include "frames.h"

#include "error.h"

#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>


static cv::Mat &
mat_of (BenchFrame *frame)
{
  return *static_cast<cv::Mat *> (frame->priv);
}

BenchFrame *
bench_frame_new (void)
{
  BenchFrame *frame = g_new0 (BenchFrame, 1);
  frame->priv = new cv::Mat ();
  return frame;
}

bool
bench_frame_load (BenchFrame *frame, const char *path, GError **error)
{
  cv::Mat &mat = mat_of (frame);
  try {
    mat = cv::imread (path, cv::IMREAD_COLOR);
  } catch (const cv::Exception &e) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_BAD_FILE,
        "%s: cannot decode this frame: %s", path, e.what ());
    return false;
  }
  if (mat.empty () || mat.type () != CV_8UC3) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_BAD_FILE,
        "%s: cannot read or decode this frame", path);
    mat.release ();
    frame->data = NULL;
    frame->width = frame->height = frame->stride = 0;
    return false;
  }
  frame->width = mat.cols;
  frame->height = mat.rows;
  frame->stride = (int) mat.step[0];
  frame->data = mat.data;
  return true;
}

void
bench_frame_free (BenchFrame *frame)
{
  if (!frame)
    return;
  delete static_cast<cv::Mat *> (frame->priv);
  g_free (frame);
}

int
bench_opencv_set_threads (int threads)
{
  cv::setNumThreads (threads);
  return cv::getNumThreads ();
}

const char *
bench_opencv_version (void)
{
  return CV_VERSION;
}
