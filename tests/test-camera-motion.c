/* The camera's motion between frames: a real frame against a copy of itself
 * moved and zoomed by a known amount, in every pixel format; and no estimate
 * where there is nothing to measure. */
#include "camera-motion.h"
#include "patch.h"
#include "test-common.h"
#include "test-image-io.h"

#include <math.h>
#include <stdlib.h>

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

/* Points across the frame, mapped by the estimate, land where the view put
 * them, and the zoom is the view's. */
static void
test_known_motion (void)
{
  const McvtFormat formats[] = { MCVT_FORMAT_RGB, MCVT_FORMAT_BGR, MCVT_FORMAT_RGBX,
    MCVT_FORMAT_BGRX, MCVT_FORMAT_I420, MCVT_FORMAT_NV12 };
  const char *sequence = test_shared_path ("data/UAV123_10fps/car14");
  int w, h;
  uint8_t *rgb = test_load_rgb (test_frame_path (sequence, 300), &w, &h);

  CHECK (rgb != NULL);
  if (!rgb)
    return;
  /* the camera moved by (23.5, -14.25) pixels and zoomed out to 0.96 */
  double zoom = 1 / 0.96, cx = w / 2.0 + 23.5, cy = h / 2.0 - 14.25;
  double left = cx - w * zoom / 2, top = cy - h * zoom / 2;
  uint8_t *view = zoomed_view (rgb, w, h, cx, cy, zoom);
  double worst = 0;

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
      CHECK (miss < 1.0);
      CHECK_NEAR (z, 1 / zoom, 0.005);
    }
    mcvt_camera_motion_free (motion);
    free (pa);
    free (pb);
  }
  printf ("car14 frame 300 moved by (23.5, -14.25) and zoomed to 0.96: points found "
      "within %.2f px in all six formats\n", worst);
  free (view);
  free (rgb);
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
  test_known_motion ();
  test_no_estimate ();
  return test_finish ();
}
