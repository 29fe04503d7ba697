/* fHOG: Felzenszwalb et al.'s histogram-of-gradients cell features
 * ("Object Detection with Discriminatively Trained Part Based Models",
 * PAMI 2010, section 6), 31 channels per cell. */
#ifndef MCVT_FHOG_H
#define MCVT_FHOG_H

#include <stddef.h>

#define MCVT_FHOG_CHANNELS 31
#define MCVT_FHOG_SENSITIVE_BINS 18   /* channels 0..17: orientation over 0..360 degrees */
#define MCVT_FHOG_INSENSITIVE_BINS 9  /* channels 18..26: orientation over 0..180 degrees */
                                      /* channels 27..30: the four texture (gradient energy) features */

/* Bytes of scratch memory mcvt_fhog() needs for a @width x @height image. */
size_t mcvt_fhog_scratch_size (int width, int height, int cell_size);

/* Computes fHOG of an interleaved float image of @channels (1 or 3) channels,
 * any value range (the features are contrast-normalised). At every pixel the
 * gradient is the centred difference of the channel with the largest
 * magnitude; orientation 0 points along +x, angles grow towards +y (image rows
 * grow downwards). Writes (height / cell_size) x (width / cell_size) cells
 * (integer division), planar: out[c * rows * cols + row * cols + col].
 * @scratch holds mcvt_fhog_scratch_size() bytes; nothing is allocated. */
void mcvt_fhog (const float *image, int width, int height, int channels,
    int cell_size, float *out, void *scratch);

#endif
