#include "fusion.h"

#include <math.h>

static float
max_of (const float *v, size_t n)
{
  float m = v[0];
  for (size_t i = 1; i < n; i++)
    if (v[i] > m)
      m = v[i];
  return m;
}

/* log sum exp(v), with the maximum taken out so no term overflows. */
static double
log_sum_exp (const float *v, size_t n)
{
  float m = max_of (v, n);
  double sum = 0.0;
  for (size_t i = 0; i < n; i++)
    sum += expf (v[i] - m);
  return m + log (sum);
}

void
mcvt_softmax (const float *map, size_t n, float *out)
{
  float log_z = (float) log_sum_exp (map, n);
  for (size_t i = 0; i < n; i++)
    out[i] = expf (map[i] - log_z);
}

size_t
mcvt_fuse (const float *const *maps, int n_maps, size_t n, float *out)
{
  double log_z = 0.0;
  size_t best = 0;

  for (int k = 0; k < n_maps; k++)
    log_z += log_sum_exp (maps[k], n);
  for (size_t i = 0; i < n; i++) {
    float sum = 0.f;
    for (int k = 0; k < n_maps; k++)
      sum += maps[k][i];
    out[i] = sum;
    if (sum > out[best])
      best = i;
  }
  /* The arg-max of the product is the arg-max of the summed log-responses,
   * found above on exact sums; the exponentials only give the values. */
  for (size_t i = 0; i < n; i++)
    out[i] = (float) exp (out[i] - log_z);
  return best;
}
