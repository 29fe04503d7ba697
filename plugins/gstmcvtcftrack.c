/**
 * SECTION:element-mcvtcftrack
 * @title: mcvtcftrack
 *
 * The second MCVT stage (docs/architecture.md): the fDSST translation filter
 * of each cue responds on the features mcvtfeatures extracted
 * (mcvt_tracker_respond): three response maps, their peaks, ISLRs and the
 * peaks' ratio to their recent mean, kept in the shared context for the
 * stages after it. Frames that carry no track pass untouched.
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 videotestsrc num-buffers=60 pattern=ball ! video/x-raw,width=320,height=240,framerate=120/1 ! mcvtfeatures init-box=135,95,50,50 ! mcvtcftrack ! mcvtfusion ! mcvtgate ! tee name=t ! queue ! mcvtverify ! fakesink t. ! mcvtupdate mode=sync ! fakesink
 * ]|
 * The response maps of the ball, judged by the gate and verified on their
 * own branch.
 */
#include "gstmcvtcftrack.h"

#include "mcvtcontext.h"
#include "mcvtimage.h"

GST_DEBUG_CATEGORY_STATIC (gst_mcvt_cf_track_debug);
#define GST_CAT_DEFAULT gst_mcvt_cf_track_debug

G_DEFINE_TYPE (GstMcvtCfTrack, gst_mcvt_cf_track, GST_TYPE_VIDEO_FILTER);
GST_ELEMENT_REGISTER_DEFINE (mcvtcftrack, "mcvtcftrack", GST_RANK_NONE, GST_TYPE_MCVT_CF_TRACK);

/* --------------------------------------------------------------- frame */

/* Runs under the context's lock (gst_mcvt_stage_run). */
static void
respond (GstMcvtContext *ctx, GstMcvtStageMeta *meta, const McvtImage *image, gpointer data)
{
  mcvt_tracker_respond (ctx->tracker, &ctx->result);
}

static GstFlowReturn
gst_mcvt_cf_track_transform_frame_ip (GstVideoFilter *filter, GstVideoFrame *frame)
{
  /* The filters respond on the features mcvtfeatures extracted: no pixels. */
  return gst_mcvt_stage_run (GST_ELEMENT (filter),
      gst_buffer_get_mcvt_stage_meta (frame->buffer), NULL, MCVT_STAGE_EXTRACTED,
      MCVT_STAGE_RESPONDED, respond, NULL);
}

/* ------------------------------------------------------------- class */

static void
gst_mcvt_cf_track_class_init (GstMcvtCfTrackClass *klass)
{
  GstElementClass *element_class = GST_ELEMENT_CLASS (klass);
  GstBaseTransformClass *trans_class = GST_BASE_TRANSFORM_CLASS (klass);
  GstVideoFilterClass *filter_class = GST_VIDEO_FILTER_CLASS (klass);

  gst_element_class_set_static_metadata (element_class, "MCVT correlation filters stage",
      "Filter/Analyzer/Video",
      "Runs the correlation filter of each MCVT cue on the frame's features: response "
      "maps, peaks and ISLRs. Example: gst-launch-1.0 videotestsrc num-buffers=60 "
      "pattern=ball ! video/x-raw,width=320,height=240,framerate=120/1 ! mcvtfeatures "
      "init-box=135,95,50,50 ! mcvtcftrack ! mcvtfusion ! mcvtgate ! tee name=t ! "
      "queue ! mcvtverify ! fakesink t. ! mcvtupdate mode=sync ! fakesink",
      "The mcvt project");
  mcvt_image_reader_class_init (trans_class, TRUE);

  filter_class->transform_frame_ip = GST_DEBUG_FUNCPTR (gst_mcvt_cf_track_transform_frame_ip);

  GST_DEBUG_CATEGORY_INIT (gst_mcvt_cf_track_debug, "mcvtcftrack", 0, "MCVT correlation filters stage");
}

static void
gst_mcvt_cf_track_init (GstMcvtCfTrack *self)
{
  mcvt_image_reader_init (GST_BASE_TRANSFORM (self));
}
