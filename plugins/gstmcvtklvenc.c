/**
 * SECTION:element-mcvtklvenc
 * @title: mcvtklvenc
 *
 * Turns each video frame into one KLV buffer (meta/x-klv, SMPTE 336M) with
 * the frame's PTS, DTS and duration, for mpegtsmux to carry beside the
 * video, frame-accurate: the receiving mcvtklvdec matches the two by PTS.
 * Every frame gets a buffer, tracked or not, so the ground knows each
 * frame the board sent.
 *
 * The buffer holds a MISB ST 0601 UAS Datalink local set: the frame's
 * capture time in UTC (tag 2, the precision time stamp: the buffer's
 * timestamp/x-unix reference meta when it has one, else the pipeline
 * clock's time of the frame (base time + running time) carried over to
 * the wall clock, or the time it passes here when that lies ahead of the
 * clock (a file read faster than it plays) or there is no clock; the
 * source's liveness is not checked), the ST 0601 version (tag 65), a MISB ST 0903 VMTI local set (tag
 * 74: version, the counts of targets, the frame number, the frame size
 * and, on a frame with a #GstMcvtMeta whose box is in the frame, one
 * VTarget with the track id, the centroid and the corners of the box as
 * pixel numbers and the confidence level in percent) and the checksum
 * (tag 1). On a frame with a #GstMcvtMeta a second packet of the
 * project's own key follows: the track id, the state, the confidence and
 * the box at full precision, which ST 0903 has no fields for. The exact
 * tags are in docs/ground-station.md.
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 -e videotestsrc num-buffers=60 pattern=ball ! video/x-raw,width=320,height=240,framerate=120/1 ! mcvttrack init-box=135,95,50,50 ! mcvtresults location=ball-board.txt ! tee name=t t. ! queue ! videoconvert ! x264enc tune=zerolatency ! h264parse ! mux. t. ! queue ! mcvtklvenc ! mux. mpegtsmux name=mux ! filesink location=ball.ts
 * ]|
 * Writes the track to ball-board.txt and an MPEG-TS file with the H.264
 * video and the track as KLV.
 */
#include "gstmcvtklvenc.h"

#include "gstmcvtmeta.h"
#include "mcvtcapturetime.h"
#include "mcvtklvcodec.h"

GST_DEBUG_CATEGORY_STATIC (gst_mcvt_klv_enc_debug);
#define GST_CAT_DEFAULT gst_mcvt_klv_enc_debug

/* Any video: only the metas and the size are read. */
#define SINK_CAPS "video/x-raw(ANY)"
/* parsed: one buffer is whole packets (what mpegtsmux asks for). */
#define SRC_CAPS "meta/x-klv, parsed = (boolean) true"

static GstStaticPadTemplate sink_template = GST_STATIC_PAD_TEMPLATE ("sink",
    GST_PAD_SINK, GST_PAD_ALWAYS, GST_STATIC_CAPS (SINK_CAPS));
static GstStaticPadTemplate src_template = GST_STATIC_PAD_TEMPLATE ("src",
    GST_PAD_SRC, GST_PAD_ALWAYS, GST_STATIC_CAPS (SRC_CAPS));

G_DEFINE_TYPE (GstMcvtKlvEnc, gst_mcvt_klv_enc, GST_TYPE_BASE_TRANSFORM);
GST_ELEMENT_REGISTER_DEFINE (mcvtklvenc, "mcvtklvenc", GST_RANK_NONE, GST_TYPE_MCVT_KLV_ENC);

/* ---------------------------------------------------------------- frame */

static void
describe_frame (GstMcvtKlvEnc *self, GstBuffer *video, McvtKlvFrame *frame)
{
  GstBaseTransform *trans = GST_BASE_TRANSFORM (self);
  GstMcvtMeta *meta = gst_buffer_get_mcvt_meta (video);

  mcvt_klv_frame_init (frame);
  if (!mcvt_capture_time_get (video, &frame->timestamp_us))
    frame->timestamp_us = mcvt_capture_time_estimate (GST_ELEMENT (self),
        gst_segment_to_running_time (&trans->segment, GST_FORMAT_TIME, GST_BUFFER_PTS (video)));
  frame->frame_number = self->frame++;
  frame->width = MAX (self->width, 0);
  frame->height = MAX (self->height, 0);
  if (meta)
    mcvt_klv_frame_set_meta (frame, meta);
}

/* The KLV buffer replaces the video buffer: a new one, with its times. */
static GstFlowReturn
gst_mcvt_klv_enc_prepare_output_buffer (GstBaseTransform *trans, GstBuffer *video,
    GstBuffer **out)
{
  GstMcvtKlvEnc *self = GST_MCVT_KLV_ENC (trans);
  McvtKlvFrame frame;

  describe_frame (self, video, &frame);
  g_byte_array_set_size (self->bytes, 0);
  mcvt_klv_write (&frame, self->bytes);
  *out = gst_buffer_new_memdup (self->bytes->data, self->bytes->len);
  gst_buffer_copy_into (*out, video, GST_BUFFER_COPY_TIMESTAMPS, 0, -1);
  GST_LOG_OBJECT (self, "frame %" G_GUINT64_FORMAT ": %u bytes of KLV%s", frame.frame_number,
      self->bytes->len, frame.has_track ? ", with the track" : "");
  return GST_FLOW_OK;
}

/* The work is all in prepare_output_buffer. */
static GstFlowReturn
gst_mcvt_klv_enc_transform (GstBaseTransform *trans, GstBuffer *in, GstBuffer *out)
{
  return GST_FLOW_OK;
}

/* ------------------------------------------------------------ caps */

static GstCaps *
gst_mcvt_klv_enc_transform_caps (GstBaseTransform *trans, GstPadDirection direction,
    GstCaps *caps, GstCaps *filter)
{
  GstStaticPadTemplate *other = direction == GST_PAD_SINK ? &src_template : &sink_template;
  GstCaps *result = gst_static_pad_template_get_caps (other);

  if (filter) {
    GstCaps *cut = gst_caps_intersect_full (filter, result, GST_CAPS_INTERSECT_FIRST);
    gst_caps_unref (result);
    result = cut;
  }
  return result;
}

static gboolean
gst_mcvt_klv_enc_set_caps (GstBaseTransform *trans, GstCaps *incaps, GstCaps *outcaps)
{
  GstMcvtKlvEnc *self = GST_MCVT_KLV_ENC (trans);
  GstStructure *s = gst_caps_get_structure (incaps, 0);

  self->width = self->height = 0;
  gst_structure_get_int (s, "width", &self->width);
  gst_structure_get_int (s, "height", &self->height);
  return TRUE;
}

/* No meta of the video goes onto the KLV. */
static gboolean
gst_mcvt_klv_enc_transform_meta (GstBaseTransform *trans, GstBuffer *outbuf, GstMeta *meta,
    GstBuffer *inbuf)
{
  return FALSE;
}

/* ------------------------------------------------------ events, states */

static gboolean
gst_mcvt_klv_enc_sink_event (GstBaseTransform *trans, GstEvent *event)
{
  GstMcvtKlvEnc *self = GST_MCVT_KLV_ENC (trans);

  if (GST_EVENT_TYPE (event) == GST_EVENT_FLUSH_STOP)
    self->frame = 0;
  return GST_BASE_TRANSFORM_CLASS (gst_mcvt_klv_enc_parent_class)->sink_event (trans, event);
}

static gboolean
gst_mcvt_klv_enc_start (GstBaseTransform *trans)
{
  GstMcvtKlvEnc *self = GST_MCVT_KLV_ENC (trans);

  self->frame = 0;
  self->width = self->height = 0;
  return TRUE;
}

static void
gst_mcvt_klv_enc_finalize (GObject *object)
{
  GstMcvtKlvEnc *self = GST_MCVT_KLV_ENC (object);

  g_byte_array_unref (self->bytes);
  G_OBJECT_CLASS (gst_mcvt_klv_enc_parent_class)->finalize (object);
}

static void
gst_mcvt_klv_enc_class_init (GstMcvtKlvEncClass *klass)
{
  GObjectClass *gobject_class = G_OBJECT_CLASS (klass);
  GstElementClass *element_class = GST_ELEMENT_CLASS (klass);
  GstBaseTransformClass *trans_class = GST_BASE_TRANSFORM_CLASS (klass);

  gobject_class->finalize = gst_mcvt_klv_enc_finalize;

  gst_element_class_set_static_metadata (element_class, "MCVT track to KLV",
      "Encoder/Metadata",
      "Turns each video frame's track (GstMcvtMeta) into a KLV buffer of the same PTS: "
      "MISB ST 0601 with its precision time stamp and an ST 0903 VMTI local set (frame "
      "number and size, the target's box and confidence), and the MCVT state in a "
      "local set of the project's; for mpegtsmux. Example: gst-launch-1.0 -e "
      "videotestsrc num-buffers=60 pattern=ball ! "
      "video/x-raw,width=320,height=240,framerate=120/1 ! mcvttrack init-box=135,95,50,50 "
      "! mcvtresults location=ball-board.txt ! tee name=t t. ! queue ! videoconvert ! x264enc "
      "tune=zerolatency ! h264parse ! mux. t. ! queue "
      "! mcvtklvenc ! mux. mpegtsmux name=mux ! filesink location=ball.ts",
      "The mcvt project");
  gst_element_class_add_static_pad_template (element_class, &sink_template);
  gst_element_class_add_static_pad_template (element_class, &src_template);

  trans_class->prepare_output_buffer =
      GST_DEBUG_FUNCPTR (gst_mcvt_klv_enc_prepare_output_buffer);
  trans_class->transform = GST_DEBUG_FUNCPTR (gst_mcvt_klv_enc_transform);
  trans_class->transform_caps = GST_DEBUG_FUNCPTR (gst_mcvt_klv_enc_transform_caps);
  trans_class->set_caps = GST_DEBUG_FUNCPTR (gst_mcvt_klv_enc_set_caps);
  trans_class->transform_meta = GST_DEBUG_FUNCPTR (gst_mcvt_klv_enc_transform_meta);
  trans_class->sink_event = GST_DEBUG_FUNCPTR (gst_mcvt_klv_enc_sink_event);
  trans_class->start = GST_DEBUG_FUNCPTR (gst_mcvt_klv_enc_start);
  /* Never the same caps on both sides: never passthrough. */
  trans_class->passthrough_on_same_caps = FALSE;

  GST_DEBUG_CATEGORY_INIT (gst_mcvt_klv_enc_debug, "mcvtklvenc", 0, "MCVT track to KLV");
}

static void
gst_mcvt_klv_enc_init (GstMcvtKlvEnc *self)
{
  self->bytes = g_byte_array_new ();
}
