/* Reading real frames for the tests (through OpenCV's imgcodecs). */
#ifndef MCVT_TEST_IMAGE_IO_H
#define MCVT_TEST_IMAGE_IO_H

#include <stdint.h>

#include "mcvt.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Decodes @path into newly allocated packed RGB (stride = 3 * width); NULL
 * when it cannot be read. Free with free(). */
uint8_t *test_load_rgb (const char *path, int *width, int *height);

/* Frame @index (1-based) of the OTB sequence folder @sequence: the index-th
 * file of img/ in name order. Returns a static path. */
const char *test_frame_path (const char *sequence, int index);

/* Reads line @index (1-based) of @sequence/groundtruth_rect.txt into box
 * (x, y, w, h); returns 0 on success. */
int test_groundtruth (const char *sequence, int index, double box[4]);

/* Converts packed RGB into @format (the test's own full-range BT.601 for
 * YUV, the conversion the library inverts; chroma that of the top-left
 * pixel of its block or pair; GRAY8 the luma) and fills @image over it.
 * Returns the malloc'd pixels, to free() after the image's last use. */
uint8_t *test_convert_rgb (const uint8_t *rgb, int w, int h, McvtFormat format,
    McvtImage *image);

#ifdef __cplusplus
}
#endif

#endif
