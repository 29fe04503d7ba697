/**
 * SECTION:element-mcvtupdate
 * @title: mcvtupdate
 *
 * The last MCVT stage (docs/architecture.md), on the main branch of the tee
 * that feeds mcvtverify: it takes the verifier's verdict, if any, corrects
 * the box when the verdict says so, estimates the scale and updates the
 * filters (mcvt_tracker_finish). Each frame of the track then leaves with a
 * #GstMcvtMeta and a #GstVideoRegionOfInterestMeta (roi_type "mcvt", id =
 * track id), plus the #GstAnalyticsRelationMeta when built with GStreamer
 * >= 1.24's analytics library, and an element message "mcvt-state" is
 * posted when the state changes, as mcvttrack does.
 *
 * In sync mode, on a frame sent to the verifier (the gate doubts it, or the
 * network-interval schedule asks for it), the stage waits for that frame's
 * verdict (at most verdict-timeout, then an element error; a flush, a state
 * change or the verifier's EOS end the wait): the boxes are those of the
 * library run directly, bit for bit. In async mode it never waits: the frame
 * is finished without a verdict, and when a verdict on an earlier frame has
 * come meanwhile, the track is moved by the correction that verdict would
 * have made (mcvt_tracker_apply_late_verdict). Mode auto picks async when
 * upstream answers the latency query as live, sync otherwise, on the first
 * frame after the element starts (active-mode tells which).
 *
 * Sync mode needs the verifier's branch to be the tee's first (it is in
 * mcvtbin): the tee pushes each frame to its branches in that order, and the
 * verifier must have the frame before this element waits for it.
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 videotestsrc num-buffers=60 pattern=ball ! video/x-raw,width=320,height=240,framerate=120/1 ! mcvtfeatures init-box=135,95,50,50 ! mcvtcftrack ! mcvtfusion ! mcvtgate ! tee name=t ! queue leaky=downstream max-size-buffers=1 ! mcvtverify ! fakesink sync=false async=false t. ! mcvtupdate mode=async lost-after=5 ! fakesink
 * ]|
 * The main branch never waits for the verifier; the verifier's queue drops
 * the frames that come while it is busy.
 */
#include "gstmcvtupdate.h"

#include "mcvtimage.h"
#include "mcvtstate.h"
#include "mcvtprops.h"

GST_DEBUG_CATEGORY_STATIC (gst_mcvt_update_debug);
#define GST_CAT_DEFAULT gst_mcvt_update_debug

#define DEFAULT_PROP_MODE GST_MCVT_UPDATE_MODE_AUTO
#define DEFAULT_PROP_VERDICT_TIMEOUT 10000
#define DEFAULT_PROP_LOST_AFTER 10

enum {
  PROP_0,
  PROP_MODE,
  PROP_VERDICT_TIMEOUT,
  PROP_LOST_AFTER,
  PROP_LOST_ROI,
  PROP_ACTIVE_MODE,
  PROP_WAITS,
  PROP_VERDICTS,
  PROP_LATE_CORRECTIONS,
};

GType
gst_mcvt_update_mode_get_type (void)
{
  static const GEnumValue values[] = {
    {GST_MCVT_UPDATE_MODE_AUTO, "async when the pipeline is live, sync otherwise", "auto"},
    {GST_MCVT_UPDATE_MODE_SYNC, "wait for each verdict", "sync"},
    {GST_MCVT_UPDATE_MODE_ASYNC, "never wait, apply verdicts late", "async"},
    {0, NULL, NULL},
  };
  static GType type = 0;

  if (g_once_init_enter (&type))
    g_once_init_leave (&type, g_enum_register_static ("GstMcvtUpdateMode", values));
  return type;
}

G_DEFINE_TYPE (GstMcvtUpdate, gst_mcvt_update, GST_TYPE_VIDEO_FILTER);
GST_ELEMENT_REGISTER_DEFINE (mcvtupdate, "mcvtupdate", GST_RANK_NONE, GST_TYPE_MCVT_UPDATE);

/* ---------------------------------------------------------------- mode */

static gboolean
upstream_is_live (GstMcvtUpdate *self)
{
  GstQuery *query = gst_query_new_latency ();
  gboolean live = FALSE;

  if (gst_pad_peer_query (GST_BASE_TRANSFORM_SINK_PAD (self), query))
    gst_query_parse_latency (query, &live, NULL, NULL);
  gst_query_unref (query);
  return live;
}

/* The mode of this frame: auto is resolved once per start. */
static GstMcvtUpdateMode
active_mode (GstMcvtUpdate *self)
{
  GstMcvtUpdateMode mode, active;

  GST_OBJECT_LOCK (self);
  mode = self->mode;
  active = self->active_mode;
  GST_OBJECT_UNLOCK (self);
  if (active != GST_MCVT_UPDATE_MODE_AUTO)
    return active;
  if (mode == GST_MCVT_UPDATE_MODE_AUTO)
    mode = upstream_is_live (self) ? GST_MCVT_UPDATE_MODE_ASYNC : GST_MCVT_UPDATE_MODE_SYNC;
  GST_INFO_OBJECT (self, "mode %s", mode == GST_MCVT_UPDATE_MODE_SYNC ? "sync" : "async");
  GST_OBJECT_LOCK (self);
  self->active_mode = mode;
  GST_OBJECT_UNLOCK (self);
  return mode;
}

/* ------------------------------------------------------------ verdicts */

static void
count (GstMcvtUpdate *self, guint64 *counter)
{
  GST_OBJECT_LOCK (self);
  (*counter)++;
  GST_OBJECT_UNLOCK (self);
}

/* Call with the context locked. Waits for the verdict on @meta's frame:
 * GST_FLOW_OK with @mail filled or not (*@got), GST_FLOW_FLUSHING when a
 * flush or a state change ended the wait, GST_FLOW_ERROR on the timeout. */
static GstFlowReturn
wait_verdict (GstMcvtUpdate *self, GstMcvtContext *ctx, const GstMcvtStageMeta *meta,
    McvtMail *mail, gboolean *got)
{
  gint64 end;
  guint timeout;

  GST_OBJECT_LOCK (self);
  timeout = self->verdict_timeout;
  GST_OBJECT_UNLOCK (self);
  count (self, &self->waits);
  end = g_get_monotonic_time () + (gint64) timeout * G_TIME_SPAN_MILLISECOND;
  *got = FALSE;
  for (;;) {
    if (gst_mcvt_context_take (ctx, mail)) {
      if (mail->frame == meta->frame) {
        *got = mail->valid;
        return GST_FLOW_OK;
      }
      GST_DEBUG_OBJECT (self, "dropped a verdict on frame %" G_GUINT64_FORMAT, mail->frame);
      continue;
    }
    if (ctx->waking)
      return GST_FLOW_FLUSHING;
    if (ctx->verifier_gone) {
      GST_DEBUG_OBJECT (self, "the verifier is gone: frame %" G_GUINT64_FORMAT
          " goes without a verdict", meta->frame);
      return GST_FLOW_OK;
    }
    if (!g_cond_wait_until (&ctx->cond, &ctx->lock, end) && !ctx->has_mail) {
      GST_ELEMENT_ERROR (self, STREAM, FAILED, ("No verdict on frame %" G_GUINT64_FORMAT
              " within %u ms", meta->frame, timeout), ("in sync mode the verifier (mcvtverify, "
              "on the tee's first branch) must verify every frame the gate doubts"));
      return GST_FLOW_ERROR;
    }
  }
}

/* Call with the context locked, after the current frame is finished: a
 * verdict on an earlier frame of the track moves it now. */
static void
apply_late_verdict (GstMcvtUpdate *self, GstMcvtContext *ctx, const McvtImage *image)
{
  const McvtResult *frame;
  McvtMail mail;

  if (!gst_mcvt_context_take (ctx, &mail) || !mail.valid)
    return;
  if (!(frame = gst_mcvt_context_saved (ctx, mail.frame))) {
    GST_DEBUG_OBJECT (self, "verdict on frame %" G_GUINT64_FORMAT " too old", mail.frame);
    return;
  }
  count (self, &self->verdicts);
  /* A confirmation ends the doubtful run the frames since then reported. */
  if (mail.verdict.score >= mcvt_tracker_get_params (ctx->tracker)->tau1)
    self->state_run.doubtful = 0;
  if (mcvt_tracker_apply_late_verdict (ctx->tracker, image, frame, &mail.verdict)) {
    GST_DEBUG_OBJECT (self, "late correction from frame %" G_GUINT64_FORMAT " on frame %"
        G_GUINT64_FORMAT, mail.frame, ctx->frame);
    count (self, &self->late_corrections);
  }
}

/* --------------------------------------------------------------- frame */

/* Call with the context locked. Steps 6 to 9 on a tracked frame. */
static GstFlowReturn
finish (GstMcvtUpdate *self, GstMcvtContext *ctx, const GstMcvtStageMeta *meta,
    const McvtImage *image, GstMcvtUpdateMode mode)
{
  McvtResult *r = &ctx->result;
  McvtError error = { 0 };
  McvtMail mail;
  gboolean got = FALSE;
  GstFlowReturn ret;

  if (mode == GST_MCVT_UPDATE_MODE_SYNC && r->needs_verification
      && (ret = wait_verdict (self, ctx, meta, &mail, &got)) != GST_FLOW_OK)
    return ret;
  if (mcvt_tracker_finish (ctx->tracker, image, got ? &mail.verdict : NULL, r,
          &error) != MCVT_OK) {
    GST_ELEMENT_ERROR (self, STREAM, FAILED, ("Tracking failed on frame %" G_GUINT64_FORMAT,
            meta->frame), ("%s", error.message));
    return GST_FLOW_ERROR;
  }
  if (got)
    count (self, &self->verdicts);
  if (mode == GST_MCVT_UPDATE_MODE_ASYNC) {
    if (r->needs_verification)
      gst_mcvt_context_save (ctx, meta->frame, r);
    apply_late_verdict (self, ctx, image);
  }
  return GST_FLOW_OK;
}

/* Call with the context locked: @out describes the frame for the metas. */
static GstFlowReturn
update_frame (GstMcvtUpdate *self, GstMcvtContext *ctx, const GstMcvtStageMeta *meta,
    const McvtImage *image, GstMcvtUpdateMode mode, guint lost_after, GstMcvtMeta *out)
{
  static const McvtStage before[] = {
    [MCVT_FRAME_UNTRACKED] = MCVT_STAGE_UNTRACKED,
    [MCVT_FRAME_INIT] = MCVT_STAGE_INITIALISED,
    [MCVT_FRAME_TRACKED] = MCVT_STAGE_GATED,
  };
  const McvtParams *params = mcvt_tracker_get_params (ctx->tracker);
  GstFlowReturn ret;

  if (!gst_mcvt_stage_check (GST_ELEMENT (self), ctx, meta, before[meta->kind]))
    return GST_FLOW_ERROR;
  gst_mcvt_meta_clear (out);
  out->track_id = meta->track_id;
  out->frame = meta->frame;
  if (meta->kind == MCVT_FRAME_INIT) {
    GstMcvtBox box = { meta->box.x, meta->box.y, meta->box.width, meta->box.height };
    mcvt_state_fill_init (out, &box, &self->state_run);
  } else if (meta->kind == MCVT_FRAME_TRACKED) {
    if ((ret = finish (self, ctx, meta, image, mode)) != GST_FLOW_OK)
      return ret;
    mcvt_state_fill_tracked (out, &ctx->result, params, &self->state_run, lost_after);
  }
  ctx->reported = out->state;
  ctx->stage = MCVT_STAGE_IDLE;
  return GST_FLOW_OK;
}

static GstFlowReturn
gst_mcvt_update_transform_frame_ip (GstVideoFilter *filter, GstVideoFrame *frame)
{
  GstMcvtUpdate *self = GST_MCVT_UPDATE (filter);
  GstBuffer *buf = frame->buffer;
  GstMcvtStageMeta *meta = gst_buffer_get_mcvt_stage_meta (buf);
  GstMcvtContext *ctx;
  GstMcvtUpdateMode mode;
  GstMcvtMeta out;
  McvtImage image;
  GstFlowReturn ret;
  guint lost_after;
  gboolean lost_roi;

  if (!meta)
    return gst_mcvt_stage_missing (GST_ELEMENT (self));
  if (!mcvt_image_from_video_frame_or_error (GST_ELEMENT (self), &image, frame))
    return GST_FLOW_NOT_NEGOTIATED;
  /* Resolved before the context is locked: it may query upstream. */
  mode = active_mode (self);
  GST_OBJECT_LOCK (self);
  lost_after = self->lost_after;
  lost_roi = self->lost_roi;
  GST_OBJECT_UNLOCK (self);
  /* The stage meta holds the context until it is removed below. */
  ctx = meta->ctx;
  gst_mcvt_context_follow (GST_OBJECT (self), &self->ctx, ctx);
  g_mutex_lock (&ctx->lock);
  ret = update_frame (self, ctx, meta, &image, mode, lost_after, &out);
  g_mutex_unlock (&ctx->lock);
  if (ret != GST_FLOW_OK)
    return ret;

  /* The stage meta has done its work; downstream, it would only keep the
   * context alive. */
  gst_buffer_remove_meta (buf, (GstMeta *) meta);
  if (out.state != GST_MCVT_STATE_NOT_INITIALISED)
    mcvt_state_attach (GST_ELEMENT (self), buf, &out, image.width, image.height, lost_roi,
        &self->state_run);
  mcvt_state_post (GST_ELEMENT (self), &self->posted_state, out.state, out.track_id,
      out.frame, GST_BUFFER_PTS (buf), out.confidence, &out.box);
  return GST_FLOW_OK;
}

/* ------------------------------------------------------ events, states */

/* Ends a wait (flush, stop) or allows them again. */
static void
set_waking (GstMcvtUpdate *self, gboolean waking)
{
  gst_mcvt_context_set_flag_of (GST_OBJECT (self), &self->ctx,
      G_STRUCT_OFFSET (GstMcvtContext, waking), waking);
}

static gboolean
gst_mcvt_update_sink_event (GstBaseTransform *trans, GstEvent *event)
{
  GstMcvtUpdate *self = GST_MCVT_UPDATE (trans);

  switch (GST_EVENT_TYPE (event)) {
    case GST_EVENT_FLUSH_START:
      /* Not serialized: it arrives while the streaming thread may wait. */
      set_waking (self, TRUE);
      break;
    case GST_EVENT_FLUSH_STOP:
      set_waking (self, FALSE);
      self->state_run = (McvtStateRun) { 0 };
      self->posted_state = GST_MCVT_STATE_NOT_INITIALISED;
      break;
    default:
      break;
  }
  return GST_BASE_TRANSFORM_CLASS (gst_mcvt_update_parent_class)->sink_event (trans, event);
}

static GstStateChangeReturn
gst_mcvt_update_change_state (GstElement *element, GstStateChange transition)
{
  GstMcvtUpdate *self = GST_MCVT_UPDATE (element);

  /* Before the pads deactivate, which takes the stream lock a waiting
   * streaming thread holds. */
  if (transition == GST_STATE_CHANGE_PAUSED_TO_READY)
    set_waking (self, TRUE);
  return GST_ELEMENT_CLASS (gst_mcvt_update_parent_class)->change_state (element, transition);
}

static gboolean
gst_mcvt_update_start (GstBaseTransform *trans)
{
  GstMcvtUpdate *self = GST_MCVT_UPDATE (trans);

  GST_OBJECT_LOCK (self);
  self->active_mode = GST_MCVT_UPDATE_MODE_AUTO;
  self->waits = self->verdicts = self->late_corrections = 0;
  GST_OBJECT_UNLOCK (self);
  self->state_run = (McvtStateRun) { 0 };
  self->posted_state = GST_MCVT_STATE_NOT_INITIALISED;
  return TRUE;
}

static gboolean
gst_mcvt_update_stop (GstBaseTransform *trans)
{
  GstMcvtUpdate *self = GST_MCVT_UPDATE (trans);

  GST_OBJECT_LOCK (self);
  g_clear_pointer (&self->ctx, gst_mcvt_context_unref);
  GST_OBJECT_UNLOCK (self);
  return TRUE;
}

/* ---------------------------------------------------------- properties */

static void
gst_mcvt_update_set_property (GObject *object, guint prop_id, const GValue *value,
    GParamSpec *pspec)
{
  GstMcvtUpdate *self = GST_MCVT_UPDATE (object);

  if (!mcvt_props_settable (GST_ELEMENT (self), pspec))
    return;
  GST_OBJECT_LOCK (self);
  switch (prop_id) {
    case PROP_MODE:
      self->mode = g_value_get_enum (value);
      break;
    case PROP_VERDICT_TIMEOUT:
      self->verdict_timeout = g_value_get_uint (value);
      break;
    case PROP_LOST_AFTER:
      self->lost_after = g_value_get_uint (value);
      break;
    case PROP_LOST_ROI:
      self->lost_roi = g_value_get_boolean (value);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK (self);
}

static void
gst_mcvt_update_get_property (GObject *object, guint prop_id, GValue *value,
    GParamSpec *pspec)
{
  GstMcvtUpdate *self = GST_MCVT_UPDATE (object);

  GST_OBJECT_LOCK (self);
  switch (prop_id) {
    case PROP_MODE:
      g_value_set_enum (value, self->mode);
      break;
    case PROP_VERDICT_TIMEOUT:
      g_value_set_uint (value, self->verdict_timeout);
      break;
    case PROP_LOST_AFTER:
      g_value_set_uint (value, self->lost_after);
      break;
    case PROP_LOST_ROI:
      g_value_set_boolean (value, self->lost_roi);
      break;
    case PROP_ACTIVE_MODE:
      g_value_set_enum (value, self->active_mode);
      break;
    case PROP_WAITS:
      g_value_set_uint64 (value, self->waits);
      break;
    case PROP_VERDICTS:
      g_value_set_uint64 (value, self->verdicts);
      break;
    case PROP_LATE_CORRECTIONS:
      g_value_set_uint64 (value, self->late_corrections);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK (self);
}

static void
gst_mcvt_update_finalize (GObject *object)
{
  GstMcvtUpdate *self = GST_MCVT_UPDATE (object);

  g_clear_pointer (&self->ctx, gst_mcvt_context_unref);
  G_OBJECT_CLASS (gst_mcvt_update_parent_class)->finalize (object);
}

static GParamSpec *
counter_spec (const gchar *name, const gchar *nick, const gchar *blurb)
{
  return g_param_spec_uint64 (name, nick, blurb, 0, G_MAXUINT64, 0,
      G_PARAM_READABLE | G_PARAM_STATIC_STRINGS);
}

static void
gst_mcvt_update_class_init (GstMcvtUpdateClass *klass)
{
  GObjectClass *gobject_class = G_OBJECT_CLASS (klass);
  GstElementClass *element_class = GST_ELEMENT_CLASS (klass);
  GstBaseTransformClass *trans_class = GST_BASE_TRANSFORM_CLASS (klass);
  GstVideoFilterClass *filter_class = GST_VIDEO_FILTER_CLASS (klass);
  const GParamFlags rw = G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS;

  gobject_class->set_property = gst_mcvt_update_set_property;
  gobject_class->get_property = gst_mcvt_update_get_property;
  gobject_class->finalize = gst_mcvt_update_finalize;

  g_object_class_install_property (gobject_class, PROP_MODE,
      g_param_spec_enum ("mode", "Mode",
          "sync: wait for the verdict on each frame sent to the verifier (doubted by the "
          "gate, or on the network-interval schedule); async: never wait, apply verdicts "
          "late (the frames then are never reported verified or corrected, and the "
          "confidence is that of the last verdict applied); auto: async when upstream is "
          "live, sync otherwise (read on the first frame after the element starts)",
          GST_TYPE_MCVT_UPDATE_MODE, DEFAULT_PROP_MODE, rw | GST_PARAM_MUTABLE_READY));
  g_object_class_install_property (gobject_class, PROP_VERDICT_TIMEOUT,
      g_param_spec_uint ("verdict-timeout", "Verdict timeout",
          "Sync mode: milliseconds to wait for a verdict before an element error",
          1, G_MAXUINT, DEFAULT_PROP_VERDICT_TIMEOUT, rw | GST_PARAM_MUTABLE_PLAYING));
  g_object_class_install_property (gobject_class, PROP_LOST_AFTER,
      g_param_spec_uint ("lost-after", "Lost after",
          "The state becomes lost on this many doubtful frames in a row (0: never; "
          "in sync mode a target the verifier finds hidden is lost at once; in async mode "
          "a late verdict at tau1 restarts the count)",
          0, G_MAXUINT, DEFAULT_PROP_LOST_AFTER, rw | GST_PARAM_MUTABLE_PLAYING));
  g_object_class_install_property (gobject_class, PROP_LOST_ROI, mcvt_state_param_lost_roi ());
  g_object_class_install_property (gobject_class, PROP_ACTIVE_MODE,
      g_param_spec_enum ("active-mode", "Active mode",
          "The mode in use (sync or async; auto until the first frame)",
          GST_TYPE_MCVT_UPDATE_MODE, GST_MCVT_UPDATE_MODE_AUTO,
          G_PARAM_READABLE | G_PARAM_STATIC_STRINGS));
  g_object_class_install_property (gobject_class, PROP_WAITS,
      counter_spec ("waits", "Waits",
          "Frames the streaming thread waited for a verdict on (always 0 in async mode)"));
  g_object_class_install_property (gobject_class, PROP_VERDICTS,
      counter_spec ("verdicts", "Verdicts", "Verdicts applied (sync: on their frame; async: "
          "late) since the element started"));
  g_object_class_install_property (gobject_class, PROP_LATE_CORRECTIONS,
      counter_spec ("late-corrections", "Late corrections",
          "Async mode: late verdicts that moved the track"));

  gst_element_class_set_static_metadata (element_class, "MCVT update stage",
      "Filter/Analyzer/Video",
      "Takes the MCVT verifier's verdicts (waiting or not), corrects, scales and updates "
      "the filters; attaches GstMcvtMeta and region-of-interest meta (and GstAnalytics "
      "relation meta when built with GStreamer >= 1.24). Example: "
      "gst-launch-1.0 videotestsrc num-buffers=60 pattern=ball ! video/x-raw,width=320,"
      "height=240,framerate=120/1 ! mcvtfeatures init-box=135,95,50,50 ! mcvtcftrack ! "
      "mcvtfusion ! mcvtgate ! tee name=t ! queue leaky=downstream max-size-buffers=1 ! "
      "mcvtverify ! fakesink sync=false async=false t. ! mcvtupdate mode=async lost-after=5 "
      "! fakesink",
      "The mcvt project");
  mcvt_image_reader_class_init (trans_class, TRUE);

  element_class->change_state = GST_DEBUG_FUNCPTR (gst_mcvt_update_change_state);
  trans_class->start = GST_DEBUG_FUNCPTR (gst_mcvt_update_start);
  trans_class->stop = GST_DEBUG_FUNCPTR (gst_mcvt_update_stop);
  trans_class->sink_event = GST_DEBUG_FUNCPTR (gst_mcvt_update_sink_event);
  filter_class->transform_frame_ip = GST_DEBUG_FUNCPTR (gst_mcvt_update_transform_frame_ip);

  gst_type_mark_as_plugin_api (GST_TYPE_MCVT_UPDATE_MODE, 0);
  GST_DEBUG_CATEGORY_INIT (gst_mcvt_update_debug, "mcvtupdate", 0, "MCVT update stage");
}

static void
gst_mcvt_update_init (GstMcvtUpdate *self)
{
  mcvt_image_reader_init (GST_BASE_TRANSFORM (self));
  self->mode = DEFAULT_PROP_MODE;
  self->verdict_timeout = DEFAULT_PROP_VERDICT_TIMEOUT;
  self->lost_after = DEFAULT_PROP_LOST_AFTER;
  self->lost_roi = TRUE;
  self->posted_state = GST_MCVT_STATE_NOT_INITIALISED;
}
