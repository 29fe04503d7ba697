#include "islr.h"

#include <math.h>
#include <stddef.h>

#define NO_SIDELOBE_DB 100.0

static int
wrap (int i, int n)
{
  i %= n;
  return i < 0 ? i + n : i;
}

/* Distance from the peak along one direction until the map falls below
 * @threshold, interpolated between the last sample above and the first below.
 * Gives up (returns the half extent) if it never does. */
static double
distance_to_threshold (const float *map, int rows, int cols, McvtPeak peak,
    int dr, int dc, float threshold)
{
  int extent = dr ? rows / 2 : cols / 2;
  float previous = peak.value;

  for (int k = 1; k <= extent; k++) {
    float v = map[wrap (peak.row + k * dr, rows) * cols + wrap (peak.col + k * dc, cols)];
    if (v < threshold)
      return (k - 1) + (previous - threshold) / (previous - v);
    previous = v;
  }
  return extent;
}

int
mcvt_main_lobe_radius (const float *map, int rows, int cols, McvtPeak peak)
{
  float threshold = peak.value * 0.70710678f;  /* -3 dB: peak / sqrt(2) */
  double vertical = 0.5 * (distance_to_threshold (map, rows, cols, peak, -1, 0, threshold)
      + distance_to_threshold (map, rows, cols, peak, 1, 0, threshold));
  double horizontal = 0.5 * (distance_to_threshold (map, rows, cols, peak, 0, -1, threshold)
      + distance_to_threshold (map, rows, cols, peak, 0, 1, threshold));
  int rho = (int) ceil (0.5 * (vertical + horizontal));
  return rho < 1 ? 1 : rho;
}

/* Offsets from the peak that address each sample of a periodic axis of n
 * once: [-(n-1)/2, n/2], cut to [-radius, radius]. */
static void
offset_range (int n, int radius, int *lo, int *hi)
{
  *lo = -((n - 1) / 2);
  *hi = n / 2;
  if (*lo < -radius)
    *lo = -radius;
  if (*hi > radius)
    *hi = radius;
}

static double
disc_power (const float *map, int rows, int cols, McvtPeak peak, int radius)
{
  int r0, r1, c0, c1;
  double sum = 0.0;

  offset_range (rows, radius, &r0, &r1);
  offset_range (cols, radius, &c0, &c1);
  for (int dr = r0; dr <= r1; dr++) {
    const float *row = map + (size_t) wrap (peak.row + dr, rows) * cols;
    for (int dc = c0; dc <= c1; dc++) {
      if (dr * dr + dc * dc > radius * radius)
        continue;
      float v = row[wrap (peak.col + dc, cols)];
      sum += (double) v * v;
    }
  }
  return sum;
}

static double
cross_power (const float *map, int rows, int cols, McvtPeak peak, int radius)
{
  int r0, r1, c0, c1;
  double sum = -(double) peak.value * peak.value;  /* the peak lies on both lines */

  offset_range (rows, radius, &r0, &r1);
  offset_range (cols, radius, &c0, &c1);
  for (int dr = r0; dr <= r1; dr++) {
    float v = map[(size_t) wrap (peak.row + dr, rows) * cols + peak.col];
    sum += (double) v * v;
  }
  for (int dc = c0; dc <= c1; dc++) {
    float v = map[(size_t) peak.row * cols + wrap (peak.col + dc, cols)];
    sum += (double) v * v;
  }
  return sum;
}

double
mcvt_islr (const float *map, int rows, int cols, McvtPeak peak,
    McvtIslrForm form, int *radius)
{
  int rho;
  double main_lobe, total, sidelobes;

  if (radius)
    *radius = 0;
  if (!(peak.value > 0.f))
    return -INFINITY;
  rho = mcvt_main_lobe_radius (map, rows, cols, peak);
  if (radius)
    *radius = rho;
  if (form == MCVT_ISLR_ROW_COLUMN) {
    main_lobe = cross_power (map, rows, cols, peak, rho);
    total = cross_power (map, rows, cols, peak, 10 * rho);
  } else {
    main_lobe = disc_power (map, rows, cols, peak, rho);
    total = disc_power (map, rows, cols, peak, 10 * rho);
  }
  sidelobes = total - main_lobe;
  if (sidelobes <= 1e-12 * main_lobe)
    return NO_SIDELOBE_DB;
  return 10.0 * log10 (main_lobe / sidelobes);
}
