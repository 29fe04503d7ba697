/* The Siamese verifier on real frames: the true box outscores displaced and
 * far boxes, a displaced prediction is corrected back onto the target and
 * tracked back by NanoTrack's own step, bad
 * model files are refused with the path in the message, two evaluations are
 * identical, and every pixel format scores alike. */
#include "siamese.h"
#include "test-common.h"
#include "test-image-io.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define CAR14 "data/UAV123_10fps/car14"
#define DEER "data/OTB100/Deer"

/* A frame of a sequence, decoded to packed RGB. */
typedef struct {
  uint8_t *rgb;
  McvtImage image;
  McvtBox truth;
} Frame;

static int
load_frame (const char *sequence, int index, Frame *f)
{
  const char *dir = test_shared_path (sequence);
  char path[4096];
  double gt[4];
  int w, h;

  snprintf (path, sizeof path, "%s", dir);
  f->rgb = test_load_rgb (test_frame_path (path, index), &w, &h);
  if (!f->rgb || test_groundtruth (path, index, gt) != 0) {
    fprintf (stderr, "cannot read frame %d of %s\n", index, path);
    free (f->rgb);
    f->rgb = NULL;
    return -1;
  }
  mcvt_image_init_packed (&f->image, MCVT_FORMAT_RGB, w, h, f->rgb, 3 * w);
  f->truth = (McvtBox) { gt[0], gt[1], gt[2], gt[3] };
  return 0;
}


static McvtSiamese *
new_siamese (void)
{
  McvtError error = { 0 };
  McvtSiamese *s = mcvt_siamese_new (NULL, NULL, 1, &error);
  if (!s)
    fprintf (stderr, "mcvt_siamese_new: %s\n", error.message);
  CHECK (s != NULL);
  return s;
}

/* The template from frame 1 of @sequence. */
static int
set_template (McvtSiamese *s, const char *sequence)
{
  McvtError error = { 0 };
  Frame first;
  int ok;

  if (load_frame (sequence, 1, &first) != 0)
    return -1;
  ok = mcvt_siamese_set_template (s, &first.image, &first.truth, &error) == MCVT_OK;
  if (!ok)
    fprintf (stderr, "set_template: %s\n", error.message);
  CHECK (ok);
  free (first.rgb);
  return ok ? 0 : -1;
}

static double
evaluate_score (McvtSiamese *s, const McvtImage *image, const McvtBox *box)
{
  McvtSiameseVerdict v;
  McvtError error = { 0 };
  if (mcvt_siamese_evaluate (s, image, box, &v, &error) != MCVT_OK) {
    fprintf (stderr, "evaluate: %s\n", error.message);
    CHECK (0);
    return NAN;
  }
  return v.score;
}

/* A box of the target's size in the frame corner farthest from it. */
static McvtBox
far_box (const McvtBox *t, const McvtImage *image)
{
  McvtBox b = *t;
  b.x = t->x + t->width / 2 < image->width / 2.0 ? image->width - t->width - 10 : 10;
  b.y = t->y + t->height / 2 < image->height / 2.0 ? image->height - t->height - 10 : 10;
  return b;
}

/* 1. The true box scores clearly higher than the same box moved by half
 * its size (each diagonal) and than a far box. */
static void
test_verification (McvtSiamese *s, const char *sequence, int index)
{
  static const int dx[4] = { 1, -1, -1, 1 }, dy[4] = { 1, 1, -1, -1 };
  const double margin = 3.0;  /* logits */
  Frame f;

  if (set_template (s, sequence) != 0 || load_frame (sequence, index, &f) != 0) {
    CHECK (0);
    return;
  }
  double truth = evaluate_score (s, &f.image, &f.truth);
  McvtBox far = far_box (&f.truth, &f.image);
  double far_score = evaluate_score (s, &f.image, &far);
  double worst_displaced = -INFINITY;
  for (int k = 0; k < 4; k++) {
    McvtBox d = f.truth;
    d.x += dx[k] * d.width / 2;
    d.y += dy[k] * d.height / 2;
    worst_displaced = fmax (worst_displaced, evaluate_score (s, &f.image, &d));
  }
  printf ("%s frame %d: score true %.2f, displaced by half (best of 4) %.2f, far %.2f\n",
      sequence, index, truth, worst_displaced, far_score);
  CHECK (truth > 0);
  CHECK (truth > worst_displaced + margin);
  CHECK (truth > far_score + margin);
  free (f.rgb);
}

/* 2. Predictions displaced by half the target size in eight directions
 * come back within 20 px of the true centre. */
static void
test_correction (McvtSiamese *s, const char *sequence, const int *frames, int n_frames)
{
  static const int dx[8] = { 1, 0, -1, -1, -1, 0, 1, 1 }, dy[8] = { 1, 1, 1, 0, -1, -1, -1, 0 };
  double worst = 0, before = INFINITY;
  McvtError error = { 0 };

  if (set_template (s, sequence) != 0) {
    CHECK (0);
    return;
  }
  for (int i = 0; i < n_frames; i++) {
    Frame f;
    if (load_frame (sequence, frames[i], &f) != 0) {
      CHECK (0);
      continue;
    }
    double tx = f.truth.x + f.truth.width / 2, ty = f.truth.y + f.truth.height / 2;
    for (int k = 0; k < 8; k++) {
      McvtBox p = f.truth;
      McvtSiameseVerdict v;
      p.x += dx[k] * p.width / 2;
      p.y += dy[k] * p.height / 2;
      before = fmin (before, hypot (p.x + p.width / 2 - tx, p.y + p.height / 2 - ty));
      if (mcvt_siamese_evaluate (s, &f.image, &p, &v, &error) != MCVT_OK) {
        fprintf (stderr, "evaluate: %s\n", error.message);
        CHECK (0);
        continue;
      }
      double err = hypot (v.best_box.x + v.best_box.width / 2 - tx,
          v.best_box.y + v.best_box.height / 2 - ty);
      if (err > 20)
        fprintf (stderr, "%s frame %d direction (%d, %d): corrected %.1f px from the truth\n",
            sequence, frames[i], dx[k], dy[k], err);
      CHECK (err <= 20);
      CHECK (v.best_score >= v.score);
      CHECK (v.best_box.width == p.width && v.best_box.height == p.height);
      worst = fmax (worst, err);
    }
    free (f.rgb);
  }
  printf ("%s: %d predictions %.0f+ px off corrected to at most %.1f px\n",
      sequence, 8 * n_frames, before, worst);
}

/* 2b. NanoTrack's own step: from a box displaced by half the target size
 * and 1.3 times too large, the tracked box comes back within a quarter of
 * the target's size of the true centre, no larger than it started, its
 * logit the target's; from a far box the best cell of the map scores at
 * least 3 lower.
 * The step looks over the whole map, the correction region only near the
 * prediction. */
static void
test_tracking_step (McvtSiamese *s, const char *sequence, const int *frames, int n_frames)
{
  McvtError error = { 0 };

  if (set_template (s, sequence) != 0) {
    CHECK (0);
    return;
  }
  for (int i = 0; i < n_frames; i++) {
    Frame f;
    McvtSiameseVerdict v, far;
    if (load_frame (sequence, frames[i], &f) != 0) {
      CHECK (0);
      continue;
    }
    McvtBox p = f.truth;
    p.width *= 1.3;
    p.height *= 1.3;
    p.x += f.truth.width / 2 - (p.width - f.truth.width) / 2;
    p.y -= f.truth.height / 2 + (p.height - f.truth.height) / 2;
    McvtBox far_from = far_box (&f.truth, &f.image);
    if (mcvt_siamese_evaluate (s, &f.image, &p, &v, &error) != MCVT_OK
        || mcvt_siamese_evaluate (s, &f.image, &far_from, &far, &error) != MCVT_OK) {
      fprintf (stderr, "evaluate: %s\n", error.message);
      CHECK (0);
      free (f.rgb);
      continue;
    }
    double size = sqrt (f.truth.width * f.truth.height);
    double err = hypot (v.track_box.x + v.track_box.width / 2 - f.truth.x - f.truth.width / 2,
        v.track_box.y + v.track_box.height / 2 - f.truth.y - f.truth.height / 2);
    double area = v.track_box.width * v.track_box.height;
    printf ("%s frame %d: tracked %.1f px from the truth (target %.0f px), area %.2f of the "
        "truth's (start 1.69), logit %.2f; from a far box %.2f\n", sequence, frames[i], err,
        size, area / (f.truth.width * f.truth.height), v.track_score, far.track_score);
    CHECK (err <= size / 4);
    CHECK (area <= p.width * p.height && v.track_box.width >= 0.9 * f.truth.width);
    CHECK (v.track_score > 4);
    CHECK (far.track_score < v.track_score - 3);
    free (f.rgb);
  }
}

static void
expect_load_error (const char *backbone, const char *head, McvtStatus code, const char *named)
{
  McvtError error = { 0 };
  McvtSiamese *s = mcvt_siamese_new (backbone, head, 1, &error);

  CHECK (s == NULL);
  CHECK (error.code == code);
  CHECK (strstr (error.message, named) != NULL);
  printf ("  refused: %s\n", error.message);
  mcvt_siamese_free (s);
}

/* A backbone and a head of different NanoTrack releases: refused, the
 * message naming both files. v2's backbone with v3's head fails in OpenCV
 * (its convolutions take 96 channels, the features have 48); v3's backbone
 * with v2's head would run, as a grouped convolution, unless the pairing is
 * checked. v3's own pair still loads. */
static void
test_mismatched_pair (const char *v2_backbone, const char *v2_head)
{
  const char *suffix = strstr (v2_head, "_ocv46") ? "_ocv46" : "";
  char v3_backbone[4096], v3_head[4096], name[256];
  McvtError error = { 0 };

  snprintf (name, sizeof name, "models/nanotrackv3/nanotrack_head%s.onnx", suffix);
  snprintf (v3_head, sizeof v3_head, "%s", test_assets_path (name));
  snprintf (v3_backbone, sizeof v3_backbone, "%s",
      test_assets_path ("models/nanotrackv3/nanotrack_backbone.onnx"));

  printf ("mismatched NanoTrack releases:\n");
  const char *pairs[2][2] = { { v2_backbone, v3_head }, { v3_backbone, v2_head } };
  for (int i = 0; i < 2; i++) {
    McvtSiamese *s = mcvt_siamese_new (pairs[i][0], pairs[i][1], 1, &error);
    CHECK (s == NULL);
    CHECK (error.code == MCVT_ERROR_BAD_FILE);
    CHECK (strstr (error.message, pairs[i][0]) != NULL);
    CHECK (strstr (error.message, pairs[i][1]) != NULL);
    CHECK (strstr (error.message, "not a pair") != NULL);
    printf ("  refused: %s\n", error.message);
    mcvt_siamese_free (s);
  }
  McvtSiamese *v3 = mcvt_siamese_new (v3_backbone, v3_head, 1, &error);
  if (!v3)
    fprintf (stderr, "v3 pair: %s\n", error.message);
  CHECK (v3 != NULL);
  mcvt_siamese_free (v3);
}

/* 3. Missing and wrong model files. */
static void
test_bad_models (void)
{
  char backbone[4096], head[4096], table[4096], missing[4096];

  snprintf (backbone, sizeof backbone, "%s", mcvt_default_model_path (mcvt_siamese_default_backbone ()));
  snprintf (head, sizeof head, "%s", mcvt_default_model_path (mcvt_siamese_default_head ()));
  snprintf (table, sizeof table, "%s", test_assets_path ("colornames/w2crs.f32"));
  snprintf (missing, sizeof missing, "%s", test_assets_path ("models/none/missing.onnx"));

  CHECK (strcmp (backbone, test_assets_path ("models/nanotrackv2/nanotrack_backbone_sim.onnx")) == 0);
  /* two paths of one call stay apart */
  const char *a = mcvt_default_model_path ("a.onnx"), *b = mcvt_default_model_path ("b.onnx");
  CHECK (strstr (a, "/models/a.onnx") != NULL && strstr (b, "/models/b.onnx") != NULL);

  printf ("bad model files:\n");
  expect_load_error (missing, head, MCVT_ERROR_IO, missing);
  expect_load_error (backbone, missing, MCVT_ERROR_IO, missing);
  expect_load_error (head, head, MCVT_ERROR_BAD_FILE, head);        /* head as backbone */
  expect_load_error (backbone, backbone, MCVT_ERROR_BAD_FILE, backbone); /* backbone as head */
  expect_load_error (table, head, MCVT_ERROR_BAD_FILE, table);      /* not ONNX */
  expect_load_error (backbone, table, MCVT_ERROR_BAD_FILE, table);
  if (strstr (head, "_ocv46")) {
    /* the original head, which OpenCV before 4.7 cannot parse */
    char original[4096];
    snprintf (original, sizeof original, "%s",
        test_assets_path ("models/nanotrackv2/nanotrack_head_sim.onnx"));
    expect_load_error (backbone, original, MCVT_ERROR_BAD_FILE, original);
  }
  test_mismatched_pair (backbone, head);
}

/* Refusals of bad calls. */
static void
test_bad_calls (McvtSiamese *fresh, const McvtImage *image, const McvtBox *box)
{
  McvtError error = { 0 };
  McvtSiameseVerdict v;
  McvtBox empty = { 10, 10, 0, 5 }, outside = { -500, -500, 20, 20 };
  int size = -1;

  CHECK (mcvt_siamese_evaluate (fresh, image, box, &v, &error) == MCVT_ERROR_NOT_INITIALISED);
  CHECK (mcvt_siamese_score_map (fresh, &size) == NULL && size == 0);
  CHECK (mcvt_siamese_cell_position (fresh, 0, 0, NULL, NULL) == -1);
  CHECK (mcvt_siamese_set_template (fresh, NULL, box, &error) == MCVT_ERROR_INVALID_ARGUMENT);
  CHECK (mcvt_siamese_set_template (fresh, image, &empty, &error) == MCVT_ERROR_INVALID_ARGUMENT);
  CHECK (mcvt_siamese_set_template (fresh, image, &outside, &error) == MCVT_ERROR_INVALID_ARGUMENT);
  CHECK (mcvt_siamese_set_template (NULL, image, box, &error) == MCVT_ERROR_INVALID_ARGUMENT);
  CHECK (mcvt_siamese_new (NULL, NULL, -1, &error) == NULL);
  mcvt_siamese_free (NULL);
}

/* 4. Evaluating twice, and on a second object, gives the same verdict and
 * map, byte for byte; the map and cell accessors agree with the verdict. */
static void
test_determinism (McvtSiamese *s, McvtSiamese *other, const Frame *f)
{
  McvtSiameseVerdict v1, v2, v3;
  McvtError error = { 0 };
  McvtBox p = f->truth;
  float map1[32 * 32];
  int size = 0;
  double x, y;

  p.x += p.width / 2;
  memset (&v1, 0xff, sizeof v1);
  memset (&v2, 0x00, sizeof v2);
  CHECK (mcvt_siamese_evaluate (s, &f->image, &p, &v1, &error) == MCVT_OK);
  const float *map = mcvt_siamese_score_map (s, &size);
  CHECK (map != NULL && size == v1.map_size && size >= 1 && size <= 32);
  if (!map || size < 1 || size > 32)
    return;
  memcpy (map1, map, sizeof (float) * size * size);
  CHECK (mcvt_siamese_evaluate (s, &f->image, &p, &v2, &error) == MCVT_OK);
  CHECK (v1.ms > 0 && v2.ms > 0);
  v1.ms = v2.ms = 0;
  CHECK (memcmp (&v1, &v2, sizeof v1) == 0);
  CHECK (memcmp (map1, mcvt_siamese_score_map (s, NULL), sizeof (float) * size * size) == 0);
  memset (&v3, 0x55, sizeof v3);
  CHECK (set_template (other, CAR14) == 0);
  CHECK (mcvt_siamese_evaluate (other, &f->image, &p, &v3, &error) == MCVT_OK);
  v3.ms = 0;
  CHECK (memcmp (&v1, &v3, sizeof v1) == 0);
  CHECK (memcmp (map1, mcvt_siamese_score_map (other, NULL), sizeof (float) * size * size) == 0);

  /* a prediction below a pixel (a target of a few pixels, shrunk) is
   * evaluated; one of no area, or of a side too small to crop, is refused */
  McvtBox speck = { p.x + p.width / 2, p.y + p.height / 2, 0.4, 0.7 }, flat = speck;
  flat.height = 0;
  CHECK (mcvt_siamese_evaluate (other, &f->image, &speck, &v3, &error) == MCVT_OK);
  CHECK (isfinite (v3.track_score) && v3.track_box.width > 0 && v3.track_box.height > 0);
  CHECK (mcvt_siamese_evaluate (other, &f->image, &flat, &v3, &error) == MCVT_ERROR_INVALID_ARGUMENT);
  CHECK (strstr (error.message, "smaller than 0.001 pixels") != NULL);
  flat.height = 1e-200;
  CHECK (mcvt_siamese_evaluate (other, &f->image, &flat, &v3, &error) == MCVT_ERROR_INVALID_ARGUMENT);

  int c = size / 2;
  CHECK (size == 16);
  CHECK (map1[c * size + c] == (float) v1.score);
  CHECK (map1[v1.best_row * size + v1.best_col] == (float) v1.best_score);
  CHECK (mcvt_siamese_cell_position (s, c, c, &x, &y) == 1);
  CHECK_NEAR (x, p.x + p.width / 2, 1e-9);
  CHECK_NEAR (y, p.y + p.height / 2, 1e-9);
  CHECK (mcvt_siamese_cell_position (s, v1.best_row, v1.best_col, NULL, NULL) == 1);
  CHECK (mcvt_siamese_cell_position (s, 0, 0, NULL, NULL) == 0);  /* corner: outside the region */
  CHECK (mcvt_siamese_cell_position (s, size, 0, NULL, NULL) == -1);
  int candidates = 0;
  for (int i = 0; i < size; i++)
    for (int j = 0; j < size; j++)
      candidates += mcvt_siamese_cell_position (s, i, j, NULL, NULL) == 1;
  printf ("score map %dx%d, %d correction candidates\n", size, size, candidates);
  CHECK (candidates >= 9);
}

/* 5. Every pixel format gives the score of RGB: packed formats exactly, YUV
 * (chroma at half resolution) within a small tolerance. GRAY8 is not among
 * them: a gray frame against the colour template scores what a different
 * picture scores. */
static void
test_formats (McvtSiamese *s, const char *sequence, int index)
{
  static const McvtFormat formats[] = { MCVT_FORMAT_BGR, MCVT_FORMAT_RGBX, MCVT_FORMAT_BGRX,
    MCVT_FORMAT_I420, MCVT_FORMAT_NV12, MCVT_FORMAT_YUY2, MCVT_FORMAT_UYVY };
  static const char *const names[] = { "BGR", "RGBX", "BGRX", "I420", "NV12", "YUY2", "UYVY" };
  Frame f;

  if (set_template (s, sequence) != 0 || load_frame (sequence, index, &f) != 0) {
    CHECK (0);
    return;
  }
  McvtBox displaced = f.truth;
  displaced.x += displaced.width / 2;
  double rgb_true = evaluate_score (s, &f.image, &f.truth);
  double rgb_displaced = evaluate_score (s, &f.image, &displaced);
  printf ("%s frame %d by format (true / displaced): RGB %.3f / %.3f", sequence, index,
      rgb_true, rgb_displaced);
  for (size_t i = 0; i < sizeof formats / sizeof formats[0]; i++) {
    McvtImage image;
    uint8_t *pixels = test_convert_rgb (f.rgb, f.image.width, f.image.height, formats[i], &image);
    double t = evaluate_score (s, &image, &f.truth), d = evaluate_score (s, &image, &displaced);
    int yuv = formats[i] != MCVT_FORMAT_BGR && formats[i] != MCVT_FORMAT_RGBX
        && formats[i] != MCVT_FORMAT_BGRX;
    printf (", %s %.3f / %.3f", names[i], t, d);
    if (yuv) {
      CHECK_NEAR (t, rgb_true, 0.5);
      CHECK_NEAR (d, rgb_displaced, 0.5);
    } else {
      CHECK (t == rgb_true && d == rgb_displaced);
    }
    free (pixels);
  }
  printf ("\n");
  free (f.rgb);
}

/* Time per evaluation over 50 car14 frames, one thread (printed only). */
static void
time_evaluations (McvtSiamese *s)
{
  double network = 0, wall = 0;
  int n = 0;

  if (set_template (s, CAR14) != 0)
    return;
  for (int i = 2; i <= 51; i++) {
    Frame f;
    McvtSiameseVerdict v;
    McvtError error = { 0 };
    struct timespec t0, t1;
    if (load_frame (CAR14, i, &f) != 0)
      continue;
    clock_gettime (CLOCK_MONOTONIC, &t0);
    McvtStatus status = mcvt_siamese_evaluate (s, &f.image, &f.truth, &v, &error);
    clock_gettime (CLOCK_MONOTONIC, &t1);
    CHECK (status == MCVT_OK);
    network += v.ms;
    wall += (t1.tv_sec - t0.tv_sec) * 1e3 + (t1.tv_nsec - t0.tv_nsec) * 1e-6;
    n++;
    free (f.rgb);
  }
  if (n)
    printf ("%d evaluations on car14: %.1f ms each (%.1f ms in the network)\n", n, wall / n,
        network / n);
}

int
main (void)
{
  static const int car14_frames[] = { 2, 20, 40 }, deer_frames[] = { 5, 10, 30 };
  McvtSiamese *s = new_siamese (), *fresh = new_siamese ();
  Frame f;

  test_bad_models ();
  if (!s || !fresh)
    return test_finish ();
  if (load_frame (CAR14, 2, &f) == 0) {
    test_bad_calls (fresh, &f.image, &f.truth);
    set_template (s, CAR14);
    test_determinism (s, fresh, &f);
    free (f.rgb);
  }
  test_verification (s, CAR14, 2);
  test_verification (s, DEER, 10);
  test_correction (s, CAR14, car14_frames, 3);
  test_correction (s, DEER, deer_frames, 3);
  test_tracking_step (s, CAR14, car14_frames, 3);
  test_tracking_step (s, DEER, deer_frames, 3);
  test_formats (s, CAR14, 2);
  test_formats (s, DEER, 10);
  time_evaluations (s);
  mcvt_siamese_free (fresh);
  mcvt_siamese_free (s);
  return test_finish ();
}
