/* The GstAnalytics metas of a tracked frame (GStreamer >= 1.24). Built only
 * with the analytics option (docs/plugins.md); without it, nothing here is
 * compiled or called. */
#ifndef MCVT_ANALYTICS_H
#define MCVT_ANALYTICS_H

#include <gst/analytics/analytics.h>

#include "gstmcvtmeta.h"

G_BEGIN_DECLS

/* Adds to the writable @buffer's GstAnalyticsRelationMeta (a new one when
 * it has none, else the first, e.g. a detector's) @meta's track as two
 * mtds: an object-detection mtd with the box and the type of @roi, the ROI
 * mirror of @meta (gst_mcvt_meta_add_roi()), and @meta's confidence as its
 * location confidence level; and a tracking mtd with @meta's track id,
 * first seen at *@first_seen, last seen at the buffer's PTS and lost when
 * @meta's state is. The detection relates to the track
 * (GST_ANALYTICS_REL_TYPE_RELATE_TO, detection to track).
 * *@first_seen is the track's (McvtStateRun): it becomes the buffer's PTS
 * when the track (re)starts on it (@meta's initialised). Nothing is added
 * when @roi is NULL (the box is outside the frame). FALSE when the relation meta
 * refused an mtd or the relation. */
gboolean mcvt_analytics_add (GstBuffer *buffer, const GstVideoRegionOfInterestMeta *roi,
    const GstMcvtMeta *meta, GstClockTime *first_seen);

G_END_DECLS

#endif
