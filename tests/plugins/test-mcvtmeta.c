/* GstMcvtMeta: its defaults, its getter, its ROI mirror, and what happens
 * to it in videoscale (boxes scaled), videoconvert (copied) and videocrop
 * (dropped); GstMcvtResponseMeta: its owned map, copied and kept alike. */
#include "test-plugins-common.h"

#include <math.h>

#include "gstmcvtmeta.h"

static GstBuffer *
frame_with_meta (GstVideoInfo *info, const gchar *format, gint w, gint h)
{
  GstBuffer *buf;
  GstMcvtMeta *m;

  gst_video_info_set_format (info, gst_video_format_from_string (format), w, h);
  buf = gst_buffer_new_and_alloc (GST_VIDEO_INFO_SIZE (info));
  gst_buffer_memset (buf, 0, 0x80, GST_VIDEO_INFO_SIZE (info));
  m = gst_buffer_add_mcvt_meta (buf);
  m->track_id = 5;
  m->state = GST_MCVT_STATE_TRACKING;
  m->confidence = 0.75;
  m->box = (GstMcvtBox) { 100, 60, 40, 20 };
  m->predicted = (GstMcvtBox) { 102, 62, 40, 20 };
  m->correction = (GstMcvtBox) { 90, 50, 40, 20 };
  m->islr[0] = 3.5;
  gst_mcvt_meta_add_roi (buf, m, w, h);
  return buf;
}

static GstBuffer *
through (const gchar *pipeline, const GstVideoInfo *info, GstBuffer *in)
{
  GstHarness *h = gst_harness_new_parse (pipeline);
  GstBuffer *out;

  gst_harness_set_src_caps (h, gst_video_info_to_caps (info));
  fail_unless_equals_int (gst_harness_push (h, in), GST_FLOW_OK);
  out = gst_harness_pull (h);
  gst_harness_teardown (h);
  return out;
}

GST_START_TEST (test_defaults_and_mirror)
{
  GstBuffer *buf = gst_buffer_new ();
  GstMcvtMeta *m;
  GstVideoRegionOfInterestMeta *roi;

  /* The function bindings call finds what the macro finds. */
  fail_unless (gst_mcvt_buffer_get_meta (buf) == NULL);
  m = gst_buffer_add_mcvt_meta (buf);
  fail_unless (gst_mcvt_buffer_get_meta (buf) == m);
  fail_unless (gst_buffer_get_mcvt_meta (buf) == m);

  fail_unless_equals_int (m->state, GST_MCVT_STATE_NOT_INITIALISED);
  fail_unless (isnan (m->confidence) && isnan (m->islr[0]) && isnan (m->verify_score));
  fail_unless_equals_string (gst_mcvt_state_get_name (GST_MCVT_STATE_LOST), "lost");

  /* Clipped to the frame and rounded; the id is the track id. */
  m->track_id = 9;
  m->box = (GstMcvtBox) { -10.4, 5.6, 50, 30 };
  roi = gst_mcvt_meta_add_roi (buf, m, 32, 24);
  fail_unless (roi != NULL);
  fail_unless_equals_string (g_quark_to_string (roi->roi_type), GST_MCVT_ROI_TYPE);
  fail_unless_equals_int (roi->id, 9);
  fail_unless_equals_int (roi->x, 0);
  fail_unless_equals_int (roi->y, 6);
  fail_unless_equals_int (roi->w, 32);
  fail_unless_equals_int (roi->h, 18);
  fail_unless (gst_mcvt_meta_roi_is_mirror (buf, roi));
  /* The state and confidence ride along for consumers of the ROI meta alone. */
  const GstStructure *p = gst_video_region_of_interest_meta_get_param (roi, GST_MCVT_ROI_PARAMS);
  gdouble confidence = 0;
  gboolean lost = TRUE;
  fail_unless (p != NULL);
  fail_unless_equals_string (gst_structure_get_string (p, "state"), "not-initialised");
  fail_unless (gst_structure_get_double (p, "confidence", &confidence) && isnan (confidence));
  fail_unless (gst_structure_get_boolean (p, "lost", &lost) && !lost);
  m->state = GST_MCVT_STATE_LOST;
  m->confidence = 0.25;
  roi = gst_mcvt_meta_add_roi (buf, m, 32, 24);
  p = gst_video_region_of_interest_meta_get_param (roi, GST_MCVT_ROI_PARAMS);
  fail_unless_equals_string (gst_structure_get_string (p, "state"), "lost");
  fail_unless (gst_structure_get_double (p, "confidence", &confidence) && confidence == 0.25);
  fail_unless (gst_structure_get_boolean (p, "lost", &lost) && lost);

  /* Nothing inside the frame: no region. */
  m->box = (GstMcvtBox) { 100, 100, 10, 10 };
  fail_unless (gst_mcvt_meta_add_roi (buf, m, 32, 24) == NULL);
  gst_buffer_unref (buf);
}
GST_END_TEST;

GST_START_TEST (test_scaled_by_videoscale)
{
  GstVideoInfo info;
  GstBuffer *out = through ("videoscale ! capsfilter caps=video/x-raw,width=160,height=240",
      &info, frame_with_meta (&info, "I420", 320, 240));
  GstMcvtMeta *m = gst_buffer_get_mcvt_meta (out);

  fail_unless (m != NULL, "videoscale dropped the meta");
  fail_unless_equals_int (m->track_id, 5);
  fail_unless_equals_float (m->confidence, 0.75);
  fail_unless_equals_float (m->islr[0], 3.5);
  fail_unless_equals_float (m->box.x, 50);
  fail_unless_equals_float (m->box.width, 20);
  fail_unless_equals_float (m->box.y, 60);
  fail_unless_equals_float (m->box.height, 20);
  fail_unless_equals_float (m->predicted.x, 51);
  fail_unless_equals_float (m->correction.x, 45);
  gst_buffer_unref (out);
}
GST_END_TEST;

GST_START_TEST (test_copied_by_videoconvert)
{
  GstVideoInfo info;
  GstBuffer *out = through ("videoconvert ! capsfilter caps=video/x-raw,format=RGB",
      &info, frame_with_meta (&info, "I420", 320, 240));
  GstMcvtMeta *m = gst_buffer_get_mcvt_meta (out);
  GstVideoRegionOfInterestMeta *roi = gst_buffer_get_video_region_of_interest_meta (out);

  fail_unless (m != NULL && roi != NULL);
  fail_unless_equals_float (m->box.x, 100);
  fail_unless_equals_int (m->state, GST_MCVT_STATE_TRACKING);
  fail_unless_equals_int (roi->id, 5);
  fail_unless (gst_mcvt_meta_roi_is_mirror (out, roi));
  gst_buffer_unref (out);
}
GST_END_TEST;

/* A crop would leave the boxes wrong: the meta does not survive it. */
GST_START_TEST (test_dropped_by_videocrop)
{
  GstVideoInfo info;
  GstBuffer *out = through ("videocrop left=16",
      &info, frame_with_meta (&info, "I420", 320, 240));

  fail_unless (gst_buffer_get_mcvt_meta (out) == NULL);
  gst_buffer_unref (out);
}
GST_END_TEST;

/* ------------------------------------------------------- response meta */

/* A 3 x 2 map, 0, 0.2, 0.4, ... row by row, centre (1, 0). */
static GstMcvtResponseMeta *
add_response (GstBuffer *buf)
{
  GstMcvtResponseMeta *r = gst_buffer_add_mcvt_response_meta (buf, 5, 3, 2);

  fail_unless (r != NULL);
  for (guint i = 0; i < 6; i++)
    r->map[i] = 0.2f * i;
  r->centre_x = 1;
  return r;
}

static void
check_response (GstBuffer *buf, const GstMcvtResponseMeta *other)
{
  GstMcvtResponseMeta *r = gst_buffer_get_mcvt_response_meta (buf);

  fail_unless (r != NULL, "the response meta was dropped");
  fail_unless (r != other && r->map != other->map, "the map is shared, not copied");
  fail_unless_equals_int (r->track_id, 5);
  fail_unless_equals_int (r->width, 3);
  fail_unless_equals_int (r->height, 2);
  fail_unless_equals_int (r->centre_x, 1);
  fail_unless_equals_int (r->centre_y, 0);
  for (guint i = 0; i < 6; i++)
    fail_unless_equals_float (r->map[i], 0.2f * i);
}

/* Zeroed when added, owned: a copied buffer has its own map, which
 * outlives the original. Sizes out of range are refused. */
GST_START_TEST (test_response_meta_copy_and_free)
{
  GstBuffer *buf = gst_buffer_new (), *copy;
  GstMcvtResponseMeta *r, original;

  r = gst_buffer_add_mcvt_response_meta (buf, 5, 3, 2);
  for (guint i = 0; i < 6; i++)
    fail_unless_equals_float (r->map[i], 0);
  gst_buffer_remove_meta (buf, (GstMeta *) r);
  r = add_response (buf);
  original = *r;
  copy = gst_buffer_copy (buf);
  gst_buffer_unref (buf);       /* frees the original map */
  check_response (copy, &original);
  gst_buffer_unref (copy);

  buf = gst_buffer_new ();
  ASSERT_CRITICAL (gst_buffer_add_mcvt_response_meta (buf, 1, 0, 4));
  ASSERT_CRITICAL (gst_buffer_add_mcvt_response_meta (buf, 1, 4, GST_MCVT_RESPONSE_MAX_SIDE + 1));
  fail_unless (gst_buffer_get_mcvt_response_meta (buf) == NULL);
  /* Added without its parameters it would have no map: refused. */
  fail_unless (gst_buffer_add_meta (buf, GST_MCVT_RESPONSE_META_INFO, NULL) == NULL);
  gst_buffer_unref (buf);
}
GST_END_TEST;

/* It goes where GstMcvtMeta goes, unchanged: the map does not depend on
 * the frame's size. */
GST_START_TEST (test_response_meta_through_videoscale_videoconvert)
{
  static const gchar *pipelines[] = {
    "videoscale ! capsfilter caps=video/x-raw,width=160,height=240",
    "videoconvert ! capsfilter caps=video/x-raw,format=RGB",
  };

  for (guint p = 0; p < G_N_ELEMENTS (pipelines); p++) {
    GstVideoInfo info;
    GstBuffer *in = frame_with_meta (&info, "I420", 320, 240), *out;
    GstMcvtResponseMeta original = *add_response (in);

    gst_buffer_ref (in);
    out = through (pipelines[p], &info, in);
    check_response (out, &original);
    fail_unless (gst_buffer_get_mcvt_meta (out) != NULL);
    gst_buffer_unref (out);
    gst_buffer_unref (in);
  }
}
GST_END_TEST;

GST_START_TEST (test_response_meta_dropped_by_videocrop)
{
  GstVideoInfo info;
  GstBuffer *in = frame_with_meta (&info, "I420", 320, 240), *out;

  add_response (in);
  out = through ("videocrop left=16", &info, in);
  fail_unless (gst_buffer_get_mcvt_response_meta (out) == NULL);
  gst_buffer_unref (out);
}
GST_END_TEST;

static Suite *
mcvtmeta_suite (void)
{
  Suite *s = suite_create ("mcvtmeta");
  TCase *tc = tcase_create ("general");

  suite_add_tcase (s, tc);
  tcase_add_test (tc, test_defaults_and_mirror);
  tcase_add_test (tc, test_scaled_by_videoscale);
  tcase_add_test (tc, test_copied_by_videoconvert);
  tcase_add_test (tc, test_dropped_by_videocrop);
  tcase_add_test (tc, test_response_meta_copy_and_free);
  tcase_add_test (tc, test_response_meta_through_videoscale_videoconvert);
  tcase_add_test (tc, test_response_meta_dropped_by_videocrop);
  return s;
}

GST_CHECK_MAIN (mcvtmeta);
