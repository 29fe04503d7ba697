/* Drawing into a mapped video frame in its own format: filled rectangles,
 * box outlines, 5x7 text and grey-level maps, for the packed RGB formats,
 * I420, NV12, YUY2, UYVY and GRAY8. */
#ifndef MCVT_DRAW_H
#define MCVT_DRAW_H

#include <gst/video/video.h>

#include "gstmcvtmeta.h"

G_BEGIN_DECLS

/* A colour as the values of the frame's components (R, G, B or Y, U, V in
 * the format's component order), converted once, never per pixel. */
typedef struct {
  guint8 value[GST_VIDEO_MAX_COMPONENTS];
} McvtDrawColour;

/* The fixed colours the overlay draws with, in one format. */
typedef struct {
  McvtDrawColour blue, red, white, black, grey[256];
} McvtDrawPalette;

typedef enum {
  MCVT_LINE_SOLID,
  MCVT_LINE_DASHED,
  MCVT_LINE_DOTTED,
} McvtLineStyle;

/* @rgb (0xRRGGBB) in the components of @info's format: for YUV with the
 * colour matrix and range of its colorimetry (BT.601 when unknown); for
 * GRAY8 the luma alone, the same way (a grey level). */
void mcvt_draw_colour (McvtDrawColour *colour, const GstVideoInfo *info, guint32 rgb);

/* Fills [x0, x1) x [y0, y1), clipped to the frame. Luma (and each RGB
 * pixel) is written per pixel, subsampled chroma per block it touches. */
void mcvt_draw_fill (GstVideoFrame *frame, const McvtDrawColour *colour,
    gint x0, gint y0, gint x1, gint y1);

/* Outlines @box with lines @line_width pixels wide drawn inside its edges
 * (the corners rounded to whole pixels). */
void mcvt_draw_box (GstVideoFrame *frame, const McvtDrawColour *colour,
    const GstMcvtBox *box, gint line_width, McvtLineStyle style);

/* Writes @text with its top-left corner at (@x, @y), each font pixel a
 * @scale x @scale square, glyphs one font pixel apart. */
void mcvt_draw_text (GstVideoFrame *frame, const McvtDrawColour *colour,
    gint x, gint y, gint scale, const gchar *text);

/* The 256 grey levels, black to white, in the components of @info's format. */
void mcvt_draw_grey_levels (McvtDrawColour levels[256], const GstVideoInfo *info);

/* Draws the @map_width x @map_height map of values in 0..1 (row-major)
 * into [x0, x0 + width) x [y0, y0 + height), scaled with nearest
 * neighbours, each value v in levels[round (255 v)]; clipped to the frame. */
void mcvt_draw_map (GstVideoFrame *frame, const McvtDrawColour levels[256], gint x0,
    gint y0, gint width, gint height, const gfloat *map, gint map_width, gint map_height);

/* The height mcvt_draw_text() covers at @scale. */
#define MCVT_DRAW_TEXT_HEIGHT(scale) (7 * (scale))

G_END_DECLS

#endif
