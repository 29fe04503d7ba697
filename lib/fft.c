#include "fft.h"

#include <complex.h>
#include <fftw3.h>
#include <pthread.h>
#include <stdlib.h>

/* FFTW plans are made once per size and direction and kept for the life of
 * the process (a few kilobytes each; a tracker uses two sizes per target
 * size). FFTW_ESTIMATE: the plan does not depend on timing, so the same
 * input gives the same output on every run, which FFTW_MEASURE would not. */
typedef struct {
  int rows, cols, inverse;
  fftwf_plan plan;
} Plan;

static Plan *plans;
static int n_plans, plans_capacity;
static pthread_mutex_t plans_lock = PTHREAD_MUTEX_INITIALIZER;

/* Both directions address spectra as full-width rows of cols complex values,
 * of which FFTW reads or writes the first cols / 2 + 1. */
static fftwf_plan
make_plan (int rows, int cols, int inverse)
{
  int n[2] = { rows, cols }, full[2] = { rows, cols };
  unsigned flags = FFTW_ESTIMATE | FFTW_UNALIGNED;
  float *real = fftwf_malloc (sizeof (float) * rows * cols);
  fftwf_complex *spectrum = fftwf_malloc (sizeof (fftwf_complex) * rows * cols);
  fftwf_plan plan = inverse
      ? fftwf_plan_many_dft_c2r (2, n, 1, spectrum, full, 1, 0, real, NULL, 1, 0, flags)
      : fftwf_plan_many_dft_r2c (2, n, 1, real, NULL, 1, 0, spectrum, full, 1, 0, flags);

  fftwf_free (real);
  fftwf_free (spectrum);
  return plan;
}

/* FFTW's planner is not thread-safe; executing a plan on new arrays is. */
static fftwf_plan
get_plan (int rows, int cols, int inverse)
{
  fftwf_plan plan = NULL;

  pthread_mutex_lock (&plans_lock);
  for (int i = 0; i < n_plans && !plan; i++)
    if (plans[i].rows == rows && plans[i].cols == cols && plans[i].inverse == inverse)
      plan = plans[i].plan;
  if (!plan) {
    if (n_plans == plans_capacity) {
      int capacity = plans_capacity ? 2 * plans_capacity : 16;
      Plan *grown = realloc (plans, sizeof (Plan) * capacity);
      if (grown) {
        plans = grown;
        plans_capacity = capacity;
      }
    }
    plan = make_plan (rows, cols, inverse);
    if (n_plans < plans_capacity)
      plans[n_plans++] = (Plan) { rows, cols, inverse, plan };
  }
  pthread_mutex_unlock (&plans_lock);
  return plan;
}

void
mcvt_fft2_forward (const float *in, int rows, int cols, float *out)
{
  float complex *spectrum = (float complex *) out;

  /* FFTW_PRESERVE_INPUT is the default of out-of-place r2c: in is kept. */
  fftwf_execute_dft_r2c (get_plan (rows, cols, 0), (float *) in, (fftwf_complex *) out);
  /* Columns past cols / 2 are the conjugate mirror of the ones FFTW wrote. */
  for (int r = 0; r < rows; r++) {
    const float complex *mirror = spectrum + (size_t) ((rows - r) % rows) * cols;
    float complex *row = spectrum + (size_t) r * cols;
    for (int c = cols / 2 + 1; c < cols; c++)
      row[c] = conjf (mirror[cols - c]);
  }
}

void
mcvt_fft2_inverse (float *in, int rows, int cols, float *out)
{
  float scale = 1.f / ((float) rows * cols);
  size_t n = (size_t) rows * cols;

  fftwf_execute_dft_c2r (get_plan (rows, cols, 1), (fftwf_complex *) in, out);
  for (size_t i = 0; i < n; i++)
    out[i] *= scale;
}

int
mcvt_fft_good_size (int n)
{
  for (int m = n > 1 ? n : 1;; m++) {
    int r = m;
    while (r % 2 == 0)
      r /= 2;
    while (r % 3 == 0)
      r /= 3;
    while (r % 5 == 0)
      r /= 5;
    if (r == 1)
      return m;
  }
}
