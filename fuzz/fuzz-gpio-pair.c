/* The "a,b" property parser of mcvtgpio (trigger-box-size,
 * trigger-box-centre) and mcvtselect (point-box-size), and the box centred
 * on a point (plugins/mcvtbox.c).
 * The input is the text, up to a NUL.
 *
 * Checks: a pair that parses is two finite numbers, written back with
 * "%.17g,%.17g" it parses to the same two, and the box around a centre
 * of one pair with the size of the other is finite where its sides are; a
 * text that does not parse leaves both outputs untouched. */
#include "fuzz-common.h"

#include "mcvtbox.h"

#include <math.h>

#define UNTOUCHED -12345.0

int
LLVMFuzzerTestOneInput (const uint8_t *data, size_t size)
{
  gchar *text = g_strndup ((const gchar *) data, size);
  gdouble a = UNTOUCHED, b = UNTOUCHED;

  if (!mcvt_box_parse_pair (text, &a, &b)) {
    FUZZ_CHECK (a == UNTOUCHED && b == UNTOUCHED);
    g_free (text);
    return 0;
  }
  FUZZ_CHECK (isfinite (a) && isfinite (b));
  gchar again[80];
  g_ascii_formatd (again, 40, "%.17g", a);
  size_t n = strlen (again);
  again[n++] = ',';
  g_ascii_formatd (again + n, 40, "%.17g", b);
  gdouble a2, b2;
  FUZZ_CHECK (mcvt_box_parse_pair (again, &a2, &b2) && a2 == a && b2 == b);

  GstMcvtBox box = mcvt_box_centred_at (a, b, fabs (a), fabs (b));
  if (isfinite (a - fabs (a) / 2) && isfinite (b - fabs (b) / 2))
    FUZZ_CHECK (isfinite (box.x) && isfinite (box.y) && box.width == fabs (a)
        && box.height == fabs (b));
  g_free (text);
  return 0;
}
