#include "patch.h"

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
  return sizeof (Tap) * ((size_t) out_width + out_height);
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

static void
sample_packed (const McvtImage *im, const Tap *cols, const Tap *rows,
    int out_width, int out_height, float *out)
{
  int bgr = im->format == MCVT_FORMAT_BGR || im->format == MCVT_FORMAT_BGRX;
  int bpp = im->format == MCVT_FORMAT_RGB || im->format == MCVT_FORMAT_BGR ? 3 : 4;
  int ro = bgr ? 2 : 0, bo = bgr ? 0 : 2;

  for (int j = 0; j < out_height; j++) {
    const uint8_t *row0 = im->plane[0] + (size_t) rows[j].i0 * im->stride[0];
    const uint8_t *row1 = im->plane[0] + (size_t) rows[j].i1 * im->stride[0];
    float wy = rows[j].w1;
    for (int i = 0; i < out_width; i++, out += 3) {
      const uint8_t *a = row0 + cols[i].i0 * bpp, *b = row0 + cols[i].i1 * bpp;
      const uint8_t *c = row1 + cols[i].i0 * bpp, *d = row1 + cols[i].i1 * bpp;
      float wx = cols[i].w1;
      out[0] = lerp (lerp (a[ro], b[ro], wx), lerp (c[ro], d[ro], wx), wy);
      out[1] = lerp (lerp (a[1], b[1], wx), lerp (c[1], d[1], wx), wy);
      out[2] = lerp (lerp (a[bo], b[bo], wx), lerp (c[bo], d[bo], wx), wy);
    }
  }
}

/* I420 (separate U and V planes) and NV12 (one interleaved UV plane), both
 * subsampled by two each way: luma is interpolated at full resolution and
 * chroma at its own; interpolating Y, U, V and converting once equals
 * converting the corners first, the conversion being linear. */
static void
sample_yuv (const McvtImage *im, const Tap *cols, const Tap *rows,
    int out_width, int out_height, float *out)
{
  int nv12 = im->format == MCVT_FORMAT_NV12;
  int chroma_step = nv12 ? 2 : 1;
  const uint8_t *u_plane = im->plane[1];
  const uint8_t *v_plane = nv12 ? im->plane[1] + 1 : im->plane[2];
  int u_stride = im->stride[1], v_stride = nv12 ? im->stride[1] : im->stride[2];

  for (int j = 0; j < out_height; j++) {
    const uint8_t *y0 = im->plane[0] + (size_t) rows[j].i0 * im->stride[0];
    const uint8_t *y1 = im->plane[0] + (size_t) rows[j].i1 * im->stride[0];
    const uint8_t *u0 = u_plane + (size_t) (rows[j].i0 >> 1) * u_stride;
    const uint8_t *u1 = u_plane + (size_t) (rows[j].i1 >> 1) * u_stride;
    const uint8_t *v0 = v_plane + (size_t) (rows[j].i0 >> 1) * v_stride;
    const uint8_t *v1 = v_plane + (size_t) (rows[j].i1 >> 1) * v_stride;
    float wy = rows[j].w1;
    for (int i = 0; i < out_width; i++, out += 3) {
      int x0 = cols[i].i0, x1 = cols[i].i1;
      int c0 = (x0 >> 1) * chroma_step, c1 = (x1 >> 1) * chroma_step;
      float wx = cols[i].w1;
      float y = lerp (lerp (y0[x0], y0[x1], wx), lerp (y1[x0], y1[x1], wx), wy);
      float u = lerp (lerp (u0[c0], u0[c1], wx), lerp (u1[c0], u1[c1], wx), wy) - 128.f;
      float v = lerp (lerp (v0[c0], v0[c1], wx), lerp (v1[c0], v1[c1], wx), wy) - 128.f;
      yuv_to_rgb (y, u, v, out);
    }
  }
}

/* YUY2 (Y0 U Y1 V) and UYVY (U Y0 V Y1): 4:2:2 in one plane, the chroma of
 * each pair of pixels in the pair's 4 bytes. As in sample_yuv, luma is
 * interpolated at full resolution and chroma at its own, here half the
 * horizontal resolution and the full vertical one. */
static void
sample_422 (const McvtImage *im, const Tap *cols, const Tap *rows,
    int out_width, int out_height, float *out)
{
  int uyvy = im->format == MCVT_FORMAT_UYVY;
  int yo = uyvy ? 1 : 0, uo = uyvy ? 0 : 1, vo = uo + 2;  /* byte offsets in a pair */

  for (int j = 0; j < out_height; j++) {
    const uint8_t *r0 = im->plane[0] + (size_t) rows[j].i0 * im->stride[0];
    const uint8_t *r1 = im->plane[0] + (size_t) rows[j].i1 * im->stride[0];
    float wy = rows[j].w1;
    for (int i = 0; i < out_width; i++, out += 3) {
      int l0 = 2 * cols[i].i0 + yo, l1 = 2 * cols[i].i1 + yo;   /* luma bytes */
      int p0 = (cols[i].i0 >> 1) * 4, p1 = (cols[i].i1 >> 1) * 4;  /* their pairs */
      float wx = cols[i].w1;
      float y = lerp (lerp (r0[l0], r0[l1], wx), lerp (r1[l0], r1[l1], wx), wy);
      float u = lerp (lerp (r0[p0 + uo], r0[p1 + uo], wx),
          lerp (r1[p0 + uo], r1[p1 + uo], wx), wy) - 128.f;
      float v = lerp (lerp (r0[p0 + vo], r0[p1 + vo], wx),
          lerp (r1[p0 + vo], r1[p1 + vo], wx), wy) - 128.f;
      yuv_to_rgb (y, u, v, out);
    }
  }
}

/* GRAY8: luma only, every sample R = G = B = Y (what a gray pixel is in
 * full-range BT.601, zero chroma). */
static void
sample_gray8 (const McvtImage *im, const Tap *cols, const Tap *rows,
    int out_width, int out_height, float *out)
{
  for (int j = 0; j < out_height; j++) {
    const uint8_t *r0 = im->plane[0] + (size_t) rows[j].i0 * im->stride[0];
    const uint8_t *r1 = im->plane[0] + (size_t) rows[j].i1 * im->stride[0];
    float wy = rows[j].w1;
    for (int i = 0; i < out_width; i++, out += 3) {
      int x0 = cols[i].i0, x1 = cols[i].i1;
      float wx = cols[i].w1;
      out[0] = out[1] = out[2] = lerp (lerp (r0[x0], r0[x1], wx), lerp (r1[x0], r1[x1], wx), wy);
    }
  }
}

void
mcvt_sample_patch (const McvtImage *image, double cx, double cy,
    double src_width, double src_height, int out_width, int out_height,
    float *out, void *scratch)
{
  Tap *cols = scratch;
  Tap *rows = cols + out_width;

  axis_taps (cols, out_width, cx, src_width, image->width);
  axis_taps (rows, out_height, cy, src_height, image->height);
  switch (image->format) {
    case MCVT_FORMAT_I420:
    case MCVT_FORMAT_NV12:
      sample_yuv (image, cols, rows, out_width, out_height, out);
      break;
    case MCVT_FORMAT_YUY2:
    case MCVT_FORMAT_UYVY:
      sample_422 (image, cols, rows, out_width, out_height, out);
      break;
    case MCVT_FORMAT_GRAY8:
      sample_gray8 (image, cols, rows, out_width, out_height, out);
      break;
    case MCVT_FORMAT_RGB:
    case MCVT_FORMAT_BGR:
    case MCVT_FORMAT_RGBX:
    case MCVT_FORMAT_BGRX:
      sample_packed (image, cols, rows, out_width, out_height, out);
      break;
  }
}
