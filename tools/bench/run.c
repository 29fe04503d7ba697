/* Running a tracker over a sequence (or reading its stored results). */
#include "run.h"

#include "boxfile.h"
#include "error.h"

#include <string.h>
#include <time.h>

static double
now_s (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

void
bench_run_clear (BenchRun *run)
{
  if (run->boxes)
    g_array_free (run->boxes, TRUE);
  if (run->confidence)
    g_array_free (run->confidence, TRUE);
  if (run->lost)
    g_array_free (run->lost, TRUE);
  g_free (run->note);
  memset (run, 0, sizeof *run);
}

/* Decodes @path into @frame, timed; the first harmless decoder warning of
 * the run becomes its note, unless a tracker failure came first. */
static bool
load_frame (BenchFrame *frame, const char *path, BenchRun *run, GError **error)
{
  double t0 = now_s ();
  bool ok = bench_frame_load (frame, path, error);
  run->decode_s += now_s () - t0;
  if (ok && frame->warning && !run->note)
    run->note = g_strdup_printf ("%s: %s", path, frame->warning);
  return ok;
}

static bool
run_live (const BenchTrackerSpec *spec, const BenchSequence *seq, BenchDecoding decoding,
    BenchProgress *progress, BenchRun *run, GError **error)
{
  int n = seq->frames->len;
  BenchBox box = g_array_index (seq->truth, BenchBox, 0);
  BenchFrame *frame = bench_frame_new (decoding);
  BenchTracker *tracker = NULL;
  bool ok = false;

  run->timed = true;
  run->boxes = g_array_sized_new (FALSE, FALSE, sizeof (BenchBox), n);
  run->confidence = g_array_sized_new (FALSE, FALSE, sizeof (double), n);
  run->lost = g_array_sized_new (FALSE, FALSE, sizeof (bool), n);

  /* Created outside the timed region: reading the Colour-Names table or
   * building OpenCV's objects is set-up, not tracking. */
  if (!(tracker = bench_tracker_new (spec, error)))
    goto out;

  if (!load_frame (frame, seq->frames->pdata[0], run, error))
    goto out;
  double t0 = now_s ();
  bool started = bench_tracker_init (tracker, frame, &box, error);
  run->track_s += now_s () - t0;
  if (!started) {
    g_prefix_error (error, "%s: ", seq->path);
    goto out;
  }
  double confidence = 1;
  bool lost = false;
  g_array_append_val (run->boxes, box);
  g_array_append_val (run->confidence, confidence);
  g_array_append_val (run->lost, lost);

  for (int i = 1; i < n; i++) {
    GError *frame_error = NULL;

    bench_progress_frame (progress, spec->label, i + 1, n);
    if (!load_frame (frame, seq->frames->pdata[i], run, error))
      goto out;
    t0 = now_s ();
    bool tracked = bench_tracker_track (tracker, frame, &box, &confidence, &lost,
        &run->stages, &frame_error);
    run->track_s += now_s () - t0;

    /* The box was left as it was: the previous frame's box stands. */
    if (!tracked) {
      run->failures++;
      if (frame_error && !run->note)
        run->note = g_strdup_printf ("frame %d: %s", i + 1, frame_error->message);
    }
    g_clear_error (&frame_error);
    g_array_append_val (run->boxes, box);
    g_array_append_val (run->confidence, confidence);
    g_array_append_val (run->lost, lost);
  }
  ok = true;

out:
  bench_tracker_free (tracker);
  bench_frame_free (frame);
  return ok;
}

/* DIR/<base name>.txt, as the stored toolkits' results are named. */
static bool
run_stored (const BenchTrackerSpec *spec, const BenchSequence *seq,
    BenchRun *run, GError **error)
{
  guint n = seq->frames->len;
  char *file = g_strconcat (seq->base, ".txt", NULL);
  char *path = g_build_filename (spec->dir, file, NULL);
  bool ok = false;

  if (!g_file_test (path, G_FILE_TEST_EXISTS)) {
    run->skipped = true;
    ok = true;
    goto out;
  }
  if (!(run->boxes = bench_boxfile_read (path, error)))
    goto out;
  if (run->boxes->len < n) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_BAD_FILE,
        "%s: %u result lines for %u frames of %s", path, run->boxes->len, n, seq->path);
    goto out;
  }
  if (run->boxes->len > n) {
    run->note = g_strdup_printf ("%s: %u lines for %u frames, the extra ones ignored",
        path, run->boxes->len, n);
    g_array_set_size (run->boxes, n);
  }
  ok = true;

out:
  g_free (file);
  g_free (path);
  return ok;
}

bool
bench_run_sequence (const BenchTrackerSpec *spec, const BenchSequence *sequence,
    BenchDecoding decoding, BenchProgress *progress, BenchRun *run, GError **error)
{
  memset (run, 0, sizeof *run);
  if (spec->info->kind == BENCH_KIND_STORED)
    return run_stored (spec, sequence, run, error);
  return run_live (spec, sequence, decoding, progress, run, error);
}
