/* mcvtklvenc: each video frame's track as a KLV buffer (ST 0601 with ST
 * 0903 VMTI, and the project's local set) for mpegtsmux. */
#ifndef GST_MCVT_KLV_ENC_H
#define GST_MCVT_KLV_ENC_H

#include <gst/base/gstbasetransform.h>

G_BEGIN_DECLS

#define GST_TYPE_MCVT_KLV_ENC (gst_mcvt_klv_enc_get_type ())
G_DECLARE_FINAL_TYPE (GstMcvtKlvEnc, gst_mcvt_klv_enc, GST, MCVT_KLV_ENC, GstBaseTransform)

struct _GstMcvtKlvEnc {
  GstBaseTransform parent;

  /* The streaming thread's. */
  gint width, height;        /* of the video frames, from the caps */
  guint64 frame;             /* the next frame's number: buffers since start or flush */
  GByteArray *bytes;         /* the packets being written */
};

GST_ELEMENT_REGISTER_DECLARE (mcvtklvenc);

G_END_DECLS

#endif
