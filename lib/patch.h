/* Sampling a search patch straight from a frame in its native format: only
 * the pixels under the patch are read, the frame is never converted whole. */
#ifndef MCVT_PATCH_H
#define MCVT_PATCH_H

#include <stddef.h>

#include "mcvt.h"

/* Bytes of scratch memory mcvt_sample_patch() needs. */
size_t mcvt_sample_patch_scratch_size (int out_width, int out_height);

/* Samples the rectangle of @src_width x @src_height frame pixels centred on
 * (@cx, @cy) into @out_width x @out_height interleaved RGB floats in 0..255,
 * by bilinear interpolation. Coordinates are continuous (pixel i covers
 * [i, i+1)); samples outside the frame take the nearest border pixel. YUV
 * (I420, NV12, YUY2, UYVY) is converted with full-range BT.601 (JPEG's
 * YCbCr); GRAY8 gives R = G = B = Y. @scratch holds
 * mcvt_sample_patch_scratch_size() bytes. */
void mcvt_sample_patch (const McvtImage *image, double cx, double cy,
    double src_width, double src_height, int out_width, int out_height,
    float *out, void *scratch);

#endif
