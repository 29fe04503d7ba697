/* The grayscale cue: luma per 4x4 cell. */
#ifndef MCVT_GRAY_H
#define MCVT_GRAY_H

/* Writes one channel of (height / cell) x (width / cell) cells: the mean over
 * each cell of G = 0.299 R + 0.587 G + 0.114 B, scaled from 0..255 to
 * -0.5..0.5. @rgb is interleaved RGB in 0..255. */
void mcvt_gray_cells (const float *rgb, int width, int height, int cell,
    float *out);

#endif
