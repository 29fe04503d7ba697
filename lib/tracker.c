/* The MCVT tracker object: per frame, the three cue filters respond on one
 * search patch, their softmax-normalised responses are fused by product, the
 * ISLR gate judges the responses, the Siamese network verifies a doubtful
 * prediction and corrects it when verification fails, the scale filter picks
 * the size, and every filter learns at the final position (spec steps 1-9). */
#include "mcvt.h"
#include "camera-motion.h"
#include "colornames.h"
#include "error.h"
#include "fft.h"
#include "fhog.h"
#include "fusion.h"
#include "gate.h"
#include "gray.h"
#include "image.h"
#include "islr.h"
#include "patch.h"
#include "response.h"
#include "scale-filter.h"
#include "translation-filter.h"
#include "update-rate.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define TWO_PI 6.28318530717958647692
#define MIN_IMAGE_SIDE 8   /* two cells: less leaves fHOG nothing to normalise */
#define PEAK_HISTORY 10   /* frames whose peaks make the reference of peak_ratio */
#define MIN_CELLS 8        /* smallest search grid side, so tiny targets keep context */

struct _McvtTracker {
  McvtParams params;
  char colornames_path[4096];
  McvtColorNames *colornames;
  McvtVerifier *verifier;          /* NULL when verification is off or external */
  int initialised;
  int fused_valid;                 /* fused holds the track's last fused map (mcvt_tracker_fused_map) */
  int doubtful;                    /* the gate failed and no verification has passed since */
  int lost;                        /* a verdict found the target hidden and none has found it since */
  int lost_frames;                 /* frames since the loss began (the checks' rhythm) */
  int unlearnt_frames;             /* frames since the filters last learnt (the update's rate) */
  int unchecked_frames;            /* frames since the network last gave a verdict */
  int interval;                    /* the network's interval now: 1 after a disagreement, doubling up to network_interval */
  double confidence;               /* the probability of the network's last logit (1 at init) */
  McvtCameraMotion *camera;        /* the camera's motion since the last frame of a loss */
  double peak_history[MCVT_N_CUES][PEAK_HISTORY]; /* each cue's last response peaks ... */
  int n_peaks;                     /* ... how many were recorded since init */

  /* where the target is: centre and size in frame pixels */
  double cx, cy;
  double search_cx, search_cy;     /* the centre this frame's search started from */
  double base_width, base_height;  /* size at init */
  double scale;                    /* current size / base size */
  double aspect;                   /* (width / height) / (base width / base height): the network's */
  double min_scale, max_scale;

  /* the search patch: patch_width x patch_height pixels, rows x cols cells;
   * one patch pixel covers patch_step * scale frame pixels */
  double patch_step;
  int patch_width, patch_height, rows, cols;

  int n_cues;
  McvtCue cues[MCVT_N_CUES];
  McvtTranslationFilter filters[MCVT_N_CUES];
  float *features[MCVT_N_CUES];    /* dims x rows x cols per cue ... */
  double features_key[3];          /* ... sampled at this centre and scale */
  float *responses[MCVT_N_CUES];   /* patch_height x patch_width per cue */
  McvtScaleFilter scale_filter;

  float *window;                   /* rows x cols Hann window */
  float complex *label_spectrum;   /* rows x cols */
  float complex *cell_spectrum;    /* rows x cols */
  float complex *pixel_spectrum;   /* patch_height x patch_width */
  float *fused;                    /* patch_height x patch_width; the label's scratch during init */
  float *patch;                    /* patch_height x patch_width x 3 */
  void *patch_scratch, *fhog_scratch;
};

static int
cue_dims (McvtCue cue)
{
  static const int dims[MCVT_N_CUES] = { MCVT_FHOG_CHANNELS, 1, MCVT_CN_CHANNELS };
  return dims[cue];
}

static int
cue_compressed_dims (const McvtParams *p, McvtCue cue)
{
  if (cue == MCVT_CUE_HOG)
    return p->hog_compressed_dims;
  if (cue == MCVT_CUE_CN)
    return p->cn_compressed_dims;
  return 1;
}

static McvtStatus
check_params (const McvtParams *p, McvtError *error)
{
  if (!(p->cues & MCVT_CUES_ALL) || (p->cues & ~MCVT_CUES_ALL))
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT,
        "cues mask 0x%x must enable at least one of hog, gray, cn and nothing else", p->cues);
  if (p->cell_size < 1 || p->padding < 0 || p->lambda <= 0 || p->learning_rate <= 0
      || p->learning_rate > 1 || p->max_patch_area < 64 || p->scale_step <= 1
      || p->output_sigma_factor <= 0 || p->scale_sigma_factor <= 0
      || p->scale_model_max_area < 4 || p->scale_model_min_cells < 2)
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT,
        "parameter out of range (cell_size %d, padding %g, lambda %g, learning_rate %g, "
        "max_patch_area %g, scale_step %g, scale_model_min_cells %d)", p->cell_size,
        p->padding, p->lambda, p->learning_rate, p->max_patch_area, p->scale_step,
        p->scale_model_min_cells);
  if ((unsigned) p->verify > MCVT_VERIFY_ALWAYS || (unsigned) p->fusion > MCVT_FUSION_SOFTMAX
      || (unsigned) p->islr_form > MCVT_ISLR_ROW_COLUMN || p->dnn_threads < 0)
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT,
        "parameter out of range (verify %d, fusion %d, islr_form %d, dnn_threads %d)",
        (int) p->verify, (int) p->fusion, (int) p->islr_form, p->dnn_threads);
  if (p->lost_check_interval < 1)
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT,
        "lost_check_interval %d must be 1 (every frame) or more", p->lost_check_interval);
  if (isnan (p->tau1) || isnan (p->tau2) || isnan (p->hidden_score))
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT,
        "the verdict thresholds must be numbers (tau1 %g, tau2 %g, hidden_score %g)",
        p->tau1, p->tau2, p->hidden_score);
  if (p->hog_compressed_dims < 1 || p->hog_compressed_dims > MCVT_FHOG_CHANNELS
      || p->cn_compressed_dims < 1 || p->cn_compressed_dims > MCVT_CN_CHANNELS)
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT,
        "compressed dimensions: hog %d must be 1..%d, cn %d must be 1..%d",
        p->hog_compressed_dims, MCVT_FHOG_CHANNELS, p->cn_compressed_dims, MCVT_CN_CHANNELS);
  return MCVT_OK;
}

McvtTracker *
mcvt_tracker_new (const McvtParams *params, McvtError *error)
{
  McvtTracker *t;
  McvtParams defaults;

  if (!params) {
    mcvt_params_init (&defaults);
    params = &defaults;
  }
  if (check_params (params, error) != MCVT_OK)
    return NULL;
  t = calloc (1, sizeof *t);
  if (!t || !(t->camera = mcvt_camera_motion_new ())) {
    free (t);
    mcvt_set_error (error, MCVT_ERROR_NO_MEMORY, "out of memory for the tracker");
    return NULL;
  }
  t->params = *params;
  for (int c = 0; c < MCVT_N_CUES; c++)
    if (params->cues & MCVT_CUE_BIT (c))
      t->cues[t->n_cues++] = (McvtCue) c;

  if (params->cues & MCVT_CUE_BIT (MCVT_CUE_CN)) {
    const char *path = params->colornames_path ? params->colornames_path
        : mcvt_default_colornames_path ();
    snprintf (t->colornames_path, sizeof t->colornames_path, "%s", path);
    t->colornames = mcvt_colornames_load (t->colornames_path, error);
    if (!t->colornames) {
      mcvt_tracker_free (t);
      return NULL;
    }
  }
  /* The copy must not point into the caller's memory. */
  t->params.colornames_path = t->colornames ? t->colornames_path : NULL;
  t->params.backbone_path = t->params.head_path = NULL;
  if (params->verify != MCVT_VERIFY_OFF && !params->external_verifier) {
    t->verifier = mcvt_verifier_new (params, error);
    if (!t->verifier) {
      mcvt_tracker_free (t);
      return NULL;
    }
    /* The copy names the files it loaded (owned by the verifier). */
    t->params.backbone_path = mcvt_verifier_backbone_path (t->verifier);
    t->params.head_path = mcvt_verifier_head_path (t->verifier);
  }
  return t;
}

static void
free_buffers (McvtTracker *t)
{
  for (int k = 0; k < t->n_cues; k++) {
    mcvt_translation_filter_clear (&t->filters[k]);
    free (t->features[k]);
    free (t->responses[k]);
    t->features[k] = t->responses[k] = NULL;
  }
  mcvt_scale_filter_clear (&t->scale_filter);
  free (t->window);
  free (t->label_spectrum);
  free (t->cell_spectrum);
  free (t->pixel_spectrum);
  free (t->fused);
  free (t->patch);
  free (t->patch_scratch);
  free (t->fhog_scratch);
  t->window = t->fused = t->patch = NULL;
  t->label_spectrum = t->cell_spectrum = t->pixel_spectrum = NULL;
  t->patch_scratch = t->fhog_scratch = NULL;
  t->initialised = 0;
  t->fused_valid = 0;
}

void
mcvt_tracker_free (McvtTracker *t)
{
  if (!t)
    return;
  free_buffers (t);
  mcvt_colornames_free (t->colornames);
  mcvt_verifier_free (t->verifier);
  mcvt_camera_motion_free (t->camera);
  free (t);
}

const McvtParams *
mcvt_tracker_get_params (const McvtTracker *t)
{
  return &t->params;
}

/* The map is the tracker's own buffer, not a copy: reading it costs nothing
 * and allocates nothing per frame. Before a frame of the track is fused the
 * buffer holds the Gaussian label (init's scratch), hence the flag. */
const float *
mcvt_tracker_fused_map (const McvtTracker *t, int *width, int *height)
{
  int valid = t && t->fused_valid;

  if (width)
    *width = valid ? t->patch_width : 0;
  if (height)
    *height = valid ? t->patch_height : 0;
  return valid ? t->fused : NULL;
}

/* ---------------------------------------------------------------- checks */

static McvtStatus
check_image (const McvtImage *im, McvtError *error)
{
  McvtStatus status = mcvt_image_check (im, error);

  if (status != MCVT_OK)
    return status;
  if (im->width < MIN_IMAGE_SIDE || im->height < MIN_IMAGE_SIDE)
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT,
        "image %dx%d is too small: the tracker needs at least %dx%d pixels",
        im->width, im->height, MIN_IMAGE_SIDE, MIN_IMAGE_SIDE);
  return MCVT_OK;
}

/* -------------------------------------------------------------- geometry */

/* Cells along one side of the search patch: the padded target at patch
 * resolution, at least MIN_CELLS, rounded up to a size the FFT likes. */
static int
grid_side (double padded_frame_pixels, double patch_step, int cell)
{
  int cells = (int) floor (padded_frame_pixels / patch_step / cell);
  return mcvt_fft_good_size (cells < MIN_CELLS ? MIN_CELLS : cells);
}

static void
set_geometry (McvtTracker *t, const McvtImage *im, const McvtBox *box)
{
  const McvtParams *p = &t->params;
  double padded_w = floor (box->width * (1 + p->padding));
  double padded_h = floor (box->height * (1 + p->padding));
  double area = padded_w * padded_h;

  t->base_width = box->width;
  t->base_height = box->height;
  t->cx = t->search_cx = box->x + box->width / 2;
  t->cy = t->search_cy = box->y + box->height / 2;
  t->scale = 1.0;
  t->aspect = 1.0;
  t->patch_step = area > p->max_patch_area ? sqrt (area / p->max_patch_area) : 1.0;
  t->cols = grid_side (padded_w, t->patch_step, p->cell_size);
  t->rows = grid_side (padded_h, t->patch_step, p->cell_size);
  t->patch_width = t->cols * p->cell_size;
  t->patch_height = t->rows * p->cell_size;

  /* fDSST's limits: the patch keeps at least 5 pixels, the target fits the
   * frame; both on the grid of scale steps. */
  double log_step = log (p->scale_step);
  double smallest = fmin (t->patch_width, t->patch_height) * t->patch_step;
  t->min_scale = pow (p->scale_step, ceil (log (5.0 / smallest) / log_step));
  t->max_scale = pow (p->scale_step, floor (log (fmin (im->width / box->width,
              im->height / box->height)) / log_step));
}

/* The Hann window and the spectrum of the Gaussian label, centred at (0, 0)
 * of the periodic grid. */
static void
init_window_and_label (McvtTracker *t)
{
  const McvtParams *p = &t->params;
  int rows = t->rows, cols = t->cols;
  double target_cells = sqrt (t->base_width * t->base_height) / t->patch_step / p->cell_size;
  double sigma = target_cells * p->output_sigma_factor;
  float *label = t->fused;  /* free until the first frame is tracked */

  for (int r = 0; r < rows; r++) {
    double wr = 0.5 * (1 - cos (TWO_PI * r / (rows - 1)));
    double dr = mcvt_wrapped_offset (r, rows);
    for (int c = 0; c < cols; c++) {
      double wc = 0.5 * (1 - cos (TWO_PI * c / (cols - 1)));
      double dc = mcvt_wrapped_offset (c, cols);
      t->window[r * cols + c] = (float) (wr * wc);
      label[r * cols + c] = (float) exp (-0.5 * (dr * dr + dc * dc) / (sigma * sigma));
    }
  }
  mcvt_fft2_forward (label, rows, cols, (float *) t->label_spectrum);
}

static McvtStatus
alloc_buffers (McvtTracker *t, McvtError *error)
{
  size_t cells = (size_t) t->rows * t->cols;
  size_t pixels = (size_t) t->patch_width * t->patch_height;
  McvtStatus status;

  for (int k = 0; k < t->n_cues; k++) {
    int dims = cue_dims (t->cues[k]);
    status = mcvt_translation_filter_init (&t->filters[k], t->rows, t->cols, dims,
        cue_compressed_dims (&t->params, t->cues[k]), error);
    if (status != MCVT_OK)
      return status;
    t->features[k] = malloc (sizeof (float) * dims * cells);
    t->responses[k] = malloc (sizeof (float) * pixels);
    if (!t->features[k] || !t->responses[k])
      return mcvt_set_error (error, MCVT_ERROR_NO_MEMORY, "out of memory for the cue buffers");
  }
  t->window = malloc (sizeof (float) * cells);
  t->label_spectrum = malloc (sizeof (float complex) * cells);
  t->cell_spectrum = malloc (sizeof (float complex) * cells);
  t->pixel_spectrum = malloc (sizeof (float complex) * pixels);
  t->fused = malloc (sizeof (float) * (pixels > cells ? pixels : cells));
  t->patch = malloc (sizeof (float) * 3 * pixels);
  t->patch_scratch = malloc (mcvt_sample_patch_scratch_size (t->patch_width, t->patch_height));
  t->fhog_scratch = malloc (mcvt_fhog_scratch_size (t->patch_width, t->patch_height,
          t->params.cell_size));
  if (!t->window || !t->label_spectrum || !t->cell_spectrum || !t->pixel_spectrum
      || !t->fused || !t->patch || !t->patch_scratch || !t->fhog_scratch)
    return mcvt_set_error (error, MCVT_ERROR_NO_MEMORY, "out of memory for the tracker buffers");
  return mcvt_scale_filter_init (&t->scale_filter, &t->params, t->base_width,
      t->base_height, error);
}

/* -------------------------------------------------------------- per frame */

/* Samples the search patch at the current centre and scale and computes the
 * features of every enabled cue. When the target neither moved nor changed
 * size, training would sample what detection just sampled in the same frame:
 * @reuse keeps those features. */
static void
extract_features (McvtTracker *t, const McvtImage *im, int reuse)
{
  int cell = t->params.cell_size;
  double extent = t->patch_step * t->scale;
  double key[3] = { t->cx, t->cy, t->scale };

  if (reuse && memcmp (key, t->features_key, sizeof key) == 0)
    return;
  memcpy (t->features_key, key, sizeof key);

  mcvt_sample_patch (im, t->cx, t->cy, t->patch_width * extent,
      t->patch_height * extent, t->patch_width, t->patch_height, t->patch,
      t->patch_scratch);
  for (int k = 0; k < t->n_cues; k++) {
    switch (t->cues[k]) {
      case MCVT_CUE_HOG:
        mcvt_fhog (t->patch, t->patch_width, t->patch_height, 3, cell,
            t->features[k], t->fhog_scratch);
        break;
      case MCVT_CUE_GRAY:
        mcvt_gray_cells (t->patch, t->patch_width, t->patch_height, cell, t->features[k]);
        break;
      case MCVT_CUE_CN:
        mcvt_cn_cells (t->colornames, t->patch, t->patch_width, t->patch_height,
            cell, t->features[k]);
        break;
      default:
        break;
    }
  }
}

static void
train (McvtTracker *t, const McvtImage *im, double learning_rate)
{
  extract_features (t, im, t->initialised);
  for (int k = 0; k < t->n_cues; k++)
    mcvt_translation_filter_train (&t->filters[k], t->features[k], t->window,
        t->label_spectrum, learning_rate);
  mcvt_scale_filter_train (&t->scale_filter, im, t->cx, t->cy,
      t->base_width * t->scale, t->base_height * t->scale, learning_rate);
}

/* Each cue's response at pixel resolution, its peak and its ISLR. */
static void
respond (McvtTracker *t, McvtResult *result)
{
  for (int k = 0; k < t->n_cues; k++) {
    McvtCue cue = t->cues[k];
    McvtPeak peak;

    mcvt_translation_filter_respond (&t->filters[k], t->features[k], t->window,
        t->params.lambda, t->cell_spectrum);
    mcvt_spectrum_resize (t->cell_spectrum, t->rows, t->cols, t->pixel_spectrum,
        t->patch_height, t->patch_width);
    mcvt_fft2_inverse ((float *) t->pixel_spectrum, t->patch_height,
        t->patch_width, t->responses[k]);
    peak = mcvt_map_peak (t->responses[k], t->patch_height, t->patch_width);
    result->peak[cue] = peak.value;
    result->islr[cue] = mcvt_islr (t->responses[k], t->patch_height, t->patch_width,
        peak, t->params.islr_form, NULL);
  }
}

/* Each cue's peak against the mean of its last PEAK_HISTORY peaks: a drop
 * says the filters match the patch worse than they used to. 1 until three
 * frames were seen. While the target is lost the peaks are not recorded:
 * they are the background's, against which the peaks never drop, so the
 * guard of corrections (correct_peak_ratio) would forbid moving onto the
 * target when it comes back; against the target's own, they drop. */
static void
rate_peaks (McvtTracker *t, McvtResult *result)
{
  int n = t->n_peaks < PEAK_HISTORY ? t->n_peaks : PEAK_HISTORY;
  double sum = 0;

  for (int k = 0; k < t->n_cues; k++) {
    double peak = result->peak[t->cues[k]], mean = 0;
    for (int i = 0; i < n; i++)
      mean += t->peak_history[k][i];
    sum += n >= 3 ? peak / (mean / n) : 1.0;
    if (!t->lost)
      t->peak_history[k][t->n_peaks % PEAK_HISTORY] = peak;
  }
  t->n_peaks += !t->lost;
  result->peak_ratio = sum / t->n_cues;
}

static double
clamp (double v, double lo, double hi)
{
  return v < lo ? lo : (v > hi ? hi : v);
}

static void
move_to (McvtTracker *t, const McvtImage *im, double cx, double cy)
{
  t->cx = clamp (cx, 0, im->width);
  t->cy = clamp (cy, 0, im->height);
}

/* Moves the centre to the fused map's peak. */
static void
fuse_and_move (McvtTracker *t, const McvtImage *im, McvtResult *result)
{
  size_t n = (size_t) t->patch_width * t->patch_height;
  size_t best = mcvt_fuse ((const float *const *) t->responses, t->n_cues, n,
      t->params.fusion, t->fused);
  int row = (int) (best / t->patch_width), col = (int) (best % t->patch_width);
  double step = t->patch_step * t->scale;

  t->search_cx = t->cx;
  t->search_cy = t->cy;
  result->fused_peak = t->fused[best];
  t->fused_valid = 1;
  t->cx = clamp (t->cx + mcvt_wrapped_offset (col, t->patch_width) * step, 0, im->width);
  t->cy = clamp (t->cy + mcvt_wrapped_offset (row, t->patch_height) * step, 0, im->height);
}

static void
fill_box (const McvtTracker *t, McvtResult *result)
{
  double a = sqrt (t->aspect);
  double w = t->base_width * t->scale * a, h = t->base_height * t->scale / a;
  result->box.x = t->cx - w / 2;
  result->box.y = t->cy - h / 2;
  result->box.width = w;
  result->box.height = h;
  result->scale = t->scale;
  result->cues = t->params.cues;
}

/* Whether the network should check this frame: the gate failed, or (sticky
 * doubt) failed on a frame since the last passed verification. While the
 * target is lost the gate judges a held track against frames the target is
 * not in, so the network looks on the frame after the loss began and then
 * on every lost_check_interval-th, whatever the gate says. */
static int
needs_verification (McvtTracker *t, const McvtResult *result)
{
  const McvtParams *p = &t->params;

  if (result->gate == MCVT_GATE_FAIL)
    t->doubtful = 1;
  if (p->verify == MCVT_VERIFY_OFF)
    return 0;
  if (p->verify == MCVT_VERIFY_ALWAYS)
    return 1;
  if (t->lost && p->network_interval == 0)
    return t->lost_frames++ % p->lost_check_interval == 0;
  if (p->network_interval > 0 && (t->lost || t->unchecked_frames + 1 >= t->interval))
    return 1;
  return result->gate == MCVT_GATE_FAIL || (p->sticky_doubt && t->doubtful);
}

/* Whether the network's box and the prediction it checked are at most one
 * cell of its score map apart (about a quarter of the target's size: what
 * the network resolves). */
static int
network_agrees (const McvtVerdict *v)
{
  double dx = (v->tracked.x + v->tracked.width / 2) - (v->predicted.x + v->predicted.width / 2);
  double dy = (v->tracked.y + v->tracked.height / 2) - (v->predicted.y + v->predicted.height / 2);
  return hypot (dx, dy) <= v->cell;
}

typedef enum {
  DECISION_KEEP,     /* the prediction stands */
  DECISION_CORRECT,  /* the best candidate replaces it */
  DECISION_HIDE,     /* the target is nowhere: stay, learn nothing */
  DECISION_HOLD,     /* a lost target seen nowhere sure: stay, learn nothing */
  DECISION_TRACK     /* the network's own box replaces the prediction */
} Decision;

/* Stage 2 (spec steps 6 and 7) on a verdict: a score of tau1 keeps the
 * prediction and ends the doubt; below it, the best candidate replaces the
 * prediction when it scores at least tau2, beats the prediction by
 * correct_margin, and the filters' peaks have dropped (peak_ratio below
 * correct_peak_ratio): on its own the network moves the box to look-alikes
 * (docs/siamese.md). When the prediction scores below hidden_score and no
 * candidate reaches tau2, the spec keeps the prediction; here the track
 * stays where it was instead, so that the filters neither follow nor learn
 * the occluder. Those are the verification-only rules (network_interval 0);
 * when the network also tracks, its own box replaces the prediction unless
 * its logit is below hidden_score, where the target is taken as hidden
 * (docs/protocol.md says why no other rule is kept). */
static Decision
decide (McvtTracker *t, const McvtResult *frame, const McvtVerdict *v)
{
  const McvtParams *p = &t->params;

  if (p->network_interval > 0)
    return v->tracked_score >= p->hidden_score ? DECISION_TRACK : DECISION_HIDE;
  if (v->score >= p->tau1) {
    t->doubtful = 0;
    return DECISION_KEEP;
  }
  if (frame->peak_ratio < p->correct_peak_ratio && v->best_score >= p->tau2
      && v->best_score - v->score >= p->correct_margin)
    return DECISION_CORRECT;
  if (v->score < p->hidden_score && v->best_score < p->tau2)
    return DECISION_HIDE;
  /* A lost track that neither the prediction (below tau1 here) nor a
   * candidate confirms waits: following the filters would take it along
   * the background the target left (car14). */
  if (t->lost && v->best_score < p->tau2)
    return DECISION_HOLD;
  return DECISION_KEEP;
}

/* A hidden verdict starts a loss; a prediction scoring tau2 (a surer score
 * than keeping a track takes: on car14 the empty road where the car left
 * scores up to 2.7) or a correction ends it. */
static void
follow_loss (McvtTracker *t, const McvtImage *im, Decision decision, const McvtVerdict *v)
{
  if (decision == DECISION_HIDE && !t->lost) {
    t->lost = 1;
    t->lost_frames = 0;  /* the next frame is checked */
    mcvt_camera_motion_start (t->camera, im);
  } else if (decision == DECISION_CORRECT || decision == DECISION_TRACK
      || (decision == DECISION_KEEP && v->score >= t->params.tau2)) {
    t->lost = 0;
  }
}

static void
record_verdict (McvtResult *result, const McvtVerdict *v, double tau1)
{
  result->verified = 1;
  result->verify_score = v->score;
  result->dnn_ms = v->ms;
  if (v->score < tau1) {
    result->correct_score = v->best_score;
    result->correction = v->best_box;
  }
}

McvtStatus
mcvt_tracker_init (McvtTracker *t, const McvtImage *im, const McvtBox *box,
    McvtError *error)
{
  McvtStatus status;
  McvtBox clipped;

  if (!t)
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT, "no tracker given");
  if ((status = check_image (im, error)) != MCVT_OK
      || (status = mcvt_box_clip (box, im->width, im->height, &clipped, error)) != MCVT_OK)
    return status;
  box = &clipped;
  free_buffers (t);
  set_geometry (t, im, box);
  if ((status = alloc_buffers (t, error)) != MCVT_OK) {
    free_buffers (t);
    return status;
  }
  if (t->verifier && (status = mcvt_verifier_set_target (t->verifier, im, box, error)) != MCVT_OK) {
    free_buffers (t);
    return status;
  }
  init_window_and_label (t);
  train (t, im, 1.0);
  t->initialised = 1;
  t->doubtful = 0;
  t->lost = 0;
  t->n_peaks = 0;
  t->unchecked_frames = 0;
  t->unlearnt_frames = 0;
  t->interval = 1;
  t->confidence = 1.0;
  return MCVT_OK;
}

/* A held track of a lost target follows the camera (a UAV pans, climbs,
 * zooms): it stays over the ground where the target was, at the size the
 * camera's zoom gives it, so that a target which left the view is looked
 * for where it left it (docs/siamese.md, step 8). The track is carried at
 * the end of a held frame, so the next frame's search starts from there
 * (carrying it before the search too found car14's car on frame 327
 * instead of 322). A centre carried out of the frame stays on its edge,
 * where a target that left the view comes back. A frame whose motion could
 * not be measured leaves the track where it was. */
static void
follow_camera (McvtTracker *t, const McvtImage *im)
{
  McvtHomography motion;
  double cx = t->cx, cy = t->cy, zoom;

  if (!mcvt_camera_motion_step (t->camera, im, &motion))
    return;
  zoom = mcvt_homography_apply (&motion, &cx, &cy);
  move_to (t, im, cx, cy);
  t->scale = clamp (t->scale * zoom, t->min_scale, t->max_scale);
}

McvtStatus
mcvt_tracker_extract (McvtTracker *t, const McvtImage *im, McvtResult *result,
    McvtError *error)
{
  McvtStatus status;

  if (!t || !result)
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT, "no tracker or result given");
  if (!t->initialised)
    return mcvt_set_error (error, MCVT_ERROR_NOT_INITIALISED,
        "tracking called before mcvt_tracker_init()");
  if ((status = check_image (im, error)) != MCVT_OK)
    return status;
  memset (result, 0, sizeof *result);
  for (int c = 0; c < MCVT_N_CUES; c++)
    result->peak[c] = result->islr[c] = NAN;
  result->verify_score = result->correct_score = NAN;
  extract_features (t, im, 0);
  return MCVT_OK;
}

void
mcvt_tracker_respond (McvtTracker *t, McvtResult *result)
{
  respond (t, result);
  rate_peaks (t, result);
}

void
mcvt_tracker_fuse (McvtTracker *t, const McvtImage *im, McvtResult *result)
{
  fuse_and_move (t, im, result);
  fill_box (t, result);
  result->predicted = result->box;
}

void
mcvt_tracker_gate (McvtTracker *t, McvtResult *result)
{
  const McvtParams *p = &t->params;
  double islr[MCVT_N_CUES];

  for (int k = 0; k < t->n_cues; k++)
    islr[k] = result->islr[t->cues[k]];
  result->gate = mcvt_gate (islr, t->n_cues, p->gate_g1, p->gate_g2, p->gate_g3);
  result->gate_margin = mcvt_gate_margin (islr, t->n_cues, p->gate_g1, p->gate_g2,
      p->gate_g3);
  result->needs_verification = needs_verification (t, result);
}

/* Holds the track where this frame's search started, carried by the
 * camera's motion when the target was lost before this frame: the filters
 * as they were. */
static void
hold (McvtTracker *t, const McvtImage *im, int carry, McvtResult *result)
{
  move_to (t, im, t->search_cx, t->search_cy);
  if (carry)
    follow_camera (t, im);
  fill_box (t, result);
}

/* The network checks the filters again on the next frame when its box and
 * their prediction were more than one cell of its score map apart (a
 * quarter of the target's size: what it resolves), and half as often
 * after each frame where they agreed, down to every network_interval-th
 * frame: the filters are left alone only where they have been right. */
static void
schedule_network (McvtTracker *t, const McvtVerdict *v)
{
  if (!network_agrees (v))
    t->interval = 1;
  else
    t->interval = t->interval * 2 < t->params.network_interval ? t->interval * 2
        : t->params.network_interval;
}

/* The network's box: its centre, and its size as the scale and aspect, so
 * that the filters learn at the target the network sees. */
static void
take_network_box (McvtTracker *t, const McvtImage *im, const McvtBox *b)
{
  move_to (t, im, b->x + b->width / 2, b->y + b->height / 2);
  t->scale = clamp (sqrt (b->width * b->height / (t->base_width * t->base_height)),
      t->min_scale, t->max_scale);
  t->aspect = (b->width / b->height) / (t->base_width / t->base_height);
}

/* Whether the filters learn this frame. With the network on its schedule
 * they learn only on the frames it was asked to check, where its box (or
 * its late verdict) vouches for where the target is, and not on the frames
 * between, which only they saw: ECO's sparse updates, which learn less
 * often and so fit less of a drift. Held out it scores as learning on every
 * frame, within noise, and saves the model update on about 45 % of the
 * frames (docs/protocol.md). Each update takes the frames since the last at
 * the spec's rate per frame (update-rate.h). Without the schedule the
 * filters learn on every frame, as the spec has it. */
static int
learns_frame (const McvtTracker *t, const McvtResult *result)
{
  const McvtParams *p = &t->params;

  return p->verify == MCVT_VERIFY_OFF || p->network_interval == 0 || result->needs_verification;
}

static double
logistic (double x)
{
  return 1.0 / (1.0 + exp (-x));
}

/* Without the network, how far the gate is from its verdict: 0.5 at its
 * thresholds. */
static double
gate_confidence (const McvtResult *r)
{
  if (isnan (r->gate_margin))
    return r->gate == MCVT_GATE_PASS ? 0.5 : 0.0;
  return logistic (r->gate_margin);
}

McvtStatus
mcvt_tracker_finish (McvtTracker *t, const McvtImage *im, const McvtVerdict *verdict,
    McvtResult *result, McvtError *error)
{
  const McvtParams *p = &t->params;
  McvtVerdict own;
  McvtStatus status;

  if (!t || !result)
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT, "no tracker or result given");
  if (!verdict && t->verifier && result->needs_verification) {
    status = mcvt_verifier_check (t->verifier, im, &result->predicted, &own, error);
    if (status != MCVT_OK)
      return status;
    verdict = &own;
  }
  Decision decision = DECISION_KEEP;
  int was_lost = t->lost;
  t->unchecked_frames++;
  if (verdict) {
    record_verdict (result, verdict, p->tau1);
    decision = decide (t, result, verdict);
    follow_loss (t, im, decision, verdict);
    t->unchecked_frames = 0;
    t->confidence = logistic (verdict->tracked_score);
    if (p->network_interval > 0)
      schedule_network (t, verdict);
  }
  result->lost = t->lost;
  result->confidence = p->verify == MCVT_VERIFY_OFF ? gate_confidence (result) : t->confidence;
  /* A hidden verdict, a lost frame the network did not check or did not
   * see the target on: hold. */
  if (decision == DECISION_HIDE || decision == DECISION_HOLD || (!verdict && t->lost)) {
    result->hidden = decision == DECISION_HIDE;
    hold (t, im, was_lost, result);
    return MCVT_OK;
  }
  /* a kept frame of a loss: the next held frame is measured from it */
  if (t->lost)
    mcvt_camera_motion_start (t->camera, im);
  if (decision == DECISION_CORRECT) {
    move_to (t, im, verdict->best_box.x + verdict->best_box.width / 2,
        verdict->best_box.y + verdict->best_box.height / 2);
    result->corrected = 1;
  }
  if (decision == DECISION_TRACK) {
    /* the network's size replaces the scale filter's on its frames */
    result->corrected = !network_agrees (verdict);
    take_network_box (t, im, &verdict->tracked);
  } else {
    t->scale = clamp (t->scale * mcvt_scale_filter_detect (&t->scale_filter, im,
            t->cx, t->cy, t->base_width * t->scale, t->base_height * t->scale),
        t->min_scale, t->max_scale);
  }
  t->unlearnt_frames++;
  if (learns_frame (t, result)) {
    train (t, im, mcvt_update_rate (p->learning_rate, t->unlearnt_frames));
    t->unlearnt_frames = 0;
  }
  fill_box (t, result);
  return MCVT_OK;
}

int
mcvt_tracker_apply_late_verdict (McvtTracker *t, const McvtImage *im,
    const McvtResult *frame, const McvtVerdict *verdict)
{
  if (!t || !t->initialised || !frame || !verdict)
    return 0;
  /* the frames from now on report what the network last said, as in sync
   * mode, only later */
  t->confidence = logistic (verdict->tracked_score);
  Decision decision = decide (t, frame, verdict);
  const McvtBox *to = decision == DECISION_CORRECT ? &verdict->best_box
      : decision == DECISION_TRACK && !network_agrees (verdict) ? &verdict->tracked : NULL;
  if (!to)
    return 0;
  move_to (t, im, t->cx + (to->x + to->width / 2)
      - (verdict->predicted.x + verdict->predicted.width / 2),
      t->cy + (to->y + to->height / 2)
      - (verdict->predicted.y + verdict->predicted.height / 2));
  return 1;
}

McvtStatus
mcvt_tracker_track (McvtTracker *t, const McvtImage *im, McvtResult *result,
    McvtError *error)
{
  McvtStatus status = mcvt_tracker_extract (t, im, result, error);

  if (status != MCVT_OK)
    return status;
  mcvt_tracker_respond (t, result);
  mcvt_tracker_fuse (t, im, result);
  mcvt_tracker_gate (t, result);
  return mcvt_tracker_finish (t, im, NULL, result, error);
}
