/* The confidence measures of confidence.h. */
#include "confidence.h"

#include "score.h"

#include <math.h>
#include <stdlib.h>

typedef struct {
  double confidence;
  bool good;
} ConfidenceSample;

void
bench_confidence_init (BenchConfidence *c)
{
  c->samples = g_array_new (FALSE, FALSE, sizeof (ConfidenceSample));
  c->missed = c->missed_tracking = 0;
}

void
bench_confidence_clear (BenchConfidence *c)
{
  if (c->samples)
    g_array_free (c->samples, TRUE);
  c->samples = NULL;
}

void
bench_confidence_add (BenchConfidence *c, const BenchBox *boxes, const BenchBox *truth,
    const double *confidence, const bool *lost, int n)
{
  for (int i = 1; i < n; i++) {
    if (!bench_box_is_scored (&truth[i]))
      continue;
    double iou = bench_iou (&boxes[i], &truth[i]);
    if (iou <= 0) {
      c->missed++;
      c->missed_tracking += !lost[i];
    }
    if (isnan (confidence[i]))
      continue;
    ConfidenceSample s = { confidence[i], iou > BENCH_CONFIDENCE_GOOD_IOU };
    g_array_append_val (c->samples, s);
  }
}

static int
by_confidence (const void *a, const void *b)
{
  double x = ((const ConfidenceSample *) a)->confidence;
  double y = ((const ConfidenceSample *) b)->confidence;
  return (x > y) - (x < y);
}

/* The Mann-Whitney statistic from the ranks of the sorted samples, tied
 * confidences sharing their mean rank. */
double
bench_confidence_roc_auc (const BenchConfidence *c)
{
  guint n = c->samples->len;
  /* No sample, no array: qsort () and g_memdup2 () must not see NULL. */
  if (n == 0)
    return NAN;
  ConfidenceSample *s = g_memdup2 (c->samples->data, n * sizeof *s);
  double good = 0, good_ranks = 0;

  qsort (s, n, sizeof *s, by_confidence);
  for (guint i = 0; i < n;) {
    guint j = i;
    while (j < n && s[j].confidence == s[i].confidence)
      j++;
    double rank = (i + 1 + j) / 2.0;  /* mean of ranks i+1 .. j */
    for (guint k = i; k < j; k++)
      if (s[k].good) {
        good++;
        good_ranks += rank;
      }
    i = j;
  }
  g_free (s);
  double bad = n - good;
  if (good == 0 || bad == 0)
    return NAN;
  return (good_ranks - good * (good + 1) / 2) / (good * bad);
}

double
bench_confidence_missed_tracking (const BenchConfidence *c)
{
  return c->missed ? c->missed_tracking / (double) c->missed : NAN;
}
