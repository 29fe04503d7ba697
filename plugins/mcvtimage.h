/* A mapped GstVideoFrame seen as an McvtImage, without copying pixels. */
#ifndef MCVT_IMAGE_H
#define MCVT_IMAGE_H

#include <gst/base/gstbasetransform.h>
#include <gst/video/video.h>

#include "mcvt.h"

G_BEGIN_DECLS

/* The caps format list of the elements: the formats libmcvt reads, in
 * order of preference (a source that offers several gives the first):
 * colour before GRAY8, which leaves the Colour-Names cue only greys. */
#define MCVT_VIDEO_FORMATS "{ I420, NV12, YUY2, UYVY, RGB, BGR, RGBx, BGRx, GRAY8 }"

/* Fills @image with the planes and strides of @frame (which must stay
 * mapped while @image is used). Returns FALSE for a format libmcvt does not
 * read. */
gboolean mcvt_image_from_video_frame (McvtImage *image, const GstVideoFrame *frame);

/* The same, posting a stream error on @element for a format libmcvt does
 * not read (the caps exclude it; an element that skipped negotiation). */
gboolean mcvt_image_from_video_frame_or_error (GstElement *element, McvtImage *image,
    const GstVideoFrame *frame);

/* prepare_output_buffer of the elements that only read pixels: the
 * metadata needs a writable buffer, the pixels do not, and a shallow copy
 * shares the memory. (A write mapping of memory another element holds,
 * after a tee say, would copy every frame.) */
GstFlowReturn mcvt_image_prepare_output_buffer (GstBaseTransform *trans, GstBuffer *input,
    GstBuffer **outbuf);

/* The class side of the elements that read frames in place (mcvttrack and
 * the stages): sink and src pads on MCVT_VIDEO_FORMATS, and, when they add
 * metadata (@writes_meta), mcvt_image_prepare_output_buffer. */
void mcvt_image_reader_class_init (GstBaseTransformClass *klass, gboolean writes_meta);

/* Their instance side: passthrough (pixels are only read) and no QoS, since
 * every frame belongs to the track and to its results. */
void mcvt_image_reader_init (GstBaseTransform *trans);

G_END_DECLS

#endif
