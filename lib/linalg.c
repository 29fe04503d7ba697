#include "linalg.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

/* Applies the Jacobi rotation (c, s) on rows/columns p and q of @a and
 * accumulates it into @v. */
static void
rotate (double *a, double *v, int n, int p, int q, double c, double s)
{
  for (int k = 0; k < n; k++) {
    double akp = a[k * n + p], akq = a[k * n + q];
    a[k * n + p] = c * akp - s * akq;
    a[k * n + q] = s * akp + c * akq;
  }
  for (int k = 0; k < n; k++) {
    double apk = a[p * n + k], aqk = a[q * n + k];
    a[p * n + k] = c * apk - s * aqk;
    a[q * n + k] = s * apk + c * aqk;
  }
  for (int k = 0; k < n; k++) {
    double vkp = v[k * n + p], vkq = v[k * n + q];
    v[k * n + p] = c * vkp - s * vkq;
    v[k * n + q] = s * vkp + c * vkq;
  }
}

static double
off_diagonal_norm (const double *a, int n)
{
  double sum = 0.0;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++)
      if (i != j)
        sum += a[i * n + j] * a[i * n + j];
  return sum;
}

static void
sort_descending (double *values, double *vectors, int n)
{
  for (int i = 0; i < n; i++) {
    int best = i;
    for (int j = i + 1; j < n; j++)
      if (values[j] > values[best])
        best = j;
    if (best == i)
      continue;
    double t = values[i];
    values[i] = values[best];
    values[best] = t;
    for (int k = 0; k < n; k++) {
      t = vectors[k * n + i];
      vectors[k * n + i] = vectors[k * n + best];
      vectors[k * n + best] = t;
    }
  }
}

void
mcvt_symmetric_eigen (double *a, int n, double *values, double *vectors)
{
  double scale = 0.0;

  memset (vectors, 0, sizeof (double) * n * n);
  for (int i = 0; i < n; i++) {
    vectors[i * n + i] = 1.0;
    scale += a[i * n + i] * a[i * n + i];
  }
  scale += off_diagonal_norm (a, n);

  for (int sweep = 0; sweep < 50; sweep++) {
    /* Off-diagonal energy 1e-20 of the total: eigenvalues to ~1e-10 relative,
     * far past what a PCA basis of float features needs. */
    if (off_diagonal_norm (a, n) <= 1e-20 * scale)
      break;
    for (int p = 0; p < n - 1; p++) {
      for (int q = p + 1; q < n; q++) {
        double apq = a[p * n + q];
        if (fabs (apq) < 1e-300)
          continue;
        /* The rotation angle that zeroes a[p][q] (Golub & Van Loan 8.5.2). */
        double theta = (a[q * n + q] - a[p * n + p]) / (2.0 * apq);
        double t = (theta >= 0 ? 1.0 : -1.0) / (fabs (theta) + sqrt (theta * theta + 1.0));
        double c = 1.0 / sqrt (t * t + 1.0);
        rotate (a, vectors, n, p, q, c, t * c);
      }
    }
  }
  for (int i = 0; i < n; i++)
    values[i] = a[i * n + i];
  sort_descending (values, vectors, n);
}

static float
dot (const float *a, const float *b, int n)
{
  float sum = 0.f;
  for (int i = 0; i < n; i++)
    sum += a[i] * b[i];
  return sum;
}

void
mcvt_orthonormalise (float *a, int count, int length)
{
  for (int j = 0; j < count; j++) {
    float *v = a + (size_t) j * length;
    float original = dot (v, v, length), norm;
    for (int i = 0; i < j; i++) {
      const float *q = a + (size_t) i * length;
      float d = dot (q, v, length);
      for (int k = 0; k < length; k++)
        v[k] -= d * q[k];
    }
    norm = dot (v, v, length);
    /* What is left of a dependent vector is rounding noise: drop it. */
    float inv = norm > 1e-10f * original && norm > 0 ? 1.f / sqrtf (norm) : 0.f;
    for (int k = 0; k < length; k++)
      v[k] *= inv;
  }
}
