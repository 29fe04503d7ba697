#include "response.h"

#include <string.h>

/* Low-frequency bins of an axis of n: [0, positive) and [n - negative, n). */
static void
axis_split (int n, int out_n, int *positive, int *negative)
{
  int m = n < out_n ? n : out_n;
  *positive = (m + 1) / 2;
  *negative = (m - 1) / 2;
}

void
mcvt_spectrum_resize (const float complex *in, int rows, int cols,
    float complex *out, int out_rows, int out_cols)
{
  int rp, rn, cp, cn;
  float scale = (float) out_rows * out_cols / ((float) rows * cols);

  axis_split (rows, out_rows, &rp, &rn);
  axis_split (cols, out_cols, &cp, &cn);
  memset (out, 0, sizeof (float complex) * out_rows * out_cols);

  for (int r = 0; r < rp + rn; r++) {
    int src_r = r < rp ? r : rows - (rp + rn - r);
    int dst_r = r < rp ? r : out_rows - (rp + rn - r);
    const float complex *src = in + (size_t) src_r * cols;
    float complex *dst = out + (size_t) dst_r * out_cols;
    for (int c = 0; c < cp; c++)
      dst[c] = src[c] * scale;
    for (int c = 1; c <= cn; c++)
      dst[out_cols - c] = src[cols - c] * scale;
  }
}

McvtPeak
mcvt_map_peak (const float *map, int rows, int cols)
{
  McvtPeak peak = { 0, 0, map[0] };
  for (int r = 0; r < rows; r++)
    for (int c = 0; c < cols; c++)
      if (map[r * cols + c] > peak.value) {
        peak.value = map[r * cols + c];
        peak.row = r;
        peak.col = c;
      }
  return peak;
}

int
mcvt_wrapped_offset (int i, int n)
{
  /* fDSST's convention: offsets in [-(n-1)/2, n - 1 - (n-1)/2]. */
  int half = (n - 1) / 2;
  return ((i + half) % n) - half;
}
