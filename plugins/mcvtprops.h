/* The properties mcvttrack and mcvtfeatures share: how a track starts
 * (init-box, init-roi-type, init-roi-policy, init-roi-iou), its id, and what its filters are made of (cues,
 * colornames-location). One table of specs, one setter and one getter; and
 * the check every element's setter makes on properties read at start. */
#ifndef MCVT_PROPS_H
#define MCVT_PROPS_H

#include <glib-object.h>

#include "mcvtinit.h"

G_BEGIN_DECLS

/* Under the element's object lock. */
typedef struct {
  McvtInitRoutes routes;       /* init-box, init-roi-*, the pending request */
  guint track_id;
  GstMcvtCues cues;
  gchar *colornames_location;
} McvtTrackProps;

/* The properties, in this order from @first_id on: init-box, track-id,
 * cues, colornames-location, init-roi-type, init-roi-policy, init-roi-iou. */
enum {
  MCVT_TRACK_PROPS_INIT_BOX,
  MCVT_TRACK_PROPS_TRACK_ID,
  MCVT_TRACK_PROPS_CUES,
  MCVT_TRACK_PROPS_COLORNAMES_LOCATION,
  MCVT_TRACK_PROPS_INIT_ROI_TYPE,
  MCVT_TRACK_PROPS_INIT_ROI_POLICY,
  MCVT_TRACK_PROPS_INIT_ROI_IOU,
  MCVT_TRACK_PROPS_N,
};

/* Installs the properties from @first_id on; "cues" defaults to
 * @default_cues (the filters alone: all three; beside the network: fHOG,
 * MCVT_CUES_WITH_NETWORK). */
void mcvt_track_props_install (GObjectClass *klass, guint first_id, GstMcvtCues default_cues);

/* Whether @pspec may be set on @element now. A property flagged
 * GST_PARAM_MUTABLE_READY is read when the element starts: set while the
 * element is PAUSED or PLAYING it would be taken and silently never used,
 * so it is refused with an element warning naming it instead. Call at the
 * top of set_property, without the object lock. */
gboolean mcvt_props_settable (GstElement *element, const GParamSpec *pspec);

/* The defaults: no init box, track id 0, @default_cues (as installed),
 * the library's table, no ROI type (on-disagreement at IoU 0.5 once one is
 * set). */
void mcvt_track_props_init (McvtTrackProps *props, GstMcvtCues default_cues);

/* Sets or gets property @prop_id (installed from @first_id); FALSE when it
 * is not one of these, for the element's own switch. */
gboolean mcvt_track_props_set (McvtTrackProps *props, guint first_id, guint prop_id,
    const GValue *value);
gboolean mcvt_track_props_get (const McvtTrackProps *props, guint first_id, guint prop_id,
    GValue *value);

/* Frees the strings (finalize). */
void mcvt_track_props_clear (McvtTrackProps *props);

G_END_DECLS

#endif
