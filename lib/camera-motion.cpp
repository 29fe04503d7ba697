/* Global camera motion between two frames: Shi-Tomasi corners of the earlier
 * frame, followed into the later one by pyramidal Lucas-Kanade flow, and one
 * homography fitted to them by RANSAC, so that what moves on its own (the
 * target, other vehicles) is left out. Frames are measured in gray at about
 * WORK_WIDTH pixels across: the camera's motion is a property of the whole
 * picture, and at that size a step of a 1280x720 frame costs 1.2-1.6 times
 * a frame of the correlation filters (docs/siamese.md, step 8). No C++
 * exception leaves this file: a failed estimate is reported as none. */
#include "camera-motion.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include <cmath>
#include <new>
#include <vector>

namespace {

constexpr int WORK_WIDTH = 320;       /* frames are decimated to about this width */
constexpr int MAX_CORNERS = 200;
constexpr double CORNER_QUALITY = 0.01;
constexpr double CORNER_DISTANCE = 5; /* work pixels between corners */
constexpr int MIN_CORNERS = 20;       /* fewer tracked corners: no estimate */
constexpr double MIN_INLIER_SHARE = 0.5; /* less agreeing on one motion: no estimate */
constexpr double RANSAC_THRESHOLD = 1.0; /* work pixels a corner may miss the fit by */
/* Lucas-Kanade: a 15-pixel window on 3 pyramid levels follows a shift of
 * about 28 work pixels, 110 frame pixels of a 1280-pixel frame. */
constexpr int FLOW_WINDOW = 15;
constexpr int FLOW_LEVELS = 2;   /* levels above the base */

}  // namespace

struct _McvtCameraMotion {
  cv::Mat previous;   /* the frame kept last, gray, decimated */
  int width = 0, height = 0;  /* its size in frame pixels */
  int factor = 1;     /* frame pixels per work pixel */
};

static int
decimation (int width)
{
  return width > WORK_WIDTH ? width / WORK_WIDTH : 1;
}

/* @image as a gray picture decimated by @factor (Y planes are gray
 * already). Converting before decimating lets the decimation run on one
 * channel instead of three, the cheaper order. */
static cv::Mat
work_frame (const McvtImage *image, int factor)
{
  cv::Size size (image->width / factor, image->height / factor);
  cv::Mat gray, full;
  int code;

  switch (image->format) {
    case MCVT_FORMAT_I420:
    case MCVT_FORMAT_NV12:
      cv::resize (cv::Mat (image->height, image->width, CV_8UC1,
              (void *) image->plane[0], image->stride[0]), gray, size, 0, 0, cv::INTER_AREA);
      return gray;
    case MCVT_FORMAT_RGB:
      code = cv::COLOR_RGB2GRAY;
      break;
    case MCVT_FORMAT_BGR:
      code = cv::COLOR_BGR2GRAY;
      break;
    case MCVT_FORMAT_RGBX:
      code = cv::COLOR_RGBA2GRAY;
      break;
    default:
      code = cv::COLOR_BGRA2GRAY;
      break;
  }
  int channels = image->format == MCVT_FORMAT_RGB || image->format == MCVT_FORMAT_BGR ? 3 : 4;
  cv::cvtColor (cv::Mat (image->height, image->width, CV_8UC (channels),
          (void *) image->plane[0], image->stride[0]), full, code);
  cv::resize (full, gray, size, 0, 0, cv::INTER_AREA);
  return gray;
}

static void
set_identity (McvtHomography *t)
{
  for (int i = 0; i < 9; i++)
    t->m[i] = i % 4 == 0;
}

/* Work pixels in OpenCV's convention (a pixel's centre at its integer
 * index) as frame pixels in the library's (pixel i covers [i, i + 1)). */
static cv::Point2f
to_frame_pixels (const cv::Point2f &p, int factor)
{
  return cv::Point2f ((p.x + 0.5f) * factor, (p.y + 0.5f) * factor);
}

static int
estimate (const cv::Mat &from, const cv::Mat &to, int factor, McvtHomography *t)
{
  std::vector<cv::Point2f> corners, followed, p0, p1;
  std::vector<unsigned char> status, inliers;
  std::vector<float> residual;

  cv::goodFeaturesToTrack (from, corners, MAX_CORNERS, CORNER_QUALITY, CORNER_DISTANCE);
  if ((int) corners.size () < MIN_CORNERS)
    return 0;
  cv::calcOpticalFlowPyrLK (from, to, corners, followed, status, residual,
      cv::Size (FLOW_WINDOW, FLOW_WINDOW), FLOW_LEVELS);
  for (size_t i = 0; i < corners.size (); i++)
    if (status[i]) {
      p0.push_back (to_frame_pixels (corners[i], factor));
      p1.push_back (to_frame_pixels (followed[i], factor));
    }
  if ((int) p0.size () < MIN_CORNERS)
    return 0;
  cv::Mat m = cv::findHomography (p0, p1, inliers, cv::RANSAC, RANSAC_THRESHOLD * factor);
  if (m.empty () || cv::countNonZero (inliers) < MIN_INLIER_SHARE * p0.size ())
    return 0;
  for (int i = 0; i < 9; i++)
    t->m[i] = m.at<double> (i / 3, i % 3);
  return 1;
}

extern "C" {

McvtCameraMotion *
mcvt_camera_motion_new (void)
{
  return new (std::nothrow) _McvtCameraMotion ();
}

void
mcvt_camera_motion_free (McvtCameraMotion *motion)
{
  delete motion;
}

void
mcvt_camera_motion_start (McvtCameraMotion *motion, const McvtImage *image)
{
  try {
    motion->factor = decimation (image->width);
    motion->previous = work_frame (image, motion->factor);
    motion->width = image->width;
    motion->height = image->height;
  } catch (...) {
    motion->previous.release ();
  }
}

int
mcvt_camera_motion_step (McvtCameraMotion *motion, const McvtImage *image,
    McvtHomography *transform)
{
  int measured = 0;

  set_identity (transform);
  try {
    if (motion->previous.empty () || image->width != motion->width
        || image->height != motion->height) {
      mcvt_camera_motion_start (motion, image);
      return 0;
    }
    cv::Mat current = work_frame (image, motion->factor);
    measured = estimate (motion->previous, current, motion->factor, transform);
    motion->previous = current;
  } catch (...) {
    set_identity (transform);
    motion->previous.release ();
    return 0;
  }
  if (!measured)
    set_identity (transform);
  return measured;
}

double
mcvt_homography_apply (const McvtHomography *t, double *x, double *y)
{
  const double *m = t->m;
  double x0 = *x, y0 = *y;
  double w = m[6] * x0 + m[7] * y0 + m[8];
  double u = (m[0] * x0 + m[1] * y0 + m[2]) / w, v = (m[3] * x0 + m[4] * y0 + m[5]) / w;
  /* d(u, v) / d(x, y) of the projection */
  double ux = (m[0] - u * m[6]) / w, uy = (m[1] - u * m[7]) / w;
  double vx = (m[3] - v * m[6]) / w, vy = (m[4] - v * m[7]) / w;

  *x = u;
  *y = v;
  return std::sqrt (std::fabs (ux * vy - uy * vx));
}

}  // extern "C"
