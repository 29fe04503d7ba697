/* mcvtoverlay: draws the tracks a buffer's metas describe into the frame. */
#ifndef GST_MCVT_OVERLAY_H
#define GST_MCVT_OVERLAY_H

#include <gst/video/gstvideofilter.h>

#include "mcvtdraw.h"

G_BEGIN_DECLS

#define GST_TYPE_MCVT_OVERLAY (gst_mcvt_overlay_get_type ())
G_DECLARE_FINAL_TYPE (GstMcvtOverlay, gst_mcvt_overlay, GST, MCVT_OVERLAY, GstVideoFilter)

struct _GstMcvtOverlay {
  GstVideoFilter parent;

  /* Properties: under the object lock. */
  guint line_width;
  gboolean show_text;
  guint text_size;
  guint text_color;
  guint roi_color;
  gboolean show_response;
  guint response_size;

  /* The fixed colours in the negotiated format (set_info), so that frames
   * do not convert them again, and in the composition's BGRA canvas. */
  McvtDrawPalette frame_palette, canvas_palette;
  GstVideoInfo canvas_info;
  /* Downstream takes GstVideoOverlayCompositionMeta (asked in set_info):
   * the drawing goes into a canvas attached to the frame, not the frame. */
  gboolean compose;
};

GST_ELEMENT_REGISTER_DECLARE (mcvtoverlay);

G_END_DECLS

#endif
