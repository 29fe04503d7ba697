/* The table of runs and the totals computed from it. */
#include "results.h"

#include "confidence.h"

#include <math.h>
#include <string.h>

static bool
contains (GPtrArray *names, const char *name)
{
  for (guint i = 0; i < names->len; i++)
    if (strcmp (names->pdata[i], name) == 0)
      return true;
  return false;
}

BenchResults *
bench_results_new (GPtrArray *trackers, GPtrArray *sequences)
{
  BenchResults *results = g_new0 (BenchResults, 1);
  results->trackers = trackers;
  results->sequences = sequences;
  results->cells = g_new0 (BenchCell, (gsize) trackers->len * sequences->len);
  results->attributes = g_ptr_array_new ();
  for (guint s = 0; s < sequences->len; s++) {
    BenchSequence *seq = sequences->pdata[s];
    for (guint a = 0; a < seq->attributes->len; a++)
      if (!contains (results->attributes, seq->attributes->pdata[a]))
        g_ptr_array_add (results->attributes, seq->attributes->pdata[a]);
  }
  return results;
}

void
bench_results_free (BenchResults *results)
{
  if (!results)
    return;
  for (guint i = 0; i < results->trackers->len * results->sequences->len; i++)
    bench_run_clear (&results->cells[i].run);
  g_free (results->cells);
  g_ptr_array_unref (results->attributes);
  g_free (results);
}

BenchCell *
bench_results_cell (const BenchResults *results, int tracker, int sequence)
{
  return &results->cells[(gsize) tracker * results->sequences->len + sequence];
}

void
bench_cell_score (BenchCell *cell, const BenchSequence *sequence)
{
  bench_curves_clear (&cell->curves);
  if (cell->run.skipped || !cell->run.boxes)
    return;
  for (guint i = 0; i < cell->run.boxes->len; i++)
    bench_curves_add_frame (&cell->curves, &g_array_index (cell->run.boxes, BenchBox, i),
        &g_array_index (sequence->truth, BenchBox, i));
}

static double
fps_of (int frames, double seconds)
{
  return seconds > 0 ? frames / seconds : NAN;
}

double
bench_cell_fps (const BenchCell *cell)
{
  if (!cell->run.timed)
    return NAN;
  return fps_of (cell->curves.frames, cell->run.track_s);
}

bool
bench_sequence_has_attribute (const BenchSequence *sequence, const char *attribute)
{
  return contains (sequence->attributes, attribute);
}

void
bench_results_totals (const BenchResults *results, int tracker, BenchTotals *totals)
{
  int n = results->sequences->len;
  const BenchCurves **scored = g_new (const BenchCurves *, n);
  BenchConfidence confidence;

  memset (totals, 0, sizeof *totals);
  bench_confidence_init (&confidence);
  totals->timed = true;
  for (int s = 0; s < n; s++) {
    const BenchCell *cell = bench_results_cell (results, tracker, s);
    if (cell->run.skipped)
      continue;
    scored[totals->sequences++] = &cell->curves;
    bench_curves_merge (&totals->curves, &cell->curves);
    totals->failures += cell->run.failures;
    totals->track_s += cell->run.track_s;
    totals->decode_s += cell->run.decode_s;
    totals->stages.gated += cell->run.stages.gated;
    totals->stages.verified += cell->run.stages.verified;
    totals->stages.corrected += cell->run.stages.corrected;
    totals->stages.hidden += cell->run.stages.hidden;
    totals->stages.lost += cell->run.stages.lost;
    totals->stages.network_s += cell->run.stages.network_s;
    totals->timed = totals->timed && cell->run.timed;
    if (cell->run.confidence) {
      const BenchSequence *seq = results->sequences->pdata[s];
      bench_confidence_add (&confidence, (const BenchBox *) cell->run.boxes->data,
          (const BenchBox *) seq->truth->data, (const double *) cell->run.confidence->data,
          (const bool *) cell->run.lost->data, cell->run.boxes->len);
    }
  }
  totals->confidence_auc = bench_confidence_roc_auc (&confidence);
  totals->missed_tracking = bench_confidence_missed_tracking (&confidence);
  bench_confidence_clear (&confidence);
  totals->timed = totals->timed && totals->sequences > 0;
  bench_curves_seq_mean (scored, totals->sequences, &totals->p20_seq_mean,
      &totals->auc_seq_mean);
  /* Over all frames and all time, so long sequences weigh as they should. */
  totals->fps = totals->timed ? fps_of (totals->curves.frames, totals->track_s) : NAN;
  g_free (scored);
}

void
bench_results_attribute (const BenchResults *results, int tracker,
    const char *attribute, BenchCurves *curves, int *n_sequences)
{
  bench_curves_clear (curves);
  *n_sequences = 0;
  for (guint s = 0; s < results->sequences->len; s++) {
    const BenchCell *cell = bench_results_cell (results, tracker, s);
    if (cell->run.skipped
        || !bench_sequence_has_attribute (results->sequences->pdata[s], attribute))
      continue;
    bench_curves_merge (curves, &cell->curves);
    (*n_sequences)++;
  }
}
