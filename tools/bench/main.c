/* mcvt-bench: the one-pass (OPE) benchmark of MCVT against OpenCV's trackers
 * on OTB-layout sequences.
 *
 *   mcvt-bench --trackers mcvt-cf,csrt,kcf --json out/bench.json \
 *       --plots out/plots ../shared/data
 *
 * main() parses the command line, finds the sequences, runs every tracker on
 * every sequence, and hands the results to the report, the result files and
 * the plots. Everything else lives in the files named in the includes. */
#include "boxfile.h"
#include "cpu.h"
#include "error.h"
#include "opencv.h"
#include "overrides.h"
#include "plot.h"
#include "progress.h"
#include "report.h"
#include "results.h"
#include "run.h"
#include "sequence.h"
#include "trackers.h"

#include <errno.h>
#include <getopt.h>
#include <glib.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

#define DEFAULT_TRACKERS "mcvt-cf,csrt,kcf"

enum { EXIT_DATA_ERROR = 1, EXIT_USAGE = 2 };

typedef struct {
  const char *trackers;
  const char *json;
  const char *results_dir;
  const char *plots_dir;
  BenchDecoding decoding;  /* --pixels, --idct */
  int threads;
  double start;  /* --start: the fraction of each sequence cut before its run */
  BenchOverrides *overrides;  /* --param */
  char **paths;
  int n_paths;
} Options;

/* -------------------------------------------------------------- the CLI */

static void
print_help (FILE *out)
{
  int n;
  const BenchTrackerInfo *table = bench_trackers_table (&n);

  fputs (
      "Usage: mcvt-bench [OPTION]... PATH...\n"
      "Runs trackers over OTB-layout sequences, one pass each (OPE) from the first\n"
      "ground-truth box, and scores them: precision at 20 px (P@20) and success AUC.\n"
      "\n"
      "PATH is a sequence folder (img/ with the frames as JPEG files, .jpg or .jpeg,\n"
      "groundtruth_rect.txt with an x,y,w,h line per frame, optionally\n"
      "attributes.txt) or a folder holding sequence folders at any depth; folders\n"
      "without img/ are walked into, not run. The frames must be numbered (or none\n"
      "of them) and of one size. A sequence folder below PATH that does not load\n"
      "is skipped and named (stderr, the tables, the JSON); PATH itself must load.\n"
      "\n"
      "Options:\n"
      "  -t, --trackers LIST  comma-separated trackers to run\n"
      "                       (default: " DEFAULT_TRACKERS ": MCVT's filters against\n"
      "                       OpenCV's strongest and its classic correlation filter)\n"
      "  -j, --json FILE      write the whole report to FILE as JSON\n"
      "  -r, --results DIR    write DIR/<tracker>/<sequence>.txt: an x,y,w,h line per\n"
      "                       frame, the first being the start box (\"reference=DIR\"\n"
      "                       is written as reference/)\n"
      "  -p, --plots DIR      write DIR/precision.png and DIR/success.png\n"
      "      --pixels FORMAT  bgr (default) or i420: decode the frames into the planes\n"
      "                       GStreamer's jpegdec gives (4:2:0 JPEGs, its default\n"
      "                       fast IDCT), so that MCVT's trackers see the pixels of a\n"
      "                       `multifilesrc ! jpegdec` pipeline; MCVT trackers only\n"
      "      --idct METHOD    slow, fast or float: the inverse DCT libjpeg runs, instead\n"
      "                       of the decoding's own (slow for bgr, as cv::imread; fast\n"
      "                       for i420, as jpegdec; jpegdec idct-method=islow|float\n"
      "                       gives i420 with slow|float): a result that changes with\n"
      "                       it turns on the decoder's rounding\n"
      "      --start F        start each sequence at the fraction F (0 <= F < 1) of its\n"
      "                       frames, on the first frame from there whose ground truth\n"
      "                       is a box, and score it from there: a later segment of\n"
      "                       OTB's temporal robustness evaluation (TRE); default 0,\n"
      "                       the first frame; not for stored results\n"
      "      --threads N      threads OpenCV may use when it is loaded (default 1: each\n"
      "                       tracker runs on one thread, as on the target board)\n"
      "      --param N=V      set the McvtParams field N to V on every MCVT tracker\n"
      "                       (repeatable; the names are listed below)\n"
      "  -h, --help           print this help and exit\n"
      "\n"
      "Trackers:\n", out);
  for (int i = 0; i < n; i++) {
    char *name = g_strconcat (table[i].name,
        table[i].kind == BENCH_KIND_STORED ? "=DIR" : "", NULL);
    fprintf (out, "  %-15s%s\n", name, table[i].summary);
    g_free (name);
  }
  char *names = bench_overrides_names ();
  fprintf (out, "\n--param names: %s\n", names);
  g_free (names);
  fputs (
      "\n"
      "Scoring (the OTB toolkit's OPE; frames whose ground truth is NaN or has zero\n"
      "size are not scored, as in the UAV123 toolkit; frame 1 is scored):\n"
      "  P@20  fraction of frames whose centre error is <= 20 px\n"
      "  AUC   mean over IoU thresholds 0, 0.05, ..., 1 of the fraction of frames\n"
      "        with IoU > threshold\n"
      "Both are frame-weighted over all sequences and also given as the mean over\n"
      "sequences, and per attribute (over the sequences flagged with it). fps counts\n"
      "the tracker's init and track calls only; JPEG decoding is timed apart. When a\n"
      "tracker fails on a frame, its previous box is kept and the failure counted.\n"
      "\n"
      "Sequences are named by their folder's base name; where two share one, by as\n"
      "many trailing path components as tell them apart (e.g. DTB70/Gull2).\n"
      "Progress goes to stderr, the tables to stdout. Both give the peak memory of\n"
      "the whole run: the most resident memory it had (VmHWM), OpenCV's included\n"
      "when it was loaded.\n"
      "\n"
      "Frames are decoded with libjpeg into BGR, by default the pixels cv::imread gives\n"
      "(--pixels and --idct choose others). A frame that is not a JPEG, or whose data\n"
      "is damaged (truncated, corrupt), stops the run; harmless warnings (extraneous\n"
      "bytes) are noted on the tracker's line.\n"
      "\n"
      "OpenCV's trackers and --plots live in a module, " BENCH_OPENCV_MODULE_NAME ", loaded\n"
      "only when the run asks for one of them: a run of MCVT's trackers alone loads\n"
      "neither OpenCV's trackers nor its image codecs (and the ~140 libraries they\n"
      "bring), so its peak memory is MCVT's and the harness's. The module is loaded\n"
      "from $" BENCH_OPENCV_MODULE_ENV " when that is set, else from the folder of this\n"
      "executable, else from\n"
      "  ", out);
  fputs (bench_opencv_installed_path (), out);
  fputs (
      "\n"
      "\n"
      "Exit status: 0 on success, 1 when a sequence, frame, file, tracker or the\n"
      "module fails, 2 on a bad command line.\n", out);
}

static bool
parse_int (const char *text, int *value)
{
  char *end;
  long v = strtol (text, &end, 10);
  if (end == text || *end || v < 1 || v > 1024)
    return false;
  *value = (int) v;
  return true;
}

/* A number in [0, 1), all of @text. */
static bool
parse_fraction (const char *text, double *value)
{
  char *end;
  double v = g_ascii_strtod (text, &end);
  if (end == text || *end || !(v >= 0 && v < 1))
    return false;
  *value = v;
  return true;
}

/* An option's value by its name. */
typedef struct {
  const char *name;
  int value;
} Choice;

static const Choice PIXELS_CHOICES[] = {
  { "bgr", BENCH_PIXELS_BGR }, { "i420", BENCH_PIXELS_I420 }, { NULL, 0 },
};
static const Choice IDCT_CHOICES[] = {
  { "slow", BENCH_IDCT_SLOW }, { "fast", BENCH_IDCT_FAST }, { "float", BENCH_IDCT_FLOAT },
  { NULL, 0 },
};

/* The value of the one of --@option's @choices (ended by a NULL name) named
 * @text; false, said on stderr with the names it takes, when it is none. */
static bool
parse_choice (const char *option, const char *text, const Choice *choices, int *value)
{
  for (const Choice *c = choices; c->name; c++)
    if (strcmp (text, c->name) == 0) {
      *value = c->value;
      return true;
    }
  fprintf (stderr, "mcvt-bench: --%s takes", option);
  for (const Choice *c = choices; c->name; c++)
    fprintf (stderr, "%s %s", c == choices ? "" : c[1].name ? "," : " or", c->name);
  fprintf (stderr, ", not \"%s\"\n", text);
  return false;
}

/* The name of @value among @choices. */
static const char *
choice_name (const Choice *choices, int value)
{
  for (const Choice *c = choices; c->name; c++)
    if (c->value == value)
      return c->name;
  g_assert_not_reached ();
}

/* Returns -1 to go on, or the exit status. */
static int
parse_options (int argc, char **argv, Options *opt)
{
  enum { OPT_THREADS = 1000, OPT_PIXELS, OPT_IDCT, OPT_PARAM, OPT_START };
  static const struct option longopts[] = {
    { "trackers", required_argument, NULL, 't' },
    { "json", required_argument, NULL, 'j' },
    { "results", required_argument, NULL, 'r' },
    { "plots", required_argument, NULL, 'p' },
    { "threads", required_argument, NULL, OPT_THREADS },
    { "pixels", required_argument, NULL, OPT_PIXELS },
    { "idct", required_argument, NULL, OPT_IDCT },
    { "start", required_argument, NULL, OPT_START },
    { "param", required_argument, NULL, OPT_PARAM },
    { "help", no_argument, NULL, 'h' },
    { NULL, 0, NULL, 0 },
  };
  int c, choice;

  *opt = (Options) { .trackers = DEFAULT_TRACKERS, .threads = 1,
    .overrides = bench_overrides_new () };
  while ((c = getopt_long (argc, argv, "t:j:r:p:h", longopts, NULL)) != -1) {
    switch (c) {
      case 't': opt->trackers = optarg; break;
      case 'j': opt->json = optarg; break;
      case 'r': opt->results_dir = optarg; break;
      case 'p': opt->plots_dir = optarg; break;
      case OPT_PIXELS:
        if (!parse_choice ("pixels", optarg, PIXELS_CHOICES, &choice))
          return EXIT_USAGE;
        opt->decoding.pixels = choice;
        break;
      case OPT_IDCT:
        if (!parse_choice ("idct", optarg, IDCT_CHOICES, &choice))
          return EXIT_USAGE;
        opt->decoding.idct = choice;
        break;
      case OPT_PARAM: {
        GError *error = NULL;
        if (!bench_overrides_add (opt->overrides, optarg, &error)) {
          fprintf (stderr, "mcvt-bench: %s\n", error->message);
          g_error_free (error);
          return EXIT_USAGE;
        }
        break;
      }
      case OPT_START:
        if (!parse_fraction (optarg, &opt->start)) {
          fprintf (stderr, "mcvt-bench: --start wants a fraction from 0 to below 1, not \"%s\"\n", optarg);
          return EXIT_USAGE;
        }
        break;
      case OPT_THREADS:
        if (!parse_int (optarg, &opt->threads)) {
          fprintf (stderr, "mcvt-bench: --threads wants a whole number from 1, not \"%s\"\n", optarg);
          return EXIT_USAGE;
        }
        break;
      case 'h':
        print_help (stdout);
        return EXIT_SUCCESS;
      default:
        fputs ("Try 'mcvt-bench --help'.\n", stderr);
        return EXIT_USAGE;
    }
  }
  if (optind >= argc) {
    fputs ("mcvt-bench: no PATH given (a sequence folder or a folder of them)\n"
        "Try 'mcvt-bench --help'.\n", stderr);
    return EXIT_USAGE;
  }
  opt->paths = argv + optind;
  opt->n_paths = argc - optind;
  return -1;
}

/* ---------------------------------------------------------------- outputs */

static bool
make_dir (const char *path, GError **error)
{
  if (g_mkdir_with_parents (path, 0755) == 0)
    return true;
  g_set_error (error, BENCH_ERROR, BENCH_ERROR_IO, "%s: cannot create the folder: %s",
      path, g_strerror (errno));
  return false;
}

/* Fails now rather than after an hour of tracking. */
static bool
check_outputs (const Options *opt, GError **error)
{
  if (opt->results_dir && !make_dir (opt->results_dir, error))
    return false;
  if (opt->plots_dir && !make_dir (opt->plots_dir, error))
    return false;
  if (opt->json) {
    char *dir = g_path_get_dirname (opt->json);
    bool ok = g_file_test (dir, G_FILE_TEST_IS_DIR);
    if (!ok)
      g_set_error (error, BENCH_ERROR, BENCH_ERROR_IO,
          "%s: cannot write the JSON there: %s is not a folder", opt->json, dir);
    g_free (dir);
    if (!ok)
      return false;
  }
  return true;
}

/* DIR/<tracker label>/<sequence name>.txt; a name like DTB70/Gull2 makes a
 * sub-folder. */
static bool
write_result_file (const char *dir, const BenchTrackerSpec *spec,
    const BenchSequence *seq, const BenchRun *run, GError **error)
{
  char *file = g_strconcat (seq->name, ".txt", NULL);
  char *path = g_build_filename (dir, spec->label, file, NULL);
  char *parent = g_path_get_dirname (path);
  bool ok = make_dir (parent, error)
      && bench_boxfile_write (path, (const BenchBox *) run->boxes->data, run->boxes->len, error);
  g_free (parent);
  g_free (path);
  g_free (file);
  return ok;
}

/* One tracker's overall curves as the plots take them. */
typedef struct {
  char *label;  /* "reference (5/12 seq)" when it covers only some sequences */
  double p20, auc;
  double precision[BENCH_N_PRECISION_POINTS];
  double success[BENCH_N_SUCCESS_POINTS];
} PlotData;

static void
plot_data (const BenchResults *results, int t, PlotData *data)
{
  const BenchTrackerSpec *spec = results->trackers->pdata[t];
  BenchTotals tot;

  bench_results_totals (results, t, &tot);
  for (int p = 0; p < BENCH_N_PRECISION_POINTS; p++)
    data->precision[p] = bench_curves_precision (&tot.curves, p);
  for (int i = 0; i < BENCH_N_SUCCESS_POINTS; i++)
    data->success[i] = bench_curves_success (&tot.curves, i);
  data->p20 = bench_curves_p20 (&tot.curves);
  data->auc = bench_curves_auc (&tot.curves);
  if (tot.sequences < (int) results->sequences->len)
    data->label = g_strdup_printf ("%s (%d/%u seq)", spec->label, tot.sequences,
        results->sequences->len);
  else
    data->label = g_strdup (spec->label);
}

static bool
write_plots (const BenchOpencvModule *opencv, const char *dir,
    const BenchResults *results, GError **error)
{
  int n = results->trackers->len;
  PlotData *data = g_new0 (PlotData, n);
  BenchPlotCurve *precision = g_new (BenchPlotCurve, n);
  BenchPlotCurve *success = g_new (BenchPlotCurve, n);
  double x_precision[BENCH_N_PRECISION_POINTS], x_success[BENCH_N_SUCCESS_POINTS];
  int frames = 0;

  for (int p = 0; p < BENCH_N_PRECISION_POINTS; p++)
    x_precision[p] = p;
  for (int i = 0; i < BENCH_N_SUCCESS_POINTS; i++)
    x_success[i] = bench_success_threshold (i);
  for (guint s = 0; s < results->sequences->len; s++)
    frames += ((BenchSequence *) results->sequences->pdata[s])->frames->len;

  /* The colour follows the --trackers order, so it is the same in both. */
  for (int t = 0; t < n; t++) {
    plot_data (results, t, &data[t]);
    precision[t] = (BenchPlotCurve) { data[t].label, data[t].p20, data[t].precision, t };
    success[t] = (BenchPlotCurve) { data[t].label, data[t].auc, data[t].success, t };
  }

  char *subtitle = g_strdup_printf ("%u sequences, %d frames", results->sequences->len, frames);
  BenchPlotAxes pa = { "Precision plots of OPE", subtitle, "Location error threshold",
      "Precision", x_precision, BENCH_N_PRECISION_POINTS, BENCH_PRECISION_MAX_PX, 5,
      BENCH_LEGEND_LOWER_RIGHT };
  BenchPlotAxes sa = { "Success plots of OPE", subtitle, "Overlap threshold",
      "Success rate", x_success, BENCH_N_SUCCESS_POINTS, 1, 0.1, BENCH_LEGEND_LOWER_LEFT };
  char *precision_png = g_build_filename (dir, "precision.png", NULL);
  char *success_png = g_build_filename (dir, "success.png", NULL);

  bool ok = opencv->plot_write (precision_png, &pa, precision, n, error)
      && opencv->plot_write (success_png, &sa, success, n, error);

  g_free (precision_png);
  g_free (success_png);
  g_free (subtitle);
  for (int t = 0; t < n; t++)
    g_free (data[t].label);
  g_free (data);
  g_free (success);
  g_free (precision);
  return ok;
}

/* The peak resident set size of this program, MB (2^20 bytes): VmHWM in
 * /proc/self/status. getrusage()'s ru_maxrss only when that cannot be read:
 * Linux carries ru_maxrss over execve(), so it also counts the process that
 * forked mcvt-bench (a Python test harness: some 15 MB). */
static double
peak_rss_mb (void)
{
  char *status;
  if (g_file_get_contents ("/proc/self/status", &status, NULL, NULL)) {
    const char *hwm = strstr (status, "\nVmHWM:");
    long kb = hwm ? strtol (hwm + strlen ("\nVmHWM:"), NULL, 10) : 0;
    g_free (status);
    if (kb > 0)
      return kb / 1024.0;
  }
  struct rusage usage;
  if (getrusage (RUSAGE_SELF, &usage) != 0)
    return -1;
  return usage.ru_maxrss / 1024.0;  /* Linux gives kilobytes */
}

/* --------------------------------------------------------------- the run */

/* The first of @trackers of @kind, or NULL. */
static const BenchTrackerSpec *
first_of_kind (GPtrArray *trackers, BenchKind kind)
{
  for (guint t = 0; t < trackers->len; t++)
    if (((const BenchTrackerSpec *) trackers->pdata[t])->info->kind == kind)
      return trackers->pdata[t];
  return NULL;
}

/* OpenCV's trackers take BGR only: --pixels i420 is for MCVT's. */
static bool
check_pixels (const Options *opt, GPtrArray *trackers, GError **error)
{
  const BenchTrackerSpec *opencv = first_of_kind (trackers, BENCH_KIND_OPENCV);

  if (opt->decoding.pixels == BENCH_PIXELS_I420 && opencv) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_USAGE,
        "%s takes BGR frames only; --pixels i420 is for MCVT's trackers", opencv->label);
    return false;
  }
  return true;
}

/* Stored results hold a box for every frame from the first: they cannot
 * start later. */
static bool
check_start (const Options *opt, GPtrArray *trackers, GError **error)
{
  const BenchTrackerSpec *stored = first_of_kind (trackers, BENCH_KIND_STORED);

  if (opt->start > 0 && stored) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_USAGE,
        "%s: stored results start at frame 1; --start is for trackers that run", stored->label);
    return false;
  }
  return true;
}

/* Whether the run needs mcvt-bench-opencv.so: an OpenCV tracker, or plots. */
static bool
needs_opencv (const Options *opt, GPtrArray *trackers)
{
  return opt->plots_dir || first_of_kind (trackers, BENCH_KIND_OPENCV);
}

/* Whether a tracker of the run decodes the frames (stored results do not). */
static bool
decodes_frames (GPtrArray *trackers)
{
  for (guint t = 0; t < trackers->len; t++)
    if (((BenchTrackerSpec *) trackers->pdata[t])->info->kind != BENCH_KIND_STORED)
      return true;
  return false;
}

/* The skipped folders are said at once, not only in the report at the end. */
static bool
find_sequences (const Options *opt, GPtrArray *trackers, GPtrArray *sequences,
    GPtrArray *skipped, GError **error)
{
  bool decoded = decodes_frames (trackers);
  for (int i = 0; i < opt->n_paths; i++)
    if (!bench_sequences_find (opt->paths[i], decoded, sequences, skipped, error))
      return false;
  for (guint i = 0; i < skipped->len; i++)
    fprintf (stderr, "mcvt-bench: skipped: %s\n", (const char *) skipped->pdata[i]);
  bench_sequences_name (sequences);
  return true;
}

/* --start: every sequence cut to its later segment. */
static bool
start_sequences (const Options *opt, GPtrArray *sequences, GError **error)
{
  for (guint s = 0; opt->start > 0 && s < sequences->len; s++)
    if (!bench_sequence_start_at (sequences->pdata[s], opt->start, error))
      return false;
  return true;
}

static void
note_run (BenchProgress *progress, const BenchTrackerSpec *spec,
    const BenchSequence *seq, const BenchCell *cell)
{
  if (cell->run.skipped) {
    bench_progress_clear (progress);
    fprintf (stderr, "  %-12s note: no %s.txt in %s; %s skipped for this tracker\n",
        spec->label, seq->base, spec->dir, seq->name);
    return;
  }
  bench_progress_done (progress, spec->label, bench_curves_p20 (&cell->curves),
      bench_curves_auc (&cell->curves), bench_cell_fps (cell), cell->run.failures,
      cell->run.note);
}

static bool
run_all (const Options *opt, BenchResults *results, GError **error)
{
  BenchProgress progress;
  bench_progress_init (&progress, results->sequences->len);

  /* Sequence by sequence, so the progress reads like the per-sequence table
   * and every tracker has met the first sequence (and failed early, say on a
   * missing Colour-Names table) within seconds. */
  for (guint s = 0; s < results->sequences->len; s++) {
    const BenchSequence *seq = results->sequences->pdata[s];
    bench_progress_sequence (&progress, s, seq->name, seq->frames->len);
    for (guint t = 0; t < results->trackers->len; t++) {
      const BenchTrackerSpec *spec = results->trackers->pdata[t];
      BenchCell *cell = bench_results_cell (results, t, s);
      if (!bench_run_sequence (spec, seq, opt->decoding, &progress, &cell->run, error)) {
        bench_progress_clear (&progress);
        return false;
      }
      bench_cell_score (cell, seq);
      note_run (&progress, spec, seq, cell);
      if (opt->results_dir && !cell->run.skipped
          && !write_result_file (opt->results_dir, spec, seq, &cell->run, error))
        return false;
    }
  }
  return true;
}

int
main (int argc, char **argv)
{
  Options opt;
  GError *error = NULL;
  GPtrArray *trackers = NULL;
  const BenchOpencvModule *opencv = NULL;
  int opencv_threads = 0;
  GPtrArray *sequences = g_ptr_array_new_with_free_func ((GDestroyNotify) bench_sequence_free);
  GPtrArray *skipped = g_ptr_array_new_with_free_func (g_free);
  BenchResults *results = NULL;
  BenchCpu cpu = { 0 };
  int status = parse_options (argc, argv, &opt);
  gint64 start = g_get_monotonic_time ();

  if (status >= 0)
    goto out;
  status = EXIT_DATA_ERROR;

  if (!(trackers = bench_tracker_specs_parse (opt.trackers, &error))) {
    status = EXIT_USAGE;
    goto out;
  }
  for (guint t = 0; t < trackers->len; t++)
    ((BenchTrackerSpec *) trackers->pdata[t])->overrides = opt.overrides;
  if (!check_pixels (&opt, trackers, &error) || !check_start (&opt, trackers, &error)) {
    status = EXIT_USAGE;
    goto out;
  }
  if (!check_outputs (&opt, &error))
    goto out;
  /* Loaded now, if at all, so that a missing module fails the run before
   * anything is tracked, and OpenCV's threads are set before its first
   * tracker. */
  if (needs_opencv (&opt, trackers)) {
    if (!(opencv = bench_opencv_load (&error)))
      goto out;
    opencv_threads = opencv->set_threads (opt.threads);
  }
  if (!find_sequences (&opt, trackers, sequences, skipped, &error)
      || !start_sequences (&opt, sequences, &error))
    goto out;

  results = bench_results_new (trackers, sequences);
  if (!run_all (&opt, results, &error))
    goto out;
  bench_cpu_read (&cpu);

  BenchReportContext context = { argc, argv, opt.threads,
      choice_name (PIXELS_CHOICES, opt.decoding.pixels),
      choice_name (IDCT_CHOICES, bench_decoding_idct (opt.decoding)), opt.start,
      opencv ? opencv->version : NULL, opencv_threads, &cpu,
      peak_rss_mb (), (g_get_monotonic_time () - start) / 1e6, skipped };
  bench_report_print (stdout, results, &context);
  if (opt.json && !bench_report_write_json (opt.json, results, &context, &error))
    goto out;
  if (opt.plots_dir && !write_plots (opencv, opt.plots_dir, results, &error))
    goto out;
  status = EXIT_SUCCESS;

out:
  if (error) {
    fprintf (stderr, "mcvt-bench: error: %s\n", error->message);
    if (error->code == BENCH_ERROR_USAGE)
      fputs ("Try 'mcvt-bench --help'.\n", stderr);
    g_error_free (error);
  }
  bench_results_free (results);
  bench_cpu_clear (&cpu);
  g_ptr_array_unref (sequences);
  g_ptr_array_unref (skipped);
  if (trackers)
    g_ptr_array_unref (trackers);
  bench_overrides_free (opt.overrides);
  return status;
}
