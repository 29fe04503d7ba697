/* From the library's per-frame result to the elements' track state. */
#ifndef MCVT_STATE_H
#define MCVT_STATE_H

#include "gstmcvtmeta.h"
#include "mcvt.h"

G_BEGIN_DECLS

/* The state @result alone gives: corrected, verified, tracking (gate passed),
 * doubtful, or lost from the frame the verifier found the target hidden on
 * until it finds it again (McvtResult.lost). Never re-acquired or
 * not-initialised. */
GstMcvtState mcvt_state_of_result (const McvtResult *result, const McvtParams *params);

/* The property "gate-g1", "gate-g2" or "gate-g3" (@index 0, 1, 2) of the
 * elements that set the ISLR gate, the library's calibrated value as its
 * default. */
GParamSpec *mcvt_state_param_gate (guint index);

/* "lost-roi", mcvttrack's and mcvtupdate's: whether a lost frame's held box
 * goes into the ROI meta (and the analytics metas) too. Default TRUE. */
GParamSpec *mcvt_state_param_lost_roi (void);

/* The library's gate thresholds into @gate[3]: an element's initial values. */
void mcvt_state_default_gate (gdouble gate[3]);

/* What the reported state carries from frame to frame. Zero it when a track
 * starts. */
typedef struct {
  guint doubtful;  /* doubtful frames in a row */
  gboolean lost;   /* the track was reported lost and nothing confirmed it since */
#ifdef HAVE_GST_ANALYTICS
  GstClockTime first_seen;  /* the PTS of the frame the track (re)started on */
#endif
} McvtStateRun;

/* Turns a frame's state into the reported one: the @lost_after-th
 * doubtful frame in a row (0: never) or a lost frame starts a loss; the
 * doubtful frames after it stay lost, and the first frame the gate or the
 * verifier confirms is re-acquired, the next ones as they are. */
GstMcvtState mcvt_state_follow (GstMcvtState state, McvtStateRun *run, guint lost_after);

/* Fills @meta's result fields (boxes, gate, cues, ISLR, peaks, verifier)
 * from @result. */
void mcvt_state_fill_meta (GstMcvtMeta *meta, const McvtResult *result);

/* The frame a track starts on: the init @box, state tracking, confidence 1;
 * @run starts again. */
void mcvt_state_fill_init (GstMcvtMeta *meta, const GstMcvtBox *box, McvtStateRun *run);

/* A tracked frame: the result fields, the confidence and the state as
 * mcvt_state_follow() reports it. */
void mcvt_state_fill_tracked (GstMcvtMeta *meta, const McvtResult *result,
    const McvtParams *params, McvtStateRun *run, guint lost_after);

/* What a tracked frame leaves with: a GstMcvtMeta copied from @meta, its ROI
 * mirror (gst_mcvt_meta_add_roi(), on a @width x @height frame) and, when
 * built with them, the GstAnalytics metas (mcvtanalytics.h; their first-seen
 * time is kept in @run). A failure of the latter is a warning on @element.
 * A lost frame gets only the GstMcvtMeta unless @lost_roi. */
void mcvt_state_attach (GstElement *element, GstBuffer *buf, const GstMcvtMeta *meta,
    gint width, gint height, gboolean lost_roi, McvtStateRun *run);

/* Posts the element message "mcvt-state" (state, track-id, frame, pts,
 * confidence, box) from @element when @state differs from *@posted, the
 * state of the last message, which it updates: a message per change, never
 * per frame. */
void mcvt_state_post (GstElement *element, GstMcvtState *posted, GstMcvtState state,
    guint track_id, guint64 frame, GstClockTime pts, gdouble confidence,
    const GstMcvtBox *box);

G_END_DECLS

#endif
