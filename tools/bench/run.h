/* One tracker over one sequence, one pass (OPE): start from the first
 * ground-truth box, track every later frame, keep a box per frame. Live
 * trackers are timed over their init and track calls only; frame decoding is
 * timed apart. Stored results are read instead of run. */
#ifndef BENCH_RUN_H
#define BENCH_RUN_H

#include "progress.h"
#include "sequence.h"
#include "trackers.h"

#include <glib.h>
#include <stdbool.h>

typedef struct {
  GArray *boxes;       /* BenchBox per frame, frame 1 = the start box; NULL if skipped */
  GArray *confidence;  /* double per frame, the tracker's confidence (NaN: it gives none);
                        * NULL for stored results */
  GArray *lost;        /* bool per frame: the tracker said it lost the target */
  bool skipped;        /* stored results: no file for this sequence */
  bool timed;          /* track_s and decode_s were measured (live trackers) */
  int failures;        /* frames where the tracker failed and its previous box was kept */
  char *note;          /* why the first failure happened, a frame's decoder warning, or a
                        * remark on stored results */
  double track_s;      /* seconds in the tracker's init and track calls */
  double decode_s;     /* seconds decoding frames */
  BenchStages stages;  /* MCVT's gate, verifications, corrections */
} BenchRun;

/* Runs @spec on @sequence into @run (which it fills from zero). A live
 * tracker decodes one frame at a time, so memory does not grow with the
 * sequence. Fails, naming the file, on a frame that cannot be decoded or a
 * stored result file with fewer boxes than frames or a bad line, and with
 * the tracker's message when it cannot be created or started. A failure on
 * a later frame is not an error: the previous box is kept and counted.
 * Frames are decoded as @decoding says. */
bool bench_run_sequence (const BenchTrackerSpec *spec,
    const BenchSequence *sequence, BenchDecoding decoding, BenchProgress *progress,
    BenchRun *run, GError **error);

/* Frees what @run holds. */
void bench_run_clear (BenchRun *run);

#endif
