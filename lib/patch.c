#include "patch.h"

#include "vec4.h"

#include <math.h>
#include <stdint.h>

/* Bilinear interpolation along one axis: the two source indices and the
 * weight of the second. */
typedef struct {
  int i0, i1;
  float w1;
} Tap;

size_t
mcvt_sample_patch_scratch_size (int out_width, int out_height)
{
  /* the taps, then the row buffers: at most an output row's 3 channels
   * and two cached source rows of 3 channels (I420: 3 caches of 2 rows
   * of one channel) */
  size_t floats = 9 * (size_t) out_width + 2;   /* + 1 a slot: packed_row_x's last store */
  return sizeof (Tap) * ((size_t) out_width + out_height) + sizeof (float) * floats;
}

static int
clamp_int (int v, int lo, int hi)
{
  return v < lo ? lo : (v > hi ? hi : v);
}

/* The taps of @n output samples spread over @src_extent source pixels around
 * @centre, on an axis of @size source pixels. */
static void
axis_taps (Tap *taps, int n, double centre, double src_extent, int size)
{
  double step = src_extent / n;
  double start = centre - src_extent / 2.0;

  for (int i = 0; i < n; i++) {
    /* The output pixel's centre; -0.5 turns a continuous coordinate into a
     * pixel-centre index. */
    double pos = start + step * (i + 0.5) - 0.5;
    /* Beyond the frame both taps are its edge pixel whatever the weight:
     * clamped there first, so that a far-off centre (1e111 in the fuzzer)
     * never reaches the int conversion, which it would overflow. */
    pos = fmin (fmax (pos, -1.0), (double) size);
    double f = floor (pos);
    taps[i].i0 = clamp_int ((int) f, 0, size - 1);
    taps[i].i1 = clamp_int ((int) f + 1, 0, size - 1);
    taps[i].w1 = (float) (pos - f);
  }
}

static float
clamp_255 (float v)
{
  return v < 0.f ? 0.f : (v > 255.f ? 255.f : v);
}

static float
lerp (float a, float b, float w)
{
  return a + (b - a) * w;
}

/* Full-range BT.601 (JPEG's YCbCr), @u and @v centred on 0, into out[0..2]. */
static void
yuv_to_rgb (float y, float u, float v, float *out)
{
  out[0] = clamp_255 (y + 1.402f * v);
  out[1] = clamp_255 (y - 0.344136f * u - 0.714136f * v);
  out[2] = clamp_255 (y + 1.772f * u);
}

/* What a row along x is read from: the frame's plane and the layout of a
 * pixel in it, for one of the fill functions below. */
typedef struct {
  const uint8_t *plane;
  int stride;
  const Tap *cols;
  int out_width;
  int bpp, ro, bo;       /* packed RGB: bytes a pixel, red's and blue's offset */
  int half, step;        /* a plane: columns halved (chroma), bytes a sample */
  int yo, uo, vo;        /* 4:2:2: Y's, U's and V's byte offsets in a pair */
} RowSource;

/* Fills @h with source row @y of @src interpolated along x. */
typedef void (*RowFill) (const RowSource *src, int y, float *restrict h);

/* The two source rows an output row needs, interpolated along x, from a
 * cache of two: consecutive output rows share source rows (always when a
 * patch is enlarged, often when it is shrunk by less than two).
 * Interpolating along x first and then along y is the order the bilinear
 * formula has, so the samples are those of the direct formula bit for bit;
 * only the x pass repeats less and the y pass runs over contiguous floats,
 * which compilers vectorise. */
typedef struct {
  int key[2];      /* the source row each slot holds, -1: none */
  float *slot[2];
  RowFill fill;
  RowSource src;
} RowCache;

static void
row_cache_init (RowCache *c, float *buffer, size_t slot_floats, RowFill fill,
    const RowSource *src)
{
  c->key[0] = c->key[1] = -1;
  c->slot[0] = buffer;
  c->slot[1] = buffer + slot_floats;
  c->fill = fill;
  c->src = *src;
}

/* h[k] = source row key[k] along x, for k = 0, 1. */
static void
row_cache_pair (RowCache *c, const int key[2], const float *h[2])
{
  for (int k = 0; k < 2; k++) {
    int s = c->key[0] == key[k] ? 0 : (c->key[1] == key[k] ? 1 : -1);
    if (s < 0) {
      /* not the slot of the other row this output row needs */
      s = c->key[0] == key[1 - k] ? 1 : 0;
      c->key[s] = key[k];
      c->fill (&c->src, key[k], c->slot[s]);
    }
    h[k] = c->slot[s];
  }
}

/* out[i] = lerp (top[i], bottom[i], @w) for @n floats, minus @offset. */
static void
lerp_rows (const float *restrict top, const float *restrict bottom, float w,
    float offset, size_t n, float *restrict out)
{
  for (size_t i = 0; i < n; i++)
    out[i] = lerp (top[i], bottom[i], w) - offset;
}

/* Output row @row (its source rows and weight along y) from the cache: @n
 * floats, minus @offset. */
static void
row_cache_sample (RowCache *c, const Tap *row, float offset, size_t n, float *out)
{
  const float *h[2];

  row_cache_pair (c, (int[2]) { row->i0, row->i1 }, h);
  lerp_rows (h[0], h[1], row->w1, offset, n, out);
}

/* Y, U, V rows (U and V centred on 0) into interleaved RGB, converted in
 * place (the rows become R, G, B: whole rows, so that the conversion is
 * vectorised) and then interleaved. */
static void
yuv_rows_to_rgb (float *restrict y, float *restrict u, float *restrict v,
    int n, float *restrict out)
{
  for (int i = 0; i < n; i++) {
    float rgb[3];
    yuv_to_rgb (y[i], u[i], v[i], rgb);
    y[i] = rgb[0];
    u[i] = rgb[1];
    v[i] = rgb[2];
  }
  for (int i = 0; i < n; i++, out += 3) {
    out[0] = y[i];
    out[1] = u[i];
    out[2] = v[i];
  }
}

/* Pixel @p's red, green and blue (red at byte @ro, green at 1, blue at
 * @bo), and a fourth lane of 0. Three bytes are read, not four: the last
 * pixel of an RGB frame ends its buffer. */
static inline V4
pixel_rgb (const uint8_t *p, int ro, int bo)
{
  V4i v = { p[ro], p[1], p[bo], 0 };
  return __builtin_convertvector (v, V4);
}

/* A packed row: R, G, B per output column, the three channels in one
 * vector (the same operations as three scalar lerps, lane by lane); @h
 * has room for one float more than the row's, the last store's fourth
 * lane. @ro and @bo are constants at each call, so that the byte order
 * folds into the loads. */
static inline void
packed_row_lanes (const RowSource *src, int y, float *restrict h, int ro, int bo)
{
  const uint8_t *row = src->plane + (size_t) y * src->stride;
  const Tap *cols = src->cols;
  int bpp = src->bpp;
  for (int i = 0; i < src->out_width; i++, h += 3) {
    V4 a = pixel_rgb (row + cols[i].i0 * bpp, ro, bo);
    V4 b = pixel_rgb (row + cols[i].i1 * bpp, ro, bo);
    v4_store (h, a + (b - a) * v4_splat (cols[i].w1));
  }
}

static void
packed_row_x (const RowSource *src, int y, float *restrict h)
{
  if (src->ro == 0)
    packed_row_lanes (src, y, h, 0, 2);
  else
    packed_row_lanes (src, y, h, 2, 0);
}

/* A row of one plane, at the columns (luma) or at half of them (chroma). */
static void
plane_row_x (const RowSource *src, int y, float *restrict h)
{
  const uint8_t *row = src->plane + (size_t) y * src->stride;
  for (int i = 0; i < src->out_width; i++) {
    int x0 = (src->cols[i].i0 >> src->half) * src->step;
    int x1 = (src->cols[i].i1 >> src->half) * src->step;
    h[i] = lerp (row[x0], row[x1], src->cols[i].w1);
  }
}

/* A 4:2:2 row: all its Y, then U, then V. */
static void
row_422_x (const RowSource *src, int y, float *restrict h)
{
  const uint8_t *row = src->plane + (size_t) y * src->stride;
  int w = src->out_width;
  for (int i = 0; i < w; i++) {
    int i0 = src->cols[i].i0, i1 = src->cols[i].i1;
    int l0 = 2 * i0 + src->yo, l1 = 2 * i1 + src->yo;   /* luma bytes */
    int p0 = (i0 >> 1) * 4, p1 = (i1 >> 1) * 4;          /* their pairs */
    float wx = src->cols[i].w1;
    h[i] = lerp (row[l0], row[l1], wx);
    h[w + i] = lerp (row[p0 + src->uo], row[p1 + src->uo], wx);
    h[2 * w + i] = lerp (row[p0 + src->vo], row[p1 + src->vo], wx);
  }
}

static void
sample_packed (const McvtImage *im, const Tap *cols, const Tap *rows,
    int out_width, int out_height, float *out, float *buffer)
{
  int bgr = im->format == MCVT_FORMAT_BGR || im->format == MCVT_FORMAT_BGRX;
  RowSource src = { .plane = im->plane[0], .stride = im->stride[0],
    .cols = cols, .out_width = out_width,
    .bpp = im->format == MCVT_FORMAT_RGB || im->format == MCVT_FORMAT_BGR ? 3 : 4,
    .ro = bgr ? 2 : 0, .bo = bgr ? 0 : 2 };
  size_t n = 3 * (size_t) out_width;
  RowCache cache;

  row_cache_init (&cache, buffer, n + 1, packed_row_x, &src);
  for (int j = 0; j < out_height; j++, out += n)
    row_cache_sample (&cache, &rows[j], 0.f, n, out);
}

/* I420 (separate U and V planes) and NV12 (one interleaved UV plane), both
 * subsampled by two each way: luma is interpolated at full resolution and
 * chroma at its own; interpolating Y, U, V and converting once equals
 * converting the corners first, the conversion being linear. */
static void
sample_yuv (const McvtImage *im, const Tap *cols, const Tap *rows,
    int out_width, int out_height, float *out, float *buffer)
{
  int nv12 = im->format == MCVT_FORMAT_NV12;
  RowSource y_src = { .plane = im->plane[0], .stride = im->stride[0],
    .cols = cols, .out_width = out_width, .half = 0, .step = 1 };
  RowSource u_src = y_src, v_src = y_src;
  size_t w = (size_t) out_width;
  float *y = buffer, *u = y + w, *v = u + w;   /* one output row's Y, U, V */
  RowCache caches[3];

  u_src.plane = im->plane[1];
  u_src.stride = im->stride[1];
  u_src.half = 1;
  u_src.step = nv12 ? 2 : 1;
  v_src = u_src;
  if (nv12)
    v_src.plane = im->plane[1] + 1;
  else {
    v_src.plane = im->plane[2];
    v_src.stride = im->stride[2];
  }
  row_cache_init (&caches[0], v + w, w, plane_row_x, &y_src);
  row_cache_init (&caches[1], v + 3 * w, w, plane_row_x, &u_src);
  row_cache_init (&caches[2], v + 5 * w, w, plane_row_x, &v_src);
  for (int j = 0; j < out_height; j++, out += 3 * w) {
    Tap chroma = { rows[j].i0 >> 1, rows[j].i1 >> 1, rows[j].w1 };
    row_cache_sample (&caches[0], &rows[j], 0.f, w, y);
    row_cache_sample (&caches[1], &chroma, 128.f, w, u);
    row_cache_sample (&caches[2], &chroma, 128.f, w, v);
    yuv_rows_to_rgb (y, u, v, out_width, out);
  }
}

/* YUY2 (Y0 U Y1 V) and UYVY (U Y0 V Y1): 4:2:2 in one plane, the chroma of
 * each pair of pixels in the pair's 4 bytes. As in sample_yuv, luma is
 * interpolated at full resolution and chroma at its own, here half the
 * horizontal resolution and the full vertical one. */
static void
sample_422 (const McvtImage *im, const Tap *cols, const Tap *rows,
    int out_width, int out_height, float *out, float *buffer)
{
  int uyvy = im->format == MCVT_FORMAT_UYVY;
  RowSource src = { .plane = im->plane[0], .stride = im->stride[0],
    .cols = cols, .out_width = out_width,
    .yo = uyvy ? 1 : 0, .uo = uyvy ? 0 : 1, .vo = uyvy ? 2 : 3 };
  size_t w = (size_t) out_width;
  float *yuv = buffer;   /* one output row's Y, U, V */
  RowCache cache;

  row_cache_init (&cache, yuv + 3 * w, 3 * w, row_422_x, &src);
  for (int j = 0; j < out_height; j++, out += 3 * w) {
    const float *h[2];
    row_cache_pair (&cache, (int[2]) { rows[j].i0, rows[j].i1 }, h);
    lerp_rows (h[0], h[1], rows[j].w1, 0.f, w, yuv);
    lerp_rows (h[0] + w, h[1] + w, rows[j].w1, 128.f, 2 * w, yuv + w);
    yuv_rows_to_rgb (yuv, yuv + w, yuv + 2 * w, out_width, out);
  }
}

/* GRAY8: luma only, every sample R = G = B = Y (what a gray pixel is in
 * full-range BT.601, zero chroma). */
static void
sample_gray8 (const McvtImage *im, const Tap *cols, const Tap *rows,
    int out_width, int out_height, float *out, float *buffer)
{
  RowSource src = { .plane = im->plane[0], .stride = im->stride[0],
    .cols = cols, .out_width = out_width, .half = 0, .step = 1 };
  size_t w = (size_t) out_width;
  float *y = buffer;
  RowCache cache;

  row_cache_init (&cache, y + w, w, plane_row_x, &src);
  for (int j = 0; j < out_height; j++) {
    row_cache_sample (&cache, &rows[j], 0.f, w, y);
    for (size_t i = 0; i < w; i++, out += 3)
      out[0] = out[1] = out[2] = y[i];
  }
}

void
mcvt_sample_patch (const McvtImage *image, double cx, double cy,
    double src_width, double src_height, int out_width, int out_height,
    float *out, void *scratch)
{
  Tap *cols = scratch;
  Tap *rows = cols + out_width;
  float *buffer = (float *) (rows + out_height);

  axis_taps (cols, out_width, cx, src_width, image->width);
  axis_taps (rows, out_height, cy, src_height, image->height);
  switch (image->format) {
    case MCVT_FORMAT_I420:
    case MCVT_FORMAT_NV12:
      sample_yuv (image, cols, rows, out_width, out_height, out, buffer);
      break;
    case MCVT_FORMAT_YUY2:
    case MCVT_FORMAT_UYVY:
      sample_422 (image, cols, rows, out_width, out_height, out, buffer);
      break;
    case MCVT_FORMAT_GRAY8:
      sample_gray8 (image, cols, rows, out_width, out_height, out, buffer);
      break;
    case MCVT_FORMAT_RGB:
    case MCVT_FORMAT_BGR:
    case MCVT_FORMAT_RGBX:
    case MCVT_FORMAT_BGRX:
      sample_packed (image, cols, rows, out_width, out_height, out, buffer);
      break;
  }
}
