/* "x,y,w,h" in and out. */
#include "mcvtbox.h"

#include <math.h>
#include <string.h>

gboolean
mcvt_box_parse (const gchar *text, GstMcvtBox *box)
{
  gdouble v[4];
  const gchar *p = text;

  if (!text)
    return FALSE;
  for (int i = 0; i < 4; i++) {
    gchar *end;
    p += strspn (p, " \t");
    if (i > 0) {
      if (*p++ != ',')
        return FALSE;
      p += strspn (p, " \t");
    }
    v[i] = g_ascii_strtod (p, &end);
    if (end == p || !isfinite (v[i]))
      return FALSE;
    p = end;
  }
  p += strspn (p, " \t");
  if (*p != '\0' || v[2] <= 0 || v[3] <= 0)
    return FALSE;
  *box = (GstMcvtBox) { v[0], v[1], v[2], v[3] };
  return TRUE;
}

void
mcvt_box_append_number (GString *s, gdouble v)
{
  gchar buf[G_ASCII_DTOSTR_BUF_SIZE];

  if (isfinite (v))
    g_string_append (s, g_ascii_formatd (buf, sizeof buf, "%.10g", v));
  else
    g_string_append (s, "NaN");
}

void
mcvt_box_append (GString *s, const GstMcvtBox *box)
{
  static const GstMcvtBox none = { NAN, NAN, NAN, NAN };
  const GstMcvtBox *b = box ? box : &none;

  mcvt_box_append_number (s, b->x);
  g_string_append_c (s, ',');
  mcvt_box_append_number (s, b->y);
  g_string_append_c (s, ',');
  mcvt_box_append_number (s, b->width);
  g_string_append_c (s, ',');
  mcvt_box_append_number (s, b->height);
}
