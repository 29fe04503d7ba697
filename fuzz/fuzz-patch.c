/* libmcvt's patch sampler (lib/patch.c, mcvt_sample_patch()) on images
 * whose format (every McvtFormat, and one value past them), size, strides,
 * patch centre and sizes come from the input. Each plane is a buffer of its
 * own of exactly the bytes the format needs (the last row only as long as a
 * row of pixels), so that AddressSanitizer catches a read past it; the
 * image is sampled only once mcvt_image_check() accepts it.
 *
 * Input bytes, in order (zeros past the end): format, width - 1 (u16, mod
 * 512), height - 1 (u16, mod 512), stride padding of plane 0 (u8, signed:
 * may be short), of the chroma planes (u8), output width - 1 and height - 1
 * (u8 each, mod 64), a mode byte, then the centre and source size: mode 0,
 * bounded (s32 / 256 each, pixels); mode 1, the centre from any double
 * bit pattern, kept to what the callers pass (the tracker clamps its centre
 * to the frame, 0..width): a non-finite one becomes 0, a finite one is
 * taken modulo four times the frame's side (axis_taps() clamps far-off
 * positions too, since a centre of 1e111 overflowed its int conversion). */
#include "fuzz-common.h"

#include "image.h"
#include "patch.h"

#include <math.h>

static uint8_t *
plane_new (FuzzInput *in, long stride, long row, long rows)
{
  size_t n = (size_t) stride * (rows - 1) + row;
  uint8_t *p = malloc (n);
  if (!p)
    abort ();
  for (size_t i = 0; i < n; i++)
    p[i] = (uint8_t) (i * 37 + in->size);
  return p;
}

int
LLVMFuzzerTestOneInput (const uint8_t *data, size_t size)
{
  FuzzInput in = { data, size, 0 };
  McvtFormat format = (McvtFormat) (fuzz_u8 (&in) % (MCVT_FORMAT_GRAY8 + 2));
  int width = 1 + fuzz_u16 (&in) % 512;
  int height = 1 + fuzz_u16 (&in) % 512;
  int pad0 = (int8_t) fuzz_u8 (&in);
  int pad_c = fuzz_u8 (&in) % 64;
  int out_w = 1 + fuzz_u8 (&in) % 64, out_h = 1 + fuzz_u8 (&in) % 64;
  int mode = fuzz_u8 (&in) % 2;
  double cx, cy, sw, sh;

  if (mode == 0) {
    cx = (int32_t) fuzz_u32 (&in) / 256.0;
    cy = (int32_t) fuzz_u32 (&in) / 256.0;
  } else {
    cx = fuzz_double_bits (&in);
    cy = fuzz_double_bits (&in);
    cx = isfinite (cx) ? fmod (cx, 4.0 * width) : 0;
    cy = isfinite (cy) ? fmod (cy, 4.0 * height) : 0;
  }
  sw = (int32_t) fuzz_u32 (&in) / 256.0;
  sh = (int32_t) fuzz_u32 (&in) / 256.0;

  /* an unknown format still gets a byte, to be refused by the check */
  long row = mcvt_image_row_bytes (format, width);
  if (row < 1)
    row = 1;
  long stride0 = row + pad0;
  if (stride0 < 1)
    stride0 = 1;
  McvtImage image = { .format = format, .width = width, .height = height };
  image.stride[0] = (int) stride0;
  McvtError error = { 0 };

  /* The last row of plane 0 holds only the row's bytes; a stride shorter
   * than a row must be refused, so its buffer is never read. */
  uint8_t *planes[3] = { NULL, NULL, NULL };
  planes[0] = plane_new (&in, stride0, stride0 < row ? stride0 : row, height);
  int cw = (width + 1) / 2, ch = (height + 1) / 2;
  if (format == MCVT_FORMAT_I420) {
    for (int k = 1; k <= 2; k++) {
      image.stride[k] = cw + pad_c;
      planes[k] = plane_new (&in, image.stride[k], cw, ch);
    }
  } else if (format == MCVT_FORMAT_NV12) {
    image.stride[1] = 2 * cw + pad_c;
    planes[1] = plane_new (&in, image.stride[1], 2 * cw, ch);
  }
  for (int k = 0; k < 3; k++)
    image.plane[k] = planes[k];

  McvtStatus status = mcvt_image_check (&image, &error);
  if ((unsigned) format > MCVT_FORMAT_GRAY8 || stride0 < row)
    FUZZ_CHECK (status != MCVT_OK);
  if (status == MCVT_OK) {
    void *scratch = malloc (mcvt_sample_patch_scratch_size (out_w, out_h));
    float *out = malloc (sizeof (float) * 3 * out_w * out_h);
    if (!scratch || !out)
      abort ();
    mcvt_sample_patch (&image, cx, cy, sw, sh, out_w, out_h, out, scratch);
    for (int i = 0; i < 3 * out_w * out_h; i++)
      FUZZ_CHECK (out[i] >= 0.f && out[i] <= 255.f);
    free (out);
    free (scratch);
  } else {
    FUZZ_CHECK (memchr (error.message, '\0', sizeof error.message) != NULL);
  }
  for (int k = 0; k < 3; k++)
    free (planes[k]);
  return 0;
}
