/**
 * SECTION:element-mcvtfeatures
 * @title: mcvtfeatures
 *
 * The first of the MCVT stage elements (docs/architecture.md): it owns the
 * track's shared context (the libmcvt tracker, made when the element starts)
 * and, per frame, either starts the track or samples the search patch and
 * computes the cues' features (mcvt_tracker_extract). Every buffer leaves
 * with a stage meta that carries the context to mcvtcftrack, mcvtfusion,
 * mcvtgate, mcvtverify and mcvtupdate, which must follow it in that order on
 * the same thread (mcvtverify behind a tee and a queue). mcvtbin holds the
 * whole chain.
 *
 * The track starts, or starts again, on the next frame exactly as with
 * mcvttrack: the init-box property, a region-of-interest meta of roi_type
 * init-roi-type that init-roi-policy accepts, the "init" action signal, or a
 * serialized custom downstream event "mcvt-init" (double fields x, y, w, h,
 * optionally a uint track-id); and it stops on the "cancel" action signal
 * or when init-box is set to NULL or "". This element posts "mcvt-init" on
 * each frame a track starts on and "mcvt-cancel" on the one a cancel stops
 * it on; mcvtupdate posts "mcvt-state". init-roi-policy judges a meta
 * against the state mcvtupdate reported on the frame before and its box. A
 * flush or a state change to READY drops the track.
 *
 * tau1, tau2, hidden-score, lost-check-interval and network-interval are
 * here because the tracker decides with them when to ask the verifier and
 * what its verdicts do (mcvt_tracker_finish, mcvt_tracker_gate). The gate's thresholds are
 * mcvtgate's properties: this element asks the stages downstream for them
 * (a custom "mcvt-params" query) when it starts, before it makes the tracker.
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 videotestsrc num-buffers=60 pattern=ball ! video/x-raw,width=320,height=240,framerate=120/1 ! mcvtfeatures init-box=135,95,50,50 track-id=1 ! mcvtcftrack ! mcvtfusion ! mcvtgate ! tee name=t ! queue ! mcvtverify ! fakesink t. ! mcvtupdate mode=sync ! fakesink
 * ]|
 * Follows the test pattern's ball through the five stages, the verifier on
 * its own branch, the main branch waiting for its verdicts.
 */
#include "gstmcvtfeatures.h"

#include "mcvtimage.h"
#include "mcvtprops.h"

GST_DEBUG_CATEGORY_STATIC (gst_mcvt_features_debug);
#define GST_CAT_DEFAULT gst_mcvt_features_debug

/* init-box, track-id, cues, colornames-location, init-roi-type,
 * init-roi-policy, init-roi-iou: specs and defaults shared with mcvttrack
 * (mcvtprops.c); tau1, tau2, hidden-score,
 * lost-check-interval and network-interval default to the library's values
 * (mcvt_params_init); the cues to the library's for the filters beside the
 * network (the bits of GstMcvtCues are McvtCue's, mcvtstate.c checks). */
#define DEFAULT_CUES ((GstMcvtCues) MCVT_CUES_WITH_NETWORK)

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
  PROP_TAU1,
  PROP_TAU2,
  PROP_HIDDEN_SCORE,
  PROP_LOST_CHECK_INTERVAL,
  PROP_NETWORK_INTERVAL,
};

enum {
  SIGNAL_INIT,
  SIGNAL_CANCEL,
  LAST_SIGNAL,
};

static guint gst_mcvt_features_signals[LAST_SIGNAL];

G_DEFINE_TYPE (GstMcvtFeatures, gst_mcvt_features, GST_TYPE_VIDEO_FILTER);
GST_ELEMENT_REGISTER_DEFINE (mcvtfeatures, "mcvtfeatures", GST_RANK_NONE,
    GST_TYPE_MCVT_FEATURES);

/* ------------------------------------------------------- init routes */

static gboolean
gst_mcvt_features_init_action (GstMcvtFeatures *self, gdouble x, gdouble y, gdouble w,
    gdouble h)
{
  return mcvt_init_routes_signal (GST_VIDEO_FILTER (self), &self->props.routes, x, y, w, h);
}

static void
gst_mcvt_features_cancel_action (GstMcvtFeatures *self)
{
  mcvt_init_routes_cancel (GST_OBJECT (self), &self->props.routes);
}

/* Forgets the track; init-box, when set, starts it again on the next frame. */
static void
reset_track (GstMcvtFeatures *self)
{
  self->tracking = FALSE;
  self->frame = 0;
  if (self->ctx) {
    g_mutex_lock (&self->ctx->lock);
    gst_mcvt_context_reset (self->ctx);
    g_mutex_unlock (&self->ctx->lock);
  }
  mcvt_init_routes_reset (GST_OBJECT (self), &self->props.routes);
}

/* --------------------------------------------------------------- frame */

/* Call with the context locked. FALSE when the library refuses the box
 * (warned; the frame passes untracked). */
static gboolean
start_track (GstMcvtFeatures *self, GstVideoFrame *frame, const McvtImage *image,
    McvtInitRequest *init)
{
  McvtError error = { 0 };

  if (!mcvt_init_request_fit (GST_ELEMENT (self), init, image->width, image->height))
    return FALSE;
  McvtBox box = { init->box.x, init->box.y, init->box.width, init->box.height };
  if (mcvt_tracker_init (self->ctx->tracker, image, &box, &error) != MCVT_OK) {
    GST_ELEMENT_WARNING (self, STREAM, FAILED, ("Cannot start the track on %s", init->text),
        ("%s", error.message));
    return FALSE;
  }
  GST_DEBUG_OBJECT (self, "track starts on %s", init->text);
  self->ctx->result.box = self->ctx->result.predicted = box;
  return TRUE;
}

/* Call with the context locked: what the frame is to the track, after
 * starting it, stopping it (*@cancelled, with the track's last box in
 * @last) or extracting its features. */
static GstFlowReturn
run_frame (GstMcvtFeatures *self, GstVideoFrame *frame, const McvtImage *image,
    McvtInitRequest *init, gboolean restart, McvtFrameKind *kind,
    gboolean *cancelled, GstMcvtBox *last)
{
  GstMcvtContext *ctx = self->ctx;
  McvtError error = { 0 };

  *kind = MCVT_FRAME_UNTRACKED;
  *cancelled = FALSE;
  if (restart && init->cancel) {
    if (self->tracking) {
      GST_DEBUG_OBJECT (self, "track cancelled");
      *last = (GstMcvtBox) { ctx->result.box.x, ctx->result.box.y, ctx->result.box.width,
        ctx->result.box.height };
      /* A new epoch: verdicts still coming for the old track are dropped. */
      gst_mcvt_context_reset (ctx);
      self->tracking = FALSE;
      *cancelled = TRUE;
    }
  } else if (restart) {
    self->tracking = start_track (self, frame, image, init);
    if (self->tracking)
      *kind = MCVT_FRAME_INIT;
  } else if (self->tracking) {
    if (mcvt_tracker_extract (ctx->tracker, image, &ctx->result, &error) != MCVT_OK) {
      GST_ELEMENT_ERROR (self, STREAM, FAILED, ("Tracking failed on frame %" G_GUINT64_FORMAT,
              self->frame), ("%s", error.message));
      return GST_FLOW_ERROR;
    }
    *kind = MCVT_FRAME_TRACKED;
  }
  ctx->stage = *kind == MCVT_FRAME_INIT ? MCVT_STAGE_INITIALISED
      : *kind == MCVT_FRAME_TRACKED ? MCVT_STAGE_EXTRACTED : MCVT_STAGE_UNTRACKED;
  if (*kind == MCVT_FRAME_INIT)
    gst_mcvt_context_start_track (ctx, &frame->info, &ctx->result.box);
  ctx->frame = self->frame;
  ctx->thread = g_thread_self ();
  return GST_FLOW_OK;
}

/* Call with the context locked: mcvtupdate must have finished the last
 * frame before this one touches the tracker. */
static gboolean
check_idle (GstMcvtFeatures *self)
{
  if (self->ctx->stage == MCVT_STAGE_IDLE)
    return TRUE;
  GST_ELEMENT_ERROR (self, STREAM, FAILED, ("MCVT stages out of order"),
      ("frame %" G_GUINT64_FORMAT " arrived while frame %" G_GUINT64_FORMAT " is at stage %s: "
          "mcvtupdate must finish each frame before the next one reaches mcvtfeatures (all "
          "stages on one thread, no queue between them)", self->frame, self->ctx->frame,
          mcvt_stage_name (self->ctx->stage)));
  return FALSE;
}

/* The track as mcvtupdate left it on the last frame, for init-roi-policy. */
static McvtInitTrack
last_track (GstMcvtFeatures *self)
{
  const McvtBox *b = &self->ctx->result.box;
  McvtInitTrack track;

  g_mutex_lock (&self->ctx->lock);
  track = (McvtInitTrack) { self->tracking ? self->ctx->reported
        : GST_MCVT_STATE_NOT_INITIALISED, { b->x, b->y, b->width, b->height } };
  g_mutex_unlock (&self->ctx->lock);
  return track;
}

static gboolean
take_request (GstMcvtFeatures *self, GstBuffer *buf, const McvtImage *image,
    McvtInitRequest *init)
{
  McvtInitTrack track = last_track (self);
  GstMcvtBox last;

  if (mcvt_init_routes_take (GST_OBJECT (self), &self->props.routes, buf, &track, init))
    return TRUE;
  if (!self->tracking || (image->width == self->track_width
          && image->height == self->track_height))
    return FALSE;
  g_mutex_lock (&self->ctx->lock);
  last = (GstMcvtBox) { self->ctx->result.box.x, self->ctx->result.box.y,
    self->ctx->result.box.width, self->ctx->result.box.height };
  g_mutex_unlock (&self->ctx->lock);
  mcvt_init_after_resize (GST_ELEMENT (self), &last, self->track_width, self->track_height,
      image->width, image->height, init);
  return TRUE;
}

static GstFlowReturn
gst_mcvt_features_transform_frame_ip (GstVideoFilter *filter, GstVideoFrame *frame)
{
  GstMcvtFeatures *self = GST_MCVT_FEATURES (filter);
  GstMcvtContext *ctx = self->ctx;
  GstBuffer *buf = frame->buffer;
  McvtInitRequest init;
  McvtFrameKind kind = MCVT_FRAME_UNTRACKED;
  GstMcvtStageMeta *meta;
  McvtImage image;
  GstFlowReturn ret;
  GstMcvtBox last;
  gboolean restart, cancelled = FALSE;
  guint track_id = 0;

  if (!mcvt_image_from_video_frame_or_error (GST_ELEMENT (self), &image, frame))
    return GST_FLOW_NOT_NEGOTIATED;
  restart = take_request (self, buf, &image, &init);

  g_mutex_lock (&ctx->lock);
  ret = check_idle (self) ? run_frame (self, frame, &image, &init, restart, &kind,
      &cancelled, &last) : GST_FLOW_ERROR;
  if (ret == GST_FLOW_OK) {
    meta = gst_buffer_add_mcvt_stage_meta (buf, ctx);
    meta->epoch = ctx->epoch;
    meta->frame = self->frame;
    GST_OBJECT_LOCK (self);
    meta->track_id = track_id = self->props.track_id;
    GST_OBJECT_UNLOCK (self);
    meta->kind = kind;
    meta->box = ctx->result.box;
    /* The verifier takes its target from this frame when it sees it, or
     * from the context when its queue dropped it. The reference is taken
     * after the meta is added (a buffer someone else holds is read-only)
     * and dropped when the track ends. */
    if (kind == MCVT_FRAME_INIT)
      gst_buffer_replace (&ctx->init_buffer, buf);
  }
  g_mutex_unlock (&ctx->lock);
  /* Posted without the context's lock: a synchronous bus handler may call
   * back into the stages. */
  if (ret == GST_FLOW_OK && kind == MCVT_FRAME_INIT)
    mcvt_init_post_started (GST_ELEMENT (self), &init, track_id, self->frame,
        GST_BUFFER_PTS (buf));
  else if (ret == GST_FLOW_OK && cancelled)
    mcvt_init_post_cancelled (GST_ELEMENT (self), &init, track_id, self->frame,
        GST_BUFFER_PTS (buf), &last);
  mcvt_init_request_clear (&init);
  if (ret != GST_FLOW_OK)
    return ret;
  if (self->tracking) {
    self->track_width = image.width;
    self->track_height = image.height;
  }
  self->frame++;
  return GST_FLOW_OK;
}

/* ------------------------------------------------------ events, states */

static gboolean
gst_mcvt_features_sink_event (GstBaseTransform *trans, GstEvent *event)
{
  GstMcvtFeatures *self = GST_MCVT_FEATURES (trans);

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
  return GST_BASE_TRANSFORM_CLASS (gst_mcvt_features_parent_class)->sink_event (trans, event);
}

/* The gate's thresholds are mcvtgate's properties; the tracker reads them
 * when it is made, so ask the stages downstream now (mcvtgate answers; the
 * library's defaults stay when no stage does). */
static void
query_stage_params (GstMcvtFeatures *self, McvtParams *params)
{
  GstQuery *query = gst_query_new_custom (GST_QUERY_CUSTOM,
      gst_structure_new_empty ("mcvt-params"));
  const GstStructure *s;

  if (gst_pad_peer_query (GST_BASE_TRANSFORM_SRC_PAD (self), query)) {
    s = gst_query_get_structure (query);
    gst_structure_get_double (s, "gate-g1", &params->gate_g1);
    gst_structure_get_double (s, "gate-g2", &params->gate_g2);
    gst_structure_get_double (s, "gate-g3", &params->gate_g3);
    GST_DEBUG_OBJECT (self, "stage parameters %" GST_PTR_FORMAT, s);
  } else {
    GST_INFO_OBJECT (self, "no stage answered the mcvt-params query: the library's gate");
  }
  gst_query_unref (query);
}

static gboolean
gst_mcvt_features_start (GstBaseTransform *trans)
{
  GstMcvtFeatures *self = GST_MCVT_FEATURES (trans);
  McvtParams params;
  McvtError error = { 0 };

  mcvt_params_init (&params);
  params.verify = MCVT_VERIFY_GATED;
  params.external_verifier = 1;
  query_stage_params (self, &params);
  GST_OBJECT_LOCK (self);
  params.cues = self->props.cues;
  params.tau1 = self->tau1;
  params.tau2 = self->tau2;
  params.hidden_score = self->hidden_score;
  params.lost_check_interval = self->lost_check_interval;
  params.network_interval = self->network_interval;
  /* The tracker copies the path: the lock covers its only use. */
  params.colornames_path = self->props.colornames_location;
  self->ctx = gst_mcvt_context_new (&params, &error);
  GST_OBJECT_UNLOCK (self);
  if (!self->ctx) {
    /* The library's message names the file it could not read. */
    GST_ELEMENT_ERROR (self, RESOURCE, OPEN_READ, ("Cannot create the tracker: %s",
            error.message), (NULL));
    return FALSE;
  }
  reset_track (self);
  return TRUE;
}

static gboolean
gst_mcvt_features_stop (GstBaseTransform *trans)
{
  GstMcvtFeatures *self = GST_MCVT_FEATURES (trans);

  /* The reset drops the context's reference to the init frame, whose stage
   * meta refers back to the context. */
  reset_track (self);
  g_clear_pointer (&self->ctx, gst_mcvt_context_unref);
  return TRUE;
}

/* ---------------------------------------------------------- properties */

static void
gst_mcvt_features_set_property (GObject *object, guint prop_id, const GValue *value,
    GParamSpec *pspec)
{
  GstMcvtFeatures *self = GST_MCVT_FEATURES (object);

  if (!mcvt_props_settable (GST_ELEMENT (self), pspec))
    return;
  GST_OBJECT_LOCK (self);
  switch (prop_id) {
    case PROP_TAU1:
      self->tau1 = g_value_get_double (value);
      break;
    case PROP_TAU2:
      self->tau2 = g_value_get_double (value);
      break;
    case PROP_HIDDEN_SCORE:
      self->hidden_score = g_value_get_double (value);
      break;
    case PROP_LOST_CHECK_INTERVAL:
      self->lost_check_interval = g_value_get_uint (value);
      break;
    case PROP_NETWORK_INTERVAL:
      self->network_interval = g_value_get_uint (value);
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
gst_mcvt_features_get_property (GObject *object, guint prop_id, GValue *value,
    GParamSpec *pspec)
{
  GstMcvtFeatures *self = GST_MCVT_FEATURES (object);

  GST_OBJECT_LOCK (self);
  switch (prop_id) {
    case PROP_TAU1:
      g_value_set_double (value, self->tau1);
      break;
    case PROP_TAU2:
      g_value_set_double (value, self->tau2);
      break;
    case PROP_HIDDEN_SCORE:
      g_value_set_double (value, self->hidden_score);
      break;
    case PROP_LOST_CHECK_INTERVAL:
      g_value_set_uint (value, self->lost_check_interval);
      break;
    case PROP_NETWORK_INTERVAL:
      g_value_set_uint (value, self->network_interval);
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
gst_mcvt_features_finalize (GObject *object)
{
  GstMcvtFeatures *self = GST_MCVT_FEATURES (object);

  g_clear_pointer (&self->ctx, gst_mcvt_context_unref);
  mcvt_track_props_clear (&self->props);
  G_OBJECT_CLASS (gst_mcvt_features_parent_class)->finalize (object);
}

static void
gst_mcvt_features_class_init (GstMcvtFeaturesClass *klass)
{
  GObjectClass *gobject_class = G_OBJECT_CLASS (klass);
  GstElementClass *element_class = GST_ELEMENT_CLASS (klass);
  GstBaseTransformClass *trans_class = GST_BASE_TRANSFORM_CLASS (klass);
  GstVideoFilterClass *filter_class = GST_VIDEO_FILTER_CLASS (klass);
  const GParamFlags rw = G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_READY;
  McvtParams defaults;

  mcvt_params_init (&defaults);
  gobject_class->set_property = gst_mcvt_features_set_property;
  gobject_class->get_property = gst_mcvt_features_get_property;
  gobject_class->finalize = gst_mcvt_features_finalize;

  mcvt_track_props_install (gobject_class, PROP_INIT_BOX, DEFAULT_CUES);
  g_object_class_install_property (gobject_class, PROP_TAU1,
      g_param_spec_double ("tau1", "Verification threshold",
          "With network-interval=0 (verification only): the prediction is kept when the "
          "verifier's score (NanoTrack head logit) is at least this. With an interval it "
          "decides whether a verified frame is reported verified (at least this) or "
          "doubtful, unless the network's box moved the track (corrected), and which "
          "verdicts report their best candidate (those below it) "
          "(read when the element starts)",
          -100, 100, defaults.tau1, rw));
  g_object_class_install_property (gobject_class, PROP_TAU2,
      g_param_spec_double ("tau2", "Correction threshold",
          "With network-interval=0 (verification only): the verifier's best candidate may "
          "replace a rejected prediction when it scores at least this, and a prediction "
          "scoring this ends a loss; unused otherwise (read when the element starts)",
          -100, 100, defaults.tau2, rw));
  g_object_class_install_property (gobject_class, PROP_HIDDEN_SCORE,
      g_param_spec_double ("hidden-score", "Hidden-target threshold",
          "The verifier's logit below which the target is taken as hidden: with "
          "network-interval above 0, when its own box scores below this; with 0, when the "
          "prediction does and no candidate reaches tau2. In sync mode the track then "
          "stays where it was and the filters learn nothing from the frame (read when the "
          "element starts)",
          -100, 100, defaults.hidden_score, rw));
  g_object_class_install_property (gobject_class, PROP_LOST_CHECK_INTERVAL,
      g_param_spec_uint ("lost-check-interval", "Checks of a lost target",
          "With network-interval=0, in sync mode (with an interval the verifier looks on "
          "every lost frame): once the target is hidden it is lost: the verifier looks on the "
          "next frame and then on every this-many-th, whatever the gate says; on the "
          "frames between, and on those where it sees the target neither in the "
          "prediction (tau1) nor in a candidate (tau2), the track is held: the filters "
          "learn nothing and the box follows the camera's motion, staying over the "
          "ground where the target was; a prediction scoring tau2, or a correction, "
          "finds the target again (read when the element starts)",
          1, G_MAXINT, defaults.lost_check_interval, rw));
  g_object_class_install_property (gobject_class, PROP_NETWORK_INTERVAL,
      g_param_spec_uint ("network-interval", "Longest interval of the network",
          "The verifier also tracks: it runs on the frame after each one where its box "
          "and the filters' disagreed by more than a quarter of the target, half as "
          "often after each one where they agreed, and at least every this-many-th "
          "frame; its box replaces the filters' unless its logit is below hidden-score "
          "(the target hidden), and the filters learn only on the frames sent to it, "
          "each update taking in the frames since the last at the per-frame rate. "
          "0: it verifies the frames the gate doubts and, while the target is lost, those "
          "lost-check-interval picks, with tau1, tau2 and hidden-score deciding, and the "
          "filters learn on every frame (read when the element starts)",
          0, G_MAXINT, defaults.network_interval, rw));

  /**
   * GstMcvtFeatures::init:
   * @self: the element
   * @x, @y, @w, @h: the box in frame pixels
   *
   * Starts the track again on the box, on the next frame (cut to the frame
   * when it is partly outside). Returns FALSE when the box has a non-finite
   * coordinate or no area (the next frame then posts a warning and passes
   * untracked) or, once the caps are set, when less than half of it is
   * inside the frame (it is then not taken: the track goes on).
   */
  gst_mcvt_features_signals[SIGNAL_INIT] = mcvt_init_signal_new (G_TYPE_FROM_CLASS (klass),
      G_CALLBACK (gst_mcvt_features_init_action));
  /**
   * GstMcvtFeatures::cancel:
   * @self: the element
   *
   * Stops the track on the next frame, which passes untracked through the
   * stages, as do the following ones until a new box is given; posts
   * "mcvt-cancel". init-box, if still set, starts it again after a flush
   * or a restart.
   */
  gst_mcvt_features_signals[SIGNAL_CANCEL] = mcvt_init_cancel_signal_new (G_TYPE_FROM_CLASS
      (klass), G_CALLBACK (gst_mcvt_features_cancel_action));

  gst_element_class_set_static_metadata (element_class, "MCVT features stage",
      "Filter/Analyzer/Video",
      "Starts the MCVT track and computes the fHOG, gray and Color-Names features of each "
      "frame; owns the context the other MCVT stages share. Example: gst-launch-1.0 "
      "videotestsrc num-buffers=60 pattern=ball ! video/x-raw,width=320,height=240,"
      "framerate=120/1 ! mcvtfeatures init-box=135,95,50,50 track-id=1 ! mcvtcftrack ! "
      "mcvtfusion ! mcvtgate ! tee name=t ! queue ! mcvtverify ! fakesink t. ! mcvtupdate "
      "mode=sync ! fakesink",
      "The mcvt project");
  mcvt_image_reader_class_init (trans_class, TRUE);

  trans_class->start = GST_DEBUG_FUNCPTR (gst_mcvt_features_start);
  trans_class->stop = GST_DEBUG_FUNCPTR (gst_mcvt_features_stop);
  trans_class->sink_event = GST_DEBUG_FUNCPTR (gst_mcvt_features_sink_event);
  filter_class->transform_frame_ip = GST_DEBUG_FUNCPTR (gst_mcvt_features_transform_frame_ip);

  gst_type_mark_as_plugin_api (GST_TYPE_MCVT_INIT_ROI_POLICY, 0);
  gst_type_mark_as_plugin_api (GST_TYPE_MCVT_INIT_SOURCE, 0);
  GST_DEBUG_CATEGORY_INIT (gst_mcvt_features_debug, "mcvtfeatures", 0,
      "MCVT features stage");
}

static void
gst_mcvt_features_init (GstMcvtFeatures *self)
{
  McvtParams defaults;

  mcvt_params_init (&defaults);
  mcvt_image_reader_init (GST_BASE_TRANSFORM (self));
  mcvt_track_props_init (&self->props, DEFAULT_CUES);
  self->tau1 = defaults.tau1;
  self->tau2 = defaults.tau2;
  self->hidden_score = defaults.hidden_score;
  self->lost_check_interval = defaults.lost_check_interval;
  self->network_interval = defaults.network_interval;
}
