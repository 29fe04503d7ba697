/* Which frame of a stream a buffer is, from its timestamp (mcvtframeclock.h). */
#include "mcvtframeclock.h"

void
mcvt_frame_clock_init (McvtFrameClock *clock)
{
  clock->fps_n = 0;
  clock->fps_d = 1;
  clock->first_pts = GST_CLOCK_TIME_NONE;
  clock->next = 0;
}

void
mcvt_frame_clock_set_rate (McvtFrameClock *clock, gint fps_n, gint fps_d)
{
  gboolean valid = fps_n > 0 && fps_d > 0;

  clock->fps_n = valid ? fps_n : 0;
  clock->fps_d = valid ? fps_d : 1;
}

guint64
mcvt_frame_clock_frame (McvtFrameClock *clock, GstClockTime pts)
{
  guint64 frame = clock->next;

  if (clock->fps_n > 0 && GST_CLOCK_TIME_IS_VALID (pts)) {
    if (!GST_CLOCK_TIME_IS_VALID (clock->first_pts))
      clock->first_pts = pts;
    if (pts >= clock->first_pts)
      /* rounded: timestamps made from rounded durations drift by a
       * nanosecond or two */
      frame = gst_util_uint64_scale_round (pts - clock->first_pts, clock->fps_n,
          (guint64) clock->fps_d * GST_SECOND);
  }
  clock->next = frame + 1;
  return frame;
}

GstClockTime
mcvt_frame_clock_pts (const McvtFrameClock *clock, guint64 frame)
{
  if (clock->fps_n <= 0 || !GST_CLOCK_TIME_IS_VALID (clock->first_pts))
    return GST_CLOCK_TIME_NONE;
  return clock->first_pts + gst_util_uint64_scale_round (frame,
      (guint64) clock->fps_d * GST_SECOND, clock->fps_n);
}
