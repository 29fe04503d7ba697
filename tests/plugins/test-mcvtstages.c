/* The MCVT stage elements and mcvtbin on real frames (decoded by jpegdec):
 * sync mode gives the library's boxes byte for byte, async mode never
 * blocks the streaming thread on the verifier, EOS loses no result, the
 * nine formats (a camera's YUY2 without videoconvert), missing files,
 * re-initialisation, the gate's thresholds. */
#include "test-plugins-common.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include <glib/gstdio.h>
#include <gst/app/gstappsink.h>

#include "gstmcvtmeta.h"
#include "mcvt.h"

#define STAGES "mcvtfeatures name=features %s ! mcvtcftrack name=cftrack ! mcvtfusion " \
  "name=fusion ! mcvtgate name=gate %s ! tee name=t ! queue ! mcvtverify name=verify ! " \
  "fakesink sync=false async=false t. ! mcvtupdate name=update mode=sync"

static gchar *
gt_text (const gchar *sequence, guint index, gdouble gt[4])
{
  tp_groundtruth (sequence, index, gt);
  return tp_box_text (gt[0], gt[1], gt[2], gt[3]);
}

static GstElement *
child (GstHarness *h, const gchar *name)
{
  GstElement *e = gst_bin_get_by_name (GST_BIN (h->element), name);
  gst_object_unref (e);         /* the bin keeps it */
  return e;
}

/* A file of this process's own under $TMPDIR: two runs of the suite at once
 * (two build folders, a sanitizer run beside the normal one) must not write
 * and remove each other's files. */
static gchar *
temp_path (const gchar *name)
{
  gchar *file = g_strdup_printf ("%d-%s", (int) getpid (), name);
  gchar *path = g_build_filename (g_get_tmp_dir (), file, NULL);

  g_free (file);
  return path;
}

static guint
count_lines (const gchar *text, const gchar *needle)
{
  guint n = 0;
  for (const gchar *p = text; (p = strstr (p, needle)); p += strlen (needle))
    n++;
  return n;
}

static gchar *
read_file (const gchar *path)
{
  gchar *text;
  fail_unless (g_file_get_contents (path, &text, NULL, NULL), "cannot read %s", path);
  return text;
}

/* ------------------------------------------- sync: the library's boxes */

/* libmcvt run directly, its own verifier inside (mcvt_tracker_track): one
 * box line per frame; *@verified counts the frames the network checked. */
static GString *
library_boxes (GPtrArray *frames, GstCaps *caps, const gdouble init[4], gdouble gate_g1,
    guint *verified, guint *corrected)
{
  GString *lines = g_string_new (NULL);
  McvtParams params;
  McvtError error = { 0 };
  McvtTracker *t;
  GstVideoInfo info;

  mcvt_params_init (&params);
  params.verify = MCVT_VERIFY_GATED;
  params.cues = MCVT_CUES_WITH_NETWORK;   /* mcvtbin's */
  if (!isnan (gate_g1))
    params.gate_g1 = gate_g1;
  t = mcvt_tracker_new (&params, &error);
  fail_unless (t != NULL, "%s", error.message);
  fail_unless (gst_video_info_from_caps (&info, caps));
  *verified = *corrected = 0;
  for (guint i = 0; i < frames->len; i++) {
    McvtBox box = { init[0], init[1], init[2], init[3] };
    GstVideoFrame frame;
    McvtImage image;
    McvtResult r;
    gchar *text;

    fail_unless (gst_video_frame_map (&frame, &info, frames->pdata[i], GST_MAP_READ));
    tp_frame_image (&frame, &image);
    if (i == 0) {
      fail_unless (mcvt_tracker_init (t, &image, &box, &error) == MCVT_OK, "%s", error.message);
      r.box = box;
    } else {
      fail_unless (mcvt_tracker_track (t, &image, &r, &error) == MCVT_OK, "%s", error.message);
      *verified += r.verified;
      *corrected += r.corrected;
    }
    text = tp_box_text (r.box.x, r.box.y, r.box.width, r.box.height);
    g_string_append_printf (lines, "%s\n", text);
    g_free (text);
    gst_video_frame_unmap (&frame);
  }
  mcvt_tracker_free (t);
  return lines;
}

/* @gate_g1: NAN for the library's gate. */
static void
check_sync_same_as_library (const gchar *sequence, guint n, const gchar *format,
    gdouble gate_g1)
{
  gchar *txt = temp_path ("mcvt-test-sync.txt"), *jsonl = temp_path ("mcvt-test-sync.jsonl");
  GstCaps *caps;
  GPtrArray *frames = tp_decode (sequence, n, format, 0, 0, &caps);
  gdouble gt[4];
  gchar *init = gt_text (sequence, 1, gt), *gate, *desc, *boxes, *states;
  GString *lib;
  GstHarness *h;
  guint verified, corrected, waits_expected;
  guint64 waits, verdicts, verifications;
  gint mode;

  /* The init box as the element reads it: through its text. */
  fail_unless_equals_int (sscanf (init, "%lf,%lf,%lf,%lf", &gt[0], &gt[1], &gt[2], &gt[3]), 4);
  lib = library_boxes (frames, caps, gt, gate_g1, &verified, &corrected);
  fail_unless (verified > 0, "%s: no frame verified in %u: the test checks nothing", sequence, n);

  /* mode=sync: the harness answers the latency query as live, so auto
   * would be async. */
  gate = isnan (gate_g1) ? g_strdup ("") : g_strdup_printf ("gate-g1=%g", gate_g1);
  desc = g_strdup_printf ("mcvtbin name=bin mode=sync init-box=%s %s ! mcvtresults "
      "location=%s json-location=%s", init, gate, txt, jsonl);
  h = gst_harness_new_parse (desc);
  gst_harness_set_src_caps (h, gst_caps_ref (caps));
  for (guint i = 0; i < frames->len; i++) {
    fail_unless_equals_int (gst_harness_push (h, gst_buffer_ref (frames->pdata[i])),
        GST_FLOW_OK);
    gst_buffer_unref (gst_harness_pull (h));
  }
  fail_unless (gst_harness_push_event (h, gst_event_new_eos ()));
  g_object_get (child (h, "bin"), "waits", &waits, "verdicts", &verdicts, "verifications",
      &verifications, "active-mode", &mode, NULL);
  gst_harness_teardown (h);

  boxes = read_file (txt);
  states = read_file (jsonl);
  fail_unless_equals_string (boxes, lib->str);
  /* Every doubted frame waited for its verdict and got it. */
  waits_expected = count_lines (states, "\"verified\":true");
  fail_unless_equals_int (waits_expected, verified);
  fail_unless_equals_int (count_lines (states, "\"corrected\":true"), corrected);
  fail_unless_equals_uint64 (waits, verified);
  fail_unless_equals_uint64 (verdicts, verified);
  fail_unless_equals_uint64 (verifications, verified);
  fail_unless_equals_int (mode, 1);
  GST_INFO ("%s: %u frames, %u verified, %u corrected, same boxes", sequence, n, verified,
      corrected);

  g_unlink (txt);
  g_unlink (jsonl);
  g_free (boxes);
  g_free (states);
  g_free (desc);
  g_free (gate);
  g_free (init);
  g_string_free (lib, TRUE);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
  g_free (txt);
  g_free (jsonl);
}

/* car14's gate first doubts frame 275 with the library's thresholds: g1
 * raised to 0.5 dB (on both sides) makes it doubt frames from 67 on. */
GST_START_TEST (test_sync_same_as_library_car14)
{
  check_sync_same_as_library ("data/UAV123_10fps/car14", 100, NULL, 0.5);  /* jpegdec's I420 */
}
GST_END_TEST;

GST_START_TEST (test_sync_same_as_library_wakeboard7)
{
  /* The whole sequence, the library's gate: frames verified and corrected. */
  check_sync_same_as_library ("data/UAV123_10fps/wakeboard7", 67, "RGB", NAN);
}
GST_END_TEST;

/* ------------------------------------------------ async: never blocks */

typedef struct {
  GMutex lock;
  GThread *verify_thread, *update_thread;
  gboolean verify_threads_differ, update_threads_differ;
} Threads;

static GstPadProbeReturn
record_thread (GstPad *pad, GstPadProbeInfo *info, gpointer data)
{
  Threads *t = data;
  gboolean is_verify = g_str_has_prefix (GST_OBJECT_NAME (GST_OBJECT_PARENT (pad)),
      "mcvtverify");
  GThread **slot = is_verify ? &t->verify_thread : &t->update_thread;
  gboolean *differ = is_verify ? &t->verify_threads_differ : &t->update_threads_differ;

  g_mutex_lock (&t->lock);
  if (*slot && *slot != g_thread_self ())
    *differ = TRUE;
  *slot = g_thread_self ();
  g_mutex_unlock (&t->lock);
  return GST_PAD_PROBE_OK;
}

static GstElement *
bin_child (GstElement *bin, const gchar *factory)
{
  GstIterator *it = gst_bin_iterate_elements (GST_BIN (bin));
  GValue v = G_VALUE_INIT;
  GstElement *found = NULL;

  while (!found && gst_iterator_next (it, &v) == GST_ITERATOR_OK) {
    GstElement *e = g_value_get_object (&v);
    if (g_str_equal (GST_OBJECT_NAME (gst_element_get_factory (e)), factory))
      found = e;
    g_value_reset (&v);
  }
  g_value_unset (&v);
  gst_iterator_free (it);
  fail_unless (found != NULL, "no %s in the bin", factory);
  return found;
}

static void
probe (GstElement *e, Threads *t)
{
  GstPad *pad = gst_element_get_static_pad (e, "sink");
  gst_pad_add_probe (pad, GST_PAD_PROBE_TYPE_BUFFER, record_thread, t, NULL);
  gst_object_unref (pad);
}

/* Runs @desc (a pipeline with an mcvtbin named bin and an mcvtresults
 * writing @txt) to EOS; returns the bin, with a reference. */
static GstElement *
run_to_eos (const gchar *desc, Threads *threads)
{
  GstElement *pipeline = gst_parse_launch (desc, NULL), *bin;
  GstBus *bus = gst_element_get_bus (pipeline);
  GstMessage *msg;

  fail_unless (pipeline != NULL, "cannot build %s", desc);
  bin = gst_bin_get_by_name (GST_BIN (pipeline), "bin");
  if (threads) {
    probe (bin_child (bin, "mcvtverify"), threads);
    probe (bin_child (bin, "mcvtupdate"), threads);
  }
  fail_unless (gst_element_set_state (pipeline, GST_STATE_PLAYING) != GST_STATE_CHANGE_FAILURE);
  msg = gst_bus_timed_pop_filtered (bus, GST_CLOCK_TIME_NONE, GST_MESSAGE_EOS | GST_MESSAGE_ERROR);
  if (GST_MESSAGE_TYPE (msg) == GST_MESSAGE_ERROR) {
    gchar *text = tp_message_text (msg);
    fail ("%s", text);
  }
  gst_message_unref (msg);
  gst_element_set_state (pipeline, GST_STATE_NULL);
  gst_object_unref (bus);
  gst_object_unref (pipeline);
  return bin;
}

static guint
file_lines (const gchar *path)
{
  gchar *text = read_file (path);
  guint n = count_lines (text, "\n");
  g_free (text);
  return n;
}

/* A live camera-like source: the streaming thread never waits for the
 * verifier (no wait counted), verdicts come from another thread, one
 * verification at a time (mcvtverify checks that), and every frame has its
 * result line. gate-g1=100 makes the gate doubt every frame. */
GST_START_TEST (test_async_live_never_waits)
{
  gchar *txt = temp_path ("mcvt-test-live.txt");
  gchar *desc = g_strdup_printf ("videotestsrc is-live=true pattern=ball num-buffers=90 ! "
      "video/x-raw,format=I420,width=1280,height=720,framerate=30/1 ! mcvtbin name=bin "
      "init-box=600,320,80,80 gate-g1=100 ! mcvtresults location=%s ! fakesink sync=false",
      txt);
  Threads threads = { 0 };
  GstElement *bin;
  guint64 waits, verdicts, verifications;
  gint mode;

  g_mutex_init (&threads.lock);
  bin = run_to_eos (desc, &threads);
  g_object_get (bin, "waits", &waits, "verdicts", &verdicts, "verifications", &verifications,
      "active-mode", &mode, NULL);
  GST_INFO ("live: %" G_GUINT64_FORMAT " verifications, %" G_GUINT64_FORMAT " verdicts applied",
      verifications, verdicts);
  fail_unless_equals_int (mode, 2);     /* auto, live: async */
  fail_unless_equals_uint64 (waits, 0);
  fail_unless (verifications > 0 && verdicts > 0);
  fail_unless (verdicts <= verifications);
  fail_unless (threads.verify_thread && threads.update_thread
      && threads.verify_thread != threads.update_thread);
  fail_unless_equals_int (file_lines (txt), 90);
  gst_object_unref (bin);
  g_unlink (txt);
  g_free (txt);
  g_free (desc);
  g_mutex_clear (&threads.lock);
}
GST_END_TEST;

/* Frames as fast as jpegdec decodes them, each doubted: at EOS a
 * verification is in flight, and no result line is lost. */
GST_START_TEST (test_eos_with_verification_in_flight)
{
  gchar *txt = temp_path ("mcvt-test-eos.txt"), *seq = tp_shared_path (TP_SEQUENCE);
  gdouble gt[4];
  gchar *init = gt_text (TP_SEQUENCE, 1, gt);
  gchar *desc = g_strdup_printf ("multifilesrc location=%s/img/%%06d.jpg index=1 "
      "stop-index=40 caps=image/jpeg,framerate=10/1 ! jpegdec ! mcvtbin name=bin mode=async "
      "init-box=%s gate-g1=100 ! mcvtresults location=%s ! fakesink sync=false", seq, init, txt);
  GstElement *bin = run_to_eos (desc, NULL);
  guint64 waits, verifications;

  g_object_get (bin, "waits", &waits, "verifications", &verifications, NULL);
  fail_unless_equals_uint64 (waits, 0);
  fail_unless (verifications > 0);
  fail_unless_equals_int (file_lines (txt), 40);
  gst_object_unref (bin);
  g_unlink (txt);
  g_free (txt);
  g_free (desc);
  g_free (init);
  g_free (seq);
}
GST_END_TEST;

/* Async mode: the verdicts come after their frames, and each sets the
 * confidence of the frames finished after it (it stayed 1 on every frame).
 * The frames are paced (60 ms each) so that verdicts come while they flow,
 * however slow the network is here (a sanitizer's build). */
GST_START_TEST (test_async_confidence_from_late_verdicts)
{
  gchar *json = temp_path ("mcvt-test-async.jsonl"), *seq = tp_shared_path (TP_SEQUENCE);
  gchar *lines;
  gdouble gt[4];
  gchar *init = gt_text (TP_SEQUENCE, 1, gt);
  gchar *desc = g_strdup_printf ("multifilesrc location=%s/img/%%06d.jpg index=1 "
      "stop-index=30 caps=image/jpeg,framerate=10/1 ! jpegdec ! identity sleep-time=60000 ! "
      "mcvtbin name=bin mode=async init-box=%s gate-g1=100 ! mcvtresults json-location=%s ! "
      "fakesink sync=false", seq, init, json);
  GstElement *bin = run_to_eos (desc, NULL);
  guint64 verdicts;
  int confidences = 0, below_one = 0;

  g_object_get (bin, "verdicts", &verdicts, NULL);
  fail_unless (verdicts >= 2, "%" G_GUINT64_FORMAT " verdicts applied in 30 frames", verdicts);
  fail_unless (g_file_get_contents (json, &lines, NULL, NULL));
  for (const gchar *c = lines; (c = strstr (c, "\"confidence\":")); c++) {
    const gchar *number = c + strlen ("\"confidence\":");
    gchar *end;
    gdouble v = g_ascii_strtod (number, &end);
    if (end == number)
      continue;  /* null: a frame without a track */
    confidences++;
    below_one += v < 1.0;
  }
  fail_unless_equals_int (confidences, 30);
  fail_unless (below_one > 0, "every frame reported confidence 1 in async mode");
  g_free (lines);
  g_unlink (json);
  g_free (json);
  gst_object_unref (bin);
  g_free (desc);
  g_free (init);
  g_free (seq);
}
GST_END_TEST;

/* mcvtgate's thresholds are read when the pipeline starts: set while
 * PAUSED they are refused with a warning naming them, and the value stays
 * (as every such property of every element). */
GST_START_TEST (test_gate_threshold_while_paused)
{
  GstElement *pipeline = gst_parse_launch ("fakesrc num-buffers=0 ! mcvtgate name=g ! "
      "fakesink", NULL);
  GstElement *gate = gst_bin_get_by_name (GST_BIN (pipeline), "g");
  GstBus *bus = gst_element_get_bus (pipeline);
  GstMessage *msg;
  gdouble g1;
  gchar *text;

  fail_unless (gst_element_set_state (pipeline, GST_STATE_PAUSED) != GST_STATE_CHANGE_FAILURE);
  fail_unless (gst_element_get_state (pipeline, NULL, NULL, 30 * GST_SECOND)
      == GST_STATE_CHANGE_SUCCESS);
  g_object_set (gate, "gate-g1", 3.0, NULL);
  msg = gst_bus_timed_pop_filtered (bus, 10 * GST_SECOND, GST_MESSAGE_WARNING);
  fail_unless (msg, "no warning");
  text = tp_message_text (msg);
  fail_unless (strstr (text, "gate-g1 is read when the element starts"), "%s", text);
  g_object_get (gate, "gate-g1", &g1, NULL);
  fail_unless_equals_float (g1, -7.0);
  g_free (text);
  gst_message_unref (msg);
  gst_element_set_state (pipeline, GST_STATE_NULL);
  gst_object_unref (bus);
  gst_object_unref (gate);
  gst_object_unref (pipeline);
}
GST_END_TEST;

/* Lost frames that leave with and without a ROI meta. */
typedef struct {
  guint lost, lost_with_roi, tracked, tracked_with_roi;
} RoiCounts;

static GstPadProbeReturn
count_rois (GstPad *pad, GstPadProbeInfo *info, gpointer data)
{
  RoiCounts *c = data;
  GstBuffer *buf = GST_PAD_PROBE_INFO_BUFFER (info);
  GstMcvtMeta *m = gst_buffer_get_mcvt_meta (buf);
  GstVideoRegionOfInterestMeta *roi = gst_buffer_get_video_region_of_interest_meta (buf);

  if (m && m->state == GST_MCVT_STATE_LOST) {
    c->lost++;
    c->lost_with_roi += roi != NULL;
  } else if (m) {
    c->tracked++;
    c->tracked_with_roi += roi != NULL;
  }
  return GST_PAD_PROBE_OK;
}

/* The states mcvtbin (sync, lost-after=0, @props) posts on the first 50
 * frames of S0601, as "state@frame " words; with @rois, what its frames
 * leave with too. */
static gchar *
s0601_run (const gchar *props, RoiCounts *rois)
{
  const gchar *sequence = "data/UAVDT/S0601";
  gchar *seq = tp_shared_path (sequence);
  gdouble gt[4];
  gchar *init = gt_text (sequence, 1, gt);
  gchar *desc = g_strdup_printf ("multifilesrc location=%s/img/img%%06d.jpg index=1 "
      "stop-index=50 caps=image/jpeg,framerate=10/1 ! jpegdec ! mcvtbin mode=sync "
      "lost-after=0 init-box=%s %s ! fakesink name=out", seq, init, props);
  GstElement *pipeline = gst_parse_launch (desc, NULL);
  GstBus *bus = gst_element_get_bus (pipeline);
  GString *states = g_string_new (NULL);
  GstMessage *msg;

  fail_unless (pipeline != NULL, "cannot build %s", desc);
  if (rois) {
    GstElement *out = gst_bin_get_by_name (GST_BIN (pipeline), "out");
    GstPad *pad = gst_element_get_static_pad (out, "sink");
    gst_pad_add_probe (pad, GST_PAD_PROBE_TYPE_BUFFER, count_rois, rois, NULL);
    gst_object_unref (pad);
    gst_object_unref (out);
  }
  fail_unless (gst_element_set_state (pipeline, GST_STATE_PLAYING) != GST_STATE_CHANGE_FAILURE);
  while ((msg = gst_bus_timed_pop_filtered (bus, 120 * GST_SECOND,
              GST_MESSAGE_EOS | GST_MESSAGE_ERROR | GST_MESSAGE_ELEMENT))
      && GST_MESSAGE_TYPE (msg) == GST_MESSAGE_ELEMENT) {
    const GstStructure *s = gst_message_get_structure (msg);
    gint state;
    guint64 frame;
    if (gst_structure_has_name (s, "mcvt-state")
        && gst_structure_get_enum (s, "state", GST_TYPE_MCVT_STATE, &state)
        && gst_structure_get_uint64 (s, "frame", &frame))
      g_string_append_printf (states, "%s@%" G_GUINT64_FORMAT " ",
          gst_mcvt_state_get_name ((GstMcvtState) state), frame);
    gst_message_unref (msg);
  }
  fail_unless (msg && GST_MESSAGE_TYPE (msg) == GST_MESSAGE_EOS, "no EOS: %s",
      msg ? tp_message_text (msg) : "(timed out)");
  gst_message_unref (msg);
  gst_element_set_state (pipeline, GST_STATE_NULL);
  gst_object_unref (bus);
  gst_object_unref (pipeline);
  g_free (desc);
  g_free (init);
  g_free (seq);
  return g_string_free (states, FALSE);
}

static gchar *
s0601_states (const gchar *props)
{
  return s0601_run (props, NULL);
}

/* A target the verifier finds hidden, through the bin: on S0601 a gantry
 * sign covers the car from frame 28 and the filters drift onto it; on a
 * later frame the network finds the car nowhere (McvtResult.hidden). With
 * lost-after=0 the track is reported lost from that alone, then re-acquired
 * when the car is confirmed again, then tracking; one message per change.
 * hidden-score reaches the tracker: at -100 nothing is hidden, never lost.
 * These are the verification-only rules (network-interval=0). */
GST_START_TEST (test_hidden_target_lost_and_reacquired)
{
  /* the three cues, as the verification-only rules were calibrated */
  gchar *states = s0601_states ("network-interval=0 cues=cn+gray+hog");
  gchar *without = s0601_states ("network-interval=0 cues=cn+gray+hog hidden-score=-100");
  const gchar *lost = strstr (states, "lost@");

  GST_INFO ("S0601 states: %s; with hidden-score=-100: %s", states, without);
  fail_unless (lost != NULL, "never lost: %s", states);
  fail_unless (g_ascii_strtoull (lost + 5, NULL, 10) >= 27, "lost before the occlusion: %s",
      states);
  const gchar *reacquired = strstr (lost, " re-acquired@");
  fail_unless (reacquired != NULL && reacquired == strchr (lost, ' '),
      "lost not followed by re-acquired: %s", states);
  fail_unless (strstr (reacquired, " tracking@") != NULL, "not tracking after: %s", states);
  fail_unless (strstr (without, "lost@") == NULL, "lost with hidden-score=-100: %s", without);
  g_free (states);
  g_free (without);
}
GST_END_TEST;

/* lost-roi=false: the lost frames leave with GstMcvtMeta alone, so that a
 * consumer of ROI metas follows no held box; the others keep their ROI
 * meta. By default (true) every frame has one. */
GST_START_TEST (test_lost_roi)
{
  RoiCounts on = { 0 }, off = { 0 };

  g_free (s0601_run ("network-interval=0", &on));
  g_free (s0601_run ("network-interval=0 lost-roi=false", &off));

  GST_INFO ("S0601: %u lost frames (%u with a ROI meta), lost-roi=false: %u (%u)", on.lost,
      on.lost_with_roi, off.lost, off.lost_with_roi);
  fail_unless (on.lost > 0 && on.lost == off.lost);
  fail_unless_equals_int (on.lost_with_roi, on.lost);
  fail_unless_equals_int (off.lost_with_roi, 0);
  fail_unless (off.tracked > 0 && off.tracked_with_roi == off.tracked);
}
GST_END_TEST;

/* ------------------------------------------------ misuse and time-outs */

/* Runs @desc (with %s for the sequence folder and %s for the init box) on
 * boat5 and expects an element error whose text holds @expected. */
static void
check_runtime_error (const gchar *desc_format, const gchar *expected)
{
  gchar *seq = tp_shared_path (TP_SEQUENCE);
  gdouble gt[4];
  gchar *init = gt_text (TP_SEQUENCE, 1, gt);
  gchar *desc = g_strdup_printf (desc_format, seq, init);

  tp_expect_error (desc, FALSE, expected);
  g_free (desc);
  g_free (init);
  g_free (seq);
}

/* A queue between two stages lets the next frame into mcvtfeatures while
 * the last is still on its way (held up here by identity): an element error
 * that says why, not a wrong track. */
GST_START_TEST (test_queue_between_stages)
{
  check_runtime_error ("multifilesrc location=%s/img/%%06d.jpg index=1 stop-index=20 "
      "caps=image/jpeg,framerate=10/1 ! jpegdec ! mcvtfeatures init-box=%s ! queue ! "
      "identity sleep-time=200000 ! mcvtcftrack ! mcvtfusion ! mcvtgate ! tee name=t ! queue ! "
      "mcvtverify ! fakesink sync=false async=false t. ! mcvtupdate mode=sync ! fakesink",
      "MCVT stages out of order");
}
GST_END_TEST;

/* The same queue on a live source at 10 fps, nothing holding the frames up:
 * each frame used to leave mcvtupdate before the next reached mcvtfeatures,
 * so the queue went unreported (issue 15). The check is of the thread now,
 * not of the timing: the first frame after the queue is refused. */
GST_START_TEST (test_queue_between_stages_live)
{
  gchar *desc = g_strdup ("videotestsrc is-live=true num-buffers=20 pattern=ball ! "
      "video/x-raw,width=320,height=240,framerate=10/1 ! mcvtfeatures init-box=135,95,50,50 ! "
      "queue ! mcvtcftrack ! mcvtfusion ! mcvtgate ! tee name=t ! queue ! mcvtverify ! "
      "fakesink sync=false async=false t. ! mcvtupdate ! fakesink");

  tp_expect_error (desc, FALSE, "on another thread than mcvtfeatures'");
  g_free (desc);
}
GST_END_TEST;

/* A stage without mcvtfeatures upstream used to pass its frames through
 * without a word (issue 15): an element error naming the stage. */
GST_START_TEST (test_stage_without_features)
{
  gchar *desc = g_strdup ("videotestsrc num-buffers=5 ! video/x-raw,width=320,height=240 ! "
      "mcvtcftrack name=cf ! mcvtupdate ! fakesink");

  tp_expect_error (desc, FALSE, "reached cf without the stage meta");
  g_free (desc);
}
GST_END_TEST;

/* Sync mode with a verifier slower than verdict-timeout: every frame is
 * doubted (gate-g1=100) and the verifier's branch sleeps 500 ms a frame, so
 * the first doubted frame ends in an element error naming it. */
GST_START_TEST (test_sync_verdict_timeout)
{
  check_runtime_error ("multifilesrc location=%s/img/%%06d.jpg index=1 stop-index=20 "
      "caps=image/jpeg,framerate=10/1 ! jpegdec ! mcvtfeatures init-box=%s ! mcvtcftrack ! "
      "mcvtfusion ! mcvtgate gate-g1=100 ! tee name=t ! queue ! identity sleep-time=500000 ! "
      "mcvtverify ! fakesink sync=false async=false t. ! "
      "mcvtupdate mode=sync verdict-timeout=50 ! fakesink",
      "No verdict on frame 1 within 50 ms");
}
GST_END_TEST;

/* ----------------------------------------------------------- the caps */

GST_START_TEST (test_caps_all_formats)
{
  static const gchar *formats[] = { "I420", "NV12", "YUY2", "UYVY", "RGB", "BGR", "RGBx",
    "BGRx", "GRAY8" };
  static const gchar *elements[] = { "features", "cftrack", "fusion", "gate", "verify",
    "update"
  };

  for (guint f = 0; f < G_N_ELEMENTS (formats); f++) {
    GstCaps *caps;
    GPtrArray *frames = tp_decode (TP_SEQUENCE, 3, formats[f], 0, 0, &caps);
    gdouble gt[4];
    gchar *init = gt_text (TP_SEQUENCE, 1, gt);
    gchar *props = g_strdup_printf ("init-box=%s", init);
    gchar *desc = g_strdup_printf (STAGES, props, "gate-g1=100");
    GstHarness *h = gst_harness_new_parse (desc);

    gst_harness_set_src_caps (h, gst_caps_ref (caps));
    for (guint i = 0; i < frames->len; i++) {
      GstBuffer *out;
      GstMcvtMeta *m;
      gdouble b[4];

      fail_unless_equals_int (gst_harness_push (h, gst_buffer_ref (frames->pdata[i])),
          GST_FLOW_OK);
      out = gst_harness_pull (h);
      m = gst_buffer_get_mcvt_meta (out);
      fail_unless (m != NULL, "%s frame %u: no GstMcvtMeta", formats[f], i);
      fail_unless (gst_buffer_get_video_region_of_interest_meta (out) != NULL);
      fail_unless_equals_int (m->verified, i > 0);  /* the gate doubts every frame */
      tp_groundtruth (TP_SEQUENCE, i + 1, gt);
      b[0] = m->box.x, b[1] = m->box.y, b[2] = m->box.width, b[3] = m->box.height;
      fail_unless (tp_iou (b, gt) > 0.7, "%s frame %u: IoU %g", formats[f], i, tp_iou (b, gt));
      gst_buffer_unref (out);
    }
    for (guint e = 0; e < G_N_ELEMENTS (elements); e++) {
      GstPad *pad = gst_element_get_static_pad (child (h, elements[e]), "sink");
      GstCaps *current = gst_pad_get_current_caps (pad);

      fail_unless (current != NULL, "%s: no caps", elements[e]);
      fail_unless_equals_string (gst_structure_get_string (gst_caps_get_structure (current, 0),
              "format"), formats[f]);
      gst_caps_unref (current);
      gst_object_unref (pad);
    }
    gst_harness_teardown (h);
    g_free (desc);
    g_free (props);
    g_free (init);
    gst_caps_unref (caps);
    g_ptr_array_unref (frames);
  }
}
GST_END_TEST;

/* The centroid of the pixels brighter than mid-grey in the luma of a YUY2
 * frame (Y at every other byte): where videotestsrc's white ball is. */
static void
ball_centre (GstBuffer *buf, const GstVideoInfo *info, gdouble *x, gdouble *y)
{
  GstVideoFrame frame;
  gdouble sx = 0, sy = 0, n = 0;

  fail_unless (gst_video_frame_map (&frame, info, buf, GST_MAP_READ));
  for (gint r = 0; r < GST_VIDEO_INFO_HEIGHT (info); r++) {
    const guint8 *row = (guint8 *) GST_VIDEO_FRAME_PLANE_DATA (&frame, 0)
        + (gsize) r * GST_VIDEO_FRAME_PLANE_STRIDE (&frame, 0);
    for (gint c = 0; c < GST_VIDEO_INFO_WIDTH (info); c++)
      if (row[2 * c] > 128)
        sx += c + 0.5, sy += r + 0.5, n++;
  }
  gst_video_frame_unmap (&frame);
  fail_unless (n > 0, "no ball in the frame");
  *x = sx / n;
  *y = sy / n;
}

/* A USB webcam's YUY2 straight into mcvtbin: videotestsrc's ball, no
 * videoconvert anywhere in the pipeline, a track on every frame, its box
 * on the ball (found by the test in the frame's own luma) as it moves. */
GST_START_TEST (test_bin_yuy2_camera)
{
  GstElement *pipeline = gst_parse_launch ("videotestsrc num-buffers=30 pattern=ball ! "
      "video/x-raw,format=YUY2,width=320,height=240 ! mcvtbin name=bin "
      "init-box=135,95,50,50 ! appsink name=sink sync=false", NULL);
  GstElement *sink = gst_bin_get_by_name (GST_BIN (pipeline), "sink");
  GstIterator *it = gst_bin_iterate_recurse (GST_BIN (pipeline));
  GValue item = G_VALUE_INIT;
  GstSample *sample;
  gdouble first_x = NAN, first_y = NAN, moved = 0, worst = 0;
  guint frames = 0;

  while (gst_iterator_next (it, &item) == GST_ITERATOR_OK) {
    GstElementFactory *f = gst_element_get_factory (g_value_get_object (&item));
    fail_if (f && g_str_equal (GST_OBJECT_NAME (f), "videoconvert"), "a videoconvert");
    g_value_reset (&item);
  }
  g_value_unset (&item);
  gst_iterator_free (it);
  fail_unless (gst_element_set_state (pipeline, GST_STATE_PLAYING) != GST_STATE_CHANGE_FAILURE);
  while ((sample = gst_app_sink_pull_sample (GST_APP_SINK (sink)))) {
    GstBuffer *buf = gst_sample_get_buffer (sample);
    GstMcvtMeta *m = gst_buffer_get_mcvt_meta (buf);
    GstVideoInfo info;
    gdouble bx, by, cx, cy;

    fail_unless (gst_video_info_from_caps (&info, gst_sample_get_caps (sample)));
    fail_unless_equals_int (GST_VIDEO_INFO_FORMAT (&info), GST_VIDEO_FORMAT_YUY2);
    fail_unless (m != NULL, "frame %u: no GstMcvtMeta", frames);
    fail_unless (gst_buffer_get_video_region_of_interest_meta (buf) != NULL);
    ball_centre (buf, &info, &bx, &by);
    cx = m->box.x + m->box.width / 2;
    cy = m->box.y + m->box.height / 2;
    if (frames == 0)
      first_x = bx, first_y = by;
    moved = MAX (moved, hypot (bx - first_x, by - first_y));
    worst = MAX (worst, hypot (cx - bx, cy - by));
    frames++;
    gst_sample_unref (sample);
  }
  GST_INFO ("YUY2 ball: moved up to %.1f px, the box's centre at most %.2f px from it",
      moved, worst);
  fail_unless_equals_int (frames, 30);
  fail_unless (moved > 50, "the ball moved %.1f px only", moved);
  /* measured: 3.19 px, while the ball moves up to 146 px from where it
   * started */
  fail_unless (worst < 6, "the box's centre was %.2f px from the ball", worst);
  gst_element_set_state (pipeline, GST_STATE_NULL);
  gst_object_unref (sink);
  gst_object_unref (pipeline);
}
GST_END_TEST;

/* --------------------------------------------------- the gate's thresholds */

/* mcvtgate's thresholds reach the tracker mcvtfeatures makes: a higher g1
 * fails the gate on frames the default passes. */
static guint
gate_failures (GPtrArray *frames, GstCaps *caps, const gchar *init, const gchar *gate)
{
  gchar *props = g_strdup_printf ("init-box=%s", init);
  gchar *desc = g_strdup_printf (STAGES, props, gate);
  GstHarness *h = gst_harness_new_parse (desc);
  guint failed = 0;

  gst_harness_set_src_caps (h, gst_caps_ref (caps));
  for (guint i = 0; i < frames->len; i++) {
    GstBuffer *out;

    fail_unless_equals_int (gst_harness_push (h, gst_buffer_ref (frames->pdata[i])),
        GST_FLOW_OK);
    out = gst_harness_pull (h);
    failed += !gst_buffer_get_mcvt_meta (out)->gate_passed;
    gst_buffer_unref (out);
  }
  gst_harness_teardown (h);
  g_free (desc);
  g_free (props);
  return failed;
}

GST_START_TEST (test_gate_thresholds_reach_the_tracker)
{
  GstCaps *caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, 30, NULL, 0, 0, &caps);
  gdouble gt[4];
  gchar *init = gt_text (TP_SEQUENCE, 1, gt);
  guint by_default = gate_failures (frames, caps, init, "");
  guint raised = gate_failures (frames, caps, init, "gate-g1=-1");

  fail_unless (raised > by_default, "g1=-1: %u failures, default: %u", raised, by_default);
  g_free (init);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
}
GST_END_TEST;

/* ----------------------------------------------------------- re-init */

GST_START_TEST (test_reinit_through_bin)
{
  static const gdouble new_box[4] = { 100, 500, 150, 100 };
  GstCaps *caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, 7, NULL, 0, 0, &caps);
  gdouble gt[4], b[4];
  gchar *init = gt_text (TP_SEQUENCE, 1, gt);
  gchar *desc = g_strdup_printf ("mcvtbin name=bin mode=sync init-box=%s track-id=5", init);
  gchar *text = tp_box_text (new_box[0], new_box[1], new_box[2], new_box[3]);
  GstHarness *h = gst_harness_new_parse (desc);
  GstBuffer *out;
  GstMcvtMeta *m;

  gst_harness_set_src_caps (h, gst_caps_ref (caps));
  for (guint i = 0; i < 7; i++) {
    if (i == 5)
      g_object_set (child (h, "bin"), "init-box", text, NULL);
    fail_unless_equals_int (gst_harness_push (h, gst_buffer_ref (frames->pdata[i])),
        GST_FLOW_OK);
    out = gst_harness_pull (h);
    m = gst_buffer_get_mcvt_meta (out);
    fail_unless (m != NULL);
    fail_unless_equals_int (m->track_id, 5);
    fail_unless_equals_int (m->initialised, i == 0 || i == 5);
    b[0] = m->box.x, b[1] = m->box.y, b[2] = m->box.width, b[3] = m->box.height;
    if (i == 5)
      fail_unless (memcmp (b, new_box, sizeof b) == 0, "frame 5 does not start on the new box");
    if (i == 6)
      fail_unless (tp_iou (b, new_box) > 0.7, "frame 6: IoU %g with the new box",
          tp_iou (b, new_box));
    gst_buffer_unref (out);
  }
  gst_harness_teardown (h);
  g_free (text);
  g_free (desc);
  g_free (init);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
}
GST_END_TEST;

/* -------------------------------------------- cancel, messages of the bin */

static const gdouble water_box[4] = { 100, 500, 150, 100 };

static gboolean
same_box (const gdouble a[4], const gdouble b[4])
{
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2] && a[3] == b[3];
}

/* mcvtbin: cancel by the signal before frame 3, start again by the signal
 * before frame 5, cancel by init-box=NULL before frame 7. The cancelled
 * frames leave without metas, and every mcvt-state, mcvt-init and
 * mcvt-cancel message has the bin as its source. */
GST_START_TEST (test_bin_cancel_and_messages)
{
  GstCaps *caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, 9, NULL, 0, 0, &caps);
  gdouble gt[4], b[4], last[4] = { 0 }, before_null[4] = { 0 };
  gchar *init = gt_text (TP_SEQUENCE, 1, gt);
  gchar *desc = g_strdup_printf ("mcvtbin name=bin mode=sync init-box=%s track-id=5", init);
  GstHarness *h = gst_harness_new_parse (desc);
  GstBus *bus = tp_watch (h->element);
  GstElement *bin = child (h, "bin");
  GPtrArray *messages, *inits, *cancels;
  guint states = 0, not_initialised = 0;
  gboolean ok = FALSE;

  gst_harness_set_src_caps (h, gst_caps_ref (caps));
  for (guint i = 0; i < frames->len; i++) {
    gboolean tracked = i < 3 || i == 5 || i == 6;
    GstBuffer *out;
    GstMcvtMeta *m;

    if (i == 3)
      g_signal_emit_by_name (bin, "cancel");
    if (i == 5) {
      g_signal_emit_by_name (bin, "init", water_box[0], water_box[1], water_box[2],
          water_box[3], &ok);
      fail_unless (ok);
    }
    if (i == 7)
      g_object_set (bin, "init-box", NULL, NULL);
    fail_unless_equals_int (gst_harness_push (h, gst_buffer_ref (frames->pdata[i])),
        GST_FLOW_OK);
    out = gst_harness_pull (h);
    m = gst_buffer_get_mcvt_meta (out);
    fail_unless_equals_int (m != NULL, tracked);
    fail_unless_equals_int (gst_buffer_get_video_region_of_interest_meta (out) != NULL, tracked);
    if (m) {
      fail_unless_equals_int (m->initialised, i == 0 || i == 5);
      b[0] = m->box.x, b[1] = m->box.y, b[2] = m->box.width, b[3] = m->box.height;
      if (i == 2)
        memcpy (last, b, sizeof b);
      if (i == 6)
        memcpy (before_null, b, sizeof b);
    }
    gst_buffer_unref (out);
  }

  messages = tp_pop_element_messages (bus);
  for (guint i = 0; i < messages->len; i++) {
    GstMessage *msg = messages->pdata[i];
    const GstStructure *st = gst_message_get_structure (msg);
    gint state;

    fail_unless (GST_MESSAGE_SRC (msg) == GST_OBJECT (bin), "%s from %s, not the bin",
        gst_structure_get_name (st), GST_MESSAGE_SRC_NAME (msg));
    if (gst_structure_has_name (st, "mcvt-state")) {
      states++;
      fail_unless (gst_structure_get_enum (st, "state", GST_TYPE_MCVT_STATE, &state));
      not_initialised += state == GST_MCVT_STATE_NOT_INITIALISED;
    }
  }
  fail_unless (states > 0);
  fail_unless_equals_int (not_initialised, 2);  /* frames 3 and 7 */
  inits = tp_named (messages, "mcvt-init");
  cancels = tp_named (messages, "mcvt-cancel");
  fail_unless_equals_int (inits->len, 2);
  tp_check_control_message (inits->pdata[0], GST_OBJECT (bin), 5, 0, "property", b);
  fail_unless (same_box (b, gt));
  tp_check_control_message (inits->pdata[1], GST_OBJECT (bin), 5, 5, "signal", b);
  fail_unless (same_box (b, water_box));
  fail_unless_equals_int (cancels->len, 2);
  tp_check_control_message (cancels->pdata[0], GST_OBJECT (bin), 5, 3, "signal", b);
  fail_unless (same_box (b, last), "mcvt-cancel on frame 3: not the last box");
  tp_check_control_message (cancels->pdata[1], GST_OBJECT (bin), 5, 7, "property", b);
  fail_unless (same_box (b, before_null), "mcvt-cancel on frame 7: not the last box");

  g_ptr_array_unref (inits);
  g_ptr_array_unref (cancels);
  g_ptr_array_unref (messages);
  gst_object_unref (bus);
  gst_harness_teardown (h);
  g_free (desc);
  g_free (init);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
}
GST_END_TEST;

#define POLICY_FRAMES 9
#define POLICY_AWAY 5

/* identity with a detector's probe (the boat's ground truth on every frame
 * but POLICY_AWAY, open water there) ! mcvtbin init-roi-type=detector
 * @props: the frames the track (re)started on, as "0 5 6 ", each with its
 * mcvt-init message from the bin. */
static gchar *
bin_policy_inits (const gchar *props)
{
  static gdouble boxes[POLICY_FRAMES][4];
  GstCaps *caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, POLICY_FRAMES, NULL, 0, 0, &caps);
  gchar *desc = g_strdup_printf ("identity name=det ! mcvtbin name=bin mode=sync "
      "init-roi-type=detector %s", props);
  GstHarness *h = gst_harness_new_parse (desc);
  GstBus *bus = tp_watch (h->element);
  GString *started = g_string_new (NULL), *posted = g_string_new (NULL);
  GPtrArray *messages, *inits;

  for (guint i = 0; i < POLICY_FRAMES; i++) {
    if (i == POLICY_AWAY)
      memcpy (boxes[i], water_box, sizeof water_box);
    else
      tp_groundtruth (TP_SEQUENCE, i + 1, boxes[i]);
  }
  tp_attach_detector (child (h, "det"), "detector", (const gdouble (*)[4]) boxes,
      POLICY_FRAMES);
  gst_harness_set_src_caps (h, gst_caps_ref (caps));
  for (guint i = 0; i < POLICY_FRAMES; i++) {
    GstBuffer *out;
    GstMcvtMeta *m;

    fail_unless_equals_int (gst_harness_push (h, gst_buffer_ref (frames->pdata[i])),
        GST_FLOW_OK);
    out = gst_harness_pull (h);
    m = gst_buffer_get_mcvt_meta (out);
    fail_unless (m != NULL, "frame %u untracked", i);
    if (m->initialised)
      g_string_append_printf (started, "%u ", i);
    gst_buffer_unref (out);
  }
  messages = tp_pop_element_messages (bus);
  inits = tp_named (messages, "mcvt-init");
  for (guint i = 0; i < inits->len; i++) {
    guint64 frame;
    gdouble b[4];

    fail_unless (gst_structure_get_uint64 (gst_message_get_structure (inits->pdata[i]),
            "frame", &frame) && frame < POLICY_FRAMES);
    tp_check_control_message (inits->pdata[i], GST_OBJECT (child (h, "bin")), 0, frame,
        "roi-meta", b);
    fail_unless (same_box (b, boxes[frame]));
    g_string_append_printf (posted, "%" G_GUINT64_FORMAT " ", frame);
  }
  fail_unless_equals_string (posted->str, started->str);
  GST_INFO ("mcvtbin %s: started on frames %s", props, started->str);

  g_ptr_array_unref (inits);
  g_ptr_array_unref (messages);
  gst_object_unref (bus);
  gst_harness_teardown (h);
  g_string_free (posted, TRUE);
  g_free (desc);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
  return g_string_free (started, FALSE);
}

/* The policy through the bin (mcvtfeatures judges against the state
 * mcvtupdate reported): always restarts on every detection; on-disagreement,
 * the default, on the detection away from the track and on the boat's
 * right after it; when-lost on the first only. */
GST_START_TEST (test_bin_roi_policy)
{
  gchar *always = bin_policy_inits ("init-roi-policy=always");
  gchar *disagreement = bin_policy_inits ("");
  gchar *when_lost = bin_policy_inits ("init-roi-policy=when-lost");

  fail_unless_equals_string (always, "0 1 2 3 4 5 6 7 8 ");
  fail_unless_equals_string (disagreement, "0 5 6 ");
  fail_unless_equals_string (when_lost, "0 ");
  g_free (always);
  g_free (disagreement);
  g_free (when_lost);
}
GST_END_TEST;

/* A change of frame size mid-stream restarts the track through the stages
 * on its last box scaled to the new size, and the stages go on tracking. */
GST_START_TEST (test_resolution_change_through_bin)
{
  GstCaps *caps, *small_caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, 6, NULL, 0, 0, &caps);
  GPtrArray *small = tp_decode (TP_SEQUENCE, 6, NULL, 640, 360, &small_caps);
  gdouble gt[4], b[4], last[4] = { 0 };
  gchar *init = gt_text (TP_SEQUENCE, 1, gt);
  gchar *desc = g_strdup_printf ("mcvtbin mode=sync init-box=%s", init);
  GstHarness *h = gst_harness_new_parse (desc);
  GstBuffer *out;
  GstMcvtMeta *m;

  gst_harness_set_src_caps (h, gst_caps_ref (caps));
  for (guint i = 0; i < 6; i++) {
    if (i == 3)
      gst_harness_set_src_caps (h, gst_caps_ref (small_caps));
    fail_unless_equals_int (gst_harness_push (h,
            gst_buffer_ref ((i < 3 ? frames : small)->pdata[i])), GST_FLOW_OK);
    out = gst_harness_pull (h);
    m = gst_buffer_get_mcvt_meta (out);
    fail_unless (m != NULL, "frame %u has no meta", i);
    b[0] = m->box.x, b[1] = m->box.y, b[2] = m->box.width, b[3] = m->box.height;
    fail_unless_equals_int (m->initialised, i == 0 || i == 3);
    if (i == 3)
      for (int k = 0; k < 4; k++)
        fail_unless (fabs (b[k] - last[k] / 2) < 1e-9, "box not scaled: %g vs %g", b[k],
            last[k] / 2);
    if (i > 3) {
      tp_groundtruth (TP_SEQUENCE, i + 1, gt);
      for (int k = 0; k < 4; k++)
        gt[k] /= 2;
      fail_unless (tp_iou (b, gt) > 0.6, "frame %u at 640x360: IoU %g", i, tp_iou (b, gt));
    }
    memcpy (last, b, sizeof last);
    gst_buffer_unref (out);
  }
  gst_harness_teardown (h);
  g_free (desc);
  g_free (init);
  gst_caps_unref (caps);
  gst_caps_unref (small_caps);
  g_ptr_array_unref (frames);
  g_ptr_array_unref (small);
}
GST_END_TEST;

/* ------------------------------------------------------ missing files */

static void
check_start_fails (const gchar *properties, const gchar *path)
{
  gchar *desc = g_strdup_printf ("videotestsrc num-buffers=3 ! mcvtbin init-box=10,10,20,20 "
      "%s ! fakesink", properties);

  tp_expect_error (desc, TRUE, path);
  g_free (desc);
}

GST_START_TEST (test_missing_backbone)
{
  check_start_fails ("backbone-location=/nonexistent/backbone.onnx", "/nonexistent/backbone.onnx");
}
GST_END_TEST;

GST_START_TEST (test_missing_head)
{
  check_start_fails ("head-location=/nonexistent/head.onnx", "/nonexistent/head.onnx");
}
GST_END_TEST;

/* NanoTrack v3's backbone with the default (v2) head: OpenCV would run the
 * pair, the verifier refuses it at start, naming the backbone. */
GST_START_TEST (test_mismatched_models)
{
  gchar *backbone = g_build_filename (g_getenv ("MCVT_ASSETS_DIR"), "models", "nanotrackv3",
      "nanotrack_backbone.onnx", NULL);
  gchar *props = g_strdup_printf ("backbone-location=%s", backbone);

  check_start_fails (props, backbone);
  check_start_fails (props, "are not a pair");
  g_free (props);
  g_free (backbone);
}
GST_END_TEST;

GST_START_TEST (test_missing_colornames)
{
  /* the cn cue reads the table; the default, fHOG alone, does not */
  check_start_fails ("cues=cn+gray+hog colornames-location=/nonexistent/w2crs.f32",
      "/nonexistent/w2crs.f32");
}
GST_END_TEST;

/* ------------------------------------------------------- response map */

/* The maps of @n frames of @sequence through @desc (frame 0 has none). */
static GPtrArray *
response_maps (const gchar *desc, GPtrArray *frames, GstCaps *caps, guint *corrected)
{
  GstHarness *h = gst_harness_new_parse (desc);
  GPtrArray *maps = g_ptr_array_new_with_free_func ((GDestroyNotify) gst_buffer_unref);

  gst_harness_set_src_caps (h, gst_caps_ref (caps));
  for (guint i = 0; i < frames->len; i++) {
    GstBuffer *out;

    fail_unless_equals_int (gst_harness_push (h, gst_buffer_ref (frames->pdata[i])),
        GST_FLOW_OK);
    out = gst_harness_pull (h);
    fail_unless_equals_int (gst_buffer_get_mcvt_response_meta (out) != NULL, i > 0);
    *corrected += gst_buffer_get_mcvt_meta (out)->corrected;
    g_ptr_array_add (maps, out);
  }
  gst_harness_teardown (h);
  return maps;
}

/* mcvtbin response-map=true (mcvtfusion's, through the tee and mcvtupdate)
 * gives the maps mcvttrack gives on the same frames, value for value: the
 * same tracker up to the verifier, which, verifying only (network-interval=0),
 * corrects nothing here. */
GST_START_TEST (test_response_map_through_bin)
{
  GstCaps *caps;
  GPtrArray *frames = tp_decode ("data/OTB100/Deer", 8, NULL, 0, 0, &caps), *bin, *track;
  gdouble gt[4];
  gchar *init = gt_text ("data/OTB100/Deer", 1, gt);
  gchar *bin_desc = g_strdup_printf ("mcvtbin mode=sync init-box=%s track-id=3 "
      "response-map=true network-interval=0", init);
  gchar *track_desc = g_strdup_printf ("mcvttrack init-box=%s track-id=3 cues=hog response-map=true",
      init);
  guint corrected = 0;

  bin = response_maps (bin_desc, frames, caps, &corrected);
  track = response_maps (track_desc, frames, caps, &corrected);
  fail_unless_equals_int (corrected, 0);
  for (guint i = 1; i < frames->len; i++) {
    GstMcvtResponseMeta *a = gst_buffer_get_mcvt_response_meta (bin->pdata[i]);
    GstMcvtResponseMeta *b = gst_buffer_get_mcvt_response_meta (track->pdata[i]);

    fail_unless_equals_int (a->track_id, 3);
    fail_unless (a->width == b->width && a->height == b->height);
    fail_unless (a->centre_x == b->centre_x && a->centre_y == b->centre_y);
    fail_unless (memcmp (a->map, b->map, sizeof (gfloat) * a->width * a->height) == 0,
        "frame %u: mcvtbin's map differs from mcvttrack's", i);
  }
  g_ptr_array_unref (bin);
  g_ptr_array_unref (track);
  g_free (bin_desc);
  g_free (track_desc);
  g_free (init);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
}
GST_END_TEST;

/* Off by default, on mcvtfusion and on the bin, which shows it as its own. */
GST_START_TEST (test_response_map_property)
{
  static const gchar *factories[] = { "mcvtfusion", "mcvtbin" };

  for (guint f = 0; f < G_N_ELEMENTS (factories); f++) {
    GstElement *e = gst_element_factory_make (factories[f], NULL);
    GParamSpec *spec = g_object_class_find_property (G_OBJECT_GET_CLASS (e), "response-map");
    gboolean on = TRUE;

    fail_unless (spec != NULL && G_IS_PARAM_SPEC_BOOLEAN (spec), "%s", factories[f]);
    fail_unless_equals_int (G_PARAM_SPEC_BOOLEAN (spec)->default_value, FALSE);
    g_object_get (e, "response-map", &on, NULL);
    fail_unless_equals_int (on, FALSE);
    g_object_set (e, "response-map", TRUE, NULL);
    g_object_get (e, "response-map", &on, NULL);
    fail_unless_equals_int (on, TRUE);
    gst_object_unref (e);
  }
}
GST_END_TEST;

static Suite *
mcvtstages_suite (void)
{
  Suite *s = suite_create ("mcvtstages");
  TCase *tc = tcase_create ("general");

  tcase_set_timeout (tc, 120);
  suite_add_tcase (s, tc);
  tcase_add_test (tc, test_sync_same_as_library_car14);
  tcase_add_test (tc, test_sync_same_as_library_wakeboard7);
  tcase_add_test (tc, test_async_live_never_waits);
  tcase_add_test (tc, test_gate_threshold_while_paused);
  tcase_add_test (tc, test_async_confidence_from_late_verdicts);
  tcase_add_test (tc, test_eos_with_verification_in_flight);
  tcase_add_test (tc, test_hidden_target_lost_and_reacquired);
  tcase_add_test (tc, test_lost_roi);
  tcase_add_test (tc, test_queue_between_stages);
  tcase_add_test (tc, test_queue_between_stages_live);
  tcase_add_test (tc, test_stage_without_features);
  tcase_add_test (tc, test_sync_verdict_timeout);
  tcase_add_test (tc, test_caps_all_formats);
  tcase_add_test (tc, test_bin_yuy2_camera);
  tcase_add_test (tc, test_gate_thresholds_reach_the_tracker);
  tcase_add_test (tc, test_reinit_through_bin);
  tcase_add_test (tc, test_bin_cancel_and_messages);
  tcase_add_test (tc, test_bin_roi_policy);
  tcase_add_test (tc, test_resolution_change_through_bin);
  tcase_add_test (tc, test_missing_backbone);
  tcase_add_test (tc, test_mismatched_models);
  tcase_add_test (tc, test_missing_head);
  tcase_add_test (tc, test_missing_colornames);
  tcase_add_test (tc, test_response_map_through_bin);
  tcase_add_test (tc, test_response_map_property);
  return s;
}

GST_CHECK_MAIN (mcvtstages);
