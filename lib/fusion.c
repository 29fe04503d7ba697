#include "fusion.h"

#include "vec4.h"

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

/* a where @mask, else b (masks are all ones or all zeros per lane). */
static V4
select4 (V4i mask, V4 a, V4 b)
{
  return (V4) (((V4i) a & mask) | ((V4i) b & ~mask));
}

/* exp (x) four at a time, within a relative 1e-5 for x in [-87, 88]
 * (test-evaluation; Cephes' expf: x = n ln 2 + r, |r| <= ln 2 / 2, a
 * degree-7 polynomial in r, times 2^n); x below -87 gives about 1e-38,
 * not 0.
 * The fusion's exponentials are its values only, which nothing decides
 * on: the maximum's place is found on the exact sums of log-responses
 * (mcvt_fuse), so a vector exponential moves no box and costs a fraction
 * of 4 calls to expf. */
static V4
exp4 (V4 x)
{
  x = select4 (x < v4_splat (-87.f), v4_splat (-87.f), x);
  x = select4 (x > v4_splat (88.f), v4_splat (88.f), x);
  V4 fx = x * v4_splat (1.44269504089f) + v4_splat (0.5f);
  V4 n = __builtin_convertvector (__builtin_convertvector (fx, V4i), V4);
  n -= select4 (n > fx, v4_splat (1.f), v4_splat (0.f));   /* truncation to floor */
  V4 r = x - n * v4_splat (0.693359375f) - n * v4_splat (-2.12194440e-4f);
  V4 p = v4_splat (1.9875691500e-4f);
  p = p * r + v4_splat (1.3981999507e-3f);
  p = p * r + v4_splat (8.3334519073e-3f);
  p = p * r + v4_splat (4.1665795894e-2f);
  p = p * r + v4_splat (1.6666665459e-1f);
  p = p * r + v4_splat (5.0000001201e-1f);
  p = p * r * r + r + v4_splat (1.f);
  V4i e = (__builtin_convertvector (n, V4i) + 127) << 23;
  return p * (V4) e;
}

/* exp ((v[i] - @offset) * @scale) for the @k <= 4 values at @v, into @out
 * when not NULL; their sum is added to @sum's lanes (the lanes past @k
 * get 0). */
static void
exp_block (const float *v, size_t k, float offset, float scale, float *out,
    V4 *sum)
{
  V4 x = v4_splat (offset);
  memcpy (&x, v, sizeof (float) * k);
  V4 e = exp4 ((x - v4_splat (offset)) * v4_splat (scale));
  if (out)
    memcpy (out, &e, sizeof (float) * k);
  for (size_t j = k; j < 4; j++)
    e[j] = 0.f;
  *sum += e;
}

/* out[i] = exp ((v[i] - @offset) * @scale) for @n values (@out NULL: not
 * stored); returns their sum, taken in floats over runs of 256 values and
 * in double over the runs. */
static double
exp_map (const float *v, size_t n, float offset, float scale, float *out)
{
  double total = 0.0;
  for (size_t run = 0; run < n; run += 256) {
    size_t end = n - run < 256 ? n : run + 256;
    V4 sum = v4_splat (0.f);
    size_t i = run;
    for (; i + 4 <= end; i += 4) {
      V4 e = exp4 ((v4_load (v + i) - v4_splat (offset)) * v4_splat (scale));
      if (out)
        v4_store (out + i, e);
      sum += e;
    }
    if (i < end)
      exp_block (v + i, end - i, offset, scale, out ? out + i : NULL, &sum);
    total += (double) sum[0] + sum[1] + sum[2] + sum[3];
  }
  return total;
}

/* log sum exp((v - offset) * scale), the maximum taken out so no term
 * overflows. */
static double
log_sum_exp (const float *v, size_t n, Affine a)
{
  float m = v[0];

  for (size_t i = 1; i < n; i++)
    if (v[i] > m)
      m = v[i];
  return (m - a.offset) * a.scale + log (exp_map (v, n, m, a.scale, NULL));
}

void
mcvt_softmax (const float *map, size_t n, float *out)
{
  Affine identity = { 0.f, 1.f };
  exp_map (map, n, (float) log_sum_exp (map, n, identity), 1.f, out);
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
  exp_map (out, n, (float) log_z, 1.f, out);
  return best;
}
