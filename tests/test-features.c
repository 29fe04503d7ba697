/* The gray and Colour-Names cues and the patch sampler, on inputs whose
 * answer is known by hand. */
#define _POSIX_C_SOURCE 200809L  /* mkstemp */
#include "colornames.h"
#include "gray.h"
#include "mcvt.h"
#include "patch.h"
#include "test-common.h"
#include "test-image-io.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void
fill_rgb (float *rgb, int n, float r, float g, float b)
{
  for (int i = 0; i < n; i++) {
    rgb[3 * i] = r;
    rgb[3 * i + 1] = g;
    rgb[3 * i + 2] = b;
  }
}

static void
test_gray_uniform_and_step (void)
{
  float rgb[16 * 8 * 3], cells[4 * 2];

  /* White is +0.5, black -0.5, and pure red 0.299 - 0.5. */
  fill_rgb (rgb, 16 * 8, 255, 255, 255);
  mcvt_gray_cells (rgb, 16, 8, 4, cells);
  for (int i = 0; i < 8; i++)
    CHECK_NEAR (cells[i], 0.5, 1e-6);
  fill_rgb (rgb, 16 * 8, 255, 0, 0);
  mcvt_gray_cells (rgb, 16, 8, 4, cells);
  CHECK_NEAR (cells[5], 0.299 - 0.5, 1e-6);

  /* A vertical step at x = 6 (inside the second cell column): that cell
   * averages two black and two white columns. */
  for (int y = 0; y < 8; y++)
    for (int x = 0; x < 16; x++) {
      float v = x < 6 ? 0.f : 255.f;
      float *p = rgb + 3 * (y * 16 + x);
      p[0] = p[1] = p[2] = v;
    }
  mcvt_gray_cells (rgb, 16, 8, 4, cells);
  CHECK_NEAR (cells[0], -0.5, 1e-6);
  CHECK_NEAR (cells[1], 0.0, 1e-6);
  CHECK_NEAR (cells[2], 0.5, 1e-6);
  CHECK_NEAR (cells[4 + 1], 0.0, 1e-6);
}

static void
test_colornames_pure_colours (const McvtColorNames *cn)
{
  /* A pure colour maps every cell to the table row of that colour. */
  const float colours[][3] = { { 255, 0, 0 }, { 0, 255, 0 }, { 0, 0, 255 },
    { 255, 255, 0 }, { 0, 0, 0 }, { 128, 64, 200 } };
  float rgb[8 * 8 * 3], cells[MCVT_CN_CHANNELS * 4];

  for (size_t k = 0; k < sizeof colours / sizeof colours[0]; k++) {
    const float *c = colours[k];
    int index = ((int) c[0] >> 3) + 32 * ((int) c[1] >> 3) + 1024 * ((int) c[2] >> 3);
    fill_rgb (rgb, 64, c[0], c[1], c[2]);
    mcvt_cn_cells (cn, rgb, 8, 8, 4, cells);
    for (int ch = 0; ch < MCVT_CN_CHANNELS; ch++)
      for (int cell = 0; cell < 4; cell++)
        CHECK_NEAR (cells[ch * 4 + cell], cn->table[index][ch], 1e-6);
  }
  /* Red and blue are different colour names. */
  CHECK (memcmp (cn->table[31], cn->table[31 * 1024], sizeof cn->table[0]) != 0);
}

static void
test_colornames_errors (void)
{
  McvtError error = { 0 };
  const char *missing = "/nonexistent/w2crs.f32";
  char truncated[] = "/tmp/mcvt-test-cn-XXXXXX";
  int fd;

  CHECK (mcvt_colornames_load (missing, &error) == NULL);
  CHECK (error.code == MCVT_ERROR_IO);
  CHECK (strstr (error.message, missing) != NULL);

  /* An empty path (a property set to ""): said to be empty. */
  CHECK (mcvt_colornames_load ("", &error) == NULL);
  CHECK (error.code == MCVT_ERROR_INVALID_ARGUMENT);
  CHECK (strstr (error.message, "path is empty") != NULL);

  fd = mkstemp (truncated);
  CHECK (fd >= 0);
  CHECK (write (fd, "0123456789", 10) == 10);
  close (fd);
  CHECK (mcvt_colornames_load (truncated, &error) == NULL);
  CHECK (error.code == MCVT_ERROR_BAD_FILE);
  CHECK (strstr (error.message, truncated) != NULL);
  unlink (truncated);

  /* A folder given as the table: a read error naming it, not a size. */
  char folder[] = "/tmp/mcvt-test-cn-dir-XXXXXX";
  CHECK (mkdtemp (folder) != NULL);
  CHECK (mcvt_colornames_load (folder, &error) == NULL);
  CHECK (error.code == MCVT_ERROR_IO);
  CHECK (strstr (error.message, folder) != NULL && strstr (error.message, "cannot read") != NULL);
  rmdir (folder);
}

/* A 32 x 16 test frame whose colour varies along x and y. */
static void
make_frame (uint8_t *rgb, int w, int h)
{
  for (int y = 0; y < h; y++)
    for (int x = 0; x < w; x++) {
      uint8_t *p = rgb + 3 * (y * w + x);
      p[0] = (uint8_t) (x * 8);
      p[1] = (uint8_t) (y * 16);
      p[2] = (uint8_t) (255 - x * 4);
    }
}

static void
test_patch_formats (void)
{
  enum { W = 32, H = 16 };
  uint8_t rgb[W * H * 3], bgr[W * H * 3], rgbx[W * H * 4], bgrx[W * H * 4];
  uint8_t i420[W * H * 3 / 2], nv12[W * H * 3 / 2];
  float ref[8 * 8 * 3], out[8 * 8 * 3];
  McvtImage im;
  char scratch[4096];

  make_frame (rgb, W, H);
  for (int i = 0; i < W * H; i++) {
    const uint8_t *p = rgb + 3 * i;
    bgr[3 * i] = p[2], bgr[3 * i + 1] = p[1], bgr[3 * i + 2] = p[0];
    rgbx[4 * i] = p[0], rgbx[4 * i + 1] = p[1], rgbx[4 * i + 2] = p[2], rgbx[4 * i + 3] = 77;
    bgrx[4 * i] = p[2], bgrx[4 * i + 1] = p[1], bgrx[4 * i + 2] = p[0], bgrx[4 * i + 3] = 77;
  }

  /* Identity sampling: an 8x8 patch over pixels 4..11 x 4..11 reads them back. */
  mcvt_image_init_packed (&im, MCVT_FORMAT_RGB, W, H, rgb, W * 3);
  mcvt_sample_patch (&im, 8.0, 8.0, 8.0, 8.0, 8, 8, ref, scratch);
  CHECK_NEAR (ref[0], rgb[3 * (4 * W + 4)], 1e-4);
  CHECK_NEAR (ref[(7 * 8 + 7) * 3 + 2], rgb[3 * (11 * W + 11) + 2], 1e-4);

  /* Every packed layout gives the same RGB patch, here at a fractional
   * position and a scale so that interpolation and clamping are in play. */
  const struct { McvtFormat format; const uint8_t *data; int stride; } packed[] = {
    { MCVT_FORMAT_BGR, bgr, W * 3 }, { MCVT_FORMAT_RGBX, rgbx, W * 4 },
    { MCVT_FORMAT_BGRX, bgrx, W * 4 } };
  mcvt_sample_patch (&im, 3.3, 2.7, 13.0, 9.0, 8, 8, ref, scratch);
  for (int k = 0; k < 3; k++) {
    mcvt_image_init_packed (&im, packed[k].format, W, H, packed[k].data, packed[k].stride);
    mcvt_sample_patch (&im, 3.3, 2.7, 13.0, 9.0, 8, 8, out, scratch);
    CHECK (memcmp (ref, out, sizeof ref) == 0);
  }

  /* YUV: a frame of one colour converts to that colour (within rounding). */
  memset (i420, 0, sizeof i420);
  for (int i = 0; i < W * H; i++)
    i420[i] = 120;                                            /* Y */
  memset (i420 + W * H, 90, W * H / 4);                       /* U */
  memset (i420 + W * H * 5 / 4, 200, W * H / 4);              /* V */
  for (int i = 0; i < W * H; i++)
    nv12[i] = 120;
  for (int i = 0; i < W * H / 4; i++)
    nv12[W * H + 2 * i] = 90, nv12[W * H + 2 * i + 1] = 200;
  float r = 120 + 1.402f * 72, g = 120 - 0.344136f * -38 - 0.714136f * 72, b = 120 + 1.772f * -38;
  const struct { McvtFormat format; const uint8_t *data; } yuv[] = {
    { MCVT_FORMAT_I420, i420 }, { MCVT_FORMAT_NV12, nv12 } };
  for (int k = 0; k < 2; k++) {
    CHECK (mcvt_image_init_planar (&im, yuv[k].format, W, H, yuv[k].data) == MCVT_OK);
    mcvt_sample_patch (&im, 16.0, 8.0, 20.0, 10.0, 8, 8, out, scratch);
    CHECK_NEAR (out[0], r > 255 ? 255 : r, 1e-3);
    CHECK_NEAR (out[1], g, 1e-3);
    CHECK_NEAR (out[2], b, 1e-3);
  }
  CHECK (mcvt_image_init_planar (&im, MCVT_FORMAT_I420, 31, 16, i420) == MCVT_ERROR_INVALID_ARGUMENT);
  CHECK (mcvt_image_init_packed (&im, MCVT_FORMAT_NV12, W, H, nv12, W) == MCVT_ERROR_UNSUPPORTED_FORMAT);
}

/* The camera formats (YUY2, UYVY, GRAY8) laid over the very bytes of an
 * I420 frame: the 4:2:2 formats with each chroma row of I420 twice (4:2:0
 * is 4:2:2 with pairs of rows sharing chroma), GRAY8 with the Y plane, the
 * I420 frame's chroma then neutral. The same patch comes out, bit for bit:
 * the same bytes, read through another layout. */
static void
test_patch_camera_layouts (void)
{
  enum { W = 32, H = 16 };
  uint8_t rgb[W * H * 3], yuy2[W * H * 2], uyvy[W * H * 2];
  McvtImage i420, im;
  float ref[8 * 8 * 3], out[8 * 8 * 3];
  char scratch[4096];

  make_frame (rgb, W, H);
  uint8_t *planes = test_convert_rgb (rgb, W, H, MCVT_FORMAT_I420, &i420);
  for (int y = 0; y < H; y++)
    for (int x = 0; x < W; x++) {
      uint8_t luma = planes[y * W + x];
      uint8_t u = planes[W * H + (y / 2) * (W / 2) + x / 2];
      uint8_t v = planes[W * H * 5 / 4 + (y / 2) * (W / 2) + x / 2];
      uint8_t *a = yuy2 + y * W * 2 + 4 * (x / 2), *b = uyvy + y * W * 2 + 4 * (x / 2);
      a[2 * (x % 2)] = luma, a[1] = u, a[3] = v;
      b[2 * (x % 2) + 1] = luma, b[0] = u, b[2] = v;
    }
  mcvt_sample_patch (&i420, 3.3, 2.7, 13.0, 9.0, 8, 8, ref, scratch);
  CHECK (mcvt_image_init_packed (&im, MCVT_FORMAT_YUY2, W, H, yuy2, W * 2) == MCVT_OK);
  mcvt_sample_patch (&im, 3.3, 2.7, 13.0, 9.0, 8, 8, out, scratch);
  CHECK (memcmp (ref, out, sizeof ref) == 0);
  CHECK (mcvt_image_init_packed (&im, MCVT_FORMAT_UYVY, W, H, uyvy, W * 2) == MCVT_OK);
  mcvt_sample_patch (&im, 3.3, 2.7, 13.0, 9.0, 8, 8, out, scratch);
  CHECK (memcmp (ref, out, sizeof ref) == 0);

  memset (planes + W * H, 128, W * H / 2);  /* no chroma: gray */
  mcvt_sample_patch (&i420, 20.6, 9.1, 17.0, 11.0, 8, 8, ref, scratch);
  CHECK (mcvt_image_init_packed (&im, MCVT_FORMAT_GRAY8, W, H, planes, W) == MCVT_OK);
  mcvt_sample_patch (&im, 20.6, 9.1, 17.0, 11.0, 8, 8, out, scratch);
  CHECK (memcmp (ref, out, sizeof ref) == 0);
  free (planes);

  /* Rows shorter than the format's: refused when the view is made. */
  CHECK (mcvt_image_init_packed (&im, MCVT_FORMAT_YUY2, W, H, yuy2, W * 2 - 1)
      == MCVT_ERROR_INVALID_ARGUMENT);
  CHECK (mcvt_image_init_packed (&im, MCVT_FORMAT_UYVY, 31, H, uyvy, 62)
      == MCVT_ERROR_INVALID_ARGUMENT);  /* 31 pixels take 16 pairs, 64 bytes */
  CHECK (mcvt_image_init_packed (&im, MCVT_FORMAT_UYVY, 31, H, uyvy, 64) == MCVT_OK);
  CHECK (mcvt_image_init_packed (&im, MCVT_FORMAT_GRAY8, W, H, yuy2, W - 1)
      == MCVT_ERROR_INVALID_ARGUMENT);
  CHECK (mcvt_image_init_packed (&im, MCVT_FORMAT_RGB, W, H, rgb, W * 3 - 1)
      == MCVT_ERROR_INVALID_ARGUMENT);
}

/* Mean and largest absolute difference of two patches of @n floats. */
static void
patch_difference (const float *a, const float *b, int n, double *mean, double *max)
{
  *mean = *max = 0;
  for (int i = 0; i < n; i++) {
    double d = fabs (a[i] - b[i]);
    *mean += d / n;
    *max = d > *max ? d : *max;
  }
}

/* The first frame of car14 (UAV123, 1280 x 720) as packed RGB, checked
 * to be there. */
static uint8_t *
load_car14_frame (int *w, int *h)
{
  uint8_t *rgb = test_load_rgb (test_frame_path (test_shared_path ("data/UAV123_10fps/car14"),
          1), w, h);
  CHECK (rgb != NULL);
  return rgb;
}

/* A real frame (car14 of UAV123, 1280 x 720) converted to the camera formats
 * by the test's own code samples the RGB frame's patch within what the
 * conversion loses: 4:2:2 the chroma of every other pixel in a row, as
 * close to RGB as I420 (which loses it on every other row too); GRAY8 is
 * the luma, R = G = B, within the rounding of the luma to a byte. */
static void
test_patch_camera_formats_real_frame (void)
{
  enum { S = 64 };
  const McvtFormat formats[] = { MCVT_FORMAT_I420, MCVT_FORMAT_YUY2, MCVT_FORMAT_UYVY,
    MCVT_FORMAT_GRAY8 };
  static float ref[S * S * 3], out[S * S * 3], luma[S * S * 3];
  static char scratch[8192];
  double mean[4], max[4];
  McvtImage rgb_image;
  int w, h;
  uint8_t *rgb = load_car14_frame (&w, &h);

  if (!rgb)
    return;
  mcvt_image_init_packed (&rgb_image, MCVT_FORMAT_RGB, w, h, rgb, 3 * w);
  /* around the frame's centre, at a fractional position, scaled down */
  mcvt_sample_patch (&rgb_image, w / 2.0 + 0.3, h / 2.0 - 0.6, 150.0, 130.0, S, S, ref, scratch);
  for (int i = 0; i < S * S; i++)
    luma[3 * i] = luma[3 * i + 1] = luma[3 * i + 2] =
        0.299f * ref[3 * i] + 0.587f * ref[3 * i + 1] + 0.114f * ref[3 * i + 2];
  for (int k = 0; k < 4; k++) {
    McvtImage im;
    uint8_t *pixels = test_convert_rgb (rgb, w, h, formats[k], &im);
    mcvt_sample_patch (&im, w / 2.0 + 0.3, h / 2.0 - 0.6, 150.0, 130.0, S, S, out, scratch);
    patch_difference (formats[k] == MCVT_FORMAT_GRAY8 ? luma : ref, out, S * S * 3,
        &mean[k], &max[k]);
    free (pixels);
  }
  printf ("car14 frame 1, a 64x64 patch against RGB's: I420 mean %.2f max %.1f, YUY2 %.2f "
      "%.1f, UYVY %.2f %.1f; GRAY8 against RGB's luma %.2f %.2f\n", mean[0], max[0], mean[1],
      max[1], mean[2], max[2], mean[3], max[3]);
  CHECK (mean[1] <= mean[0] && mean[1] < 0.5 && max[1] < 8);
  CHECK (mean[2] == mean[1] && max[2] == max[1]);  /* the same samples, another order */
  CHECK (max[3] <= 0.5 + 1e-3);
  free (rgb);
}

/* The sampler as the bilinear formula reads, sample by sample: the
 * oracle for the sampler's two passes with their cached rows. */
static float
oracle_tap (double centre, double extent, int n, int i, int size, int *i0, int *i1)
{
  double pos = centre - extent / 2.0 + extent / n * (i + 0.5) - 0.5;
  pos = fmin (fmax (pos, -1.0), (double) size);
  double f = floor (pos);
  *i0 = (int) fmin (fmax (f, 0), size - 1);
  *i1 = (int) fmin (fmax (f + 1, 0), size - 1);
  return (float) (pos - f);
}

static float
oracle_lerp (float a, float b, float w)
{
  return a + (b - a) * w;
}

/* Channel value of plane @p (row stride @s, @bpp bytes a sample) at the
 * four corners, bilinearly. */
static float
oracle_sample (const uint8_t *p, int s, int bpp, int x0, int x1, int y0, int y1,
    float wx, float wy)
{
  return oracle_lerp (oracle_lerp (p[y0 * s + x0 * bpp], p[y0 * s + x1 * bpp], wx),
      oracle_lerp (p[y1 * s + x0 * bpp], p[y1 * s + x1 * bpp], wx), wy);
}

static float
oracle_clamp (float v)
{
  return v < 0.f ? 0.f : (v > 255.f ? 255.f : v);
}

static void
oracle_patch (const McvtImage *im, double cx, double cy, double sw, double sh,
    int ow, int oh, float *out)
{
  for (int j = 0; j < oh; j++)
    for (int i = 0; i < ow; i++, out += 3) {
      int x0, x1, y0, y1;
      float wx = oracle_tap (cx, sw, ow, i, im->width, &x0, &x1);
      float wy = oracle_tap (cy, sh, oh, j, im->height, &y0, &y1);
      if (im->format == MCVT_FORMAT_BGR) {
        for (int c = 0; c < 3; c++)
          out[c] = oracle_sample (im->plane[0] + 2 - c, im->stride[0], 3, x0, x1, y0, y1,
              wx, wy);
        continue;
      }
      float y = oracle_sample (im->plane[0], im->stride[0], 1, x0, x1, y0, y1, wx, wy);
      float u = oracle_sample (im->plane[1], im->stride[1], 1, x0 >> 1, x1 >> 1, y0 >> 1,
          y1 >> 1, wx, wy) - 128.f;
      float v = oracle_sample (im->plane[2], im->stride[2], 1, x0 >> 1, x1 >> 1, y0 >> 1,
          y1 >> 1, wx, wy) - 128.f;
      out[0] = oracle_clamp (y + 1.402f * v);
      out[1] = oracle_clamp (y - 0.344136f * u - 0.714136f * v);
      out[2] = oracle_clamp (y + 1.772f * u);
    }
}

/* On a real frame, in the two formats the benchmark decodes to (BGR, and
 * I420 as jpegdec gives it), patches shrunk four times, enlarged three
 * times (rows shared by consecutive samples), over the frame's corners
 * (clamped) and of odd sizes: the sampler's patch is the bilinear
 * formula's, bit for bit in BGR; in I420 within float rounding, the
 * library being built with -fassociative-math, which lets the compiler
 * reorder the conversion's sums. */
static void
test_patch_is_the_bilinear_formula (void)
{
  const struct { double cx, cy, sw, sh; int ow, oh; } patches[] = {
    { 640.3, 360.7, 400.0, 300.0, 100, 75 },   /* shrunk 4x */
    { 301.6, 222.2, 85.0, 85.0, 255, 255 },    /* enlarged 3x: the network's crop */
    { 5.5, 3.2, 60.0, 41.0, 37, 29 },          /* over the corner */
    { 1279.0, 719.9, 33.3, 17.7, 61, 30 },     /* over the far corner */
    { 700.0, 400.0, 200.0, 120.0, 123, 121 },  /* shrunk less than 2x */
  };
  static float ref[255 * 255 * 3], out[255 * 255 * 3];
  int w, h;
  uint8_t *rgb = load_car14_frame (&w, &h);

  if (!rgb)
    return;
  void *scratch = malloc (mcvt_sample_patch_scratch_size (255, 255));
  const McvtFormat formats[] = { MCVT_FORMAT_BGR, MCVT_FORMAT_I420 };
  for (int k = 0; k < 2; k++) {
    McvtImage im;
    uint8_t *pixels = test_convert_rgb (rgb, w, h, formats[k], &im);
    for (size_t p = 0; p < sizeof patches / sizeof patches[0]; p++) {
      size_t n = (size_t) patches[p].ow * patches[p].oh * 3;
      oracle_patch (&im, patches[p].cx, patches[p].cy, patches[p].sw, patches[p].sh,
          patches[p].ow, patches[p].oh, ref);
      mcvt_sample_patch (&im, patches[p].cx, patches[p].cy, patches[p].sw, patches[p].sh,
          patches[p].ow, patches[p].oh, out, scratch);
      if (formats[k] == MCVT_FORMAT_BGR)
        CHECK (memcmp (ref, out, n * sizeof (float)) == 0);
      else {
        double mean, max;
        patch_difference (ref, out, (int) n, &mean, &max);
        CHECK (max < 1e-4);
      }
    }
    free (pixels);
  }
  free (scratch);
  free (rgb);
}

int
main (void)
{
  McvtError error = { 0 };
  McvtColorNames *cn = mcvt_colornames_load (test_assets_path ("colornames/w2crs.f32"), &error);

  test_gray_uniform_and_step ();
  CHECK (cn != NULL);
  if (cn)
    test_colornames_pure_colours (cn);
  else
    fprintf (stderr, "%s\n", error.message);
  test_colornames_errors ();
  test_patch_formats ();
  test_patch_camera_layouts ();
  test_patch_camera_formats_real_frame ();
  test_patch_is_the_bilinear_formula ();
  mcvt_colornames_free (cn);
  return test_finish ();
}
