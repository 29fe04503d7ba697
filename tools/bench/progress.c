/* Progress on stderr (stdout is the report). */
#include "progress.h"

#include <math.h>
#include <stdio.h>
#include <unistd.h>

void
bench_progress_init (BenchProgress *progress, int n_sequences)
{
  progress->tty = isatty (STDERR_FILENO);
  progress->n_sequences = n_sequences;
  progress->counter_shown = false;
}

void
bench_progress_clear (BenchProgress *progress)
{
  if (progress->counter_shown) {
    fputs ("\r\033[K", stderr);
    progress->counter_shown = false;
  }
}

void
bench_progress_sequence (BenchProgress *progress, int index, const char *name,
    int n_frames)
{
  bench_progress_clear (progress);
  fprintf (stderr, "[%d/%d] %s (%d frames)\n", index + 1,
      progress->n_sequences, name, n_frames);
}

void
bench_progress_frame (BenchProgress *progress, const char *tracker, int frame,
    int n_frames)
{
  if (!progress->tty)
    return;
  fprintf (stderr, "\r\033[K  %s %d/%d", tracker, frame, n_frames);
  progress->counter_shown = true;
}

void
bench_progress_done (BenchProgress *progress, const char *tracker, double p20,
    double auc, double fps, int failures, const char *note)
{
  bench_progress_clear (progress);
  fprintf (stderr, "  %-12s P@20 %.3f  AUC %.3f", tracker, p20, auc);
  if (isfinite (fps))
    fprintf (stderr, "  %7.1f fps", fps);
  if (failures)
    fprintf (stderr, "  %d failed frames", failures);
  if (note)
    fprintf (stderr, "  (%s)", note);
  fputc ('\n', stderr);
}
