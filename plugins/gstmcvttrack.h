/* mcvttrack: one MCVT track over a video stream (docs/plugins.md). */
#ifndef GST_MCVT_TRACK_H
#define GST_MCVT_TRACK_H

#include <gst/video/gstvideofilter.h>

#include "gstmcvtmeta.h"
#include "mcvt.h"
#include "mcvtprops.h"
#include "mcvtstate.h"

G_BEGIN_DECLS

#define GST_TYPE_MCVT_TRACK (gst_mcvt_track_get_type ())
G_DECLARE_FINAL_TYPE (GstMcvtTrack, gst_mcvt_track, GST, MCVT_TRACK, GstVideoFilter)

struct _GstMcvtTrack {
  GstVideoFilter parent;

  /* Properties and the pending init: under the object lock. */
  McvtTrackProps props;         /* init-box, track-id, cues, colornames-location, init-roi-* */
  guint lost_after;
  gboolean lost_roi;
  gdouble gate[3];              /* ISLR gate thresholds g1, g2, g3 (dB) */
  gboolean response_map;        /* attach GstMcvtResponseMeta */

  /* Streaming state: the streaming thread, or start/stop. */
  McvtTracker *tracker;
  gboolean tracking;
  gint track_width, track_height;  /* the frame size the track runs on */
  GstMcvtBox last_box;
  guint64 frame;
  McvtStateRun state_run;
  GstMcvtState posted_state;       /* as of the last mcvt-state message (since start or flush) */
};

GST_ELEMENT_REGISTER_DECLARE (mcvttrack);

G_END_DECLS

#endif
