/**
 * SECTION:element-mcvtverify
 * @title: mcvtverify
 *
 * The Siamese verifier of MCVT (NanoTrack's backbone and head through
 * OpenCV DNN, stages 6 and 7 of the spec) on its own branch of a tee, behind
 * a queue, so that it runs on the queue's thread, not the streaming thread
 * of the stages (docs/architecture.md). It takes its target T_obj from the
 * frame the track starts on (from the shared context when its queue dropped
 * that frame) and, on each frame mcvtgate marked, scores the prediction and
 * searches the correction region (mcvt_verifier_check), then posts the
 * verdict into the context's mailbox, where mcvtupdate takes it: in sync
 * mode it waits for it, in async mode it applies it late. The buffers pass
 * unchanged; the branch normally ends in a fakesink.
 *
 * One verification runs at a time (the element's own thread); with a leaky
 * queue of one buffer in front, the frames that arrive meanwhile are
 * dropped rather than queued.
 *
 * tau1 and tau2, which decide on the verdict, are mcvtfeatures' properties:
 * the tracker applies them.
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 videotestsrc num-buffers=60 pattern=ball ! video/x-raw,width=320,height=240,framerate=120/1 ! mcvtfeatures init-box=135,95,50,50 ! mcvtcftrack ! mcvtfusion ! mcvtgate gate-g1=100 ! tee name=t ! queue ! mcvtverify dnn-threads=1 ! fakesink t. ! mcvtupdate mode=sync ! fakesink
 * ]|
 * Every frame verified (the gate fails on all of them), the main branch
 * waiting for each verdict.
 */
#include "gstmcvtverify.h"

#include "mcvtimage.h"
#include "mcvtprops.h"

GST_DEBUG_CATEGORY_STATIC (gst_mcvt_verify_debug);
#define GST_CAT_DEFAULT gst_mcvt_verify_debug

#define DEFAULT_PROP_BACKBONE_LOCATION NULL
#define DEFAULT_PROP_HEAD_LOCATION NULL
#define DEFAULT_PROP_DNN_THREADS 1

enum {
  PROP_0,
  PROP_BACKBONE_LOCATION,
  PROP_HEAD_LOCATION,
  PROP_DNN_THREADS,
  PROP_VERIFICATIONS,
};

G_DEFINE_TYPE (GstMcvtVerify, gst_mcvt_verify, GST_TYPE_VIDEO_FILTER);
GST_ELEMENT_REGISTER_DEFINE (mcvtverify, "mcvtverify", GST_RANK_NONE, GST_TYPE_MCVT_VERIFY);

/* -------------------------------------------------------------- target */

static gboolean
set_target (GstMcvtVerify *self, const McvtImage *image, const McvtBox *box, guint epoch)
{
  McvtError error = { 0 };

  if (mcvt_verifier_set_target (self->verifier, image, box, &error) != MCVT_OK) {
    GST_ELEMENT_WARNING (self, STREAM, FAILED, ("Cannot take the verifier's target"),
        ("%s", error.message));
    return FALSE;
  }
  GST_DEBUG_OBJECT (self, "target of track %u at %g,%g,%g,%g", epoch, box->x, box->y,
      box->width, box->height);
  self->has_target = TRUE;
  self->target_epoch = epoch;
  return TRUE;
}

/* The queue dropped the frame the track started on: take the target from
 * the context's copy of it, if the track is still the current one. */
static gboolean
target_from_context (GstMcvtVerify *self, guint epoch)
{
  GstMcvtContext *ctx = self->ctx;
  GstBuffer *buffer = NULL;
  GstVideoInfo info;
  GstVideoFrame frame;
  McvtImage image;
  McvtBox box;
  gboolean ok = FALSE;

  g_mutex_lock (&ctx->lock);
  if (ctx->epoch == epoch && ctx->init_buffer) {
    buffer = gst_buffer_ref (ctx->init_buffer);
    info = ctx->init_info;
    box = ctx->init_box;
  }
  g_mutex_unlock (&ctx->lock);
  if (!buffer)
    return FALSE;
  if (gst_video_frame_map (&frame, &info, buffer, GST_MAP_READ)) {
    ok = mcvt_image_from_video_frame (&image, &frame) && set_target (self, &image, &box, epoch);
    gst_video_frame_unmap (&frame);
  }
  gst_buffer_unref (buffer);
  return ok;
}

static gboolean
ensure_target (GstMcvtVerify *self, const GstMcvtStageMeta *meta, const McvtImage *image)
{
  if (meta->kind == MCVT_FRAME_INIT)
    return set_target (self, image, &meta->box, meta->epoch);
  if (self->has_target && self->target_epoch == meta->epoch)
    return TRUE;
  return target_from_context (self, meta->epoch);
}

/* --------------------------------------------------------------- frame */

/* The network runs without the context's lock: the streaming thread of the
 * stages goes on meanwhile. */
static void
verify (GstMcvtVerify *self, const GstMcvtStageMeta *meta, const McvtImage *image,
    gboolean have_target)
{
  GstMcvtContext *ctx = self->ctx;
  McvtMail mail = { .epoch = meta->epoch, .frame = meta->frame, .valid = FALSE };
  McvtError error = { 0 };

  g_mutex_lock (&ctx->lock);
  if (ctx->in_flight)
    g_critical ("two verifications in flight on one context");
  ctx->in_flight = TRUE;
  g_mutex_unlock (&ctx->lock);

  if (have_target) {
    mail.valid = mcvt_verifier_check (self->verifier, image, &meta->box, &mail.verdict,
        &error) == MCVT_OK;
    if (!mail.valid)
      GST_ELEMENT_WARNING (self, STREAM, FAILED, ("Verification failed on frame %"
              G_GUINT64_FORMAT, meta->frame), ("%s", error.message));
  }
  GST_LOG_OBJECT (self, "frame %" G_GUINT64_FORMAT ": score %g, best %g", meta->frame,
      mail.verdict.score, mail.verdict.best_score);

  /* Counted before the post: whoever sees the verdict sees the count. */
  GST_OBJECT_LOCK (self);
  self->verifications += mail.valid;
  GST_OBJECT_UNLOCK (self);
  g_mutex_lock (&ctx->lock);
  ctx->in_flight = FALSE;
  /* An invalid verdict too: a waiting mcvtupdate goes on without one. */
  gst_mcvt_context_post (ctx, &mail);
  g_mutex_unlock (&ctx->lock);
}

static void
follow_context (GstMcvtVerify *self, GstMcvtContext *ctx)
{
  if (gst_mcvt_context_follow (GST_OBJECT (self), &self->ctx, ctx))
    self->has_target = FALSE;
}

static GstFlowReturn
gst_mcvt_verify_transform_frame_ip (GstVideoFilter *filter, GstVideoFrame *frame)
{
  GstMcvtVerify *self = GST_MCVT_VERIFY (filter);
  GstMcvtStageMeta *meta = gst_buffer_get_mcvt_stage_meta (frame->buffer);
  McvtImage image;
  gboolean have_target;

  if (!meta)
    return gst_mcvt_stage_missing (GST_ELEMENT (self));
  if (meta->kind == MCVT_FRAME_UNTRACKED)
    return GST_FLOW_OK;
  if (!mcvt_image_from_video_frame_or_error (GST_ELEMENT (self), &image, frame))
    return GST_FLOW_NOT_NEGOTIATED;
  follow_context (self, meta->ctx);
  have_target = ensure_target (self, meta, &image);
  if (meta->kind == MCVT_FRAME_TRACKED && meta->needs_verification)
    verify (self, meta, &image, have_target);
  return GST_FLOW_OK;
}

/* ------------------------------------------------------ events, states */

static void
set_gone (GstMcvtVerify *self, gboolean gone)
{
  gst_mcvt_context_set_flag_of (GST_OBJECT (self), &self->ctx,
      G_STRUCT_OFFSET (GstMcvtContext, verifier_gone), gone);
}

static gboolean
gst_mcvt_verify_sink_event (GstBaseTransform *trans, GstEvent *event)
{
  GstMcvtVerify *self = GST_MCVT_VERIFY (trans);

  /* After EOS no verdict comes: a waiting mcvtupdate must not wait on. */
  if (GST_EVENT_TYPE (event) == GST_EVENT_EOS)
    set_gone (self, TRUE);
  else if (GST_EVENT_TYPE (event) == GST_EVENT_FLUSH_STOP)
    set_gone (self, FALSE);
  return GST_BASE_TRANSFORM_CLASS (gst_mcvt_verify_parent_class)->sink_event (trans, event);
}

static gboolean
gst_mcvt_verify_start (GstBaseTransform *trans)
{
  GstMcvtVerify *self = GST_MCVT_VERIFY (trans);
  McvtParams params;
  McvtError error = { 0 };

  mcvt_params_init (&params);
  GST_OBJECT_LOCK (self);
  /* The verifier copies the paths: the lock covers their only use. */
  params.backbone_path = self->backbone_location;
  params.head_path = self->head_location;
  params.dnn_threads = self->dnn_threads;
  self->verifier = mcvt_verifier_new (&params, &error);
  self->verifications = 0;
  GST_OBJECT_UNLOCK (self);
  if (!self->verifier) {
    /* The library's message names the file it could not load. */
    GST_ELEMENT_ERROR (self, RESOURCE, OPEN_READ, ("Cannot load the verifier: %s",
            error.message), (NULL));
    return FALSE;
  }
  GST_INFO_OBJECT (self, "backbone %s, head %s", mcvt_verifier_backbone_path (self->verifier),
      mcvt_verifier_head_path (self->verifier));
  self->has_target = FALSE;
  return TRUE;
}

static gboolean
gst_mcvt_verify_stop (GstBaseTransform *trans)
{
  GstMcvtVerify *self = GST_MCVT_VERIFY (trans);

  set_gone (self, TRUE);
  GST_OBJECT_LOCK (self);
  g_clear_pointer (&self->ctx, gst_mcvt_context_unref);
  GST_OBJECT_UNLOCK (self);
  mcvt_verifier_free (self->verifier);
  self->verifier = NULL;
  self->has_target = FALSE;
  return TRUE;
}

/* ---------------------------------------------------------- properties */

static void
gst_mcvt_verify_set_property (GObject *object, guint prop_id, const GValue *value,
    GParamSpec *pspec)
{
  GstMcvtVerify *self = GST_MCVT_VERIFY (object);

  if (!mcvt_props_settable (GST_ELEMENT (self), pspec))
    return;
  GST_OBJECT_LOCK (self);
  switch (prop_id) {
    case PROP_BACKBONE_LOCATION:
      g_free (self->backbone_location);
      self->backbone_location = g_value_dup_string (value);
      break;
    case PROP_HEAD_LOCATION:
      g_free (self->head_location);
      self->head_location = g_value_dup_string (value);
      break;
    case PROP_DNN_THREADS:
      self->dnn_threads = g_value_get_int (value);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK (self);
}

static void
gst_mcvt_verify_get_property (GObject *object, guint prop_id, GValue *value,
    GParamSpec *pspec)
{
  GstMcvtVerify *self = GST_MCVT_VERIFY (object);

  GST_OBJECT_LOCK (self);
  switch (prop_id) {
    case PROP_BACKBONE_LOCATION:
      g_value_set_string (value, self->backbone_location);
      break;
    case PROP_HEAD_LOCATION:
      g_value_set_string (value, self->head_location);
      break;
    case PROP_DNN_THREADS:
      g_value_set_int (value, self->dnn_threads);
      break;
    case PROP_VERIFICATIONS:
      g_value_set_uint64 (value, self->verifications);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK (self);
}

static void
gst_mcvt_verify_finalize (GObject *object)
{
  GstMcvtVerify *self = GST_MCVT_VERIFY (object);

  g_clear_pointer (&self->ctx, gst_mcvt_context_unref);
  mcvt_verifier_free (self->verifier);
  g_free (self->backbone_location);
  g_free (self->head_location);
  G_OBJECT_CLASS (gst_mcvt_verify_parent_class)->finalize (object);
}

static void
gst_mcvt_verify_class_init (GstMcvtVerifyClass *klass)
{
  GObjectClass *gobject_class = G_OBJECT_CLASS (klass);
  GstElementClass *element_class = GST_ELEMENT_CLASS (klass);
  GstBaseTransformClass *trans_class = GST_BASE_TRANSFORM_CLASS (klass);
  GstVideoFilterClass *filter_class = GST_VIDEO_FILTER_CLASS (klass);
  const GParamFlags rw = G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_READY;

  gobject_class->set_property = gst_mcvt_verify_set_property;
  gobject_class->get_property = gst_mcvt_verify_get_property;
  gobject_class->finalize = gst_mcvt_verify_finalize;

  g_object_class_install_property (gobject_class, PROP_BACKBONE_LOCATION,
      g_param_spec_string ("backbone-location", "Backbone",
          "The Siamese backbone (ONNX) loaded when the element starts; NULL: NanoTrack v2 "
          "in the assets folder ($MCVT_ASSETS_DIR/models or the installed data folder's)",
          DEFAULT_PROP_BACKBONE_LOCATION, rw));
  g_object_class_install_property (gobject_class, PROP_HEAD_LOCATION,
      g_param_spec_string ("head-location", "Head",
          "The NanoTrack head (ONNX) loaded when the element starts; NULL: the one that "
          "goes with the default backbone", DEFAULT_PROP_HEAD_LOCATION, rw));
  g_object_class_install_property (gobject_class, PROP_DNN_THREADS,
      g_param_spec_int ("dnn-threads", "DNN threads",
          "Threads OpenCV DNN may use (a process-wide OpenCV setting; 0 leaves it as it is)",
          0, 256, DEFAULT_PROP_DNN_THREADS, rw));
  g_object_class_install_property (gobject_class, PROP_VERIFICATIONS,
      g_param_spec_uint64 ("verifications", "Verifications",
          "Frames verified since the element started",
          0, G_MAXUINT64, 0, G_PARAM_READABLE | G_PARAM_STATIC_STRINGS));

  gst_element_class_set_static_metadata (element_class, "MCVT Siamese verifier",
      "Filter/Analyzer/Video",
      "Runs the Siamese network on the MCVT frames the tracker sends it (those the gate "
      "doubts and those of the network's schedule), on its own branch, and posts the "
      "verdicts (its score of the prediction and its own tracked box) to the stages' "
      "shared context. Example: "
      "gst-launch-1.0 videotestsrc num-buffers=60 pattern=ball ! video/x-raw,width=320,"
      "height=240,framerate=120/1 ! mcvtfeatures init-box=135,95,50,50 ! mcvtcftrack ! "
      "mcvtfusion ! mcvtgate gate-g1=100 ! tee name=t ! queue ! mcvtverify dnn-threads=1 "
      "! fakesink t. ! mcvtupdate mode=sync ! fakesink",
      "The mcvt project");
  mcvt_image_reader_class_init (trans_class, FALSE);

  trans_class->start = GST_DEBUG_FUNCPTR (gst_mcvt_verify_start);
  trans_class->stop = GST_DEBUG_FUNCPTR (gst_mcvt_verify_stop);
  trans_class->sink_event = GST_DEBUG_FUNCPTR (gst_mcvt_verify_sink_event);
  filter_class->transform_frame_ip = GST_DEBUG_FUNCPTR (gst_mcvt_verify_transform_frame_ip);

  GST_DEBUG_CATEGORY_INIT (gst_mcvt_verify_debug, "mcvtverify", 0, "MCVT Siamese verifier");
}

static void
gst_mcvt_verify_init (GstMcvtVerify *self)
{
  mcvt_image_reader_init (GST_BASE_TRANSFORM (self));
  self->dnn_threads = DEFAULT_PROP_DNN_THREADS;
}
