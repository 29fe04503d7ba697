/* mcvtfusion: the fusion stage of MCVT (docs/architecture.md). */
#ifndef GST_MCVT_FUSION_H
#define GST_MCVT_FUSION_H

#include <gst/video/gstvideofilter.h>

G_BEGIN_DECLS

#define GST_TYPE_MCVT_FUSION (gst_mcvt_fusion_get_type ())
G_DECLARE_FINAL_TYPE (GstMcvtFusion, gst_mcvt_fusion, GST, MCVT_FUSION, GstVideoFilter)

struct _GstMcvtFusion {
  GstVideoFilter parent;

  gboolean response_map;        /* property, under the object lock */
};

GST_ELEMENT_REGISTER_DECLARE (mcvtfusion);

G_END_DECLS

#endif
