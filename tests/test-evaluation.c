/* Softmax fusion, the ISLR and the gate, on maps and values whose answer is
 * known by hand. */
#include "fusion.h"
#include "gate.h"
#include "islr.h"
#include "test-common.h"

#include <math.h>
#include <stdlib.h>

enum { R = 96, C = 96 };

/* A Gaussian peak of standard deviation @s at (pr, pc) of a periodic map. */
static void
gaussian (float *map, int pr, int pc, double s, double amplitude)
{
  for (int r = 0; r < R; r++)
    for (int c = 0; c < C; c++) {
      int dr = abs (r - pr), dc = abs (c - pc);
      dr = dr > R / 2 ? R - dr : dr;
      dc = dc > C / 2 ? C - dc : dc;
      map[r * C + c] += (float) (amplitude * exp (-0.5 * (dr * dr + dc * dc) / (s * s)));
    }
}

static void
test_islr_of_a_gaussian (void)
{
  static float map[R * C];
  double s = 3.0;
  int rho;

  gaussian (map, 40, 50, s, 1.0);
  McvtPeak peak = mcvt_map_peak (map, R, C);
  CHECK (peak.row == 40 && peak.col == 50);

  /* The -3 dB half-width of exp(-x^2 / 2 s^2) is s sqrt(ln 2) = 2.50, so
   * rho = 3; squared, the peak is exp(-r^2 / s^2), whose power within R is
   * proportional to 1 - exp(-R^2 / s^2): the continuous ISLR is
   * 10 log10((1 - e^-1) / (e^-1 - e^-100)) = 2.36 dB. */
  CHECK (mcvt_main_lobe_radius (map, R, C, peak) == 3);
  double islr = mcvt_islr (map, R, C, peak, MCVT_ISLR_2D, &rho);
  CHECK (rho == 3);
  CHECK_NEAR (islr, 10 * log10 ((1 - exp (-1.0)) / exp (-1.0)), 0.35);

  /* Along a line the power within R goes as erf(R / s): a row and a column
   * hold relatively more of their power near the peak. */
  double cross = mcvt_islr (map, R, C, peak, MCVT_ISLR_ROW_COLUMN, NULL);
  CHECK (cross > islr);

  /* A second, equal peak elsewhere: the sidelobes now hold as much power as
   * the main lobe and more, so the ISLR drops below 0 dB. */
  gaussian (map, 40, 70, s, 1.0);
  peak = mcvt_map_peak (map, R, C);
  double doubled = mcvt_islr (map, R, C, peak, MCVT_ISLR_2D, NULL);
  CHECK (doubled < islr - 2.0);
  CHECK (doubled < 0.0);

  /* No sidelobe power at all, and a non-positive peak. */
  static float spike[R * C];
  spike[5 * C + 5] = 1.f;
  CHECK (mcvt_islr (spike, R, C, mcvt_map_peak (spike, R, C), MCVT_ISLR_2D, NULL) == 100.0);
  spike[5 * C + 5] = 0.f;
  CHECK (isinf (mcvt_islr (spike, R, C, mcvt_map_peak (spike, R, C), MCVT_ISLR_2D, NULL)));
}

static void
test_islr_falls_with_the_floor (void)
{
  static float low[R * C], high[R * C];
  /* The same peak over a flat floor: the higher the floor, the more power
   * lies outside the main lobe, the lower the ISLR. */
  for (int i = 0; i < R * C; i++) {
    low[i] = 0.01f;
    high[i] = 0.1f;
  }
  gaussian (low, 48, 48, 3.0, 1.0);
  gaussian (high, 48, 48, 3.0, 1.0);
  double il = mcvt_islr (low, R, C, mcvt_map_peak (low, R, C), MCVT_ISLR_2D, NULL);
  double ih = mcvt_islr (high, R, C, mcvt_map_peak (high, R, C), MCVT_ISLR_2D, NULL);
  CHECK (isfinite (il) && isfinite (ih));
  CHECK (ih < il - 3.0);
}

static void
test_gate_truth_table (void)
{
  const double g1 = 0.8, g2 = 0.5, g3 = -2.5;
  const struct { double islr[3]; McvtGateVerdict verdict; } rows[] = {
    { { 5.0, 5.0, 5.0 }, MCVT_GATE_PASS },
    { { 0.7, 0.7, 0.7 }, MCVT_GATE_FAIL },   /* all three below g1 */
    { { 0.7, 0.7, 0.9 }, MCVT_GATE_PASS },   /* two below g1, none below g2 */
    { { 0.4, 0.4, 5.0 }, MCVT_GATE_FAIL },   /* two below g2 */
    { { 0.4, 0.6, 5.0 }, MCVT_GATE_PASS },   /* one below g2 */
    { { -3.0, 5.0, 5.0 }, MCVT_GATE_FAIL },  /* one below g3 */
    { { -2.4, 5.0, 5.0 }, MCVT_GATE_PASS },  /* one below g2, above g3 */
    { { 0.8, 0.8, 0.8 }, MCVT_GATE_PASS },   /* thresholds are strict */
  };
  for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
    CHECK (mcvt_gate (rows[i].islr, 3, g1, g2, g3) == rows[i].verdict);
    /* the margin's sign is the verdict */
    CHECK ((mcvt_gate_margin (rows[i].islr, 3, g1, g2, g3) >= 0)
        == (rows[i].verdict == MCVT_GATE_PASS));
  }
  /* the least distance: the second smallest, 0.45, is 0.05 below g2 */
  double close[3] = { 5.0, 0.4, 0.45 };
  CHECK (fabs (mcvt_gate_margin (close, 3, g1, g2, g3) - (0.45 - g2)) < 1e-12);
  double none[2] = { NAN, INFINITY };
  CHECK (isnan (mcvt_gate_margin (none, 2, g1, g2, g3)));

  /* Fewer cues: one cue fails below g1 ("all" of one), two need both below
   * g1 or both below g2. */
  double one[1] = { 0.7 }, two[2] = { 0.7, 0.9 };
  CHECK (mcvt_gate (one, 1, g1, g2, g3) == MCVT_GATE_FAIL);
  CHECK (mcvt_gate (two, 2, g1, g2, g3) == MCVT_GATE_PASS);
}

static void
test_fusion (void)
{
  enum { N = 50 };
  float a[N], b[N], c[N], sa[N], sb[N], sc[N], fused[N];
  const float *maps[3] = { a, b, c };

  for (int i = 0; i < N; i++) {
    a[i] = sinf (i * 0.3f);
    b[i] = 0.02f * i;
    c[i] = 30.f + cosf (i * 0.1f);   /* large values: no overflow */
  }
  mcvt_softmax (a, N, sa);
  mcvt_softmax (b, N, sb);
  mcvt_softmax (c, N, sc);
  double total = 0;
  for (int i = 0; i < N; i++)
    total += sa[i];
  CHECK_NEAR (total, 1.0, 1e-5);

  /* The softmax's exponentials (four at a time, not expf's) over a range
   * that spans 0 to underflow, against exp in double. */
  enum { W = 1001 };
  static float wide_range[W], wide_softmax[W];
  double log_z = 0;
  for (int i = 0; i < W; i++) {
    wide_range[i] = -0.1f * i + 0.013f * (i % 7);
    log_z += exp ((double) wide_range[i]);
  }
  log_z = log (log_z);
  mcvt_softmax (wide_range, W, wide_softmax);
  for (int i = 0; i < W; i++) {
    double want = exp ((double) wide_range[i] - log_z);
    if (want > 1e-37)
      CHECK_NEAR (wide_softmax[i], want, 2e-5 * want);
  }

  size_t best = mcvt_fuse (maps, 3, N, MCVT_FUSION_SOFTMAX, fused);
  size_t direct_best = 0;
  for (int i = 0; i < N; i++) {
    double product = (double) sa[i] * sb[i] * sc[i];
    CHECK_NEAR (fused[i], product, 1e-5 * product);
    if (product > (double) sa[direct_best] * sb[direct_best] * sc[direct_best])
      direct_best = i;
  }
  CHECK (best == direct_best);

  /* One map alone fuses to its softmax, peaked where the map is. */
  best = mcvt_fuse (maps, 1, N, MCVT_FUSION_SOFTMAX, fused);
  size_t a_best = 0;
  for (int i = 0; i < N; i++) {
    CHECK_NEAR (fused[i], sa[i], 1e-6);
    if (a[i] > a[a_best])
      a_best = i;
  }
  CHECK (best == a_best);

  /* Range normalisation: a map scaled and shifted fuses like the original,
   * and one map alone keeps its arg-max. */
  float b_scaled[N];
  const float *scaled_maps[3] = { a, b_scaled, c };
  float fused_scaled[N];
  for (int i = 0; i < N; i++)
    b_scaled[i] = 7.f * b[i] - 3.f;
  CHECK (mcvt_fuse (maps, 3, N, MCVT_FUSION_RANGE_SOFTMAX, fused)
      == mcvt_fuse (scaled_maps, 3, N, MCVT_FUSION_RANGE_SOFTMAX, fused_scaled));
  for (int i = 0; i < N; i++)
    CHECK_NEAR (fused_scaled[i], fused[i], 1e-5 * fused[i]);
  CHECK (mcvt_fuse (maps, 1, N, MCVT_FUSION_RANGE_SOFTMAX, fused) == a_best);
  /* ... whereas the raw softmax lets the widest map decide: a map with
   * seven times the range of the others wins its peak. */
  float wide[N];
  const float *raw_maps[2] = { a, wide };
  for (int i = 0; i < N; i++)
    wide[i] = 7.f * b[i];            /* peaks at the last index */
  CHECK (mcvt_fuse (raw_maps, 2, N, MCVT_FUSION_SOFTMAX, fused) == N - 1);
}

int
main (void)
{
  test_islr_of_a_gaussian ();
  test_islr_falls_with_the_floor ();
  test_gate_truth_table ();
  test_fusion ();
  return test_finish ();
}
