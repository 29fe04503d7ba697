/* The lines mcvtresults writes for one frame. */
#ifndef MCVT_RESULTS_LINE_H
#define MCVT_RESULTS_LINE_H

#include "gstmcvtmeta.h"

G_BEGIN_DECLS

/* Which track the lines are of: MCVT_RESULTS_ANY_TRACK, the first
 * GstMcvtMeta whatever its track (else the first region-of-interest
 * meta), or a track-id, the GstMcvtMeta of that track only. */
#define MCVT_RESULTS_ANY_TRACK (-1)

/* What a buffer's lines are written from: its GstMcvtMeta of the track,
 * else (MCVT_RESULTS_ANY_TRACK only) its first region-of-interest meta;
 * either or both NULL. Found once a buffer, for both lines. */
typedef struct {
  const GstMcvtMeta *meta;
  const GstVideoRegionOfInterestMeta *roi;  /* NULL when meta is found */
} McvtResultsSource;

/* @buffer's metas for @track: its GstMcvtMeta of @track (with
 * MCVT_RESULTS_ANY_TRACK its first), else, with MCVT_RESULTS_ANY_TRACK,
 * its first region-of-interest meta. */
McvtResultsSource mcvt_results_source (GstBuffer *buffer, gint64 track);

/* Appends the OTB line of @src: "x,y,w,h\n" in mcvt-bench's number format,
 * NaN,NaN,NaN,NaN when it has no box. */
void mcvt_results_append_otb (GString *s, const McvtResultsSource *src);

/* Appends one JSON object and a newline describing @buffer, the @frame-th
 * buffer: its pts, its capture time (microseconds since 1970 UTC) when it
 * has a timestamp/x-unix reference meta, and the state of @src's
 * GstMcvtMeta, else the box of its region-of-interest meta, else "state":
 * null, "box": null. Non-finite numbers are null. */
void mcvt_results_append_json (GString *s, GstBuffer *buffer, guint64 frame,
    const McvtResultsSource *src);

/* The lines of frame @frame, which never arrived (dropped upstream: its
 * PTS, @pts, was skipped): NaN,NaN,NaN,NaN, and {"frame": @frame, "pts":
 * @pts or null, "state": "missing", "box": null}. */
void mcvt_results_append_otb_missing (GString *s);
void mcvt_results_append_json_missing (GString *s, guint64 frame, GstClockTime pts);

G_END_DECLS

#endif
