/* OPE scoring: centre error, IoU, and the precision and success curves kept
 * as frame counts (see score.h for the protocol). */
#include "score.h"

#include <math.h>
#include <string.h>

static bool
box_is_finite (const BenchBox *b)
{
  return isfinite (b->x) && isfinite (b->y) && isfinite (b->w) && isfinite (b->h);
}

bool
bench_box_is_scored (const BenchBox *truth)
{
  return box_is_finite (truth) && truth->w > 0 && truth->h > 0;
}

/* The OTB toolkit takes the centre as x + (w - 1) / 2 in 1-based pixels; the
 * -1/2 shifts both boxes alike, so the distance is the same as with x + w/2. */
double
bench_centre_error (const BenchBox *a, const BenchBox *b)
{
  if (!box_is_finite (a) || !box_is_finite (b))
    return INFINITY;
  double dx = (a->x + a->w / 2) - (b->x + b->w / 2);
  double dy = (a->y + a->h / 2) - (b->y + b->h / 2);
  return sqrt (dx * dx + dy * dy);
}

/* The OTB toolkit's integer-pixel formula (right = x + w - 1, width of the
 * intersection + 1) reduces to this continuous one. */
double
bench_iou (const BenchBox *a, const BenchBox *b)
{
  if (!box_is_finite (a) || !box_is_finite (b) || a->w <= 0 || a->h <= 0
      || b->w <= 0 || b->h <= 0)
    return 0;
  double iw = fmin (a->x + a->w, b->x + b->w) - fmax (a->x, b->x);
  double ih = fmin (a->y + a->h, b->y + b->h) - fmax (a->y, b->y);
  if (iw <= 0 || ih <= 0)
    return 0;
  double inter = iw * ih;
  return inter / (a->w * a->h + b->w * b->h - inter);
}

double
bench_success_threshold (int i)
{
  return i / (double) (BENCH_N_SUCCESS_POINTS - 1);
}

void
bench_curves_clear (BenchCurves *curves)
{
  memset (curves, 0, sizeof *curves);
}

void
bench_curves_add_frame (BenchCurves *curves, const BenchBox *result,
    const BenchBox *truth)
{
  curves->frames++;
  if (!bench_box_is_scored (truth))
    return;
  curves->scored++;

  double error = bench_centre_error (result, truth);
  for (int t = 0; t < BENCH_N_PRECISION_POINTS; t++)
    curves->precision_hits[t] += error <= t;

  /* Strictly greater, as the OTB toolkit counts: a box with IoU 0 is never a
   * success, not even at threshold 0. */
  double iou = bench_iou (result, truth);
  for (int i = 0; i < BENCH_N_SUCCESS_POINTS; i++)
    curves->success_hits[i] += iou > bench_success_threshold (i);
}

void
bench_curves_merge (BenchCurves *sum, const BenchCurves *part)
{
  sum->frames += part->frames;
  sum->scored += part->scored;
  for (int t = 0; t < BENCH_N_PRECISION_POINTS; t++)
    sum->precision_hits[t] += part->precision_hits[t];
  for (int i = 0; i < BENCH_N_SUCCESS_POINTS; i++)
    sum->success_hits[i] += part->success_hits[i];
}

double
bench_curves_precision (const BenchCurves *curves, int t)
{
  if (curves->scored == 0 || t < 0 || t >= BENCH_N_PRECISION_POINTS)
    return NAN;
  return curves->precision_hits[t] / (double) curves->scored;
}

double
bench_curves_success (const BenchCurves *curves, int i)
{
  if (curves->scored == 0 || i < 0 || i >= BENCH_N_SUCCESS_POINTS)
    return NAN;
  return curves->success_hits[i] / (double) curves->scored;
}

double
bench_curves_p20 (const BenchCurves *curves)
{
  return bench_curves_precision (curves, BENCH_P20_THRESHOLD_PX);
}

double
bench_curves_auc (const BenchCurves *curves)
{
  if (curves->scored == 0)
    return NAN;
  long hits = 0;
  for (int i = 0; i < BENCH_N_SUCCESS_POINTS; i++)
    hits += curves->success_hits[i];
  return hits / ((double) curves->scored * BENCH_N_SUCCESS_POINTS);
}

void
bench_curves_seq_mean (const BenchCurves *const *sequences, int n,
    double *p20, double *auc)
{
  double p20_sum = 0, auc_sum = 0;
  int counted = 0;

  for (int s = 0; s < n; s++) {
    if (sequences[s]->scored == 0)
      continue;
    p20_sum += bench_curves_p20 (sequences[s]);
    auc_sum += bench_curves_auc (sequences[s]);
    counted++;
  }
  *p20 = counted ? p20_sum / counted : NAN;
  *auc = counted ? auc_sum / counted : NAN;
}
