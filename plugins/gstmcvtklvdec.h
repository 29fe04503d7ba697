/* mcvtklvdec: the KLV mcvtklvenc writes, back onto the video frames it
 * belongs to as GstMcvtMeta and region-of-interest meta (the ground's end). */
#ifndef GST_MCVT_KLV_DEC_H
#define GST_MCVT_KLV_DEC_H

#include <gst/gst.h>

#include "mcvtklvcodec.h"

G_BEGIN_DECLS

#define GST_TYPE_MCVT_KLV_DEC (gst_mcvt_klv_dec_get_type ())
G_DECLARE_FINAL_TYPE (GstMcvtKlvDec, gst_mcvt_klv_dec, GST, MCVT_KLV_DEC, GstElement)

/* One decoded KLV buffer, waiting for its frame. */
typedef struct {
  GstClockTime pts;
  McvtKlvFrame frame;
} GstMcvtKlvDecEntry;

struct _GstMcvtKlvDec {
  GstElement parent;

  GstPad *video_sink, *klv_sink, *srcpad;

  /* Properties: under the object lock. */
  guint timeout_ms;

  /* Under @lock, shared by the two sink pads' threads. */
  GMutex lock;
  GCond cond;
  GQueue pending;            /* of GstMcvtKlvDecEntry, in arrival (PTS) order */
  gboolean video_flushing;   /* wakes a frame waiting for its KLV */
  gboolean klv_eos;          /* no more KLV: nothing to wait for */
  gboolean klv_stalled;      /* a frame waited in vain: the next ones do not wait until KLV comes */
  guint warnings;            /* bad KLV buffers warned about so far */
  guint64 matched, unmatched;

  /* The video pad's thread. */
  gint width, height;
};

GST_ELEMENT_REGISTER_DECLARE (mcvtklvdec);

G_END_DECLS

#endif
