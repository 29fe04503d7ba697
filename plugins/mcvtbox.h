/* Boxes: the "x,y,w,h" text the elements read and write, the array the
 * bus messages carry, and how much two boxes overlap. */
#ifndef MCVT_BOX_H
#define MCVT_BOX_H

#include "gstmcvtmeta.h"

G_BEGIN_DECLS

/* Parses "x,y,w,h" (blanks allowed around the commas, '.' as the decimal
 * point whatever the locale) into @box. FALSE unless there are exactly four
 * finite decimal numbers (no hex) and the width and height are positive. */
gboolean mcvt_box_parse (const gchar *text, GstMcvtBox *box);

/* Parses "a,b" (two finite numbers, the C locale's, spaces allowed around
 * them) into @a and @b; FALSE, @a and @b untouched, otherwise. The sizes
 * and points of mcvtgpio's and mcvtselect's properties. */
gboolean mcvt_box_parse_pair (const gchar *text, gdouble *a, gdouble *b);

/* As mcvt_box_parse_pair(), "w,h" both above 0: a box's size. */
gboolean mcvt_box_parse_size (const gchar *text, gdouble *w, gdouble *h);

/* The box of @w x @h centred on (@x, @y). */
GstMcvtBox mcvt_box_centred_at (gdouble x, gdouble y, gdouble w, gdouble h);

/* Appends @v the way mcvt-bench writes result files: "%.10g" in the C
 * locale, "NaN" when not finite. */
void mcvt_box_append_number (GString *s, gdouble v);

/* Appends "x,y,w,h" with mcvt_box_append_number(); @box NULL gives
 * "NaN,NaN,NaN,NaN" (a frame without a box). */
void mcvt_box_append (GString *s, const GstMcvtBox *box);

/* Initialises @array (an unset GValue) to a GstValueArray of the four
 * doubles x, y, w, h: the "box" field of the elements' bus messages. */
void mcvt_box_to_value (const GstMcvtBox *box, GValue *array);

/* Intersection over union of @a and @b: 0 (apart, or a box without area)
 * .. 1 (the same box). */
gdouble mcvt_box_iou (const GstMcvtBox *a, const GstMcvtBox *b);

G_END_DECLS

#endif
