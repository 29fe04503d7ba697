/**
 * SECTION:element-mcvttrack
 * @title: mcvttrack
 *
 * Follows one target through the video with libmcvt: correlation filters on
 * fHOG, grayscale and Color-Names cues, fused, and judged per frame by the
 * ISLR gate (the Siamese verifier stays off for now). The frame is read in
 * place, in its own format, and never changed: every frame of a track
 * leaves with a #GstMcvtMeta (the whole per-frame state) and a
 * #GstVideoRegionOfInterestMeta of roi_type "mcvt" whose id is the track id.
 * Built against GStreamer >= 1.24 with its analytics library (the analytics
 * build option), such a frame also carries a #GstAnalyticsRelationMeta: an
 * object-detection mtd (the ROI meta's box, type "mcvt", the confidence)
 * related to a tracking mtd (the track id, first seen at the PTS of the
 * frame the track started on, last seen at this frame's, lost when the
 * state is).
 *
 * The track starts, or starts again, on the next frame after any of: the
 * init-box property is set; the "init" action signal; a serialized custom
 * downstream event "mcvt-init" with double fields x, y, w, h (and
 * optionally a uint track-id naming the track it is for), sent into the
 * element's sink pad or with gst_element_send_event() on the element (one
 * sent to a pipeline reaches it only through sources that push, not
 * through filesrc ! decodebin, docs/plugins.md); a region-of-interest meta
 * of roi_type init-roi-type arrives on a buffer and init-roi-policy accepts
 * it: by default (on-disagreement) when there is no track, when the last
 * frame was doubtful or lost, or when the meta's intersection over union
 * with the track's box is below init-roi-iou. The "cancel" action signal,
 * or setting init-box to NULL or "" while tracking, stops the track on the
 * next frame: the frames pass untracked, without metas, as before any init.
 * A flush or a state change to READY drops the track; init-box, when set,
 * then starts it again on the next frame.
 *
 * Element messages: "mcvt-state" (state, track-id, frame, pts, confidence,
 * box) when the state changes, not on every frame; "mcvt-init" (track-id,
 * frame, pts, box, source: property, signal, event, roi-meta or resize)
 * on every frame a track (re)starts on; "mcvt-cancel" (the same fields, box
 * the track's last) on the frame a cancel stops it.
 *
 * With response-map, every frame tracked after the first of a track also
 * carries a #GstMcvtResponseMeta: the fused response map, centred and at
 * most 64 x 64, for mcvtoverlay's show-response.
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 videotestsrc num-buffers=60 pattern=ball ! video/x-raw,width=320,height=240,framerate=120/1 ! mcvttrack init-box=135,95,50,50 track-id=1 ! fakesink
 * ]|
 * Follows the test pattern's ball from the box it starts in (120 frames/s keep
 * its steps small).
 */
#include "gstmcvttrack.h"

#include <math.h>

#include "mcvtbox.h"
#include "mcvtimage.h"
#include "mcvtinit.h"
#include "mcvtresponse.h"
#include "mcvtstate.h"
#include "mcvtprops.h"

GST_DEBUG_CATEGORY_STATIC (gst_mcvt_track_debug);
#define GST_CAT_DEFAULT gst_mcvt_track_debug

/* init-box, track-id, cues, colornames-location, init-roi-type,
 * init-roi-policy, init-roi-iou: their specs and defaults are shared with
 * mcvtfeatures (mcvtprops.c), but for the cues: the filters alone fuse all
 * three (the bits of GstMcvtCues are McvtCue's, mcvtstate.c checks). */
#define DEFAULT_CUES ((GstMcvtCues) MCVT_CUES_ALL)
#define DEFAULT_PROP_LOST_AFTER 10
#define DEFAULT_PROP_RESPONSE_MAP MCVT_RESPONSE_MAP_DEFAULT

enum {
  PROP_0,
  /* mcvtprops.h's seven, in its order */
  PROP_INIT_BOX,
  PROP_TRACK_ID,
  PROP_CUES,
  PROP_COLORNAMES_LOCATION,
  PROP_INIT_ROI_TYPE,
  PROP_INIT_ROI_POLICY,
  PROP_INIT_ROI_IOU,
  PROP_LOST_AFTER,
  PROP_LOST_ROI,
  PROP_GATE_G1,
  PROP_GATE_G2,
  PROP_GATE_G3,
  PROP_RESPONSE_MAP,
};

enum {
  SIGNAL_INIT,
  SIGNAL_CANCEL,
  LAST_SIGNAL,
};

static guint gst_mcvt_track_signals[LAST_SIGNAL];

G_DEFINE_TYPE (GstMcvtTrack, gst_mcvt_track, GST_TYPE_VIDEO_FILTER);
GST_ELEMENT_REGISTER_DEFINE (mcvttrack, "mcvttrack", GST_RANK_NONE, GST_TYPE_MCVT_TRACK);

/* ------------------------------------------------------- init routes */

/* The "init" action signal. */
static gboolean
gst_mcvt_track_init_action (GstMcvtTrack *self, gdouble x, gdouble y, gdouble w,
    gdouble h)
{
  return mcvt_init_routes_signal (GST_VIDEO_FILTER (self), &self->props.routes, x, y, w, h);
}

/* The "cancel" action signal. */
static void
gst_mcvt_track_cancel_action (GstMcvtTrack *self)
{
  mcvt_init_routes_cancel (GST_OBJECT (self), &self->props.routes);
}

/* Forgets the track; init-box, when set, starts it again on the next frame. */
static void
reset_track (GstMcvtTrack *self)
{
  self->tracking = FALSE;
  self->frame = 0;
  self->state_run = (McvtStateRun) { 0 };
  self->posted_state = GST_MCVT_STATE_NOT_INITIALISED;
  mcvt_init_routes_reset (GST_OBJECT (self), &self->props.routes);
}

/* --------------------------------------------------------------- frame */

static GstFlowReturn
start_track (GstMcvtTrack *self, GstBuffer *buf, const McvtImage *image,
    McvtInitRequest *init, guint track_id, GstMcvtMeta *meta)
{
  McvtError error = { 0 };

  if (!mcvt_init_request_fit (GST_ELEMENT (self), init, image->width, image->height)) {
    self->tracking = FALSE;
    return GST_FLOW_OK;
  }
  McvtBox box = { init->box.x, init->box.y, init->box.width, init->box.height };
  if (mcvt_tracker_init (self->tracker, image, &box, &error) != MCVT_OK) {
    GST_ELEMENT_WARNING (self, STREAM, FAILED, ("Cannot start the track on %s", init->text),
        ("%s", error.message));
    self->tracking = FALSE;
    return GST_FLOW_OK;
  }
  GST_DEBUG_OBJECT (self, "track starts on %s", init->text);
  self->tracking = TRUE;
  mcvt_state_fill_init (meta, &init->box, &self->state_run);
  mcvt_init_post_started (GST_ELEMENT (self), init, track_id, self->frame,
      GST_BUFFER_PTS (buf));
  return GST_FLOW_OK;
}

/* A cancel: the frame and the next ones pass untracked, as before any init. */
static void
cancel_track (GstMcvtTrack *self, GstBuffer *buf, const McvtInitRequest *cancel,
    guint track_id)
{
  if (!self->tracking)
    return;
  GST_DEBUG_OBJECT (self, "track cancelled");
  self->tracking = FALSE;
  mcvt_init_post_cancelled (GST_ELEMENT (self), cancel, track_id, self->frame,
      GST_BUFFER_PTS (buf), &self->last_box);
}

static GstFlowReturn
continue_track (GstMcvtTrack *self, const McvtImage *image, guint lost_after,
    GstMcvtMeta *meta)
{
  McvtError error = { 0 };
  McvtResult result;

  if (mcvt_tracker_track (self->tracker, image, &result, &error) != MCVT_OK) {
    GST_ELEMENT_ERROR (self, STREAM, FAILED, ("Tracking failed on frame %" G_GUINT64_FORMAT,
            self->frame), ("%s", error.message));
    return GST_FLOW_ERROR;
  }
  mcvt_state_fill_tracked (meta, &result, mcvt_tracker_get_params (self->tracker),
      &self->state_run, lost_after);
  return GST_FLOW_OK;
}

static GstFlowReturn
gst_mcvt_track_transform_frame_ip (GstVideoFilter *filter, GstVideoFrame *frame)
{
  GstMcvtTrack *self = GST_MCVT_TRACK (filter);
  GstBuffer *buf = frame->buffer;
  McvtInitRequest init;
  McvtInitTrack track;
  GstMcvtMeta tmp;
  McvtImage image;
  GstFlowReturn ret = GST_FLOW_OK;
  guint track_id, lost_after;
  gboolean restart, response_map, lost_roi;

  if (!mcvt_image_from_video_frame_or_error (GST_ELEMENT (self), &image, frame))
    return GST_FLOW_NOT_NEGOTIATED;
  GST_OBJECT_LOCK (self);
  track_id = self->props.track_id;
  lost_after = self->lost_after;
  lost_roi = self->lost_roi;
  response_map = self->response_map;
  GST_OBJECT_UNLOCK (self);

  /* The last frame's state is the one last posted. */
  track = (McvtInitTrack) { self->posted_state, self->last_box };
  restart = mcvt_init_routes_take (GST_OBJECT (self), &self->props.routes, buf, &track,
      &init);
  if (restart && init.cancel) {
    cancel_track (self, buf, &init, track_id);
    restart = FALSE;
  }
  if (!restart && self->tracking && (image.width != self->track_width
          || image.height != self->track_height)) {
    mcvt_init_after_resize (GST_ELEMENT (self), &self->last_box, self->track_width,
        self->track_height, image.width, image.height, &init);
    restart = TRUE;
  }

  /* The result goes into a meta on the stack first: nothing is attached to
   * a frame the track does not cover. */
  gst_mcvt_meta_clear (&tmp);
  if (restart)
    ret = start_track (self, buf, &image, &init, track_id, &tmp);
  else if (self->tracking)
    ret = continue_track (self, &image, lost_after, &tmp);
  mcvt_init_request_clear (&init);
  if (ret != GST_FLOW_OK)
    return ret;

  if (self->tracking) {
    self->track_width = image.width;
    self->track_height = image.height;
    self->last_box = tmp.box;
    tmp.track_id = track_id;
    tmp.frame = self->frame;
    mcvt_state_attach (GST_ELEMENT (self), buf, &tmp, image.width, image.height, lost_roi,
        &self->state_run);
    /* On the frame a track starts on the tracker has no fused map yet, and
     * nothing is attached. */
    if (response_map)
      mcvt_response_attach (buf, track_id, self->tracker);
  }
  mcvt_state_post (GST_ELEMENT (self), &self->posted_state,
      self->tracking ? tmp.state : GST_MCVT_STATE_NOT_INITIALISED, track_id, self->frame,
      GST_BUFFER_PTS (buf), tmp.confidence, &tmp.box);
  self->frame++;
  return GST_FLOW_OK;
}

/* ------------------------------------------------------ events, states */

static gboolean
gst_mcvt_track_sink_event (GstBaseTransform *trans, GstEvent *event)
{
  GstMcvtTrack *self = GST_MCVT_TRACK (trans);

  switch (GST_EVENT_TYPE (event)) {
    case GST_EVENT_CUSTOM_DOWNSTREAM:
      if (gst_event_has_name (event, "mcvt-init"))
        mcvt_init_routes_event (GST_OBJECT (self), &self->props.routes, &self->props.track_id,
            gst_event_get_structure (event));
      break;
    case GST_EVENT_FLUSH_STOP:
      reset_track (self);
      break;
    default:
      break;
  }
  /* Passed on: trackers further down may be waiting for their own. */
  return GST_BASE_TRANSFORM_CLASS (gst_mcvt_track_parent_class)->sink_event (trans, event);
}

static gboolean
gst_mcvt_track_start (GstBaseTransform *trans)
{
  GstMcvtTrack *self = GST_MCVT_TRACK (trans);
  McvtParams params;
  McvtError error = { 0 };

  mcvt_params_init (&params);
  GST_OBJECT_LOCK (self);
  params.cues = self->props.cues;
  params.gate_g1 = self->gate[0];
  params.gate_g2 = self->gate[1];
  params.gate_g3 = self->gate[2];
  /* The tracker copies the path: the lock covers its only use. */
  params.colornames_path = self->props.colornames_location;
  self->tracker = mcvt_tracker_new (&params, &error);
  GST_OBJECT_UNLOCK (self);
  if (!self->tracker) {
    /* The library's message names the file it could not read. */
    GST_ELEMENT_ERROR (self, RESOURCE, OPEN_READ, ("Cannot create the tracker: %s",
            error.message), (NULL));
    return FALSE;
  }
  reset_track (self);
  return TRUE;
}

static gboolean
gst_mcvt_track_stop (GstBaseTransform *trans)
{
  GstMcvtTrack *self = GST_MCVT_TRACK (trans);

  mcvt_tracker_free (self->tracker);
  self->tracker = NULL;
  reset_track (self);
  return TRUE;
}

/* ---------------------------------------------------------- properties */

static void
gst_mcvt_track_set_property (GObject *object, guint prop_id, const GValue *value,
    GParamSpec *pspec)
{
  GstMcvtTrack *self = GST_MCVT_TRACK (object);

  if (!mcvt_props_settable (GST_ELEMENT (self), pspec))
    return;
  GST_OBJECT_LOCK (self);
  switch (prop_id) {
    case PROP_LOST_AFTER:
      self->lost_after = g_value_get_uint (value);
      break;
    case PROP_LOST_ROI:
      self->lost_roi = g_value_get_boolean (value);
      break;
    case PROP_GATE_G1:
    case PROP_GATE_G2:
    case PROP_GATE_G3:
      self->gate[prop_id - PROP_GATE_G1] = g_value_get_double (value);
      break;
    case PROP_RESPONSE_MAP:
      self->response_map = g_value_get_boolean (value);
      break;
    default:
      /* init-box, track-id, cues, colornames-location, init-roi-* */
      if (!mcvt_track_props_set (&self->props, PROP_INIT_BOX, prop_id, value))
        G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK (self);
}

static void
gst_mcvt_track_get_property (GObject *object, guint prop_id, GValue *value,
    GParamSpec *pspec)
{
  GstMcvtTrack *self = GST_MCVT_TRACK (object);

  GST_OBJECT_LOCK (self);
  switch (prop_id) {
    case PROP_LOST_AFTER:
      g_value_set_uint (value, self->lost_after);
      break;
    case PROP_LOST_ROI:
      g_value_set_boolean (value, self->lost_roi);
      break;
    case PROP_GATE_G1:
    case PROP_GATE_G2:
    case PROP_GATE_G3:
      g_value_set_double (value, self->gate[prop_id - PROP_GATE_G1]);
      break;
    case PROP_RESPONSE_MAP:
      g_value_set_boolean (value, self->response_map);
      break;
    default:
      /* init-box, track-id, cues, colornames-location, init-roi-* */
      if (!mcvt_track_props_get (&self->props, PROP_INIT_BOX, prop_id, value))
        G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK (self);
}

static void
gst_mcvt_track_finalize (GObject *object)
{
  GstMcvtTrack *self = GST_MCVT_TRACK (object);

  mcvt_tracker_free (self->tracker);
  mcvt_track_props_clear (&self->props);
  G_OBJECT_CLASS (gst_mcvt_track_parent_class)->finalize (object);
}

static void
gst_mcvt_track_class_init (GstMcvtTrackClass *klass)
{
  GObjectClass *gobject_class = G_OBJECT_CLASS (klass);
  GstElementClass *element_class = GST_ELEMENT_CLASS (klass);
  GstBaseTransformClass *trans_class = GST_BASE_TRANSFORM_CLASS (klass);
  GstVideoFilterClass *filter_class = GST_VIDEO_FILTER_CLASS (klass);
  const GParamFlags rw = G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS;

  gobject_class->set_property = gst_mcvt_track_set_property;
  gobject_class->get_property = gst_mcvt_track_get_property;
  gobject_class->finalize = gst_mcvt_track_finalize;

  mcvt_track_props_install (gobject_class, PROP_INIT_BOX, DEFAULT_CUES);
  g_object_class_install_property (gobject_class, PROP_LOST_AFTER,
      g_param_spec_uint ("lost-after", "Lost after",
          "The state becomes lost on this many doubtful frames in a row (0: never)",
          0, G_MAXUINT, DEFAULT_PROP_LOST_AFTER, rw | GST_PARAM_MUTABLE_PLAYING));
  g_object_class_install_property (gobject_class, PROP_LOST_ROI, mcvt_state_param_lost_roi ());
  for (guint i = 0; i < 3; i++)
    g_object_class_install_property (gobject_class, PROP_GATE_G1 + i, mcvt_state_param_gate (i));
  g_object_class_install_property (gobject_class, PROP_RESPONSE_MAP,
      mcvt_response_param_response_map ());

  /**
   * GstMcvtTrack::init:
   * @self: the element
   * @x, @y, @w, @h: the box in frame pixels
   *
   * Starts the track again on the box, on the next frame (cut to the frame
   * when it is partly outside). Returns FALSE when the box has a non-finite
   * coordinate or no area (the next frame then posts a warning and passes
   * untracked) or, once the caps are set, when less than half of it is
   * inside the frame (it is then not taken: the track goes on).
   */
  gst_mcvt_track_signals[SIGNAL_INIT] = mcvt_init_signal_new (G_TYPE_FROM_CLASS (klass),
      G_CALLBACK (gst_mcvt_track_init_action));
  /**
   * GstMcvtTrack::cancel:
   * @self: the element
   *
   * Stops the track on the next frame, which passes untracked (no metas),
   * as do the following ones until a new box is given; posts "mcvt-cancel".
   * init-box, if still set, starts it again after a flush or a restart.
   */
  gst_mcvt_track_signals[SIGNAL_CANCEL] = mcvt_init_cancel_signal_new (G_TYPE_FROM_CLASS
      (klass), G_CALLBACK (gst_mcvt_track_cancel_action));

  gst_element_class_set_static_metadata (element_class, "MCVT tracker",
      "Filter/Analyzer/Video",
      "Tracks one object with libmcvt (fHOG, gray and Color-Names correlation filters "
      "and the ISLR gate) and attaches GstMcvtMeta and region-of-interest meta (and "
      "GstAnalytics relation meta when built with GStreamer >= 1.24). "
      "Example: gst-launch-1.0 videotestsrc num-buffers=60 pattern=ball ! "
      "video/x-raw,width=320,height=240,framerate=120/1 ! mcvttrack "
      "init-box=135,95,50,50 track-id=1 ! fakesink",
      "The mcvt project");
  mcvt_image_reader_class_init (trans_class, TRUE);

  trans_class->start = GST_DEBUG_FUNCPTR (gst_mcvt_track_start);
  trans_class->stop = GST_DEBUG_FUNCPTR (gst_mcvt_track_stop);
  trans_class->sink_event = GST_DEBUG_FUNCPTR (gst_mcvt_track_sink_event);
  filter_class->transform_frame_ip = GST_DEBUG_FUNCPTR (gst_mcvt_track_transform_frame_ip);

  gst_type_mark_as_plugin_api (GST_TYPE_MCVT_CUES, 0);
  gst_type_mark_as_plugin_api (GST_TYPE_MCVT_STATE, 0);
  gst_type_mark_as_plugin_api (GST_TYPE_MCVT_INIT_ROI_POLICY, 0);
  gst_type_mark_as_plugin_api (GST_TYPE_MCVT_INIT_SOURCE, 0);
  GST_DEBUG_CATEGORY_INIT (gst_mcvt_track_debug, "mcvttrack", 0, "MCVT tracker");
}

static void
gst_mcvt_track_init (GstMcvtTrack *self)
{
  /* A dropped frame would be a frame missing from the track and from the
   * results: keep them all, late or not. */
  mcvt_image_reader_init (GST_BASE_TRANSFORM (self));
  mcvt_track_props_init (&self->props, DEFAULT_CUES);
  self->lost_after = DEFAULT_PROP_LOST_AFTER;
  self->lost_roi = TRUE;
  mcvt_state_default_gate (self->gate);
  self->response_map = DEFAULT_PROP_RESPONSE_MAP;
  self->posted_state = GST_MCVT_STATE_NOT_INITIALISED;
}
