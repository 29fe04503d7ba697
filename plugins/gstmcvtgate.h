/* mcvtgate: the ISLR gate stage of MCVT (docs/architecture.md). */
#ifndef GST_MCVT_GATE_H
#define GST_MCVT_GATE_H

#include <gst/video/gstvideofilter.h>

G_BEGIN_DECLS

#define GST_TYPE_MCVT_GATE (gst_mcvt_gate_get_type ())
G_DECLARE_FINAL_TYPE (GstMcvtGate, gst_mcvt_gate, GST, MCVT_GATE, GstVideoFilter)

struct _GstMcvtGate {
  GstVideoFilter parent;

  gdouble gate[3];              /* g1, g2, g3 (dB), under the object lock */
};

GST_ELEMENT_REGISTER_DECLARE (mcvtgate);

G_END_DECLS

#endif
