#include "translation-filter.h"
#include "error.h"
#include "fft.h"
#include "linalg.h"
#include "vec4.h"

#include <stdlib.h>
#include <string.h>

McvtStatus
mcvt_translation_filter_init (McvtTranslationFilter *f, int rows, int cols,
    int dims, int compressed, McvtError *error)
{
  size_t n = (size_t) rows * cols;

  memset (f, 0, sizeof *f);
  if (compressed < 1 || compressed > dims)
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT,
        "compressed dimensions %d not within 1..%d", compressed, dims);
  f->rows = rows;
  f->cols = cols;
  f->dims = dims;
  f->compressed = compressed;
  f->appearance = malloc (sizeof (float) * dims * n);
  f->projection = malloc (sizeof (float) * dims * compressed);
  f->numerator = malloc (sizeof (float complex) * compressed * n);
  f->denominator = malloc (sizeof (float) * n);
  f->projected = malloc (sizeof (float) * compressed * n);
  f->spectrum = malloc (sizeof (float complex) * compressed * n);
  f->covariance = malloc (sizeof (double) * dims * dims);
  f->eigenvalues = malloc (sizeof (double) * dims);
  f->basis = malloc (sizeof (double) * dims * dims);
  f->rotation = malloc (sizeof (double) * dims * dims);
  f->product = malloc (sizeof (double) * dims * dims);
  if (!f->appearance || !f->projection || !f->numerator || !f->denominator
      || !f->projected || !f->spectrum || !f->covariance || !f->eigenvalues
      || !f->basis || !f->rotation || !f->product) {
    mcvt_translation_filter_clear (f);
    return mcvt_set_error (error, MCVT_ERROR_NO_MEMORY,
        "out of memory for a %dx%dx%d translation filter", rows, cols, dims);
  }
  return MCVT_OK;
}

void
mcvt_translation_filter_clear (McvtTranslationFilter *f)
{
  free (f->appearance);
  free (f->projection);
  free (f->numerator);
  free (f->denominator);
  free (f->projected);
  free (f->spectrum);
  free (f->covariance);
  free (f->eigenvalues);
  free (f->basis);
  free (f->rotation);
  free (f->product);
  memset (f, 0, sizeof *f);
}

/* out = a' * b (transpose_a) or a * b, all d x d row-major. */
static void
multiply (const double *a, const double *b, int d, int transpose_a, double *out)
{
  for (int i = 0; i < d; i++)
    for (int j = 0; j < d; j++) {
      double sum = 0.0;
      for (int k = 0; k < d; k++)
        sum += (transpose_a ? a[k * d + i] : a[i * d + k]) * b[k * d + j];
      out[i * d + j] = sum;
    }
}

/* The PCA basis of the appearance: the eigenvectors of its dims x dims
 * scatter matrix with the largest eigenvalues (fDSST: no mean removal).
 * The appearance moves slowly, so last frame's eigenvectors nearly
 * diagonalise this frame's scatter: rotating into them first leaves Jacobi
 * a sweep or two instead of a dozen. */
static void
update_projection (McvtTranslationFilter *f)
{
  size_t n = (size_t) f->rows * f->cols;
  int d = f->dims;

  if (f->compressed == d) {
    memset (f->projection, 0, sizeof (float) * d * d);
    for (int i = 0; i < d; i++)
      f->projection[i * d + i] = 1.f;
    return;
  }
  for (int i = 0; i < d; i++) {
    const float *a = f->appearance + i * n;
    for (int j = i; j < d; j++) {
      const float *b = f->appearance + j * n;
      float sum = 0.f;
      for (size_t k = 0; k < n; k++)
        sum += a[k] * b[k];
      f->covariance[i * d + j] = f->covariance[j * d + i] = sum;
    }
  }
  if (!f->trained) {
    mcvt_symmetric_eigen (f->covariance, d, f->eigenvalues, f->basis);
  } else {
    multiply (f->basis, f->covariance, d, 1, f->product);      /* V' C */
    multiply (f->product, f->basis, d, 0, f->covariance);      /* V' C V */
    mcvt_symmetric_eigen (f->covariance, d, f->eigenvalues, f->rotation);
    multiply (f->basis, f->rotation, d, 0, f->product);        /* V R */
    memcpy (f->basis, f->product, sizeof (double) * d * d);
  }
  for (int i = 0; i < d; i++)
    for (int c = 0; c < f->compressed; c++)
      f->projection[i * f->compressed + c] = (float) f->basis[i * d + c];
}

/* Compressed dimensions projected together: their sums stay in vector
 * registers over all the feature dimensions, two registers each. */
#define PROJECTION_GROUP 6

/* out_c = sum_d projection[d][c] * x_d for c in c0 .. c0 + 5, eight cells at
 * a time; each sum taken over d in order, as the one-at-a-time loop does. */
static void
project_group (const McvtTranslationFilter *f, const float *x, int c0, size_t n)
{
  const float *w = f->projection;
  float *out = f->projected;
  size_t k = 0;

  for (; k + 8 <= n; k += 8) {
    V4 lo[PROJECTION_GROUP] = { 0 }, hi[PROJECTION_GROUP] = { 0 };
    for (int d = 0; d < f->dims; d++) {
      V4 a = v4_load (x + d * n + k), b = v4_load (x + d * n + k + 4);
      const float *wd = w + d * f->compressed + c0;
      for (int g = 0; g < PROJECTION_GROUP; g++) {
        V4 s = v4_splat (wd[g]);
        lo[g] += s * a;
        hi[g] += s * b;
      }
    }
    for (int g = 0; g < PROJECTION_GROUP; g++) {
      v4_store (out + (c0 + g) * n + k, lo[g]);
      v4_store (out + (c0 + g) * n + k + 4, hi[g]);
    }
  }
  for (; k < n; k++)
    for (int g = 0; g < PROJECTION_GROUP; g++) {
      float sum = 0.f;
      for (int d = 0; d < f->dims; d++)
        sum += w[d * f->compressed + c0 + g] * x[d * n + k];
      out[(c0 + g) * n + k] = sum;
    }
}

/* out_c = sum_d projection[d][c] * x_d, one compressed dimension c. */
static void
project_one (const McvtTranslationFilter *f, const float *x, int c, size_t n)
{
  float *out = f->projected + c * n;

  memset (out, 0, sizeof (float) * n);
  for (int d = 0; d < f->dims; d++) {
    float w = f->projection[d * f->compressed + c];
    const float *xd = x + d * n;
    for (size_t k = 0; k < n; k++)
      out[k] += w * xd[k];
  }
}

/* spectrum_c = FFT(window .* sum_d projection[d][c] * x_d) for every c. The
 * features are finite, so a zero weight adds exactly nothing. */
static void
project_and_transform (McvtTranslationFilter *f, const float *x,
    const float *window)
{
  size_t n = (size_t) f->rows * f->cols;
  int c = 0;

  for (; c + PROJECTION_GROUP <= f->compressed; c += PROJECTION_GROUP)
    project_group (f, x, c, n);
  for (; c < f->compressed; c++)
    project_one (f, x, c, n);
  for (c = 0; c < f->compressed; c++) {
    float *out = f->projected + c * n;
    for (size_t k = 0; k < n; k++)
      out[k] *= window[k];
    mcvt_fft2_forward (out, f->rows, f->cols, (float *) (f->spectrum + c * n));
  }
}

void
mcvt_translation_filter_train (McvtTranslationFilter *f, const float *x,
    const float *window, const float complex *yf, double learning_rate)
{
  size_t n = (size_t) f->rows * f->cols;
  size_t total = n * f->dims;
  float lr = f->trained ? (float) learning_rate : 1.f;

  if (!f->trained)
    memcpy (f->appearance, x, sizeof (float) * total);
  else
    for (size_t k = 0; k < total; k++)
      f->appearance[k] = (1.f - lr) * f->appearance[k] + lr * x[k];
  update_projection (f);

  /* Numerator from the whole running appearance, projected on today's basis. */
  project_and_transform (f, f->appearance, window);
  for (int c = 0; c < f->compressed; c++)
    for (size_t k = 0; k < n; k++)
      f->numerator[c * n + k] = yf[k] * conjf (f->spectrum[c * n + k]);

  /* Denominator: running mean of the new sample's energy spectrum. */
  project_and_transform (f, x, window);
  for (size_t k = 0; k < n; k++) {
    float energy = 0.f;
    for (int c = 0; c < f->compressed; c++) {
      float complex v = f->spectrum[c * n + k];
      energy += crealf (v) * crealf (v) + cimagf (v) * cimagf (v);
    }
    f->denominator[k] = f->trained
        ? (1.f - lr) * f->denominator[k] + lr * energy : energy;
  }
  f->trained = 1;
}

void
mcvt_translation_filter_respond (McvtTranslationFilter *f, const float *x,
    const float *window, double lambda, float complex *response)
{
  size_t n = (size_t) f->rows * f->cols;

  project_and_transform (f, x, window);
  for (size_t k = 0; k < n; k++) {
    float complex sum = 0.f;
    for (int c = 0; c < f->compressed; c++)
      sum += f->numerator[c * n + k] * f->spectrum[c * n + k];
    response[k] = sum / (f->denominator[k] + (float) lambda);
  }
}
