/* Response maps: from the cell-resolution response spectrum of a filter to a
 * real map at pixel resolution, and where its peak is. Maps are periodic
 * (circular correlation): index (0, 0) is zero displacement. */
#ifndef MCVT_RESPONSE_H
#define MCVT_RESPONSE_H

#include <complex.h>

typedef struct {
  int row, col;     /* index of the maximum */
  float value;
} McvtPeak;

/* Fourier interpolation (fDSST's resizeDFT2): copies the low frequencies of
 * the @rows x @cols spectrum @in into the @out_rows x @out_cols spectrum @out
 * (zero elsewhere; the Nyquist bin of an even size is dropped so the result
 * stays conjugate-symmetric), scaled so that amplitudes are kept. */
void mcvt_spectrum_resize (const float complex *in, int rows, int cols,
    float complex *out, int out_rows, int out_cols);

/* The first maximum of a row-major map, scanning rows then columns. */
McvtPeak mcvt_map_peak (const float *map, int rows, int cols);

/* The signed displacement of periodic index @i on an axis of @n samples:
 * indices past the middle wrap to negative offsets. */
int mcvt_wrapped_offset (int i, int n);

#endif
