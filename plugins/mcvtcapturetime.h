/* When a frame was captured, in UTC: the time stamp the KLV carries (ST
 * 0601 tag 2), which the ground measures its latency against and names a
 * frame by when it selects a target (docs/ground-station.md). On a buffer
 * it is a GstReferenceTimestampMeta of caps "timestamp/x-unix", so that it
 * is computed once, by the first element that needs it, and read the same
 * everywhere after. */
#ifndef MCVT_CAPTURE_TIME_H
#define MCVT_CAPTURE_TIME_H

#include <gst/gst.h>

G_BEGIN_DECLS

/* "timestamp/x-unix": nanoseconds since 1970-01-01 UTC (owned by the
 * function, never freed). */
GstCaps *mcvt_capture_time_caps (void);

/* The capture time of @buffer in microseconds since 1970 UTC, from its
 * timestamp/x-unix reference meta. FALSE when it has none. */
gboolean mcvt_capture_time_get (GstBuffer *buffer, guint64 *us);

/* The capture time of a frame of running time @running_time passing
 * @element now: for a live source the pipeline clock's time of the frame
 * (base time + running time) carried over to the wall clock; when that
 * lies ahead of the clock (a file played faster than real time) or there
 * is no clock or no running time, the wall clock now. */
guint64 mcvt_capture_time_estimate (GstElement *element, GstClockTime running_time);

/* The capture time of @buffer: its meta's, else estimated and attached
 * (@buffer must then be writable; *@buffer may be replaced by a writable
 * copy). @segment gives the running time of its PTS. */
guint64 mcvt_capture_time_ensure (GstElement *element, const GstSegment *segment,
    GstBuffer **buffer);

G_END_DECLS

#endif
