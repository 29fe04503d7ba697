/**
 * SECTION:element-mcvtfusion
 * @title: mcvtfusion
 *
 * The third MCVT stage (docs/architecture.md): the cues' response maps,
 * normalised by their softmax, are multiplied and the peak of the product
 * is the predicted position (mcvt_tracker_fuse). The prediction goes into
 * the shared context and into the buffer's stage meta, for the verifier
 * branch, which may check it frames later. Frames that carry no track pass
 * untouched. With response-map, each fused frame also gets a
 * #GstMcvtResponseMeta with the fused map, centred and at most 64 x 64
 * (for mcvtoverlay's show-response; it travels on through mcvtupdate).
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 videotestsrc num-buffers=60 pattern=ball ! video/x-raw,width=320,height=240,framerate=120/1 ! mcvtfeatures init-box=135,95,50,50 ! mcvtcftrack ! mcvtfusion ! mcvtgate ! tee name=t ! queue ! mcvtverify ! fakesink t. ! mcvtupdate mode=sync ! fakesink
 * ]|
 * The fused prediction of the ball's position, frame by frame.
 */
#include "gstmcvtfusion.h"

#include "mcvtcontext.h"
#include "mcvtimage.h"
#include "mcvtresponse.h"

GST_DEBUG_CATEGORY_STATIC (gst_mcvt_fusion_debug);
#define GST_CAT_DEFAULT gst_mcvt_fusion_debug

#define DEFAULT_PROP_RESPONSE_MAP MCVT_RESPONSE_MAP_DEFAULT

enum {
  PROP_0,
  PROP_RESPONSE_MAP,
};

G_DEFINE_TYPE (GstMcvtFusion, gst_mcvt_fusion, GST_TYPE_VIDEO_FILTER);
GST_ELEMENT_REGISTER_DEFINE (mcvtfusion, "mcvtfusion", GST_RANK_NONE, GST_TYPE_MCVT_FUSION);

/* --------------------------------------------------------------- frame */

/* Runs under the context's lock (gst_mcvt_stage_run). @data: the frame's
 * buffer when it must carry the fused map, else NULL. */
static void
fuse (GstMcvtContext *ctx, GstMcvtStageMeta *meta, const McvtImage *image, gpointer data)
{
  mcvt_tracker_fuse (ctx->tracker, image, &ctx->result);
  /* The verifier branch reads the prediction from the frame's own meta:
   * by the time it runs, the context may hold a later frame. */
  meta->box = ctx->result.predicted;
  /* Now, under the lock: the map is the shared tracker's until the next fuse. */
  if (data)
    mcvt_response_attach (data, meta->track_id, ctx->tracker);
}

static GstFlowReturn
gst_mcvt_fusion_transform_frame_ip (GstVideoFilter *filter, GstVideoFrame *frame)
{
  GstMcvtFusion *self = GST_MCVT_FUSION (filter);
  McvtImage image;
  gboolean response_map;

  GST_OBJECT_LOCK (self);
  response_map = self->response_map;
  GST_OBJECT_UNLOCK (self);
  if (!mcvt_image_from_video_frame_or_error (GST_ELEMENT (filter), &image, frame))
    return GST_FLOW_NOT_NEGOTIATED;
  return gst_mcvt_stage_run (GST_ELEMENT (filter),
      gst_buffer_get_mcvt_stage_meta (frame->buffer), &image, MCVT_STAGE_RESPONDED,
      MCVT_STAGE_FUSED, fuse, response_map ? frame->buffer : NULL);
}

/* ---------------------------------------------------------- properties */

static void
gst_mcvt_fusion_set_property (GObject *object, guint prop_id, const GValue *value,
    GParamSpec *pspec)
{
  GstMcvtFusion *self = GST_MCVT_FUSION (object);

  GST_OBJECT_LOCK (self);
  switch (prop_id) {
    case PROP_RESPONSE_MAP:
      self->response_map = g_value_get_boolean (value);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK (self);
}

static void
gst_mcvt_fusion_get_property (GObject *object, guint prop_id, GValue *value,
    GParamSpec *pspec)
{
  GstMcvtFusion *self = GST_MCVT_FUSION (object);

  GST_OBJECT_LOCK (self);
  switch (prop_id) {
    case PROP_RESPONSE_MAP:
      g_value_set_boolean (value, self->response_map);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK (self);
}

/* ------------------------------------------------------------- class */

static void
gst_mcvt_fusion_class_init (GstMcvtFusionClass *klass)
{
  GObjectClass *gobject_class = G_OBJECT_CLASS (klass);
  GstElementClass *element_class = GST_ELEMENT_CLASS (klass);
  GstBaseTransformClass *trans_class = GST_BASE_TRANSFORM_CLASS (klass);
  GstVideoFilterClass *filter_class = GST_VIDEO_FILTER_CLASS (klass);

  gobject_class->set_property = gst_mcvt_fusion_set_property;
  gobject_class->get_property = gst_mcvt_fusion_get_property;
  g_object_class_install_property (gobject_class, PROP_RESPONSE_MAP,
      mcvt_response_param_response_map ());

  gst_element_class_set_static_metadata (element_class, "MCVT fusion stage",
      "Filter/Analyzer/Video",
      "Fuses the MCVT cues' responses into the predicted box. Example: gst-launch-1.0 "
      "videotestsrc num-buffers=60 pattern=ball ! "
      "video/x-raw,width=320,height=240,framerate=120/1 ! mcvtfeatures "
      "init-box=135,95,50,50 ! mcvtcftrack ! mcvtfusion ! mcvtgate ! tee name=t ! "
      "queue ! mcvtverify ! fakesink t. ! mcvtupdate mode=sync ! fakesink",
      "The mcvt project");
  mcvt_image_reader_class_init (trans_class, TRUE);

  filter_class->transform_frame_ip = GST_DEBUG_FUNCPTR (gst_mcvt_fusion_transform_frame_ip);

  GST_DEBUG_CATEGORY_INIT (gst_mcvt_fusion_debug, "mcvtfusion", 0, "MCVT fusion stage");
}

static void
gst_mcvt_fusion_init (GstMcvtFusion *self)
{
  mcvt_image_reader_init (GST_BASE_TRANSFORM (self));
  self->response_map = DEFAULT_PROP_RESPONSE_MAP;
}
