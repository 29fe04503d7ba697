/* libmcvt's Colour-Names table loader (lib/colornames.c,
 * mcvt_colornames_load()) on a file built from the input, then
 * mcvt_cn_cells() over a small patch with the table it loaded.
 *
 * A whole table is 1310720 bytes, far more than an input, so the first
 * byte chooses the file: even, the rest of the input is the file as it is
 * (short files); odd, the rest of the input (from the third byte) repeated
 * to the table's size, give or take the second byte (0..127: exactly the
 * size; 128..255: 64 bytes short to 63 bytes long). Odd with a table of
 * finite floats loads. */
#include "fuzz-common.h"

#include "colornames.h"

#include <math.h>

#define TABLE_BYTES (sizeof ((McvtColorNames *) 0)->table)

int
LLVMFuzzerTestOneInput (const uint8_t *data, size_t size)
{
  static uint8_t *file;
  const char *path = fuzz_temp_path ("colornames");
  size_t file_size;
  McvtError error = { 0 };

  if (size < 1)
    return 0;
  if (!file && !(file = malloc (TABLE_BYTES + 64)))
    abort ();
  if (!(data[0] & 1)) {
    fuzz_write_file (path, data + 1, size - 1);
  } else {
    int delta = size < 2 || data[1] < 128 ? 0 : (int) data[1] - 192;
    const uint8_t *fill = data + 2;
    size_t n = size > 2 ? size - 2 : 0;
    file_size = TABLE_BYTES + delta;
    /* the pattern once, then doubled */
    size_t done = n < file_size ? n : file_size;
    if (n)
      memcpy (file, fill, done);
    else
      memset (file, 0, done = file_size);
    while (done < file_size) {
      size_t k = done < file_size - done ? done : file_size - done;
      memcpy (file + done, file, k);
      done += k;
    }
    fuzz_write_file (path, file, file_size);
  }

  McvtColorNames *cn = mcvt_colornames_load (path, &error);
  if (!cn) {
    FUZZ_CHECK (error.code != MCVT_OK);
    FUZZ_CHECK (memchr (error.message, '\0', sizeof error.message) != NULL);
    return 0;
  }
  /* A table that loads holds only finite numbers. */
  for (int i = 0; i < MCVT_CN_ENTRIES; i += 97)
    for (int c = 0; c < MCVT_CN_CHANNELS; c++)
      FUZZ_CHECK (isfinite (cn->table[i][c]));

  /* An 8 x 8 patch of 0..255 RGB from the input, 2 x 2 cells of 4. */
  float rgb[8 * 8 * 3], out[MCVT_CN_CHANNELS * 2 * 2];
  for (int i = 0; i < 8 * 8 * 3; i++)
    rgb[i] = (float) data[i % size] + (float) (i % 7) / 7.f;
  mcvt_cn_cells (cn, rgb, 8, 8, 4, out);
  mcvt_colornames_free (cn);
  return 0;
}
