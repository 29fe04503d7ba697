/* mcvt-bench's box-file reader (tools/bench/boxfile.c): ground truth
 * (groundtruth_rect.txt) and stored results. The input is the file. What
 * is read is written back with bench_boxfile_write() and read again: the
 * same number of boxes, the same values to the ten digits written. */
#include "fuzz-common.h"

#include "boxfile.h"

#include <math.h>

static int
same (double a, double b)
{
  if (!isfinite (a) || !isfinite (b) || fabs (a) > 1e300)
    return 1;  /* NaN and inf are written as NaN; near DBL_MAX, %.10g rounds up to inf */
  return fabs (a - b) <= 1e-9 * fabs (a) + 1e-300;
}

int
LLVMFuzzerTestOneInput (const uint8_t *data, size_t size)
{
  const char *path = fuzz_temp_path ("boxfile");
  GError *error = NULL;

  fuzz_write_file (path, data, size);
  GArray *boxes = bench_boxfile_read (path, &error);
  if (!boxes) {
    FUZZ_CHECK (error != NULL && error->message != NULL);
    g_error_free (error);
    return 0;
  }
  FUZZ_CHECK (error == NULL);

  const char *out = fuzz_temp_path ("written");
  FUZZ_CHECK (bench_boxfile_write (out, (const BenchBox *) boxes->data, (int) boxes->len,
          &error));
  GArray *again = bench_boxfile_read (out, &error);
  FUZZ_CHECK (again != NULL);
  FUZZ_CHECK (again->len == boxes->len);
  for (guint i = 0; i < boxes->len; i++) {
    const BenchBox *a = &g_array_index (boxes, BenchBox, i);
    const BenchBox *b = &g_array_index (again, BenchBox, i);
    FUZZ_CHECK (same (a->x, b->x) && same (a->y, b->y) && same (a->w, b->w)
        && same (a->h, b->h));
  }
  g_array_free (again, TRUE);
  g_array_free (boxes, TRUE);
  return 0;
}
