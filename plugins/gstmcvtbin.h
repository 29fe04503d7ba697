/* mcvtbin: the MCVT stage elements, the tee and the verifier's branch in one bin. */
#ifndef GST_MCVT_BIN_H
#define GST_MCVT_BIN_H

#include <gst/gst.h>

G_BEGIN_DECLS

#define GST_TYPE_MCVT_BIN (gst_mcvt_bin_get_type ())
G_DECLARE_FINAL_TYPE (GstMcvtBin, gst_mcvt_bin, GST, MCVT_BIN, GstBin)

/* The children whose properties the bin shows as its own. */
typedef enum {
  GST_MCVT_BIN_FEATURES,
  GST_MCVT_BIN_FUSION,
  GST_MCVT_BIN_GATE,
  GST_MCVT_BIN_VERIFY,
  GST_MCVT_BIN_UPDATE,
  GST_MCVT_BIN_N_PROXIED,
} GstMcvtBinChild;

struct _GstMcvtBin {
  GstBin parent;

  GstElement *proxied[GST_MCVT_BIN_N_PROXIED];  /* owned by the bin */
  GstElement *verify_sink;  /* the verifier branch's fakesink, kept PLAYING (owned by the bin) */
  const gchar *missing;     /* a child's factory that is not installed (the bin cannot start), or NULL */
};

GST_ELEMENT_REGISTER_DECLARE (mcvtbin);

G_END_DECLS

#endif
