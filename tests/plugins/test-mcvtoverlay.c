/* mcvtoverlay in each of its six formats: it changes the pixels of a box's
 * edges and nothing else, in the right colour, and nothing at all on a
 * buffer without metas. */
#include "test-plugins-common.h"

#include <string.h>

#include "gstmcvtmeta.h"

#define W 160
#define H 120
#define LINE 2

static const gchar *formats[] = { "I420", "NV12", "RGB", "BGR", "RGBx", "BGRx" };
static const GstMcvtBox box = { 40, 30, 60, 40 };

/* A mid-grey frame (0x80 everywhere is grey in RGB and in YUV). */
static GstBuffer *
grey_frame (GstVideoInfo *info, const gchar *format)
{
  GstBuffer *buf;

  gst_video_info_set_format (info, gst_video_format_from_string (format), W, H);
  buf = gst_buffer_new_and_alloc (GST_VIDEO_INFO_SIZE (info));
  gst_buffer_memset (buf, 0, 0x80, GST_VIDEO_INFO_SIZE (info));
  return buf;
}

static gboolean
in_band (gint x, gint y)
{
  gboolean inside = x >= 40 && x < 100 && y >= 30 && y < 70;
  return inside && (x < 40 + LINE || x >= 100 - LINE || y < 30 + LINE || y >= 70 - LINE);
}

/* Whether the 2x2 (or 1x1) block of sample (sx, sy) touches the band. */
static gboolean
block_in_band (gint sx, gint sy, gint wsub, gint hsub)
{
  for (gint y = sy << hsub; y < (sy + 1) << hsub; y++)
    for (gint x = sx << wsub; x < (sx + 1) << wsub; x++)
      if (in_band (x, y))
        return TRUE;
  return FALSE;
}

typedef struct {
  guint changed;          /* samples changed, over all components */
  guint changed_outside;  /* of those, outside the band */
  guint band_luma;        /* luma (or RGB pixels) changed inside the band */
  guint edges[4];         /* luma changed on the top, bottom, left, right edge */
  guint above;            /* luma changed above the box */
} Diff;

static Diff
compare (GstBuffer *in, GstBuffer *out, const GstVideoInfo *info)
{
  GstVideoFrame a, b;
  Diff d = { 0 };

  fail_unless (gst_video_frame_map (&a, info, in, GST_MAP_READ));
  fail_unless (gst_video_frame_map (&b, info, out, GST_MAP_READ));
  for (guint c = 0; c < GST_VIDEO_FRAME_N_COMPONENTS (&a); c++) {
    gint wsub = GST_VIDEO_FORMAT_INFO_W_SUB (info->finfo, c);
    gint hsub = GST_VIDEO_FORMAT_INFO_H_SUB (info->finfo, c);
    for (gint sy = 0; sy < GST_VIDEO_FRAME_COMP_HEIGHT (&a, c); sy++)
      for (gint sx = 0; sx < GST_VIDEO_FRAME_COMP_WIDTH (&a, c); sx++) {
        gsize off = (gsize) sy * GST_VIDEO_FRAME_COMP_STRIDE (&a, c)
            + (gsize) sx * GST_VIDEO_FRAME_COMP_PSTRIDE (&a, c);
        guint8 va = ((guint8 *) GST_VIDEO_FRAME_COMP_DATA (&a, c))[off];
        guint8 vb = ((guint8 *) GST_VIDEO_FRAME_COMP_DATA (&b, c))[off];
        gboolean band = block_in_band (sx, sy, wsub, hsub);

        if (va == vb)
          continue;
        d.changed++;
        d.changed_outside += !band;
        if (c != 0 || !band) {
          d.above += c == 0 && sy < 30;
          continue;
        }
        d.band_luma++;
        d.edges[0] += sy < 30 + LINE;
        d.edges[1] += sy >= 70 - LINE;
        d.edges[2] += sx < 40 + LINE;
        d.edges[3] += sx >= 100 - LINE;
      }
  }
  gst_video_frame_unmap (&a);
  gst_video_frame_unmap (&b);
  return d;
}

static GstBuffer *
overlay (const gchar *properties, const GstVideoInfo *info, GstBuffer *in)
{
  gchar *desc = g_strdup_printf ("mcvtoverlay %s", properties);
  GstHarness *h = gst_harness_new_parse (desc);
  GstBuffer *out;

  gst_harness_set_src_caps (h, gst_video_info_to_caps (info));
  fail_unless_equals_int (gst_harness_push (h, gst_buffer_ref (in)), GST_FLOW_OK);
  out = gst_harness_pull (h);
  gst_harness_teardown (h);
  g_free (desc);
  return out;
}

static GstMcvtMeta *
add_track (GstBuffer *buf)
{
  GstMcvtMeta *m = gst_buffer_add_mcvt_meta (buf);

  m->track_id = 1;
  m->state = GST_MCVT_STATE_TRACKING;
  m->gate_passed = TRUE;
  m->confidence = 0.9;
  m->box = m->predicted = box;
  gst_mcvt_meta_add_roi (buf, m, W, H);
  return m;
}

/* The gate passed: a dashed outline on all four edges, nothing else. The
 * ROI mirror of the meta is not drawn a second time. */
GST_START_TEST (test_track_box_edges_only)
{
  for (guint f = 0; f < G_N_ELEMENTS (formats); f++) {
    GstVideoInfo info;
    GstBuffer *in = grey_frame (&info, formats[f]), *out;
    Diff d;

    add_track (in);
    out = overlay ("line-width=2", &info, in);
    d = compare (in, out, &info);
    fail_unless (d.changed > 0, "%s: nothing drawn", formats[f]);
    fail_unless_equals_int (d.changed_outside, 0);
    for (int e = 0; e < 4; e++)
      fail_unless (d.edges[e] > 0, "%s: edge %d not drawn", formats[f], e);
    /* Dashed: gaps along the edges (the solid band has 384 pixels). */
    fail_unless (d.band_luma < 384, "%s: the outline is not dashed", formats[f]);
    gst_buffer_unref (out);
    gst_buffer_unref (in);
  }
}
GST_END_TEST;

/* A plain region-of-interest meta: solid, in roi-color, channels in the
 * order of the format. */
GST_START_TEST (test_plain_roi_solid_colour)
{
  for (guint f = 0; f < G_N_ELEMENTS (formats); f++) {
    GstVideoInfo info;
    GstBuffer *in = grey_frame (&info, formats[f]), *out;
    GstVideoFrame frame;
    Diff d;

    gst_buffer_add_video_region_of_interest_meta (in, "face", 40, 30, 60, 40);
    out = overlay ("line-width=2 roi-color=0x00ff00", &info, in);
    d = compare (in, out, &info);
    fail_unless_equals_int (d.changed_outside, 0);
    fail_unless_equals_int (d.band_luma, 384);  /* every pixel of the band: solid */

    fail_unless (gst_video_frame_map (&frame, &info, out, GST_MAP_READ));
    if (GST_VIDEO_INFO_IS_RGB (&info)) {
      const guint8 *p = (guint8 *) GST_VIDEO_FRAME_PLANE_DATA (&frame, 0)
          + 30 * GST_VIDEO_FRAME_PLANE_STRIDE (&frame, 0) + 40 * GST_VIDEO_FRAME_COMP_PSTRIDE (&frame, 0);
      fail_unless_equals_int (p[GST_VIDEO_FRAME_COMP_POFFSET (&frame, 0)], 0);      /* R */
      fail_unless_equals_int (p[GST_VIDEO_FRAME_COMP_POFFSET (&frame, 1)], 255);    /* G */
      fail_unless_equals_int (p[GST_VIDEO_FRAME_COMP_POFFSET (&frame, 2)], 0);      /* B */
    } else {
      /* Green in BT.601 limited range: Y = 16 + 219 x 0.587. */
      const guint8 *y = (guint8 *) GST_VIDEO_FRAME_PLANE_DATA (&frame, 0)
          + 30 * GST_VIDEO_FRAME_PLANE_STRIDE (&frame, 0) + 40;
      fail_unless_equals_int (*y, 145);
    }
    gst_video_frame_unmap (&frame);
    gst_buffer_unref (out);
    gst_buffer_unref (in);
  }
}
GST_END_TEST;

GST_START_TEST (test_no_meta_no_change)
{
  for (guint f = 0; f < G_N_ELEMENTS (formats); f++) {
    GstVideoInfo info;
    GstBuffer *in = grey_frame (&info, formats[f]);
    GstBuffer *out = overlay ("line-width=4 show-text=true", &info, in);

    fail_unless_equals_int (compare (in, out, &info).changed, 0);
    gst_buffer_unref (out);
    gst_buffer_unref (in);
  }
}
GST_END_TEST;

/* show-text writes above the box; without it nothing is drawn there. */
GST_START_TEST (test_show_text)
{
  for (guint f = 0; f < G_N_ELEMENTS (formats); f++) {
    GstVideoInfo info;
    GstBuffer *in = grey_frame (&info, formats[f]), *plain, *text;

    add_track (in);
    plain = overlay ("line-width=2", &info, in);
    text = overlay ("line-width=2 show-text=true", &info, in);
    fail_unless_equals_int (compare (in, plain, &info).above, 0);
    fail_unless (compare (in, text, &info).above > 20, "%s: no text", formats[f]);
    gst_buffer_unref (plain);
    gst_buffer_unref (text);
    gst_buffer_unref (in);
  }
}
GST_END_TEST;

/* The verifier's outcomes: solid blue when verified, red when corrected
 * (the candidate dashed when the prediction was kept). */
GST_START_TEST (test_verifier_styles)
{
  GstVideoInfo info;
  GstBuffer *in = grey_frame (&info, "RGB"), *out;
  GstMcvtMeta *m = add_track (in);
  GstVideoFrame frame;
  const guint8 *p;

  m->gate_passed = FALSE;
  m->verified = TRUE;
  m->corrected = TRUE;
  m->state = GST_MCVT_STATE_CORRECTED;
  out = overlay ("line-width=2", &info, in);
  fail_unless_equals_int (compare (in, out, &info).band_luma, 384);  /* solid */
  fail_unless (gst_video_frame_map (&frame, &info, out, GST_MAP_READ));
  p = (guint8 *) GST_VIDEO_FRAME_PLANE_DATA (&frame, 0) + 30 * GST_VIDEO_FRAME_PLANE_STRIDE (&frame, 0) + 40 * 3;
  fail_unless (p[0] > 200 && p[2] < 100, "corrected output not red");
  gst_video_frame_unmap (&frame);
  gst_buffer_unref (out);

  m->corrected = FALSE;
  m->state = GST_MCVT_STATE_VERIFIED;
  out = overlay ("line-width=2", &info, in);
  fail_unless_equals_int (compare (in, out, &info).band_luma, 384);
  fail_unless (gst_video_frame_map (&frame, &info, out, GST_MAP_READ));
  p = (guint8 *) GST_VIDEO_FRAME_PLANE_DATA (&frame, 0) + 30 * GST_VIDEO_FRAME_PLANE_STRIDE (&frame, 0) + 40 * 3;
  fail_unless (p[2] > 200 && p[0] < 100, "verified output not blue");
  gst_video_frame_unmap (&frame);
  gst_buffer_unref (out);
  gst_buffer_unref (in);
}
GST_END_TEST;

static Suite *
mcvtoverlay_suite (void)
{
  Suite *s = suite_create ("mcvtoverlay");
  TCase *tc = tcase_create ("general");

  suite_add_tcase (s, tc);
  tcase_add_test (tc, test_track_box_edges_only);
  tcase_add_test (tc, test_plain_roi_solid_colour);
  tcase_add_test (tc, test_no_meta_no_change);
  tcase_add_test (tc, test_show_text);
  tcase_add_test (tc, test_verifier_styles);
  return s;
}

GST_CHECK_MAIN (mcvtoverlay);
