/* A 5x7 bitmap font: digits, capital letters and a few signs. */
#ifndef MCVT_FONT_H
#define MCVT_FONT_H

#include <glib.h>

G_BEGIN_DECLS

#define MCVT_FONT_WIDTH 5
#define MCVT_FONT_HEIGHT 7

/* Whether pixel (@col, @row) of the glyph of @c is set. Small letters are
 * drawn as capitals; a character the font lacks is drawn as '?'. */
gboolean mcvt_font_pixel (gchar c, gint col, gint row);

G_END_DECLS

#endif
