/* Unit test of tools/bench/score.c on boxes whose answers are worked out by
 * hand: IoU, centre error, the two curves, which frames are scored, and the
 * two ways of combining sequences. */
#include "score.h"
#include "test-common.h"

#include <math.h>

static const double TOL = 1e-12;

static BenchBox
box (double x, double y, double w, double h)
{
  return (BenchBox) { x, y, w, h };
}

static void
test_iou (void)
{
  BenchBox a = box (0, 0, 10, 10);
  BenchBox shifted = box (5, 0, 10, 10);   /* overlap 5 x 10 = 50, union 150 */
  BenchBox tall = box (0, 0, 10, 20);      /* holds a: overlap 100, union 200 */
  BenchBox far = box (20, 20, 10, 10);
  BenchBox touching = box (10, 0, 10, 10); /* shares an edge only */
  BenchBox nan_box = box (NAN, NAN, NAN, NAN);

  CHECK_NEAR (bench_iou (&a, &a), 1.0, TOL);
  CHECK_NEAR (bench_iou (&a, &far), 0.0, TOL);
  CHECK_NEAR (bench_iou (&a, &touching), 0.0, TOL);
  CHECK_NEAR (bench_iou (&a, &tall), 0.5, TOL);
  CHECK_NEAR (bench_iou (&tall, &a), 0.5, TOL);
  CHECK_NEAR (bench_iou (&a, &shifted), 1.0 / 3, TOL);
  CHECK_NEAR (bench_iou (&a, &nan_box), 0.0, TOL);

  /* The OTB toolkit's integer formula on (1,1,4,4) and (3,3,4,4): right =
   * x + w - 1 = 4 and 6, overlap (4 - 3 + 1)^2 = 4, union 16 + 16 - 4. */
  BenchBox p = box (1, 1, 4, 4), q = box (3, 3, 4, 4);
  CHECK_NEAR (bench_iou (&p, &q), 4.0 / 28, TOL);
}

static void
test_centre_error (void)
{
  BenchBox a = box (0, 0, 10, 10);
  BenchBox moved = box (3, 4, 10, 10);   /* a 3-4-5 triangle */
  BenchBox bigger = box (0, 0, 20, 20);  /* centre (10, 10) against (5, 5) */
  BenchBox nan_box = box (NAN, 0, 10, 10);

  CHECK_NEAR (bench_centre_error (&a, &a), 0.0, TOL);
  CHECK_NEAR (bench_centre_error (&a, &moved), 5.0, TOL);
  CHECK_NEAR (bench_centre_error (&moved, &a), 5.0, TOL);
  CHECK_NEAR (bench_centre_error (&a, &bigger), sqrt (50.0), TOL);
  CHECK (isinf (bench_centre_error (&a, &nan_box)));
}

/* Three frames against the truth (0,0,10,10) with IoU 1, 0 and 1/3 and
 * centre errors 0, sqrt(2) * 50 and 5. IoU 1 beats thresholds 0 .. 0.95
 * (20 of 21, not 1: the test is strictly greater); 1/3 beats 0 .. 0.3 (7);
 * 0 beats none. So AUC = (20 + 0 + 7) / (21 * 3) = 3/7. */
static void
test_curves (void)
{
  BenchBox truth = box (0, 0, 10, 10);
  BenchBox results[] = { box (0, 0, 10, 10), box (50, 50, 10, 10), box (5, 0, 10, 10) };
  BenchCurves c;

  bench_curves_clear (&c);
  for (int i = 0; i < 3; i++)
    bench_curves_add_frame (&c, &results[i], &truth);

  CHECK (c.frames == 3);
  CHECK (c.scored == 3);
  CHECK_NEAR (bench_curves_auc (&c), 3.0 / 7, TOL);
  CHECK_NEAR (bench_curves_p20 (&c), 2.0 / 3, TOL);
  CHECK_NEAR (bench_curves_precision (&c, 4), 1.0 / 3, TOL);   /* only the exact box */
  CHECK_NEAR (bench_curves_precision (&c, 5), 2.0 / 3, TOL);   /* <= 5 px counts */
  CHECK_NEAR (bench_curves_precision (&c, 50), 2.0 / 3, TOL);  /* 70.7 px never */
  CHECK_NEAR (bench_curves_success (&c, 0), 2.0 / 3, TOL);     /* IoU 0 is no success */
  CHECK_NEAR (bench_curves_success (&c, 6), 2.0 / 3, TOL);     /* 1/3 > 0.30 */
  CHECK_NEAR (bench_curves_success (&c, 7), 1.0 / 3, TOL);     /* 1/3 < 0.35 */
  CHECK_NEAR (bench_curves_success (&c, 20), 0.0, TOL);        /* nothing > 1 */
  CHECK_NEAR (bench_success_threshold (10), 0.5, TOL);
}

/* NaN lines (target absent) and zero-size boxes are tracked but not scored;
 * a NaN result on a scored frame scores as a miss. */
static void
test_unscored (void)
{
  BenchBox truth = box (0, 0, 10, 10);
  BenchBox absent = box (NAN, NAN, NAN, NAN);
  BenchBox flat = box (5, 5, 0, 10);
  BenchBox empty = box (5, 5, 10, 0);
  BenchBox lost = box (NAN, NAN, NAN, NAN);
  BenchCurves c;

  CHECK (bench_box_is_scored (&truth));
  CHECK (!bench_box_is_scored (&absent));
  CHECK (!bench_box_is_scored (&flat));
  CHECK (!bench_box_is_scored (&empty));

  bench_curves_clear (&c);
  bench_curves_add_frame (&c, &truth, &absent);
  bench_curves_add_frame (&c, &truth, &flat);
  bench_curves_add_frame (&c, &truth, &empty);
  CHECK (c.frames == 3);
  CHECK (c.scored == 0);
  CHECK (isnan (bench_curves_p20 (&c)));
  CHECK (isnan (bench_curves_auc (&c)));

  /* One scored frame tracked perfectly: the unscored ones do not dilute it. */
  bench_curves_add_frame (&c, &truth, &truth);
  CHECK (c.frames == 4);
  CHECK (c.scored == 1);
  CHECK_NEAR (bench_curves_p20 (&c), 1.0, TOL);
  CHECK_NEAR (bench_curves_auc (&c), 20.0 / 21, TOL);

  bench_curves_add_frame (&c, &lost, &truth);
  CHECK (c.scored == 2);
  CHECK_NEAR (bench_curves_p20 (&c), 0.5, TOL);
  CHECK_NEAR (bench_curves_auc (&c), 10.0 / 21, TOL);
}

/* Sequence A: 1 frame, perfect. Sequence B: 3 frames, all missed.
 * Frame-weighted P@20 = 1/4, AUC = (20/21) / 4; sequence mean P@20 = 1/2,
 * AUC = (20/21) / 2. A sequence with nothing scored is left out of the mean. */
static void
test_aggregation (void)
{
  BenchBox truth = box (0, 0, 10, 10);
  BenchBox miss = box (100, 100, 10, 10);
  BenchBox absent = box (NAN, NAN, NAN, NAN);
  BenchCurves a, b, none, sum;

  bench_curves_clear (&a);
  bench_curves_clear (&b);
  bench_curves_clear (&none);
  bench_curves_add_frame (&a, &truth, &truth);
  for (int i = 0; i < 3; i++)
    bench_curves_add_frame (&b, &miss, &truth);
  bench_curves_add_frame (&none, &truth, &absent);

  bench_curves_clear (&sum);
  bench_curves_merge (&sum, &a);
  bench_curves_merge (&sum, &b);
  bench_curves_merge (&sum, &none);
  CHECK (sum.frames == 5);
  CHECK (sum.scored == 4);
  CHECK_NEAR (bench_curves_p20 (&sum), 0.25, TOL);
  CHECK_NEAR (bench_curves_auc (&sum), 20.0 / 21 / 4, TOL);

  const BenchCurves *seqs[] = { &a, &b, &none };
  double p20, auc;
  bench_curves_seq_mean (seqs, 3, &p20, &auc);
  CHECK_NEAR (p20, 0.5, TOL);
  CHECK_NEAR (auc, 20.0 / 21 / 2, TOL);

  bench_curves_seq_mean (seqs + 2, 1, &p20, &auc);
  CHECK (isnan (p20) && isnan (auc));
}

int
main (void)
{
  test_iou ();
  test_centre_error ();
  test_curves ();
  test_unscored ();
  test_aggregation ();
  return test_finish ();
}
