/* Rectangles, outlines, text and grey maps in the frame's own pixel format. */
#include "mcvtdraw.h"

#include <math.h>

#include "mcvtfont.h"

static guint8
to_byte (gdouble v)
{
  return (guint8) CLAMP (lround (v), 0, 255);
}

void
mcvt_draw_colour (McvtDrawColour *colour, const GstVideoInfo *info, guint32 rgb)
{
  gdouble r = ((rgb >> 16) & 0xff) / 255.0, g = ((rgb >> 8) & 0xff) / 255.0,
      b = (rgb & 0xff) / 255.0;
  gint offset[GST_VIDEO_MAX_COMPONENTS], scale[GST_VIDEO_MAX_COMPONENTS];
  gdouble kr, kb, y;

  /* opaque where a format has alpha (the composition's BGRA canvas) */
  colour->value[3] = 255;
  if (GST_VIDEO_INFO_IS_RGB (info)) {
    colour->value[0] = to_byte (r * 255);
    colour->value[1] = to_byte (g * 255);
    colour->value[2] = to_byte (b * 255);
    return;
  }
  /* YUV and GRAY: GRAY8 has only the first component, the luma. */
  if (!gst_video_color_matrix_get_Kr_Kb (info->colorimetry.matrix, &kr, &kb)) {
    kr = 0.299;
    kb = 0.114;
  }
  gst_video_color_range_offsets (info->colorimetry.range, info->finfo, offset, scale);
  y = kr * r + (1 - kr - kb) * g + kb * b;
  colour->value[0] = to_byte (offset[0] + scale[0] * y);
  colour->value[1] = to_byte (offset[1] + scale[1] * (b - y) / (2 * (1 - kb)));
  colour->value[2] = to_byte (offset[2] + scale[2] * (r - y) / (2 * (1 - kr)));
}

/* [a, b) at a subsampling of @sub (log2): every sample the range touches. */
static void
subsample_range (gint a, gint b, guint sub, gint *sa, gint *sb)
{
  *sa = a >> sub;
  *sb = (b + (1 << sub) - 1) >> sub;
}

void
mcvt_draw_fill (GstVideoFrame *frame, const McvtDrawColour *colour,
    gint x0, gint y0, gint x1, gint y1)
{
  const GstVideoFormatInfo *finfo = frame->info.finfo;

  x0 = MAX (x0, 0);
  y0 = MAX (y0, 0);
  x1 = MIN (x1, GST_VIDEO_FRAME_WIDTH (frame));
  y1 = MIN (y1, GST_VIDEO_FRAME_HEIGHT (frame));
  if (x1 <= x0 || y1 <= y0)
    return;
  /* Component by component: each knows its plane, offset, pixel stride
   * and subsampling, so one loop serves RGB, BGR, RGBx, BGRx, I420, NV12,
   * YUY2 and UYVY (chroma once per pair of pixels) and GRAY8 (luma only). */
  for (guint c = 0; c < GST_VIDEO_FRAME_N_COMPONENTS (frame); c++) {
    guint8 *data = GST_VIDEO_FRAME_COMP_DATA (frame, c);
    gint stride = GST_VIDEO_FRAME_COMP_STRIDE (frame, c);
    gint pstride = GST_VIDEO_FRAME_COMP_PSTRIDE (frame, c);
    gint cx0, cx1, cy0, cy1;

    subsample_range (x0, x1, GST_VIDEO_FORMAT_INFO_W_SUB (finfo, c), &cx0, &cx1);
    subsample_range (y0, y1, GST_VIDEO_FORMAT_INFO_H_SUB (finfo, c), &cy0, &cy1);
    for (gint row = cy0; row < cy1; row++) {
      guint8 *p = data + (gsize) row * stride + (gsize) cx0 * pstride;
      for (gint col = cx0; col < cx1; col++, p += pstride)
        *p = colour->value[c];
    }
  }
}

/* A horizontal (@horizontal) or vertical line from @a to @b along the
 * axis, @width thick from @across, in the pattern of @style. */
static void
draw_line (GstVideoFrame *frame, const McvtDrawColour *colour, gboolean horizontal,
    gint a, gint b, gint across, gint width, McvtLineStyle style)
{
  gint on = b - a, off = 0;

  if (style == MCVT_LINE_DASHED) {
    on = 4 * width + 4;
    off = 2 * width + 2;
  } else if (style == MCVT_LINE_DOTTED) {
    on = width;
    off = 2 * width;
  }
  for (gint t = a; t < b; t += on + off) {
    gint end = MIN (t + on, b);
    if (horizontal)
      mcvt_draw_fill (frame, colour, t, across, end, across + width);
    else
      mcvt_draw_fill (frame, colour, across, t, across + width, end);
  }
}

void
mcvt_draw_box (GstVideoFrame *frame, const McvtDrawColour *colour,
    const GstMcvtBox *box, gint line_width, McvtLineStyle style)
{
  gint x0, y0, x1, y1, lw;

  if (!isfinite (box->x) || !isfinite (box->y) || !isfinite (box->width)
      || !isfinite (box->height) || box->width <= 0 || box->height <= 0)
    return;
  /* Corners clamped well outside the frame: fill clips the rest, and the
   * numbers stay far from integer overflow. */
  x0 = (gint) CLAMP (round (box->x), -1, G_MAXINT / 4);
  y0 = (gint) CLAMP (round (box->y), -1, G_MAXINT / 4);
  x1 = (gint) CLAMP (round (box->x + box->width), -1, G_MAXINT / 4);
  y1 = (gint) CLAMP (round (box->y + box->height), -1, G_MAXINT / 4);
  lw = MAX (1, MIN (line_width, MIN (x1 - x0, y1 - y0)));
  draw_line (frame, colour, TRUE, x0, x1, y0, lw, style);
  draw_line (frame, colour, TRUE, x0, x1, y1 - lw, lw, style);
  draw_line (frame, colour, FALSE, y0, y1, x0, lw, style);
  draw_line (frame, colour, FALSE, y0, y1, x1 - lw, lw, style);
}

void
mcvt_draw_grey_levels (McvtDrawColour levels[256], const GstVideoInfo *info)
{
  for (guint v = 0; v < 256; v++)
    mcvt_draw_colour (&levels[v], info, v * 0x010101u);
}

/* The first of @size output pixels whose nearest map sample (floor of
 * pixel x map / size) is @i. */
static gint
first_pixel (gint i, gint size, gint map_size)
{
  return (gint) (((gint64) i * size + map_size - 1) / map_size);
}

void
mcvt_draw_map (GstVideoFrame *frame, const McvtDrawColour levels[256], gint x0, gint y0,
    gint width, gint height, const gfloat *map, gint map_width, gint map_height)
{
  /* One rectangle per map sample (the pixels that sample is nearest to),
   * so chroma is written once per block, as for any fill. */
  for (gint r = 0; r < map_height; r++) {
    gint top = y0 + first_pixel (r, height, map_height);
    gint bottom = y0 + first_pixel (r + 1, height, map_height);

    for (gint c = 0; c < map_width; c++) {
      gfloat v = map[(gsize) r * map_width + c];
      gint level = isfinite (v) ? (gint) CLAMP (lroundf (v * 255.f), 0, 255) : 0;

      mcvt_draw_fill (frame, &levels[level], x0 + first_pixel (c, width, map_width), top,
          x0 + first_pixel (c + 1, width, map_width), bottom);
    }
  }
}

void
mcvt_draw_text (GstVideoFrame *frame, const McvtDrawColour *colour,
    gint x, gint y, gint scale, const gchar *text)
{
  for (; *text; text++, x += (MCVT_FONT_WIDTH + 1) * scale) {
    if (x >= GST_VIDEO_FRAME_WIDTH (frame))
      return;
    for (gint row = 0; row < MCVT_FONT_HEIGHT; row++)
      for (gint col = 0; col < MCVT_FONT_WIDTH; col++)
        if (mcvt_font_pixel (*text, col, row))
          mcvt_draw_fill (frame, colour, x + col * scale, y + row * scale,
              x + (col + 1) * scale, y + (row + 1) * scale);
  }
}
