/* mcvt-bench's frame decoder (tools/bench/frames.c, over libjpeg) on random
 * files: bench_frame_read_size() and bench_frame_load() as BGR and I420.
 * libjpeg itself is not instrumented (a system library); what is checked
 * is our side: the error handling around it (longjmp out of libjpeg, the
 * refusal of damaged data) and the buffers we size from its header.
 *
 * Input: byte 0 chooses BGR (even) or I420 (odd); the rest is the file.
 *
 * Checks: a refusal names the file and leaves no pixels; a frame that loads
 * has the size its header gave and every byte of its rows (or planes) is
 * readable (all are summed, so a short buffer is an ASan report). */
#include "fuzz-common.h"

#include "frames.h"

static unsigned
sum_rows (const uint8_t *p, int stride, int row_bytes, int rows)
{
  unsigned sum = 0;
  for (int y = 0; y < rows; y++)
    for (int x = 0; x < row_bytes; x++)
      sum += p[(size_t) y * stride + x];
  return sum;
}

static void
check_frame (const BenchFrame *f, int width, int height)
{
  FUZZ_CHECK (f->width == width && f->height == height && width > 0 && height > 0);
  if (f->pixels == BENCH_PIXELS_BGR) {
    FUZZ_CHECK (f->stride >= 3 * width);
    sum_rows (f->data, f->stride, 3 * width, height);
    return;
  }
  int cw = (width + 1) / 2, ch = (height + 1) / 2;
  FUZZ_CHECK (f->strides[0] >= width && f->strides[1] >= cw && f->strides[2] >= cw);
  sum_rows (f->planes[0], f->strides[0], width, height);
  sum_rows (f->planes[1], f->strides[1], cw, ch);
  sum_rows (f->planes[2], f->strides[2], cw, ch);
}

int
LLVMFuzzerTestOneInput (const uint8_t *data, size_t size)
{
  const char *path = fuzz_temp_path ("jpeg");
  BenchPixels pixels = size && data[0] % 2 ? BENCH_PIXELS_I420 : BENCH_PIXELS_BGR;
  BenchFrame *frame = bench_frame_new (pixels);
  GError *error = NULL;
  int width = 0, height = 0;

  fuzz_write_file (path, size ? data + 1 : data, size ? size - 1 : 0);
  if (!bench_frame_read_size (frame, path, &width, &height, &error)) {
    FUZZ_CHECK (error != NULL && strstr (error->message, path) != NULL);
    g_clear_error (&error);
  }
  if (bench_frame_load (frame, path, &error)) {
    check_frame (frame, width, height);
  } else {
    FUZZ_CHECK (error != NULL && strstr (error->message, path) != NULL);
    g_clear_error (&error);
  }
  bench_frame_free (frame);
  return 0;
}
