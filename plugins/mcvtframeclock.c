/* Which frame of a stream a buffer is, from its timestamp (mcvtframeclock.h). */
#include "mcvtframeclock.h"

void
mcvt_frame_clock_init (McvtFrameClock *clock)
{
  clock->fps_n = 0;
  clock->fps_d = 1;
  clock->anchor_pts = GST_CLOCK_TIME_NONE;
  clock->anchor_frame = 0;
  clock->next = 0;
}

void
mcvt_frame_clock_set_rate (McvtFrameClock *clock, gint fps_n, gint fps_d)
{
  gboolean valid = fps_n > 0 && fps_d > 0;
  gint n = valid ? fps_n : 0, d = valid ? fps_d : 1;

  /* The frames so far were counted at the old rate: the new one counts
   * from the next buffer on, which becomes the next frame in count. */
  if ((gint64) n * clock->fps_d != (gint64) clock->fps_n * d)
    clock->anchor_pts = GST_CLOCK_TIME_NONE;
  clock->fps_n = n;
  clock->fps_d = d;
}

guint64
mcvt_frame_clock_frame (McvtFrameClock *clock, GstClockTime pts)
{
  guint64 frame = clock->next;

  if (clock->fps_n > 0 && GST_CLOCK_TIME_IS_VALID (pts)) {
    if (!GST_CLOCK_TIME_IS_VALID (clock->anchor_pts)) {
      clock->anchor_pts = pts;
      clock->anchor_frame = clock->next;
    }
    if (pts >= clock->anchor_pts)
      /* rounded: timestamps made from rounded durations drift by a
       * nanosecond or two */
      frame = clock->anchor_frame + gst_util_uint64_scale_round (pts - clock->anchor_pts,
          clock->fps_n, (guint64) clock->fps_d * GST_SECOND);
  }
  clock->next = frame + 1;
  return frame;
}

GstClockTime
mcvt_frame_clock_pts (const McvtFrameClock *clock, guint64 frame)
{
  if (clock->fps_n <= 0 || !GST_CLOCK_TIME_IS_VALID (clock->anchor_pts)
      || frame < clock->anchor_frame)
    return GST_CLOCK_TIME_NONE;
  return clock->anchor_pts + gst_util_uint64_scale_round (frame - clock->anchor_frame,
      (guint64) clock->fps_d * GST_SECOND, clock->fps_n);
}
