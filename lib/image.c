/* McvtImage: a borrowed view of one frame in the formats cameras and
 * decoders produce. */
#include "image.h"
#include "error.h"

#include <stddef.h>

long
mcvt_image_row_bytes (McvtFormat format, int width)
{
  switch (format) {
    case MCVT_FORMAT_RGB:
    case MCVT_FORMAT_BGR:
      return 3L * width;
    case MCVT_FORMAT_RGBX:
    case MCVT_FORMAT_BGRX:
      return 4L * width;
    case MCVT_FORMAT_YUY2:
    case MCVT_FORMAT_UYVY:
      /* whole Y U Y V pairs: an odd last pixel has its pair's chroma */
      return 4L * ((width + 1L) / 2);
    case MCVT_FORMAT_I420:
    case MCVT_FORMAT_NV12:
    case MCVT_FORMAT_GRAY8:
      return width;  /* a byte of luma a pixel in plane 0 */
  }
  return 0;
}

static int
is_planar (McvtFormat format)
{
  return format == MCVT_FORMAT_I420 || format == MCVT_FORMAT_NV12;
}

McvtStatus
mcvt_image_init_packed (McvtImage *image, McvtFormat format, int width,
    int height, const uint8_t *data, int stride)
{
  if ((unsigned) format > MCVT_FORMAT_GRAY8 || is_planar (format))
    return MCVT_ERROR_UNSUPPORTED_FORMAT;
  if (stride < mcvt_image_row_bytes (format, width))
    return MCVT_ERROR_INVALID_ARGUMENT;
  image->format = format;
  image->width = width;
  image->height = height;
  image->plane[0] = data;
  image->stride[0] = stride;
  image->plane[1] = image->plane[2] = NULL;
  image->stride[1] = image->stride[2] = 0;
  return MCVT_OK;
}

/* GStreamer's default layout: rows padded to 4 bytes, planes back to back. */
static int
round_up_4 (int n)
{
  return (n + 3) & ~3;
}

McvtStatus
mcvt_image_init_planar (McvtImage *image, McvtFormat format, int width,
    int height, const uint8_t *data)
{
  int y_stride = round_up_4 (width);
  size_t y_size = (size_t) y_stride * height;  /* Y rows only, no plane padding */

  if (!is_planar (format))
    return MCVT_ERROR_UNSUPPORTED_FORMAT;
  if (width % 2 || height % 2)
    return MCVT_ERROR_INVALID_ARGUMENT;

  image->format = format;
  image->width = width;
  image->height = height;
  image->plane[0] = data;
  image->stride[0] = y_stride;
  if (format == MCVT_FORMAT_I420) {
    int c_stride = round_up_4 (width / 2);
    image->plane[1] = data + y_size;
    image->stride[1] = c_stride;
    image->plane[2] = image->plane[1] + (size_t) c_stride * (height / 2);
    image->stride[2] = c_stride;
  } else {
    image->plane[1] = data + y_size;
    image->stride[1] = y_stride;
    image->plane[2] = NULL;
    image->stride[2] = 0;
  }
  return MCVT_OK;
}

McvtStatus
mcvt_image_check (const McvtImage *im, McvtError *error)
{
  if (!im)
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT, "no image given");
  if ((unsigned) im->format > MCVT_FORMAT_GRAY8)
    return mcvt_set_error (error, MCVT_ERROR_UNSUPPORTED_FORMAT,
        "unsupported pixel format %d", (int) im->format);
  if (im->width < 1 || im->height < 1)
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT,
        "image %dx%d is empty", im->width, im->height);
  if (!im->plane[0] || (is_planar (im->format) && !im->plane[1])
      || (im->format == MCVT_FORMAT_I420 && !im->plane[2]))
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT, "image plane missing");
  if (im->stride[0] < mcvt_image_row_bytes (im->format, im->width))
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT,
        "image stride %d is shorter than a row of %d pixels (%ld bytes)", im->stride[0],
        im->width, mcvt_image_row_bytes (im->format, im->width));
  return MCVT_OK;
}
