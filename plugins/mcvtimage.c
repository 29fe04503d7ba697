/* GstVideoFrame to McvtImage. */
#include "mcvtimage.h"

static gboolean
mcvt_format_from_video_format (GstVideoFormat format, McvtFormat *out)
{
  switch (format) {
    case GST_VIDEO_FORMAT_RGB: *out = MCVT_FORMAT_RGB; return TRUE;
    case GST_VIDEO_FORMAT_BGR: *out = MCVT_FORMAT_BGR; return TRUE;
    case GST_VIDEO_FORMAT_RGBx: *out = MCVT_FORMAT_RGBX; return TRUE;
    case GST_VIDEO_FORMAT_BGRx: *out = MCVT_FORMAT_BGRX; return TRUE;
    case GST_VIDEO_FORMAT_I420: *out = MCVT_FORMAT_I420; return TRUE;
    case GST_VIDEO_FORMAT_NV12: *out = MCVT_FORMAT_NV12; return TRUE;
    case GST_VIDEO_FORMAT_YUY2: *out = MCVT_FORMAT_YUY2; return TRUE;
    case GST_VIDEO_FORMAT_UYVY: *out = MCVT_FORMAT_UYVY; return TRUE;
    case GST_VIDEO_FORMAT_GRAY8: *out = MCVT_FORMAT_GRAY8; return TRUE;
    default: return FALSE;
  }
}

gboolean
mcvt_image_from_video_frame (McvtImage *image, const GstVideoFrame *frame)
{
  /* Plane pointers and strides come from the frame, never from the default
   * layout: upstream may pad rows or place planes anywhere in memory. */
  if (!mcvt_format_from_video_format (GST_VIDEO_FRAME_FORMAT (frame), &image->format))
    return FALSE;
  image->width = GST_VIDEO_FRAME_WIDTH (frame);
  image->height = GST_VIDEO_FRAME_HEIGHT (frame);
  for (guint p = 0; p < 3; p++) {
    gboolean present = p < GST_VIDEO_FRAME_N_PLANES (frame);
    image->plane[p] = present ? GST_VIDEO_FRAME_PLANE_DATA (frame, p) : NULL;
    image->stride[p] = present ? GST_VIDEO_FRAME_PLANE_STRIDE (frame, p) : 0;
  }
  return TRUE;
}

gboolean
mcvt_image_from_video_frame_or_error (GstElement *element, McvtImage *image,
    const GstVideoFrame *frame)
{
  if (mcvt_image_from_video_frame (image, frame))
    return TRUE;
  GST_ELEMENT_ERROR (element, STREAM, FORMAT, (NULL), ("unexpected format %s",
          gst_video_format_to_string (GST_VIDEO_FRAME_FORMAT (frame))));
  return FALSE;
}

GstFlowReturn
mcvt_image_prepare_output_buffer (GstBaseTransform *trans, GstBuffer *input,
    GstBuffer **outbuf)
{
  *outbuf = gst_buffer_is_writable (input) ? input : gst_buffer_copy (input);
  return GST_FLOW_OK;
}

static GstStaticPadTemplate reader_sink_template = GST_STATIC_PAD_TEMPLATE ("sink",
    GST_PAD_SINK, GST_PAD_ALWAYS, GST_STATIC_CAPS (GST_VIDEO_CAPS_MAKE (MCVT_VIDEO_FORMATS)));
static GstStaticPadTemplate reader_src_template = GST_STATIC_PAD_TEMPLATE ("src",
    GST_PAD_SRC, GST_PAD_ALWAYS, GST_STATIC_CAPS (GST_VIDEO_CAPS_MAKE (MCVT_VIDEO_FORMATS)));

void
mcvt_image_reader_class_init (GstBaseTransformClass *klass, gboolean writes_meta)
{
  GstElementClass *element_class = GST_ELEMENT_CLASS (klass);

  gst_element_class_add_static_pad_template (element_class, &reader_sink_template);
  gst_element_class_add_static_pad_template (element_class, &reader_src_template);
  if (writes_meta)
    klass->prepare_output_buffer = GST_DEBUG_FUNCPTR (mcvt_image_prepare_output_buffer);
}

void
mcvt_image_reader_init (GstBaseTransform *trans)
{
  gst_base_transform_set_qos_enabled (trans, FALSE);
  gst_base_transform_set_passthrough (trans, TRUE);
}
