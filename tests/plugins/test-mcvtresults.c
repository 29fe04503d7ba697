/* mcvtresults: one line per frame in mcvt-bench's format, each on disk as
 * soon as its frame has passed, everything on disk at EOS, a clear error
 * when the file cannot be opened, is the other file or is a FIFO without a
 * reader. */
/* symlink(), mkfifo() under -std=c11 */
#define _XOPEN_SOURCE 700

#include "test-plugins-common.h"

#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <glib/gstdio.h>

#include "gstmcvtmeta.h"

static gchar *
temp_path (const gchar *name)
{
  gchar *dir = g_dir_make_tmp ("mcvt-results-XXXXXX", NULL);
  gchar *path = g_build_filename (dir, name, NULL);

  g_free (dir);
  return path;
}

/* Removes @path and the temporary folder temp_path() made for it. */
static void
remove_temp (gchar *path)
{
  gchar *dir = g_path_get_dirname (path);

  g_unlink (path);
  g_rmdir (dir);
  g_free (dir);
  g_free (path);
}

/* The lines of @path now, or NULL when it cannot be read. */
static gchar **
read_lines (const gchar *path, guint *n)
{
  gchar *text, **lines;

  if (!g_file_get_contents (path, &text, NULL, NULL))
    return NULL;
  lines = g_strsplit (text, "\n", -1);
  /* A complete file ends with a newline: the last piece is empty. */
  *n = g_strv_length (lines);
  fail_unless (*n > 0 && lines[*n - 1][0] == '\0', "%s does not end with a newline", path);
  (*n)--;
  g_free (text);
  return lines;
}

GST_START_TEST (test_lines_on_disk_as_frames_pass)
{
  GstCaps *caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, 10, NULL, 0, 0, &caps);
  gchar *path = temp_path ("boxes.txt"), *json = temp_path ("boxes.jsonl");
  gdouble gt[4];
  gchar *init, *desc;
  GstHarness *h;
  GString *expected = g_string_new (NULL);
  gchar **lines;
  guint n;

  tp_groundtruth (TP_SEQUENCE, 1, gt);
  init = tp_box_text (gt[0], gt[1], gt[2], gt[3]);
  desc = g_strdup_printf ("mcvttrack init-box=%s ! mcvtresults location=\"%s\" "
      "json-location=\"%s\"", init, path, json);
  h = gst_harness_new_parse (desc);
  gst_harness_set_src_caps (h, gst_caps_ref (caps));

  for (guint i = 0; i < frames->len; i++) {
    GstBuffer *out;
    GstMcvtMeta *m;
    gchar *box;

    fail_unless_equals_int (gst_harness_push (h, gst_buffer_ref (frames->pdata[i])), GST_FLOW_OK);
    out = gst_harness_pull (h);
    m = gst_buffer_get_mcvt_meta (out);
    box = tp_box_text (m->box.x, m->box.y, m->box.width, m->box.height);
    g_string_append_printf (expected, "%s\n", box);
    g_free (box);
    gst_buffer_unref (out);

    /* Before EOS: the lines of the frames through so far, no more, no less. */
    lines = read_lines (path, &n);
    fail_unless (lines != NULL);
    fail_unless_equals_int (n, i + 1);
    g_strfreev (lines);
    lines = read_lines (json, &n);
    fail_unless_equals_int (n, i + 1);
    fail_unless (g_str_has_prefix (lines[i], "{\"frame\":"), "%s", lines[i]);
    g_strfreev (lines);
  }
  fail_unless (gst_harness_push_event (h, gst_event_new_eos ()));

  {
    gchar *text;
    fail_unless (g_file_get_contents (path, &text, NULL, NULL));
    fail_unless_equals_string (text, expected->str);
    g_free (text);
  }
  lines = read_lines (json, &n);
  fail_unless_equals_int (n, 10);
  fail_unless (strstr (lines[0], "\"state\":\"tracking\"") && strstr (lines[0], "\"initialised\":true"),
      "%s", lines[0]);
  fail_unless (strstr (lines[1], "\"islr\":{\"hog\":") != NULL, "%s", lines[1]);
  g_strfreev (lines);

  gst_harness_teardown (h);
  remove_temp (path);
  remove_temp (json);
  g_string_free (expected, TRUE);
  g_free (desc);
  g_free (init);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
}
GST_END_TEST;

/* No meta: NaN; a plain ROI meta (another tracker's): its box. Buffers
 * pass unchanged. */
GST_START_TEST (test_nan_and_roi_lines)
{
  gchar *path = temp_path ("boxes.txt"), *json = temp_path ("boxes.jsonl");
  gchar *desc = g_strdup_printf ("mcvtresults location=\"%s\" json-location=\"%s\"", path, json);
  GstHarness *h = gst_harness_new_parse (desc);
  GstBuffer *a = gst_buffer_new_allocate (NULL, 160 * 120 * 3 / 2, NULL);
  GstBuffer *b = gst_buffer_new_allocate (NULL, 160 * 120 * 3 / 2, NULL);
  GstBuffer *out;
  gchar *text, **lines;
  guint n;

  gst_harness_set_src_caps_str (h, "video/x-raw,format=I420,width=160,height=120,framerate=10/1");
  gst_buffer_add_video_region_of_interest_meta (b, "cvtracker", 10, 20, 30, 40);
  fail_unless_equals_int (gst_harness_push (h, gst_buffer_ref (a)), GST_FLOW_OK);
  out = gst_harness_pull (h);
  fail_unless (out == a, "the buffer did not pass through");
  gst_buffer_unref (out);
  fail_unless_equals_int (gst_harness_push (h, gst_buffer_ref (b)), GST_FLOW_OK);
  gst_buffer_unref (gst_harness_pull (h));
  fail_unless (gst_harness_push_event (h, gst_event_new_eos ()));

  fail_unless (g_file_get_contents (path, &text, NULL, NULL));
  fail_unless_equals_string (text, "NaN,NaN,NaN,NaN\n10,20,30,40\n");
  g_free (text);
  lines = read_lines (json, &n);
  fail_unless_equals_int (n, 2);
  fail_unless (strstr (lines[0], "\"state\":null,\"box\":null") != NULL, "%s", lines[0]);
  fail_unless (strstr (lines[1], "\"roi-type\":\"cvtracker\"") != NULL, "%s", lines[1]);
  fail_unless (strstr (lines[1], "\"box\":[10,20,30,40]") != NULL, "%s", lines[1]);
  g_strfreev (lines);

  gst_harness_teardown (h);
  gst_buffer_unref (a);
  gst_buffer_unref (b);
  remove_temp (path);
  remove_temp (json);
  g_free (desc);
}
GST_END_TEST;

/* The frame rate changes mid-stream (10 fps, then 30 from 1 s on): the
 * frames after the change are counted at the new rate from where the old
 * one left off, one line each, none taken as dropped. */
GST_START_TEST (test_rate_change_counts_on)
{
  gchar *path = temp_path ("rate.txt"), *json = temp_path ("rate.jsonl");
  gchar *desc = g_strdup_printf ("mcvtresults location=\"%s\" json-location=\"%s\"", path, json);
  GstHarness *h = gst_harness_new_parse (desc);
  gchar **lines;
  guint n;

  gst_harness_set_src_caps_str (h, "video/x-raw,format=I420,width=160,height=120,framerate=10/1");
  for (int i = 0; i < 10 + 30; i++) {
    GstBuffer *b = gst_buffer_new_allocate (NULL, 160 * 120 * 3 / 2, NULL);
    if (i == 10)
      gst_harness_set_src_caps_str (h,
          "video/x-raw,format=I420,width=160,height=120,framerate=30/1");
    GST_BUFFER_PTS (b) = i < 10 ? i * GST_SECOND / 10 : GST_SECOND + (i - 10) * GST_SECOND / 30;
    fail_unless_equals_int (gst_harness_push (h, b), GST_FLOW_OK);
    gst_buffer_unref (gst_harness_pull (h));
  }
  fail_unless (gst_harness_push_event (h, gst_event_new_eos ()));
  lines = read_lines (json, &n);
  fail_unless_equals_int (n, 40);
  for (guint i = 0; i < n; i++) {
    gchar *frame = g_strdup_printf ("\"frame\":%u,", i);
    fail_unless (strstr (lines[i], frame) != NULL, "line %u: %s", i, lines[i]);
    fail_unless (strstr (lines[i], "\"missing\"") == NULL, "line %u: %s", i, lines[i]);
    g_free (frame);
  }
  g_strfreev (lines);

  gst_harness_teardown (h);
  remove_temp (path);
  remove_temp (json);
  g_free (desc);
}
GST_END_TEST;

/* A whole pipeline: at the EOS message, every frame's line is on disk. */
GST_START_TEST (test_complete_at_eos)
{
  gchar *seq = tp_shared_path (TP_SEQUENCE);
  gchar *path = temp_path ("boxes.txt");
  gdouble gt[4];
  gchar *init, *desc, **lines;
  GstElement *pipeline;
  GstBus *bus;
  GstMessage *msg;
  guint n;

  tp_groundtruth (TP_SEQUENCE, 1, gt);
  init = tp_box_text (gt[0], gt[1], gt[2], gt[3]);
  desc = g_strdup_printf ("multifilesrc location=\"%s/img/%%06d.jpg\" index=1 stop-index=20 "
      "caps=image/jpeg,framerate=10/1 ! jpegdec ! mcvttrack init-box=%s ! "
      "mcvtresults location=\"%s\" ! fakesink", seq, init, path);
  pipeline = gst_parse_launch (desc, NULL);
  fail_unless (pipeline != NULL);
  bus = gst_element_get_bus (pipeline);
  fail_unless (gst_element_set_state (pipeline, GST_STATE_PLAYING) != GST_STATE_CHANGE_FAILURE);
  msg = gst_bus_timed_pop_filtered (bus, GST_CLOCK_TIME_NONE, GST_MESSAGE_EOS | GST_MESSAGE_ERROR);
  fail_unless_equals_int (GST_MESSAGE_TYPE (msg), GST_MESSAGE_EOS);
  gst_message_unref (msg);

  lines = read_lines (path, &n);   /* still PLAYING: not closed by stop() */
  fail_unless_equals_int (n, 20);
  fail_unless_equals_string (lines[0], init);
  g_strfreev (lines);

  gst_element_set_state (pipeline, GST_STATE_NULL);
  gst_object_unref (bus);
  gst_object_unref (pipeline);
  remove_temp (path);
  g_free (desc);
  g_free (init);
  g_free (seq);
}
GST_END_TEST;

/* Issue 15: one corrupt JPEG made jpegdec drop it, and the results file had
 * a line fewer than the frames, line n no longer frame n. Twelve frames of
 * boat5 copied into a folder (never written through to the shared data),
 * the 5th replaced by bytes that are no JPEG: its line is NaN and its JSON
 * object says "missing", and every later line is its own frame's, by PTS. */
GST_START_TEST (test_dropped_frame_keeps_alignment)
{
  gchar *seq = tp_shared_path (TP_SEQUENCE);
  gchar *dir = g_dir_make_tmp ("mcvt-results-drop-XXXXXX", NULL);
  gchar *path = g_build_filename (dir, "boxes.txt", NULL);
  gchar *json = g_build_filename (dir, "boxes.jsonl", NULL);
  gdouble gt[4];
  gchar *init, *desc, **lines, **objects;
  GstElement *pipeline;
  GstBus *bus;
  GstMessage *msg;
  guint n, n_json;

  for (guint i = 1; i <= 12; i++) {
    gchar *from = g_strdup_printf ("%s/img/%06u.jpg", seq, i);
    gchar *to = g_strdup_printf ("%s/%06u.jpg", dir, i);
    gchar *data;
    gsize size;
    fail_unless (g_file_get_contents (from, &data, &size, NULL));
    if (i == 5)                 /* a JPEG start marker, then garbage */
      for (gsize k = 4; k < size; k++)
        data[k] = (gchar) (k * 2654435761u >> 24);
    fail_unless (g_file_set_contents (to, data, size, NULL));
    g_free (data);
    g_free (from);
    g_free (to);
  }
  tp_groundtruth (TP_SEQUENCE, 1, gt);
  init = tp_box_text (gt[0], gt[1], gt[2], gt[3]);
  desc = g_strdup_printf ("multifilesrc location=\"%s/%%06d.jpg\" index=1 stop-index=12 "
      "caps=image/jpeg,framerate=10/1 ! jpegdec ! mcvttrack init-box=%s ! "
      "mcvtresults location=\"%s\" json-location=\"%s\" ! fakesink", dir, init, path, json);
  pipeline = gst_parse_launch (desc, NULL);
  bus = gst_element_get_bus (pipeline);
  fail_unless (gst_element_set_state (pipeline, GST_STATE_PLAYING) != GST_STATE_CHANGE_FAILURE);
  msg = gst_bus_timed_pop_filtered (bus, GST_CLOCK_TIME_NONE, GST_MESSAGE_EOS | GST_MESSAGE_ERROR);
  fail_unless_equals_int (GST_MESSAGE_TYPE (msg), GST_MESSAGE_EOS);
  gst_message_unref (msg);
  gst_element_set_state (pipeline, GST_STATE_NULL);

  lines = read_lines (path, &n);
  objects = read_lines (json, &n_json);
  fail_unless (n >= 6 && n_json == n, "%u lines, %u JSON objects", n, n_json);
  fail_unless_equals_string (lines[0], init);
  fail_unless_equals_string (lines[4], "NaN,NaN,NaN,NaN");
  fail_unless (strstr (objects[4], "\"frame\":4,") && strstr (objects[4], "\"state\":\"missing\""),
      "%s", objects[4]);
  for (guint i = 0; i < n; i++) {
    gchar *frame = g_strdup_printf ("{\"frame\":%u,", i);
    fail_unless (g_str_has_prefix (objects[i], frame), "line %u: %s", i, objects[i]);
    /* the frames that arrived carry the boat's track */
    fail_unless (i == 4 || strstr (lines[i], "NaN") == NULL, "line %u: %s", i, lines[i]);
    g_free (frame);
  }
  g_strfreev (lines);
  g_strfreev (objects);

  gst_object_unref (bus);
  gst_object_unref (pipeline);
  for (guint i = 1; i <= 12; i++) {
    gchar *f = g_strdup_printf ("%s/%06u.jpg", dir, i);
    g_unlink (f);
    g_free (f);
  }
  g_unlink (path);
  g_unlink (json);
  g_rmdir (dir);
  g_free (path);
  g_free (json);
  g_free (dir);
  g_free (desc);
  g_free (init);
  g_free (seq);
}
GST_END_TEST;

GST_START_TEST (test_open_failure_names_path)
{
  const gchar *path = "/nonexistent-folder/results.txt";
  gchar *desc = g_strdup_printf ("videotestsrc num-buffers=3 ! mcvtresults location=%s ! fakesink", path);

  tp_expect_error (desc, TRUE, path);
  g_free (desc);
}
GST_END_TEST;

/* The two files in one would interleave; refused before the first frame,
 * by name and through a link. */
GST_START_TEST (test_one_file_for_both_refused)
{
  gchar *path = temp_path ("results.txt");
  gchar *link = g_strconcat (path, ".link", NULL);
  gchar *desc = g_strdup_printf ("videotestsrc num-buffers=3 ! mcvtresults location=%s "
      "json-location=%s ! fakesink", path, path);

  tp_expect_error (desc, TRUE, "would interleave");
  g_free (desc);
  fail_unless (g_file_set_contents (path, "", 0, NULL));
  fail_unless (symlink (path, link) == 0);
  desc = g_strdup_printf ("videotestsrc num-buffers=3 ! mcvtresults location=%s "
      "json-location=%s ! fakesink", path, link);
  tp_expect_error (desc, TRUE, link);
  g_free (desc);
  g_unlink (link);
  g_free (link);
  remove_temp (path);
}
GST_END_TEST;

/* A FIFO nobody reads: a clear error at start instead of a start() that
 * waits for a reader for ever (the test's timeout would catch the hang). */
GST_START_TEST (test_fifo_without_reader_refused)
{
  gchar *path = temp_path ("results.fifo");
  gchar *desc = g_strdup_printf ("videotestsrc num-buffers=3 ! mcvtresults location=%s "
      "! fakesink", path);

  fail_unless (mkfifo (path, 0600) == 0);
  tp_expect_error (desc, TRUE, "no process has it open for reading");
  g_free (desc);
  remove_temp (path);
}
GST_END_TEST;

/* Pushes @frames through the launch line @desc, then EOS. */
static void
push_all (const gchar *desc, GPtrArray *frames, GstCaps *caps)
{
  GstHarness *h = gst_harness_new_parse (desc);

  gst_harness_set_src_caps (h, gst_caps_ref (caps));
  for (guint i = 0; i < frames->len; i++) {
    fail_unless_equals_int (gst_harness_push (h, gst_buffer_ref (frames->pdata[i])), GST_FLOW_OK);
    gst_buffer_unref (gst_harness_pull (h));
  }
  fail_unless (gst_harness_push_event (h, gst_event_new_eos ()));
  gst_harness_teardown (h);
}

static gchar *
file_text (const gchar *path)
{
  gchar *text = NULL;

  fail_unless (g_file_get_contents (path, &text, NULL, NULL), "cannot read %s", path);
  return text;
}

/* Two trackers in series, each adding its GstMcvtMeta: track-id writes the
 * boxes of that track, the same as the track alone gives; the default the
 * first meta's; a track-id no meta has, NaN lines and null states. */
GST_START_TEST (test_track_id_picks_the_track)
{
  GstCaps *caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, 8, NULL, 0, 0, &caps);
  gchar *second = temp_path ("second.txt"), *second_json = temp_path ("second.jsonl");
  gchar *first = temp_path ("first.txt"), *absent = temp_path ("absent.txt");
  gchar *alone = temp_path ("alone.txt"), *alone_json = temp_path ("alone.jsonl");
  gdouble gt[4];
  gchar *init, *desc, *text;

  tp_groundtruth (TP_SEQUENCE, 1, gt);
  init = tp_box_text (gt[0], gt[1], gt[2], gt[3]);
  /* the second track is the sequence's target; the first a patch of ground */
  /* the writers in series: each passes the buffers on unchanged */
  desc = g_strdup_printf ("mcvttrack init-box=40,40,60,60 track-id=1 ! mcvttrack "
      "init-box=%s track-id=2 ! mcvtresults track-id=2 location=\"%s\" "
      "json-location=\"%s\" ! mcvtresults location=\"%s\" ! mcvtresults track-id=7 "
      "location=\"%s\"", init, second, second_json, first, absent);
  push_all (desc, frames, caps);
  g_free (desc);
  desc = g_strdup_printf ("mcvttrack init-box=%s track-id=2 ! mcvtresults location=\"%s\" "
      "json-location=\"%s\"", init, alone, alone_json);
  push_all (desc, frames, caps);

  gchar *a = file_text (second), *b = file_text (alone);
  fail_unless_equals_string (a, b);
  g_free (a);
  g_free (b);
  a = file_text (second_json);
  b = file_text (alone_json);
  fail_unless_equals_string (a, b);   /* the state is that track's too */
  g_free (a);
  g_free (b);
  text = file_text (first);
  fail_unless (g_str_has_prefix (text, "40,40,60,60\n"), "%s", text);
  g_free (text);
  text = file_text (absent);
  GString *nan_lines = g_string_new (NULL);
  for (guint i = 0; i < frames->len; i++)
    g_string_append (nan_lines, "NaN,NaN,NaN,NaN\n");
  fail_unless_equals_string (text, nan_lines->str);
  g_string_free (nan_lines, TRUE);
  g_free (text);

  remove_temp (second);
  remove_temp (second_json);
  remove_temp (first);
  remove_temp (absent);
  remove_temp (alone);
  remove_temp (alone_json);
  g_free (desc);
  g_free (init);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
}
GST_END_TEST;

static Suite *
mcvtresults_suite (void)
{
  Suite *s = suite_create ("mcvtresults");
  TCase *tc = tcase_create ("general");

  tcase_set_timeout (tc, 120);
  suite_add_tcase (s, tc);
  tcase_add_test (tc, test_lines_on_disk_as_frames_pass);
  tcase_add_test (tc, test_nan_and_roi_lines);
  tcase_add_test (tc, test_complete_at_eos);
  tcase_add_test (tc, test_open_failure_names_path);
  tcase_add_test (tc, test_dropped_frame_keeps_alignment);
  tcase_add_test (tc, test_rate_change_counts_on);
  tcase_add_test (tc, test_one_file_for_both_refused);
  tcase_add_test (tc, test_fifo_without_reader_refused);
  tcase_add_test (tc, test_track_id_picks_the_track);
  return s;
}

GST_CHECK_MAIN (mcvtresults);
