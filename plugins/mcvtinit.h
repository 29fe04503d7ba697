/* Where a track starts: the init-box property, the "init" action signal, the
 * "mcvt-init" custom downstream event and region-of-interest metas of a
 * chosen roi_type. Shared by mcvttrack and mcvtfeatures. */
#ifndef MCVT_INIT_H
#define MCVT_INIT_H

#include <gst/gst.h>

#include "gstmcvtmeta.h"

G_BEGIN_DECLS

/* One request to start the track, applied by the next frame. */
typedef struct {
  gboolean pending;
  gboolean valid;          /* FALSE: @text did not parse, warn on the next frame */
  GstMcvtBox box;
  gchar *text;             /* what was asked, for the messages */
} McvtInitRequest;

/* The requests an element holds, under its object lock. */
typedef struct {
  gchar *init_box;         /* the init-box property */
  gchar *init_roi_type;    /* the init-roi-type property ... */
  GQuark init_roi_quark;   /* ... as the quark ROI metas carry (0: none) */
  McvtInitRequest pending;
} McvtInitRoutes;

/* The init-box property was set (object lock held): a non-empty box is
 * requested for the next frame. */
void mcvt_init_routes_set_box (McvtInitRoutes *routes, const gchar *text);

/* The init-roi-type property was set (object lock held). */
void mcvt_init_routes_set_roi_type (McvtInitRoutes *routes, const gchar *roi_type);

/* The "init" action signal: requests the box; FALSE when it has a
 * non-finite coordinate or no area. Takes @owner's object lock. */
gboolean mcvt_init_routes_signal (GstObject *owner, McvtInitRoutes *routes,
    gdouble x, gdouble y, gdouble w, gdouble h);

/* An "mcvt-init" event structure: requested unless it names another track
 * id than *@track_id. Takes @owner's object lock. */
void mcvt_init_routes_event (GstObject *owner, McvtInitRoutes *routes,
    const guint *track_id, const GstStructure *s);

/* Moves this frame's request into @out: an explicit one first, else the
 * first ROI meta of init-roi-type on @buffer. FALSE when there is none.
 * Takes @owner's object lock; clear @out with mcvt_init_request_clear(). */
gboolean mcvt_init_routes_take (GstObject *owner, McvtInitRoutes *routes, GstBuffer *buffer,
    McvtInitRequest *out);

/* After a flush or a restart: drops the pending request; init-box, if set,
 * is requested again. Takes @owner's object lock. */
void mcvt_init_routes_reset (GstObject *owner, McvtInitRoutes *routes);

/* Frees the strings (finalize). */
void mcvt_init_routes_clear (McvtInitRoutes *routes);

/* A request for @last scaled from @old_w x @old_h to @new_w x @new_h, with
 * a warning on @element naming both sizes (a new frame size invalidates the
 * track's geometry). */
void mcvt_init_after_resize (GstElement *element, const GstMcvtBox *last, gint old_w,
    gint old_h, gint new_w, gint new_h, McvtInitRequest *out);

void mcvt_init_request_clear (McvtInitRequest *request);

/* Installs the "init" action signal (gboolean init (gdouble x, gdouble y,
 * gdouble w, gdouble h)) on @type with @handler. Returns its id. */
guint mcvt_init_signal_new (GType type, GCallback handler);

G_END_DECLS

#endif
