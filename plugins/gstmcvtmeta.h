/* GstMcvtMeta: the per-frame state of one MCVT track on a video buffer.
 *
 * mcvttrack attaches one to every frame it tracks (and a plain
 * GstVideoRegionOfInterestMeta with the same box, for elements that know
 * nothing of MCVT). Boxes are in the pixels of the buffer they are attached
 * to: the meta follows videoscale (boxes scaled) and is copied by elements
 * that copy metadata. Fields are plain values, so readers need no libmcvt.
 *
 * GstMcvtResponseMeta: a track's fused response map, small and centred,
 * attached beside it on request (the response-map properties). */
#ifndef GST_MCVT_META_H
#define GST_MCVT_META_H

#include <gst/gst.h>
#include <gst/video/video.h>

G_BEGIN_DECLS

/* The roi_type of the GstVideoRegionOfInterestMeta mcvttrack attaches. */
#define GST_MCVT_ROI_TYPE "mcvt"

/**
 * GstMcvtState:
 * @GST_MCVT_STATE_NOT_INITIALISED: no track: no init box yet, or it was rejected
 * @GST_MCVT_STATE_TRACKING: the ISLR gate passed (or the track started on this frame)
 * @GST_MCVT_STATE_DOUBTFUL: the gate failed and nothing confirmed the prediction
 * @GST_MCVT_STATE_VERIFIED: the gate failed, the Siamese verifier confirmed the prediction
 * @GST_MCVT_STATE_CORRECTED: the verifier rejected the prediction and a correction replaced it
 * @GST_MCVT_STATE_LOST: doubtful on lost-after frames in a row, or the verifier found the target hidden
 * @GST_MCVT_STATE_REACQUIRED: the first frame after lost that the gate or the verifier confirms
 *
 * Where a track stands on a frame.
 */
typedef enum {
  GST_MCVT_STATE_NOT_INITIALISED, /* no track: no init box yet, or it was rejected */
  GST_MCVT_STATE_TRACKING,        /* the ISLR gate passed (or the track started on this frame) */
  GST_MCVT_STATE_DOUBTFUL,        /* the gate failed and nothing confirmed the prediction */
  GST_MCVT_STATE_VERIFIED,        /* the gate failed, the Siamese verifier confirmed the prediction */
  GST_MCVT_STATE_CORRECTED,       /* the verifier rejected the prediction and a correction replaced it */
  GST_MCVT_STATE_LOST,            /* doubtful on lost-after frames in a row, or the verifier found the target hidden */
  GST_MCVT_STATE_REACQUIRED,      /* the first frame after lost that the gate or the verifier confirms */
} GstMcvtState;

GType gst_mcvt_state_get_type (void);
#define GST_TYPE_MCVT_STATE (gst_mcvt_state_get_type ())

/**
 * gst_mcvt_state_get_name:
 * @state: a #GstMcvtState
 *
 * Returns: (transfer none): the short name of @state ("tracking",
 * "not-initialised", ...), the enum's nick; "unknown" for a value that is
 * none of the enum's.
 */
const gchar *gst_mcvt_state_get_name (GstMcvtState state);

/**
 * GstMcvtCues:
 * @GST_MCVT_CUE_HOG: fHOG
 * @GST_MCVT_CUE_GRAY: grayscale
 * @GST_MCVT_CUE_CN: Color Names
 *
 * The library's cues as flags (the same bits as MCVT_CUE_BIT).
 */
typedef enum {
  GST_MCVT_CUE_HOG = 1 << 0,
  GST_MCVT_CUE_GRAY = 1 << 1,
  GST_MCVT_CUE_CN = 1 << 2,
} GstMcvtCues;

#define GST_MCVT_CUES_ALL (GST_MCVT_CUE_HOG | GST_MCVT_CUE_GRAY | GST_MCVT_CUE_CN)
#define GST_MCVT_N_CUES 3

GType gst_mcvt_cues_get_type (void);
#define GST_TYPE_MCVT_CUES (gst_mcvt_cues_get_type ())

/**
 * GstMcvtBox:
 * @x: left edge
 * @y: top edge
 * @width: width
 * @height: height
 *
 * A box in pixels: top-left corner and size.
 */
typedef struct {
  gdouble x, y, width, height;
} GstMcvtBox;

typedef struct _GstMcvtMeta GstMcvtMeta;

/**
 * GstMcvtMeta:
 * @meta: the parent #GstMeta
 * @track_id: the track's id (the element's track-id)
 * @frame: the buffers the tracker saw before this one since start or flush
 * @state: where the track stands on this frame
 * @confidence: 0..1, McvtResult.confidence: the network's probability, or
 *   without the network the logistic of the gate's margin
 * @initialised: the track was (re)initialised on this frame (@box is the init box)
 * @box: the output box
 * @predicted: the correlation filters' prediction, before any correction
 * @gate_passed: the ISLR gate's verdict
 * @cues: which entries of @islr and @peak are valid
 * @islr: the ISLR of each cue in dB, indexed hog, gray, cn; NaN when not valid
 * @peak: the response peak of each cue, indexed as @islr
 * @verified: the Siamese verifier scored the prediction
 * @corrected: and a correction replaced it
 * @verify_score: the verifier's score; NaN when not verified
 * @correct_score: the best correction's score; NaN when no correction was searched
 * @correction: the best correction candidate (the output when @corrected)
 *
 * The state of one track on one frame. Boxes are in the pixels of the
 * buffer the meta is attached to. Read it with gst_mcvt_buffer_get_meta().
 */
struct _GstMcvtMeta {
  GstMeta meta;

  guint track_id;
  guint64 frame;
  GstMcvtState state;
  gdouble confidence;
  gboolean initialised;

  GstMcvtBox box;
  GstMcvtBox predicted;

  gboolean gate_passed;
  GstMcvtCues cues;
  gdouble islr[GST_MCVT_N_CUES];
  gdouble peak[GST_MCVT_N_CUES];

  gboolean verified;
  gboolean corrected;
  gdouble verify_score;
  gdouble correct_score;
  GstMcvtBox correction;
};

/**
 * gst_mcvt_meta_api_get_type:
 *
 * Returns: the API type of #GstMcvtMeta (registered as "GstMcvtMetaAPI").
 */
GType gst_mcvt_meta_api_get_type (void);
#define GST_MCVT_META_API_TYPE (gst_mcvt_meta_api_get_type ())

/**
 * gst_mcvt_meta_get_info:
 *
 * Returns: (transfer none): the registration of #GstMcvtMeta.
 */
const GstMetaInfo *gst_mcvt_meta_get_info (void);
#define GST_MCVT_META_INFO (gst_mcvt_meta_get_info ())

/**
 * gst_buffer_add_mcvt_meta:
 * @buffer: a writable #GstBuffer
 *
 * Adds an empty #GstMcvtMeta (state not-initialised, NaN numbers, zero
 * boxes) to @buffer for the caller to fill.
 *
 * Returns: (transfer none): the meta, owned by @buffer.
 */
GstMcvtMeta *gst_buffer_add_mcvt_meta (GstBuffer *buffer);

/**
 * gst_buffer_add_mcvt_meta_from:
 * @buffer: a writable #GstBuffer
 * @src: the meta whose fields to copy
 *
 * Adds a #GstMcvtMeta with the fields of @src to @buffer.
 *
 * Returns: (transfer none): the meta, owned by @buffer.
 */
GstMcvtMeta *gst_buffer_add_mcvt_meta_from (GstBuffer *buffer, const GstMcvtMeta *src);

/**
 * gst_mcvt_meta_clear:
 * @meta: a #GstMcvtMeta
 *
 * Sets @meta's fields (all but the #GstMeta header) to the empty state of
 * gst_buffer_add_mcvt_meta(): for a meta filled before it is attached.
 */
void gst_mcvt_meta_clear (GstMcvtMeta *meta);

/**
 * gst_mcvt_buffer_get_meta:
 * @buffer: a #GstBuffer
 *
 * What gst_buffer_get_mcvt_meta() does, as a function: bindings (Python's
 * GstMcvt.buffer_get_meta()) cannot call a macro.
 *
 * Returns: (transfer none) (nullable): the first #GstMcvtMeta on @buffer,
 * owned by @buffer, or %NULL.
 */
GstMcvtMeta *gst_mcvt_buffer_get_meta (GstBuffer *buffer);

/* The first GstMcvtMeta on @buffer, or NULL. */
#define gst_buffer_get_mcvt_meta(b) \
  ((GstMcvtMeta *) gst_buffer_get_meta ((b), GST_MCVT_META_API_TYPE))

/* --------------------------------------------------- the response map */

/* The longest side of the map a GstMcvtResponseMeta carries. */
#define GST_MCVT_RESPONSE_MAX_SIDE 64

typedef struct _GstMcvtResponseMeta GstMcvtResponseMeta;

/**
 * GstMcvtResponseMeta:
 * @meta: the parent #GstMeta
 * @track_id: the track's id
 * @width: the map's width, 1..GST_MCVT_RESPONSE_MAX_SIDE
 * @height: the map's height, 1..GST_MCVT_RESPONSE_MAX_SIDE
 * @centre_x: the map column of zero displacement
 * @centre_y: the map row of zero displacement
 * @map: (array) (skip): @width x @height values, row-major, 0..1; owned by the meta
 *
 * One track's fused response map on a frame, for display (mcvtoverlay's
 * show-response): only attached when an element's response-map property
 * asks for it. The map is centred (zero displacement, where the target was
 * on the frame before, at (centre_x, centre_y), the target's move the
 * offset of the peak from there), reduced from the search patch's pixels by
 * an integer factor so that neither side exceeds GST_MCVT_RESPONSE_MAX_SIDE,
 * and rescaled to 0 (its minimum) .. 1 (its peak). A separate meta rather
 * than a field of GstMcvtMeta: that one is plain values, copied with
 * memcpy, and is attached by the last stage, while the map comes from
 * mcvtfusion, two stages earlier. It goes where GstMcvtMeta goes (same
 * tags): copied by copies and by videoscale (the map does not depend on the
 * frame size), dropped by crops and rotations.
 */
struct _GstMcvtResponseMeta {
  GstMeta meta;

  guint track_id;
  guint width, height;
  guint centre_x, centre_y;
  gfloat *map;
};

/**
 * gst_mcvt_response_meta_api_get_type:
 *
 * Returns: the API type of #GstMcvtResponseMeta (registered as
 * "GstMcvtResponseMetaAPI").
 */
GType gst_mcvt_response_meta_api_get_type (void);
#define GST_MCVT_RESPONSE_META_API_TYPE (gst_mcvt_response_meta_api_get_type ())

/**
 * gst_mcvt_response_meta_get_info:
 *
 * Returns: (transfer none): the registration of #GstMcvtResponseMeta.
 */
const GstMetaInfo *gst_mcvt_response_meta_get_info (void);
#define GST_MCVT_RESPONSE_META_INFO (gst_mcvt_response_meta_get_info ())

/**
 * gst_buffer_add_mcvt_response_meta:
 * @buffer: a writable #GstBuffer
 * @track_id: the track's id
 * @width: the map's width, 1..GST_MCVT_RESPONSE_MAX_SIDE
 * @height: the map's height, 1..GST_MCVT_RESPONSE_MAX_SIDE
 *
 * Adds a #GstMcvtResponseMeta for @track_id with a zeroed @width x @height
 * map to @buffer, for the caller to fill; the meta owns the map and frees
 * it with itself.
 *
 * Returns: (transfer none) (nullable): the meta, owned by @buffer; %NULL
 * when a size is out of range.
 */
GstMcvtResponseMeta *gst_buffer_add_mcvt_response_meta (GstBuffer *buffer, guint track_id,
    guint width, guint height);

/* The first GstMcvtResponseMeta on @buffer, or NULL. */
#define gst_buffer_get_mcvt_response_meta(b) \
  ((GstMcvtResponseMeta *) gst_buffer_get_meta ((b), GST_MCVT_RESPONSE_META_API_TYPE))

/* ------------------------------------------------------------ ROI mirror */

/* The name of the parameter structure of the ROI mirror. */
#define GST_MCVT_ROI_PARAMS "mcvt-track"

/**
 * gst_mcvt_meta_add_roi:
 * @buffer: a writable #GstBuffer
 * @meta: the #GstMcvtMeta to mirror
 * @width: the frame's width
 * @height: the frame's height
 *
 * Adds the #GstVideoRegionOfInterestMeta that mirrors @meta to @buffer:
 * roi_type GST_MCVT_ROI_TYPE, id = the track id, the box rounded to whole
 * pixels and clipped to @width x @height, and a parameter structure named
 * GST_MCVT_ROI_PARAMS with "state" (string, gst_mcvt_state_get_name()),
 * "confidence" (double, 0..1) and "lost" (boolean: the box is held, the
 * target not seen).
 *
 * Returns: (transfer none) (nullable): the ROI meta, owned by @buffer;
 * %NULL when nothing of the box is inside the frame.
 */
GstVideoRegionOfInterestMeta *gst_mcvt_meta_add_roi (GstBuffer *buffer,
    const GstMcvtMeta *meta, gint width, gint height);

/**
 * gst_mcvt_meta_roi_is_mirror:
 * @buffer: a #GstBuffer
 * @roi: a ROI meta on @buffer
 *
 * Returns: whether @roi is the mirror of a #GstMcvtMeta on @buffer
 * (roi_type GST_MCVT_ROI_TYPE and the id of one of them).
 */
gboolean gst_mcvt_meta_roi_is_mirror (GstBuffer *buffer,
    const GstVideoRegionOfInterestMeta *roi);

G_END_DECLS

#endif
