/* The GstAnalytics metas of mcvttrack and of mcvtbin (its mcvtupdate) on
 * real frames of boat5: the ROI meta's box as an object-detection mtd,
 * related to a tracking mtd of the track. Built only with the analytics
 * option. */
#include "test-plugins-common.h"

#include <gst/analytics/analytics.h>

#include "gstmcvtmeta.h"

#define N_FRAMES 34
/* The frame the mcvttrack test starts the track again on. */
#define REINIT_FRAME 30

/* Timestamps of our own, not starting at 0, so that a first-seen or a
 * last-seen taken from the wrong frame shows. */
#define PTS(i) (GST_SECOND + (GstClockTime) (i) * 100 * GST_MSECOND)

static GstBuffer *
push_pull (GstHarness *h, GstBuffer *frame, guint i)
{
  GstBuffer *in = gst_buffer_copy (frame);

  GST_BUFFER_PTS (in) = PTS (i);
  fail_unless_equals_int (gst_harness_push (h, in), GST_FLOW_OK);
  return gst_harness_pull (h);
}

static gchar *
gt_text (guint index)
{
  gdouble gt[4];
  tp_groundtruth (TP_SEQUENCE, index, gt);
  return tp_box_text (gt[0], gt[1], gt[2], gt[3]);
}

/* Checks that frame @i's analytics metas are its track: in its one
 * relation meta, one object-detection mtd of type "mcvt" with the ROI
 * meta's box and the GstMcvtMeta's confidence, related to the one tracking
 * mtd, which has the track id, @first_seen, the frame's PTS as last seen
 * and lost exactly when the state is. Returns how many object-detection
 * mtds the relation meta holds, ours included. */
static guint
check_frame (GstBuffer *out, guint i, GstClockTime first_seen)
{
  const GstMcvtMeta *m = gst_buffer_get_mcvt_meta (out);
  const GstVideoRegionOfInterestMeta *roi = gst_buffer_get_video_region_of_interest_meta (out);
  GstAnalyticsRelationMeta *relations = gst_buffer_get_analytics_relation_meta (out);
  GQuark mcvt = g_quark_from_static_string (GST_MCVT_ROI_TYPE);
  GstAnalyticsMtd mtd, od = { 0 }, track = { 0 }, related;
  guint ods = 0, ours = 0, tracks = 0;
  gpointer state = NULL;
  GstClockTime seen_first, seen_last;
  gint x, y, w, h;
  gfloat confidence;
  gboolean lost;
  guint64 id;

  fail_unless (m != NULL && roi != NULL && relations != NULL, "frame %u: metas missing", i);
  fail_unless_equals_string (g_quark_to_string (roi->roi_type), GST_MCVT_ROI_TYPE);
  state = NULL;
  fail_unless (gst_buffer_iterate_meta_filtered (out, &state,
          GST_ANALYTICS_RELATION_META_API_TYPE) != NULL);
  fail_if (gst_buffer_iterate_meta_filtered (out, &state,
          GST_ANALYTICS_RELATION_META_API_TYPE) != NULL, "frame %u: two relation metas", i);

  state = NULL;
  while (gst_analytics_relation_meta_iterate (relations, &state,
          gst_analytics_od_mtd_get_mtd_type (), &mtd)) {
    ods++;
    if (gst_analytics_od_mtd_get_obj_type (&mtd) == mcvt) {
      od = mtd;
      ours++;
    }
  }
  fail_unless_equals_int (ours, 1);
  state = NULL;
  while (gst_analytics_relation_meta_iterate (relations, &state,
          gst_analytics_tracking_mtd_get_mtd_type (), &mtd)) {
    track = mtd;
    tracks++;
  }
  fail_unless_equals_int (tracks, 1);

  fail_unless (gst_analytics_od_mtd_get_location (&od, &x, &y, &w, &h, &confidence));
  fail_unless (x == (gint) roi->x && y == (gint) roi->y && w == (gint) roi->w
      && h == (gint) roi->h, "frame %u: od mtd %d,%d,%d,%d, ROI meta %u,%u,%u,%u", i, x, y, w,
      h, roi->x, roi->y, roi->w, roi->h);
  fail_unless_equals_float (confidence, (gfloat) m->confidence);

  /* (Not named first and last: fail_unless_equals_uint64's own variables.) */
  fail_unless (gst_analytics_tracking_mtd_get_info (&track, &id, &seen_first, &seen_last,
          &lost));
  fail_unless_equals_uint64 (id, m->track_id);
  fail_unless_equals_int (roi->id, (gint) id);
  fail_unless_equals_uint64 (seen_first, first_seen);
  fail_unless_equals_uint64 (seen_last, PTS (i));
  fail_unless_equals_int (lost, m->state == GST_MCVT_STATE_LOST);

  /* Related, detection to track, the way a reader finds a detection's track. */
  fail_unless_equals_int (gst_analytics_relation_meta_get_relation (relations, od.id,
          track.id), GST_ANALYTICS_REL_TYPE_RELATE_TO);
  state = NULL;
  fail_unless (gst_analytics_relation_meta_get_direct_related (relations, od.id,
          GST_ANALYTICS_REL_TYPE_RELATE_TO, gst_analytics_tracking_mtd_get_mtd_type (), &state,
          &related));
  fail_unless_equals_int (related.id, track.id);
  return ods;
}

/* mcvttrack, with the gate raised so that some frames are lost
 * (lost-after=1, g1 = -1 dB as in test-mcvttrack's lost-after test: frames
 * 24 to 28 of boat5 fail it), then the track started again: first seen is
 * from then on the PTS of frame REINIT_FRAME. */
GST_START_TEST (test_mcvttrack)
{
  GstCaps *caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, N_FRAMES, NULL, 0, 0, &caps);
  gchar *init = gt_text (1), *reinit = gt_text (REINIT_FRAME + 1);
  gchar *desc = g_strdup_printf ("mcvttrack name=t init-box=%s track-id=7 lost-after=1 "
      "gate-g1=-1", init);
  GstHarness *h = gst_harness_new_parse (desc);
  GstElement *t = gst_bin_get_by_name (GST_BIN (h->element), "t");
  guint lost = 0;

  gst_harness_set_src_caps (h, gst_caps_ref (caps));
  for (guint i = 0; i < N_FRAMES; i++) {
    GstBuffer *out;
    GstMcvtMeta *m;

    if (i == REINIT_FRAME)
      g_object_set (t, "init-box", reinit, NULL);
    out = push_pull (h, frames->pdata[i], i);
    m = gst_buffer_get_mcvt_meta (out);
    fail_unless (m != NULL, "frame %u: no GstMcvtMeta", i);
    fail_unless_equals_int (m->initialised, i == 0 || i == REINIT_FRAME);
    fail_unless_equals_int (check_frame (out, i, PTS (i < REINIT_FRAME ? 0 : REINIT_FRAME)), 1);
    lost += m->state == GST_MCVT_STATE_LOST;
    gst_buffer_unref (out);
  }
  fail_unless (lost > 0 && lost < N_FRAMES - 2, "%u frames of %u lost: the test checks "
      "lost and not lost", lost, N_FRAMES);

  gst_object_unref (t);
  gst_harness_teardown (h);
  g_free (desc);
  g_free (reinit);
  g_free (init);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
}
GST_END_TEST;

/* mcvtbin: the metas come from its last stage, mcvtupdate. */
GST_START_TEST (test_mcvtbin)
{
  GstCaps *caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, 10, NULL, 0, 0, &caps);
  gchar *init = gt_text (1);
  gchar *desc = g_strdup_printf ("mcvtbin mode=sync init-box=%s track-id=3", init);
  GstHarness *h = gst_harness_new_parse (desc);

  gst_harness_set_src_caps (h, gst_caps_ref (caps));
  for (guint i = 0; i < frames->len; i++) {
    GstBuffer *out = push_pull (h, frames->pdata[i], i);

    fail_unless_equals_int (gst_buffer_get_mcvt_meta (out)->track_id, 3);
    fail_unless_equals_int (check_frame (out, i, PTS (0)), 1);
    gst_buffer_unref (out);
  }
  gst_harness_teardown (h);
  g_free (desc);
  g_free (init);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
}
GST_END_TEST;

/* A detector's relation meta upstream: ours go into it, beside its own
 * detection, which stays as it was. */
GST_START_TEST (test_beside_a_detector)
{
  GstCaps *caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, 3, NULL, 0, 0, &caps);
  gchar *init = gt_text (1);
  gchar *desc = g_strdup_printf ("mcvttrack init-box=%s track-id=2", init);
  GstHarness *h = gst_harness_new_parse (desc);
  GQuark detection = g_quark_from_static_string ("detection");

  gst_harness_set_src_caps (h, gst_caps_ref (caps));
  for (guint i = 0; i < frames->len; i++) {
    GstBuffer *in = gst_buffer_copy (frames->pdata[i]), *out;
    GstAnalyticsRelationMeta *relations = gst_buffer_add_analytics_relation_meta (in);
    GstAnalyticsODMtd od;
    gpointer state = NULL;
    gint x, y, w, h_;
    gfloat confidence;

    fail_unless (gst_analytics_relation_meta_add_od_mtd (relations, detection, 10, 20, 30, 40,
            0.25f, &od));
    GST_BUFFER_PTS (in) = PTS (i);
    fail_unless_equals_int (gst_harness_push (h, in), GST_FLOW_OK);
    out = gst_harness_pull (h);
    fail_unless_equals_int (check_frame (out, i, PTS (0)), 2);

    relations = gst_buffer_get_analytics_relation_meta (out);
    while (gst_analytics_relation_meta_iterate (relations, &state,
            gst_analytics_od_mtd_get_mtd_type (), &od))
      if (gst_analytics_od_mtd_get_obj_type (&od) == detection)
        break;
    fail_unless (gst_analytics_od_mtd_get_obj_type (&od) == detection);
    fail_unless (gst_analytics_od_mtd_get_location (&od, &x, &y, &w, &h_, &confidence));
    fail_unless (x == 10 && y == 20 && w == 30 && h_ == 40 && confidence == 0.25f);
    gst_buffer_unref (out);
  }
  gst_harness_teardown (h);
  g_free (desc);
  g_free (init);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
}
GST_END_TEST;

static Suite *
mcvtanalytics_suite (void)
{
  Suite *s = suite_create ("mcvtanalytics");
  TCase *tc = tcase_create ("general");

  tcase_set_timeout (tc, 120);
  suite_add_tcase (s, tc);
  tcase_add_test (tc, test_mcvttrack);
  tcase_add_test (tc, test_mcvtbin);
  tcase_add_test (tc, test_beside_a_detector);
  return s;
}

GST_CHECK_MAIN (mcvtanalytics);
