/**
 * SECTION:element-mcvtoverlay
 * @title: mcvtoverlay
 *
 * Draws each #GstMcvtMeta of a buffer into the frame, in place and in the
 * frame's own format (colour formats, YUY2 and UYVY in colour; GRAY8 in grey
 * levels, see below), the way the MCVT spec shows a frame's outputs:
 *
 * - blue dashed box: the ISLR gate passed, the prediction is the output
 *   (also the box a track starts on);
 * - blue dotted box: the gate failed and nothing verified the prediction
 *   (the verifier is off, or rejected it without a correction);
 * - blue solid box: the gate failed, the verifier confirmed the prediction;
 * - red dashed box: the correction candidate, when the verifier rejected
 *   the prediction;
 * - red solid box: the corrected output.
 *
 * In a GRAY8 frame the blue boxes are drawn white and the red ones black
 * (the spec's blue and red would be two almost equal greys, luma 95 and
 * 99), and roi-color as its luma.
 *
 * A region-of-interest meta that does not mirror a #GstMcvtMeta (another
 * tracker's, a detector's) is drawn as a solid box in roi-color. With
 * show-text, the track id, state and confidence, the ISLR of each cue (dB)
 * and the verifier's scores are written above the box, in text-color on a
 * black plate, text-size frame pixels per font pixel (by default one per
 * 240 rows of the frame: 21-pixel lines at 720p, which stay readable after
 * H.264 at 4 Mb/s). A buffer without
 * such metas passes untouched.
 *
 * Where downstream takes #GstVideoOverlayCompositionMeta (it says so in an
 * allocation query), the frame is not written: the drawing is attached as
 * the buffer's overlay composition, a transparent frame-sized rectangle,
 * for downstream to blend.
 *
 * With show-response, each #GstMcvtResponseMeta (mcvttrack's or mcvtfusion's
 * response-map) is drawn as a grey-level inset in the top-right corner,
 * black to white from the map's minimum to its peak, centred on where the
 * target was on the frame before: response-size pixels on its longer side,
 * its 1-pixel white frame included, scaled with nearest neighbours, drawn
 * over the boxes; several maps are stacked downwards. Frames without a map
 * get no inset.
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 videotestsrc num-buffers=60 pattern=ball ! video/x-raw,width=320,height=240,framerate=120/1 ! mcvttrack init-box=135,95,50,50 response-map=true ! mcvtoverlay show-text=true show-response=true response-size=96 ! videoconvert ! pngenc ! multifilesink location=ball-%02d.png
 * ]|
 * Draws the track of the test pattern's ball, with its numbers and the fused
 * response map in the corner, into PNG frames.
 */
#include "gstmcvtoverlay.h"

#include <math.h>

#include "gstmcvtmeta.h"
#include "mcvtdraw.h"
#include "mcvtfont.h"
#include "mcvtimage.h"

GST_DEBUG_CATEGORY_STATIC (gst_mcvt_overlay_debug);
#define GST_CAT_DEFAULT gst_mcvt_overlay_debug

#define DEFAULT_PROP_LINE_WIDTH 2
#define DEFAULT_PROP_SHOW_TEXT FALSE
#define DEFAULT_PROP_TEXT_SIZE 0
#define DEFAULT_PROP_TEXT_COLOR 0xffffff
#define MAX_TEXT_SIZE 32
/* text-size 0: a font pixel per this many frame rows (21-pixel lines at
 * 720p), the size that stays readable after H.264 at a few Mb/s */
#define TEXT_ROWS_PER_FONT_PIXEL 240
#define DEFAULT_PROP_ROI_COLOR 0x00ff00
#define DEFAULT_PROP_SHOW_RESPONSE FALSE
#define DEFAULT_PROP_RESPONSE_SIZE 128
#define MIN_RESPONSE_SIZE 16
#define MAX_RESPONSE_SIZE 1024

/* Pixels between an inset and the frame's edges, or the next inset; even,
 * so insets start on a 2x2 chroma block. */
#define INSET_MARGIN 8

/* The spec's two colours. */
#define COLOUR_BLUE 0x2060ff
#define COLOUR_RED 0xff2020
#define COLOUR_WHITE 0xffffff
#define COLOUR_BLACK 0x000000

enum {
  PROP_0,
  PROP_LINE_WIDTH,
  PROP_SHOW_TEXT,
  PROP_TEXT_SIZE,
  PROP_TEXT_COLOR,
  PROP_ROI_COLOR,
  PROP_SHOW_RESPONSE,
  PROP_RESPONSE_SIZE,
};

#define CAPS GST_VIDEO_CAPS_MAKE (MCVT_VIDEO_FORMATS)

static GstStaticPadTemplate sink_template = GST_STATIC_PAD_TEMPLATE ("sink",
    GST_PAD_SINK, GST_PAD_ALWAYS, GST_STATIC_CAPS (CAPS));
static GstStaticPadTemplate src_template = GST_STATIC_PAD_TEMPLATE ("src",
    GST_PAD_SRC, GST_PAD_ALWAYS, GST_STATIC_CAPS (CAPS));

G_DEFINE_TYPE (GstMcvtOverlay, gst_mcvt_overlay, GST_TYPE_VIDEO_FILTER);
GST_ELEMENT_REGISTER_DEFINE (mcvtoverlay, "mcvtoverlay", GST_RANK_NONE,
    GST_TYPE_MCVT_OVERLAY);

/* What one frame needs, read once. */
typedef struct {
  gint line_width;
  gboolean show_text;
  gint text_scale;     /* frame pixels per font pixel */
  const McvtDrawColour *blue, *red, *white, *black, *grey;  /* a palette of the element's */
  McvtDrawColour roi, text;  /* per frame: roi-color, text-color may change while playing */
  guint text_color;
  gboolean show_response;
  gint response_size;
} Style;

/* ----------------------------------------------------------------- text */

static void
append_number (GString *s, gdouble v)
{
  gchar buf[G_ASCII_DTOSTR_BUF_SIZE];

  g_string_append (s, isfinite (v) ? g_ascii_formatd (buf, sizeof buf, "%.1f", v) : "-");
}

/* Up to three lines: id, state, confidence; the ISLRs; the scores. */
static gint
describe (const GstMcvtMeta *m, GString *lines[3])
{
  static const gchar *cues[GST_MCVT_N_CUES] = { "HOG", "GRAY", "CN" };
  gchar buf[G_ASCII_DTOSTR_BUF_SIZE];
  gint n = 0;

  g_string_printf (lines[n], "T%u %s %s", m->track_id, gst_mcvt_state_get_name (m->state),
      isfinite (m->confidence) ? g_ascii_formatd (buf, sizeof buf, "%.2f", m->confidence) : "-");
  n++;
  if (m->cues) {
    g_string_truncate (lines[n], 0);
    for (gint c = 0; c < GST_MCVT_N_CUES; c++) {
      if (!(m->cues & (1u << c)))
        continue;
      g_string_append_printf (lines[n], "%s%s ", lines[n]->len ? " " : "", cues[c]);
      append_number (lines[n], m->islr[c]);
    }
    n++;
  }
  if (m->verified) {
    g_string_assign (lines[n], "VER ");
    append_number (lines[n], m->verify_score);
    if (isfinite (m->correct_score)) {
      g_string_append (lines[n], " COR ");
      append_number (lines[n], m->correct_score);
    }
    n++;
  }
  return n;
}

/* Above the box, or below its top edge when there is no room above, each
 * line on a black plate one font pixel wider all round: thin glyphs on a
 * busy picture are what an encoder smears first. */
static void
draw_text (GstVideoFrame *frame, const Style *st, const GstMcvtMeta *m)
{
  GString *lines[3] = { g_string_new (NULL), g_string_new (NULL), g_string_new (NULL) };
  gint scale = st->text_scale;
  gint step = MCVT_DRAW_TEXT_HEIGHT (scale) + 2 * scale;
  gint n = describe (m, lines);
  gint x = (gint) CLAMP (round (m->box.x), 0, GST_VIDEO_FRAME_WIDTH (frame));
  gint y = (gint) round (m->box.y) - n * step;

  if (y < 0)
    y = (gint) CLAMP (round (m->box.y), 0, GST_VIDEO_FRAME_HEIGHT (frame)) + st->line_width + scale;
  for (gint i = 0; i < n; i++) {
    gint width = (gint) lines[i]->len * (MCVT_FONT_WIDTH + 1) * scale;
    mcvt_draw_fill (frame, st->black, x, y + i * step, x + width + scale,
        y + i * step + step);
    mcvt_draw_text (frame, &st->text, x + scale, y + i * step + scale, scale, lines[i]->str);
  }
  for (gint i = 0; i < 3; i++)
    g_string_free (lines[i], TRUE);
}

/* ---------------------------------------------------------------- frame */

static void
draw_track (GstVideoFrame *frame, const Style *st, const GstMcvtMeta *m)
{
  if (m->corrected) {
    mcvt_draw_box (frame, st->red, &m->box, st->line_width, MCVT_LINE_SOLID);
  } else if (m->verified && !isfinite (m->correct_score)) {
    /* Confirmed (no correction was searched): whatever state that led to,
     * verified or re-acquired. */
    mcvt_draw_box (frame, st->blue, &m->box, st->line_width, MCVT_LINE_SOLID);
  } else if (m->verified) {
    /* Rejected, and no candidate scored enough to replace the prediction. */
    if (isfinite (m->correct_score))
      mcvt_draw_box (frame, st->red, &m->correction, st->line_width, MCVT_LINE_DASHED);
    mcvt_draw_box (frame, st->blue, &m->box, st->line_width, MCVT_LINE_DOTTED);
  } else {
    mcvt_draw_box (frame, st->blue, &m->box, st->line_width,
        m->gate_passed ? MCVT_LINE_DASHED : MCVT_LINE_DOTTED);
  }
  if (st->show_text)
    draw_text (frame, st, m);
}

/* Every track's boxes of @buf, then every plain ROI meta's, into @frame
 * (the buffer's own frame, or the composition's canvas). */
static void
draw_tracks (GstBuffer *buf, GstVideoFrame *frame, Style *st, guint roi_color)
{
  gpointer state = NULL;
  GstMeta *meta;

  mcvt_draw_colour (&st->roi, &frame->info, roi_color);

  while ((meta = gst_buffer_iterate_meta_filtered (buf, &state, GST_MCVT_META_API_TYPE)))
    draw_track (frame, st, (GstMcvtMeta *) meta);
  state = NULL;
  while ((meta = gst_buffer_iterate_meta_filtered (buf, &state,
              GST_VIDEO_REGION_OF_INTEREST_META_API_TYPE))) {
    GstVideoRegionOfInterestMeta *roi = (GstVideoRegionOfInterestMeta *) meta;
    GstMcvtBox box = { roi->x, roi->y, roi->w, roi->h };

    if (!gst_mcvt_meta_roi_is_mirror (buf, roi))
      mcvt_draw_box (frame, &st->roi, &box, st->line_width, MCVT_LINE_SOLID);
  }
}

/* ---------------------------------------------------------------- inset */

/* The inset of @m at @top: the map's aspect, its longer side @size, both
 * sides and the left edge even, so that in I420, NV12, YUY2 and UYVY no
 * chroma block or pair is shared with the picture around it. */
static GstMcvtBox
inset_rect (const GstMcvtResponseMeta *m, gint size, gint frame_width, gint top)
{
  gint longer = (gint) MAX (m->width, m->height);
  gint w = MAX (4, (size * (gint) m->width / longer) & ~1);
  gint h = MAX (4, (size * (gint) m->height / longer) & ~1);
  GstMcvtBox r = { (frame_width - INSET_MARGIN - w) & ~1, top, w, h };

  return r;
}

/* One inset per GstMcvtResponseMeta, down the right edge, over the boxes. */
static void
draw_insets (GstBuffer *buf, GstVideoFrame *frame, const Style *st)
{
  gpointer state = NULL;
  GstMeta *meta;
  gint top = INSET_MARGIN;

  while ((meta = gst_buffer_iterate_meta_filtered (buf, &state,
              GST_MCVT_RESPONSE_META_API_TYPE))) {
    const GstMcvtResponseMeta *m = (const GstMcvtResponseMeta *) meta;
    GstMcvtBox r;

    if (!m->map || m->width == 0 || m->height == 0)
      continue;
    r = inset_rect (m, st->response_size & ~1, GST_VIDEO_FRAME_WIDTH (frame), top);
    mcvt_draw_box (frame, st->white, &r, 1, MCVT_LINE_SOLID);
    mcvt_draw_map (frame, st->grey, (gint) r.x + 1, (gint) r.y + 1, (gint) r.width - 2,
        (gint) r.height - 2, m->map, (gint) m->width, (gint) m->height);
    top += (gint) r.height + INSET_MARGIN;
  }
}

/* Whether downstream takes GstVideoOverlayCompositionMeta (a hardware
 * compositor, a GL or VA sink), asked with an allocation query of its own
 * on the new caps: an in-place transform makes none (GstBaseTransform
 * skips decide_allocation for it). Such a downstream blends the drawing
 * itself, and the frame, which may be shared or in device memory, is not
 * written. */
static gboolean
downstream_composes (GstMcvtOverlay *self, GstCaps *caps)
{
  GstQuery *query = gst_query_new_allocation (caps, FALSE);
  gboolean yes = gst_pad_peer_query (GST_BASE_TRANSFORM_SRC_PAD (self), query)
      && gst_query_find_allocation_meta (query, GST_VIDEO_OVERLAY_COMPOSITION_META_API_TYPE,
      NULL);

  gst_query_unref (query);
  GST_DEBUG_OBJECT (self, "downstream %s overlay compositions", yes ? "takes" : "does not take");
  return yes;
}

static void
fill_palette (McvtDrawPalette *p, const GstVideoInfo *info, gboolean grey)
{
  mcvt_draw_colour (&p->blue, info, grey ? COLOUR_WHITE : COLOUR_BLUE);
  mcvt_draw_colour (&p->red, info, grey ? COLOUR_BLACK : COLOUR_RED);
  mcvt_draw_colour (&p->white, info, COLOUR_WHITE);
  mcvt_draw_colour (&p->black, info, COLOUR_BLACK);
  mcvt_draw_grey_levels (p->grey, info);
}

static void
use_palette (Style *st, const McvtDrawPalette *p)
{
  st->blue = &p->blue;
  st->red = &p->red;
  st->white = &p->white;
  st->black = &p->black;
  st->grey = p->grey;
}

static gboolean
gst_mcvt_overlay_set_info (GstVideoFilter *filter, GstCaps *incaps, GstVideoInfo *in_info,
    GstCaps *outcaps, GstVideoInfo *out_info)
{
  GstMcvtOverlay *self = GST_MCVT_OVERLAY (filter);
  /* In grey the spec's blue and red are two almost equal levels (95, 99):
   * the two ends of the scale keep them apart, and each stands out on a
   * dark or a bright picture. */
  gboolean grey = GST_VIDEO_INFO_IS_GRAY (in_info);

  fill_palette (&self->frame_palette, in_info, grey);
  /* the composition's canvas: the frame's size in the overlay format */
  gst_video_info_set_format (&self->canvas_info, GST_VIDEO_OVERLAY_COMPOSITION_FORMAT_RGB,
      GST_VIDEO_INFO_WIDTH (in_info), GST_VIDEO_INFO_HEIGHT (in_info));
  fill_palette (&self->canvas_palette, &self->canvas_info, FALSE);
  self->compose = downstream_composes (self, outcaps);
  return TRUE;
}

/* Draws @buf's metas into a transparent canvas of the frame's size and
 * attaches it as the buffer's overlay composition. */
static gboolean
compose (GstMcvtOverlay *self, GstBuffer *buf, Style *st, guint roi_color, gboolean tracks,
    gboolean maps)
{
  GstVideoInfo *info = &self->canvas_info;
  GstBuffer *canvas = gst_buffer_new_allocate (NULL, GST_VIDEO_INFO_SIZE (info), NULL);
  GstVideoOverlayRectangle *rect;
  GstVideoOverlayComposition *comp;
  GstVideoFrame frame;

  gst_buffer_memset (canvas, 0, 0, GST_VIDEO_INFO_SIZE (info));   /* transparent */
  gst_buffer_add_video_meta (canvas, GST_VIDEO_FRAME_FLAG_NONE, GST_VIDEO_INFO_FORMAT (info),
      GST_VIDEO_INFO_WIDTH (info), GST_VIDEO_INFO_HEIGHT (info));
  if (!gst_video_frame_map (&frame, info, canvas, GST_MAP_WRITE)) {
    gst_buffer_unref (canvas);
    return FALSE;
  }
  mcvt_draw_colour (&st->text, info, st->text_color);
  if (tracks)
    draw_tracks (buf, &frame, st, roi_color);
  if (maps)
    draw_insets (buf, &frame, st);
  gst_video_frame_unmap (&frame);
  rect = gst_video_overlay_rectangle_new_raw (canvas, 0, 0, GST_VIDEO_INFO_WIDTH (info),
      GST_VIDEO_INFO_HEIGHT (info), GST_VIDEO_OVERLAY_FORMAT_FLAG_NONE);
  comp = gst_video_overlay_composition_new (rect);
  gst_buffer_add_video_overlay_composition_meta (buf, comp);
  gst_video_overlay_composition_unref (comp);
  gst_video_overlay_rectangle_unref (rect);
  gst_buffer_unref (canvas);
  return TRUE;
}

static GstFlowReturn
gst_mcvt_overlay_transform_frame_ip (GstVideoFilter *filter, GstVideoFrame *frame)
{
  GstMcvtOverlay *self = GST_MCVT_OVERLAY (filter);
  GstBuffer *buf = frame->buffer;
  gboolean tracks, maps;
  guint roi_color, text_size, text_color;
  Style st;

  GST_OBJECT_LOCK (self);
  st.line_width = (gint) self->line_width;
  st.show_text = self->show_text;
  st.show_response = self->show_response;
  st.response_size = (gint) self->response_size;
  roi_color = self->roi_color;
  text_size = self->text_size;
  text_color = self->text_color;
  GST_OBJECT_UNLOCK (self);
  st.text_scale = text_size ? (gint) text_size
      : MAX (1, (GST_VIDEO_FRAME_HEIGHT (frame) + TEXT_ROWS_PER_FONT_PIXEL / 2)
      / TEXT_ROWS_PER_FONT_PIXEL);
  st.text_color = text_color;

  tracks = gst_buffer_get_mcvt_meta (buf) || gst_buffer_get_video_region_of_interest_meta (buf);
  maps = st.show_response && gst_buffer_get_mcvt_response_meta (buf);
  if (!tracks && !maps)
    return GST_FLOW_OK;
  if (self->compose) {
    use_palette (&st, &self->canvas_palette);
    if (!compose (self, buf, &st, roi_color, tracks, maps)) {
      GST_ELEMENT_ERROR (self, RESOURCE, FAILED, ("Cannot map the overlay's canvas"), (NULL));
      return GST_FLOW_ERROR;
    }
    return GST_FLOW_OK;
  }
  use_palette (&st, &self->frame_palette);
  mcvt_draw_colour (&st.text, &frame->info, text_color);
  if (tracks)
    draw_tracks (buf, frame, &st, roi_color);
  if (maps)
    draw_insets (buf, frame, &st);
  return GST_FLOW_OK;
}

/* ---------------------------------------------------------- properties */

static void
gst_mcvt_overlay_set_property (GObject *object, guint prop_id, const GValue *value,
    GParamSpec *pspec)
{
  GstMcvtOverlay *self = GST_MCVT_OVERLAY (object);

  GST_OBJECT_LOCK (self);
  switch (prop_id) {
    case PROP_LINE_WIDTH:
      self->line_width = g_value_get_uint (value);
      break;
    case PROP_SHOW_TEXT:
      self->show_text = g_value_get_boolean (value);
      break;
    case PROP_TEXT_SIZE:
      self->text_size = g_value_get_uint (value);
      break;
    case PROP_TEXT_COLOR:
      self->text_color = g_value_get_uint (value);
      break;
    case PROP_ROI_COLOR:
      self->roi_color = g_value_get_uint (value);
      break;
    case PROP_SHOW_RESPONSE:
      self->show_response = g_value_get_boolean (value);
      break;
    case PROP_RESPONSE_SIZE:
      self->response_size = g_value_get_uint (value);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK (self);
}

static void
gst_mcvt_overlay_get_property (GObject *object, guint prop_id, GValue *value,
    GParamSpec *pspec)
{
  GstMcvtOverlay *self = GST_MCVT_OVERLAY (object);

  GST_OBJECT_LOCK (self);
  switch (prop_id) {
    case PROP_LINE_WIDTH:
      g_value_set_uint (value, self->line_width);
      break;
    case PROP_SHOW_TEXT:
      g_value_set_boolean (value, self->show_text);
      break;
    case PROP_TEXT_SIZE:
      g_value_set_uint (value, self->text_size);
      break;
    case PROP_TEXT_COLOR:
      g_value_set_uint (value, self->text_color);
      break;
    case PROP_ROI_COLOR:
      g_value_set_uint (value, self->roi_color);
      break;
    case PROP_SHOW_RESPONSE:
      g_value_set_boolean (value, self->show_response);
      break;
    case PROP_RESPONSE_SIZE:
      g_value_set_uint (value, self->response_size);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK (self);
}

static void
gst_mcvt_overlay_class_init (GstMcvtOverlayClass *klass)
{
  GObjectClass *gobject_class = G_OBJECT_CLASS (klass);
  GstElementClass *element_class = GST_ELEMENT_CLASS (klass);
  GstVideoFilterClass *filter_class = GST_VIDEO_FILTER_CLASS (klass);
  const GParamFlags rw = G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS
      | GST_PARAM_MUTABLE_PLAYING;

  gobject_class->set_property = gst_mcvt_overlay_set_property;
  gobject_class->get_property = gst_mcvt_overlay_get_property;

  g_object_class_install_property (gobject_class, PROP_LINE_WIDTH,
      g_param_spec_uint ("line-width", "Line width",
          "Width of the box outlines in pixels, drawn inside the box", 1, 64,
          DEFAULT_PROP_LINE_WIDTH, rw));
  g_object_class_install_property (gobject_class, PROP_SHOW_TEXT,
      g_param_spec_boolean ("show-text", "Show text",
          "Write the track id, state, confidence, per-cue ISLR (dB) and verifier "
          "scores above each track's box, on a black plate", DEFAULT_PROP_SHOW_TEXT, rw));
  g_object_class_install_property (gobject_class, PROP_TEXT_SIZE,
      g_param_spec_uint ("text-size", "Text size",
          "Frame pixels per pixel of the 5x7 font (a line is 9 times this high); 0: "
          "from the frame, one per 240 rows (3 at 720p, 5 at 1080p), readable after "
          "H.264 at a few Mb/s", 0, MAX_TEXT_SIZE, DEFAULT_PROP_TEXT_SIZE, rw));
  g_object_class_install_property (gobject_class, PROP_TEXT_COLOR,
      g_param_spec_uint ("text-color", "Text colour",
          "Colour (0xRRGGBB) of the text (its plate is black; in GRAY8 the colour's "
          "luma)", 0, 0xffffff, DEFAULT_PROP_TEXT_COLOR, rw));
  g_object_class_install_property (gobject_class, PROP_ROI_COLOR,
      g_param_spec_uint ("roi-color", "ROI colour",
          "Colour (0xRRGGBB) of the solid box drawn for a region-of-interest meta "
          "that no GstMcvtMeta describes", 0, 0xffffff, DEFAULT_PROP_ROI_COLOR, rw));
  g_object_class_install_property (gobject_class, PROP_SHOW_RESPONSE,
      g_param_spec_boolean ("show-response", "Show response",
          "Draw each GstMcvtResponseMeta (response-map=true on mcvttrack, mcvtfusion or "
          "mcvtbin) as a grey-level inset in the top-right corner, over the boxes",
          DEFAULT_PROP_SHOW_RESPONSE, rw));
  g_object_class_install_property (gobject_class, PROP_RESPONSE_SIZE,
      g_param_spec_uint ("response-size", "Response inset size",
          "Longer side of the response inset in pixels, its 1-pixel frame included "
          "(rounded down to even; the map scaled with nearest neighbours)",
          MIN_RESPONSE_SIZE, MAX_RESPONSE_SIZE, DEFAULT_PROP_RESPONSE_SIZE, rw));

  gst_element_class_set_static_metadata (element_class, "MCVT overlay",
      "Filter/Effect/Video",
      "Draws the boxes of GstMcvtMeta (blue dashed: gate passed, blue solid: verified, "
      "red dashed: correction candidate, red solid: corrected, blue dotted: doubtful) and "
      "of other region-of-interest meta into the frame, in place, and optionally an inset "
      "of the fused response map. "
      "Example: gst-launch-1.0 videotestsrc num-buffers=60 pattern=ball ! "
      "video/x-raw,width=320,height=240,framerate=120/1 ! mcvttrack "
      "init-box=135,95,50,50 response-map=true ! mcvtoverlay show-text=true "
      "show-response=true response-size=96 ! videoconvert ! "
      "pngenc ! multifilesink location=ball-%02d.png",
      "The mcvt project");
  gst_element_class_add_static_pad_template (element_class, &sink_template);
  gst_element_class_add_static_pad_template (element_class, &src_template);

  filter_class->set_info = GST_DEBUG_FUNCPTR (gst_mcvt_overlay_set_info);
  filter_class->transform_frame_ip = GST_DEBUG_FUNCPTR (gst_mcvt_overlay_transform_frame_ip);

  GST_DEBUG_CATEGORY_INIT (gst_mcvt_overlay_debug, "mcvtoverlay", 0, "MCVT overlay");
}

static void
gst_mcvt_overlay_init (GstMcvtOverlay *self)
{
  self->line_width = DEFAULT_PROP_LINE_WIDTH;
  self->show_text = DEFAULT_PROP_SHOW_TEXT;
  self->text_size = DEFAULT_PROP_TEXT_SIZE;
  self->text_color = DEFAULT_PROP_TEXT_COLOR;
  self->roi_color = DEFAULT_PROP_ROI_COLOR;
  self->show_response = DEFAULT_PROP_SHOW_RESPONSE;
  self->response_size = DEFAULT_PROP_RESPONSE_SIZE;
}
