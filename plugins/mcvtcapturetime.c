/* Capture times in UTC on buffers (mcvtcapturetime.h). */
#include "mcvtcapturetime.h"

GstCaps *
mcvt_capture_time_caps (void)
{
  static GstStaticCaps caps = GST_STATIC_CAPS ("timestamp/x-unix");

  return gst_static_caps_get (&caps);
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
