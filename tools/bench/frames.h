/* Decoding frames with OpenCV's imgcodecs, behind a C API, and the OpenCV
 * run-time settings the benchmark controls. */
#ifndef BENCH_FRAMES_H
#define BENCH_FRAMES_H

#include <glib.h>
#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* One decoded frame: packed 8-bit BGR, @stride bytes per row. The pixels
 * belong to the frame and stay valid until the next load or the free. */
typedef struct {
  int width, height, stride;
  const uint8_t *data;
  void *priv;  /* the cv::Mat holding the pixels */
} BenchFrame;

/* A frame with no pixels yet, to be filled by bench_frame_load(). */
BenchFrame *bench_frame_new (void);

/* Decodes the image file @path into @frame as BGR (grey images are
 * expanded). Fails, naming @path, when the file cannot be read or decoded. */
bool bench_frame_load (BenchFrame *frame, const char *path, GError **error);

/* Frees @frame and its pixels; NULL is allowed. */
void bench_frame_free (BenchFrame *frame);

/* Sets how many threads OpenCV's parallel loops may use (cv::setNumThreads;
 * 1 keeps every tracker on the calling thread) and returns what OpenCV then
 * reports (cv::getNumThreads). */
int bench_opencv_set_threads (int threads);

/* OpenCV's version string, for the report. */
const char *bench_opencv_version (void);

#ifdef __cplusplus
}
#endif

#endif
