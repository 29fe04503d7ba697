/* Decoding JPEG frames with libjpeg into packed 8-bit BGR, the layout both
 * MCVT (MCVT_FORMAT_BGR) and OpenCV's trackers (CV_8UC3) take, or into the
 * I420 planes GStreamer's jpegdec gives. By default the BGR pixels are those
 * cv::imread (IMREAD_COLOR) gives on the same libjpeg-turbo: the same output
 * colour space, the default (JDCT_ISLOW) inverse DCT and fancy upsampling;
 * BenchIdct picks the other inverse DCT. */
#ifndef BENCH_FRAMES_H
#define BENCH_FRAMES_H

#include <glib.h>
#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* How frames are decoded. */
typedef enum {
  BENCH_PIXELS_BGR,   /* packed BGR, what cv::imread gives (the default) */
  /* The Y, U and V planes straight out of the JPEG's 4:2:0 data, as
   * GStreamer's jpegdec gives them with its default (fast integer) inverse
   * DCT: a pipeline `multifilesrc ! jpegdec ! mcvt...` sees these pixels. */
  BENCH_PIXELS_I420,
} BenchPixels;

/* Which inverse DCT libjpeg runs. They differ by about one grey level per
 * pixel: decoding a sequence with each tells a result that turns on a
 * decoder's rounding from one that does not (docs/protocol.md). */
typedef enum {
  BENCH_IDCT_DEFAULT,  /* each decoding's own: cv::imread's slow one for BGR,
                        * jpegdec's fast one for I420 */
  BENCH_IDCT_SLOW,     /* JDCT_ISLOW (jpegdec idct-method=islow) */
  BENCH_IDCT_FAST,     /* JDCT_IFAST (jpegdec's default) */
  BENCH_IDCT_FLOAT,    /* JDCT_FLOAT (jpegdec idct-method=float) */
} BenchIdct;

/* How a run decodes its frames. */
typedef struct {
  BenchPixels pixels;
  BenchIdct idct;
} BenchDecoding;

/* One decoded frame: packed 8-bit BGR, @stride bytes per row. The pixels
 * belong to the frame and stay valid until the next load or the free. One
 * frame is meant to be loaded with every frame of a sequence in turn: its
 * buffer is allocated again only when a frame needs more room. */
typedef struct {
  int width, height, stride;
  const uint8_t *data;
  const char *warning;  /* what libjpeg warned about in this frame without it
                         * losing data (e.g. extraneous bytes), or NULL */
  void *priv;           /* the decoder and the pixel buffer */
  /* BENCH_PIXELS_I420: the planes (data is planes[0], stride strides[0]) */
  BenchPixels pixels;
  const uint8_t *planes[3];
  int strides[3];
} BenchFrame;

/* The inverse DCT @decoding runs: its own, or the decoding's default
 * (BENCH_IDCT_SLOW or BENCH_IDCT_FAST, never BENCH_IDCT_DEFAULT). */
BenchIdct bench_decoding_idct (BenchDecoding decoding);

/* A frame with no pixels yet, to be filled by bench_frame_load() as
 * @decoding says. */
BenchFrame *bench_frame_new (BenchDecoding decoding);

/* Decodes the JPEG file @path into @frame as BGR (grey JPEGs are expanded)
 * or I420 (only 4:2:0 colour JPEGs, else an error naming @path).
 * Fails, naming @path, when the file cannot be read, is not a JPEG (other
 * formats are named: "only JPEG frames are supported"), holds CMYK, or its
 * data is damaged (truncated, corrupt entropy-coded data): a frame partly
 * filled in by the decoder would be scored as if it were real. On failure
 * @frame holds no pixels. */
bool bench_frame_load (BenchFrame *frame, const char *path, GError **error);

/* The size of the JPEG file @path from its header alone, without decoding
 * it (@frame's decoder is used; its pixels are left as they are). Fails,
 * naming @path, as bench_frame_load() does on a file that is not a JPEG or
 * whose header is damaged. */
bool bench_frame_read_size (BenchFrame *frame, const char *path, int *width, int *height,
    GError **error);

/* Frees @frame and its pixels; NULL is allowed. */
void bench_frame_free (BenchFrame *frame);

#ifdef __cplusplus
}
#endif

#endif
