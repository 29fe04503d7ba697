/**
 * SECTION:element-mcvtoverlay
 * @title: mcvtoverlay
 *
 * Draws each #GstMcvtMeta of a buffer into the frame, in place and in the
 * frame's own format, the way the MCVT spec shows a frame's outputs:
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
 * A region-of-interest meta that does not mirror a #GstMcvtMeta (another
 * tracker's, a detector's) is drawn as a solid box in roi-color. With
 * show-text, the track id, state and confidence, the ISLR of each cue (dB)
 * and the verifier's scores are written above the box. A buffer without
 * such metas passes untouched.
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 videotestsrc num-buffers=60 pattern=ball ! video/x-raw,width=320,height=240,framerate=120/1 ! mcvttrack init-box=135,95,50,50 ! mcvtoverlay show-text=true ! videoconvert ! pngenc ! multifilesink location=ball-%02d.png
 * ]|
 * Draws the track of the test pattern's ball, with its numbers, into PNG frames.
 */
#include "gstmcvtoverlay.h"

#include <math.h>

#include "gstmcvtmeta.h"
#include "mcvtdraw.h"
#include "mcvtimage.h"

GST_DEBUG_CATEGORY_STATIC (gst_mcvt_overlay_debug);
#define GST_CAT_DEFAULT gst_mcvt_overlay_debug

#define DEFAULT_PROP_LINE_WIDTH 2
#define DEFAULT_PROP_SHOW_TEXT FALSE
#define DEFAULT_PROP_ROI_COLOR 0x00ff00

/* The spec's two colours. */
#define COLOUR_BLUE 0x2060ff
#define COLOUR_RED 0xff2020

enum {
  PROP_0,
  PROP_LINE_WIDTH,
  PROP_SHOW_TEXT,
  PROP_ROI_COLOR,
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
  McvtDrawColour blue, red, roi;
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

/* Above the box, or below its top edge when there is no room above. */
static void
draw_text (GstVideoFrame *frame, const Style *st, const McvtDrawColour *colour,
    const GstMcvtMeta *m)
{
  GString *lines[3] = { g_string_new (NULL), g_string_new (NULL), g_string_new (NULL) };
  gint scale = MAX (1, st->line_width / 2);
  gint step = MCVT_DRAW_TEXT_HEIGHT (scale) + 2 * scale;
  gint n = describe (m, lines);
  gint x = (gint) CLAMP (round (m->box.x), 0, GST_VIDEO_FRAME_WIDTH (frame));
  gint y = (gint) round (m->box.y) - n * step;

  if (y < 0)
    y = (gint) CLAMP (round (m->box.y), 0, GST_VIDEO_FRAME_HEIGHT (frame)) + st->line_width + scale;
  for (gint i = 0; i < n; i++)
    mcvt_draw_text (frame, colour, x, y + i * step, scale, lines[i]->str);
  for (gint i = 0; i < 3; i++)
    g_string_free (lines[i], TRUE);
}

/* ---------------------------------------------------------------- frame */

static void
draw_track (GstVideoFrame *frame, const Style *st, const GstMcvtMeta *m)
{
  const McvtDrawColour *text_colour = &st->blue;

  if (m->corrected) {
    mcvt_draw_box (frame, &st->red, &m->box, st->line_width, MCVT_LINE_SOLID);
    text_colour = &st->red;
  } else if (m->verified && m->state == GST_MCVT_STATE_VERIFIED) {
    mcvt_draw_box (frame, &st->blue, &m->box, st->line_width, MCVT_LINE_SOLID);
  } else if (m->verified) {
    /* Rejected, and no candidate scored enough to replace the prediction. */
    if (isfinite (m->correct_score))
      mcvt_draw_box (frame, &st->red, &m->correction, st->line_width, MCVT_LINE_DASHED);
    mcvt_draw_box (frame, &st->blue, &m->box, st->line_width, MCVT_LINE_DOTTED);
  } else {
    mcvt_draw_box (frame, &st->blue, &m->box, st->line_width,
        m->gate_passed ? MCVT_LINE_DASHED : MCVT_LINE_DOTTED);
  }
  if (st->show_text)
    draw_text (frame, st, text_colour, m);
}

static GstFlowReturn
gst_mcvt_overlay_transform_frame_ip (GstVideoFilter *filter, GstVideoFrame *frame)
{
  GstMcvtOverlay *self = GST_MCVT_OVERLAY (filter);
  GstBuffer *buf = frame->buffer;
  gpointer state = NULL;
  GstMeta *meta;
  guint roi_color;
  Style st;

  if (!gst_buffer_get_mcvt_meta (buf) && !gst_buffer_get_video_region_of_interest_meta (buf))
    return GST_FLOW_OK;

  GST_OBJECT_LOCK (self);
  st.line_width = (gint) self->line_width;
  st.show_text = self->show_text;
  roi_color = self->roi_color;
  GST_OBJECT_UNLOCK (self);
  mcvt_draw_colour (&st.blue, &frame->info, COLOUR_BLUE);
  mcvt_draw_colour (&st.red, &frame->info, COLOUR_RED);
  mcvt_draw_colour (&st.roi, &frame->info, roi_color);

  while ((meta = gst_buffer_iterate_meta_filtered (buf, &state, GST_MCVT_META_API_TYPE)))
    draw_track (frame, &st, (GstMcvtMeta *) meta);
  state = NULL;
  while ((meta = gst_buffer_iterate_meta_filtered (buf, &state,
              GST_VIDEO_REGION_OF_INTEREST_META_API_TYPE))) {
    GstVideoRegionOfInterestMeta *roi = (GstVideoRegionOfInterestMeta *) meta;
    GstMcvtBox box = { roi->x, roi->y, roi->w, roi->h };

    if (!gst_mcvt_meta_roi_is_mirror (buf, roi))
      mcvt_draw_box (frame, &st.roi, &box, st.line_width, MCVT_LINE_SOLID);
  }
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
    case PROP_ROI_COLOR:
      self->roi_color = g_value_get_uint (value);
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
    case PROP_ROI_COLOR:
      g_value_set_uint (value, self->roi_color);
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
          "Width of the box outlines in pixels, drawn inside the box (text is drawn "
          "at half this scale, at least 1)", 1, 64, DEFAULT_PROP_LINE_WIDTH, rw));
  g_object_class_install_property (gobject_class, PROP_SHOW_TEXT,
      g_param_spec_boolean ("show-text", "Show text",
          "Write the track id, state, confidence, per-cue ISLR (dB) and verifier "
          "scores above each track's box", DEFAULT_PROP_SHOW_TEXT, rw));
  g_object_class_install_property (gobject_class, PROP_ROI_COLOR,
      g_param_spec_uint ("roi-color", "ROI colour",
          "Colour (0xRRGGBB) of the solid box drawn for a region-of-interest meta "
          "that no GstMcvtMeta describes", 0, 0xffffff, DEFAULT_PROP_ROI_COLOR, rw));

  gst_element_class_set_static_metadata (element_class, "MCVT overlay",
      "Filter/Effect/Video",
      "Draws the boxes of GstMcvtMeta (blue dashed: gate passed, blue solid: verified, "
      "red dashed: correction candidate, red solid: corrected, blue dotted: doubtful) and "
      "of other region-of-interest meta into the frame, in place. "
      "Example: gst-launch-1.0 videotestsrc num-buffers=60 pattern=ball ! "
      "video/x-raw,width=320,height=240,framerate=120/1 ! mcvttrack "
      "init-box=135,95,50,50 ! mcvtoverlay show-text=true ! videoconvert ! "
      "pngenc ! multifilesink location=ball-%02d.png",
      "The mcvt project");
  gst_element_class_add_static_pad_template (element_class, &sink_template);
  gst_element_class_add_static_pad_template (element_class, &src_template);

  filter_class->transform_frame_ip = GST_DEBUG_FUNCPTR (gst_mcvt_overlay_transform_frame_ip);

  GST_DEBUG_CATEGORY_INIT (gst_mcvt_overlay_debug, "mcvtoverlay", 0, "MCVT overlay");
}

static void
gst_mcvt_overlay_init (GstMcvtOverlay *self)
{
  self->line_width = DEFAULT_PROP_LINE_WIDTH;
  self->show_text = DEFAULT_PROP_SHOW_TEXT;
  self->roi_color = DEFAULT_PROP_ROI_COLOR;
}
