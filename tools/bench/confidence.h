/* How well a tracker's reported confidence predicts its failures: over the
 * scored frames after the first, the ROC AUC of the confidence against
 * "IoU > 0.3 with the ground truth" (1: every good frame is more confident
 * than every bad one; 0.5: the confidence says nothing), and the share of
 * the frames with IoU 0 that the tracker reported as tracking (not lost). */
#ifndef BENCH_CONFIDENCE_H
#define BENCH_CONFIDENCE_H

#include "box.h"

#include <glib.h>
#include <stdbool.h>

#define BENCH_CONFIDENCE_GOOD_IOU 0.3

typedef struct {
  GArray *samples;   /* ConfidenceSample: the frames with a confidence */
  int missed;        /* scored frames with IoU 0 ... */
  int missed_tracking;  /* ... of them reported as tracking */
} BenchConfidence;

void bench_confidence_init (BenchConfidence *c);
void bench_confidence_clear (BenchConfidence *c);

/* Adds frames 2.. of one run: @boxes, @truth, @confidence (NaN: none) and
 * @lost per frame, @n frames each. */
void bench_confidence_add (BenchConfidence *c, const BenchBox *boxes,
    const BenchBox *truth, const double *confidence, const bool *lost, int n);

/* The ROC AUC (ties count half); NaN without a confidence or without both
 * good and bad frames. */
double bench_confidence_roc_auc (const BenchConfidence *c);

/* missed_tracking / missed; NaN when no frame was missed. */
double bench_confidence_missed_tracking (const BenchConfidence *c);

#endif
