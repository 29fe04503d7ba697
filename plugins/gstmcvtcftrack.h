/* mcvtcftrack: the correlation filters stage of MCVT (docs/architecture.md). */
#ifndef GST_MCVT_CF_TRACK_H
#define GST_MCVT_CF_TRACK_H

#include <gst/video/gstvideofilter.h>

G_BEGIN_DECLS

#define GST_TYPE_MCVT_CF_TRACK (gst_mcvt_cf_track_get_type ())
G_DECLARE_FINAL_TYPE (GstMcvtCfTrack, gst_mcvt_cf_track, GST, MCVT_CF_TRACK, GstVideoFilter)

struct _GstMcvtCfTrack {
  GstVideoFilter parent;
};

GST_ELEMENT_REGISTER_DECLARE (mcvtcftrack);

G_END_DECLS

#endif
