#include "colornames.h"
#include "error.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static McvtStatus
read_table (FILE *f, const char *path, McvtColorNames *cn, McvtError *error)
{
  size_t expected = sizeof cn->table;
  size_t got = fread (cn->table, 1, expected, f);
  int extra = fgetc (f);

  /* A directory opens, and then fails to read (EISDIR): say so, not "found
   * 0 bytes". */
  if (got != expected && ferror (f))
    return mcvt_set_error (error, MCVT_ERROR_IO, "cannot read Colour-Names table %s: %s",
        path, strerror (errno));
  if (got != expected || extra != EOF)
    return mcvt_set_error (error, MCVT_ERROR_BAD_FILE,
        "Colour-Names table %s: expected %zu bytes (32768 x 10 float32), found %s%zu",
        path, expected, got == expected ? "more than " : "", got);
  for (int i = 0; i < MCVT_CN_ENTRIES; i++)
    for (int c = 0; c < MCVT_CN_CHANNELS; c++)
      if (!isfinite (cn->table[i][c]))
        return mcvt_set_error (error, MCVT_ERROR_BAD_FILE,
            "Colour-Names table %s: entry %d, %d is not a finite number", path, i, c);
  return MCVT_OK;
}

McvtColorNames *
mcvt_colornames_load (const char *path, McvtError *error)
{
  McvtColorNames *cn;
  FILE *f;

  if (!path) {
    mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT, "no Colour-Names table path given");
    return NULL;
  }
  /* An empty path is a setting left blank (colornames-location=""), not a
   * file: say so rather than fail to open "". */
  if (!*path) {
    mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT,
        "the Colour-Names table path is empty: give the w2crs.f32 file, or leave it unset "
        "for the default");
    return NULL;
  }
  f = fopen (path, "rb");
  if (!f) {
    mcvt_set_error (error, MCVT_ERROR_IO, "cannot open Colour-Names table %s: %s",
        path, strerror (errno));
    return NULL;
  }
  cn = malloc (sizeof *cn);
  if (!cn) {
    fclose (f);
    mcvt_set_error (error, MCVT_ERROR_NO_MEMORY, "out of memory reading %s", path);
    return NULL;
  }
  if (read_table (f, path, cn, error) != MCVT_OK) {
    free (cn);
    cn = NULL;
  }
  fclose (f);
  return cn;
}

void
mcvt_colornames_free (McvtColorNames *cn)
{
  free (cn);
}

static int
level_of (float v)
{
  int i = (int) v;  /* v in 0..255: truncation is the 8-bit value */
  return (i < 0 ? 0 : (i > 255 ? 255 : i)) >> 3;
}

void
mcvt_cn_cells (const McvtColorNames *cn, const float *rgb, int width,
    int height, int cell, float *out)
{
  int rows = height / cell, cols = width / cell;
  size_t plane = (size_t) rows * cols;
  float scale = 1.f / (cell * cell);

  for (int r = 0; r < rows; r++) {
    for (int c = 0; c < cols; c++) {
      float sum[MCVT_CN_CHANNELS] = { 0 };
      for (int y = r * cell; y < (r + 1) * cell; y++) {
        const float *px = rgb + ((size_t) y * width + c * cell) * 3;
        for (int x = 0; x < cell; x++, px += 3) {
          const float *names = cn->table[level_of (px[0])
              + 32 * level_of (px[1]) + 1024 * level_of (px[2])];
          for (int k = 0; k < MCVT_CN_CHANNELS; k++)
            sum[k] += names[k];
        }
      }
      for (int k = 0; k < MCVT_CN_CHANNELS; k++)
        out[k * plane + (size_t) r * cols + c] = sum[k] * scale;
    }
  }
}
