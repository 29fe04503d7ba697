/* The track of one frame as KLV (SMPTE 336M): what mcvtklvenc writes and
 * mcvtklvdec reads, without GStreamer's elements (docs/ground-station.md).
 *
 * A frame's KLV is two packets, one after the other:
 *
 * - a MISB ST 0601 UAS Datalink local set: precision time stamp (tag 2),
 *   ST 0601 version (tag 65), a MISB ST 0903 VMTI local set (tag 74) with
 *   the frame number, the frame size and, when there is a box, one VTarget
 *   (its centroid, bounding box corners and confidence level), and the
 *   checksum (tag 1);
 * - when the frame has a track, the project's own local set (an
 *   experimental, unregistered key): what ST 0903 has no field for, the
 *   MCVT state, and the box and confidence at full precision.
 *
 * A receiver that knows only ST 0601 / 0903 reads the first and skips the
 * second (an unknown key). */
#ifndef MCVT_KLV_CODEC_H
#define MCVT_KLV_CODEC_H

#include "gstmcvtmeta.h"

G_BEGIN_DECLS

/* The 16-byte universal keys of the two packets. */
extern const guint8 mcvt_klv_st0601_key[16];
extern const guint8 mcvt_klv_mcvt_key[16];

/* The values written in ST 0601's tag 65 and ST 0903's tag 4. */
#define MCVT_KLV_ST0601_VERSION 17
#define MCVT_KLV_ST0903_VERSION 5

/* The project local set's flags (its tag 6). */
typedef enum {
  MCVT_KLV_FLAG_INITIALISED = 1 << 0,
  MCVT_KLV_FLAG_GATE_PASSED = 1 << 1,
  MCVT_KLV_FLAG_VERIFIED = 1 << 2,
  MCVT_KLV_FLAG_CORRECTED = 1 << 3,
} McvtKlvFlags;

/* One frame's metadata, both ways. */
typedef struct {
  guint64 timestamp_us;   /* ST 0601 tag 2: capture time, microseconds since 1970 (UTC) */
  guint64 frame_number;   /* ST 0903 tag 7 */
  guint width, height;    /* ST 0903 tags 8, 9; 0: unknown (no VTarget then) */

  /* ST 0903's VTarget: the box in whole pixels. */
  gboolean has_target;
  guint target_id;        /* the VTarget's id: the track id */
  GstMcvtBox target_box;  /* from the corner pixel numbers: x, y of the top-left pixel, w, h in pixels */
  guint confidence_level; /* tag 5: 0..100 */

  /* The project's local set. */
  gboolean has_track;
  guint track_id;
  GstMcvtState state;
  gdouble confidence;
  GstMcvtBox box;         /* as GstMcvtMeta carries it (doubles) */
  McvtKlvFlags flags;
} McvtKlvFrame;

/* Zeroes @frame: no target, no track. */
void mcvt_klv_frame_init (McvtKlvFrame *frame);

/* Fills @frame's track fields and VTarget from @meta (the VTarget only when
 * the frame size is set and some of the box is inside the frame). */
void mcvt_klv_frame_set_meta (McvtKlvFrame *frame, const GstMcvtMeta *meta);

/* Appends @frame's packets to @out. */
void mcvt_klv_write (const McvtKlvFrame *frame, GByteArray *out);

/* Reads the packets in @data (@size bytes) into @frame: an ST 0601 packet
 * and, optionally, the project's; packets of other keys are skipped, and
 * so are unknown tags. FALSE, with the reason in @error (free it with
 * g_free), on a truncated packet, a length past its end, a wrong checksum,
 * an ST 0601 packet without its time stamp, or no ST 0601 packet at all;
 * @frame is then undefined. */
gboolean mcvt_klv_read (const guint8 *data, gsize size, McvtKlvFrame *frame, gchar **error);

/* The pixel number of ST 0903 (1 is the top-left pixel, numbered row by
 * row) of column @col and row @row, both from 0, in a frame @width wide. */
guint64 mcvt_klv_pixel_number (guint col, guint row, guint width);

/* The ST 0601 checksum of @size bytes: a 16-bit sum with the even bytes
 * (from 0) as high bytes and the odd ones as low bytes. */
guint16 mcvt_klv_checksum (const guint8 *data, gsize size);

G_END_DECLS

#endif
