/* JPEG frames decoded with libjpeg into one reused BGR (or I420) buffer.
 *
 * libjpeg reports a fatal error by calling error_exit, which by default
 * prints and calls exit(); ours formats the message and longjmp()s back to
 * bench_frame_load(), which aborts the decompression (the decoder stays
 * usable for the next frame) and returns the message as a GError. Warnings
 * come through emit_message: those that mean lost image data are made
 * fatal the same way, the harmless ones are kept for the caller. Nothing is
 * ever printed from here. */
#include "frames.h"

#include "error.h"

#include <errno.h>
#include <setjmp.h>
#include <stdio.h>
#include <string.h>

#include <jpeglib.h>
#include <jerror.h>

/* How many rows jpeg_read_scanlines() may write per call; libjpeg returns at
 * most rec_outbuf_height (1 to 4) of them. */
#define ROWS_PER_READ 8

typedef struct {
  struct jpeg_error_mgr pub;  /* first, so libjpeg's pointer is ours */
  jmp_buf jump;
  char message[JMSG_LENGTH_MAX];  /* the error that stopped the frame */
  char warning[JMSG_LENGTH_MAX];  /* the first harmless warning, or "" */
} DecodeError;

typedef struct {
  struct jpeg_decompress_struct cinfo;
  DecodeError err;
  BenchPixels format;
  J_DCT_METHOD dct_method;
  uint8_t *pixels;
  size_t capacity;  /* bytes allocated at pixels */
} Decoder;

/* -------------------------------------------------- libjpeg's error hooks */

static void
on_error (j_common_ptr cinfo)
{
  DecodeError *err = (DecodeError *) cinfo->err;
  err->pub.format_message (cinfo, err->message);
  longjmp (err->jump, 1);
}

/* Warnings after which the image is whole: bytes between markers, a newer
 * JFIF revision, an unknown Adobe transform code (libjpeg then guesses the
 * colour space as it would without the marker). Every other warning says
 * that the decoder filled in data it could not read. */
static bool
warning_is_harmless (int code)
{
  return code == JWRN_EXTRANEOUS_DATA || code == JWRN_JFIF_MAJOR || code == JWRN_ADOBE_XFORM;
}

static void
on_message (j_common_ptr cinfo, int level)
{
  DecodeError *err = (DecodeError *) cinfo->err;

  if (level >= 0)  /* trace messages */
    return;
  err->pub.num_warnings++;
  if (!warning_is_harmless (err->pub.msg_code)) {
    err->pub.format_message (cinfo, err->message);
    longjmp (err->jump, 1);
  }
  if (!err->warning[0])
    err->pub.format_message (cinfo, err->warning);
}

static void
on_output (j_common_ptr cinfo)
{
  /* error_exit and emit_message above never call it; this only makes sure
   * that nothing in libjpeg can print. */
}

/* ---------------------------------------------------------------- frames */

BenchIdct
bench_decoding_idct (BenchDecoding decoding)
{
  if (decoding.idct != BENCH_IDCT_DEFAULT)
    return decoding.idct;
  /* I420: jpegdec's idct-method default; BGR: libjpeg's, which OpenCV keeps */
  return decoding.pixels == BENCH_PIXELS_I420 ? BENCH_IDCT_FAST : BENCH_IDCT_SLOW;
}

static J_DCT_METHOD
dct_method (BenchIdct idct)
{
  switch (idct) {
    case BENCH_IDCT_FAST: return JDCT_IFAST;
    case BENCH_IDCT_FLOAT: return JDCT_FLOAT;
    default: return JDCT_ISLOW;
  }
}

BenchFrame *
bench_frame_new (BenchDecoding decoding)
{
  BenchFrame *frame = g_new0 (BenchFrame, 1);
  Decoder *d = g_new0 (Decoder, 1);

  frame->pixels = d->format = decoding.pixels;
  d->dct_method = dct_method (bench_decoding_idct (decoding));
  d->cinfo.err = jpeg_std_error (&d->err.pub);
  d->err.pub.error_exit = on_error;
  d->err.pub.emit_message = on_message;
  d->err.pub.output_message = on_output;
  /* jpeg_create_decompress() fails only when out of memory, which libjpeg
   * reports through error_exit like any error: jump back and give up the
   * way g_new does. */
  if (setjmp (d->err.jump))
    g_error ("libjpeg: %s", d->err.message);
  jpeg_create_decompress (&d->cinfo);
  frame->priv = d;
  return frame;
}

void
bench_frame_free (BenchFrame *frame)
{
  if (!frame)
    return;
  Decoder *d = frame->priv;
  jpeg_destroy_decompress (&d->cinfo);
  g_free (d->pixels);
  g_free (d);
  g_free (frame);
}

static void
clear_pixels (BenchFrame *frame)
{
  frame->width = frame->height = frame->stride = 0;
  frame->data = NULL;
  frame->warning = NULL;
  memset (frame->planes, 0, sizeof frame->planes);
  memset (frame->strides, 0, sizeof frame->strides);
}

/* The format of a file that is not a JPEG, by its first bytes, for the
 * message; NULL when it is none we know. */
static const char *
other_format (const uint8_t *magic, size_t n)
{
  if (n >= 4 && memcmp (magic, "\x89PNG", 4) == 0)
    return "PNG";
  if (n >= 2 && memcmp (magic, "BM", 2) == 0)
    return "BMP";
  if (n >= 4 && (memcmp (magic, "II*\0", 4) == 0 || memcmp (magic, "MM\0*", 4) == 0))
    return "TIFF";
  if (n >= 2 && magic[0] == 'P' && magic[1] >= '1' && magic[1] <= '6')
    return "PNM";
  return NULL;
}

/* Reads the first bytes of @f and fails unless they start a JPEG (the SOI
 * marker, then a marker). Leaves @f at its start. */
static bool
check_jpeg (FILE *f, const char *path, GError **error)
{
  uint8_t magic[8];
  size_t n = fread (magic, 1, sizeof magic, f);
  const char *format = other_format (magic, n);

  rewind (f);
  if (n >= 3 && magic[0] == 0xFF && magic[1] == 0xD8 && magic[2] == 0xFF)
    return true;
  if (n == 0)
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_BAD_FILE,
        "%s: empty file; frames must be JPEG images", path);
  else if (format)
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_BAD_FILE,
        "%s: a %s image; only JPEG frames are supported", path, format);
  else
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_BAD_FILE,
        "%s: not a JPEG file; only JPEG frames are supported", path);
  return false;
}

/* Makes room for @size bytes of pixels; the buffer only ever grows, so a
 * sequence of same-sized frames allocates it once. */
static bool
reserve (Decoder *d, size_t size)
{
  if (size <= d->capacity)
    return true;
  g_free (d->pixels);
  d->pixels = g_try_malloc (size);
  d->capacity = d->pixels ? size : 0;
  return d->pixels != NULL;
}

/* After jpeg_read_header(), for I420: the component planes as they are
 * (raw data out: no upsampling, no colour conversion), with jpegdec's
 * defaults, so that the planes are those jpegdec puts into its I420 frames. */
static bool
set_raw_output (Decoder *d, const char *path, GError **error)
{
  struct jpeg_decompress_struct *cinfo = &d->cinfo;
  jpeg_component_info *c = cinfo->comp_info;

  if (cinfo->num_components != 3 || cinfo->jpeg_color_space != JCS_YCbCr
      || c[0].h_samp_factor != 2 || c[0].v_samp_factor != 2
      || c[1].h_samp_factor != 1 || c[1].v_samp_factor != 1
      || c[2].h_samp_factor != 1 || c[2].v_samp_factor != 1) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_BAD_FILE,
        "%s: not a 4:2:0 YCbCr JPEG; --pixels i420 takes only those", path);
    return false;
  }
  cinfo->raw_data_out = TRUE;
  cinfo->dct_method = d->dct_method;
  cinfo->do_fancy_upsampling = FALSE;
  return true;
}

/* After jpeg_read_header(): BGR out, as OpenCV asks for it. */
static bool
set_output (Decoder *d, const char *path, GError **error)
{
  struct jpeg_decompress_struct *cinfo = &d->cinfo;

  if (cinfo->num_components != 1 && cinfo->num_components != 3) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_BAD_FILE,
        "%s: a JPEG with %d colour components (CMYK?); only grey and colour JPEGs are supported",
        path, cinfo->num_components);
    return false;
  }
  if (d->format == BENCH_PIXELS_I420)
    return set_raw_output (d, path, error);
#ifdef JCS_EXTENSIONS
  cinfo->out_color_space = JCS_EXT_BGR;  /* libjpeg-turbo writes BGR itself */
#else
  cinfo->out_color_space = JCS_RGB;      /* swapped to BGR row by row */
#endif
  cinfo->dct_method = d->dct_method;
  cinfo->do_fancy_upsampling = TRUE;
  return true;
}

#ifndef JCS_EXTENSIONS
static void
rgb_to_bgr (uint8_t *row, int width)
{
  for (int x = 0; x < width; x++) {
    uint8_t r = row[3 * x];
    row[3 * x] = row[3 * x + 2];
    row[3 * x + 2] = r;
  }
}
#endif

/* The planes of a raw decode, MCU-padded (libjpeg writes whole MCUs):
 * Y 16 x MCUs wide, U and V 8 x MCUs, one after the other in d->pixels. */
static size_t
raw_layout (const struct jpeg_decompress_struct *cinfo, int strides[3], size_t offsets[3])
{
  size_t rows = (size_t) cinfo->total_iMCU_rows * 16;

  strides[0] = (int) cinfo->MCUs_per_row * 16;
  strides[1] = strides[2] = (int) cinfo->MCUs_per_row * 8;
  offsets[0] = 0;
  offsets[1] = (size_t) strides[0] * rows;
  offsets[2] = offsets[1] + (size_t) strides[1] * rows / 2;
  return offsets[2] + (size_t) strides[2] * rows / 2;
}

/* Decodes the planes into d->pixels, one MCU row (16 luma rows) a call. */
static void
read_raw (Decoder *d, const int strides[3], const size_t offsets[3])
{
  struct jpeg_decompress_struct *cinfo = &d->cinfo;
  JSAMPROW y[16], u[8], v[8];
  JSAMPARRAY planes[3] = { y, u, v };

  while (cinfo->output_scanline < cinfo->output_height) {
    JDIMENSION first = cinfo->output_scanline;
    for (int i = 0; i < 16; i++)
      y[i] = d->pixels + offsets[0] + (first + i) * strides[0];
    for (int i = 0; i < 8; i++) {
      u[i] = d->pixels + offsets[1] + (first / 2 + i) * strides[1];
      v[i] = d->pixels + offsets[2] + (first / 2 + i) * strides[2];
    }
    jpeg_read_raw_data (cinfo, planes, 16);
  }
}

/* Decodes the whole image into d->pixels; libjpeg errors jump out of it. */
static void
read_rows (Decoder *d, size_t stride)
{
  struct jpeg_decompress_struct *cinfo = &d->cinfo;
  JSAMPROW rows[ROWS_PER_READ];

  while (cinfo->output_scanline < cinfo->output_height) {
    JDIMENSION first = cinfo->output_scanline;
    JDIMENSION n = MIN (ROWS_PER_READ, cinfo->output_height - first);
    for (JDIMENSION i = 0; i < n; i++)
      rows[i] = d->pixels + (first + i) * stride;
    JDIMENSION got = jpeg_read_scanlines (cinfo, rows, n);
#ifndef JCS_EXTENSIONS
    for (JDIMENSION i = 0; i < got; i++)
      rgb_to_bgr (rows[i], cinfo->output_width);
#else
    (void) got;
#endif
  }
}

/* @path opened for reading, its first bytes checked to be a JPEG's; NULL,
 * naming @path, when it cannot be opened or is not a JPEG. */
static FILE *
open_jpeg (const char *path, GError **error)
{
  FILE *f = fopen (path, "rb");

  if (!f) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_IO, "%s: cannot open this frame: %s",
        path, g_strerror (errno));
    return NULL;
  }
  if (!check_jpeg (f, path, error)) {
    fclose (f);
    return NULL;
  }
  return f;
}

bool
bench_frame_load (BenchFrame *frame, const char *path, GError **error)
{
  Decoder *d = frame->priv;
  struct jpeg_decompress_struct *cinfo = &d->cinfo;
  FILE *f;

  clear_pixels (frame);
  if (!(f = open_jpeg (path, error)))
    return false;

  d->err.message[0] = d->err.warning[0] = '\0';
  d->err.pub.num_warnings = 0;
  if (setjmp (d->err.jump)) {
    jpeg_abort_decompress (cinfo);
    fclose (f);
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_BAD_FILE,
        "%s: cannot decode this JPEG frame: %s", path, d->err.message);
    return false;
  }

  jpeg_stdio_src (cinfo, f);
  jpeg_read_header (cinfo, TRUE);
  if (!set_output (d, path, error)) {
    jpeg_abort_decompress (cinfo);
    fclose (f);
    return false;
  }
  jpeg_start_decompress (cinfo);

  size_t stride = (size_t) cinfo->output_width * 3;
  int strides[3];
  size_t offsets[3];
  size_t size = d->format == BENCH_PIXELS_I420 ? raw_layout (cinfo, strides, offsets)
      : stride * cinfo->output_height;
  if (!reserve (d, size)) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_BAD_FILE,
        "%s: a %ux%u JPEG; no memory to decode it", path,
        cinfo->output_width, cinfo->output_height);
    jpeg_abort_decompress (cinfo);
    fclose (f);
    return false;
  }
  if (d->format == BENCH_PIXELS_I420)
    read_raw (d, strides, offsets);
  else
    read_rows (d, stride);
  jpeg_finish_decompress (cinfo);
  fclose (f);

  frame->width = (int) cinfo->output_width;
  frame->height = (int) cinfo->output_height;
  frame->stride = (int) stride;
  frame->data = d->pixels;
  if (d->format == BENCH_PIXELS_I420)
    for (int i = 0; i < 3; i++) {
      frame->planes[i] = d->pixels + offsets[i];
      frame->strides[i] = strides[i];
    }
  frame->stride = d->format == BENCH_PIXELS_I420 ? strides[0] : (int) stride;
  frame->warning = d->err.warning[0] ? d->err.warning : NULL;
  return true;
}

bool
bench_frame_read_size (BenchFrame *frame, const char *path, int *width, int *height,
    GError **error)
{
  Decoder *d = frame->priv;
  struct jpeg_decompress_struct *cinfo = &d->cinfo;
  FILE *f;

  if (!(f = open_jpeg (path, error)))
    return false;
  d->err.message[0] = '\0';
  if (setjmp (d->err.jump)) {
    jpeg_abort_decompress (cinfo);
    fclose (f);
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_BAD_FILE,
        "%s: cannot read this JPEG frame's header: %s", path, d->err.message);
    return false;
  }
  jpeg_stdio_src (cinfo, f);
  jpeg_read_header (cinfo, TRUE);
  *width = (int) cinfo->image_width;
  *height = (int) cinfo->image_height;
  jpeg_abort_decompress (cinfo);
  fclose (f);
  return true;
}
