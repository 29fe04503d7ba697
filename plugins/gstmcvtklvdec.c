/**
 * SECTION:element-mcvtklvdec
 * @title: mcvtklvdec
 *
 * The ground's end of mcvtklvenc: takes the decoded video on its "video"
 * pad and the KLV on its "klv" pad (both from tsdemux), and gives each
 * video frame the KLV buffer of the same PTS (within 1 ms) as metas, so
 * that mcvtoverlay draws the board's track and mcvtresults writes it:
 *
 * - from the project's local set (a track): a #GstMcvtMeta with the track
 *   id, the frame number (ST 0903's), the state, the confidence, the box
 *   at full precision and the flags (initialised, gate passed, verified,
 *   corrected); its other fields are empty (NaN, zero boxes). Beside it,
 *   its region-of-interest mirror (roi_type "mcvt");
 * - from an ST 0903 VTarget without the project's set (another board's
 *   VMTI): a region-of-interest meta of roi_type "vmti", the target's id and
 *   its box in whole pixels;
 * - always: the capture time (ST 0601 tag 2) as a GstReferenceTimestampMeta
 *   of caps timestamp/x-unix, for latency and for naming the frame in a
 *   target selection.
 *
 * The KLV usually arrives first: the video is held by its decoder. A
 * frame whose KLV has not come waits for it, at most #GstMcvtKlvDec:timeout
 * ms, and not at all once KLV of a later frame has come, the KLV stream
 * has ended, or a frame before it waited in vain (until KLV comes again);
 * it then passes without metas. KLV without a frame is dropped. A KLV
 * buffer that does not parse (truncated, wrong checksum, no ST 0601) is
 * dropped with a warning naming the reason (the first 10; then debug
 * logs). Both sink pads need a queue before them: tsdemux pushes them from
 * one thread, and a frame waiting for its KLV would wait for itself.
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 filesrc location=ball.ts ! tsdemux name=d d. ! video/x-h264 ! queue ! h264parse ! avdec_h264 ! k.video d. ! meta/x-klv ! queue ! k.klv mcvtklvdec name=k ! mcvtresults location=ball-ground.txt ! mcvtoverlay ! videoconvert ! fakesink
 * ]|
 * Reads the file mcvtklvenc's example writes, writes the track its KLV
 * carries to ball-ground.txt and draws it (autovideosink in place of
 * fakesink shows it).
 */
#include "gstmcvtklvdec.h"

#include <gst/video/video.h>

#include "gstmcvtmeta.h"
#include "mcvtcapturetime.h"
#include "mcvtwarnings.h"

GST_DEBUG_CATEGORY_STATIC (gst_mcvt_klv_dec_debug);
#define GST_CAT_DEFAULT gst_mcvt_klv_dec_debug

#define DEFAULT_PROP_TIMEOUT 500

/* A KLV buffer and a frame are the same frame's within this: both PTS come
 * from the same 90 kHz clock of the transport stream. */
#define MATCH_TOLERANCE (GST_MSECOND)
/* KLV this much later than a frame is another stream's (the board
 * restarted, its PTS went back): it is dropped, not waited for. KLV runs
 * ahead of its frames by the video's decoding delay, far less than this. */
#define STALE_AHEAD GST_SECOND
/* KLV waiting for frames: more means frames are lost; the oldest go. */
#define MAX_PENDING 256
/* The roi_type of a VTarget from a board that is not ours. */
#define VMTI_ROI_TYPE "vmti"

enum {
  PROP_0,
  PROP_TIMEOUT,
  PROP_MATCHED,
  PROP_UNMATCHED,
};

#define VIDEO_CAPS "video/x-raw(ANY)"

static GstStaticPadTemplate video_template = GST_STATIC_PAD_TEMPLATE ("video",
    GST_PAD_SINK, GST_PAD_ALWAYS, GST_STATIC_CAPS (VIDEO_CAPS));
static GstStaticPadTemplate klv_template = GST_STATIC_PAD_TEMPLATE ("klv",
    GST_PAD_SINK, GST_PAD_ALWAYS, GST_STATIC_CAPS ("meta/x-klv"));
static GstStaticPadTemplate src_template = GST_STATIC_PAD_TEMPLATE ("src",
    GST_PAD_SRC, GST_PAD_ALWAYS, GST_STATIC_CAPS (VIDEO_CAPS));

G_DEFINE_TYPE (GstMcvtKlvDec, gst_mcvt_klv_dec, GST_TYPE_ELEMENT);
GST_ELEMENT_REGISTER_DEFINE (mcvtklvdec, "mcvtklvdec", GST_RANK_NONE, GST_TYPE_MCVT_KLV_DEC);

/* ------------------------------------------------------------ pending KLV */

static void
clear_pending (GstMcvtKlvDec *self)
{
  g_queue_clear_full (&self->pending, g_free);
}

/* The KLV of the frame of @pts, under the lock: drops what is older, and
 * what is more than STALE_AHEAD later (left from before a jump back of the
 * PTS); NULL when the oldest left is a later frame's or there is none yet
 * (*@later tells which). Free it with g_free. */
static GstMcvtKlvDecEntry *
take_match (GstMcvtKlvDec *self, GstClockTime pts, gboolean *later)
{
  GstMcvtKlvDecEntry *e;

  *later = FALSE;
  while ((e = g_queue_peek_head (&self->pending))) {
    if (e->pts + MATCH_TOLERANCE < pts) {
      GST_DEBUG_OBJECT (self, "KLV of %" GST_TIME_FORMAT " has no frame: dropped",
          GST_TIME_ARGS (e->pts));
      g_free (g_queue_pop_head (&self->pending));
      continue;
    }
    if (e->pts > pts + STALE_AHEAD) {
      GST_DEBUG_OBJECT (self, "KLV of %" GST_TIME_FORMAT " is far after the frame of %"
          GST_TIME_FORMAT ": another stream's, dropped", GST_TIME_ARGS (e->pts),
          GST_TIME_ARGS (pts));
      g_free (g_queue_pop_head (&self->pending));
      continue;
    }
    if (e->pts > pts + MATCH_TOLERANCE) {
      *later = TRUE;
      return NULL;
    }
    return g_queue_pop_head (&self->pending);
  }
  return NULL;
}

/* Waits for the KLV of the frame of @pts (see the element's description
 * for how long). NULL: the frame goes without; *@flushing: it does not go. */
static GstMcvtKlvDecEntry *
wait_for_klv (GstMcvtKlvDec *self, GstClockTime pts, gboolean *flushing)
{
  GstMcvtKlvDecEntry *e = NULL;
  gint64 deadline;
  gboolean later = FALSE;
  guint timeout;

  GST_OBJECT_LOCK (self);
  timeout = self->timeout_ms;
  GST_OBJECT_UNLOCK (self);
  deadline = g_get_monotonic_time () + (gint64) timeout * G_TIME_SPAN_MILLISECOND;

  g_mutex_lock (&self->lock);
  while (!(*flushing = self->video_flushing) && !(e = take_match (self, pts, &later))
      && !later && !self->klv_eos && !self->klv_stalled) {
    if (!g_cond_wait_until (&self->cond, &self->lock, deadline)) {
      GST_INFO_OBJECT (self, "no KLV for the frame of %" GST_TIME_FORMAT " in %u ms: frames "
          "pass without until KLV comes", GST_TIME_ARGS (pts), timeout);
      self->klv_stalled = TRUE;
    }
  }
  if (e)
    self->matched++;
  else if (!*flushing)
    self->unmatched++;
  g_mutex_unlock (&self->lock);
  return e;
}

/* ----------------------------------------------------------------- metas */

static void
attach_track (GstMcvtKlvDec *self, GstBuffer *buf, const McvtKlvFrame *f)
{
  GstMcvtMeta *m = gst_buffer_add_mcvt_meta (buf);

  m->track_id = f->track_id;
  m->frame = f->frame_number;
  m->state = f->state;
  m->confidence = f->confidence;
  m->box = f->box;
  m->initialised = !!(f->flags & MCVT_KLV_FLAG_INITIALISED);
  m->gate_passed = !!(f->flags & MCVT_KLV_FLAG_GATE_PASSED);
  m->verified = !!(f->flags & MCVT_KLV_FLAG_VERIFIED);
  m->corrected = !!(f->flags & MCVT_KLV_FLAG_CORRECTED);
  if (self->width > 0 && self->height > 0)
    gst_mcvt_meta_add_roi (buf, m, self->width, self->height);
}

static void
attach_metas (GstMcvtKlvDec *self, GstBuffer *buf, const McvtKlvFrame *f)
{
  gst_buffer_add_reference_timestamp_meta (buf, mcvt_capture_time_caps (),
      f->timestamp_us * GST_USECOND, GST_CLOCK_TIME_NONE);
  if (f->has_track) {
    attach_track (self, buf, f);
  } else if (f->has_target) {
    GstVideoRegionOfInterestMeta *roi = gst_buffer_add_video_region_of_interest_meta (buf,
        VMTI_ROI_TYPE, f->target_box.x, f->target_box.y, f->target_box.width,
        f->target_box.height);
    roi->id = f->target_id;
  }
}

static GstFlowReturn
gst_mcvt_klv_dec_video_chain (GstPad *pad, GstObject *parent, GstBuffer *buf)
{
  GstMcvtKlvDec *self = GST_MCVT_KLV_DEC (parent);
  GstMcvtKlvDecEntry *e = NULL;
  gboolean flushing = FALSE;

  if (GST_BUFFER_PTS_IS_VALID (buf)) {
    e = wait_for_klv (self, GST_BUFFER_PTS (buf), &flushing);
  } else {
    GST_DEBUG_OBJECT (self, "frame without a PTS: no KLV can be its own");
    g_mutex_lock (&self->lock);
    self->unmatched++;
    g_mutex_unlock (&self->lock);
  }
  if (flushing) {
    gst_buffer_unref (buf);
    return GST_FLOW_FLUSHING;
  }
  if (e) {
    buf = gst_buffer_make_writable (buf);
    attach_metas (self, buf, &e->frame);
    g_free (e);
  }
  return gst_pad_push (self->srcpad, buf);
}

/* ------------------------------------------------------------------ KLV */

static void
warn_bad_klv (GstMcvtKlvDec *self, GstBuffer *buf, const gchar *why)
{
  McvtWarningFate fate = mcvt_warning_count (&self->warnings, &self->lock);

  if (fate == MCVT_WARNING_LOG) {
    GST_DEBUG_OBJECT (self, "KLV dropped: %s", why);
    return;
  }
  GST_ELEMENT_WARNING (self, STREAM, DECODE, ("KLV buffer of %" GST_TIME_FORMAT
          " dropped: %s%s", GST_TIME_ARGS (GST_BUFFER_PTS (buf)), why,
          fate == MCVT_WARNING_POST_LAST ? " (further bad KLV buffers are only logged)" : ""),
      (NULL));
}

static GstFlowReturn
gst_mcvt_klv_dec_klv_chain (GstPad *pad, GstObject *parent, GstBuffer *buf)
{
  GstMcvtKlvDec *self = GST_MCVT_KLV_DEC (parent);
  GstMcvtKlvDecEntry *e = g_new0 (GstMcvtKlvDecEntry, 1), *tail;
  gchar *why = NULL;
  GstMapInfo map;

  e->pts = GST_BUFFER_PTS (buf);
  if (!gst_buffer_map (buf, &map, GST_MAP_READ)) {
    why = g_strdup ("cannot map it");
  } else {
    if (!mcvt_klv_read (map.data, map.size, &e->frame, &why))
      g_assert (why);
    gst_buffer_unmap (buf, &map);
  }
  if (!why && !GST_CLOCK_TIME_IS_VALID (e->pts))
    why = g_strdup ("no PTS: no frame can be its own");
  if (why) {
    warn_bad_klv (self, buf, why);
    g_free (why);
    g_free (e);
    gst_buffer_unref (buf);
    return GST_FLOW_OK;
  }
  gst_buffer_unref (buf);

  g_mutex_lock (&self->lock);
  /* A jump back (the board restarted): what waits is the old stream's and
   * would stand before the new one's frames. (Not on DISCONT: after lost
   * packets what waits is still the coming frames'.) */
  tail = g_queue_peek_tail (&self->pending);
  if (tail && e->pts + MATCH_TOLERANCE < tail->pts) {
    GST_DEBUG_OBJECT (self, "KLV of %" GST_TIME_FORMAT " goes back: the %u waiting dropped",
        GST_TIME_ARGS (e->pts), self->pending.length);
    clear_pending (self);
  }
  g_queue_push_tail (&self->pending, e);
  if (self->pending.length > MAX_PENDING)
    g_free (g_queue_pop_head (&self->pending));
  self->klv_stalled = FALSE;
  g_cond_broadcast (&self->cond);
  g_mutex_unlock (&self->lock);
  return GST_FLOW_OK;
}

/* --------------------------------------------------------------- events */

/* The KLV pad's events stay here: the stream downstream is the video's. */
static gboolean
gst_mcvt_klv_dec_klv_event (GstPad *pad, GstObject *parent, GstEvent *event)
{
  GstMcvtKlvDec *self = GST_MCVT_KLV_DEC (parent);

  g_mutex_lock (&self->lock);
  switch (GST_EVENT_TYPE (event)) {
    case GST_EVENT_EOS:
      self->klv_eos = TRUE;
      g_cond_broadcast (&self->cond);
      break;
    case GST_EVENT_FLUSH_STOP:
      clear_pending (self);
      self->klv_eos = FALSE;
      break;
    default:
      break;
  }
  g_mutex_unlock (&self->lock);
  gst_event_unref (event);
  return TRUE;
}

static void
set_video_flushing (GstMcvtKlvDec *self, gboolean flushing)
{
  g_mutex_lock (&self->lock);
  self->video_flushing = flushing;
  g_cond_broadcast (&self->cond);
  g_mutex_unlock (&self->lock);
}

static gboolean
gst_mcvt_klv_dec_video_event (GstPad *pad, GstObject *parent, GstEvent *event)
{
  GstMcvtKlvDec *self = GST_MCVT_KLV_DEC (parent);

  switch (GST_EVENT_TYPE (event)) {
    case GST_EVENT_FLUSH_START:
      set_video_flushing (self, TRUE);
      break;
    case GST_EVENT_FLUSH_STOP:
      set_video_flushing (self, FALSE);
      break;
    case GST_EVENT_CAPS: {
      GstCaps *caps;
      GstStructure *s;

      gst_event_parse_caps (event, &caps);
      s = gst_caps_get_structure (caps, 0);
      self->width = self->height = 0;
      gst_structure_get_int (s, "width", &self->width);
      gst_structure_get_int (s, "height", &self->height);
      break;
    }
    default:
      break;
  }
  return gst_pad_push_event (self->srcpad, event);
}

/* Queries and upstream events go between the video pad and the source
 * pad only, never to the KLV pad. */
static GstIterator *
gst_mcvt_klv_dec_internal_links (GstPad *pad, GstObject *parent)
{
  GstMcvtKlvDec *self = GST_MCVT_KLV_DEC (parent);
  GstPad *other = pad == self->srcpad ? self->video_sink
      : pad == self->video_sink ? self->srcpad : NULL;
  GValue v = G_VALUE_INIT;
  GstIterator *it;

  if (!other)
    return gst_iterator_new_single (GST_TYPE_PAD, NULL);
  g_value_init (&v, GST_TYPE_PAD);
  g_value_set_object (&v, other);
  it = gst_iterator_new_single (GST_TYPE_PAD, &v);
  g_value_unset (&v);
  return it;
}

static GstStateChangeReturn
gst_mcvt_klv_dec_change_state (GstElement *element, GstStateChange transition)
{
  GstMcvtKlvDec *self = GST_MCVT_KLV_DEC (element);
  GstStateChangeReturn ret;

  if (transition == GST_STATE_CHANGE_READY_TO_PAUSED) {
    g_mutex_lock (&self->lock);
    clear_pending (self);
    self->video_flushing = self->klv_eos = self->klv_stalled = FALSE;
    self->warnings = 0;
    self->matched = self->unmatched = 0;
    g_mutex_unlock (&self->lock);
  } else if (transition == GST_STATE_CHANGE_PAUSED_TO_READY) {
    /* a frame waiting for its KLV must not hold the state change */
    set_video_flushing (self, TRUE);
  }
  ret = GST_ELEMENT_CLASS (gst_mcvt_klv_dec_parent_class)->change_state (element, transition);
  if (transition == GST_STATE_CHANGE_PAUSED_TO_READY) {
    g_mutex_lock (&self->lock);
    clear_pending (self);
    g_mutex_unlock (&self->lock);
  }
  return ret;
}

/* ----------------------------------------------------------- properties */

static void
gst_mcvt_klv_dec_set_property (GObject *object, guint prop_id, const GValue *value,
    GParamSpec *pspec)
{
  GstMcvtKlvDec *self = GST_MCVT_KLV_DEC (object);

  switch (prop_id) {
    case PROP_TIMEOUT:
      GST_OBJECT_LOCK (self);
      self->timeout_ms = g_value_get_uint (value);
      GST_OBJECT_UNLOCK (self);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
}

static void
gst_mcvt_klv_dec_get_property (GObject *object, guint prop_id, GValue *value,
    GParamSpec *pspec)
{
  GstMcvtKlvDec *self = GST_MCVT_KLV_DEC (object);

  switch (prop_id) {
    case PROP_TIMEOUT:
      GST_OBJECT_LOCK (self);
      g_value_set_uint (value, self->timeout_ms);
      GST_OBJECT_UNLOCK (self);
      break;
    case PROP_MATCHED:
    case PROP_UNMATCHED:
      g_mutex_lock (&self->lock);
      g_value_set_uint64 (value, prop_id == PROP_MATCHED ? self->matched : self->unmatched);
      g_mutex_unlock (&self->lock);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
}

static void
gst_mcvt_klv_dec_finalize (GObject *object)
{
  GstMcvtKlvDec *self = GST_MCVT_KLV_DEC (object);

  clear_pending (self);
  g_mutex_clear (&self->lock);
  g_cond_clear (&self->cond);
  G_OBJECT_CLASS (gst_mcvt_klv_dec_parent_class)->finalize (object);
}

static void
gst_mcvt_klv_dec_class_init (GstMcvtKlvDecClass *klass)
{
  GObjectClass *gobject_class = G_OBJECT_CLASS (klass);
  GstElementClass *element_class = GST_ELEMENT_CLASS (klass);
  const GParamFlags ro = G_PARAM_READABLE | G_PARAM_STATIC_STRINGS;

  gobject_class->set_property = gst_mcvt_klv_dec_set_property;
  gobject_class->get_property = gst_mcvt_klv_dec_get_property;
  gobject_class->finalize = gst_mcvt_klv_dec_finalize;

  g_object_class_install_property (gobject_class, PROP_TIMEOUT,
      g_param_spec_uint ("timeout", "KLV timeout",
          "How long (ms) a video frame waits for its KLV before it passes without metas; "
          "0: frames never wait. It never waits once KLV of a later frame came or the KLV "
          "stream ended, and after one frame waited in vain the frames after it do not "
          "wait until KLV comes again; may change while playing", 0, 60000, DEFAULT_PROP_TIMEOUT,
          G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING));
  g_object_class_install_property (gobject_class, PROP_MATCHED,
      g_param_spec_uint64 ("matched", "Frames matched",
          "Video frames that got their KLV since the element started", 0, G_MAXUINT64, 0, ro));
  g_object_class_install_property (gobject_class, PROP_UNMATCHED,
      g_param_spec_uint64 ("unmatched", "Frames unmatched",
          "Video frames that passed without KLV since the element started, those "
          "without a PTS included", 0, G_MAXUINT64,
          0, ro));

  gst_element_class_set_static_metadata (element_class, "MCVT track from KLV",
      "Decoder/Metadata/Video",
      "Attaches to each video frame the KLV buffer of its PTS (mcvtklvenc's: ST 0601 "
      "with ST 0903 VMTI and the MCVT local set) as GstMcvtMeta, region-of-interest "
      "meta and a timestamp/x-unix reference timestamp meta (the capture time), for "
      "mcvtoverlay and mcvtresults on the ground. Example: gst-launch-1.0 filesrc "
      "location=ball.ts ! tsdemux name=d d. ! video/x-h264 ! queue ! h264parse ! "
      "avdec_h264 ! k.video d. ! meta/x-klv ! queue ! k.klv mcvtklvdec name=k ! "
      "mcvtresults location=ball-ground.txt ! mcvtoverlay ! videoconvert ! fakesink",
      "The mcvt project");
  gst_element_class_add_static_pad_template (element_class, &video_template);
  gst_element_class_add_static_pad_template (element_class, &klv_template);
  gst_element_class_add_static_pad_template (element_class, &src_template);
  element_class->change_state = GST_DEBUG_FUNCPTR (gst_mcvt_klv_dec_change_state);

  GST_DEBUG_CATEGORY_INIT (gst_mcvt_klv_dec_debug, "mcvtklvdec", 0, "MCVT track from KLV");
}

static GstPad *
new_pad (GstMcvtKlvDec *self, GstStaticPadTemplate *templ)
{
  GstPad *pad = gst_pad_new_from_static_template (templ, templ->name_template);

  gst_pad_set_iterate_internal_links_function (pad,
      GST_DEBUG_FUNCPTR (gst_mcvt_klv_dec_internal_links));
  gst_element_add_pad (GST_ELEMENT (self), pad);
  return pad;
}

static void
gst_mcvt_klv_dec_init (GstMcvtKlvDec *self)
{
  self->timeout_ms = DEFAULT_PROP_TIMEOUT;
  g_mutex_init (&self->lock);
  g_cond_init (&self->cond);
  g_queue_init (&self->pending);

  self->video_sink = new_pad (self, &video_template);
  gst_pad_set_chain_function (self->video_sink,
      GST_DEBUG_FUNCPTR (gst_mcvt_klv_dec_video_chain));
  gst_pad_set_event_function (self->video_sink,
      GST_DEBUG_FUNCPTR (gst_mcvt_klv_dec_video_event));
  /* The video passes through: caps and allocation are downstream's. */
  GST_PAD_SET_PROXY_CAPS (self->video_sink);
  GST_PAD_SET_PROXY_ALLOCATION (self->video_sink);

  self->klv_sink = new_pad (self, &klv_template);
  gst_pad_set_chain_function (self->klv_sink, GST_DEBUG_FUNCPTR (gst_mcvt_klv_dec_klv_chain));
  gst_pad_set_event_function (self->klv_sink, GST_DEBUG_FUNCPTR (gst_mcvt_klv_dec_klv_event));

  self->srcpad = new_pad (self, &src_template);
  GST_PAD_SET_PROXY_CAPS (self->srcpad);
  GST_PAD_SET_PROXY_ALLOCATION (self->srcpad);
}
