/* Unit test of tools/bench/confidence.c on frames whose answers are worked
 * out by hand: the ROC AUC of a confidence against IoU > 0.3 (perfect,
 * reversed, ties, no bad frame), the first frame left out, unscored frames
 * and frames without a confidence skipped, and the share of the frames with
 * IoU 0 reported as tracking. */
#include "confidence.h"
#include "test-common.h"

#include <math.h>

static const double TOL = 1e-12;

/* The truth is the 10 x 10 box at the origin on every frame; a result box
 * moved by 0 px overlaps it fully (good), by 20 px not at all (IoU 0). */
static double
auc_of (const double *confidence, const int *good, int n, BenchConfidence *c)
{
  BenchBox boxes[16], truth[16];
  bool lost[16] = { false };

  bench_confidence_init (c);
  for (int i = 0; i < n; i++) {
    truth[i] = (BenchBox) { 0, 0, 10, 10 };
    boxes[i] = (BenchBox) { good[i] ? 0 : 20, 0, 10, 10 };
  }
  bench_confidence_add (c, boxes, truth, confidence, lost, n);
  return bench_confidence_roc_auc (c);
}

static void
test_roc_auc (void)
{
  BenchConfidence c;
  /* frame 1 is the start box: never counted, whatever it says */
  const int good[] = { 0, 1, 1, 0, 0 };
  const double perfect[] = { 0.0, 0.9, 0.8, 0.2, 0.1 };
  const double reversed[] = { 1.0, 0.1, 0.2, 0.8, 0.9 };
  const double tied[] = { 0.5, 0.9, 0.5, 0.5, 0.1 };  /* good 0.9, 0.5; bad 0.5, 0.1 */
  const double none[] = { 1.0, NAN, NAN, NAN, NAN };

  CHECK_NEAR (auc_of (perfect, good, 5, &c), 1.0, TOL);
  bench_confidence_clear (&c);
  CHECK_NEAR (auc_of (reversed, good, 5, &c), 0.0, TOL);
  bench_confidence_clear (&c);
  /* pairs (good, bad): (0.9, 0.5) 1, (0.9, 0.1) 1, (0.5, 0.5) 1/2, (0.5, 0.1) 1 */
  CHECK_NEAR (auc_of (tied, good, 5, &c), 3.5 / 4, TOL);
  bench_confidence_clear (&c);
  CHECK (isnan (auc_of (none, good, 5, &c)));
  bench_confidence_clear (&c);
  const int all_good[] = { 1, 1, 1 };
  CHECK (isnan (auc_of (perfect, all_good, 3, &c)));
  bench_confidence_clear (&c);
}

static void
test_missed_tracking (void)
{
  BenchConfidence c;
  BenchBox truth[5], boxes[5];
  const double confidence[5] = { 1, 0.5, 0.5, 0.5, 0.5 };
  const bool lost[5] = { false, false, true, false, false };

  for (int i = 0; i < 5; i++) {
    truth[i] = (BenchBox) { 0, 0, 10, 10 };
    boxes[i] = (BenchBox) { i == 4 ? 0 : 20, 0, 10, 10 };  /* frames 2-4 missed */
  }
  truth[3] = (BenchBox) { NAN, NAN, NAN, NAN };  /* target absent: not scored */
  bench_confidence_init (&c);
  CHECK (isnan (bench_confidence_missed_tracking (&c)));
  bench_confidence_add (&c, boxes, truth, confidence, lost, 5);
  /* missed and scored: frames 2 (tracking) and 3 (lost) */
  CHECK_NEAR (bench_confidence_missed_tracking (&c), 0.5, TOL);
  bench_confidence_clear (&c);
}

int
main (void)
{
  test_roc_auc ();
  test_missed_tracking ();
  return test_finish ();
}
