#include "gate.h"

#include <math.h>

static int
count_below (const double *v, int n, double threshold)
{
  int count = 0;
  for (int i = 0; i < n; i++)
    count += v[i] < threshold;
  return count;
}

McvtGateVerdict
mcvt_gate (const double *islr, int n, double g1, double g2, double g3)
{
  if (n > 0 && count_below (islr, n, g1) == n)
    return MCVT_GATE_FAIL;
  if (count_below (islr, n, g2) >= 2)
    return MCVT_GATE_FAIL;
  if (count_below (islr, n, g3) >= 1)
    return MCVT_GATE_FAIL;
  return MCVT_GATE_PASS;
}

double
mcvt_gate_margin (const double *islr, int n, double g1, double g2, double g3)
{
  double v[MCVT_N_CUES];
  int m = 0;

  /* the finite values in increasing order (insertion: three at most) */
  for (int i = 0; i < n && m < MCVT_N_CUES; i++) {
    if (!isfinite (islr[i]))
      continue;
    int j = m++;
    for (; j > 0 && v[j - 1] > islr[i]; j--)
      v[j] = v[j - 1];
    v[j] = islr[i];
  }
  if (m == 0)
    return NAN;
  double margin = fmin (v[m - 1] - g1, v[0] - g3);
  return m >= 2 ? fmin (margin, v[1] - g2) : margin;
}
