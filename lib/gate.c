#include "gate.h"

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
