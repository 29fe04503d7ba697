/* mcvtupdate: the model-update stage of MCVT, after the tee (docs/architecture.md). */
#ifndef GST_MCVT_UPDATE_H
#define GST_MCVT_UPDATE_H

#include <gst/video/gstvideofilter.h>

#include "gstmcvtmeta.h"
#include "mcvtcontext.h"
#include "mcvtstate.h"

G_BEGIN_DECLS

/* Whether the stage waits for the verifier's verdicts. */
typedef enum {
  GST_MCVT_UPDATE_MODE_AUTO,    /* async when the pipeline is live, sync otherwise */
  GST_MCVT_UPDATE_MODE_SYNC,    /* wait for each verdict: the library's boxes, bit for bit */
  GST_MCVT_UPDATE_MODE_ASYNC,   /* never wait; apply verdicts when they come */
} GstMcvtUpdateMode;

GType gst_mcvt_update_mode_get_type (void);
#define GST_TYPE_MCVT_UPDATE_MODE (gst_mcvt_update_mode_get_type ())

#define GST_TYPE_MCVT_UPDATE (gst_mcvt_update_get_type ())
G_DECLARE_FINAL_TYPE (GstMcvtUpdate, gst_mcvt_update, GST, MCVT_UPDATE, GstVideoFilter)

struct _GstMcvtUpdate {
  GstVideoFilter parent;

  /* Properties, the resolved mode and the counters: under the object lock. */
  GstMcvtUpdateMode mode;
  guint verdict_timeout;        /* ms */
  guint lost_after;
  gboolean lost_roi;
  GstMcvtUpdateMode active_mode;  /* AUTO until the first frame resolves it */
  guint64 waits, verdicts, late_corrections;
  GstMcvtContext *ctx;          /* the last buffer's context (a reference), for wake-ups */

  /* Streaming state. */
  McvtStateRun state_run;
  GstMcvtState posted_state;
};

GST_ELEMENT_REGISTER_DECLARE (mcvtupdate);

G_END_DECLS

#endif
