/* mcvtoverlay in each of its nine formats: it changes the pixels of a box's
 * edges and nothing else, in the right colour, and nothing at all on a
 * buffer without metas; with show-response, the response inset in its
 * corner, the map scaled with nearest neighbours, and nothing outside it. */
#include "test-plugins-common.h"

#include <math.h>
#include <string.h>

#include "gstmcvtmeta.h"

#define W 160
#define H 120
#define LINE 2

static const gchar *formats[] = { "I420", "NV12", "YUY2", "UYVY", "RGB", "BGR", "RGBx", "BGRx",
  "GRAY8" };
static const GstMcvtBox box = { 40, 30, 60, 40 };

/* A mid-grey frame (0x80 everywhere is grey in RGB, in YUV and in GRAY8). */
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
      /* Green in BT.601, limited range (YUV) or full (GRAY8): Y = 16 + 219
       * x 0.587 or 255 x 0.587; in YUV Cb = 128 - 224 x 0.331264 and Cr =
       * 128 - 224 x 0.418688, at the pixel's own chroma sample (the pair
       * of YUY2 and UYVY, the 2x2 block of I420 and NV12). */
      const guint8 *y = (guint8 *) GST_VIDEO_FRAME_COMP_DATA (&frame, 0)
          + 30 * GST_VIDEO_FRAME_COMP_STRIDE (&frame, 0) + 40 * GST_VIDEO_FRAME_COMP_PSTRIDE (&frame, 0);
      gboolean full = info.colorimetry.range == GST_VIDEO_COLOR_RANGE_0_255;

      fail_unless_equals_int (GST_VIDEO_INFO_IS_GRAY (&info), full);
      fail_unless_equals_int (*y, full ? 150 : 145);
      for (guint c = 1; c < GST_VIDEO_FRAME_N_COMPONENTS (&frame); c++) {
        const guint8 *chroma = (guint8 *) GST_VIDEO_FRAME_COMP_DATA (&frame, c)
            + (30 >> GST_VIDEO_FORMAT_INFO_H_SUB (info.finfo, c)) * GST_VIDEO_FRAME_COMP_STRIDE (&frame, c)
            + (40 >> GST_VIDEO_FORMAT_INFO_W_SUB (info.finfo, c)) * GST_VIDEO_FRAME_COMP_PSTRIDE (&frame, c);
        fail_unless_equals_int (*chroma, c == 1 ? 54 : 34);
      }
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
    GstBuffer *out = overlay ("line-width=4 show-text=true show-response=true", &info, in);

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

/* The rows above a 720p track's box that @properties' text covers, and the
 * brightest luma written there. */
static gint
text_rows_720p (const gchar *properties, gint *brightest)
{
  const GstMcvtBox at = { 600, 400, 100, 80 };
  GstVideoInfo info;
  GstVideoFrame frame;
  GstBuffer *in, *out;
  GstMcvtMeta *m;
  gint top = -1;

  gst_video_info_set_format (&info, GST_VIDEO_FORMAT_I420, 1280, 720);
  in = gst_buffer_new_and_alloc (GST_VIDEO_INFO_SIZE (&info));
  gst_buffer_memset (in, 0, 0x80, GST_VIDEO_INFO_SIZE (&info));
  m = gst_buffer_add_mcvt_meta (in);
  m->state = GST_MCVT_STATE_TRACKING;
  m->gate_passed = TRUE;
  m->confidence = 0.9;
  m->box = m->predicted = at;
  out = overlay (properties, &info, in);
  fail_unless (gst_video_frame_map (&frame, &info, out, GST_MAP_READ));
  *brightest = 0;
  for (gint y = 0; y < (gint) at.y; y++) {
    const guint8 *row = (const guint8 *) GST_VIDEO_FRAME_COMP_DATA (&frame, 0)
        + y * GST_VIDEO_FRAME_COMP_STRIDE (&frame, 0);
    for (gint x = 0; x < 1280; x++)
      if (row[x] != 0x80) {
        top = top < 0 ? y : top;
        *brightest = MAX (*brightest, row[x]);
      }
  }
  gst_video_frame_unmap (&frame);
  gst_buffer_unref (out);
  gst_buffer_unref (in);
  return top < 0 ? 0 : (gint) at.y - top;
}

/* Issue 12: 7-pixel text was unreadable at 720p after H.264. By default the
 * text is sized from the frame (3 frame pixels per font pixel at 720p: one
 * line, two with the ISLRs, 9 x 3 rows each) on a black plate, in
 * text-color; text-size sets the scale. */
GST_START_TEST (test_text_size_from_frame)
{
  gint bright, rows_auto, rows_1, rows_4;

  rows_auto = text_rows_720p ("show-text=true", &bright);
  fail_unless_equals_int (rows_auto, 9 * 3);
  fail_unless (bright >= 235, "the text is not white: luma %d", bright);
  rows_1 = text_rows_720p ("show-text=true text-size=1", &bright);
  fail_unless_equals_int (rows_1, 9);
  rows_4 = text_rows_720p ("show-text=true text-size=4 text-color=0x808080", &bright);
  fail_unless_equals_int (rows_4, 9 * 4);
  fail_unless (bright < 200, "text-color grey drawn at luma %d", bright);
}
GST_END_TEST;

/* Issue 12: where downstream takes GstVideoOverlayCompositionMeta (here
 * the harness's sink says so in the allocation query), the frame is not
 * written: the drawing comes as one frame-sized rectangle, transparent but
 * for the box's edges and the text, and blending it gives the box. */
GST_START_TEST (test_composition_meta)
{
  for (guint f = 0; f < G_N_ELEMENTS (formats); f++) {
    GstVideoInfo info;
    GstBuffer *in = grey_frame (&info, formats[f]), *out, *blended;
    GstHarness *h = gst_harness_new_parse ("mcvtoverlay show-text=true");
    GstVideoOverlayCompositionMeta *cm;
    GstVideoOverlayRectangle *rect;
    GstVideoFrame frame;
    GstBuffer *pixels;
    GstMapInfo map;
    guint opaque = 0;

    add_track (in);
    gst_harness_add_propose_allocation_meta (h, GST_VIDEO_OVERLAY_COMPOSITION_META_API_TYPE, NULL);
    gst_harness_set_src_caps (h, gst_video_info_to_caps (&info));
    fail_unless_equals_int (gst_harness_push (h, gst_buffer_ref (in)), GST_FLOW_OK);
    out = gst_harness_pull (h);
    fail_unless_equals_int (compare (in, out, &info).changed, 0);
    cm = gst_buffer_get_video_overlay_composition_meta (out);
    fail_unless (cm != NULL, "%s: no composition meta", formats[f]);
    fail_unless_equals_int (gst_video_overlay_composition_n_rectangles (cm->overlay), 1);
    rect = gst_video_overlay_composition_get_rectangle (cm->overlay, 0);
    pixels = gst_video_overlay_rectangle_get_pixels_unscaled_raw (rect,
        GST_VIDEO_OVERLAY_FORMAT_FLAG_NONE);
    fail_unless (gst_buffer_map (pixels, &map, GST_MAP_READ));
    for (gsize i = 3; i < map.size; i += 4)
      opaque += map.data[i] != 0;
    gst_buffer_unmap (pixels, &map);
    /* the outline and the text, not the whole frame */
    fail_unless (opaque > 100 && opaque < W * H / 4, "%s: %u opaque pixels", formats[f], opaque);

    blended = gst_buffer_copy_deep (out);
    fail_unless (gst_video_frame_map (&frame, &info, blended, GST_MAP_READWRITE));
    fail_unless (gst_video_overlay_composition_blend (cm->overlay, &frame));
    gst_video_frame_unmap (&frame);
    fail_unless (compare (in, blended, &info).changed > 0, "%s: blending drew nothing", formats[f]);
    gst_buffer_unref (blended);
    gst_buffer_unref (out);
    gst_buffer_unref (in);
    gst_harness_teardown (h);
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
  /* Confirmed by the verifier: solid blue, also on the frame that ends a loss. */
  for (gint k = 0; k < 2; k++) {
    m->state = k == 0 ? GST_MCVT_STATE_VERIFIED : GST_MCVT_STATE_REACQUIRED;
    out = overlay ("line-width=2", &info, in);
    fail_unless_equals_int (compare (in, out, &info).band_luma, 384);
    fail_unless (gst_video_frame_map (&frame, &info, out, GST_MAP_READ));
    p = (guint8 *) GST_VIDEO_FRAME_PLANE_DATA (&frame, 0) + 30 * GST_VIDEO_FRAME_PLANE_STRIDE (&frame, 0) + 40 * 3;
    fail_unless (p[2] > 200 && p[0] < 100, "verified output not blue");
    gst_video_frame_unmap (&frame);
    gst_buffer_unref (out);
  }
  gst_buffer_unref (in);
}
GST_END_TEST;

/* GRAY8: the spec's blue and red would be two almost equal greys, so the
 * blue boxes are white and the red ones black (docs/plugins.md). */
GST_START_TEST (test_grey_styles)
{
  GstVideoInfo info;
  GstBuffer *in = grey_frame (&info, "GRAY8"), *out;
  GstMcvtMeta *m = add_track (in);

  m->gate_passed = FALSE;
  m->verified = TRUE;
  for (gint corrected = 0; corrected <= 1; corrected++) {
    GstVideoFrame frame;
    const guint8 *p;

    m->corrected = corrected;
    m->state = corrected ? GST_MCVT_STATE_CORRECTED : GST_MCVT_STATE_VERIFIED;
    out = overlay ("line-width=2", &info, in);
    fail_unless_equals_int (compare (in, out, &info).band_luma, 384);  /* solid */
    fail_unless (gst_video_frame_map (&frame, &info, out, GST_MAP_READ));
    p = (guint8 *) GST_VIDEO_FRAME_PLANE_DATA (&frame, 0) + 30 * GST_VIDEO_FRAME_PLANE_STRIDE (&frame, 0) + 40;
    fail_unless_equals_int (*p, corrected ? 0 : 255);
    gst_video_frame_unmap (&frame);
    gst_buffer_unref (out);
  }
  gst_buffer_unref (in);
}
GST_END_TEST;

/* ------------------------------------------------------ response inset */

/* Where the inset of a @mw x @mh map goes, as docs/plugins.md says: the
 * top-right corner, 8 pixels in, the longer side @size (even), the map's
 * aspect with even sides, the left edge even. */
typedef struct {
  gint x, y, w, h;
} Rect;

static Rect
expected_inset (gint size, guint mw, guint mh, gint frame_width)
{
  gint longer = MAX (mw, mh);
  Rect r;

  size &= ~1;
  r.w = MAX (4, (size * (gint) mw / longer) & ~1);
  r.h = MAX (4, (size * (gint) mh / longer) & ~1);
  r.x = (frame_width - 8 - r.w) & ~1;
  r.y = 8;
  return r;
}

static gboolean
inside (const Rect *r, gint x, gint y)
{
  return x >= r->x && x < r->x + r->w && y >= r->y && y < r->y + r->h;
}

/* The value a grey level has in component @c of @info's format. */
static guint8
grey (const GstVideoInfo *info, guint c, guint level)
{
  gint offset[GST_VIDEO_MAX_COMPONENTS], scale[GST_VIDEO_MAX_COMPONENTS];

  if (GST_VIDEO_INFO_IS_RGB (info))
    return (guint8) level;
  gst_video_color_range_offsets (info->colorimetry.range, info->finfo, offset, scale);
  return (guint8) (c == 0 ? lround (offset[0] + scale[0] * level / 255.0) : offset[c]);
}

typedef struct {
  guint outside;      /* samples outside the inset that differ from the frame without it */
  guint wrong;        /* samples inside it that are not what the map says */
  guint inset;        /* first-component samples (luma, R or B) inside it: its pixels */
  guint changed;      /* of those, the ones that differ from the frame without it
                       * (the chroma of a grey map stays neutral, as the frame's) */
} InsetDiff;

/* @on (show-response) against @off (the same frame without it) and against
 * @m's map scaled into the inset: 1-pixel white frame, then each pixel the
 * grey of its nearest map sample; chroma neutral over the whole inset. */
static InsetDiff
compare_inset (GstBuffer *on, GstBuffer *off, const GstVideoInfo *info,
    const GstMcvtResponseMeta *m, gint size)
{
  Rect r = expected_inset (size, m->width, m->height, GST_VIDEO_INFO_WIDTH (info));
  GstVideoFrame a, b;
  InsetDiff d = { 0 };

  fail_unless (gst_video_frame_map (&a, info, on, GST_MAP_READ));
  fail_unless (gst_video_frame_map (&b, info, off, GST_MAP_READ));
  for (guint c = 0; c < GST_VIDEO_FRAME_N_COMPONENTS (&a); c++) {
    gint wsub = GST_VIDEO_FORMAT_INFO_W_SUB (info->finfo, c);
    gint hsub = GST_VIDEO_FORMAT_INFO_H_SUB (info->finfo, c);
    for (gint sy = 0; sy < GST_VIDEO_FRAME_COMP_HEIGHT (&a, c); sy++)
      for (gint sx = 0; sx < GST_VIDEO_FRAME_COMP_WIDTH (&a, c); sx++) {
        gsize off_ = (gsize) sy * GST_VIDEO_FRAME_COMP_STRIDE (&a, c)
            + (gsize) sx * GST_VIDEO_FRAME_COMP_PSTRIDE (&a, c);
        guint8 va = ((guint8 *) GST_VIDEO_FRAME_COMP_DATA (&a, c))[off_];
        guint8 vb = ((guint8 *) GST_VIDEO_FRAME_COMP_DATA (&b, c))[off_];
        gint x = sx << wsub, y = sy << hsub;  /* the sample's first pixel */
        guint level;

        if (!inside (&r, x, y)) {
          d.outside += va != vb;
          continue;
        }
        d.inset += c == 0;
        d.changed += c == 0 && va != vb;
        if (x == r.x || y == r.y || x >= r.x + r.w - (1 << wsub) || y >= r.y + r.h - (1 << hsub))
          level = 255;        /* the frame (or, for chroma, a block it touches) */
        else
          level = (guint) lroundf (255 * m->map[((y - r.y - 1) * (gint) m->height / (r.h - 2))
                  * m->width + (x - r.x - 1) * (gint) m->width / (r.w - 2)]);
        if (c > 0 && !GST_VIDEO_INFO_IS_RGB (info))
          level = 0;          /* chroma: neutral for any grey */
        d.wrong += va != grey (info, c, level);
      }
  }
  gst_video_frame_unmap (&a);
  gst_video_frame_unmap (&b);
  return d;
}

/* A 4 x 2 map: 0, 1/7, 2/7, ... 1, row by row. */
static GstMcvtResponseMeta *
add_map (GstBuffer *buf)
{
  GstMcvtResponseMeta *r = gst_buffer_add_mcvt_response_meta (buf, 1, 4, 2);

  for (guint i = 0; i < 8; i++)
    r->map[i] = i / 7.f;
  r->centre_x = 1;
  return r;
}

/* On a grey frame with a track: the inset in the corner is the map, to the
 * pixel, and outside it the frame is the one drawn without it. */
GST_START_TEST (test_response_inset_all_formats)
{
  for (guint f = 0; f < G_N_ELEMENTS (formats); f++) {
    GstVideoInfo info;
    GstBuffer *in = grey_frame (&info, formats[f]), *on, *off;
    GstMcvtResponseMeta *m;
    InsetDiff d;

    add_track (in);
    m = add_map (in);
    off = overlay ("line-width=2", &info, in);
    on = overlay ("line-width=2 show-response=true response-size=40", &info, in);
    d = compare_inset (on, off, &info, m, 40);
    fail_unless_equals_int (d.outside, 0);
    fail_unless_equals_int (d.wrong, 0);
    fail_unless (d.inset > 0 && d.changed > d.inset / 2, "%s: %u of %u inset pixels changed",
        formats[f], d.changed, d.inset);
    /* and without show-response the map is not drawn: only the box */
    fail_unless_equals_int (compare (in, off, &info).changed_outside, 0);
    gst_buffer_unref (on);
    gst_buffer_unref (off);
    gst_buffer_unref (in);
  }
}
GST_END_TEST;

/* An odd response-size is rounded down to even; the map's aspect is kept
 * (a 2 x 4 map: a tall inset). */
GST_START_TEST (test_response_inset_odd_size_tall_map)
{
  for (guint f = 0; f < G_N_ELEMENTS (formats); f++) {
    GstVideoInfo info;
    GstBuffer *in = grey_frame (&info, formats[f]), *on, *off;
    GstMcvtResponseMeta *m = gst_buffer_add_mcvt_response_meta (in, 1, 2, 4);
    InsetDiff d;

    for (guint i = 0; i < 8; i++)
      m->map[i] = (i % 3) / 2.f;
    off = overlay ("", &info, in);
    on = overlay ("show-response=true response-size=51", &info, in);
    d = compare_inset (on, off, &info, m, 51);
    fail_unless_equals_int (d.outside, 0);
    fail_unless_equals_int (d.wrong, 0);
    fail_unless (d.changed > 0);
    gst_buffer_unref (on);
    gst_buffer_unref (off);
    gst_buffer_unref (in);
  }
}
GST_END_TEST;

static gboolean
same_bytes (GstBuffer *a, GstBuffer *b)
{
  GstMapInfo ma, mb;
  gboolean same;

  fail_unless (gst_buffer_map (a, &ma, GST_MAP_READ));
  fail_unless (gst_buffer_map (b, &mb, GST_MAP_READ));
  same = ma.size == mb.size && memcmp (ma.data, mb.data, ma.size) == 0;
  gst_buffer_unmap (a, &ma);
  gst_buffer_unmap (b, &mb);
  return same;
}

/* Real frames of Deer, tracked by mcvttrack with response-map=true, in each
 * format: the first frame (no map yet) is left as without show-response,
 * the second gets the inset of its own map and nothing else changes. */
GST_START_TEST (test_response_inset_real_frames)
{
  gdouble gt[4];
  gchar *init;

  tp_groundtruth ("data/OTB100/Deer", 1, gt);
  init = tp_box_text (gt[0], gt[1], gt[2], gt[3]);
  for (guint f = 0; f < G_N_ELEMENTS (formats); f++) {
    GstCaps *caps;
    GPtrArray *frames = tp_decode ("data/OTB100/Deer", 2, formats[f], 0, 0, &caps);
    GstBuffer *out[2][2];
    GstVideoInfo info;
    InsetDiff d;

    fail_unless (gst_video_info_from_caps (&info, caps));
    for (gint on = 0; on <= 1; on++) {
      gchar *desc = g_strdup_printf ("mcvttrack init-box=%s response-map=true ! mcvtoverlay "
          "show-text=true show-response=%s", init, on ? "true" : "false");
      GstHarness *h = gst_harness_new_parse (desc);

      gst_harness_set_src_caps (h, gst_caps_ref (caps));
      for (guint i = 0; i < 2; i++) {
        fail_unless_equals_int (gst_harness_push (h, gst_buffer_ref (frames->pdata[i])),
            GST_FLOW_OK);
        out[on][i] = gst_harness_pull (h);
      }
      gst_harness_teardown (h);
      g_free (desc);
    }
    fail_unless (gst_buffer_get_mcvt_response_meta (out[1][0]) == NULL);
    fail_unless (same_bytes (out[0][0], out[1][0]), "%s: frame 1 changed without a map",
        formats[f]);
    d = compare_inset (out[1][1], out[0][1], &info,
        gst_buffer_get_mcvt_response_meta (out[1][1]), 128);
    fail_unless_equals_int (d.outside, 0);
    fail_unless_equals_int (d.wrong, 0);
    fail_unless (d.changed > d.inset / 2, "%s: %u of %u inset pixels changed", formats[f],
        d.changed, d.inset);
    for (gint on = 0; on <= 1; on++)
      for (guint i = 0; i < 2; i++)
        gst_buffer_unref (out[on][i]);
    gst_caps_unref (caps);
    g_ptr_array_unref (frames);
  }
  g_free (init);
}
GST_END_TEST;

/* What gst-inspect shows. */
GST_START_TEST (test_response_properties)
{
  GstElement *e = gst_element_factory_make ("mcvtoverlay", NULL);
  GObjectClass *klass = G_OBJECT_GET_CLASS (e);
  GParamSpec *show = g_object_class_find_property (klass, "show-response");
  GParamSpec *size = g_object_class_find_property (klass, "response-size");

  fail_unless (show != NULL && G_IS_PARAM_SPEC_BOOLEAN (show));
  fail_unless_equals_int (G_PARAM_SPEC_BOOLEAN (show)->default_value, FALSE);
  fail_unless (size != NULL && G_IS_PARAM_SPEC_UINT (size));
  fail_unless_equals_int (G_PARAM_SPEC_UINT (size)->default_value, 128);
  fail_unless_equals_int (G_PARAM_SPEC_UINT (size)->minimum, 16);
  fail_unless_equals_int (G_PARAM_SPEC_UINT (size)->maximum, 1024);
  fail_unless ((show->flags & GST_PARAM_MUTABLE_PLAYING) && (size->flags & GST_PARAM_MUTABLE_PLAYING));
  gst_object_unref (e);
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
  tcase_add_test (tc, test_text_size_from_frame);
  tcase_add_test (tc, test_composition_meta);
  tcase_add_test (tc, test_verifier_styles);
  tcase_add_test (tc, test_grey_styles);
  tcase_add_test (tc, test_response_inset_all_formats);
  tcase_add_test (tc, test_response_inset_odd_size_tall_map);
  tcase_add_test (tc, test_response_inset_real_frames);
  tcase_add_test (tc, test_response_properties);
  return s;
}

GST_CHECK_MAIN (mcvtoverlay);
