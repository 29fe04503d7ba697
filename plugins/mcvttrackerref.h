/* Another element's tracker, named by a property: mcvtselect and mcvtgpio
 * start and cancel the mcvttrack or mcvtbin of that name through its
 * "init" and "cancel" action signals. */
#ifndef MCVT_TRACKER_REF_H
#define MCVT_TRACKER_REF_H

#include <gst/gst.h>

#include "gstmcvtmeta.h"

G_BEGIN_DECLS

/* The element named @name in @self's pipeline (searched from @self's
 * parent up), with mcvttrack's and mcvtbin's "init" and "cancel" action
 * signals: a new reference (unref it). NULL, after an element error on
 * @self, when @name is NULL, names no element, or one without those
 * signals; @hint is the error's debug text on how to name one. */
GstElement *mcvt_tracker_ref_find (GstElement *self, const gchar *name, const gchar *hint);

/* Asks @tracker to start a track on @box (its "init" signal): whether it
 * took it (a box less than half inside the frame, or without area, is
 * refused). */
gboolean mcvt_tracker_ref_init (GstElement *tracker, const GstMcvtBox *box);

/* Asks @tracker to cancel its track (its "cancel" signal). */
void mcvt_tracker_ref_cancel (GstElement *tracker);

G_END_DECLS

#endif
