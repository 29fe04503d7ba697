/* Loading the Siamese networks (mcvt_siamese_new(), lib/siamese.cpp) from
 * damaged ONNX files: the input is written to a file loaded as the
 * backbone (first byte even) or the head (odd), the other being the
 * default v2 file from $MCVT_ASSETS_DIR. OpenCV's ONNX parser and
 * protobuf are third-party and not instrumented; what is checked is our
 * loading path around them: no exception or crash escapes, and a file that
 * is refused is named in the message with a file error code. A damaged file
 * that still loads must then embed a template and evaluate a box on a small
 * frame without error.
 *
 * Slow by nature (each input is parsed by OpenCV, a pair that loads runs
 * the two networks): run with a stated time and a small -max_len, seeded
 * with the heads of the model files (fuzz/run.sh). */
#include "fuzz-common.h"

#include "siamese.h"

#include <stdbool.h>

#define SIDE 64

/* A grey frame with a brighter square: enough for one template and one
 * evaluation. */
static void
run_pair (McvtSiamese *s)
{
  static uint8_t pixels[SIDE * SIDE * 3];
  McvtImage image;
  McvtBox box = { 20, 20, 24, 24 };
  McvtSiameseVerdict verdict;
  McvtError error = { 0 };

  for (int i = 0; i < SIDE * SIDE; i++)
    memset (pixels + 3 * i, (i / SIDE) / 8 % 2 ? 200 : 60, 3);
  mcvt_image_init_packed (&image, MCVT_FORMAT_RGB, SIDE, SIDE, pixels, 3 * SIDE);
  FUZZ_CHECK (mcvt_siamese_set_template (s, &image, &box, &error) == MCVT_OK);
  FUZZ_CHECK (mcvt_siamese_evaluate (s, &image, &box, &verdict, &error) == MCVT_OK);
}

int
LLVMFuzzerTestOneInput (const uint8_t *data, size_t size)
{
  const char *path = fuzz_temp_path ("onnx");
  bool as_head = size && data[0] % 2;
  McvtError error = { 0 };

  fuzz_write_file (path, size ? data + 1 : data, size ? size - 1 : 0);
  McvtSiamese *s = mcvt_siamese_new (as_head ? NULL : path, as_head ? path : NULL, 1, &error);
  if (!s) {
    FUZZ_CHECK (error.code == MCVT_ERROR_BAD_FILE || error.code == MCVT_ERROR_IO
        || error.code == MCVT_ERROR_NO_MEMORY);
    FUZZ_CHECK (strstr (error.message, path) != NULL || error.code == MCVT_ERROR_NO_MEMORY);
    return 0;
  }
  run_pair (s);
  mcvt_siamese_free (s);
  return 0;
}
