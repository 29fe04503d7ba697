/* mcvtklvenc and mcvtklvdec as elements: one KLV buffer per frame with its
 * PTS, the track and the capture time in it; back on the ground the metas
 * on the frames of the same PTS, garbage and truncated KLV dropped with a
 * warning, a frame whose KLV is lost or never comes passing without. */
#include "test-plugins-common.h"

#include <gst/app/gstappsink.h>
#include <gst/app/gstappsrc.h>

#include "gstmcvtmeta.h"
#include "mcvtklvcodec.h"

#define W 320
#define H 240
#define FRAME (GST_SECOND / 30)
#define VIDEO_CAPS "video/x-raw,format=GRAY8,width=320,height=240,framerate=30/1"

static GstBuffer *
video_frame (guint i)
{
  GstBuffer *buf = gst_buffer_new_allocate (NULL, W * H, NULL);

  gst_buffer_memset (buf, 0, i, W * H);
  GST_BUFFER_PTS (buf) = GST_BUFFER_DTS (buf) = i * FRAME;
  GST_BUFFER_DURATION (buf) = FRAME;
  return buf;
}

/* A track on frame @i: a box moving right. */
static void
add_track (GstBuffer *buf, guint i)
{
  GstMcvtMeta *m = gst_buffer_add_mcvt_meta (buf);

  m->track_id = 7;
  m->frame = i;
  m->state = i == 0 ? GST_MCVT_STATE_TRACKING : GST_MCVT_STATE_DOUBTFUL;
  m->initialised = i == 0;
  m->confidence = 0.25 + i / 100.0;
  m->box = (GstMcvtBox) { 10.125 + i, 20.5, 40.25, 30.75 };
}

static gboolean
read_klv (GstBuffer *buf, McvtKlvFrame *f)
{
  GstMapInfo map;
  gchar *error = NULL;
  gboolean ok;

  gst_buffer_map (buf, &map, GST_MAP_READ);
  ok = mcvt_klv_read (map.data, map.size, f, &error);
  gst_buffer_unmap (buf, &map);
  fail_unless (ok, "%s", error);
  return ok;
}

/* Every frame gives a KLV buffer of its PTS; tracked frames carry the
 * track, the capture time is the frame's reference meta's. */
GST_START_TEST (test_enc_per_frame)
{
  GstHarness *h = gst_harness_new ("mcvtklvenc");
  GstCaps *want = gst_caps_from_string ("meta/x-klv, parsed=(boolean)true");
  GstCaps *unix_caps = gst_caps_from_string ("timestamp/x-unix");

  gst_harness_set_src_caps_str (h, VIDEO_CAPS);
  for (guint i = 0; i < 6; i++) {
    GstBuffer *in = video_frame (i), *out;
    McvtKlvFrame f;

    if (i >= 2)
      add_track (in, i);
    gst_buffer_add_reference_timestamp_meta (in, unix_caps,
        (G_GUINT64_CONSTANT (1765939093000000) + i * 33333) * GST_USECOND,
        GST_CLOCK_TIME_NONE);
    out = gst_harness_push_and_pull (h, in);
    fail_unless (out);
    fail_unless_equals_uint64 (GST_BUFFER_PTS (out), i * FRAME);
    fail_unless_equals_uint64 (GST_BUFFER_DURATION (out), FRAME);
    fail_if (gst_buffer_get_mcvt_meta (out), "a video meta on the KLV buffer");
    read_klv (out, &f);
    fail_unless_equals_uint64 (f.frame_number, i);
    fail_unless_equals_uint64 (f.timestamp_us, G_GUINT64_CONSTANT (1765939093000000) + i * 33333);
    fail_unless_equals_int (f.width, W);
    fail_unless_equals_int (f.height, H);
    fail_unless_equals_int (f.has_track, i >= 2);
    fail_unless_equals_int (f.has_target, i >= 2);
    if (i >= 2) {
      fail_unless_equals_int (f.track_id, 7);
      fail_unless_equals_int (f.state, GST_MCVT_STATE_DOUBTFUL);
      fail_unless_equals_float (f.box.x, 10.125 + i);
      fail_unless_equals_float (f.box.height, 30.75);
    }
    gst_buffer_unref (out);
  }
  {
    GstCaps *caps = gst_pad_get_current_caps (h->sinkpad);
    fail_unless (gst_caps_is_equal (caps, want));
    gst_caps_unref (caps);
  }
  gst_caps_unref (want);
  gst_caps_unref (unix_caps);
  gst_harness_teardown (h);
}
GST_END_TEST;

/* ---------------------------------------------------------------- ground */

typedef struct {
  GstElement *pipeline, *video, *klv, *dec;
  GstAppSink *sink;
} Ground;

static Ground
ground_new (guint timeout_ms)
{
  Ground g;
  gchar *desc = g_strdup_printf ("appsrc name=v format=time caps=" VIDEO_CAPS " ! queue "
      "! k.video appsrc name=kl format=time caps=meta/x-klv,parsed=true ! queue ! k.klv "
      "mcvtklvdec name=k timeout=%u ! appsink name=s sync=false", timeout_ms);
  GError *err = NULL;

  g.pipeline = gst_parse_launch (desc, &err);
  fail_unless (g.pipeline, "%s", err ? err->message : "");
  g_free (desc);
  g.video = gst_bin_get_by_name (GST_BIN (g.pipeline), "v");
  g.klv = gst_bin_get_by_name (GST_BIN (g.pipeline), "kl");
  g.dec = gst_bin_get_by_name (GST_BIN (g.pipeline), "k");
  g.sink = GST_APP_SINK (gst_bin_get_by_name (GST_BIN (g.pipeline), "s"));
  fail_unless (gst_element_set_state (g.pipeline, GST_STATE_PLAYING) != GST_STATE_CHANGE_FAILURE);
  return g;
}

static void
ground_free (Ground *g)
{
  gst_element_set_state (g->pipeline, GST_STATE_NULL);
  gst_object_unref (g->video);
  gst_object_unref (g->klv);
  gst_object_unref (g->dec);
  gst_object_unref (g->sink);
  gst_object_unref (g->pipeline);
}

/* Video frames 0 .. @n - 1 into the ground's video source. */
static void
push_video_frames (const Ground *g, guint n)
{
  for (guint i = 0; i < n; i++)
    fail_unless_equals_int (gst_app_src_push_buffer (GST_APP_SRC (g->video), video_frame (i)),
        GST_FLOW_OK);
}

/* Frame @i's KLV as mcvtklvenc writes it. */
static GstBuffer *
klv_of (guint i)
{
  GstBuffer *video = video_frame (i);
  GstMcvtMeta *m;
  McvtKlvFrame f;
  GByteArray *bytes = g_byte_array_new ();
  GstBuffer *buf;

  add_track (video, i);
  m = gst_buffer_get_mcvt_meta (video);
  mcvt_klv_frame_init (&f);
  f.timestamp_us = 1000000 + i;
  f.frame_number = i;
  f.width = W;
  f.height = H;
  mcvt_klv_frame_set_meta (&f, m);
  mcvt_klv_write (&f, bytes);
  buf = gst_buffer_new_memdup (bytes->data, bytes->len);
  GST_BUFFER_PTS (buf) = GST_BUFFER_PTS (video);
  g_byte_array_unref (bytes);
  gst_buffer_unref (video);
  return buf;
}

static GstBuffer *
bytes_at (guint i, const guint8 *data, gsize size)
{
  GstBuffer *buf = gst_buffer_new_memdup (data, size);

  GST_BUFFER_PTS (buf) = i * FRAME;
  return buf;
}

/* The warnings waiting on @bus; fails on an error. */
static guint
count_warnings (GstElement *pipeline)
{
  GstBus *bus = gst_element_get_bus (pipeline);
  GstMessage *msg;
  guint n = 0;

  while ((msg = gst_bus_pop_filtered (bus, GST_MESSAGE_WARNING | GST_MESSAGE_ERROR))) {
    gchar *text = tp_message_text (msg);
    fail_if (GST_MESSAGE_TYPE (msg) == GST_MESSAGE_ERROR, "error: %s", text);
    GST_INFO ("warning: %s", text);
    g_free (text);
    n++;
    gst_message_unref (msg);
  }
  gst_object_unref (bus);
  return n;
}

/* Ten frames; frame 3's KLV is garbage, 5's truncated, 7's lost. The
 * others get their track back exactly, those three pass without. */
GST_START_TEST (test_dec_bad_klv)
{
  /* KLV EOS ends the waits: the timeout only guards against a hang */
  Ground g = ground_new (60000);
  const guint8 garbage[40] = { 0x06, 0x0e, 0x2b, 0x34, 0xff, 0xff, 0xff };

  for (guint i = 0; i < 10; i++) {
    GstBuffer *buf = klv_of (i);
    if (i == 3) {
      gst_buffer_unref (buf);
      buf = bytes_at (3, garbage, sizeof garbage);
    } else if (i == 5) {
      gst_buffer_resize (buf, 0, gst_buffer_get_size (buf) - 9);
    } else if (i == 7) {
      gst_buffer_unref (buf);
      continue;
    }
    fail_unless_equals_int (gst_app_src_push_buffer (GST_APP_SRC (g.klv), buf), GST_FLOW_OK);
  }
  push_video_frames (&g, 10);
  gst_app_src_end_of_stream (GST_APP_SRC (g.klv));
  gst_app_src_end_of_stream (GST_APP_SRC (g.video));
  for (guint i = 0; i < 10; i++) {
    GstSample *s = gst_app_sink_try_pull_sample (g.sink, 10 * GST_SECOND);
    GstBuffer *buf;
    GstMcvtMeta *m;

    fail_unless (s, "frame %u did not come", i);
    buf = gst_sample_get_buffer (s);
    fail_unless_equals_uint64 (GST_BUFFER_PTS (buf), i * FRAME);
    m = gst_buffer_get_mcvt_meta (buf);
    if (i == 3 || i == 5 || i == 7) {
      fail_if (m, "frame %u has a track from KLV that was bad or lost", i);
      fail_if (gst_buffer_get_video_region_of_interest_meta (buf));
    } else {
      fail_unless (m, "frame %u has no track", i);
      fail_unless_equals_int (m->track_id, 7);
      fail_unless_equals_uint64 (m->frame, i);
      fail_unless_equals_int (m->state, i == 0 ? GST_MCVT_STATE_TRACKING : GST_MCVT_STATE_DOUBTFUL);
      fail_unless_equals_int (m->initialised, i == 0);
      fail_unless (m->confidence == 0.25 + i / 100.0);
      fail_unless (m->box.x == 10.125 + i && m->box.y == 20.5 && m->box.width == 40.25
          && m->box.height == 30.75);
      fail_unless (gst_buffer_get_video_region_of_interest_meta (buf));
    }
    gst_sample_unref (s);
  }
  fail_unless (gst_app_sink_is_eos (g.sink) || !gst_app_sink_try_pull_sample (g.sink, GST_SECOND));
  fail_unless_equals_int (count_warnings (g.pipeline), 2);
  {
    guint64 matched, unmatched;
    g_object_get (g.dec, "matched", &matched, "unmatched", &unmatched, NULL);
    fail_unless_equals_uint64 (matched, 7);
    fail_unless_equals_uint64 (unmatched, 3);
  }
  ground_free (&g);
}
GST_END_TEST;

/* No KLV at all (a stream without it): the first frame waits for the
 * timeout, the others pass at once, all without metas. */
GST_START_TEST (test_dec_without_klv)
{
  Ground g = ground_new (300);
  gint64 start = g_get_monotonic_time ();

  push_video_frames (&g, 30);
  gst_app_src_end_of_stream (GST_APP_SRC (g.video));
  for (guint i = 0; i < 30; i++) {
    GstSample *s = gst_app_sink_try_pull_sample (g.sink, 10 * GST_SECOND);
    fail_unless (s, "frame %u did not come", i);
    fail_if (gst_buffer_get_mcvt_meta (gst_sample_get_buffer (s)));
    gst_sample_unref (s);
  }
  /* one timeout, not thirty */
  fail_unless (g_get_monotonic_time () - start < 3 * G_USEC_PER_SEC);
  ground_free (&g);
}
GST_END_TEST;

/* The board restarts: its PTS go back to 0 while KLV of the old stream,
 * whose frames never came, still waits. The new frames get the new
 * stream's KLV, all of them, whichever of KLV and video comes first. */
GST_START_TEST (test_dec_pts_back)
{
  Ground g = ground_new (60000);

  for (guint i = 0; i < 10; i++) {
    GstBuffer *buf = klv_of (i);

    GST_BUFFER_PTS (buf) += 20 * GST_SECOND;
    fail_unless_equals_int (gst_app_src_push_buffer (GST_APP_SRC (g.klv), buf), GST_FLOW_OK);
  }
  for (guint i = 0; i < 10; i++)
    fail_unless_equals_int (gst_app_src_push_buffer (GST_APP_SRC (g.klv), klv_of (i)),
        GST_FLOW_OK);
  push_video_frames (&g, 10);
  gst_app_src_end_of_stream (GST_APP_SRC (g.klv));
  gst_app_src_end_of_stream (GST_APP_SRC (g.video));
  for (guint i = 0; i < 10; i++) {
    GstSample *s = gst_app_sink_try_pull_sample (g.sink, 30 * GST_SECOND);
    GstMcvtMeta *m;

    fail_unless (s, "frame %u did not come", i);
    m = gst_buffer_get_mcvt_meta (gst_sample_get_buffer (s));
    fail_unless (m, "frame %u has no track after the PTS went back", i);
    fail_unless_equals_uint64 (m->frame, i);
    gst_sample_unref (s);
  }
  {
    guint64 matched, unmatched;
    g_object_get (g.dec, "matched", &matched, "unmatched", &unmatched, NULL);
    fail_unless_equals_uint64 (matched, 10);
    fail_unless_equals_uint64 (unmatched, 0);
  }
  ground_free (&g);
}
GST_END_TEST;

/* A frame waiting for its KLV does not hold a state change. */
GST_START_TEST (test_dec_stop_while_waiting)
{
  Ground g = ground_new (60000);
  gint64 start;

  fail_unless_equals_int (gst_app_src_push_buffer (GST_APP_SRC (g.video), video_frame (0)),
      GST_FLOW_OK);
  g_usleep (200 * 1000);
  start = g_get_monotonic_time ();
  gst_element_set_state (g.pipeline, GST_STATE_NULL);
  fail_unless (g_get_monotonic_time () - start < 5 * G_USEC_PER_SEC);
  ground_free (&g);
}
GST_END_TEST;

static Suite *
mcvtklv_suite (void)
{
  Suite *s = suite_create ("mcvtklv");
  TCase *tc = tcase_create ("general");

  suite_add_tcase (s, tc);
  tcase_add_test (tc, test_enc_per_frame);
  tcase_add_test (tc, test_dec_bad_klv);
  tcase_add_test (tc, test_dec_without_klv);
  tcase_add_test (tc, test_dec_pts_back);
  tcase_add_test (tc, test_dec_stop_while_waiting);
  return s;
}

GST_CHECK_MAIN (mcvtklv);
