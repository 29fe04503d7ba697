/* Which frame of a stream a buffer is, from its timestamp. */
#ifndef MCVT_FRAME_CLOCK_H
#define MCVT_FRAME_CLOCK_H

#include <gst/gst.h>

G_BEGIN_DECLS

/* Counts frames by PTS at a fixed frame rate: frame n is the one whose PTS
 * is about anchor + (n - anchor frame) / rate, so a frame an element
 * upstream dropped (a corrupt JPEG that jpegdec could not decode) leaves a
 * gap instead of shifting every later frame by one. The anchor is the first
 * buffer, and the first after each change of rate (the caps changed): the
 * frames before were counted at their own rate. Without a frame rate (0/1,
 * variable) or a PTS, frames are counted one per buffer. */
typedef struct {
  gint fps_n, fps_d;        /* 0/1: none, count buffers */
  GstClockTime anchor_pts;  /* of frame anchor_frame; NONE until the first buffer at this rate */
  guint64 anchor_frame;
  guint64 next;             /* the frame the next buffer is when counted */
} McvtFrameClock;

/* No rate, no frame seen. */
void mcvt_frame_clock_init (McvtFrameClock *clock);

/* The stream's frame rate (from the caps); a rate of 0 or less: none. A
 * rate other than the clock's counts on from the next buffer. */
void mcvt_frame_clock_set_rate (McvtFrameClock *clock, gint fps_n, gint fps_d);

/* The frame a buffer of @pts is: by its PTS when both a rate and a PTS are
 * known and the PTS is not before frame 0's, else the next in count. The
 * frame after it is the next one counted. */
guint64 mcvt_frame_clock_frame (McvtFrameClock *clock, GstClockTime pts);

/* The PTS frame @frame has at the clock's rate, or GST_CLOCK_TIME_NONE
 * without a rate, before the first buffer at it, or for a frame before
 * that buffer's. */
GstClockTime mcvt_frame_clock_pts (const McvtFrameClock *clock, guint64 frame);

G_END_DECLS

#endif
