/* fHOG cell features after Felzenszwalb, Girshick, McAllester and Ramanan,
 * "Object Detection with Discriminatively Trained Part Based Models",
 * PAMI 2010, sections 6.1-6.3, with the 31-dimensional analytic projection.
 *
 * One pass over the pixel rows, then one over the cells:
 *   1. per pixel: centred-difference gradient (coordinates clamped at the
 *      border; for colour, the channel of largest magnitude), its magnitude
 *      and its contrast-sensitive orientation bin, the nearest of 18 centres
 *      at k * 20 degrees (found by comparisons, no atan2);
 *   2. the magnitude is voted bilinearly into the 4 nearest cell centres,
 *      which sit at (c + 0.5) * cell_size; votes off the grid are dropped;
 *   3. per cell: the gradient energy of its contrast-insensitive histogram;
 *      per 2x2 block of cells, 1 / sqrt (block energy + eps) (neighbours off
 *      the grid clamp to the border cell); per cell, the four blocks that
 *      contain it normalise the 18 + 9 + 4 truncated, projected features.
 *
 * Everything lives in the caller's scratch:
 *   - the histograms, one plane per sensitive bin, each padded by one cell on
 *     every side so that votes off the grid land in the padding with no test
 *     (a pixel's four cells are then o, o + 1, o + pw, o + pw + 1);
 *   - the cell energies, padded likewise, the padding holding copies of the
 *     border cells (the clamping), and the block normalisers;
 *   - per-row buffers, and the bilinear offsets and weights of every pixel
 *     column and row, computed once per call (no per-pixel division).
 * The per-row loops are branch-free and contiguous so that compilers
 * vectorise them. */
#include "fhog.h"

#include <math.h>
#include <stdint.h>

#define NSENS MCVT_FHOG_SENSITIVE_BINS
#define NINSENS MCVT_FHOG_INSENSITIVE_BINS

/* Added to the block energy before the inverse square root: keeps a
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

/* Byte offsets of the scratch blocks; each starts on a 64-byte boundary. */
typedef struct {
  size_t hist;   /* NSENS planes of (rows + 2) x (cols + 2) */
  size_t energy; /* (rows + 2) x (cols + 2) */
  size_t norm;   /* (rows + 1) x (cols + 1) block normalisers */
  size_t tex;    /* 4 x cols texture sums of a cell row */
  size_t ring;   /* 3 pixel rows x 3 planar channels x width */
  size_t m2;     /* width: squared gradient magnitudes of a row */
  size_t bin;    /* width: bins of a row */
  size_t xoff;   /* width: padded column of the left cell */
  size_t xw;     /* 2 x width: weights of the left and right cells */
  size_t yoff;   /* height: padded row of the upper cell, times (cols + 2) */
  size_t yw;     /* 2 x height: weights of the upper and lower cells */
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
  size_t padded = (rows + 2) * (cols + 2);

#define BLOCK(field, bytes) l->field = at; at = align_up (at + (bytes))
  BLOCK (hist, NSENS * padded * sizeof (float));
  BLOCK (energy, padded * sizeof (float));
  BLOCK (norm, (rows + 1) * (cols + 1) * sizeof (float));
  BLOCK (tex, 4 * cols * sizeof (float));
  BLOCK (ring, 9 * w * sizeof (float));
  BLOCK (m2, w * sizeof (float));
  BLOCK (bin, w * sizeof (int32_t));
  BLOCK (xoff, w * sizeof (int32_t));
  BLOCK (xw, 2 * w * sizeof (float));
  BLOCK (yoff, h * sizeof (int32_t));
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

/* Bilinear vote along one axis of @n pixels into @ncells cells of
 * @cell_size: pixel i, centred at i + 0.5, lies between the centres
 * (c + 0.5) * cell_size of cells c0 and c0 + 1 (c0 >= -1). Stores the padded
 * index c0 + 1 of the first cell times @stride and the two weights; returns
 * the number of leading pixels that have a cell on the grid (the pixels
 * after them, whose cells are both off the grid, are skipped). */
static int
axis_weights (int n, int cell_size, int ncells, int32_t stride,
    int32_t *off, float *wt)
{
  /* In cell units the pixel sits at u = (2 i + 1 - cell_size) / (2 cell_size)
   * past the centre of cell 0: c0 = floor (u) in integers, f = u - c0. */
  const int den = 2 * cell_size;
  const float inv = 1.0f / (float) den;
  int end = n;
  for (int i = 0; i < n; i++) {
    const int num = 2 * i + 1 - cell_size;
    const int c0 = num >= 0 ? num / den : -((-num + den - 1) / den);
    const float f = (float) (num - c0 * den) * inv;
    if (c0 >= ncells && end == n)
      end = i;
    off[i] = (c0 + 1) * stride;
    wt[2 * i] = 1.0f - f;
    wt[2 * i + 1] = f;
  }
  return end;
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
static inline int32_t
bin_of (float gx, float gy)
{
  const float ax = fabsf (gx), ay = fabsf (gy);
  int32_t b = (COS10 * ay > SIN10 * ax) + (COS30 * ay > SIN30 * ax)
      + (COS50 * ay > SIN50 * ax) + (COS70 * ay > SIN70 * ax);
  if (gx < 0.0f)
    b = NINSENS - b;
  if (gy < 0.0f)
    b = NSENS - b;
  if (b >= NSENS)
    b -= NSENS;
  return b;
}

/* Squared gradient magnitude and bin of pixels [@x0, @x1) of a 1-channel
 * row; @up, @row, @down are the rows y - 1, y, y + 1 (already clamped), and
 * 0 < x0, x1 < width (the caller does the two end pixels). */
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

/* The same for 3 planar channel rows: at each pixel the gradient of the
 * channel of largest squared magnitude (the first one on ties). */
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

/* Pixel @x of a row of @width with clamped horizontal neighbours (for the
 * two end pixels): @nch planar channel rows in u[], c[], d[]. */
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

/* Bilinear votes of the magnitudes (square roots of @m2) of one pixel row:
 * @h points at the upper-left cell of the row's cell pair in plane 0,
 * planes are @plane apart and padded rows @pw apart; @wy0, @wy1 are the
 * weights of the upper and lower cell rows. */
static void
row_vote (const float *restrict m2, const int32_t *restrict bin,
    const int32_t *restrict xoff, const float *restrict xw, int width,
    float *restrict h, int32_t plane, int32_t pw, float wy0, float wy1)
{
  for (int x = 0; x < width; x++) {
    float *p = h + xoff[x] + bin[x] * plane;
    const float m = sqrtf (m2[x]);
    const float v0 = m * xw[2 * x], v1 = m * xw[2 * x + 1];
    p[0] += wy0 * v0;
    p[1] += wy0 * v1;
    p[pw] += wy1 * v0;
    p[pw + 1] += wy1 * v1;
  }
}

/* -------------------------------------------------------------- cells */

static inline float
clip (float v)
{
  return v < FHOG_TRUNC ? v : FHOG_TRUNC;
}

/* Features of cell row @r: @h0 is the row's first cell in histogram plane 0
 * (planes @plane apart), @na and @nb the block normalisers above and below
 * it (the cell at column c lies in blocks c and c + 1 of both), @tex 4 x
 * @cols temporaries, @out the row's first cell in output channel 0 (channels
 * @ncells apart). */
static void
cell_row (const float *restrict h0, size_t plane, const float *restrict na,
    const float *restrict nb, int cols, float *restrict tex,
    float *restrict out, size_t ncells)
{
  float *restrict t0 = tex, *restrict t1 = tex + cols;
  float *restrict t2 = tex + 2 * cols, *restrict t3 = tex + 3 * cols;

  for (int c = 0; c < cols; c++)
    t0[c] = t1[c] = t2[c] = t3[c] = 0.0f;
  for (int b = 0; b < NSENS; b++) {
    const float *restrict h = h0 + b * plane;
    float *restrict o = out + b * ncells;
    for (int c = 0; c < cols; c++) {
      const float a0 = clip (h[c] * na[c]), a1 = clip (h[c] * na[c + 1]);
      const float a2 = clip (h[c] * nb[c]), a3 = clip (h[c] * nb[c + 1]);
      o[c] = 0.5f * (a0 + a1 + a2 + a3);
      t0[c] += a0;
      t1[c] += a1;
      t2[c] += a2;
      t3[c] += a3;
    }
  }
  for (int b = 0; b < NINSENS; b++) {
    const float *restrict h = h0 + b * plane;
    const float *restrict hh = h0 + (b + NINSENS) * plane;
    float *restrict o = out + (NSENS + b) * ncells;
    for (int c = 0; c < cols; c++) {
      const float v = h[c] + hh[c];
      const float a0 = clip (v * na[c]), a1 = clip (v * na[c + 1]);
      const float a2 = clip (v * nb[c]), a3 = clip (v * nb[c + 1]);
      o[c] = 0.5f * (a0 + a1 + a2 + a3);
    }
  }
  float *restrict o = out + (NSENS + NINSENS) * ncells;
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
  if (width <= 0 || height <= 0 || cell_size <= 0
      || (channels != 1 && channels != 3))
    return;
  const int rows = height / cell_size;
  const int cols = width / cell_size;
  if (rows == 0 || cols == 0)
    return;
  const int nch = channels;
  const size_t stride = (size_t) width * (size_t) channels;
  const int pw = cols + 2;                       /* padded row */
  const int plane = (rows + 2) * pw;             /* padded plane */
  const size_t ncells = (size_t) rows * (size_t) cols;

  Layout l;
  layout (width, height, cell_size, &l);
  char *base = (char *) (((uintptr_t) scratch + 63) & ~(uintptr_t) 63);
#define AT(type, field) ((type *) (void *) (base + l.field))
  float *hist = AT (float, hist);
  float *energy = AT (float, energy);
  float *norm = AT (float, norm);
  float *tex = AT (float, tex);
  float *ring = AT (float, ring);
  float *m2 = AT (float, m2);
  int32_t *bin = AT (int32_t, bin);
  int32_t *xoff = AT (int32_t, xoff), *yoff = AT (int32_t, yoff);
  float *xw = AT (float, xw), *yw = AT (float, yw);
#undef AT

  for (int i = 0; i < NSENS * plane; i++)
    hist[i] = 0.0f;
  const int x_end = axis_weights (width, cell_size, cols, 1, xoff, xw);
  const int y_end = axis_weights (height, cell_size, rows, pw, yoff, yw);

  /* 1 + 2: gradients and bilinear votes, one pixel row at a time. A colour
   * image is first split into planar channel rows, through a ring holding
   * the rows y - 1, y, y + 1 (slot = row % 3), each row split once. */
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
      if (yd > 1 && yd == y + 1) {
        float *next = ring + (size_t) (yd % 3) * 3 * width;
        deinterleave3 (image + (size_t) yd * stride, width, next,
            next + width, next + 2 * width);
      }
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
    row_vote (m2, bin, xoff, xw, x_end, hist + yoff[y], plane, pw,
        yw[2 * y], yw[2 * y + 1]);
  }

  /* 3a: cell energies (over the padded planes: the padding is overwritten
   * next), then the padding made a copy of the border cells. */
  for (int i = 0; i < plane; i++)
    energy[i] = 0.0f;
  for (int b = 0; b < NINSENS; b++) {
    const float *restrict h = hist + (size_t) b * plane;
    const float *restrict hh = hist + (size_t) (b + NINSENS) * plane;
    for (int i = 0; i < plane; i++) {
      const float s = h[i] + hh[i];
      energy[i] += s * s;
    }
  }
  for (int r = 1; r <= rows; r++) {
    energy[r * pw] = energy[r * pw + 1];
    energy[r * pw + cols + 1] = energy[r * pw + cols];
  }
  for (int i = 0; i < pw; i++) {
    energy[i] = energy[pw + i];
    energy[(rows + 1) * pw + i] = energy[rows * pw + i];
  }

  /* 3b: block normalisers; block (i, j) covers padded cells (i..i+1,
   * j..j+1), i.e. grid cells (i-1..i, j-1..j). */
  for (int i = 0; i <= rows; i++) {
    const float *e0 = energy + (size_t) i * pw, *e1 = e0 + pw;
    float *n = norm + (size_t) i * (cols + 1);
    for (int j = 0; j <= cols; j++)
      n[j] = 1.0f / sqrtf (e0[j] + e0[j + 1] + e1[j] + e1[j + 1] + FHOG_EPS);
  }

  /* 3c: features, one cell row at a time. */
  for (int r = 0; r < rows; r++)
    cell_row (hist + (size_t) (r + 1) * pw + 1, (size_t) plane,
        norm + (size_t) r * (cols + 1), norm + (size_t) (r + 1) * (cols + 1),
        cols, tex, out + (size_t) r * cols, ncells);
}
