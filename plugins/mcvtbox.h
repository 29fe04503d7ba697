/* Boxes as text: the "x,y,w,h" the elements read and write. */
#ifndef MCVT_BOX_H
#define MCVT_BOX_H

#include "gstmcvtmeta.h"

G_BEGIN_DECLS

/* Parses "x,y,w,h" (blanks allowed around the commas, '.' as the decimal
 * point whatever the locale) into @box. FALSE unless there are exactly four
 * finite numbers and the width and height are positive. */
gboolean mcvt_box_parse (const gchar *text, GstMcvtBox *box);

/* Appends @v the way mcvt-bench writes result files: "%.10g" in the C
 * locale, "NaN" when not finite. */
void mcvt_box_append_number (GString *s, gdouble v);

/* Appends "x,y,w,h" with mcvt_box_append_number(); @box NULL gives
 * "NaN,NaN,NaN,NaN" (a frame without a box). */
void mcvt_box_append (GString *s, const GstMcvtBox *box);

G_END_DECLS

#endif
