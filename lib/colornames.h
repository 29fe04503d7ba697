/* The Colour-Names cue: van de Weijer et al.'s mapping of RGB to 10 colour
 * name probabilities ("Learning Color Names for Real-World Applications",
 * IEEE TIP 2009), in the normalised form CN and fDSST trackers use. */
#ifndef MCVT_COLORNAMES_H
#define MCVT_COLORNAMES_H

#include "mcvt.h"

#define MCVT_CN_CHANNELS 10
#define MCVT_CN_ENTRIES 32768  /* 32 levels per channel: index (R>>3) + 32 (G>>3) + 1024 (B>>3) */

typedef struct {
  float table[MCVT_CN_ENTRIES][MCVT_CN_CHANNELS];
} McvtColorNames;

/* Reads the table from @path: raw little-endian float32, 32768 rows x 10
 * columns (w2crs.f32). A missing, short, long or non-finite file is an error
 * naming the path. Returns NULL on error; free with mcvt_colornames_free(). */
McvtColorNames *mcvt_colornames_load (const char *path, McvtError *error);

void mcvt_colornames_free (McvtColorNames *cn);

/* Writes MCVT_CN_CHANNELS planes of (height / cell) x (width / cell) cells:
 * each pixel of interleaved RGB (0..255) mapped through the table, averaged
 * over the cell. */
void mcvt_cn_cells (const McvtColorNames *cn, const float *rgb, int width,
    int height, int cell, float *out);

#endif
