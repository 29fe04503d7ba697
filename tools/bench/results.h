/* The results of a benchmark: a cell per (tracker, sequence) holding the run
 * and its curves, and the totals the report is made of: frame-weighted and
 * sequence-mean scores per tracker, and per attribute. */
#ifndef BENCH_RESULTS_H
#define BENCH_RESULTS_H

#include "run.h"
#include "score.h"
#include "sequence.h"
#include "trackers.h"

#include <glib.h>
#include <stdbool.h>

typedef struct {
  BenchRun run;
  BenchCurves curves;  /* of run.boxes against the ground truth */
} BenchCell;

/* A tracker's results summed over the sequences it was scored on. */
typedef struct {
  BenchCurves curves;     /* frame-weighted */
  double p20_seq_mean;    /* mean of the per-sequence scores */
  double auc_seq_mean;
  int sequences;          /* sequences scored (stored results may skip some) */
  int failures;
  bool timed;             /* fps, track and decode times are known */
  double fps;             /* frames / seconds in the tracker's calls; NaN if unknown */
  double track_s, decode_s;
  BenchStages stages;
  double confidence_auc;  /* bench_confidence_roc_auc() over all its frames */
  double missed_tracking; /* bench_confidence_missed_tracking() */
} BenchTotals;

typedef struct {
  GPtrArray *trackers;    /* BenchTrackerSpec *, borrowed */
  GPtrArray *sequences;   /* BenchSequence *, borrowed */
  GPtrArray *attributes;  /* char *: every attribute flagged in some sequence, first-seen order */
  BenchCell *cells;       /* [tracker * n_sequences + sequence] */
} BenchResults;

/* An empty table for @trackers x @sequences (both must outlive it). */
BenchResults *bench_results_new (GPtrArray *trackers, GPtrArray *sequences);

/* Frees the table and the runs in it (not the trackers or sequences). */
void bench_results_free (BenchResults *results);

/* The cell of tracker @tracker on sequence @sequence (indices into the arrays). */
BenchCell *bench_results_cell (const BenchResults *results, int tracker, int sequence);

/* Scores the run in @cell against @sequence's ground truth (nothing for a
 * skipped run). */
void bench_cell_score (BenchCell *cell, const BenchSequence *sequence);

/* Frames per second of a run, NaN when not timed or no time was measured. */
double bench_cell_fps (const BenchCell *cell);

/* The totals of @tracker over all its scored sequences. */
void bench_results_totals (const BenchResults *results, int tracker,
    BenchTotals *totals);

/* The frame-weighted curves of @tracker over the sequences that have
 * @attribute, and how many sequences that was. */
void bench_results_attribute (const BenchResults *results, int tracker,
    const char *attribute, BenchCurves *curves, int *n_sequences);

/* Whether @sequence is flagged with @attribute. */
bool bench_sequence_has_attribute (const BenchSequence *sequence,
    const char *attribute);

#endif
