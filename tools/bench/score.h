/* Scoring by the one-pass evaluation (OPE) protocol of the OTB toolkit, with
 * the UAV123 toolkit's rule for frames without a target.
 *
 * Per frame: the centre location error (pixels) and the overlap (IoU) of the
 * tracker's box with the ground truth. Per sequence (or any set of frames):
 * the precision curve (fraction of frames whose centre error is <= t pixels,
 * t = 0..50) and the success curve (fraction of frames whose IoU is > t,
 * t = 0, 0.05, ..., 1). The scores are precision at 20 pixels (P@20) and the
 * area under the success curve (AUC: the mean of its 21 points).
 *
 * Curves are kept as counts of frames, so merging sequences by adding counts
 * gives the frame-weighted score, and averaging per-sequence scores gives the
 * sequence mean; the benchmark reports both. */
#ifndef BENCH_SCORE_H
#define BENCH_SCORE_H

#include "box.h"

#include <stdbool.h>

#define BENCH_PRECISION_MAX_PX 50
#define BENCH_N_PRECISION_POINTS (BENCH_PRECISION_MAX_PX + 1)   /* t = 0, 1, ..., 50 px */
#define BENCH_N_SUCCESS_POINTS 21                               /* t = 0, 0.05, ..., 1 */
#define BENCH_P20_THRESHOLD_PX 20

/* Frame counts behind the two curves of one sequence or a set of them. */
typedef struct {
  int frames;         /* frames tracked, scored or not */
  int scored;         /* frames whose ground truth counts (see bench_box_is_scored) */
  int precision_hits[BENCH_N_PRECISION_POINTS];  /* scored frames with error <= t px */
  int success_hits[BENCH_N_SUCCESS_POINTS];      /* scored frames with IoU > t / 20 */
} BenchCurves;

/* Whether a ground-truth box is scored: all four fields finite and a size
 * above zero. NaN lines (target absent) and zero-size boxes are not. */
bool bench_box_is_scored (const BenchBox *truth);

/* Distance between the centres of @a and @b, pixels; +inf when either box
 * has a non-finite field. */
double bench_centre_error (const BenchBox *a, const BenchBox *b);

/* Intersection over union of @a and @b, in [0, 1]; 0 when either box has a
 * non-finite field or no area. */
double bench_iou (const BenchBox *a, const BenchBox *b);

/* The overlap threshold of success point @i: i / 20. */
double bench_success_threshold (int i);

/* Empties @curves. */
void bench_curves_clear (BenchCurves *curves);

/* Counts one frame: @result is the tracker's box, @truth the ground truth.
 * Frames whose ground truth is not scored only add to curves->frames. */
void bench_curves_add_frame (BenchCurves *curves, const BenchBox *result,
    const BenchBox *truth);

/* Adds the counts of @part to @sum (frame-weighted merging). */
void bench_curves_merge (BenchCurves *sum, const BenchCurves *part);

/* Precision curve point @t (pixels, 0..50) and success curve point @i
 * (0..20) as fractions of the scored frames; NaN when nothing was scored. */
double bench_curves_precision (const BenchCurves *curves, int t);
double bench_curves_success (const BenchCurves *curves, int i);

/* P@20 and success AUC of @curves; NaN when nothing was scored. */
double bench_curves_p20 (const BenchCurves *curves);
double bench_curves_auc (const BenchCurves *curves);

/* The mean over @n sequences of their P@20 and AUC. Sequences without a
 * scored frame have no score and are left out; both are NaN if none is left. */
void bench_curves_seq_mean (const BenchCurves *const *sequences, int n,
    double *p20, double *auc);

#endif
