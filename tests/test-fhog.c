/* Unit tests of the fHOG cell features (lib/fhog.c): cases whose answer is
 * known by hand (flat images, step edges at bin-centre angles, output size,
 * colour-channel selection, contrast invariance), and a comparison with a slow
 * direct transcription of the definition on random images. */
#include "test-common.h"

#include "fhog.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define NCH MCVT_FHOG_CHANNELS
#define CANARY 64
#define CANARY_VALUE -12345.0f
#define UNWRITTEN -999.0f
#define PI 3.14159265358979323846

typedef struct {
  int rows, cols;
  float *f; /* planar, NCH * rows * cols */
} Feat;

static uint32_t rng_state = 12345u;

static float
rnd (void)
{
  rng_state = rng_state * 1664525u + 1013904223u;
  return (float) (rng_state >> 8) / 16777216.0f;
}

/* Runs mcvt_fhog with a canary after the output and after a deliberately
 * misaligned scratch buffer, and checks both canaries and that every output
 * value was written and is finite. */
static Feat
run (const float *img, int w, int h, int ch, int cs)
{
  Feat f;
  f.rows = h / cs;
  f.cols = w / cs;
  size_t n = (size_t) NCH * f.rows * f.cols;
  f.f = malloc ((n + CANARY) * sizeof (float));
  for (size_t i = 0; i < n; i++)
    f.f[i] = UNWRITTEN;
  for (size_t i = n; i < n + CANARY; i++)
    f.f[i] = CANARY_VALUE;

  size_t ss = mcvt_fhog_scratch_size (w, h, cs);
  unsigned char *sbuf = malloc (ss + 4 + CANARY);
  unsigned char *scratch = sbuf + 4; /* not 64-byte aligned on purpose */
  memset (sbuf, 0x5a, ss + 4 + CANARY);
  mcvt_fhog (img, w, h, ch, cs, f.f, scratch);

  int scratch_ok = 1;
  for (int i = 0; i < 4; i++)
    scratch_ok &= sbuf[i] == 0x5a;
  for (size_t i = 0; i < CANARY; i++)
    scratch_ok &= scratch[ss + i] == 0x5a;
  CHECK (scratch_ok);
  int out_ok = 1, written = 1, finite = 1;
  for (size_t i = n; i < n + CANARY; i++)
    out_ok &= f.f[i] == CANARY_VALUE;
  for (size_t i = 0; i < n; i++) {
    written &= f.f[i] != UNWRITTEN;
    finite &= isfinite (f.f[i]) != 0;
  }
  CHECK (out_ok);
  CHECK (written);
  CHECK (finite);
  free (sbuf);
  return f;
}

static float
at (const Feat *f, int c, int r, int col)
{
  return f->f[(size_t) c * f->rows * f->cols + (size_t) r * f->cols + col];
}

static int
argmax (const Feat *f, int first, int n, int r, int c)
{
  int best = 0;
  for (int b = 1; b < n; b++)
    if (at (f, first + b, r, c) > at (f, first + best, r, c))
      best = b;
  return best;
}

static int
cell_is_zero (const Feat *f, int r, int c)
{
  for (int k = 0; k < NCH; k++)
    if (at (f, k, r, c) != 0.0f)
      return 0;
  return 1;
}

static double
max_diff (const Feat *a, const Feat *b)
{
  double m = 0.0;
  for (size_t i = 0; i < (size_t) NCH * a->rows * a->cols; i++) {
    double d = fabs ((double) a->f[i] - b->f[i]);
    if (d > m)
      m = d;
  }
  return m;
}

/* ------------------------------------------------------------- reference */

/* A slow, direct transcription of the definition: atan2 for the orientation,
 * every cell visits every pixel for its bilinear weight, clamped blocks. */
static void
reference (const float *img, int w, int h, int ch, int cs, float *out)
{
  int rows = h / cs, cols = w / cs;
  double *hist = calloc ((size_t) rows * cols * 18, sizeof (double));
  double *energy = calloc ((size_t) rows * cols, sizeof (double));

  for (int y = 0; y < h; y++)
    for (int x = 0; x < w; x++) {
      int xl = x > 0 ? x - 1 : 0, xr = x < w - 1 ? x + 1 : w - 1;
      int yu = y > 0 ? y - 1 : 0, yd = y < h - 1 ? y + 1 : h - 1;
      double gx = 0, gy = 0, gm = -1;
      for (int k = 0; k < ch; k++) {
        double dx = img[(y * w + xr) * ch + k] - img[(y * w + xl) * ch + k];
        double dy = img[(yd * w + x) * ch + k] - img[(yu * w + x) * ch + k];
        if (dx * dx + dy * dy > gm) {
          gm = dx * dx + dy * dy;
          gx = dx;
          gy = dy;
        }
      }
      double mag = sqrt (gm);
      double theta = atan2 (gy, gx);
      if (theta < 0)
        theta += 2 * PI;
      int bin = (int) floor (theta / (PI / 9) + 0.5) % 18;
      for (int r = 0; r < rows; r++)
        for (int c = 0; c < cols; c++) {
          double wx = 1 - fabs ((x + 0.5) - (c + 0.5) * cs) / cs;
          double wy = 1 - fabs ((y + 0.5) - (r + 0.5) * cs) / cs;
          if (wx > 0 && wy > 0)
            hist[(r * cols + c) * 18 + bin] += wx * wy * mag;
        }
    }
  for (int i = 0; i < rows * cols; i++)
    for (int b = 0; b < 9; b++) {
      double s = hist[i * 18 + b] + hist[i * 18 + b + 9];
      energy[i] += s * s;
    }
  int n = rows * cols;
  for (int r = 0; r < rows; r++)
    for (int c = 0; c < cols; c++) {
      double nk[4];
      int k = 0;
      for (int dr = -1; dr <= 1; dr += 2)
        for (int dc = -1; dc <= 1; dc += 2) {
          int r2 = r + dr, c2 = c + dc;
          r2 = r2 < 0 ? 0 : r2 >= rows ? rows - 1 : r2;
          c2 = c2 < 0 ? 0 : c2 >= cols ? cols - 1 : c2;
          double e = energy[r * cols + c] + energy[r * cols + c2]
              + energy[r2 * cols + c] + energy[r2 * cols + c2];
          nk[k++] = 1 / sqrt (e + 1e-4);
        }
      const double *hc = hist + (r * cols + c) * 18;
      double t[4] = { 0, 0, 0, 0 };
      for (int b = 0; b < 18; b++) {
        double s = 0;
        for (k = 0; k < 4; k++) {
          double v = fmin (hc[b] * nk[k], 0.2);
          s += v;
          t[k] += v;
        }
        out[b * n + r * cols + c] = (float) (0.5 * s);
      }
      for (int b = 0; b < 9; b++) {
        double s = 0;
        for (k = 0; k < 4; k++)
          s += fmin ((hc[b] + hc[b + 9]) * nk[k], 0.2);
        out[(18 + b) * n + r * cols + c] = (float) (0.5 * s);
      }
      for (k = 0; k < 4; k++)
        out[(27 + k) * n + r * cols + c] = (float) (0.2357 * t[k]);
    }
  free (hist);
  free (energy);
}

/* ----------------------------------------------------------------- cases */

static void
test_uniform (void)
{
  const int w = 33, h = 26, cs = 4;
  float *g = malloc (sizeof (float) * w * h);
  float *rgb = malloc (sizeof (float) * w * h * 3);
  for (int i = 0; i < w * h; i++) {
    g[i] = 0.7f;
    rgb[3 * i] = 0.2f;
    rgb[3 * i + 1] = 0.5f;
    rgb[3 * i + 2] = 0.9f;
  }
  Feat a = run (g, w, h, 1, cs);
  Feat b = run (rgb, w, h, 3, cs);
  int zero_a = 1, zero_b = 1;
  for (size_t i = 0; i < (size_t) NCH * a.rows * a.cols; i++) {
    zero_a &= a.f[i] == 0.0f;
    zero_b &= b.f[i] == 0.0f;
  }
  CHECK (zero_a);
  CHECK (zero_b);

  /* All-zero image too. */
  memset (g, 0, sizeof (float) * w * h);
  Feat z = run (g, w, h, 1, cs);
  int zero_z = 1;
  for (size_t i = 0; i < (size_t) NCH * z.rows * z.cols; i++)
    zero_z &= z.f[i] == 0.0f;
  CHECK (zero_z);
  free (a.f);
  free (b.f);
  free (z.f);
  free (g);
  free (rgb);
}

/* A vertical step between columns 15 and 16 of a 32x32 image, cell 4: only
 * pixels 15 and 16 have a gradient (+-1 along x), voting into cell columns 3
 * and 4 only. Every such cell has a single orientation, so all four
 * normalised values truncate to 0.2: the feature of that bin is
 * 0.5 * 4 * 0.2 = 0.4 (sensitive and insensitive) and each texture feature is
 * 0.2357 * 0.2. Every other cell is exactly zero. */
static void
check_vertical_edge (int bright_right)
{
  const int n = 32, cs = 4;
  float *img = malloc (sizeof (float) * n * n);
  for (int y = 0; y < n; y++)
    for (int x = 0; x < n; x++)
      img[y * n + x] = ((x >= 16) == bright_right) ? 0.9f : 0.1f;
  Feat f = run (img, n, n, 1, cs);
  CHECK (f.rows == 8 && f.cols == 8);
  int sens = bright_right ? 0 : 9;
  for (int r = 0; r < f.rows; r++)
    for (int c = 0; c < f.cols; c++) {
      if (c == 3 || c == 4) {
        CHECK (argmax (&f, 0, 18, r, c) == sens);
        CHECK (argmax (&f, 18, 9, r, c) == 0);
        for (int b = 0; b < 18; b++)
          CHECK_NEAR (at (&f, b, r, c), b == sens ? 0.4 : 0.0, 1e-6);
        for (int b = 0; b < 9; b++)
          CHECK_NEAR (at (&f, 18 + b, r, c), b == 0 ? 0.4 : 0.0, 1e-6);
        for (int k = 0; k < 4; k++)
          CHECK_NEAR (at (&f, 27 + k, r, c), 0.2357 * 0.2, 1e-6);
      } else {
        CHECK (cell_is_zero (&f, r, c));
      }
    }
  free (f.f);
  free (img);
}

/* A straight edge whose gradient points along @deg degrees: the intensity is
 * a ramp clamp(d / 6, 0, 1) of the signed distance d from a line through the
 * image centre, so pixels inside the ramp have a gradient exactly along
 * @deg. Cells whose centre is near the line must have their dominant bins at
 * @sens / @insens; cells whose support (their pixels +-cs, and +-1 for the
 * differences) lies entirely on one flat side must be exactly zero. */
static void
check_angled_edge (double deg, int sens, int insens, int channels)
{
  const int w = 48, h = 40, cs = 4;
  const double ramp = 6.0;
  double ct = cos (deg * PI / 180), st = sin (deg * PI / 180);
  double x0 = w / 2.0, y0 = h / 2.0;
  float *img = malloc (sizeof (float) * w * h * channels);
  for (int y = 0; y < h; y++)
    for (int x = 0; x < w; x++) {
      double d = (x - x0) * ct + (y - y0) * st;
      double v = d / ramp;
      v = v < 0 ? 0 : v > 1 ? 1 : v;
      for (int k = 0; k < channels; k++)
        img[(y * w + x) * channels + k] = (float) (0.2 + 0.6 * v) * (k + 1);
    }
  Feat f = run (img, w, h, channels, cs);
  int near = 0, far = 0, near_ok = 1, far_ok = 1;
  for (int r = 0; r < f.rows; r++)
    for (int c = 0; c < f.cols; c++) {
      double xc = (c + 0.5) * cs - 0.5, yc = (r + 0.5) * cs - 0.5;
      double d = (xc - x0) * ct + (yc - y0) * st;
      /* centre to the middle of the ramp */
      double dm = d - ramp / 2;
      if (fabs (dm) < 2.0) {
        near++;
        near_ok &= argmax (&f, 0, 18, r, c) == sens;
        near_ok &= argmax (&f, 18, 9, r, c) == insens;
      }
      /* half-diagonal of the support box */
      double reach = (cs + 1) * sqrt (2.0) + 0.5;
      if (d + reach < 0 || d - reach > ramp) {
        far++;
        far_ok &= cell_is_zero (&f, r, c);
      }
    }
  CHECK (near >= 8);
  CHECK (far >= 20);
  CHECK (near_ok);
  CHECK (far_ok);
  if (!near_ok || !far_ok)
    fprintf (stderr, "  (edge at %g degrees, %d channels)\n", deg, channels);
  free (f.f);
  free (img);
}

/* A horizontal edge, bright below: the gradient points along +y (90 degrees),
 * halfway between bins 4 and 5; all sensitive mass must be in those two bins
 * and all insensitive mass in bins 4 and 5. */
static void
test_horizontal_edge (void)
{
  const int n = 32, cs = 4;
  float *img = malloc (sizeof (float) * n * n);
  for (int y = 0; y < n; y++)
    for (int x = 0; x < n; x++)
      img[y * n + x] = y >= 16 ? 1.0f : 0.0f;
  Feat f = run (img, n, n, 1, cs);
  int ok = 1;
  for (int r = 0; r < f.rows; r++)
    for (int c = 0; c < f.cols; c++) {
      if (r == 3 || r == 4) {
        int s = argmax (&f, 0, 18, r, c), i = argmax (&f, 18, 9, r, c);
        ok &= s == 4 || s == 5;
        ok &= i == 4 || i == 5;
        for (int b = 0; b < 18; b++)
          if (b != 4 && b != 5)
            ok &= at (&f, b, r, c) == 0.0f;
      } else {
        ok &= cell_is_zero (&f, r, c);
      }
    }
  CHECK (ok);
  free (f.f);
  free (img);
}

/* 30 x 21 with cell 4: 7 columns, 5 rows, nothing written past them (run()
 * checks the canary, that all 31 * 35 values were written, and the scratch). */
static void
test_dims (void)
{
  const int w = 30, h = 21, cs = 4;
  float *img = malloc (sizeof (float) * w * h * 3);
  for (int i = 0; i < w * h * 3; i++)
    img[i] = rnd ();
  Feat a = run (img, w, h, 1, cs);
  CHECK (a.rows == 5);
  CHECK (a.cols == 7);
  Feat b = run (img, w, h, 3, cs);
  free (a.f);
  free (b.f);

  /* Smaller than one cell: nothing at all is written. */
  Feat c = run (img, 3, 3, 1, 4);
  CHECK (c.rows == 0 && c.cols == 0);
  free (c.f);
  /* One-pixel cells and one-pixel-wide images do not crash or overrun. */
  Feat d = run (img, 1, 7, 1, 1);
  Feat e = run (img, 7, 1, 3, 1);
  Feat g = run (img, 5, 4, 3, 1);
  free (d.f);
  free (e.f);
  free (g.f);
  free (img);
}

/* An edge only in the blue channel gives exactly the features of that
 * channel alone; and the channel of largest gradient is the one used. */
static void
test_colour (void)
{
  const int w = 40, h = 36, cs = 4;
  float *rgb = malloc (sizeof (float) * w * h * 3);
  float *blue = malloc (sizeof (float) * w * h);
  float *pat = malloc (sizeof (float) * w * h);
  double ct = cos (40 * PI / 180), st = sin (40 * PI / 180);
  for (int y = 0; y < h; y++)
    for (int x = 0; x < w; x++) {
      int i = y * w + x;
      blue[i] = (x - 20) * ct + (y - 18) * st > 0 ? 0.8f : 0.15f;
      rgb[3 * i] = 0.3f;
      rgb[3 * i + 1] = 0.6f;
      rgb[3 * i + 2] = blue[i];
    }
  Feat a = run (rgb, w, h, 3, cs);
  Feat b = run (blue, w, h, 1, cs);
  CHECK (max_diff (&a, &b) == 0.0);
  int nonzero = 0;
  for (size_t i = 0; i < (size_t) NCH * b.rows * b.cols; i++)
    nonzero += b.f[i] != 0.0f;
  CHECK (nonzero > 50);
  free (a.f);
  free (b.f);

  /* R = P, G = -2 P, B = 0.5 P + 0.1: G always has the largest gradient. */
  for (int i = 0; i < w * h; i++)
    pat[i] = rnd ();
  for (int i = 0; i < w * h; i++) {
    rgb[3 * i] = pat[i];
    rgb[3 * i + 1] = -2.0f * pat[i];
    rgb[3 * i + 2] = 0.5f * pat[i] + 0.1f;
    blue[i] = -2.0f * pat[i];
  }
  a = run (rgb, w, h, 3, cs);
  b = run (blue, w, h, 1, cs);
  CHECK (max_diff (&a, &b) == 0.0);
  free (a.f);
  free (b.f);
  free (rgb);
  free (blue);
  free (pat);
}

/* Multiplying the image by a positive constant leaves the features alone. */
static void
test_contrast (void)
{
  const int w = 52, h = 44, cs = 4;
  float *img = malloc (sizeof (float) * w * h * 3);
  float *scaled = malloc (sizeof (float) * w * h * 3);
  /* smooth-ish random texture plus an edge */
  for (int y = 0; y < h; y++)
    for (int x = 0; x < w; x++)
      for (int k = 0; k < 3; k++)
        img[(y * w + x) * 3 + k] = 0.3f * rnd ()
            + 0.2f * (float) sin (0.3 * x + 0.2 * y * (k + 1))
            + (x > 2 * y ? 0.4f : 0.0f);
  const float factors[] = { 0.25f, 3.0f, 255.0f };
  for (int ch = 1; ch <= 3; ch += 2) {
    Feat base = run (img, w, h, ch, cs);
    for (int j = 0; j < 3; j++) {
      for (int i = 0; i < w * h * ch; i++)
        scaled[i] = img[i] * factors[j];
      Feat f = run (scaled, w, h, ch, cs);
      CHECK_NEAR (max_diff (&base, &f), 0.0, 1e-4);
      free (f.f);
    }
    free (base.f);
  }
  free (img);
  free (scaled);
}

/* Against the slow reference, on random images of odd sizes. */
static void
test_reference (void)
{
  const struct { int w, h, ch, cs; } cases[] = {
    { 37, 29, 1, 4 }, { 37, 29, 3, 4 }, { 50, 50, 3, 6 }, { 8, 8, 1, 4 },
    { 9, 13, 3, 3 }, { 21, 17, 1, 5 }, { 6, 5, 3, 1 }, { 64, 48, 3, 8 },
    /* remainders past the last cell centre: those pixels' votes drop */
    { 39, 31, 3, 4 }, { 47, 45, 1, 8 }, { 2, 2, 1, 1 }, { 1, 1, 3, 1 },
  };
  for (size_t t = 0; t < sizeof cases / sizeof cases[0]; t++) {
    int w = cases[t].w, h = cases[t].h, ch = cases[t].ch, cs = cases[t].cs;
    float *img = malloc (sizeof (float) * w * h * ch);
    for (int i = 0; i < w * h * ch; i++)
      img[i] = rnd ();
    Feat f = run (img, w, h, ch, cs);
    float *ref = malloc (sizeof (float) * NCH * f.rows * f.cols);
    reference (img, w, h, ch, cs, ref);
    Feat r = { f.rows, f.cols, ref };
    double d = max_diff (&f, &r);
    CHECK_NEAR (d, 0.0, 2e-5);
    free (f.f);
    free (ref);
    free (img);
  }
}

int
main (void)
{
  test_uniform ();
  check_vertical_edge (1);
  check_vertical_edge (0);
  test_horizontal_edge ();
  for (int ch = 1; ch <= 3; ch += 2) {
    check_angled_edge (40, 2, 2, ch);
    check_angled_edge (200, 10, 1, ch);
    check_angled_edge (120, 6, 6, ch);
    check_angled_edge (300, 15, 6, ch);
  }
  test_dims ();
  test_colour ();
  test_contrast ();
  test_reference ();
  return test_finish ();
}
