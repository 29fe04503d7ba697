/* The stdout tables and the JSON report.
 *
 * JSON schema (keys always present; numbers that are not known are null):
 *
 * {
 *   "tool": "mcvt-bench",
 *   "command": [argv...],
 *   "threads": N,              --threads
 *   "pixels": "bgr" | "i420",  --pixels
 *   "idct": "slow" | "fast" | "float",  the inverse DCT the frames were decoded with:
 *                              --idct, or the decoding's default
 *   "start": F,                --start: each sequence run and scored from its
 *                              first_frame (0: from frame 1)
 *   "opencv_threads": N,       cv::getNumThreads() after setting it; null when
 *                              mcvt-bench-opencv.so was not loaded (no OpenCV
 *                              tracker, no plots)
 *   "opencv_version": "4.6.0", the module's OpenCV, or null when not loaded
 *   "cpu": {"model": "..." or null,   /proc/cpuinfo's model name
 *           "avx512": true | false,   the processor has AVX-512 (avx512f)
 *           "opencv_cpu_disable": "..." or null,  $OPENCV_CPU_DISABLE
 *           "opencv_avx512": true | false},  OpenCV's AVX-512 kernels ran:
 *                              the network rounds differently with them, and
 *                              a sequence that forks follows the rounding
 *   "peak_rss_mb": MB,         peak resident memory of the whole run, 2^20
 *                              bytes: VmHWM of /proc/self/status (getrusage
 *                              ru_maxrss without /proc); OpenCV included when
 *                              it was loaded
 *   "wall_s": S,
 *   "skipped_sequences": [MESSAGE...],  folders below a PATH that did not
 *                              load, each with its reason (sequence.h)
 *   "sequences": {SEQ: {"path", "first_frame", "frames", "scored_frames",
 *                       "attributes": [...] or null}},  first_frame: the
 *                              folder's frame the run started on, 1-based;
 *                              frames and scored_frames count from there
 *   "trackers": {
 *     NAME: {                  NAME exactly as given in --trackers
 *       "label", "kind" ("mcvt", "opencv", "stored"), "dir" (stored) or null,
 *       "overall": {"p20", "auc", "p20_seq_mean", "auc_seq_mean", "fps",
 *                   "frames", "scored_frames", "sequences", "failures",
 *                   "decode_ms", "track_ms",
 *                   "gated", "verified", "corrected", "hidden", "lost", "network_ms"},
 *       "sequences": {SEQ: {"p20", "auc", "fps", "frames", "scored_frames",
 *                           "failures", "decode_ms", "track_ms",
 *                           "gated", "verified", "corrected", "hidden", "lost", "network_ms"}},
 *       "skipped": [SEQ...],   stored results without a file for SEQ
 *       "attributes": {ATTR: {"p20", "auc", "frames", "scored_frames", "sequences"}},
 *       "curves": {"precision": [51 values, 0..50 px],
 *                  "success": [21 values, IoU 0, 0.05, ..., 1]}
 *     }
 *   }
 * }
 *
 * p20 and auc are frame-weighted; "frames" counts every frame tracked,
 * "scored_frames" those whose ground truth is scored (see score.h). fps,
 * decode_ms and track_ms are null for stored results. */
#include "report.h"

#include "confidence.h"

#include "error.h"
#include "json.h"

#include <errno.h>
#include <math.h>
#include <string.h>

#define SEQUENCE_CELL_WIDTH 20   /* "0.712 0.523 1234.5" and a gap */
#define ATTRIBUTE_CELL_WIDTH 12  /* "0.712 0.523" and a gap */

/* ------------------------------------------------------------- formatting */

/* Scores as 0.712, unknown as "-"; into a caller's buffer of 16. */
static const char *
fmt_score (char *buf, double v)
{
  if (isfinite (v))
    g_snprintf (buf, 16, "%.3f", v);
  else
    g_snprintf (buf, 16, "-");
  return buf;
}

/* fps with one decimal, or none from 1000 on to keep columns narrow. */
static const char *
fmt_fps (char *buf, double v)
{
  if (isfinite (v))
    g_snprintf (buf, 16, v < 1000 ? "%.1f" : "%.0f", v);
  else
    g_snprintf (buf, 16, "-");
  return buf;
}

static BenchTrackerSpec *
tracker_at (const BenchResults *results, guint t)
{
  return results->trackers->pdata[t];
}

static BenchSequence *
sequence_at (const BenchResults *results, guint s)
{
  return results->sequences->pdata[s];
}

static int
label_width (const BenchResults *results, int at_least)
{
  int width = at_least;
  for (guint t = 0; t < results->trackers->len; t++)
    width = MAX (width, (int) strlen (tracker_at (results, t)->label));
  return width;
}

static int
sequence_width (const BenchResults *results)
{
  int width = (int) strlen ("sequence");
  for (guint s = 0; s < results->sequences->len; s++)
    width = MAX (width, (int) strlen (sequence_at (results, s)->name));
  return width;
}

/* ----------------------------------------------------------------- tables */

static void
print_header (FILE *out, const BenchResults *results, const BenchReportContext *ctx)
{
  int frames = 0, scored = 0;
  for (guint s = 0; s < results->sequences->len; s++) {
    const BenchSequence *seq = sequence_at (results, s);
    frames += seq->frames->len;
    for (guint i = 0; i < seq->truth->len; i++)
      scored += bench_box_is_scored (&g_array_index (seq->truth, BenchBox, i));
  }
  guint n_seqs = results->sequences->len, n_trackers = results->trackers->len;
  char *opencv = ctx->opencv_version
      ? g_strdup_printf ("OpenCV %s on %d thread%s", ctx->opencv_version, ctx->opencv_threads,
          ctx->opencv_threads == 1 ? "" : "s")
      : g_strdup ("OpenCV module not loaded");
  char *start = ctx->start > 0 ? g_strdup_printf (", each from %g of its frames (TRE)", ctx->start)
      : g_strdup ("");
  fprintf (out, "mcvt-bench: %u sequence%s%s, %d frames (%d scored), %u tracker%s; "
      "%s; %s, OpenCV's AVX-512 kernels %s; peak memory %.1f MB; %.1f s\n\n",
      n_seqs, n_seqs == 1 ? "" : "s", start, frames, scored, n_trackers, n_trackers == 1 ? "" : "s",
      opencv, ctx->cpu->model ? ctx->cpu->model : "processor unknown",
      bench_cpu_opencv_avx512 (ctx->cpu) ? "on" : "off", ctx->peak_rss_mb, ctx->wall_s);
  g_free (start);
  g_free (opencv);
  if (ctx->skipped && ctx->skipped->len) {
    fprintf (out, "Skipped %u sequence folder%s that did not load:\n", ctx->skipped->len,
        ctx->skipped->len == 1 ? "" : "s");
    for (guint i = 0; i < ctx->skipped->len; i++)
      fprintf (out, "  %s\n", (const char *) ctx->skipped->pdata[i]);
    fputc ('\n', out);
  }
}

/* How far each tracker's confidence can be trusted (confidence.h). */
static void
print_confidence (FILE *out, const BenchResults *results)
{
  int w = label_width (results, (int) strlen ("tracker"));

  fprintf (out, "Confidence: ROC AUC of the confidence against IoU > %.1f, and the share\n"
      "of frames with IoU 0 reported as tracking (not lost)\n", BENCH_CONFIDENCE_GOOD_IOU);
  fprintf (out, "%-*s  ROC AUC  IoU-0 tracking\n", w, "tracker");
  for (guint t = 0; t < results->trackers->len; t++) {
    const BenchTrackerSpec *spec = results->trackers->pdata[t];
    BenchTotals tot;
    if (spec->info->kind == BENCH_KIND_STORED)
      continue;
    bench_results_totals (results, t, &tot);
    fprintf (out, "%-*s  %7.3f  %14.3f\n", w, spec->label, tot.confidence_auc, tot.missed_tracking);
  }
  fputc ('\n', out);
}

static void
print_overall (FILE *out, const BenchResults *results)
{
  int w = label_width (results, (int) strlen ("tracker"));
  char a[16], b[16], c[16], d[16], e[16], f[16];

  fprintf (out, "Overall: P@20 = precision at 20 px, AUC = success AUC, frame-weighted and as the\n"
      "mean over sequences; fps over init + track calls; decode = JPEG decoding, ms/frame\n");
  fprintf (out, "%-*s  %6s %6s %14s %13s %8s %7s %8s %7s\n", w, "tracker", "P@20", "AUC",
      "P@20 seq-mean", "AUC seq-mean", "fps", "frames", "failures", "decode");
  for (guint t = 0; t < results->trackers->len; t++) {
    BenchTotals tot;
    bench_results_totals (results, t, &tot);
    double decode_ms = tot.timed && tot.curves.frames
        ? 1000 * tot.decode_s / tot.curves.frames : NAN;
    fprintf (out, "%-*s  %6s %6s %14s %13s %8s %7d %8d %7s", w, tracker_at (results, t)->label,
        fmt_score (a, bench_curves_p20 (&tot.curves)), fmt_score (b, bench_curves_auc (&tot.curves)),
        fmt_score (c, tot.p20_seq_mean), fmt_score (d, tot.auc_seq_mean),
        fmt_fps (e, tot.fps), tot.curves.frames, tot.failures, fmt_fps (f, decode_ms));
    if (tot.sequences < (int) results->sequences->len)
      fprintf (out, "  (%d of %u sequences)", tot.sequences, results->sequences->len);
    fputc ('\n', out);
  }

  /* Stored results are labelled "reference"; say where they came from. */
  for (guint t = 0; t < results->trackers->len; t++) {
    const BenchTrackerSpec *spec = tracker_at (results, t);
    if (strcmp (spec->label, spec->name) != 0)
      fprintf (out, "  %s: %s\n", spec->label, spec->name);
  }
  fputc ('\n', out);
}

/* Trackers per block of columns, so that wide tables wrap into blocks
 * rather than into unreadable lines. */
#define TABLE_WIDTH 132

static int
cell_width (const BenchResults *results, int at_least)
{
  return label_width (results, at_least - 2) + 2;
}

static guint
trackers_per_block (const BenchResults *results, int fixed, int cell)
{
  int n = (TABLE_WIDTH - fixed) / cell;
  return MAX (1, n);
}

/* Prints @line without the padding of its last cell. */
static void
put_line (FILE *out, GString *line)
{
  fputs (g_strchomp (line->str), out);
  fputc ('\n', out);
}

static void
print_sequence_block (FILE *out, const BenchResults *results, guint first,
    guint last, int name_w, int cell_w)
{
  char a[16], b[16], c[16];

  GString *line = g_string_new (NULL);

  g_string_printf (line, "%-*s %6s", name_w, "sequence", "frames");
  for (guint t = first; t < last; t++)
    g_string_append_printf (line, "  %-*s", cell_w - 2, tracker_at (results, t)->label);
  put_line (out, line);

  for (guint s = 0; s < results->sequences->len; s++) {
    const BenchSequence *seq = sequence_at (results, s);
    g_string_printf (line, "%-*s %6u", name_w, seq->name, seq->frames->len);
    for (guint t = first; t < last; t++) {
      const BenchCell *cell = bench_results_cell (results, t, s);
      char text[64];
      if (cell->run.skipped)
        g_snprintf (text, sizeof text, "(no results)");
      else
        g_snprintf (text, sizeof text, "%s %s %6s",
            fmt_score (a, bench_curves_p20 (&cell->curves)),
            fmt_score (b, bench_curves_auc (&cell->curves)),
            fmt_fps (c, bench_cell_fps (cell)));
      g_string_append_printf (line, "  %-*s", cell_w - 2, text);
    }
    put_line (out, line);
  }
  fputc ('\n', out);
  g_string_free (line, TRUE);
}

static void
print_sequences (FILE *out, const BenchResults *results)
{
  int name_w = sequence_width (results);
  int cell_w = cell_width (results, SEQUENCE_CELL_WIDTH);
  guint per_block = trackers_per_block (results, name_w + 7, cell_w);

  fprintf (out, "Per sequence: P@20, AUC, fps\n");
  for (guint first = 0; first < results->trackers->len; first += per_block)
    print_sequence_block (out, results, first,
        MIN (first + per_block, results->trackers->len), name_w, cell_w);
}

static void
print_attribute_block (FILE *out, const BenchResults *results, guint first,
    guint last, int name_w, int cell_w)
{
  char a[16], b[16];

  GString *line = g_string_new (NULL);

  g_string_printf (line, "%-*s %4s %6s", name_w, "attribute", "seqs", "frames");
  for (guint t = first; t < last; t++)
    g_string_append_printf (line, "  %-*s", cell_w - 2, tracker_at (results, t)->label);
  put_line (out, line);

  for (guint i = 0; i < results->attributes->len; i++) {
    const char *attribute = results->attributes->pdata[i];
    int n_seqs = 0, n_frames = 0;
    for (guint s = 0; s < results->sequences->len; s++) {
      const BenchSequence *seq = sequence_at (results, s);
      if (bench_sequence_has_attribute (seq, attribute)) {
        n_seqs++;
        n_frames += seq->frames->len;
      }
    }
    g_string_printf (line, "%-*s %4d %6d", name_w, attribute, n_seqs, n_frames);
    for (guint t = first; t < last; t++) {
      BenchCurves curves;
      int n;
      char text[32];
      bench_results_attribute (results, t, attribute, &curves, &n);
      if (curves.scored == 0)
        g_snprintf (text, sizeof text, "-");
      else
        g_snprintf (text, sizeof text, "%s %s", fmt_score (a, bench_curves_p20 (&curves)),
            fmt_score (b, bench_curves_auc (&curves)));
      g_string_append_printf (line, "  %-*s", cell_w - 2, text);
    }
    put_line (out, line);
  }
  fputc ('\n', out);
  g_string_free (line, TRUE);
}

static void
print_attributes (FILE *out, const BenchResults *results)
{
  int name_w = (int) strlen ("attribute");
  int cell_w = cell_width (results, ATTRIBUTE_CELL_WIDTH);

  if (results->attributes->len == 0)
    return;
  for (guint i = 0; i < results->attributes->len; i++)
    name_w = MAX (name_w, (int) strlen (results->attributes->pdata[i]));
  guint per_block = trackers_per_block (results, name_w + 12, cell_w);

  fprintf (out, "Per attribute: P@20, AUC over the sequences flagged with it (attributes.txt)\n");
  for (guint first = 0; first < results->trackers->len; first += per_block)
    print_attribute_block (out, results, first,
        MIN (first + per_block, results->trackers->len), name_w, cell_w);
}

void
bench_report_print (FILE *out, const BenchResults *results,
    const BenchReportContext *context)
{
  print_header (out, results, context);
  print_overall (out, results);
  print_confidence (out, results);
  print_sequences (out, results);
  print_attributes (out, results);
  fflush (out);
}

/* ------------------------------------------------------------------- JSON */

static const char *
kind_name (BenchKind kind)
{
  switch (kind) {
    case BENCH_KIND_MCVT: return "mcvt";
    case BENCH_KIND_OPENCV: return "opencv";
    case BENCH_KIND_NETWORK: return "network";
    case BENCH_KIND_STORED: return "stored";
  }
  return "unknown";
}

static void
json_ms (BenchJson *j, const char *key, bool timed, double seconds)
{
  bench_json_key (j, key);
  bench_json_number (j, timed ? seconds * 1000 : NAN);
}

static void
json_scores (BenchJson *j, const BenchCurves *curves)
{
  bench_json_key (j, "p20");
  bench_json_number (j, bench_curves_p20 (curves));
  bench_json_key (j, "auc");
  bench_json_number (j, bench_curves_auc (curves));
}

/* MCVT's stages: frames gated, verified, corrected, found hidden, held
 * lost, and the network's time. */
static void
json_stages (BenchJson *j, const BenchStages *stages)
{
  bench_json_key (j, "gated");
  bench_json_int (j, stages->gated);
  bench_json_key (j, "verified");
  bench_json_int (j, stages->verified);
  bench_json_key (j, "corrected");
  bench_json_int (j, stages->corrected);
  bench_json_key (j, "hidden");
  bench_json_int (j, stages->hidden);
  bench_json_key (j, "lost");
  bench_json_int (j, stages->lost);
  bench_json_key (j, "network_ms");
  bench_json_number (j, stages->network_s * 1000.0);
}

static void
json_overall (BenchJson *j, const BenchTotals *tot)
{
  bench_json_key (j, "overall");
  bench_json_begin_object (j);
  json_scores (j, &tot->curves);
  bench_json_key (j, "p20_seq_mean");
  bench_json_number (j, tot->p20_seq_mean);
  bench_json_key (j, "auc_seq_mean");
  bench_json_number (j, tot->auc_seq_mean);
  bench_json_key (j, "fps");
  bench_json_number (j, tot->fps);
  bench_json_key (j, "frames");
  bench_json_int (j, tot->curves.frames);
  bench_json_key (j, "scored_frames");
  bench_json_int (j, tot->curves.scored);
  bench_json_key (j, "sequences");
  bench_json_int (j, tot->sequences);
  bench_json_key (j, "failures");
  bench_json_int (j, tot->failures);
  json_ms (j, "decode_ms", tot->timed, tot->decode_s);
  json_ms (j, "track_ms", tot->timed, tot->track_s);
  json_stages (j, &tot->stages);
  bench_json_key (j, "confidence_roc_auc");
  bench_json_number (j, tot->confidence_auc);
  bench_json_key (j, "missed_tracking");
  bench_json_number (j, tot->missed_tracking);
  bench_json_end_object (j);
}

static void
json_tracker_sequences (BenchJson *j, const BenchResults *results, int t)
{
  bench_json_key (j, "sequences");
  bench_json_begin_object (j);
  for (guint s = 0; s < results->sequences->len; s++) {
    const BenchCell *cell = bench_results_cell (results, t, s);
    if (cell->run.skipped)
      continue;
    bench_json_key (j, sequence_at (results, s)->name);
    bench_json_begin_object (j);
    json_scores (j, &cell->curves);
    bench_json_key (j, "fps");
    bench_json_number (j, bench_cell_fps (cell));
    bench_json_key (j, "frames");
    bench_json_int (j, cell->curves.frames);
    bench_json_key (j, "scored_frames");
    bench_json_int (j, cell->curves.scored);
    bench_json_key (j, "failures");
    bench_json_int (j, cell->run.failures);
    json_ms (j, "decode_ms", cell->run.timed, cell->run.decode_s);
    json_ms (j, "track_ms", cell->run.timed, cell->run.track_s);
    json_stages (j, &cell->run.stages);
    bench_json_end_object (j);
  }
  bench_json_end_object (j);

  bench_json_key (j, "skipped");
  bench_json_begin_array (j);
  for (guint s = 0; s < results->sequences->len; s++)
    if (bench_results_cell (results, t, s)->run.skipped)
      bench_json_string (j, sequence_at (results, s)->name);
  bench_json_end_array (j);
}

static void
json_tracker_attributes (BenchJson *j, const BenchResults *results, int t)
{
  bench_json_key (j, "attributes");
  bench_json_begin_object (j);
  for (guint i = 0; i < results->attributes->len; i++) {
    BenchCurves curves;
    int n;
    bench_results_attribute (results, t, results->attributes->pdata[i], &curves, &n);
    bench_json_key (j, results->attributes->pdata[i]);
    bench_json_begin_object (j);
    json_scores (j, &curves);
    bench_json_key (j, "frames");
    bench_json_int (j, curves.frames);
    bench_json_key (j, "scored_frames");
    bench_json_int (j, curves.scored);
    bench_json_key (j, "sequences");
    bench_json_int (j, n);
    bench_json_end_object (j);
  }
  bench_json_end_object (j);
}

static void
json_curves (BenchJson *j, const BenchCurves *curves)
{
  bench_json_key (j, "curves");
  bench_json_begin_object (j);
  bench_json_key (j, "precision");
  bench_json_begin_array (j);
  for (int p = 0; p < BENCH_N_PRECISION_POINTS; p++)
    bench_json_number (j, bench_curves_precision (curves, p));
  bench_json_end_array (j);
  bench_json_key (j, "success");
  bench_json_begin_array (j);
  for (int i = 0; i < BENCH_N_SUCCESS_POINTS; i++)
    bench_json_number (j, bench_curves_success (curves, i));
  bench_json_end_array (j);
  bench_json_end_object (j);
}

static void
json_tracker (BenchJson *j, const BenchResults *results, int t)
{
  const BenchTrackerSpec *spec = tracker_at (results, t);
  BenchTotals tot;

  bench_results_totals (results, t, &tot);
  bench_json_key (j, spec->name);
  bench_json_begin_object (j);
  bench_json_key (j, "label");
  bench_json_string (j, spec->label);
  bench_json_key (j, "kind");
  bench_json_string (j, kind_name (spec->info->kind));
  bench_json_key (j, "dir");
  bench_json_string (j, spec->dir);
  json_overall (j, &tot);
  json_tracker_sequences (j, results, t);
  json_tracker_attributes (j, results, t);
  json_curves (j, &tot.curves);
  bench_json_end_object (j);
}

static void
json_cpu (BenchJson *j, const BenchCpu *cpu)
{
  bench_json_key (j, "cpu");
  bench_json_begin_object (j);
  bench_json_key (j, "model");
  bench_json_string (j, cpu->model);
  bench_json_key (j, "avx512");
  bench_json_bool (j, cpu->avx512);
  bench_json_key (j, "opencv_cpu_disable");
  bench_json_string (j, cpu->opencv_cpu_disable);
  bench_json_key (j, "opencv_avx512");
  bench_json_bool (j, bench_cpu_opencv_avx512 (cpu));
  bench_json_end_object (j);
}

static void
json_sequences (BenchJson *j, const BenchResults *results)
{
  bench_json_key (j, "sequences");
  bench_json_begin_object (j);
  for (guint s = 0; s < results->sequences->len; s++) {
    const BenchSequence *seq = sequence_at (results, s);
    int scored = 0;
    for (guint i = 0; i < seq->truth->len; i++)
      scored += bench_box_is_scored (&g_array_index (seq->truth, BenchBox, i));
    bench_json_key (j, seq->name);
    bench_json_begin_object (j);
    bench_json_key (j, "path");
    bench_json_string (j, seq->path);
    bench_json_key (j, "first_frame");
    bench_json_int (j, seq->first_frame);
    bench_json_key (j, "frames");
    bench_json_int (j, seq->frames->len);
    bench_json_key (j, "scored_frames");
    bench_json_int (j, scored);
    bench_json_key (j, "attributes");
    if (seq->has_attributes) {
      bench_json_begin_array (j);
      for (guint a = 0; a < seq->attributes->len; a++)
        bench_json_string (j, seq->attributes->pdata[a]);
      bench_json_end_array (j);
    } else {
      bench_json_null (j);
    }
    bench_json_end_object (j);
  }
  bench_json_end_object (j);
}

static void
json_report (BenchJson *j, const BenchResults *results, const BenchReportContext *ctx)
{
  bench_json_begin_object (j);
  bench_json_key (j, "tool");
  bench_json_string (j, "mcvt-bench");
  bench_json_key (j, "command");
  bench_json_begin_array (j);
  for (int i = 0; i < ctx->argc; i++)
    bench_json_string (j, ctx->argv[i]);
  bench_json_end_array (j);
  bench_json_key (j, "threads");
  bench_json_int (j, ctx->threads);
  bench_json_key (j, "pixels");
  bench_json_string (j, ctx->pixels);
  bench_json_key (j, "idct");
  bench_json_string (j, ctx->idct);
  bench_json_key (j, "start");
  bench_json_number (j, ctx->start);
  bench_json_key (j, "opencv_threads");
  if (ctx->opencv_version)
    bench_json_int (j, ctx->opencv_threads);
  else
    bench_json_null (j);
  bench_json_key (j, "opencv_version");
  bench_json_string (j, ctx->opencv_version);
  json_cpu (j, ctx->cpu);
  bench_json_key (j, "peak_rss_mb");
  bench_json_number (j, ctx->peak_rss_mb);
  bench_json_key (j, "wall_s");
  bench_json_number (j, ctx->wall_s);
  bench_json_key (j, "skipped_sequences");
  bench_json_begin_array (j);
  for (guint i = 0; ctx->skipped && i < ctx->skipped->len; i++)
    bench_json_string (j, ctx->skipped->pdata[i]);
  bench_json_end_array (j);
  json_sequences (j, results);
  bench_json_key (j, "trackers");
  bench_json_begin_object (j);
  for (guint t = 0; t < results->trackers->len; t++)
    json_tracker (j, results, t);
  bench_json_end_object (j);
  bench_json_end_object (j);
}

bool
bench_report_write_json (const char *path, const BenchResults *results,
    const BenchReportContext *context, GError **error)
{
  FILE *f = fopen (path, "w");
  if (!f) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_IO, "%s: cannot write: %s",
        path, g_strerror (errno));
    return false;
  }
  BenchJson json;
  bench_json_init (&json, f);
  json_report (&json, results, context);
  return bench_close_written (f, path, error);
}
