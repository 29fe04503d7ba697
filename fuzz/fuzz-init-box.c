/* The init-box text the elements parse (plugins/mcvtbox.c's
 * mcvt_box_parse(), what mcvtinit.c runs on init-box, the "init" signal's
 * text and the mcvt-init event), then libmcvt's mcvt_box_clip() of the
 * parsed box to frame sizes, as mcvt_init_request_fit() does.
 *
 * Input: the text up to the first NUL byte; after it, if present, 8 bytes
 * giving the frame's width and height (int32, little-endian, any value);
 * without them a fixed set of frame sizes is tried. */
#include "fuzz-common.h"

#include "mcvt.h"
#include "mcvtbox.h"

#include <limits.h>
#include <math.h>

static void
check_clip (const GstMcvtBox *parsed, int width, int height)
{
  McvtBox box = { parsed->x, parsed->y, parsed->width, parsed->height }, clipped;
  McvtError error = { 0 };

  McvtStatus status = mcvt_box_clip (&box, width, height, &clipped, &error);
  if (status != MCVT_OK) {
    FUZZ_CHECK (error.code == status);
    FUZZ_CHECK (memchr (error.message, '\0', sizeof error.message) != NULL);
    return;
  }
  /* What a track may start on: inside the frame, at least a pixel, at least
   * half of the box asked for. */
  FUZZ_CHECK (width > 0 && height > 0);
  FUZZ_CHECK (isfinite (clipped.x) && isfinite (clipped.y) && isfinite (clipped.width)
      && isfinite (clipped.height));
  FUZZ_CHECK (clipped.x >= 0 && clipped.y >= 0);
  FUZZ_CHECK (clipped.width >= 1 && clipped.height >= 1);
  FUZZ_CHECK (clipped.x + clipped.width <= width && clipped.y + clipped.height <= height);
  FUZZ_CHECK (clipped.width <= box.width && clipped.height <= box.height);
  FUZZ_CHECK (clipped.width * clipped.height >= 0.5 * box.width * box.height * (1 - 1e-12));
}

int
LLVMFuzzerTestOneInput (const uint8_t *data, size_t size)
{
  static const int sizes[][2] = { { 1, 1 }, { 8, 8 }, { 320, 240 }, { 1280, 720 },
    { 3840, 2160 }, { INT_MAX, INT_MAX }, { 0, 0 }, { -1, 480 }, { 640, INT_MIN } };
  const uint8_t *nul = memchr (data, '\0', size);
  size_t text_len = nul ? (size_t) (nul - data) : size;
  gchar *text = g_strndup ((const gchar *) data, text_len);
  GstMcvtBox box;

  if (mcvt_box_parse (text, &box)) {
    /* the parser's promise */
    FUZZ_CHECK (isfinite (box.x) && isfinite (box.y) && isfinite (box.width)
        && isfinite (box.height));
    FUZZ_CHECK (box.width > 0 && box.height > 0);

    /* what the elements write back (messages, results lines) parses again
     * while its numbers stay well inside the double range */
    if (fabs (box.x) < 1e300 && fabs (box.y) < 1e300 && box.width < 1e300
        && box.height < 1e300 && box.width > 1e-300 && box.height > 1e-300) {
      GString *s = g_string_new (NULL);
      GstMcvtBox again;
      mcvt_box_append (s, &box);
      FUZZ_CHECK (mcvt_box_parse (s->str, &again));
      g_string_free (s, TRUE);
    }

    if (nul && size - text_len - 1 >= 8) {
      FuzzInput in = { nul + 1, size - text_len - 1, 0 };
      int width = (int) fuzz_u32 (&in), height = (int) fuzz_u32 (&in);
      check_clip (&box, width, height);
    } else {
      for (size_t i = 0; i < G_N_ELEMENTS (sizes); i++)
        check_clip (&box, sizes[i][0], sizes[i][1]);
    }
  }
  g_free (text);
  return 0;
}
