/* The Fourier-domain machinery against direct computation on small cases:
 * the translation filter's response equals a direct circular correlation,
 * Fourier interpolation reproduces a band-limited map, the FFT round-trips,
 * the two factorisations are what they claim, and an update after k frames
 * weighs its sample as k updates would. */
#include "fft.h"
#include "linalg.h"
#include "response.h"
#include "translation-filter.h"
#include "update-rate.h"
#include "test-common.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define TWO_PI 6.28318530717958647692

static float
noise (unsigned *state)
{
  *state = *state * 1664525u + 1013904223u;
  return (float) ((*state >> 8) & 0xffff) / 65536.f - 0.5f;
}

static void
test_fft_round_trip (void)
{
  enum { R = 6, C = 10 };
  float x[R * C], back[R * C], spectrum[2 * R * C];
  unsigned s = 1;

  for (int i = 0; i < R * C; i++)
    x[i] = noise (&s);
  mcvt_fft2_forward (x, R, C, spectrum);
  /* DC is the sum. */
  double sum = 0;
  for (int i = 0; i < R * C; i++)
    sum += x[i];
  CHECK_NEAR (spectrum[0], sum, 1e-4);
  CHECK_NEAR (spectrum[1], 0.0, 1e-6);
  mcvt_fft2_inverse (spectrum, R, C, back);
  for (int i = 0; i < R * C; i++)
    CHECK_NEAR (back[i], x[i], 1e-5);
  CHECK (mcvt_fft_good_size (7) == 8);
  CHECK (mcvt_fft_good_size (19) == 20);
  CHECK (mcvt_fft_good_size (25) == 25);
}

/* response(t) = sum_c sum_x h_c(x) z_c(x + t), periodic: what a filter whose
 * numerator is conj(FFT(h_c)) and denominator 1 must give. */
static void
test_filter_equals_direct_correlation (void)
{
  enum { R = 6, C = 8, D = 3, N = R * C };
  McvtTranslationFilter f;
  float h[D * N], z[D * N], window[N], response[N];
  float complex spectrum[N], out[N];
  unsigned s = 7;

  CHECK (mcvt_translation_filter_init (&f, R, C, D, D, NULL) == MCVT_OK);
  for (int i = 0; i < D * N; i++) {
    h[i] = noise (&s);
    z[i] = noise (&s);
  }
  for (int i = 0; i < N; i++)
    window[i] = 1.f;
  for (int c = 0; c < D; c++) {
    mcvt_fft2_forward (h + c * N, R, C, (float *) spectrum);
    for (int k = 0; k < N; k++)
      f.numerator[c * N + k] = conjf (spectrum[k]);
    for (int d = 0; d < D; d++)
      f.projection[c * D + d] = c == d;
  }
  for (int k = 0; k < N; k++)
    f.denominator[k] = 1.f - 0.25f;
  mcvt_translation_filter_respond (&f, z, window, 0.25, out);
  mcvt_fft2_inverse ((float *) out, R, C, response);

  for (int tr = 0; tr < R; tr++)
    for (int tc = 0; tc < C; tc++) {
      double direct = 0;
      for (int c = 0; c < D; c++)
        for (int r = 0; r < R; r++)
          for (int q = 0; q < C; q++)
            direct += h[c * N + r * C + q] * z[c * N + ((r + tr) % R) * C + (q + tc) % C];
      CHECK_NEAR (response[tr * C + tc], direct, 1e-4);
    }
  mcvt_translation_filter_clear (&f);
}

/* Training on a sample and responding to the same sample shifted by (2, 3)
 * cells puts the peak at (2, 3): the filter localises. */
static void
test_filter_finds_shift (void)
{
  enum { R = 16, C = 16, D = 4, N = R * C };
  McvtTranslationFilter f;
  float x[D * N], shifted[D * N], window[N], label[N], response[N];
  float complex label_spectrum[N], out[N];
  unsigned s = 3;

  for (int i = 0; i < D * N; i++)
    x[i] = noise (&s);
  for (int c = 0; c < D; c++)
    for (int r = 0; r < R; r++)
      for (int q = 0; q < C; q++)
        shifted[c * N + ((r + 2) % R) * C + (q + 3) % C] = x[c * N + r * C + q];
  for (int r = 0; r < R; r++)
    for (int q = 0; q < C; q++) {
      int dr = mcvt_wrapped_offset (r, R), dq = mcvt_wrapped_offset (q, C);
      label[r * C + q] = expf (-0.5f * (dr * dr + dq * dq));
      window[r * C + q] = 1.f;
    }
  mcvt_fft2_forward (label, R, C, (float *) label_spectrum);
  CHECK (mcvt_translation_filter_init (&f, R, C, D, 2, NULL) == MCVT_OK);
  mcvt_translation_filter_train (&f, x, window, label_spectrum, 1.0);
  mcvt_translation_filter_respond (&f, shifted, window, 1e-2, out);
  mcvt_fft2_inverse ((float *) out, R, C, response);
  McvtPeak peak = mcvt_map_peak (response, R, C);
  CHECK (peak.row == 2 && peak.col == 3);
  mcvt_translation_filter_clear (&f);
}

/* A map holding one cosine per axis, interpolated 4x in the Fourier domain,
 * equals the cosines sampled 4x as finely. */
static void
test_spectrum_resize (void)
{
  enum { R = 8, C = 10, R4 = 32, C4 = 40 };
  float map[R * C], fine[R4 * C4];
  float complex spectrum[R * C], resized[R4 * C4];

  for (int r = 0; r < R; r++)
    for (int c = 0; c < C; c++)
      map[r * C + c] = 1.f + cosf (TWO_PI * r / R) + 0.5f * sinf (TWO_PI * 2 * c / C);
  mcvt_fft2_forward (map, R, C, (float *) spectrum);
  mcvt_spectrum_resize (spectrum, R, C, resized, R4, C4);
  mcvt_fft2_inverse ((float *) resized, R4, C4, fine);
  for (int r = 0; r < R4; r++)
    for (int c = 0; c < C4; c++)
      CHECK_NEAR (fine[r * C4 + c], 1.0 + cos (TWO_PI * r / R4)
          + 0.5 * sin (TWO_PI * 2 * c / C4), 1e-4);
  CHECK (mcvt_wrapped_offset (0, 10) == 0);
  CHECK (mcvt_wrapped_offset (9, 10) == -1);
  CHECK (mcvt_wrapped_offset (5, 10) == 5);
  CHECK (mcvt_wrapped_offset (5, 11) == 5);
  CHECK (mcvt_wrapped_offset (6, 11) == -5);
}

static void
test_linalg (void)
{
  enum { N = 31, M = 40 };
  double b[N * M], a[N * N], a0[N * N], values[N], vectors[N * N];
  unsigned s = 11;

  for (int i = 0; i < N * M; i++)
    b[i] = noise (&s);
  for (int i = 0; i < N; i++)
    for (int j = 0; j < N; j++) {
      double sum = 0;
      for (int k = 0; k < M; k++)
        sum += b[i * M + k] * b[j * M + k];
      a[i * N + j] = a0[i * N + j] = sum;
    }
  mcvt_symmetric_eigen (a, N, values, vectors);
  double worst = 0;
  for (int j = 0; j < N; j++) {
    if (j > 0)
      CHECK (values[j] <= values[j - 1]);
    for (int i = 0; i < N; i++) {
      double av = 0;
      for (int k = 0; k < N; k++)
        av += a0[i * N + k] * vectors[k * N + j];
      worst = fmax (worst, fabs (av - values[j] * vectors[i * N + j]));
    }
  }
  CHECK (worst < 1e-9);

  /* Three vectors, the third the sum of the first two: two orthonormal
   * vectors and a zero one. */
  float v[3 * 5] = { 1, 2, 0, 1, 0, 0, 1, 1, 0, 3, 1, 3, 1, 1, 3 };
  mcvt_orthonormalise (v, 3, 5);
  double d01 = 0, n0 = 0, n1 = 0, n2 = 0;
  for (int k = 0; k < 5; k++) {
    d01 += v[k] * v[5 + k];
    n0 += v[k] * v[k];
    n1 += v[5 + k] * v[5 + k];
    n2 += v[10 + k] * v[10 + k];
  }
  CHECK_NEAR (d01, 0, 1e-6);
  CHECK_NEAR (n0, 1, 1e-6);
  CHECK_NEAR (n1, 1, 1e-6);
  CHECK_NEAR (n2, 0, 1e-6);
}

/* An update after k frames weighs the new sample as k updates at the
 * per-frame rate would: blending a model towards one sample k times at
 * the rate, or once at mcvt_update_rate (rate, k), leaves the same model. */
static void
test_update_rate (void)
{
  const double rate = 0.025;

  CHECK (mcvt_update_rate (rate, 1) == rate);
  CHECK (mcvt_update_rate (rate, 0) == rate);
  for (int k = 2; k <= 8; k++) {
    double stepped = 1.0, sample = 3.0;
    for (int i = 0; i < k; i++)
      stepped = (1 - rate) * stepped + rate * sample;
    double once = (1 - mcvt_update_rate (rate, k)) * 1.0 + mcvt_update_rate (rate, k) * sample;
    CHECK_NEAR (once, stepped, 1e-12);
    CHECK (mcvt_update_rate (rate, k) > mcvt_update_rate (rate, k - 1));
  }
  CHECK (mcvt_update_rate (1.0, 5) == 1.0);
}

int
main (void)
{
  test_fft_round_trip ();
  test_filter_equals_direct_correlation ();
  test_filter_finds_shift ();
  test_spectrum_resize ();
  test_linalg ();
  test_update_rate ();
  return test_finish ();
}
