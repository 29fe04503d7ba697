/* Boxes in and out, and their overlap (mcvtbox.h). */
#include "mcvtbox.h"

#include <math.h>
#include <string.h>

/* One finite number at *p, written in decimal ("12", "-3.5", "1e2"; not
 * the hex, "inf" or "nan" strtod also reads), then spaces; p moves past
 * them. */
static gboolean
parse_number (const gchar **p, gdouble *value)
{
  gchar *end;

  while (g_ascii_isspace (**p))
    (*p)++;
  *value = g_ascii_strtod (*p, &end);
  if (end == *p || !isfinite (*value) || strspn (*p, "0123456789+-.eE") < (gsize) (end - *p))
    return FALSE;
  *p = end;
  while (g_ascii_isspace (**p))
    (*p)++;
  return TRUE;
}

gboolean
mcvt_box_parse (const gchar *text, GstMcvtBox *box)
{
  gdouble v[4];
  const gchar *p = text;

  if (!text)
    return FALSE;
  for (int i = 0; i < 4; i++)
    if ((i > 0 && *p++ != ',') || !parse_number (&p, &v[i]))
      return FALSE;
  if (*p != '\0' || v[2] <= 0 || v[3] <= 0)
    return FALSE;
  *box = (GstMcvtBox) { v[0], v[1], v[2], v[3] };
  return TRUE;
}

gboolean
mcvt_box_parse_pair (const gchar *text, gdouble *a, gdouble *b)
{
  const gchar *p = text;
  gdouble x, y;

  if (!text || !parse_number (&p, &x) || *p++ != ',' || !parse_number (&p, &y) || *p)
    return FALSE;
  *a = x;
  *b = y;
  return TRUE;
}

gboolean
mcvt_box_parse_size (const gchar *text, gdouble *w, gdouble *h)
{
  gdouble a, b;

  if (!mcvt_box_parse_pair (text, &a, &b) || a <= 0 || b <= 0)
    return FALSE;
  *w = a;
  *h = b;
  return TRUE;
}

GstMcvtBox
mcvt_box_centred_at (gdouble x, gdouble y, gdouble w, gdouble h)
{
  return (GstMcvtBox) { x - w / 2, y - h / 2, w, h };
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

void
mcvt_box_to_value (const GstMcvtBox *box, GValue *array)
{
  const gdouble coords[4] = { box->x, box->y, box->width, box->height };
  GValue v = G_VALUE_INIT;

  gst_value_array_init (array, 4);
  g_value_init (&v, G_TYPE_DOUBLE);
  for (int i = 0; i < 4; i++) {
    g_value_set_double (&v, coords[i]);
    gst_value_array_append_value (array, &v);
  }
  g_value_unset (&v);
}

gdouble
mcvt_box_iou (const GstMcvtBox *a, const GstMcvtBox *b)
{
  gdouble iw = fmin (a->x + a->width, b->x + b->width) - fmax (a->x, b->x);
  gdouble ih = fmin (a->y + a->height, b->y + b->height) - fmax (a->y, b->y);
  gdouble inter = iw > 0 && ih > 0 ? iw * ih : 0;
  gdouble uni = a->width * a->height + b->width * b->height - inter;

  return uni > 0 ? inter / uni : 0;
}
