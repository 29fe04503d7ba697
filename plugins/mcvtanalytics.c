/* GstAnalytics object-detection and tracking mtds from a frame's track. */
#include "mcvtanalytics.h"

gboolean
mcvt_analytics_add (GstBuffer *buffer, const GstVideoRegionOfInterestMeta *roi,
    const GstMcvtMeta *meta, GstClockTime *first_seen)
{
  GstAnalyticsRelationMeta *relations;
  GstAnalyticsODMtd od;
  GstAnalyticsTrackingMtd track;

  if (meta->initialised)
    *first_seen = GST_BUFFER_PTS (buffer);
  if (!roi)
    return TRUE;
  /* One relation meta per buffer: a detector's upstream gets ours beside its own. */
  relations = gst_buffer_get_analytics_relation_meta (buffer);
  if (!relations)
    relations = gst_buffer_add_analytics_relation_meta (buffer);
  if (!relations
      || !gst_analytics_relation_meta_add_od_mtd (relations, roi->roi_type, (gint) roi->x,
          (gint) roi->y, (gint) roi->w, (gint) roi->h, (gfloat) meta->confidence, &od)
      || !gst_analytics_relation_meta_add_tracking_mtd (relations, meta->track_id,
          *first_seen, &track)
      || !gst_analytics_tracking_mtd_update_last_seen (&track, GST_BUFFER_PTS (buffer)))
    return FALSE;
  if (meta->state == GST_MCVT_STATE_LOST && !gst_analytics_tracking_mtd_set_lost (&track))
    return FALSE;
  return gst_analytics_relation_meta_set_relation (relations,
      GST_ANALYTICS_REL_TYPE_RELATE_TO, od.id, track.id);
}
