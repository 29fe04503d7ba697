/* Global camera motion between two frames: Shi-Tomasi corners of the earlier
 * frame, followed into the later one by pyramidal Lucas-Kanade flow, and one
 * homography fitted to them by RANSAC, so that what moves on its own (the
 * target, other vehicles) is left out. Frames are measured in gray at
 * WORK_WIDTH pixels across (narrower ones at their own size): the camera's
 * motion is a property of the whole picture, and at that size a step of a
 * 1280x720 frame costs 1.2-1.6 times a frame of the correlation filters
 * (docs/siamese.md, step 8). No C++ exception leaves this file: a failed
 * estimate is reported as none. */
#include "camera-motion.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include <algorithm>
#include <cmath>
#include <new>
#include <vector>

namespace {

constexpr int WORK_WIDTH = 320;       /* frames are measured at this width */
constexpr int MAX_CORNERS = 200;
constexpr double CORNER_QUALITY = 0.01;
constexpr double CORNER_DISTANCE = 5; /* work pixels between corners */
constexpr int MIN_CORNERS = 20;       /* fewer tracked corners: no estimate */
constexpr double MIN_INLIER_SHARE = 0.5; /* less agreeing on one motion: no estimate */
constexpr double RANSAC_THRESHOLD = 1.0; /* work pixels a corner may miss the fit by */
/* OpenCV's default of 2000 iterations is spent in full whenever fewer than
 * half the corners agree (a blurred frame), 20 ms and more; 500 finds a
 * motion that half the corners share with a certainty far above 0.995. */
constexpr int RANSAC_ITERATIONS = 500;
/* Lucas-Kanade: a 15-pixel window on 3 pyramid levels follows a shift of
 * about 28 work pixels, 110 frame pixels of a 1280-pixel frame. */
constexpr int FLOW_WINDOW = 15;
constexpr int FLOW_LEVELS = 2;   /* levels above the base */
/* Between two frames of a video the camera's zoom changes by a few per cent
 * (0.89-1.10 over ../shared/data); a fit outside this range is wrong. */
constexpr double MIN_ZOOM = 0.7, MAX_ZOOM = 1.4;

}  // namespace

struct _McvtCameraMotion {
  cv::Mat previous;           /* the frame kept last, gray, at work size */
  int width = 0, height = 0;  /* its size in frame pixels */
};

/* The size frames are measured at. */
static cv::Size
work_size (int width, int height)
{
  if (width <= WORK_WIDTH)
    return cv::Size (width, height);
  return cv::Size (WORK_WIDTH, std::max (1, (int) std::lround ((double) height * WORK_WIDTH / width)));
}

/* @image as a gray picture of @size (Y planes and GRAY8 are gray already;
 * 4:2:2 gives its Y bytes). Converting before resizing lets the resizing
 * run on one channel instead of three, the cheaper order. */
static cv::Mat
work_frame (const McvtImage *image, cv::Size size)
{
  cv::Mat gray, full;
  int code, channels = 4;

  switch (image->format) {
    case MCVT_FORMAT_I420:
    case MCVT_FORMAT_NV12:
    case MCVT_FORMAT_GRAY8:
      cv::resize (cv::Mat (image->height, image->width, CV_8UC1,
              (void *) image->plane[0], image->stride[0]), gray, size, 0, 0, cv::INTER_AREA);
      return gray;
    case MCVT_FORMAT_YUY2:
      code = cv::COLOR_YUV2GRAY_YUY2;
      channels = 2;
      break;
    case MCVT_FORMAT_UYVY:
      code = cv::COLOR_YUV2GRAY_UYVY;
      channels = 2;
      break;
    case MCVT_FORMAT_RGB:
      code = cv::COLOR_RGB2GRAY;
      channels = 3;
      break;
    case MCVT_FORMAT_BGR:
      code = cv::COLOR_BGR2GRAY;
      channels = 3;
      break;
    case MCVT_FORMAT_RGBX:
      code = cv::COLOR_RGBA2GRAY;
      break;
    case MCVT_FORMAT_BGRX:
      code = cv::COLOR_BGRA2GRAY;
      break;
    default:
      return cv::Mat ();
  }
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

/* A work pixel in OpenCV's convention (a pixel's centre at its integer
 * index) in frame pixels in the library's (pixel i covers [i, i + 1)):
 * the resizing maps work pixel x onto frame pixels [x sx, (x + 1) sx). */
static cv::Point2f
to_frame_pixels (const cv::Point2f &p, double sx, double sy)
{
  return cv::Point2f ((float) ((p.x + 0.5) * sx), (float) ((p.y + 0.5) * sy));
}

/* Whether @t is a camera's motion over a @width x @height frame: finite,
 * in front of the camera at every corner (w > 0, so nowhere in the frame
 * does the fit fold or reach a horizon), not mirrored, and zooming within
 * the range a frame-to-frame motion has. */
static bool
plausible (const McvtHomography *t, int width, int height)
{
  const double *m = t->m;
  for (int i = 0; i < 9; i++)
    if (!std::isfinite (m[i]))
      return false;
  /* with w > 0 over the frame, the Jacobian's determinant has det(m)'s sign */
  if (m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6])
      + m[2] * (m[3] * m[7] - m[4] * m[6]) <= 0)
    return false;
  for (int corner = 0; corner < 4; corner++) {
    double x = corner & 1 ? width : 0, y = corner & 2 ? height : 0;
    if (m[6] * x + m[7] * y + m[8] <= 0)
      return false;
    double zoom = mcvt_homography_apply (t, &x, &y);
    if (!(zoom >= MIN_ZOOM && zoom <= MAX_ZOOM))
      return false;
  }
  return true;
}

/* The motion from @from to @to (work frames of a @width x @height frame)
 * into @t; 0, and @t untouched, when there is none. */
static int
estimate (const cv::Mat &from, const cv::Mat &to, int width, int height, McvtHomography *t)
{
  std::vector<cv::Point2f> corners, followed, p0, p1;
  std::vector<unsigned char> status, inliers;
  std::vector<float> residual;
  double sx = (double) width / from.cols, sy = (double) height / from.rows;

  cv::goodFeaturesToTrack (from, corners, MAX_CORNERS, CORNER_QUALITY, CORNER_DISTANCE);
  if ((int) corners.size () < MIN_CORNERS)
    return 0;
  cv::calcOpticalFlowPyrLK (from, to, corners, followed, status, residual,
      cv::Size (FLOW_WINDOW, FLOW_WINDOW), FLOW_LEVELS);
  for (size_t i = 0; i < corners.size (); i++)
    if (status[i]) {
      p0.push_back (to_frame_pixels (corners[i], sx, sy));
      p1.push_back (to_frame_pixels (followed[i], sx, sy));
    }
  if ((int) p0.size () < MIN_CORNERS)
    return 0;
  cv::Mat m = cv::findHomography (p0, p1, cv::RANSAC, RANSAC_THRESHOLD * std::max (sx, sy),
      inliers, RANSAC_ITERATIONS);
  if (m.empty () || cv::countNonZero (inliers) < MIN_INLIER_SHARE * p0.size ())
    return 0;
  McvtHomography fit;
  for (int i = 0; i < 9; i++)
    fit.m[i] = m.at<double> (i / 3, i % 3);
  if (!plausible (&fit, width, height))
    return 0;
  *t = fit;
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
    motion->previous = work_frame (image, work_size (image->width, image->height));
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
  set_identity (transform);
  try {
    if (motion->previous.empty () || image->width != motion->width
        || image->height != motion->height) {
      mcvt_camera_motion_start (motion, image);
      return 0;
    }
    cv::Mat current = work_frame (image, motion->previous.size ());
    int measured = !current.empty ()
        && estimate (motion->previous, current, image->width, image->height, transform);
    motion->previous = current;
    return measured;
  } catch (...) {
    motion->previous.release ();
    return 0;
  }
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
