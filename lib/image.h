/* Internal checks on McvtImage shared by the tracker and the verifier. */
#ifndef MCVT_IMAGE_H
#define MCVT_IMAGE_H

#include "mcvt.h"

#ifdef __cplusplus
extern "C" {
#endif

/* MCVT_OK when @image names a known format, a non-empty size, the planes its
 * format needs and a first-plane stride covering a row of its width in its
 * format (3 bytes a pixel for RGB, 2 for YUY2, ...); otherwise an
 * error saying which. */
McvtStatus mcvt_image_check (const McvtImage *image, McvtError *error);

/* The bytes a row of @width pixels takes in plane 0 of @format (whole
 * Y U Y V pairs for 4:2:2, a byte of luma for the planar formats); 0 for a
 * format the library does not know. */
long mcvt_image_row_bytes (McvtFormat format, int width);

#ifdef __cplusplus
}
#endif

#endif
