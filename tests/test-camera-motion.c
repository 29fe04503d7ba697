/* The camera's motion between frames: a real frame against a copy of itself
 * moved and zoomed by a known amount, in every pixel format; and no estimate
 * where there is nothing to measure. */
#include "camera-motion.h"
#include "patch.h"
#include "test-common.h"
#include "test-image-io.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The frame's view of the rectangle of @zoom times its size centred at
 * (@cx, @cy), sampled back to the frame's size: a point x of the frame
 * lands at (x - left) / zoom in the view. */
static uint8_t *
zoomed_view (const uint8_t *rgb, int w, int h, double cx, double cy, double zoom)
{
  McvtImage frame;
  float *samples = malloc (sizeof (float) * 3 * w * h);
  void *scratch = malloc (mcvt_sample_patch_scratch_size (w, h));
  uint8_t *view = malloc ((size_t) 3 * w * h);

  mcvt_image_init_packed (&frame, MCVT_FORMAT_RGB, w, h, rgb, 3 * w);
  mcvt_sample_patch (&frame, cx, cy, w * zoom, h * zoom, w, h, samples, scratch);
  for (size_t i = 0; i < (size_t) 3 * w * h; i++)
    view[i] = (uint8_t) lround (samples[i]);
  free (samples);
  free (scratch);
  return view;
}

/* Pastes a @w x @h block of @view, taken at (@x, @y), at (@x + @dx, @y): a
 * part of the picture that moves on its own, as a vehicle does. */
static void
move_block (uint8_t *view, int width, int x, int y, int w, int h, int dx)
{
  for (int r = y; r < y + h; r++)
    memmove (view + 3 * ((size_t) r * width + x + dx), view + 3 * ((size_t) r * width + x),
        (size_t) 3 * w);
}

/* Points across the frame, mapped by the estimate, land where the view put
 * them, and the zoom is the view's, although a block of the view moved on
 * its own. */
static void
test_known_motion (void)
{
  const McvtFormat formats[] = { MCVT_FORMAT_RGB, MCVT_FORMAT_BGR, MCVT_FORMAT_RGBX,
    MCVT_FORMAT_BGRX, MCVT_FORMAT_I420, MCVT_FORMAT_NV12, MCVT_FORMAT_YUY2, MCVT_FORMAT_UYVY,
    MCVT_FORMAT_GRAY8 };
  McvtHomography i420 = { { 0 } };
  const char *sequence = test_shared_path ("data/UAV123_10fps/car14");
  int w, h;
  uint8_t *rgb = test_load_rgb (test_frame_path (sequence, 300), &w, &h);

  CHECK (rgb != NULL);
  if (!rgb)
    return;
  /* the camera moved by (23.5, -14.25) pixels and zoomed out to 0.96 (a
   * frame-to-frame zoom on ../shared/data is 0.97-1.05) */
  double zoom = 1 / 0.96, cx = w / 2.0 + 23.5, cy = h / 2.0 - 14.25;
  double left = cx - w * zoom / 2, top = cy - h * zoom / 2;
  uint8_t *view = zoomed_view (rgb, w, h, cx, cy, zoom);
  double worst = 0;

  move_block (view, w, w / 2, h / 8, w / 5, h / 5, 60);

  for (size_t f = 0; f < sizeof formats / sizeof formats[0]; f++) {
    McvtCameraMotion *motion = mcvt_camera_motion_new ();
    McvtImage a, b;
    McvtHomography m;
    uint8_t *pa = test_convert_rgb (rgb, w, h, formats[f], &a);
    uint8_t *pb = test_convert_rgb (view, w, h, formats[f], &b);

    mcvt_camera_motion_start (motion, &a);
    CHECK (mcvt_camera_motion_step (motion, &b, &m) == 1);
    for (int i = 0; i < 9; i++) {
      double x = w * (0.1 + 0.4 * (i % 3)), y = h * (0.1 + 0.4 * (i / 3));
      double ex = (x - left) / zoom, ey = (y - top) / zoom;
      double z = mcvt_homography_apply (&m, &x, &y);
      double miss = hypot (x - ex, y - ey);
      worst = fmax (worst, miss);
      CHECK (miss < 0.3);
      CHECK_NEAR (z, 1 / zoom, 0.002);
    }
    /* The camera formats' gray is I420's Y plane, byte for byte (the
     * test's conversion gives all of them the same luma): the same fit. */
    if (formats[f] == MCVT_FORMAT_I420)
      i420 = m;
    if (formats[f] >= MCVT_FORMAT_YUY2)
      CHECK (memcmp (&m, &i420, sizeof m) == 0);
    mcvt_camera_motion_free (motion);
    free (pa);
    free (pb);
  }
  printf ("car14 frame 300 moved by (23.5, -14.25) and zoomed to 0.96, a block moved "
      "apart: points found within %.3f px in all nine formats\n", worst);
  free (view);
  free (rgb);
}

/* A homography with perspective: the point is mapped by the projection,
 * and the zoom is that of the mapping's derivative, as finite differences
 * give it. */
static void
test_homography_apply (void)
{
  const McvtHomography m = { { 0.97, 0.02, 12.0, -0.01, 1.01, -7.5, 2e-5, -3e-5, 1.0 } };
  const double points[][2] = { { 0, 0 }, { 640, 360 }, { 1279, 719 }, { 100, 600 } };

  for (int i = 0; i < 4; i++) {
    double x = points[i][0], y = points[i][1], h = 1e-3;
    double w = m.m[6] * x + m.m[7] * y + m.m[8];
    double ex = (m.m[0] * x + m.m[1] * y + m.m[2]) / w, ey = (m.m[3] * x + m.m[4] * y + m.m[5]) / w;
    double ax = x + h, ay = y, bx = x, by = y + h;
    double zoom = mcvt_homography_apply (&m, &x, &y);
    mcvt_homography_apply (&m, &ax, &ay);
    mcvt_homography_apply (&m, &bx, &by);
    double det = ((ax - x) * (by - y) - (ay - y) * (bx - x)) / (h * h);
    CHECK_NEAR (x, ex, 1e-9);
    CHECK_NEAR (y, ey, 1e-9);
    CHECK_NEAR (zoom, sqrt (det), 1e-5);
  }
}

/* Nothing to measure: before a start, on a uniform frame, on a frame of
 * another size. Each is no estimate and the identity. */
static void
test_no_estimate (void)
{
  const char *sequence = test_shared_path ("data/UAV123_10fps/car14");
  McvtCameraMotion *motion = mcvt_camera_motion_new ();
  McvtImage frame, blank, smaller;
  McvtHomography m;
  int w, h;
  uint8_t *rgb = test_load_rgb (test_frame_path (sequence, 300), &w, &h);
  uint8_t *gray = calloc ((size_t) 3 * w * h, 1);
  double x = 100, y = 50;

  CHECK (rgb != NULL && gray != NULL);
  if (!rgb || !gray)
    return;
  for (size_t i = 0; i < (size_t) 3 * w * h; i++)
    gray[i] = 128;
  mcvt_image_init_packed (&frame, MCVT_FORMAT_RGB, w, h, rgb, 3 * w);
  mcvt_image_init_packed (&blank, MCVT_FORMAT_RGB, w, h, gray, 3 * w);
  mcvt_image_init_packed (&smaller, MCVT_FORMAT_RGB, w / 2, h / 2, rgb, 3 * w);

  CHECK (mcvt_camera_motion_step (motion, &frame, &m) == 0);   /* nothing kept yet */
  CHECK (mcvt_homography_apply (&m, &x, &y) == 1 && x == 100 && y == 50);
  CHECK (mcvt_camera_motion_step (motion, &blank, &m) == 0);   /* frame -> blank */
  CHECK (mcvt_camera_motion_step (motion, &frame, &m) == 0);   /* no corners in the blank */
  CHECK (mcvt_camera_motion_step (motion, &smaller, &m) == 0); /* another size */
  CHECK (mcvt_camera_motion_step (motion, &smaller, &m) == 1); /* measured from it now */
  CHECK (mcvt_homography_apply (&m, &x, &y) > 0.99 && fabs (x - 100) < 0.1 && fabs (y - 50) < 0.1);
  mcvt_camera_motion_free (motion);
  free (gray);
  free (rgb);
}

int
main (void)
{
  test_homography_apply ();
  test_known_motion ();
  test_no_estimate ();
  return test_finish ();
}
