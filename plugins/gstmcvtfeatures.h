/* mcvtfeatures: the first MCVT stage; owns the track's context. */
#ifndef GST_MCVT_FEATURES_H
#define GST_MCVT_FEATURES_H

#include <gst/video/gstvideofilter.h>

#include "mcvtcontext.h"
#include "mcvtprops.h"

G_BEGIN_DECLS

#define GST_TYPE_MCVT_FEATURES (gst_mcvt_features_get_type ())
G_DECLARE_FINAL_TYPE (GstMcvtFeatures, gst_mcvt_features, GST, MCVT_FEATURES, GstVideoFilter)

struct _GstMcvtFeatures {
  GstVideoFilter parent;

  /* Properties and the pending init: under the object lock. */
  McvtTrackProps props;         /* init-box, track-id, cues, colornames-location, init-roi-* */
  gdouble tau1, tau2, hidden_score;
  guint lost_check_interval;
  guint network_interval;

  /* Streaming state: the streaming thread, or start/stop. */
  GstMcvtContext *ctx;
  gboolean tracking;
  gint track_width, track_height;
  guint64 frame;
};

GST_ELEMENT_REGISTER_DECLARE (mcvtfeatures);

G_END_DECLS

#endif
