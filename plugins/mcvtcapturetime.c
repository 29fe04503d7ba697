/* Capture times in UTC on buffers (mcvtcapturetime.h). */
#include "mcvtcapturetime.h"

/* One reference, taken on the first call and kept for the life of the
 * process: gst_static_caps_get returns a new reference on every call. */
GstCaps *
mcvt_capture_time_caps (void)
{
  static GstStaticCaps static_caps = GST_STATIC_CAPS ("timestamp/x-unix");
  static GstCaps *caps = NULL;

  if (g_once_init_enter (&caps)) {
    GstCaps *c = gst_static_caps_get (&static_caps);

    GST_MINI_OBJECT_FLAG_SET (c, GST_MINI_OBJECT_FLAG_MAY_BE_LEAKED);
    g_once_init_leave (&caps, c);
  }
  return caps;
}

gboolean
mcvt_capture_time_get (GstBuffer *buffer, guint64 *us)
{
  GstReferenceTimestampMeta *meta =
      gst_buffer_get_reference_timestamp_meta (buffer, mcvt_capture_time_caps ());

  if (!meta || !GST_CLOCK_TIME_IS_VALID (meta->timestamp))
    return FALSE;
  *us = meta->timestamp / GST_USECOND;
  return TRUE;
}

guint64
mcvt_capture_time_estimate (GstElement *element, GstClockTime running_time)
{
  gint64 wall = g_get_real_time ();
  GstClock *clock = gst_element_get_clock (element);
  GstClockTime now, captured;

  if (!clock || !GST_CLOCK_TIME_IS_VALID (running_time)) {
    g_clear_object (&clock);
    return wall;
  }
  now = gst_clock_get_time (clock);
  captured = gst_element_get_base_time (element) + running_time;
  gst_object_unref (clock);
  /* A frame ahead of the clock was not captured yet: a file read faster
   * than it plays; what it has of a capture time is now. */
  if (captured > now)
    return wall;
  return wall - (gint64) ((now - captured) / GST_USECOND);
}

guint64
mcvt_capture_time_ensure (GstElement *element, const GstSegment *segment, GstBuffer **buffer)
{
  guint64 us;

  if (mcvt_capture_time_get (*buffer, &us))
    return us;
  us = mcvt_capture_time_estimate (element,
      gst_segment_to_running_time (segment, GST_FORMAT_TIME, GST_BUFFER_PTS (*buffer)));
  *buffer = gst_buffer_make_writable (*buffer);
  gst_buffer_add_reference_timestamp_meta (*buffer, mcvt_capture_time_caps (),
      us * GST_USECOND, GST_CLOCK_TIME_NONE);
  return us;
}
