/* A mapped GstVideoFrame seen as an McvtImage, without copying pixels. */
#ifndef MCVT_IMAGE_H
#define MCVT_IMAGE_H

#include <gst/video/video.h>

#include "mcvt.h"

G_BEGIN_DECLS

/* The caps format list of the elements: the formats libmcvt reads. */
#define MCVT_VIDEO_FORMATS "{ I420, NV12, RGB, BGR, RGBx, BGRx }"

/* Fills @image with the planes and strides of @frame (which must stay
 * mapped while @image is used). Returns FALSE for a format libmcvt does not
 * read. */
gboolean mcvt_image_from_video_frame (McvtImage *image, const GstVideoFrame *frame);

G_END_DECLS

#endif
