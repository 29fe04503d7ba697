/* mcvtselect in a pipeline (appsrc ! mcvtselect ! mcvttrack ! appsink) on
 * boat5 frames, its commands sent as UDP datagrams to the port it picked:
 * a SELECT naming a kept frame starts the track there and replays the
 * frames since, which the sink never sees; a time older than every kept
 * frame takes the oldest; CANCEL, POINT (a box of point-box-size around
 * it, on the newest frame), a bad datagram (a warning) and no tracker (an
 * error at start). */
#include "test-plugins-common.h"

#include <gio/gio.h>
#include <gst/app/gstappsink.h>
#include <gst/app/gstappsrc.h>

#include "gstmcvtmeta.h"

#define N_FRAMES 14
#define FRAME (GST_SECOND / 30)

typedef struct {
  GstElement *pipeline, *src, *select;
  GstAppSink *sink;
  GPtrArray *frames;
  GstCaps *caps;
  GstBus *bus;
  GSocket *socket;
  guint next;              /* the next frame to push */
} Board;

static Board
board_new (void)
{
  Board b = { 0 };
  GError *err = NULL;

  b.frames = tp_decode (TP_SEQUENCE, N_FRAMES, "I420", 320, 180, &b.caps);
  b.pipeline = gst_parse_launch ("appsrc name=src format=time ! mcvtselect name=sel "
      "tracker=t port=0 address=127.0.0.1 history=4 point-box-size=40,30 ! mcvttrack name=t "
      "! appsink name=sink sync=false", &err);
  fail_unless (b.pipeline, "%s", err ? err->message : "");
  b.src = gst_bin_get_by_name (GST_BIN (b.pipeline), "src");
  b.select = gst_bin_get_by_name (GST_BIN (b.pipeline), "sel");
  b.sink = GST_APP_SINK (gst_bin_get_by_name (GST_BIN (b.pipeline), "sink"));
  g_object_set (b.src, "caps", b.caps, NULL);
  b.bus = gst_element_get_bus (b.pipeline);
  fail_unless (gst_element_set_state (b.pipeline, GST_STATE_PLAYING) != GST_STATE_CHANGE_FAILURE);
  b.socket = g_socket_new (G_SOCKET_FAMILY_IPV4, G_SOCKET_TYPE_DATAGRAM,
      G_SOCKET_PROTOCOL_UDP, &err);
  fail_unless (b.socket, "%s", err ? err->message : "");
  return b;
}

static void
board_free (Board *b)
{
  gst_element_set_state (b->pipeline, GST_STATE_NULL);
  g_object_unref (b->socket);
  gst_object_unref (b->bus);
  gst_object_unref (b->src);
  gst_object_unref (b->select);
  gst_object_unref (b->sink);
  gst_object_unref (b->pipeline);
  gst_caps_unref (b->caps);
  g_ptr_array_unref (b->frames);
}

/* Sends @text to mcvtselect's port. */
static void
send_datagram (Board *b, const gchar *text)
{
  guint port;
  GInetAddress *lo = g_inet_address_new_loopback (G_SOCKET_FAMILY_IPV4);
  GSocketAddress *to;
  GError *err = NULL;

  g_object_get (b->select, "bound-port", &port, NULL);
  fail_unless (port > 0);
  to = g_inet_socket_address_new (lo, port);
  fail_unless (g_socket_send_to (b->socket, to, text, strlen (text), NULL, &err) > 0, "%s",
      err ? err->message : "");
  g_object_unref (to);
  g_object_unref (lo);
}

/* Sends the well-formed command @text and waits until mcvtselect's thread
 * took it ("received" counts it), so that the next frame applies it. */
static void
send_command (Board *b, const gchar *text)
{
  guint64 before, now;
  gint64 deadline = g_get_monotonic_time () + 30 * G_USEC_PER_SEC;

  g_object_get (b->select, "received", &before, NULL);
  send_datagram (b, text);
  do {
    g_usleep (5 * 1000);
    g_object_get (b->select, "received", &now, NULL);
  } while (now == before && g_get_monotonic_time () < deadline);
  fail_unless (now > before, "mcvtselect did not receive \"%s\" in 30 s", text);
}

/* Pushes the next frame and pulls what the sink gets for it: that frame,
 * once (replays stop at the tracker). Returns its track, or NULL; *@time
 * its capture time. */
static gboolean
push_frame (Board *b, GstMcvtMeta *track, guint64 *time)
{
  GstBuffer *buf = gst_buffer_copy (g_ptr_array_index (b->frames, b->next));
  GstSample *s;
  GstBuffer *out;
  GstMcvtMeta *m;
  GstReferenceTimestampMeta *ts;
  GstCaps *unix_caps = gst_caps_from_string ("timestamp/x-unix");

  GST_BUFFER_PTS (buf) = b->next * FRAME;
  GST_BUFFER_DURATION (buf) = FRAME;
  fail_unless_equals_int (gst_app_src_push_buffer (GST_APP_SRC (b->src), buf), GST_FLOW_OK);
  s = gst_app_sink_try_pull_sample (b->sink, 10 * GST_SECOND);
  fail_unless (s, "frame %u did not come", b->next);
  out = gst_sample_get_buffer (s);
  fail_unless_equals_uint64 (GST_BUFFER_PTS (out), b->next * FRAME);
  ts = gst_buffer_get_reference_timestamp_meta (out, unix_caps);
  fail_unless (ts, "frame %u has no capture time", b->next);
  if (time)
    *time = ts->timestamp / GST_USECOND;
  m = gst_buffer_get_mcvt_meta (out);
  if (m && track)
    *track = *m;
  gst_sample_unref (s);
  gst_caps_unref (unix_caps);
  b->next++;
  return m != NULL;
}

/* The next element message named @name, skipping the others. */
static const GstStructure *
next_message (Board *b, const gchar *name, GstMessage **msg)
{
  while ((*msg = gst_bus_pop_filtered (b->bus, GST_MESSAGE_ELEMENT))) {
    const GstStructure *s = gst_message_get_structure (*msg);
    if (gst_structure_has_name (s, name))
      return s;
    gst_message_unref (*msg);
  }
  fail ("no %s message", name);
  return NULL;
}

static guint64
uint64_field (const GstStructure *s, const gchar *name)
{
  guint64 v = 0;

  fail_unless (gst_structure_get_uint64 (s, name, &v), "no %s", name);
  return v;
}

static void
check_box (const GstStructure *s, gdouble x, gdouble y, gdouble w, gdouble h)
{
  const GValue *box = gst_structure_get_value (s, "box");

  fail_unless (box && gst_value_array_get_size (box) == 4);
  fail_unless_equals_float (g_value_get_double (gst_value_array_get_value (box, 0)), x);
  fail_unless_equals_float (g_value_get_double (gst_value_array_get_value (box, 1)), y);
  fail_unless_equals_float (g_value_get_double (gst_value_array_get_value (box, 2)), w);
  fail_unless_equals_float (g_value_get_double (gst_value_array_get_value (box, 3)), h);
}

GST_START_TEST (test_select_replays)
{
  Board b = board_new ();
  guint64 times[N_FRAMES];
  GstMcvtMeta track;
  GstMessage *msg;
  const GstStructure *s;
  guint replayed;
  gchar *text;

  for (guint i = 0; i < 6; i++)
    fail_if (push_frame (&b, NULL, &times[i]), "frame %u tracked before a selection", i);
  /* history=4 keeps frames 2..5, and 6 once it comes */
  text = g_strdup_printf ("MCVT1 SELECT %" G_GUINT64_FORMAT " 135 45 50 40\n", times[3]);
  send_command (&b, text);
  g_free (text);
  fail_unless (push_frame (&b, &track, &times[6]), "frame 6 has no track");
  fail_if (track.initialised, "the track started on frame 6, not on frame 3");
  s = next_message (&b, "mcvt-init", &msg);
  fail_unless_equals_uint64 (uint64_field (s, "pts"), 3 * FRAME);
  gst_message_unref (msg);
  s = next_message (&b, "mcvt-select", &msg);
  fail_unless_equals_string (gst_structure_get_string (s, "action"), "SELECT");
  fail_unless_equals_uint64 (uint64_field (s, "requested-time"), times[3]);
  fail_unless_equals_uint64 (uint64_field (s, "frame-time"), times[3]);
  fail_unless_equals_uint64 (uint64_field (s, "pts"), 3 * FRAME);
  fail_unless (gst_structure_get_uint (s, "replayed", &replayed));
  fail_unless_equals_int (replayed, 3);
  check_box (s, 135, 45, 50, 40);
  gst_message_unref (msg);

  /* older than every frame kept (4..7 once 7 comes): the oldest, 4 */
  send_command (&b, "MCVT1 SELECT 1 100 50 40 40");
  fail_unless (push_frame (&b, &track, &times[7]));
  s = next_message (&b, "mcvt-select", &msg);
  fail_unless_equals_uint64 (uint64_field (s, "frame-time"), times[4]);
  fail_unless (gst_structure_get_uint (s, "replayed", &replayed));
  fail_unless_equals_int (replayed, 3);
  gst_message_unref (msg);

  send_command (&b, "MCVT1 CANCEL");
  fail_if (push_frame (&b, NULL, NULL), "a track after the cancel");
  fail_if (push_frame (&b, NULL, NULL), "a track after the cancel");
  s = next_message (&b, "mcvt-select", &msg);
  fail_unless_equals_string (gst_structure_get_string (s, "action"), "CANCEL");
  gst_message_unref (msg);

  /* a point on the newest frame: point-box-size around it, no replay */
  send_command (&b, "MCVT1 POINT 0 160 90");
  fail_unless (push_frame (&b, &track, NULL));
  fail_unless (track.initialised);
  fail_unless_equals_float (track.box.width, 40);
  fail_unless_equals_float (track.box.height, 30);
  s = next_message (&b, "mcvt-select", &msg);
  fail_unless (gst_structure_get_uint (s, "replayed", &replayed));
  fail_unless_equals_int (replayed, 0);
  check_box (s, 140, 75, 40, 30);
  gst_message_unref (msg);
  {
    guint64 n;
    g_object_get (b.select, "selections", &n, NULL);
    fail_unless_equals_uint64 (n, 4);
  }
  board_free (&b);
}
GST_END_TEST;

/* A bad datagram is a warning naming the reason, and changes nothing. */
GST_START_TEST (test_bad_datagram)
{
  Board b = board_new ();
  GstMessage *msg;
  gchar *text;

  fail_if (push_frame (&b, NULL, NULL));
  send_datagram (&b, "MCVT1 SELECT 0 1 2 3\n");
  msg = gst_bus_timed_pop_filtered (b.bus, 30 * GST_SECOND, GST_MESSAGE_WARNING);
  fail_if (push_frame (&b, NULL, NULL), "a bad command started a track");
  fail_unless (msg, "no warning");
  text = tp_message_text (msg);
  fail_unless (strstr (text, "ignored: SELECT takes a frame time and 4 numbers"), "%s", text);
  g_free (text);
  gst_message_unref (msg);
  {
    guint64 n;
    g_object_get (b.select, "received", &n, NULL);
    fail_unless_equals_uint64 (n, 0);
  }
  board_free (&b);
}
GST_END_TEST;

/* A sender that keeps sending bad datagrams: the first ten are warnings on
 * the bus, the tenth saying that the next are only logged, and the rest do
 * not reach the bus. */
GST_START_TEST (test_bad_datagrams_limited)
{
  Board b = board_new ();
  GstMessage *msg;
  gchar *text;
  int warnings = 0;

  for (int i = 0; i < 14; i++)
    send_datagram (&b, "MCVT1 NOPE\n");
  /* datagrams are read in order: once this one is taken, so were those */
  send_command (&b, "MCVT1 CANCEL");
  while ((msg = gst_bus_pop_filtered (b.bus, GST_MESSAGE_WARNING))) {
    warnings++;
    text = tp_message_text (msg);
    fail_unless ((strstr (text, "further bad datagrams are only logged") != NULL)
        == (warnings == 10), "warning %d: %s", warnings, text);
    g_free (text);
    gst_message_unref (msg);
  }
  fail_unless_equals_int (warnings, 10);
  board_free (&b);
}
GST_END_TEST;

GST_START_TEST (test_errors_at_start)
{
  tp_expect_error ("videotestsrc num-buffers=5 ! mcvtselect ! mcvttrack ! fakesink", TRUE,
      "No tracker: set the tracker property");
  tp_expect_error ("videotestsrc num-buffers=5 ! mcvtselect tracker=nope ! mcvttrack ! "
      "fakesink", TRUE, "No element named \"nope\"");
  tp_expect_error ("videotestsrc num-buffers=5 ! mcvtselect tracker=f ! mcvttrack ! "
      "fakesink name=f", TRUE, "has no \"init\" and \"cancel\" action signals");
  tp_expect_error ("videotestsrc num-buffers=5 ! mcvtselect tracker=t address=1.2.3 ! "
      "mcvttrack name=t ! fakesink", TRUE, "\"1.2.3\" is not an IP address");
  {
    /* a port another socket holds (with reuse, as an older mcvtselect
     * did): an error naming it, not a shared port */
    GInetAddress *lo = g_inet_address_new_loopback (G_SOCKET_FAMILY_IPV4);
    GSocketAddress *any = g_inet_socket_address_new (lo, 0), *bound;
    GSocket *taken = g_socket_new (G_SOCKET_FAMILY_IPV4, G_SOCKET_TYPE_DATAGRAM,
        G_SOCKET_PROTOCOL_UDP, NULL);
    gchar *desc, *expected;
    guint port;

    fail_unless (taken && g_socket_bind (taken, any, TRUE, NULL));
    bound = g_socket_get_local_address (taken, NULL);
    port = g_inet_socket_address_get_port (G_INET_SOCKET_ADDRESS (bound));
    desc = g_strdup_printf ("videotestsrc num-buffers=5 ! mcvtselect tracker=t "
        "address=127.0.0.1 port=%u ! mcvttrack name=t ! fakesink", port);
    expected = g_strdup_printf ("Cannot listen on UDP 127.0.0.1:%u", port);
    tp_expect_error (desc, TRUE, expected);
    g_free (desc);
    g_free (expected);
    g_object_unref (bound);
    g_object_unref (any);
    g_object_unref (lo);
    g_object_unref (taken);
  }
}
GST_END_TEST;

static Suite *
mcvtselect_suite (void)
{
  Suite *s = suite_create ("mcvtselect");
  TCase *tc = tcase_create ("general");

  suite_add_tcase (s, tc);
  tcase_set_timeout (tc, 120);
  tcase_add_test (tc, test_select_replays);
  tcase_add_test (tc, test_bad_datagram);
  tcase_add_test (tc, test_bad_datagrams_limited);
  tcase_add_test (tc, test_errors_at_start);
  return s;
}

GST_CHECK_MAIN (mcvtselect);
