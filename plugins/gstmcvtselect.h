/* mcvtselect: target selection from the ground station. Listens for the
 * ground's commands on UDP (mcvtselectproto.h), keeps the last frames, and
 * starts the tracker after it on the frame the ground named, replaying the
 * frames since to catch up; cancels it the same way. */
#ifndef GST_MCVT_SELECT_H
#define GST_MCVT_SELECT_H

#include <gio/gio.h>
#include <gst/gst.h>

#include "gstmcvtmeta.h"
#include "mcvtselectproto.h"

G_BEGIN_DECLS

#define GST_TYPE_MCVT_SELECT (gst_mcvt_select_get_type ())
G_DECLARE_FINAL_TYPE (GstMcvtSelect, gst_mcvt_select, GST, MCVT_SELECT, GstElement)

struct _GstMcvtSelect {
  GstElement parent;

  GstPad *sinkpad, *srcpad;

  /* Properties, and the command the listener received last: under the
   * object lock. */
  guint port;
  gchar *address;
  gchar *tracker;
  guint history;
  gdouble point_w, point_h;
  gboolean has_command;
  McvtSelectCommand command;
  guint64 selections;
  guint64 received;
  guint warnings;
  gboolean copy_failed;
  guint bound_port;         /* 0 while not listening */

  /* The listener: made at start, stopped at stop. */
  GSocket *socket;
  GCancellable *cancellable;
  GThread *thread;

  /* Between start and stop: the streaming thread's. */
  GstElement *tracker_element;
  GstPad *tracker_src;
  gulong probe_id;
  GQueue frames;            /* of GstMcvtSelectFrame, oldest first */
  GstSegment segment;
};

GST_ELEMENT_REGISTER_DECLARE (mcvtselect);

G_END_DECLS

#endif
