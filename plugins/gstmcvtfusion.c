/**
 * SECTION:element-mcvtfusion
 * @title: mcvtfusion
 *
 * The third MCVT stage (docs/architecture.md): the cues' response maps,
 * normalised by their softmax, are multiplied and the peak of the product
 * is the predicted position (mcvt_tracker_fuse). The prediction goes into
 * the shared context and into the buffer's stage meta, for the verifier
 * branch, which may check it frames later. Frames that carry no track pass
 * untouched.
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

GST_DEBUG_CATEGORY_STATIC (gst_mcvt_fusion_debug);
#define GST_CAT_DEFAULT gst_mcvt_fusion_debug

#define CAPS GST_VIDEO_CAPS_MAKE (MCVT_VIDEO_FORMATS)

static GstStaticPadTemplate sink_template = GST_STATIC_PAD_TEMPLATE ("sink",
    GST_PAD_SINK, GST_PAD_ALWAYS, GST_STATIC_CAPS (CAPS));
static GstStaticPadTemplate src_template = GST_STATIC_PAD_TEMPLATE ("src",
    GST_PAD_SRC, GST_PAD_ALWAYS, GST_STATIC_CAPS (CAPS));

G_DEFINE_TYPE (GstMcvtFusion, gst_mcvt_fusion, GST_TYPE_VIDEO_FILTER);
GST_ELEMENT_REGISTER_DEFINE (mcvtfusion, "mcvtfusion", GST_RANK_NONE, GST_TYPE_MCVT_FUSION);

/* --------------------------------------------------------------- frame */

/* Runs under the context's lock (gst_mcvt_stage_run). */
static void
fuse (GstMcvtContext *ctx, GstMcvtStageMeta *meta, const McvtImage *image, gpointer data)
{
  mcvt_tracker_fuse (ctx->tracker, image, &ctx->result);
  /* The verifier branch reads the prediction from the frame's own meta:
   * by the time it runs, the context may hold a later frame. */
  meta->box = ctx->result.predicted;
}

static GstFlowReturn
gst_mcvt_fusion_transform_frame_ip (GstVideoFilter *filter, GstVideoFrame *frame)
{
  McvtImage image;

  if (!mcvt_image_from_video_frame (&image, frame)) {
    GST_ELEMENT_ERROR (filter, STREAM, FORMAT, (NULL), ("unexpected format %s",
            gst_video_format_to_string (GST_VIDEO_FRAME_FORMAT (frame))));
    return GST_FLOW_NOT_NEGOTIATED;
  }
  return gst_mcvt_stage_run (GST_ELEMENT (filter),
      gst_buffer_get_mcvt_stage_meta (frame->buffer), &image, MCVT_STAGE_RESPONDED,
      MCVT_STAGE_FUSED, fuse, NULL);
}

/* ------------------------------------------------------------- class */

static void
gst_mcvt_fusion_class_init (GstMcvtFusionClass *klass)
{
  GstElementClass *element_class = GST_ELEMENT_CLASS (klass);
  GstBaseTransformClass *trans_class = GST_BASE_TRANSFORM_CLASS (klass);
  GstVideoFilterClass *filter_class = GST_VIDEO_FILTER_CLASS (klass);

  gst_element_class_set_static_metadata (element_class, "MCVT fusion stage",
      "Filter/Analyzer/Video",
      "Fuses the MCVT cues' responses into the predicted box. Example: gst-launch-1.0 "
      "videotestsrc num-buffers=60 pattern=ball ! "
      "video/x-raw,width=320,height=240,framerate=120/1 ! mcvtfeatures "
      "init-box=135,95,50,50 ! mcvtcftrack ! mcvtfusion ! mcvtgate ! tee name=t ! "
      "queue ! mcvtverify ! fakesink t. ! mcvtupdate mode=sync ! fakesink",
      "The mcvt project");
  gst_element_class_add_static_pad_template (element_class, &sink_template);
  gst_element_class_add_static_pad_template (element_class, &src_template);

  trans_class->prepare_output_buffer =
      GST_DEBUG_FUNCPTR (gst_mcvt_stage_prepare_output_buffer);
  filter_class->transform_frame_ip = GST_DEBUG_FUNCPTR (gst_mcvt_fusion_transform_frame_ip);

  GST_DEBUG_CATEGORY_INIT (gst_mcvt_fusion_debug, "mcvtfusion", 0, "MCVT fusion stage");
}

static void
gst_mcvt_fusion_init (GstMcvtFusion *self)
{
  /* Every frame belongs to the track: no QoS drops. */
  gst_base_transform_set_qos_enabled (GST_BASE_TRANSFORM (self), FALSE);
  gst_base_transform_set_passthrough (GST_BASE_TRANSFORM (self), TRUE);
}
