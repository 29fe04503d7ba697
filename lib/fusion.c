#include "fusion.h"

#include <math.h>

/* m = (map - offset) * scale: the affine map each response goes through
 * before its softmax. */
typedef struct {
  float offset, scale;
} Affine;

static Affine
range_of (const float *map, size_t n, McvtFusion fusion)
{
  Affine a = { 0.f, 1.f };
  double sum = 0.0;
  float peak = map[0];

  if (fusion != MCVT_FUSION_RANGE_SOFTMAX)
    return a;
  for (size_t i = 0; i < n; i++) {
    sum += map[i];
    if (map[i] > peak)
      peak = map[i];
  }
  a.offset = (float) (sum / n);
  if (peak > a.offset)
    a.scale = 1.f / (peak - a.offset);
  return a;
}

/* log sum exp((v - offset) * scale), the maximum taken out so no term
 * overflows. */
static double
log_sum_exp (const float *v, size_t n, Affine a)
{
  float m = v[0];
  double sum = 0.0;

  for (size_t i = 1; i < n; i++)
    if (v[i] > m)
      m = v[i];
  for (size_t i = 0; i < n; i++)
    sum += expf ((v[i] - m) * a.scale);
  return (m - a.offset) * a.scale + log (sum);
}

void
mcvt_softmax (const float *map, size_t n, float *out)
{
  Affine identity = { 0.f, 1.f };
  float log_z = (float) log_sum_exp (map, n, identity);
  for (size_t i = 0; i < n; i++)
    out[i] = expf (map[i] - log_z);
}

size_t
mcvt_fuse (const float *const *maps, int n_maps, size_t n, McvtFusion fusion,
    float *out)
{
  Affine affine[MCVT_N_CUES];
  double log_z = 0.0;
  size_t best = 0;

  for (int k = 0; k < n_maps; k++) {
    affine[k] = range_of (maps[k], n, fusion);
    log_z += log_sum_exp (maps[k], n, affine[k]);
  }
  for (size_t i = 0; i < n; i++) {
    float sum = 0.f;
    for (int k = 0; k < n_maps; k++)
      sum += (maps[k][i] - affine[k].offset) * affine[k].scale;
    out[i] = sum;
    if (sum > out[best])
      best = i;
  }
  /* The arg-max of the product is the arg-max of the summed log-responses,
   * found above on exact sums; the exponentials only give the values. */
  for (size_t i = 0; i < n; i++)
    out[i] = expf (out[i] - (float) log_z);
  return best;
}
