/* mcvtverify: the Siamese verifier of MCVT on its own branch (docs/architecture.md). */
#ifndef GST_MCVT_VERIFY_H
#define GST_MCVT_VERIFY_H

#include <gst/video/gstvideofilter.h>

#include "mcvtcontext.h"

G_BEGIN_DECLS

#define GST_TYPE_MCVT_VERIFY (gst_mcvt_verify_get_type ())
G_DECLARE_FINAL_TYPE (GstMcvtVerify, gst_mcvt_verify, GST, MCVT_VERIFY, GstVideoFilter)

struct _GstMcvtVerify {
  GstVideoFilter parent;

  /* Properties and counters: under the object lock. */
  gchar *backbone_location;
  gchar *head_location;
  gint dnn_threads;
  guint64 verifications;

  /* Streaming state: the branch's thread, or start/stop. */
  McvtVerifier *verifier;
  GstMcvtContext *ctx;          /* the context of the last buffer (a reference) */
  gboolean has_target;
  guint target_epoch;           /* the track the target was taken for */
};

GST_ELEMENT_REGISTER_DECLARE (mcvtverify);

G_END_DECLS

#endif
