/* Where a track starts and stops: the init-box property, the "init" and
 * "cancel" action signals, the "mcvt-init" custom downstream event and
 * region-of-interest metas of a chosen roi_type under init-roi-policy; and
 * the bus messages that say a track started ("mcvt-init") or was cancelled
 * ("mcvt-cancel"). Shared by mcvttrack and mcvtfeatures. */
#ifndef MCVT_INIT_H
#define MCVT_INIT_H

#include <gst/gst.h>
#include <gst/video/gstvideofilter.h>

#include "gstmcvtmeta.h"

G_BEGIN_DECLS

/* Where a request came from: the "source" field of the "mcvt-init" and
 * "mcvt-cancel" messages. */
typedef enum {
  GST_MCVT_INIT_SOURCE_PROPERTY,  /* init-box (also when applied again after a flush or a restart) */
  GST_MCVT_INIT_SOURCE_SIGNAL,    /* the "init" or "cancel" action signal */
  GST_MCVT_INIT_SOURCE_EVENT,     /* the "mcvt-init" custom downstream event */
  GST_MCVT_INIT_SOURCE_ROI_META,  /* a region-of-interest meta of init-roi-type */
  GST_MCVT_INIT_SOURCE_RESIZE,    /* the frame size changed: the last box, scaled */
} GstMcvtInitSource;

GType gst_mcvt_init_source_get_type (void);
#define GST_TYPE_MCVT_INIT_SOURCE (gst_mcvt_init_source_get_type ())

/* When a region-of-interest meta of init-roi-type starts the track. */
typedef enum {
  GST_MCVT_INIT_ROI_ALWAYS,          /* every such meta */
  GST_MCVT_INIT_ROI_WHEN_LOST,       /* no track, or the last frame's state is doubtful or lost */
  GST_MCVT_INIT_ROI_ON_DISAGREEMENT, /* as when-lost, or the meta's IoU with the track < init-roi-iou */
} GstMcvtInitRoiPolicy;

GType gst_mcvt_init_roi_policy_get_type (void);
#define GST_TYPE_MCVT_INIT_ROI_POLICY (gst_mcvt_init_roi_policy_get_type ())

/* One request to start or to stop the track, applied by the next frame. */
typedef struct {
  gboolean pending;
  gboolean cancel;         /* stop the track (no box) instead of starting one */
  gboolean valid;          /* FALSE: @text did not parse, warn on the next frame */
  GstMcvtBox box;
  gchar *text;             /* what was asked, for the messages */
  GstMcvtInitSource source;
} McvtInitRequest;

/* Fits @init's box to a @width x @height frame before a track starts on it:
 * a box partly outside is cut to the frame (init->box becomes the part
 * inside) with a warning saying so; FALSE, with a warning naming the box and
 * the frame, when it did not parse or too little of it is inside
 * (mcvt_box_clip()). */
gboolean mcvt_init_request_fit (GstElement *element, McvtInitRequest *init, gint width,
    gint height);

/* The requests an element holds, under its object lock. */
typedef struct {
  gchar *init_box;         /* the init-box property */
  gchar *init_roi_type;    /* the init-roi-type property ... */
  GQuark init_roi_quark;   /* ... as the quark ROI metas carry (0: none) */
  GstMcvtInitRoiPolicy init_roi_policy;
  gdouble init_roi_iou;
  McvtInitRequest pending;
} McvtInitRoutes;

/* The defaults of init-roi-policy and init-roi-iou. */
#define MCVT_INIT_ROI_POLICY_DEFAULT GST_MCVT_INIT_ROI_ON_DISAGREEMENT
#define MCVT_INIT_ROI_IOU_DEFAULT 0.5

/* The track as the last frame left it, which init-roi-policy judges a ROI
 * meta against. */
typedef struct {
  GstMcvtState state;      /* the state reported on it; NOT_INITIALISED: no track */
  GstMcvtBox box;          /* its box (meaningless without a track) */
} McvtInitTrack;

/* No track, empty routes, the default policy (init). */
void mcvt_init_routes_init (McvtInitRoutes *routes);

/* The init-box property was set (object lock held): a non-empty box is
 * requested for the next frame; NULL or "" requests the track's end. */
void mcvt_init_routes_set_box (McvtInitRoutes *routes, const gchar *text);

/* The init-roi-type property was set (object lock held). */
void mcvt_init_routes_set_roi_type (McvtInitRoutes *routes, const gchar *roi_type);

/* The "init" action signal of @owner, a video filter: requests the box;
 * FALSE when it has a non-finite coordinate or no area, or, once @owner's
 * caps give the frame size, when less than half of it is in the frame: such
 * a box is not requested (mcvt_box_clip()), so that it is refused here and
 * not only on the next frame. Takes @owner's object lock. */
gboolean mcvt_init_routes_signal (GstVideoFilter *owner, McvtInitRoutes *routes,
    gdouble x, gdouble y, gdouble w, gdouble h);

/* The "cancel" action signal: requests the track's end on the next frame
 * (replacing a pending start). Takes @owner's object lock. */
void mcvt_init_routes_cancel (GstObject *owner, McvtInitRoutes *routes);

/* An "mcvt-init" event structure: requested unless it names another track
 * id than *@track_id. Takes @owner's object lock. */
void mcvt_init_routes_event (GstObject *owner, McvtInitRoutes *routes,
    const guint *track_id, const GstStructure *s);

/* Moves this frame's request into @out: an explicit one first (a start or
 * a cancel), else a ROI meta of init-roi-type on @buffer that
 * init-roi-policy accepts given @track: the first such meta, or with
 * on-disagreement the one that overlaps @track's box most. FALSE when there
 * is none. Takes @owner's object lock; clear @out with
 * mcvt_init_request_clear(). */
gboolean mcvt_init_routes_take (GstObject *owner, McvtInitRoutes *routes, GstBuffer *buffer,
    const McvtInitTrack *track, McvtInitRequest *out);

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

/* Installs the "cancel" action signal (void cancel (void)) on @type with
 * @handler. Returns its id. */
guint mcvt_init_cancel_signal_new (GType type, GCallback handler);

/* The properties "init-roi-policy" and "init-roi-iou". */
GParamSpec *mcvt_init_param_roi_policy (void);
GParamSpec *mcvt_init_param_roi_iou (void);

/* Posts the element message "mcvt-init" from @element: the track
 * (re)started on frame @frame at @init's box (fields track-id, frame, pts,
 * box, source), as the same frame's "mcvt-state" does. */
void mcvt_init_post_started (GstElement *element, const McvtInitRequest *init,
    guint track_id, guint64 frame, GstClockTime pts);

/* Posts the element message "mcvt-cancel" from @element: @cancel stopped
 * the track on frame @frame, which passes untracked; @last is the box of
 * the frame before (fields track-id, frame, pts, box, source). */
void mcvt_init_post_cancelled (GstElement *element, const McvtInitRequest *cancel,
    guint track_id, guint64 frame, GstClockTime pts, const GstMcvtBox *last);

G_END_DECLS

#endif
