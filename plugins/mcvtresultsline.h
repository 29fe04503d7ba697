/* The lines mcvtresults writes for one frame. */
#ifndef MCVT_RESULTS_LINE_H
#define MCVT_RESULTS_LINE_H

#include "gstmcvtmeta.h"

G_BEGIN_DECLS

/* Which track the lines are of: MCVT_RESULTS_ANY_TRACK, the first
 * GstMcvtMeta whatever its track (else the first region-of-interest
 * meta), or a track-id, the GstMcvtMeta of that track only. */
#define MCVT_RESULTS_ANY_TRACK (-1)

/* The box a results file gets for @buffer: the box of its GstMcvtMeta of
 * @track, with MCVT_RESULTS_ANY_TRACK its first GstMcvtMeta's, else its
 * first region-of-interest meta's; else none (FALSE). */
gboolean mcvt_results_box (GstBuffer *buffer, gint64 track, GstMcvtBox *box);

/* Appends the OTB line of @buffer for @track: "x,y,w,h\n" in mcvt-bench's
 * number format, NaN,NaN,NaN,NaN when it carries no box. */
void mcvt_results_append_otb (GString *s, GstBuffer *buffer, gint64 track);

/* Appends one JSON object and a newline describing @buffer, the @frame-th
 * buffer: its pts, its capture time (microseconds since 1970 UTC) when it
 * has a timestamp/x-unix reference meta, and the state of its GstMcvtMeta
 * of @track (as in mcvt_results_box()), else (MCVT_RESULTS_ANY_TRACK
 * only) the box of its first region-of-interest meta, else "state": null,
 * "box": null. Non-finite numbers are null. */
void mcvt_results_append_json (GString *s, GstBuffer *buffer, guint64 frame, gint64 track);

/* The lines of frame @frame, which never arrived (dropped upstream: its
 * PTS, @pts, was skipped): NaN,NaN,NaN,NaN, and {"frame": @frame, "pts":
 * @pts or null, "state": "missing", "box": null}. */
void mcvt_results_append_otb_missing (GString *s);
void mcvt_results_append_json_missing (GString *s, guint64 frame, GstClockTime pts);

G_END_DECLS

#endif
