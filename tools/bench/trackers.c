/* The table of trackers and the harness that runs any of them: MCVT through
 * lib/mcvt.h, OpenCV's through the table of mcvt-bench-opencv.so (opencv.h),
 * loaded by the first OpenCV tracker created. */
#include "trackers.h"

#include "error.h"
#include "opencv.h"

#include <math.h>
#include <string.h>

/* ------------------------------------------------------------------ table */

/* The full tracker: the library's defaults, with the network's cues. */
static void
mcvt_full (McvtParams *params)
{
  params->cues = MCVT_CUES_WITH_NETWORK;
  params->verify = MCVT_VERIFY_GATED;
}

static void
mcvt_always (McvtParams *params)
{
  params->cues = MCVT_CUES_WITH_NETWORK;
  params->verify = MCVT_VERIFY_ALWAYS;
}

/* The correlation filters alone: the gate is computed, nothing acts on it. */
static void
cues_all (McvtParams *params)
{
  params->cues = MCVT_CUES_ALL;
  params->verify = MCVT_VERIFY_OFF;
}

static void
cue_hog (McvtParams *params)
{
  params->cues = MCVT_CUE_BIT (MCVT_CUE_HOG);
  params->verify = MCVT_VERIFY_OFF;
}

static void
cue_gray (McvtParams *params)
{
  params->cues = MCVT_CUE_BIT (MCVT_CUE_GRAY);
  params->verify = MCVT_VERIFY_OFF;
}

static void
cue_cn (McvtParams *params)
{
  params->cues = MCVT_CUE_BIT (MCVT_CUE_CN);
  params->verify = MCVT_VERIFY_OFF;
}

/* OpenCV's KCF and MOSSE keep their box and model when they report a loss,
 * so after one they search the old place and rarely recover; their scores
 * say as much about that check as about the filters. kcf-ungated turns the
 * check off. */
static const BenchTrackerInfo table[] = {
  { "mcvt", BENCH_KIND_MCVT, "MCVT: the fHOG filter, ISLR gate, the Siamese network tracking on its schedule", mcvt_full, NULL },
  { "mcvt-always", BENCH_KIND_MCVT, "MCVT with the network on every frame (gate bypassed)", mcvt_always, NULL },
  { "mcvt-cf", BENCH_KIND_MCVT, "MCVT's correlation filters on fHOG, gray and CN, fused", cues_all, NULL },
  { "mcvt-hog", BENCH_KIND_MCVT, "MCVT's correlation filter on the fHOG cue alone", cue_hog, NULL },
  { "mcvt-gray", BENCH_KIND_MCVT, "MCVT's correlation filter on the grayscale cue alone", cue_gray, NULL },
  { "mcvt-cn", BENCH_KIND_MCVT, "MCVT's correlation filter on the Colour-Names cue alone", cue_cn, NULL },
  { "nanotrack", BENCH_KIND_NETWORK, "NanoTrack v2 alone on every frame, through the library's network code", NULL, NULL },
  { "csrt", BENCH_KIND_OPENCV, "OpenCV CSRT (cv::TrackerCSRT)", NULL, "csrt" },
  { "kcf", BENCH_KIND_OPENCV, "OpenCV KCF (cv::TrackerKCF); stalls after a reported loss", NULL, "kcf" },
  { "kcf-ungated", BENCH_KIND_OPENCV, "OpenCV KCF, loss check off (detect_thresh -inf), as published", NULL, "kcf-ungated" },
  { "mil", BENCH_KIND_OPENCV, "OpenCV MIL (cv::TrackerMIL)", NULL, "mil" },
  { "mosse", BENCH_KIND_OPENCV, "OpenCV MOSSE (cv::legacy::TrackerMOSSE); stalls like kcf", NULL, "mosse" },
  { "medianflow", BENCH_KIND_OPENCV, "OpenCV MedianFlow (cv::legacy::TrackerMedianFlow)", NULL, "medianflow" },
  { "reference", BENCH_KIND_STORED, "stored result files DIR/<sequence>.txt (fps unknown)", NULL, NULL },
};

const BenchTrackerInfo *
bench_trackers_table (int *n)
{
  *n = G_N_ELEMENTS (table);
  return table;
}

static const BenchTrackerInfo *
lookup (const char *name)
{
  for (size_t i = 0; i < G_N_ELEMENTS (table); i++)
    if (strcmp (table[i].name, name) == 0)
      return &table[i];
  return NULL;
}

/* ------------------------------------------------------------------ specs */

void
bench_tracker_spec_free (BenchTrackerSpec *spec)
{
  if (!spec)
    return;
  g_free (spec->name);
  g_free (spec->label);
  g_free (spec->dir);
  g_free (spec);
}

static bool
label_taken (GPtrArray *specs, const char *label)
{
  for (guint i = 0; i < specs->len; i++)
    if (strcmp (((BenchTrackerSpec *) specs->pdata[i])->label, label) == 0)
      return true;
  return false;
}

/* The table name with anything but [A-Za-z0-9._-] replaced, made unique by
 * a "-2", "-3" suffix (two reference= folders give reference, reference-2). */
static char *
make_label (GPtrArray *specs, const char *table_name)
{
  char *base = g_strdup (table_name);
  for (char *p = base; *p; p++)
    if (!g_ascii_isalnum (*p) && *p != '.' && *p != '_' && *p != '-')
      *p = '_';
  char *label = g_strdup (base);
  for (int n = 2; label_taken (specs, label); n++) {
    g_free (label);
    label = g_strdup_printf ("%s-%d", base, n);
  }
  g_free (base);
  return label;
}

static BenchTrackerSpec *
parse_one (const char *text, GPtrArray *specs, GError **error)
{
  const char *eq = strchr (text, '=');
  char *table_name = eq ? g_strndup (text, eq - text) : g_strdup (text);
  const BenchTrackerInfo *info = lookup (table_name);
  BenchTrackerSpec *spec = NULL;

  if (!info) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_USAGE,
        "unknown tracker \"%s\" (see --help for the list)", text);
  } else if (info->kind == BENCH_KIND_STORED && (!eq || !eq[1])) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_USAGE,
        "%s needs a folder of result files: %s=DIR", text, table_name);
  } else if (info->kind != BENCH_KIND_STORED && eq) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_USAGE,
        "tracker %s takes no \"=...\" (in \"%s\")", table_name, text);
  } else if (eq && !g_file_test (eq + 1, G_FILE_TEST_IS_DIR)) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_USAGE,
        "%s: %s is not a folder", text, eq + 1);
  } else {
    spec = g_new0 (BenchTrackerSpec, 1);
    spec->name = g_strdup (text);
    spec->info = info;
    spec->dir = eq ? g_strdup (eq + 1) : NULL;
    spec->label = make_label (specs, table_name);
  }
  g_free (table_name);
  return spec;
}

GPtrArray *
bench_tracker_specs_parse (const char *list, GError **error)
{
  GPtrArray *specs = g_ptr_array_new_with_free_func ((GDestroyNotify) bench_tracker_spec_free);
  char **names = g_strsplit (list, ",", -1);

  for (char **n = names; *n; n++) {
    char *name = g_strstrip (*n);
    if (!*name) {
      g_set_error (error, BENCH_ERROR, BENCH_ERROR_USAGE,
          "empty tracker name in --trackers \"%s\"", list);
      goto fail;
    }
    for (guint i = 0; i < specs->len; i++) {
      if (strcmp (((BenchTrackerSpec *) specs->pdata[i])->name, name) == 0) {
        g_set_error (error, BENCH_ERROR, BENCH_ERROR_USAGE,
            "tracker %s is listed twice in --trackers", name);
        goto fail;
      }
    }
    BenchTrackerSpec *spec = parse_one (name, specs, error);
    if (!spec)
      goto fail;
    g_ptr_array_add (specs, spec);
  }
  if (specs->len == 0) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_USAGE, "--trackers lists no tracker");
    goto fail;
  }
  g_strfreev (names);
  return specs;

fail:
  g_strfreev (names);
  g_ptr_array_unref (specs);
  return NULL;
}

/* ---------------------------------------------------------------- harness */

struct _BenchTracker {
  const BenchTrackerInfo *info;
  McvtTracker *mcvt;
  McvtVerifier *network;            /* NETWORK: the verifier and ... */
  McvtBox network_box;              /* ... where it has the target */
  const BenchOpencvModule *opencv;  /* with peer */
  BenchPeer *peer;
};

static void
image_of (McvtImage *image, const BenchFrame *frame)
{
  if (frame->pixels == BENCH_PIXELS_I420) {
    *image = (McvtImage) { .format = MCVT_FORMAT_I420, .width = frame->width,
      .height = frame->height };
    for (int i = 0; i < 3; i++) {
      image->plane[i] = frame->planes[i];
      image->stride[i] = frame->strides[i];
    }
    return;
  }
  mcvt_image_init_packed (image, MCVT_FORMAT_BGR, frame->width, frame->height,
      frame->data, frame->stride);
}

BenchTracker *
bench_tracker_new (const BenchTrackerSpec *spec, GError **error)
{
  const BenchTrackerInfo *info = spec->info;
  BenchTracker *tracker = g_new0 (BenchTracker, 1);
  tracker->info = info;

  if (info->kind == BENCH_KIND_MCVT) {
    McvtParams params;
    McvtError mcvt_error = { 0 };
    mcvt_params_init (&params);
    info->setup (&params);
    bench_overrides_apply (spec->overrides, &params);
    tracker->mcvt = mcvt_tracker_new (&params, &mcvt_error);
    if (!tracker->mcvt) {
      g_set_error (error, BENCH_ERROR, BENCH_ERROR_TRACKER, "%s: %s", info->name,
          mcvt_error.message[0] ? mcvt_error.message : "cannot create the tracker");
      g_free (tracker);
      return NULL;
    }
  } else if (info->kind == BENCH_KIND_NETWORK) {
    McvtError mcvt_error = { 0 };
    tracker->network = mcvt_verifier_new (NULL, &mcvt_error);
    if (!tracker->network) {
      g_set_error (error, BENCH_ERROR, BENCH_ERROR_TRACKER, "%s: %s", info->name,
          mcvt_error.message[0] ? mcvt_error.message : "cannot load the network");
      g_free (tracker);
      return NULL;
    }
  } else if (info->kind == BENCH_KIND_OPENCV) {
    tracker->opencv = bench_opencv_load (error);
    tracker->peer = tracker->opencv ? tracker->opencv->peer_new (info->peer, error) : NULL;
    if (!tracker->peer) {
      g_free (tracker);
      return NULL;
    }
  } else {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_TRACKER,
        "%s: stored results are not a tracker that runs", info->name);
    g_free (tracker);
    return NULL;
  }
  return tracker;
}

bool
bench_tracker_init (BenchTracker *tracker, const BenchFrame *frame,
    const BenchBox *box, GError **error)
{
  if (tracker->peer)
    return tracker->opencv->peer_init (tracker->peer, frame, box, error);

  McvtImage image;
  McvtBox start = { box->x, box->y, box->w, box->h };
  McvtError mcvt_error = { 0 };
  image_of (&image, frame);
  if (tracker->network) {
    tracker->network_box = start;
    if (mcvt_verifier_set_target (tracker->network, &image, &start, &mcvt_error) == MCVT_OK)
      return true;
  } else if (mcvt_tracker_init (tracker->mcvt, &image, &start, &mcvt_error) == MCVT_OK) {
    return true;
  }
  g_set_error (error, BENCH_ERROR, BENCH_ERROR_TRACKER, "%s: %s",
      tracker->info->name, mcvt_error.message[0] ? mcvt_error.message : "init failed");
  return false;
}

static bool
network_track (BenchTracker *tracker, const McvtImage *image, BenchBox *box,
    double *confidence, BenchStages *stages, GError **error)
{
  McvtError mcvt_error = { 0 };
  McvtBox *b = &tracker->network_box;
  double t0 = g_get_monotonic_time ();

  if (mcvt_verifier_track (tracker->network, image, b, confidence, &mcvt_error) != MCVT_OK) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_TRACKER, "%s: %s",
        tracker->info->name, mcvt_error.message[0] ? mcvt_error.message : "track failed");
    return false;
  }
  *box = (BenchBox) { b->x, b->y, b->width, b->height };
  stages->verified++;
  stages->network_s += (g_get_monotonic_time () - t0) / 1e6;
  return true;
}

bool
bench_tracker_track (BenchTracker *tracker, const BenchFrame *frame,
    BenchBox *box, double *confidence, bool *lost, BenchStages *stages, GError **error)
{
  *confidence = NAN;
  *lost = false;
  if (tracker->peer)
    return tracker->opencv->peer_update (tracker->peer, frame, box, error);

  McvtImage image;
  McvtResult result;
  McvtError mcvt_error = { 0 };
  image_of (&image, frame);
  if (tracker->network)
    return network_track (tracker, &image, box, confidence, stages, error);
  if (mcvt_tracker_track (tracker->mcvt, &image, &result, &mcvt_error) != MCVT_OK) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_TRACKER, "%s: %s",
        tracker->info->name, mcvt_error.message[0] ? mcvt_error.message : "track failed");
    return false;
  }
  *box = (BenchBox) { result.box.x, result.box.y, result.box.width, result.box.height };
  *confidence = result.confidence;
  *lost = result.lost;
  stages->gated += result.gate == MCVT_GATE_FAIL;
  stages->verified += result.verified;
  stages->corrected += result.corrected;
  stages->hidden += result.hidden;
  stages->lost += result.lost;
  stages->network_s += result.dnn_ms / 1000.0;
  return true;
}

void
bench_tracker_free (BenchTracker *tracker)
{
  if (!tracker)
    return;
  mcvt_tracker_free (tracker->mcvt);
  mcvt_verifier_free (tracker->network);
  if (tracker->peer)
    tracker->opencv->peer_free (tracker->peer);
  g_free (tracker);
}
