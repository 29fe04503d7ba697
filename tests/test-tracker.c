/* The tracker object end to end: on a real sequence, in every pixel format,
 * twice the same, and refusing bad input with a clear error. */
#define _POSIX_C_SOURCE 200809L  /* mkstemp */
#include "mcvt.h"
#include "camera-motion.h"
#include "test-common.h"
#include "test-image-io.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static double
iou (const McvtBox *a, const double b[4])
{
  double ix = fmin (a->x + a->width, b[0] + b[2]) - fmax (a->x, b[0]);
  double iy = fmin (a->y + a->height, b[1] + b[3]) - fmax (a->y, b[1]);
  double inter = ix > 0 && iy > 0 ? ix * iy : 0;
  return inter / (a->width * a->height + b[2] * b[3] - inter);
}

static McvtVerify verify_mode = MCVT_VERIFY_OFF;  /* the correlation filters unless a test says */

static McvtTracker *
new_tracker (unsigned cues)
{
  McvtParams params;
  McvtError error = { 0 };
  McvtTracker *t;

  mcvt_params_init (&params);
  params.cues = cues;
  params.verify = verify_mode;
  t = mcvt_tracker_new (&params, &error);
  if (!t)
    fprintf (stderr, "mcvt_tracker_new: %s\n", error.message);
  return t;
}

/* Runs @frames frames of @sequence in @format, the boxes into @boxes
 * (frames entries). Returns the number of frames tracked. */
static int
run (const char *sequence, int frames, McvtFormat format, unsigned cues, McvtBox *boxes)
{
  McvtTracker *t = new_tracker (cues);
  McvtError error = { 0 };
  double gt[4];
  int done = 0;

  if (!t || test_groundtruth (sequence, 1, gt) != 0)
    return 0;
  for (int i = 1; i <= frames; i++) {
    int w, h;
    uint8_t *rgb = test_load_rgb (test_frame_path (sequence, i), &w, &h);
    McvtImage image;
    if (!rgb)
      break;
    uint8_t *pixels = test_convert_rgb (rgb, w, h, format, &image);
    McvtStatus status;
    if (i == 1) {
      McvtBox box = { gt[0], gt[1], gt[2], gt[3] };
      status = mcvt_tracker_init (t, &image, &box, &error);
      boxes[0] = box;
    } else {
      McvtResult result;
      status = mcvt_tracker_track (t, &image, &result, &error);
      boxes[i - 1] = result.box;
      CHECK (result.gate == MCVT_GATE_PASS || result.gate == MCVT_GATE_FAIL);
      CHECK (isfinite (result.islr[MCVT_CUE_HOG]) || !(cues & MCVT_CUE_BIT (MCVT_CUE_HOG)));
      if (status == MCVT_OK && verify_mode == MCVT_VERIFY_ALWAYS)
        CHECK (result.verified && isfinite (result.verify_score));
    }
    free (pixels);
    free (rgb);
    if (status != MCVT_OK) {
      fprintf (stderr, "frame %d: %s\n", i, error.message);
      break;
    }
    done = i;
  }
  mcvt_tracker_free (t);
  return done;
}

/* Deer (OTB100): a fast-moving, blurred head, to the last of its 71 frames. */
static void
test_real_sequence_ends_on_target (void)
{
  const char *deer = test_shared_path ("data/OTB100/Deer");
  char sequence[4096];
  McvtBox boxes[71], again[71];
  double last[4];

  snprintf (sequence, sizeof sequence, "%s", deer);
  CHECK (run (sequence, 71, MCVT_FORMAT_RGB, MCVT_CUES_ALL, boxes) == 71);
  CHECK (test_groundtruth (sequence, 71, last) == 0);
  printf ("Deer frame 71: IoU %.3f with the ground truth\n", iou (&boxes[70], last));
  CHECK (iou (&boxes[70], last) > 0.5);

  /* Deterministic: the same input gives the same boxes, bit for bit. */
  CHECK (run (sequence, 71, MCVT_FORMAT_RGB, MCVT_CUES_ALL, again) == 71);
  CHECK (memcmp (boxes, again, sizeof boxes) == 0);
}

/* Every pixel format tracks the first 20 frames of Deer: packed formats give
 * the RGB run exactly, YUV (a lossy conversion) stays on the target. */
static void
test_formats (void)
{
  const McvtFormat formats[] = { MCVT_FORMAT_BGR, MCVT_FORMAT_RGBX, MCVT_FORMAT_BGRX,
    MCVT_FORMAT_I420, MCVT_FORMAT_NV12 };
  char sequence[4096];
  McvtBox rgb[20], other[20];
  double gt[4];

  snprintf (sequence, sizeof sequence, "%s", test_shared_path ("data/OTB100/Deer"));
  CHECK (run (sequence, 20, MCVT_FORMAT_RGB, MCVT_CUES_ALL, rgb) == 20);
  CHECK (test_groundtruth (sequence, 20, gt) == 0);
  for (size_t k = 0; k < sizeof formats / sizeof formats[0]; k++) {
    CHECK (run (sequence, 20, formats[k], MCVT_CUES_ALL, other) == 20);
    if (formats[k] == MCVT_FORMAT_I420 || formats[k] == MCVT_FORMAT_NV12)
      CHECK (iou (&other[19], gt) > 0.5);
    else
      CHECK (memcmp (rgb, other, sizeof rgb) == 0);
  }
}

/* Each cue alone is the same tracker with a smaller mask. */
static void
test_single_cues (void)
{
  char sequence[4096];
  McvtBox boxes[10];

  snprintf (sequence, sizeof sequence, "%s", test_shared_path ("data/OTB100/Deer"));
  for (int c = 0; c < MCVT_N_CUES; c++)
    CHECK (run (sequence, 10, MCVT_FORMAT_RGB, MCVT_CUE_BIT (c), boxes) == 10);
}

static McvtStatus
init_on (int w, int h, McvtBox box, McvtError *error)
{
  uint8_t *pixels = calloc ((size_t) w * h, 3);
  McvtTracker *t = new_tracker (MCVT_CUES_ALL);
  McvtImage image;
  McvtStatus status;

  for (size_t i = 0; i < (size_t) w * h * 3; i++)
    pixels[i] = (uint8_t) ((i * 2654435761u) >> 24);  /* texture */
  mcvt_image_init_packed (&image, MCVT_FORMAT_RGB, w, h, pixels, w * 3);
  status = mcvt_tracker_init (t, &image, &box, error);
  if (status == MCVT_OK) {
    McvtResult result;
    status = mcvt_tracker_track (t, &image, &result, error);
    CHECK (status == MCVT_OK);
    CHECK (isfinite (result.box.x) && result.box.width > 0);
  }
  mcvt_tracker_free (t);
  free (pixels);
  return status;
}

static void
test_bad_input (void)
{
  McvtError error = { 0 };
  McvtTracker *t = new_tracker (MCVT_CUES_ALL);
  McvtResult result;
  uint8_t pixel[3] = { 0 };
  McvtImage tiny;

  CHECK (init_on (64, 48, (McvtBox) { 100, 100, 10, 10 }, &error) == MCVT_ERROR_INVALID_ARGUMENT);
  CHECK (strstr (error.message, "outside") != NULL);
  CHECK (init_on (64, 48, (McvtBox) { 10, 10, 0, 10 }, &error) == MCVT_ERROR_INVALID_ARGUMENT);
  CHECK (strstr (error.message, "smaller than one pixel") != NULL);
  CHECK (init_on (64, 48, (McvtBox) { NAN, 0, 5, 5 }, &error) == MCVT_ERROR_INVALID_ARGUMENT);
  /* Mostly outside (issue 15: 300,200,100,100 on 320x240 shrank to 4.5 px,
   * -30,-30,60,60 stayed frozen off the frame): refused, saying how much. */
  CHECK (init_on (320, 240, (McvtBox) { 300, 200, 100, 100 }, &error)
      == MCVT_ERROR_INVALID_ARGUMENT);
  CHECK (strstr (error.message, "mostly outside the 320x240 image (8 % of it inside") != NULL);
  CHECK (init_on (320, 240, (McvtBox) { -30, -30, 60, 60 }, &error)
      == MCVT_ERROR_INVALID_ARGUMENT);
  CHECK (strstr (error.message, "25 % of it inside") != NULL);

  /* Partly outside, at least half inside: cut to the frame. */
  McvtBox clipped;
  CHECK (mcvt_box_clip (&(McvtBox) { -5, -5, 20, 20 }, 64, 48, &clipped, &error) == MCVT_OK);
  CHECK (clipped.x == 0 && clipped.y == 0 && clipped.width == 15 && clipped.height == 15);
  CHECK (mcvt_box_clip (&(McvtBox) { 0, 0, 65, 20 }, 64, 48, &clipped, &error) == MCVT_OK);
  CHECK (clipped.width == 64 && clipped.height == 20);
  CHECK (mcvt_box_clip (&(McvtBox) { 10, 10, 20, 20 }, 64, 48, &clipped, &error) == MCVT_OK);
  CHECK (clipped.x == 10 && clipped.y == 10 && clipped.width == 20 && clipped.height == 20);
  /* Wholly inside: the box itself, even where (x + w) - x is not w in
   * doubles (found by fuzz/fuzz-init-box). */
  CHECK (mcvt_box_clip (&(McvtBox) { 7, 7, 7.8, 7.8 }, 1280, 720, &clipped, &error) == MCVT_OK);
  CHECK (clipped.x == 7 && clipped.y == 7 && clipped.width == 7.8 && clipped.height == 7.8);
  /* Cut on one side only: the other side keeps its value. */
  CHECK (mcvt_box_clip (&(McvtBox) { 7, -2, 7.8, 7.8 }, 1280, 720, &clipped, &error) == MCVT_OK);
  CHECK (clipped.x == 7 && clipped.width == 7.8 && clipped.y == 0);

  /* Such a box is fine; so are a box as large as the frame, a tiny box, and
   * a big frame. */
  CHECK (init_on (64, 48, (McvtBox) { -5, -5, 20, 20 }, &error) == MCVT_OK);
  CHECK (init_on (64, 48, (McvtBox) { 0, 0, 65, 20 }, &error) == MCVT_OK);
  CHECK (init_on (64, 48, (McvtBox) { 0, 0, 64, 48 }, &error) == MCVT_OK);
  CHECK (init_on (64, 48, (McvtBox) { 30, 20, 1, 1 }, &error) == MCVT_OK);
  CHECK (init_on (4000, 3000, (McvtBox) { 1800, 1400, 300, 200 }, &error) == MCVT_OK);
  CHECK (init_on (4000, 3000, (McvtBox) { 0, 0, 4000, 3000 }, &error) == MCVT_OK);

  /* 1x1 image: refused, clearly. */
  mcvt_image_init_packed (&tiny, MCVT_FORMAT_RGB, 1, 1, pixel, 3);
  CHECK (mcvt_tracker_init (t, &tiny, &(McvtBox) { 0, 0, 1, 1 }, &error) == MCVT_ERROR_INVALID_ARGUMENT);
  CHECK (strstr (error.message, "1x1") != NULL);
  /* track() before a successful init(). */
  CHECK (mcvt_tracker_track (t, &tiny, &result, &error) == MCVT_ERROR_NOT_INITIALISED);
  mcvt_tracker_free (t);
  mcvt_tracker_free (NULL);

  /* A threshold that is not a number would switch its rule off silently. */
  McvtParams params;
  mcvt_params_init (&params);
  params.hidden_score = NAN;
  CHECK (mcvt_tracker_new (&params, &error) == NULL);
  CHECK (error.code == MCVT_ERROR_INVALID_ARGUMENT && strstr (error.message, "hidden_score") != NULL);
}

static void
test_colornames_table_errors (void)
{
  McvtParams params;
  McvtError error = { 0 };
  char truncated[] = "/tmp/mcvt-test-cn-XXXXXX";
  int fd;

  mcvt_params_init (&params);
  params.colornames_path = "/nonexistent/colornames/w2crs.f32";
  CHECK (mcvt_tracker_new (&params, &error) == NULL);
  CHECK (strstr (error.message, params.colornames_path) != NULL);

  fd = mkstemp (truncated);
  CHECK (fd >= 0 && write (fd, "short", 5) == 5);
  close (fd);
  params.colornames_path = truncated;
  CHECK (mcvt_tracker_new (&params, &error) == NULL);
  CHECK (error.code == MCVT_ERROR_BAD_FILE);
  CHECK (strstr (error.message, truncated) != NULL);
  unlink (truncated);

  /* Without the CN cue the table is not read at all. */
  params.cues = MCVT_CUE_BIT (MCVT_CUE_HOG);
  McvtTracker *t = mcvt_tracker_new (&params, &error);
  CHECK (t != NULL);
  mcvt_tracker_free (t);
}

/* The full tracker, verifying every frame: the same boxes run after run,
 * and the network really ran. */
static void
test_verifier_deterministic (void)
{
  char sequence[4096];
  McvtBox boxes[15], again[15];

  snprintf (sequence, sizeof sequence, "%s", test_shared_path ("data/UAV123_10fps/car14"));
  verify_mode = MCVT_VERIFY_ALWAYS;
  CHECK (run (sequence, 15, MCVT_FORMAT_RGB, MCVT_CUES_ALL, boxes) == 15);
  CHECK (run (sequence, 15, MCVT_FORMAT_RGB, MCVT_CUES_ALL, again) == 15);
  CHECK (memcmp (boxes, again, sizeof boxes) == 0);
  verify_mode = MCVT_VERIFY_OFF;
}

/* Turns an RGB frame upside down: the target is gone from where it was. */
static void
flip_rows (uint8_t *rgb, int w, int h)
{
  for (int r = 0; r < h / 2; r++)
    for (int c = 0; c < 3 * w; c++) {
      uint8_t v = rgb[(size_t) r * 3 * w + c];
      rgb[(size_t) r * 3 * w + c] = rgb[(size_t) (h - 1 - r) * 3 * w + c];
      rgb[(size_t) (h - 1 - r) * 3 * w + c] = v;
    }
}

/* Frame @i of @sequence into @image as RGB, upside down when @flip. Returns
 * the pixels, to free after the image's last use; NULL when unreadable. */
static uint8_t *
load_frame (const char *sequence, int i, int flip, McvtImage *image)
{
  int w, h;
  uint8_t *rgb = test_load_rgb (test_frame_path (sequence, i), &w, &h);

  if (rgb && flip)
    flip_rows (rgb, w, h);
  if (rgb)
    mcvt_image_init_packed (image, MCVT_FORMAT_RGB, w, h, rgb, 3 * w);
  return rgb;
}

/* Frame @i of @sequence through @t: init on the ground-truth box on frame 1,
 * tracked into @result after (upside down when @flip). Returns 0, or -1 when
 * the frame cannot be read or the call fails. */
static int
step (McvtTracker *t, const char *sequence, int i, int flip, McvtResult *result)
{
  McvtError error = { 0 };
  McvtImage image;
  McvtStatus status;
  double gt[4];
  uint8_t *rgb = load_frame (sequence, i, flip, &image);

  if (!rgb)
    return -1;
  if (i == 1) {
    CHECK (test_groundtruth (sequence, 1, gt) == 0);
    McvtBox box = { gt[0], gt[1], gt[2], gt[3] };
    status = mcvt_tracker_init (t, &image, &box, &error);
  } else {
    status = mcvt_tracker_track (t, &image, result, &error);
  }
  free (rgb);
  if (status != MCVT_OK)
    fprintf (stderr, "%s frame %d: %s\n", sequence, i, error.message);
  CHECK (status == MCVT_OK);
  return status == MCVT_OK ? 0 : -1;
}

/* Where a lost track's @box of frame @from of @sequence is carried on frame
 * @to by the camera's motion between the two, measured on its own: the
 * centre mapped (and kept in the frame), the size zoomed. */
static McvtBox
carried_box (const char *sequence, int from, int to, McvtBox box)
{
  McvtCameraMotion *motion = mcvt_camera_motion_new ();
  McvtImage a, b;
  McvtHomography m;
  uint8_t *pa = load_frame (sequence, from, 0, &a), *pb = load_frame (sequence, to, 0, &b);
  double cx = box.x + box.width / 2, cy = box.y + box.height / 2, zoom = 1;

  if (motion && pa && pb) {
    mcvt_camera_motion_start (motion, &a);
    if (mcvt_camera_motion_step (motion, &b, &m))
      zoom = mcvt_homography_apply (&m, &cx, &cy);
    cx = fmin (fmax (cx, 0), b.width);
    cy = fmin (fmax (cy, 0), b.height);
  }
  box.width *= zoom;
  box.height *= zoom;
  box.x = cx - box.width / 2;
  box.y = cy - box.height / 2;
  mcvt_camera_motion_free (motion);
  free (pa);
  free (pb);
  return box;
}

static int
same_box (const McvtBox *a, const McvtBox *b)
{
  return fabs (a->x - b->x) < 1e-6 && fabs (a->y - b->y) < 1e-6
      && fabs (a->width - b->width) < 1e-6 && fabs (a->height - b->height) < 1e-6;
}

/* peak_ratio, which guards the corrections: near 1 while the filters follow
 * car14, well below once the frame under them is another scene (the frame
 * turned upside down: same size and colours, the target elsewhere). */
static void
test_peak_ratio (void)
{
  char sequence[4096];
  McvtTracker *t = new_tracker (MCVT_CUES_ALL);
  McvtResult result;

  snprintf (sequence, sizeof sequence, "%s", test_shared_path ("data/UAV123_10fps/car14"));
  CHECK (t != NULL);
  for (int i = 1; t && i <= 13 && step (t, sequence, i, i == 13, &result) == 0; i++) {
    if (i == 1)
      continue;
    if (i <= 4)
      CHECK (result.peak_ratio == 1.0);  /* too few frames to compare with */
    else if (i < 13)
      CHECK (result.peak_ratio > 0.9 && result.peak_ratio < 1.1);
    else {
      printf ("car14 peak_ratio: %.3f on a frame turned upside down\n", result.peak_ratio);
      CHECK (result.peak_ratio < 0.7);
    }
  }
  mcvt_tracker_free (t);
}

/* The stages up to the gate on one frame: @r holds the prediction. */
static void
staged_predict (McvtTracker *t, const McvtImage *image, McvtResult *r)
{
  McvtError error = { 0 };

  CHECK (mcvt_tracker_extract (t, image, r, &error) == MCVT_OK);
  mcvt_tracker_respond (t, r);
  mcvt_tracker_fuse (t, image, r);
  mcvt_tracker_gate (t, r);
}

/* One frame through the stages, with @verdict (NULL: none) given to finish. */
static McvtResult
staged_frame (McvtTracker *t, const McvtImage *image, const McvtVerdict *verdict)
{
  McvtError error = { 0 };
  McvtResult r;

  staged_predict (t, image, &r);
  CHECK (mcvt_tracker_finish (t, image, verdict, &r, &error) == MCVT_OK);
  return r;
}

/* The stages called one by one, the network run outside the tracker by a
 * McvtVerifier (as the GStreamer elements do), give the boxes of
 * mcvt_tracker_track() with its own verifier, bit for bit: car14, 20
 * frames, verification on every frame. A late verdict that would correct
 * moves the track by the correction's offset; one that passes does not. */
static void
test_stages_equal_track (void)
{
  char sequence[4096];
  McvtBox boxes[20], staged[20];
  McvtParams params;
  McvtError error = { 0 };
  McvtTracker *t;
  McvtVerifier *v;
  double gt[4];

  snprintf (sequence, sizeof sequence, "%s", test_shared_path ("data/UAV123_10fps/car14"));
  verify_mode = MCVT_VERIFY_ALWAYS;
  CHECK (run (sequence, 20, MCVT_FORMAT_RGB, MCVT_CUES_ALL, boxes) == 20);
  verify_mode = MCVT_VERIFY_OFF;

  mcvt_params_init (&params);
  params.verify = MCVT_VERIFY_ALWAYS;
  params.external_verifier = 1;
  t = mcvt_tracker_new (&params, &error);
  v = mcvt_verifier_new (&params, &error);
  CHECK (t && v && test_groundtruth (sequence, 1, gt) == 0);
  for (int i = 1; t && v && i <= 20; i++) {
    McvtImage image;
    McvtResult r;
    McvtVerdict verdict;
    uint8_t *rgb = load_frame (sequence, i, 0, &image);
    if (!rgb)
      break;
    if (i == 1) {
      McvtBox box = { gt[0], gt[1], gt[2], gt[3] };
      CHECK (mcvt_tracker_init (t, &image, &box, &error) == MCVT_OK);
      CHECK (mcvt_verifier_set_target (v, &image, &box, &error) == MCVT_OK);
      staged[0] = box;
    } else {
      staged_predict (t, &image, &r);
      CHECK (r.needs_verification);
      CHECK (mcvt_verifier_check (v, &image, &r.predicted, &verdict, &error) == MCVT_OK);
      CHECK (mcvt_tracker_finish (t, &image, &verdict, &r, &error) == MCVT_OK);
      staged[i - 1] = r.box;
      if (i == 20) {
        /* a verdict whose network box agrees with the prediction (within
         * one cell of its score map): nothing moves */
        const McvtBox *p = &verdict.predicted, *n = &verdict.tracked;
        int agrees = hypot (n->x + n->width / 2 - p->x - p->width / 2,
            n->y + n->height / 2 - p->y - p->height / 2) <= verdict.cell;
        CHECK (mcvt_tracker_apply_late_verdict (t, &image, &r, &verdict) == !agrees);
        /* one whose network box is 30 px right (and, for the verification-only
         * rules, fails with a strong candidate there on a frame whose peaks
         * dropped) */
        McvtResult dropped = r;
        McvtVerdict late = verdict;
        dropped.peak_ratio = 0.5;
        late.score = params.tau1 - 5;
        late.best_score = params.tau2 + 1;
        late.best_box = late.predicted;
        late.best_box.x += 30;
        late.tracked = late.best_box;
        late.tracked_score = params.hidden_score + 5;
        CHECK (mcvt_tracker_apply_late_verdict (t, &image, &dropped, &late) == 1);
        McvtResult next;
        staged_predict (t, &image, &next);
        /* the search now starts 30 px right, on the same frame: the filters
         * find the car again, 30 px back to the left of where they looked */
        printf ("late correction: searched 30 px right, the filters' peak %.1f px from the old box\n",
            fabs (next.predicted.x - r.box.x));
        CHECK (fabs (next.predicted.x - r.box.x) < 5);
        /* and the frames after it report the late verdict's confidence */
        CHECK (mcvt_tracker_finish (t, &image, NULL, &next, &error) == MCVT_OK);
        CHECK_NEAR (next.confidence, 1 / (1 + exp (-late.tracked_score)), 1e-12);
      }
    }
    free (rgb);
  }
  CHECK (memcmp (boxes, staged, sizeof boxes) == 0);
  mcvt_tracker_free (t);
  mcvt_verifier_free (v);
}

/* A verdict that finds the target nowhere (prediction below hidden_score, no
 * candidate at tau2) keeps the box where it was and the filters as they
 * were, and the target is lost from then on. On car14 with frame 11 turned
 * upside down (an occluder), five trackers:
 * - TOLD, told "hidden" on frame 11 and on frame 12 asked whatever the gate
 *   says, found there at tau2: it gives the box and the peaks, bit for bit,
 *   of SKIPPED, which never saw frame 11;
 * - KEPT, which learnt frame 11 with no verdict, gives other peaks;
 * - HELD, told "hidden" on frame 11 too and scored only tau1 on frame 12:
 *   the prediction is kept but the target stays lost, and on frame 13 (not
 *   checked: every lost_check_interval-th) the track is held at frame 12's
 *   box, carried by the camera's motion from frame 12 to 13.
 * - SEEN, told "hidden" on frame 11 too, scores below tau1 on frame 12 with
 *   a candidate at tau2 the peaks do not allow to correct with: the network
 *   sees the target, so the track is not held but follows the prediction.
 * A verdict with a candidate at tau2 is not "hidden", even when it does not
 * correct (SKIPPED on frame 13). */
/* Whether the frame's box is centred where the filters predicted it. */
static int
at_prediction (const McvtResult *r)
{
  return fabs (r->box.x + r->box.width / 2 - (r->predicted.x + r->predicted.width / 2)) < 1e-9
      && fabs (r->box.y + r->box.height / 2 - (r->predicted.y + r->predicted.height / 2)) < 1e-9;
}

static McvtResult
verdict_frame (McvtTracker *t, const McvtImage *image, double score, double best, int *asked)
{
  McvtError error = { 0 };
  McvtResult r;

  staged_predict (t, image, &r);
  *asked = r.needs_verification;
  McvtVerdict v = { .predicted = r.predicted, .score = score, .best_score = best,
    .best_box = r.predicted };
  v.best_box.x += 30;
  CHECK (mcvt_tracker_finish (t, image, &v, &r, &error) == MCVT_OK);
  return r;
}

static void
test_hidden_keeps_track (void)
{
  enum { TOLD, SKIPPED, KEPT, HELD, SEEN, N };
  char sequence[4096];
  McvtParams params;
  McvtError error = { 0 };
  McvtTracker *t[N];
  McvtBox before = { 0 };
  McvtResult after[N], r;
  double gt[4];
  int asked;

  snprintf (sequence, sizeof sequence, "%s", test_shared_path ("data/UAV123_10fps/car14"));
  mcvt_params_init (&params);
  params.verify = MCVT_VERIFY_GATED;
  params.network_interval = 0;  /* the verification-only mode's rules */
  params.external_verifier = 1;
  int made = 1;
  for (int k = 0; k < N; k++) {
    CHECK ((t[k] = mcvt_tracker_new (&params, &error)) != NULL);
    made &= t[k] != NULL;
  }
  CHECK (made && test_groundtruth (sequence, 1, gt) == 0);
  for (int i = 1; made && i <= 13; i++) {
    McvtImage image;
    uint8_t *rgb = load_frame (sequence, i, i == 11, &image);
    if (!rgb)
      break;
    if (i == 1) {
      McvtBox box = { gt[0], gt[1], gt[2], gt[3] };
      for (int k = 0; k < N; k++)
        CHECK (mcvt_tracker_init (t[k], &image, &box, &error) == MCVT_OK);
    } else if (i < 11) {
      for (int k = 0; k < N; k++)
        after[k] = staged_frame (t[k], &image, NULL);
      before = after[TOLD].box;
    } else if (i == 11) {
      const int told_hidden[] = { TOLD, HELD, SEEN };
      for (int j = 0; j < 3; j++) {
        int k = told_hidden[j];
        r = verdict_frame (t[k], &image, params.hidden_score - 1, params.tau2 - 1, &asked);
        CHECK (r.hidden && r.lost && r.verified && !r.corrected);
        CHECK (memcmp (&r.box, &before, sizeof before) == 0);
        /* The same verdict late (async) changes nothing. */
        CHECK (mcvt_tracker_apply_late_verdict (t[k], &image, &r, &(McvtVerdict) {
                .predicted = r.predicted, .score = params.hidden_score - 1,
                .best_score = params.tau2 - 1, .best_box = r.predicted }) == 0);
      }
      staged_frame (t[KEPT], &image, NULL);
    } else if (i == 12) {
      after[TOLD] = verdict_frame (t[TOLD], &image, params.tau2, params.tau2, &asked);
      CHECK (asked && !after[TOLD].lost && !after[TOLD].hidden);
      after[HELD] = verdict_frame (t[HELD], &image, params.tau1, params.tau1, &asked);
      CHECK (asked && after[HELD].lost && !after[HELD].hidden && !after[HELD].corrected);
      /* decided as any verified frame: the prediction's centre is kept */
      CHECK (at_prediction (&after[HELD]));
      CHECK (memcmp (&after[HELD].box, &before, sizeof before) != 0);
      /* a candidate at tau2 is the network seeing the target: not held,
       * decided as on any frame (the peaks forbid the correction here) */
      r = verdict_frame (t[SEEN], &image, params.hidden_score + 0.5, params.tau2 + 1, &asked);
      CHECK (asked && r.lost && !r.hidden && !r.corrected);
      CHECK (r.peak_ratio >= params.correct_peak_ratio);
      CHECK (at_prediction (&r));
      CHECK (memcmp (&r.box, &before, sizeof before) != 0);
      after[SKIPPED] = staged_frame (t[SKIPPED], &image, NULL);
      after[KEPT] = staged_frame (t[KEPT], &image, NULL);
    } else {
      r = staged_frame (t[HELD], &image, NULL);
      CHECK (!r.needs_verification);
      McvtBox carried = carried_box (sequence, 12, 13, after[HELD].box);
      CHECK (r.lost && !r.hidden && same_box (&r.box, &carried));
      CHECK (memcmp (&r.box, &after[HELD].box, sizeof r.box) != 0);
      /* A strong candidate the peaks do not allow to correct with: not hidden. */
      r = verdict_frame (t[SKIPPED], &image, params.hidden_score - 1, params.tau2 + 1, &asked);
      CHECK (r.peak_ratio >= params.correct_peak_ratio);
      CHECK (!r.hidden && !r.lost && !r.corrected);
    }
    free (rgb);
  }
  /* The peaks show the filters: equal only when they learnt the same frames. */
  printf ("car14 frame 12 after an upside-down frame 11, fHOG peak: %.6f told hidden, "
      "%.6f without frame 11, %.6f having learnt it\n", after[TOLD].peak[MCVT_CUE_HOG],
      after[SKIPPED].peak[MCVT_CUE_HOG], after[KEPT].peak[MCVT_CUE_HOG]);
  CHECK (memcmp (&after[TOLD].box, &after[SKIPPED].box, sizeof before) == 0);
  CHECK (memcmp (after[TOLD].peak, after[SKIPPED].peak, sizeof after[0].peak) == 0);
  CHECK (memcmp (after[KEPT].peak, after[SKIPPED].peak, sizeof after[0].peak) != 0);
  for (int k = 0; k < N; k++)
    mcvt_tracker_free (t[k]);
}

/* The full tracker through a full occlusion: on S0601 (UAVDT) a gantry sign
 * covers the car from frame 28 and the filters drift onto it; on a frame
 * the gate doubts the network finds the car nowhere (hidden: frame 45 with
 * these pixels), the filters do not learn it, the next doubted frame is
 * corrected, and the track is on the car from frame 51 on. (Without the
 * rule that frame is learnt and the track stays about 35 px off.) */
static void
test_occlusion_recovered (void)
{
  char sequence[4096];
  McvtParams params;
  McvtError error = { 0 };
  McvtTracker *t;
  double gt[4], error_px = NAN;
  int hidden = 0, on_target_after = 0;
  const int last = 60;

  snprintf (sequence, sizeof sequence, "%s", test_shared_path ("data/UAVDT/S0601"));
  mcvt_params_init (&params);
  params.verify = MCVT_VERIFY_GATED;
  params.network_interval = 0;  /* the verification-only mode's rules */
  t = mcvt_tracker_new (&params, &error);
  CHECK (t != NULL);
  for (int i = 1; t && i <= last; i++) {
    McvtResult r;
    if (step (t, sequence, i, 0, &r) != 0)
      break;
    if (i == 1)
      continue;
    hidden += r.hidden;
    CHECK (test_groundtruth (sequence, i, gt) == 0);
    error_px = hypot (r.box.x + r.box.width / 2 - (gt[0] + gt[2] / 2),
        r.box.y + r.box.height / 2 - (gt[1] + gt[3] / 2));
    if (i > 50)
      on_target_after += error_px <= 20;
  }
  printf ("S0601: %d frames found hidden, frames 51-%d within 20 px: %d\n", hidden, last,
      on_target_after);
  CHECK (hidden >= 1);
  CHECK (on_target_after == last - 50);
  mcvt_tracker_free (t);
}

/* The signed offset of periodic index @i on an axis of @n, as mcvt.h
 * documents it for the fused map (the test's own code, not the library's). */
static int
wrapped (int i, int n)
{
  int half = (n - 1) / 2;
  return i <= n - 1 - half ? i : i - n;
}

/* The first maximum of a row-major map. */
static int
argmax (const float *map, int n)
{
  int best = 0;
  for (int i = 1; i < n; i++)
    if (map[i] > map[best])
      best = i;
  return best;
}

/* mcvt_tracker_fused_map() on car14: NULL before a track's first fused
 * frame, then the map whose first maximum is result.fused_peak, at the
 * offset the box moved by: the shift is (column, row) offset times one
 * patch pixel, the same pixel size on every frame up to the scale. */
static void
test_fused_map (void)
{
  char sequence[4096];
  McvtTracker *t = new_tracker (MCVT_CUES_ALL);
  McvtError error = { 0 };
  McvtResult r;
  McvtBox previous = { 0 };
  double gt[4], previous_scale = 1.0, pixel = NAN;
  int w = -1, h = -1, w0 = 0, h0 = 0, moved = 0;

  snprintf (sequence, sizeof sequence, "%s", test_shared_path ("data/UAV123_10fps/car14"));
  CHECK (t && test_groundtruth (sequence, 1, gt) == 0);
  CHECK (mcvt_tracker_fused_map (t, &w, &h) == NULL && w == 0 && h == 0);
  for (int i = 1; t && i <= 15; i++) {
    int fw, fh;
    uint8_t *rgb = test_load_rgb (test_frame_path (sequence, i), &fw, &fh);
    McvtImage image;
    if (!rgb)
      break;
    mcvt_image_init_packed (&image, MCVT_FORMAT_RGB, fw, fh, rgb, 3 * fw);
    if (i == 1) {
      previous = (McvtBox) { gt[0], gt[1], gt[2], gt[3] };
      CHECK (mcvt_tracker_init (t, &image, &previous, &error) == MCVT_OK);
      CHECK (mcvt_tracker_fused_map (t, &w, &h) == NULL && w == 0 && h == 0);
      free (rgb);
      continue;
    }
    CHECK (mcvt_tracker_extract (t, &image, &r, &error) == MCVT_OK);
    mcvt_tracker_respond (t, &r);
    if (i == 2)  /* the responses exist, their fusion not yet */
      CHECK (mcvt_tracker_fused_map (t, NULL, NULL) == NULL);
    mcvt_tracker_fuse (t, &image, &r);

    const float *map = mcvt_tracker_fused_map (t, &w, &h);
    CHECK (map != NULL && w > 0 && h > 0);
    if (!map) {
      free (rgb);
      break;
    }
    if (i == 2)
      w0 = w, h0 = h;
    CHECK (w == w0 && h == h0);  /* sized once per track */
    int best = argmax (map, w * h);
    int dc = wrapped (best % w, w), dr = wrapped (best / w, h);
    double dx = (r.predicted.x + r.predicted.width / 2) - (previous.x + previous.width / 2);
    double dy = (r.predicted.y + r.predicted.height / 2) - (previous.y + previous.height / 2);
    CHECK (map[best] == (float) r.fused_peak && map[best] > 0);
    if (dc == 0)
      CHECK_NEAR (dx, 0, 1e-9);
    if (dr == 0)
      CHECK_NEAR (dy, 0, 1e-9);
    if (dc != 0 || dr != 0) {
      /* one patch pixel in frame pixels at scale 1 */
      double p = dc != 0 ? dx / dc / previous_scale : dy / dr / previous_scale;
      CHECK (p >= 1.0 - 1e-9);  /* the patch is sampled at most at frame resolution */
      CHECK_NEAR (dx, dc * p * previous_scale, 1e-6);
      CHECK_NEAR (dy, dr * p * previous_scale, 1e-6);
      if (!isnan (pixel))
        CHECK_NEAR (p, pixel, 1e-6 * pixel);
      pixel = p;
      moved++;
    }
    mcvt_tracker_gate (t, &r);
    CHECK (mcvt_tracker_finish (t, &image, NULL, &r, &error) == MCVT_OK);
    CHECK (mcvt_tracker_fused_map (t, NULL, NULL) == map);  /* finish leaves it */
    previous = r.box;
    previous_scale = r.scale;
    if (i == 15) {  /* a new track: nothing fused on it yet */
      CHECK (mcvt_tracker_init (t, &image, &r.box, &error) == MCVT_OK);
      CHECK (mcvt_tracker_fused_map (t, &w, &h) == NULL && w == 0 && h == 0);
    }
    free (rgb);
  }
  printf ("car14: the fused peak moved the box on %d of 14 frames, %.3f px per patch pixel\n",
      moved, pixel);
  CHECK (moved >= 5);  /* the car moves: the offsets were really checked */
  mcvt_tracker_free (t);
}

static void
test_missing_model (void)
{
  McvtParams params;
  McvtError error = { 0 };

  mcvt_params_init (&params);
  params.verify = MCVT_VERIFY_GATED;
  params.backbone_path = "/nonexistent/models/backbone.onnx";
  CHECK (mcvt_tracker_new (&params, &error) == NULL);
  CHECK (strstr (error.message, params.backbone_path) != NULL);
  params.backbone_path = NULL;
  params.head_path = test_assets_path ("colornames/w2crs.f32");  /* not a network */
  CHECK (mcvt_tracker_new (&params, &error) == NULL);
  CHECK (error.code == MCVT_ERROR_BAD_FILE);
  CHECK (strstr (error.message, "w2crs.f32") != NULL);
  /* Off: no network is loaded, so a bad path does not matter. */
  params.verify = MCVT_VERIFY_OFF;
  McvtTracker *t = mcvt_tracker_new (&params, &error);
  CHECK (t != NULL);
  mcvt_tracker_free (t);
}

/* wakeboard10 (UAV123@10fps) starts as a 10 x 9 pixel target and grows to
 * 36 x 49. The scale filter follows it when the target's scale sample is
 * sampled up to 5 cells across (the default); with fDSST's own rule (the
 * sample at the target's size: 2 x 2 fHOG cells) the box shrinks instead. */
static double
final_scale (const char *sequence, int frames, int min_cells)
{
  McvtParams params;
  McvtError error = { 0 };
  McvtResult result = { 0 };
  McvtTracker *t;

  mcvt_params_init (&params);
  params.scale_model_min_cells = min_cells;
  t = mcvt_tracker_new (&params, &error);
  CHECK (t != NULL);
  for (int i = 1; t && i <= frames && step (t, sequence, i, 0, &result) == 0; i++)
    ;
  mcvt_tracker_free (t);
  return result.scale;
}

static void
test_small_target_scale (void)
{
  char sequence[4096];
  McvtParams params;
  McvtError error = { 0 };

  snprintf (sequence, sizeof sequence, "%s", test_shared_path ("data/UAV123_10fps/wakeboard10"));
  double sampled_up = final_scale (sequence, 157, 5), own_size = final_scale (sequence, 157, 2);
  printf ("wakeboard10 frame 157: scale %.2f with 5 cells, %.2f with 2 (truth about 4)\n",
      sampled_up, own_size);
  CHECK (sampled_up > 1.5);
  CHECK (own_size < 1.0);

  mcvt_params_init (&params);
  params.scale_model_min_cells = 1;
  CHECK (mcvt_tracker_new (&params, &error) == NULL);
  CHECK (strstr (error.message, "scale_model_min_cells 1") != NULL);
}

/* car14's car leaves the frame at the top on frame 274 and is out of view
 * until frame 299 (its ground truth is NaN); the camera meanwhile tilts up
 * and zooms out, and the car comes back 370 px from where it left, at half
 * its size. The full tracker, with its own network:
 * - finds it hidden within a few frames and reports it lost through frame
 *   298: the empty road is never taken for the car (the moving track's box
 *   on it used to score up to 2.7, above tau1);
 * - looks on the frame after the loss began and then on every
 *   lost_check_interval-th; on the others, and on those where the network
 *   sees the car neither in the prediction (tau1) nor in a candidate
 *   (tau2), the box is held where the camera's motion carries it;
 * - finds the car again after frame 298 and stays on it (centre within
 *   20 px) to frame 350, the "on the target again after the
 *   occlusion". */
static void
test_out_of_view_found_again (void)
{
  char sequence[4096];
  McvtParams params;
  McvtError error = { 0 };
  McvtTracker *t;
  McvtBox previous = { 0 };
  int first_lost = 0, lost = 0, checks = 0, held = 0, found = 0, on_target = 0, scored = 0;

  snprintf (sequence, sizeof sequence, "%s", test_shared_path ("data/UAV123_10fps/car14"));
  mcvt_params_init (&params);
  params.verify = MCVT_VERIFY_GATED;
  params.network_interval = 0;  /* the verification-only mode's rules */
  t = mcvt_tracker_new (&params, &error);
  CHECK (t != NULL);
  for (int i = 1; t && i <= 350; i++) {
    McvtResult r = { 0 };
    double gt[4];
    if (step (t, sequence, i, 0, &r) != 0)
      break;
    if (first_lost && !found) {
      /* the frame after the loss began, then every k-th; held are the
       * others and those where the network saw nothing sure */
      CHECK (r.verified == ((i - first_lost - 1) % params.lost_check_interval == 0));
      if (!r.verified || (r.verify_score < params.tau1 && r.correct_score < params.tau2)) {
        McvtBox carried = carried_box (sequence, i - 1, i, previous);
        CHECK (same_box (&r.box, &carried));
        held += r.verified;
      }
    }
    previous = r.box;
    if (i == 1)
      continue;
    if (!first_lost && r.lost)
      first_lost = i;
    if (first_lost && !found && i <= 298)
      lost += r.lost;
    if (first_lost && !found && !r.lost) {
      found = i;
      CHECK (r.corrected);
    }
    if (found && test_groundtruth (sequence, i, gt) == 0 && !isnan (gt[0])) {
      double ex = r.box.x + r.box.width / 2 - gt[0] - gt[2] / 2;
      double ey = r.box.y + r.box.height / 2 - gt[1] - gt[3] / 2;
      on_target += hypot (ex, ey) <= 20;
      scored++;
    }
    checks += first_lost && !found && r.verified;
  }
  mcvt_tracker_free (t);
  printf ("car14: lost from frame %d, %d of the %d frames to 298 lost, %d checked (%d of "
      "them held); found again on frame %d, on the car on %d of the %d frames from there "
      "to 350\n", first_lost, lost, 298 - first_lost + 1, checks, held, found, on_target,
      scored);
  CHECK (first_lost >= 274 && first_lost <= 280);
  CHECK (lost == 298 - first_lost + 1);
  CHECK (held > 0);  /* the checked frames held, not only those between */
  CHECK (found > 298 && found <= 330);
  CHECK (scored > 0 && on_target >= 0.95 * scored);
}

/* The network tracking on a schedule (McvtParams.network_interval): on
 * boat5, which the filters alone lose (their box drifts off the boat), the
 * network on a fraction of the frames keeps the box on it. It runs on frame
 * 2 and never waits more than network_interval frames. */
static void
test_network_tracks (void)
{
  char sequence[4096];
  McvtParams params;
  McvtError error = { 0 };
  McvtTracker *t, *cf;
  const int last = 120;
  int on_target = 0, cf_on_target = 0, verified = 0, gap = 0, longest_gap = 0;

  snprintf (sequence, sizeof sequence, "%s", test_shared_path ("data/UAV123_10fps/boat5"));
  mcvt_params_init (&params);
  CHECK (params.network_interval > 1);
  params.network_interval = 4;
  params.verify = MCVT_VERIFY_GATED;
  t = mcvt_tracker_new (&params, &error);
  params.verify = MCVT_VERIFY_OFF;
  cf = mcvt_tracker_new (&params, &error);
  CHECK (t != NULL && cf != NULL);
  for (int i = 1; t && cf && i <= last; i++) {
    McvtResult r, rc;
    double gt[4];
    if (step (t, sequence, i, 0, &r) != 0 || step (cf, sequence, i, 0, &rc) != 0)
      break;
    if (i == 1)
      continue;
    CHECK (test_groundtruth (sequence, i, gt) == 0);
    on_target += hypot (r.box.x + r.box.width / 2 - gt[0] - gt[2] / 2,
        r.box.y + r.box.height / 2 - gt[1] - gt[3] / 2) <= 20;
    cf_on_target += hypot (rc.box.x + rc.box.width / 2 - gt[0] - gt[2] / 2,
        rc.box.y + rc.box.height / 2 - gt[1] - gt[3] / 2) <= 20;
    if (i == 2)
      CHECK (r.verified);
    verified += r.verified;
    gap = r.verified ? 0 : gap + 1;
    longest_gap = gap > longest_gap ? gap : longest_gap;
    CHECK (r.confidence >= 0 && r.confidence <= 1);
  }
  printf ("boat5 frames 2-%d: within 20 px on %d (filters alone %d); the network on %d "
      "frames, at most %d frames apart\n", last, on_target, cf_on_target, verified,
      longest_gap + 1);
  CHECK (on_target >= 0.95 * (last - 1));
  CHECK (cf_on_target < 0.5 * (last - 1));
  CHECK (verified < 0.6 * (last - 1));
  CHECK (longest_gap + 1 <= params.network_interval);
  mcvt_tracker_free (t);
  mcvt_tracker_free (cf);
}

/* How many frames @sequence has (numbered from 1). */
static int
sequence_frames (const char *sequence)
{
  int n = 0;

  for (FILE *f; (f = fopen (test_frame_path (sequence, n + 1), "rb")) != NULL; n++)
    fclose (f);
  return n;
}

/* After each frame where the network's box and the filters' prediction
 * disagreed (the frames it corrected), the network checks the next frame.
 * On wakeboard7 the filters drift by more than a cell many times between
 * the network's runs (12 to 20 corrections at intervals 4 and 8 on x86-64;
 * on boat5, the filters learning only on the network's frames, never), so
 * the rule is seen at work whatever the machine's rounding. */
static void
test_checks_after_corrections (void)
{
  char sequence[4096];
  McvtParams params;
  McvtError error = { 0 };
  const int intervals[2] = { 4, 8 };

  snprintf (sequence, sizeof sequence, "%s", test_shared_path ("data/UAV123_10fps/wakeboard7"));
  mcvt_params_init (&params);
  params.verify = MCVT_VERIFY_GATED;
  for (int k = 0; k < 2; k++) {
    params.network_interval = intervals[k];
    McvtTracker *t = mcvt_tracker_new (&params, &error);
    const int frames = sequence_frames (sequence);
    int corrections = 0, checked_after = 0;
    int after_correction = 0;
    CHECK (t != NULL);
    for (int i = 1; t && i <= frames; i++) {
      McvtResult r;
      if (step (t, sequence, i, 0, &r) != 0)
        break;
      if (i == 1)
        continue;
      if (after_correction)
        checked_after += r.verified;
      /* a correction on the last frame has no next frame to be checked on */
      after_correction = r.corrected;
      corrections += r.corrected && i < frames;
    }
    printf ("wakeboard7 (%d frames) at network-interval %d: %d corrections, each followed by "
        "a check: %d\n", frames, intervals[k], corrections, checked_after);
    CHECK (frames == 67);
    CHECK (corrections > 0);
    CHECK (checked_after == corrections);
    mcvt_tracker_free (t);
  }
}

/* The largest distance between the centres of @a's and @b's first @n
 * boxes, and the largest ratio of their widths (>= 1). */
static void
box_distance (const McvtBox *a, const McvtBox *b, int n, double *centre, double *size)
{
  *centre = 0;
  *size = 1;
  for (int i = 0; i < n; i++) {
    double d = hypot (a[i].x + a[i].width / 2 - b[i].x - b[i].width / 2,
        a[i].y + a[i].height / 2 - b[i].y - b[i].height / 2);
    double r = a[i].width > b[i].width ? a[i].width / b[i].width : b[i].width / a[i].width;
    *centre = fmax (*centre, d);
    *size = fmax (*size, r);
  }
}

/* The camera formats on boat5 (UAV123, 1280 x 720): YUY2 and UYVY, which
 * keep more chroma than I420, give boxes close to I420's (the same pixels
 * but the chroma of odd rows); UYVY is YUY2 in another byte order, the same
 * boxes bit for bit. GRAY8 keeps the luma only: Colour-Names then sees
 * shades of grey, and its boxes may drift further from I420's. */
static void
test_camera_formats (void)
{
  enum { N = 30 };
  char sequence[4096];
  McvtBox i420[N], yuy2[N], uyvy[N], gray8[N];
  double centre, size, gray_centre, gray_size, gt[4];

  snprintf (sequence, sizeof sequence, "%s", test_shared_path ("data/UAV123_10fps/boat5"));
  CHECK (run (sequence, N, MCVT_FORMAT_I420, MCVT_CUES_ALL, i420) == N);
  CHECK (run (sequence, N, MCVT_FORMAT_YUY2, MCVT_CUES_ALL, yuy2) == N);
  CHECK (run (sequence, N, MCVT_FORMAT_UYVY, MCVT_CUES_ALL, uyvy) == N);
  CHECK (run (sequence, N, MCVT_FORMAT_GRAY8, MCVT_CUES_ALL, gray8) == N);
  box_distance (i420, yuy2, N, &centre, &size);
  box_distance (i420, gray8, N, &gray_centre, &gray_size);
  CHECK (test_groundtruth (sequence, N, gt) == 0);
  printf ("boat5 frames 1-%d against I420: YUY2 centres at most %.2f px apart, widths "
      "within %.4f; GRAY8 %.2f px, %.4f; IoU with the ground truth on frame %d: I420 %.3f, "
      "YUY2 %.3f, GRAY8 %.3f\n", N, centre, size, gray_centre, gray_size, N, iou (&i420[N - 1], gt),
      iou (&yuy2[N - 1], gt), iou (&gray8[N - 1], gt));
  CHECK (memcmp (yuy2, uyvy, sizeof yuy2) == 0);
  /* Measured: YUY2 0.00 px and one scale step (1.02), GRAY8 4.5 px and
   * two steps, on a boat of 188 x 130 px; the bounds leave room for a
   * step more. */
  CHECK (centre <= 2 && size <= 1.02 * 1.02 + 1e-9);
  CHECK (gray_centre <= 10 && gray_size <= 1.02 * 1.02 * 1.02 + 1e-9);
  CHECK (iou (&yuy2[N - 1], gt) > 0.5 && iou (&gray8[N - 1], gt) > 0.5);
}

int
main (void)
{
  test_real_sequence_ends_on_target ();
  test_formats ();
  test_camera_formats ();
  test_single_cues ();
  test_bad_input ();
  test_colornames_table_errors ();
  test_verifier_deterministic ();
  test_peak_ratio ();
  test_stages_equal_track ();
  test_hidden_keeps_track ();
  test_occlusion_recovered ();
  test_fused_map ();
  test_missing_model ();
  test_small_target_scale ();
  test_out_of_view_found_again ();
  test_network_tracks ();
  test_checks_after_corrections ();
  return test_finish ();
}
