/* The progress report on stderr: a line per sequence and per tracker run,
 * and, when stderr is a terminal, a frame counter updated in place. */
#ifndef BENCH_PROGRESS_H
#define BENCH_PROGRESS_H

#include <stdbool.h>

typedef struct {
  bool tty;          /* stderr is a terminal: draw the \r frame counter */
  int n_sequences;
  bool counter_shown;  /* a counter line is on screen and must be cleared */
} BenchProgress;

void bench_progress_init (BenchProgress *progress, int n_sequences);

/* "[3/12] DTB70/Gull2 (237 frames)" before the trackers run on it. */
void bench_progress_sequence (BenchProgress *progress, int index,
    const char *name, int n_frames);

/* The in-place counter "  kcf 120/237" (terminal only). */
void bench_progress_frame (BenchProgress *progress, const char *tracker,
    int frame, int n_frames);

/* The line a tracker's run on the sequence ends with. @fps is NaN when not
 * measured; @note is printed after it when not NULL. */
void bench_progress_done (BenchProgress *progress, const char *tracker,
    double p20, double auc, double fps, int failures, const char *note);

/* Clears a counter line so that a message can be printed. */
void bench_progress_clear (BenchProgress *progress);

#endif
