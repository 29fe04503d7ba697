/* fHOG cell features after Felzenszwalb, Girshick, McAllester and Ramanan,
 * "Object Detection with Discriminatively Trained Part Based Models",
 * PAMI 2010, sections 6.1-6.3, with the 31-dimensional analytic projection.
 *
 * One pass over the pixel rows, then one over the cell rows:
 *   1. per pixel: centred-difference gradient (coordinates clamped at the
 *      border; for colour, the channel of largest magnitude), its magnitude
 *      and its contrast-sensitive orientation bin, the nearest of 18 centres
 *      at k * 20 degrees (found by comparisons with the bin boundaries, no
 *      atan2);
 *   2. the magnitude is voted bilinearly into the 4 nearest cell centres,
 *      which sit at (c + 0.5) * cell_size; votes off the grid are dropped;
 *   3. per cell: the gradient energy of the contrast-insensitive histogram,
 *      four normalisation factors from the four 2x2 blocks of cells that
 *      contain the cell (neighbours off the grid clamp to the border cell),
 *      and the 18 + 9 + 4 truncated, projected features.
 *
 * Everything lives in the caller's scratch: the cell histograms (planar, one
 * plane per sensitive bin, so that step 3 runs along contiguous cells), the
 * cell energies, per-row buffers and the bilinear offsets and weights of
 * every pixel column and row, computed once per call (so there is no
 * per-pixel division). The per-row loops are written branch-free so that
 * compilers vectorise them. */
#include "fhog.h"

#include <math.h>
#include <stdint.h>

#define NSENS MCVT_FHOG_SENSITIVE_BINS
#define NINSENS MCVT_FHOG_INSENSITIVE_BINS

/* Added to the sum of block energies before the inverse square root: keeps a
 * gradient-free block finite (its features are then exactly 0) and damps
 * noise in nearly flat blocks. Felzenszwalb's value; negligible for images
 * in [0, 1] or [0, 255] with visible structure. */
#define FHOG_EPS 1e-4f
#define FHOG_TRUNC 0.2f
#define FHOG_TEXTURE 0.2357f /* ~ 1 / sqrt (18) */

/* cos and sin of the bin boundaries 10, 30, 50 and 70 degrees. */
#define COS10 0.98480775301f
#define SIN10 0.17364817767f
#define COS30 0.86602540378f
#define SIN30 0.5f
#define COS50 0.64278760969f
#define SIN50 0.76604444312f
#define COS70 0.34202014333f
#define SIN70 0.93969262079f

/* ------------------------------------------------------------ scratch */

/* Offsets of the scratch blocks; each starts on a 64-byte boundary. */
typedef struct {
  size_t hist, energy, norm, tex;      /* per cell / per cell column */
  size_t ring;                         /* 3 rows x 3 planar channels */
  size_t m2, bin;                      /* per pixel of a row */
  size_t xoff, xw, yoff, yw;           /* bilinear tables */
  size_t total;
} Layout;

static size_t
align_up (size_t n)
{
  return (n + 63) & ~(size_t) 63;
}

static void
layout (int width, int height, int cell_size, Layout *l)
{
  size_t w = width > 0 ? (size_t) width : 0;
  size_t h = height > 0 ? (size_t) height : 0;
  size_t rows = 0, cols = 0;
  size_t at = 0;

  if (cell_size > 0) {
    rows = h / (size_t) cell_size;
    cols = w / (size_t) cell_size;
  }
  size_t cells = rows * cols;

#define BLOCK(field, bytes) l->field = at; at = align_up (at + (bytes))
  BLOCK (hist, cells * NSENS * sizeof (float));
  BLOCK (energy, cells * sizeof (float));
  BLOCK (norm, 4 * cols * sizeof (float));
  BLOCK (tex, 4 * cols * sizeof (float));
  BLOCK (ring, 9 * w * sizeof (float));
  BLOCK (m2, w * sizeof (float));
  BLOCK (bin, w * sizeof (int32_t));
  BLOCK (xoff, 2 * w * sizeof (int32_t));
  BLOCK (xw, 2 * w * sizeof (float));
  BLOCK (yoff, 2 * h * sizeof (int32_t));
  BLOCK (yw, 2 * h * sizeof (float));
#undef BLOCK
  /* + 63: the caller's pointer need not be aligned; we align it ourselves. */
  l->total = at + 63;
}

size_t
mcvt_fhog_scratch_size (int width, int height, int cell_size)
{
  Layout l;
  layout (width, height, cell_size, &l);
  return l.total;
}

/* Bilinear vote of pixel @i along one axis of @n pixels into @ncells cells of
 * @cell_size: the two cells (as offsets, multiplied by @stride) and their
 * weights. Pixel i is centred at i + 0.5, cell c at (c + 0.5) * cell_size. A
 * cell off the grid gets weight 0 and offset 0 (a harmless vote of 0). */
static void
axis_weights (int n, int cell_size, int ncells, int32_t stride,
    int32_t *off, float *wt)
{
  double inv = 1.0 / cell_size;
  for (int i = 0; i < n; i++) {
    double u = (i + 0.5) * inv - 0.5;
    int c0 = (int) floor (u);
    float f = (float) (u - c0);
    int c1 = c0 + 1;
    float w0 = 1.0f - f, w1 = f;
    if (c0 < 0 || c0 >= ncells) {
      c0 = 0;
      w0 = 0.0f;
    }
    if (c1 < 0 || c1 >= ncells) {
      c1 = 0;
      w1 = 0.0f;
    }
    off[2 * i] = c0 * stride;
    off[2 * i + 1] = c1 * stride;
    wt[2 * i] = w0;
    wt[2 * i + 1] = w1;
  }
}

/* ------------------------------------------------------- pixel rows */

/* Contrast-sensitive bin of gradient (@gx, @gy): the nearest bin centre
 * k * 20 degrees, without atan2. The gradient is folded into the first
 * quadrant (|gx|, |gy|), whose angle a in [0, 90] degrees has bin k = the
 * number of the bin boundaries 10, 30, 50, 70 degrees below it (a exceeds
 * phi exactly when cos (phi) |gy| > sin (phi) |gx|); unfolding maps k to
 * 9 - k (gx < 0: angle 180 - a) and then b to 18 - b (gy < 0: 360 - a).
 * Written with ifs rather than ?:, which GCC 12 if-converts (and so
 * vectorises) more readily. */
static inline int
bin_of (float gx, float gy)
{
  const float ax = fabsf (gx), ay = fabsf (gy);
  int b = (COS10 * ay > SIN10 * ax) + (COS30 * ay > SIN30 * ax)
      + (COS50 * ay > SIN50 * ax) + (COS70 * ay > SIN70 * ax);
  if (gx < 0.0f)
    b = NINSENS - b;
  if (gy < 0.0f)
    b = NSENS - b;
  if (b >= NSENS)
    b -= NSENS;
  return b;
}

/* Gradient, squared magnitude and bin of pixels [@x0, @x1) of a 1-channel
 * row; @up, @row, @down are the rows y - 1, y, y + 1 (already clamped) and
 * x0 > 0, x1 < width (the caller clamps the ends). */
static void
row_grad1 (const float *restrict up, const float *restrict row,
    const float *restrict down, int x0, int x1, float *restrict m2,
    int32_t *restrict bin)
{
  for (int x = x0; x < x1; x++) {
    const float gx = row[x + 1] - row[x - 1], gy = down[x] - up[x];
    m2[x] = gx * gx + gy * gy;
    bin[x] = bin_of (gx, gy);
  }
}

/* The same for 3 planar channel rows (u[k], c[k], d[k]): at each pixel the
 * gradient of the channel of largest squared magnitude (the first on ties). */
static void
row_grad3 (const float *restrict u0, const float *restrict u1,
    const float *restrict u2, const float *restrict c0,
    const float *restrict c1, const float *restrict c2,
    const float *restrict d0, const float *restrict d1,
    const float *restrict d2, int x0, int x1, float *restrict m2,
    int32_t *restrict bin)
{
  for (int x = x0; x < x1; x++) {
    float gx = c0[x + 1] - c0[x - 1], gy = d0[x] - u0[x];
    float m = gx * gx + gy * gy;
    const float gx1 = c1[x + 1] - c1[x - 1], gy1 = d1[x] - u1[x];
    const float m1 = gx1 * gx1 + gy1 * gy1;
    const float gx2 = c2[x + 1] - c2[x - 1], gy2 = d2[x] - u2[x];
    const float mm2 = gx2 * gx2 + gy2 * gy2;
    if (m1 > m) {
      gx = gx1;
      gy = gy1;
      m = m1;
    }
    if (mm2 > m) {
      gx = gx2;
      gy = gy2;
      m = mm2;
    }
    m2[x] = m;
    bin[x] = bin_of (gx, gy);
  }
}

/* Pixel @x of a row of @width, with clamped neighbours, for the row ends:
 * @nch planar channel rows in u[], c[], d[]. */
static void
grad_edge (const float *const *u, const float *const *c,
    const float *const *d, int nch, int width, int x, float *m2,
    int32_t *bin)
{
  const int xl = x > 0 ? x - 1 : 0, xr = x < width - 1 ? x + 1 : width - 1;
  float bx = 0.0f, by = 0.0f, bm = -1.0f;
  for (int k = 0; k < nch; k++) {
    const float gx = c[k][xr] - c[k][xl], gy = d[k][x] - u[k][x];
    const float m = gx * gx + gy * gy;
    if (m > bm) {
      bx = gx;
      by = gy;
      bm = m;
    }
  }
  m2[x] = bm;
  bin[x] = bin_of (bx, by);
}

/* Splits an interleaved 3-channel row into three planar rows. */
static void
deinterleave3 (const float *restrict src, int width, float *restrict p0,
    float *restrict p1, float *restrict p2)
{
  for (int x = 0; x < width; x++) {
    p0[x] = src[3 * x];
    p1[x] = src[3 * x + 1];
    p2[x] = src[3 * x + 2];
  }
}

/* Bilinear votes of the magnitudes (square roots of @m2) of one pixel row
 * into the two cell rows @h0 and @h1 (of weights @wy0 and @wy1), histogram
 * planes @plane apart. h0 and h1, and the two cells of a pixel, coincide
 * when a vote is dropped (weight 0 at offset 0), hence no restrict there. */
static void
row_vote (const float *restrict m2, const int32_t *restrict bin,
    int32_t plane, const int32_t *restrict xoff, const float *restrict xw,
    int width, float *h0, float *h1, float wy0, float wy1)
{
  for (int x = 0; x < width; x++) {
    const float m = sqrtf (m2[x]);
    const int32_t o = bin[x] * plane;
    const int32_t o0 = xoff[2 * x] + o, o1 = xoff[2 * x + 1] + o;
    const float v0 = m * xw[2 * x], v1 = m * xw[2 * x + 1];
    h0[o0] += wy0 * v0;
    h0[o1] += wy0 * v1;
    h1[o0] += wy1 * v0;
    h1[o1] += wy1 * v1;
  }
}

/* -------------------------------------------------------- cell rows */

static inline float
clip (float v)
{
  return v < FHOG_TRUNC ? v : FHOG_TRUNC;
}

/* Features of cell row @r. @hist: planes of @ncells; @norm, @tex: 4 x @cols
 * temporaries. */
static void
cell_row (const float *restrict hist, const float *restrict energy,
    int rows, int cols, int r, float *restrict norm, float *restrict tex,
    float *restrict out)
{
  const size_t ncells = (size_t) rows * cols;
  const float *e_r = energy + (size_t) r * cols;
  const float *e_u = energy + (size_t) (r > 0 ? r - 1 : 0) * cols;
  const float *e_d = energy + (size_t) (r < rows - 1 ? r + 1 : r) * cols;
  float *restrict n0 = norm, *restrict n1 = norm + cols;
  float *restrict n2 = norm + 2 * cols, *restrict n3 = norm + 3 * cols;
  float *restrict t0 = tex, *restrict t1 = tex + cols;
  float *restrict t2 = tex + 2 * cols, *restrict t3 = tex + 3 * cols;

  /* The four 2x2 blocks containing the cell: up-left, up-right, down-left,
   * down-right. */
  for (int c = 0; c < cols; c++) {
    const int cl = c > 0 ? c - 1 : 0, cr = c < cols - 1 ? c + 1 : c;
    n0[c] = 1.0f / sqrtf (e_r[c] + e_r[cl] + e_u[c] + e_u[cl] + FHOG_EPS);
    n1[c] = 1.0f / sqrtf (e_r[c] + e_r[cr] + e_u[c] + e_u[cr] + FHOG_EPS);
    n2[c] = 1.0f / sqrtf (e_r[c] + e_r[cl] + e_d[c] + e_d[cl] + FHOG_EPS);
    n3[c] = 1.0f / sqrtf (e_r[c] + e_r[cr] + e_d[c] + e_d[cr] + FHOG_EPS);
    t0[c] = t1[c] = t2[c] = t3[c] = 0.0f;
  }

  const size_t first = (size_t) r * cols;
  for (int b = 0; b < NSENS; b++) {
    const float *restrict h = hist + b * ncells + first;
    float *restrict o = out + b * ncells + first;
    for (int c = 0; c < cols; c++) {
      const float a0 = clip (h[c] * n0[c]), a1 = clip (h[c] * n1[c]);
      const float a2 = clip (h[c] * n2[c]), a3 = clip (h[c] * n3[c]);
      o[c] = 0.5f * (a0 + a1 + a2 + a3);
      t0[c] += a0;
      t1[c] += a1;
      t2[c] += a2;
      t3[c] += a3;
    }
  }
  for (int b = 0; b < NINSENS; b++) {
    const float *restrict h = hist + b * ncells + first;
    const float *restrict hh = hist + (b + NINSENS) * ncells + first;
    float *restrict o = out + (NSENS + b) * ncells + first;
    for (int c = 0; c < cols; c++) {
      const float v = h[c] + hh[c];
      const float a0 = clip (v * n0[c]), a1 = clip (v * n1[c]);
      const float a2 = clip (v * n2[c]), a3 = clip (v * n3[c]);
      o[c] = 0.5f * (a0 + a1 + a2 + a3);
    }
  }
  float *restrict o = out + (NSENS + NINSENS) * ncells + first;
  for (int c = 0; c < cols; c++) {
    o[c] = FHOG_TEXTURE * t0[c];
    o[ncells + c] = FHOG_TEXTURE * t1[c];
    o[2 * ncells + c] = FHOG_TEXTURE * t2[c];
    o[3 * ncells + c] = FHOG_TEXTURE * t3[c];
  }
}

/* ------------------------------------------------------------- entry */

void
mcvt_fhog (const float *image, int width, int height, int channels,
    int cell_size, float *out, void *scratch)
{
  if (width <= 0 || height <= 0 || cell_size <= 0)
    return;
  const int rows = height / cell_size;
  const int cols = width / cell_size;
  if (rows == 0 || cols == 0)
    return;
  const int ncells = rows * cols;
  const int nch = channels == 3 ? 3 : 1;
  const size_t stride = (size_t) width * (size_t) channels;

  Layout l;
  layout (width, height, cell_size, &l);
  char *base = (char *) (((uintptr_t) scratch + 63) & ~(uintptr_t) 63);
#define AT(type, field) ((type *) (void *) (base + l.field))
  float *hist = AT (float, hist);
  float *energy = AT (float, energy);
  float *norm = AT (float, norm), *tex = AT (float, tex);
  float *ring = AT (float, ring);
  float *m2 = AT (float, m2);
  int32_t *bin = AT (int32_t, bin);
  int32_t *xoff = AT (int32_t, xoff), *yoff = AT (int32_t, yoff);
  float *xw = AT (float, xw), *yw = AT (float, yw);
#undef AT

  for (int i = 0; i < ncells * NSENS; i++)
    hist[i] = 0.0f;
  axis_weights (width, cell_size, cols, 1, xoff, xw);
  axis_weights (height, cell_size, rows, cols, yoff, yw);

  /* Pixel columns and rows whose votes all fall off the grid (at the right
   * and bottom) need no gradient. */
  int x_end = width;
  while (x_end > 0 && xw[2 * x_end - 2] == 0.0f && xw[2 * x_end - 1] == 0.0f)
    x_end--;
  int y_end = height;
  while (y_end > 0 && yw[2 * y_end - 2] == 0.0f && yw[2 * y_end - 1] == 0.0f)
    y_end--;

  /* 1 + 2: gradients and bilinear votes, one pixel row at a time. A colour
   * image is split into planar channel rows first, through a ring of the
   * three rows y - 1, y, y + 1 (slot = row % 3), each row split once. */
  if (nch == 3) {
    deinterleave3 (image, width, ring, ring + width, ring + 2 * width);
    if (height > 1)
      deinterleave3 (image + stride, width, ring + 3 * width,
          ring + 4 * width, ring + 5 * width);
  }
  const int x_in = x_end < width - 1 ? x_end : width - 1;
  for (int y = 0; y < y_end; y++) {
    const int yu = y > 0 ? y - 1 : 0, yd = y < height - 1 ? y + 1 : y;
    const float *u[3], *c[3], *d[3];
    if (nch == 3) {
      float *next = ring + (size_t) (yd % 3) * 3 * width;
      if (yd > 1 && yd == y + 1)
        deinterleave3 (image + (size_t) yd * stride, width, next,
            next + width, next + 2 * width);
      for (int k = 0; k < 3; k++) {
        u[k] = ring + (size_t) ((yu % 3) * 3 + k) * width;
        c[k] = ring + (size_t) ((y % 3) * 3 + k) * width;
        d[k] = ring + (size_t) ((yd % 3) * 3 + k) * width;
      }
    } else {
      u[0] = image + (size_t) yu * stride;
      c[0] = image + (size_t) y * stride;
      d[0] = image + (size_t) yd * stride;
    }

    grad_edge (u, c, d, nch, width, 0, m2, bin);
    if (x_in > 1) {
      if (nch == 3)
        row_grad3 (u[0], u[1], u[2], c[0], c[1], c[2], d[0], d[1], d[2],
            1, x_in, m2, bin);
      else
        row_grad1 (u[0], c[0], d[0], 1, x_in, m2, bin);
    }
    if (x_end == width && width > 1)
      grad_edge (u, c, d, nch, width, width - 1, m2, bin);
    row_vote (m2, bin, ncells, xoff, xw, x_end, hist + yoff[2 * y],
        hist + yoff[2 * y + 1], yw[2 * y], yw[2 * y + 1]);
  }

  /* 3: energies of the contrast-insensitive histograms, then the features
   * one cell row at a time. */
  for (int i = 0; i < ncells; i++)
    energy[i] = 0.0f;
  for (int b = 0; b < NINSENS; b++) {
    const float *restrict h = hist + (size_t) b * ncells;
    const float *restrict hh = hist + (size_t) (b + NINSENS) * ncells;
    for (int i = 0; i < ncells; i++) {
      const float s = h[i] + hh[i];
      energy[i] += s * s;
    }
  }
  for (int r = 0; r < rows; r++)
    cell_row (hist, energy, rows, cols, r, norm, tex, out);
}
