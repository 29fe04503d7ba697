/* mcvtresults: writes the boxes passing by to an OTB results file. */
#ifndef GST_MCVT_RESULTS_H
#define GST_MCVT_RESULTS_H

#include <stdio.h>

#include <gst/base/gstbasetransform.h>

#include "mcvtframeclock.h"

G_BEGIN_DECLS

#define GST_TYPE_MCVT_RESULTS (gst_mcvt_results_get_type ())
G_DECLARE_FINAL_TYPE (GstMcvtResults, gst_mcvt_results, GST, MCVT_RESULTS, GstBaseTransform)

/* One output file: the path it was opened under, for the messages. */
typedef struct {
  FILE *file;
  gchar *path;
} GstMcvtResultsFile;

struct _GstMcvtResults {
  GstBaseTransform parent;

  /* Properties: under the object lock. */
  gchar *location;
  gchar *json_location;
  gint64 track_id;              /* MCVT_RESULTS_ANY_TRACK or a track-id */

  /* Between start and stop (or EOS): the streaming thread. */
  GstMcvtResultsFile otb, json;
  McvtFrameClock clock;         /* which frame each buffer is */
  guint64 frame;                /* the next line's frame */
  gint64 track;                 /* track_id, read at start */
  GString *line;
};

GST_ELEMENT_REGISTER_DECLARE (mcvtresults);

G_END_DECLS

#endif
