#include "scale-filter.h"
#include "error.h"
#include "fhog.h"
#include "linalg.h"
#include "patch.h"
#include "response.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define TWO_PI 6.28318530717958647692

static void
init_factors_and_label (McvtScaleFilter *f, const McvtParams *p)
{
  int s = f->n_scales, ni = f->n_interp;
  double sigma = ni * p->scale_sigma_factor;

  for (int k = 0; k < s; k++) {
    /* Samples in ascending size; the label peaks at index 0 (fDSST's shift),
     * so a response peak at index j means the target changed by j steps. */
    double exponent = (k - (s - 1) / 2) * (double) ni / s;
    double shifted = mcvt_wrapped_offset (k, s) * (double) ni / s;
    f->size_factors[k] = pow (p->scale_step, exponent);
    f->window[k] = s > 1 ? 0.5 * (1.0 - cos (TWO_PI * k / (s - 1))) : 1.0;
    f->label_spectrum[k] = exp (-0.5 * shifted * shifted / (sigma * sigma));
  }
  for (int j = 0; j < ni; j++)
    f->interp_factors[j] = pow (p->scale_step, mcvt_wrapped_offset (j, ni));
  /* Twiddle tables: the scale axis is too short for an FFT to pay. */
  for (int u = 0; u < s; u++)
    for (int k = 0; k < s; k++)
      f->dft[u * s + k] = cexp (-I * TWO_PI * ((u * k) % s) / s);
  for (int u = 0; u < ni; u++)
    for (int j = 0; j < ni; j++)
      f->idft[u * ni + j] = cexp (I * TWO_PI * ((u * j) % ni) / ni);

  /* The label's DFT (n_scales is tiny: a direct sum is fine), through the
   * spectrum buffer. */
  for (int u = 0; u < s; u++) {
    f->spectrum[u] = 0;
    for (int k = 0; k < s; k++)
      f->spectrum[u] += f->label_spectrum[k] * f->dft[u * s + k];
  }
  memcpy (f->label_spectrum, f->spectrum, sizeof (double complex) * s);
}

McvtStatus
mcvt_scale_filter_init (McvtScaleFilter *f, const McvtParams *p,
    double target_width, double target_height, McvtError *error)
{
  double area = target_width * target_height;
  double factor = area > p->scale_model_max_area ? sqrt (p->scale_model_max_area / area) : 1.0;
  /* A target thinner than scale_model_min_cells cells is sampled up until
   * its shorter side has that many, past the maximum area but to at most
   * four times it (a 1 x 720 box would otherwise make a 20 x 14400 model);
   * larger ones keep fDSST's rule. */
  double min_side = (double) p->scale_model_min_cells * p->cell_size;
  double shorter = fmin (target_width, target_height);
  if (shorter < min_side)
    factor = fmax (factor, fmin (min_side / shorter, sqrt (4 * p->scale_model_max_area / area)));

  memset (f, 0, sizeof *f);
  if (p->n_scales < 1 || p->n_interp_scales < p->n_scales)
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT,
        "scale filter needs n_scales (%d) >= 1 and n_interp_scales (%d) >= n_scales",
        p->n_scales, p->n_interp_scales);
  f->n_scales = p->n_scales;
  f->n_interp = p->n_interp_scales;
  f->cell = p->cell_size;
  f->lambda = p->lambda;
  /* At least two cells each way so fHOG has a neighbourhood to normalise by. */
  f->model_width = fmax (floor (target_width * factor), 2 * f->cell);
  f->model_height = fmax (floor (target_height * factor), 2 * f->cell);
  f->dims = (f->model_width / f->cell) * (f->model_height / f->cell) * MCVT_FHOG_CHANNELS;

  int s = f->n_scales;
  f->size_factors = malloc (sizeof (double) * s);
  f->interp_factors = malloc (sizeof (double) * f->n_interp);
  f->window = malloc (sizeof (double) * s);
  f->label_spectrum = malloc (sizeof (double complex) * s);
  f->dft = malloc (sizeof (double complex) * s * s);
  f->idft = malloc (sizeof (double complex) * f->n_interp * f->n_interp);
  f->appearance = malloc (sizeof (float) * f->dims * s);
  f->basis = malloc (sizeof (float) * f->dims * s);
  f->sample = malloc (sizeof (float) * f->dims * s);
  f->basis_den = malloc (sizeof (float) * f->dims * s);
  f->projected = malloc (sizeof (double) * s * s);
  f->spectrum = malloc (sizeof (double complex) * s * s);
  f->interp = malloc (sizeof (double complex) * f->n_interp);
  f->numerator = malloc (sizeof (double complex) * s * s);
  f->denominator = malloc (sizeof (double) * s);
  f->patch = malloc (sizeof (float) * 3 * f->model_width * f->model_height);
  f->patch_scratch = malloc (mcvt_sample_patch_scratch_size (f->model_width, f->model_height));
  f->fhog_scratch = malloc (mcvt_fhog_scratch_size (f->model_width, f->model_height, f->cell));
  if (!f->size_factors || !f->interp_factors || !f->window || !f->label_spectrum
      || !f->dft || !f->idft
      || !f->appearance || !f->basis || !f->sample || !f->basis_den
      || !f->projected || !f->spectrum || !f->interp
      || !f->numerator || !f->denominator || !f->patch
      || !f->patch_scratch || !f->fhog_scratch) {
    mcvt_scale_filter_clear (f);
    return mcvt_set_error (error, MCVT_ERROR_NO_MEMORY, "out of memory for the scale filter");
  }
  init_factors_and_label (f, p);
  return MCVT_OK;
}

void
mcvt_scale_filter_clear (McvtScaleFilter *f)
{
  free (f->size_factors);
  free (f->interp_factors);
  free (f->window);
  free (f->label_spectrum);
  free (f->dft);
  free (f->idft);
  free (f->appearance);
  free (f->basis);
  free (f->sample);
  free (f->basis_den);
  free (f->projected);
  free (f->spectrum);
  free (f->interp);
  free (f->numerator);
  free (f->denominator);
  free (f->patch);
  free (f->patch_scratch);
  free (f->fhog_scratch);
  memset (f, 0, sizeof *f);
}

/* Vector k of f->sample: fHOG of the target at size factor k, resized to the
 * model size. When the scale does not change, training samples the very
 * pyramid detection just sampled (same frame, centre and size): it is kept. */
static void
sample_pyramid (McvtScaleFilter *f, const McvtImage *image, double cx,
    double cy, double width, double height, int reuse)
{
  int s = f->n_scales;
  double key[4] = { cx, cy, width, height };

  if (reuse && memcmp (key, f->sample_key, sizeof key) == 0)
    return;
  memcpy (f->sample_key, key, sizeof key);

  for (int k = 0; k < s; k++) {
    double w = fmax (floor (width * f->size_factors[k]), 2.0);
    double h = fmax (floor (height * f->size_factors[k]), 2.0);
    mcvt_sample_patch (image, cx, cy, w, h, f->model_width, f->model_height,
        f->patch, f->patch_scratch);
    mcvt_fhog (f->patch, f->model_width, f->model_height, 3, f->cell,
        f->sample + (size_t) k * f->dims, f->fhog_scratch);
  }
}

/* projected[c][k] = <basis_c, x_k> * window[k], then its DFT along k. */
static void
project_and_transform (const McvtScaleFilter *f, const float *basis,
    const float *x, double complex *spectrum)
{
  int s = f->n_scales, dims = f->dims;
  double *z = f->projected;

  for (int c = 0; c < s; c++) {
    const float *b = basis + (size_t) c * dims;
    for (int k = 0; k < s; k++) {
      const float *xk = x + (size_t) k * dims;
      float sum = 0.f;
      for (int d = 0; d < dims; d++)
        sum += b[d] * xk[d];
      z[c * s + k] = sum * f->window[k];
    }
  }
  for (int c = 0; c < s; c++)
    for (int u = 0; u < s; u++) {
      double complex sum = 0;
      for (int k = 0; k < s; k++)
        sum += z[c * s + k] * f->dft[u * s + k];
      spectrum[c * s + u] = sum;
    }
}

void
mcvt_scale_filter_train (McvtScaleFilter *f, const McvtImage *image,
    double cx, double cy, double width, double height, double learning_rate)
{
  int s = f->n_scales;
  size_t total = (size_t) f->dims * s;
  float lr = f->trained ? (float) learning_rate : 1.f;
  double complex *xsf = f->spectrum;

  sample_pyramid (f, image, cx, cy, width, height, f->trained);
  for (size_t k = 0; k < total; k++)
    f->appearance[k] = f->trained ? (1.f - lr) * f->appearance[k] + lr * f->sample[k]
        : f->sample[k];

  /* Numerator on the basis of the running appearance (fDSST's scale_basis). */
  memcpy (f->basis, f->appearance, sizeof (float) * total);
  mcvt_orthonormalise (f->basis, s, f->dims);
  project_and_transform (f, f->basis, f->appearance, xsf);
  for (int i = 0; i < s * s; i++)
    f->numerator[i] = f->label_spectrum[i % s] * conj (xsf[i]);

  /* Denominator on the basis of the new sample alone (scale_basis_den). */
  memcpy (f->basis_den, f->sample, sizeof (float) * total);
  mcvt_orthonormalise (f->basis_den, s, f->dims);
  project_and_transform (f, f->basis_den, f->sample, xsf);
  for (int u = 0; u < s; u++) {
    double energy = 0.0;
    for (int c = 0; c < s; c++)
      energy += creal (xsf[c * s + u]) * creal (xsf[c * s + u])
          + cimag (xsf[c * s + u]) * cimag (xsf[c * s + u]);
    f->denominator[u] = f->trained ? (1 - lr) * f->denominator[u] + lr * energy : energy;
  }
  f->trained = 1;
}

double
mcvt_scale_filter_detect (McvtScaleFilter *f, const McvtImage *image,
    double cx, double cy, double width, double height)
{
  int s = f->n_scales, ni = f->n_interp;
  double complex *xsf = f->spectrum, *interp = f->interp;
  int best = 0;
  double best_value = -INFINITY;

  sample_pyramid (f, image, cx, cy, width, height, 0);
  project_and_transform (f, f->basis, f->sample, xsf);

  /* The response spectrum, zero-padded to n_interp bins (Fourier
   * interpolation; an even n_scales' Nyquist bin is dropped), then the real
   * part of its inverse DFT, searched for the peak. */
  for (int j = 0; j < ni; j++)
    interp[j] = 0;
  for (int u = 0; u < s; u++) {
    int positive = u < (s + 1) / 2, negative = u > s - 1 - (s - 1) / 2;
    if (!positive && !negative)
      continue;
    double complex sum = 0;
    for (int c = 0; c < s; c++)
      sum += f->numerator[c * s + u] * xsf[c * s + u];
    interp[positive ? u : ni - (s - u)] = sum / (f->denominator[u] + f->lambda);
  }
  for (int j = 0; j < ni; j++) {
    double value = 0.0;
    for (int u = 0; u < ni; u++)
      value += creal (interp[u] * f->idft[u * ni + j]);
    if (value > best_value) {
      best_value = value;
      best = j;
    }
  }
  return f->interp_factors[best];
}
