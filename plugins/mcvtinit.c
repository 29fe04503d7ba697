/* The re-initialisation routes of the tracking elements (mcvtinit.h). */
#include "mcvtinit.h"

#include <math.h>
#include <string.h>

#include <gst/video/video.h>

#include "mcvt.h"
#include "mcvtbox.h"

GType
gst_mcvt_init_source_get_type (void)
{
  static const GEnumValue values[] = {
    {GST_MCVT_INIT_SOURCE_PROPERTY, "the init-box property", "property"},
    {GST_MCVT_INIT_SOURCE_SIGNAL, "an action signal", "signal"},
    {GST_MCVT_INIT_SOURCE_EVENT, "an mcvt-init event", "event"},
    {GST_MCVT_INIT_SOURCE_ROI_META, "a region-of-interest meta of init-roi-type", "roi-meta"},
    {GST_MCVT_INIT_SOURCE_RESIZE, "a new frame size (the last box scaled)", "resize"},
    {0, NULL, NULL},
  };
  static GType type = 0;

  if (g_once_init_enter (&type))
    g_once_init_leave (&type, g_enum_register_static ("GstMcvtInitSource", values));
  return type;
}

GType
gst_mcvt_init_roi_policy_get_type (void)
{
  static const GEnumValue values[] = {
    {GST_MCVT_INIT_ROI_ALWAYS, "every region-of-interest meta of init-roi-type starts the "
          "track again", "always"},
    {GST_MCVT_INIT_ROI_WHEN_LOST, "only when there is no track or it is doubtful or lost",
        "when-lost"},
    {GST_MCVT_INIT_ROI_ON_DISAGREEMENT, "as when-lost, and when the meta overlaps the track "
          "less than init-roi-iou", "on-disagreement"},
    {0, NULL, NULL},
  };
  static GType type = 0;

  if (g_once_init_enter (&type))
    g_once_init_leave (&type, g_enum_register_static ("GstMcvtInitRoiPolicy", values));
  return type;
}

void
mcvt_init_request_clear (McvtInitRequest *r)
{
  g_free (r->text);
  *r = (McvtInitRequest) { 0 };
}

static void
request_box (McvtInitRequest *r, const GstMcvtBox *box, const gchar *text,
    GstMcvtInitSource source)
{
  g_free (r->text);
  *r = (McvtInitRequest) { .pending = TRUE, .valid = TRUE, .box = *box,
    .text = g_strdup (text), .source = source };
}

/* A text that does not parse is reported on the next frame, where the bus
 * is sure to exist. */
static void
request_text (McvtInitRequest *r, const gchar *text, GstMcvtInitSource source)
{
  GstMcvtBox box;

  if (mcvt_box_parse (text, &box)) {
    request_box (r, &box, text, source);
    return;
  }
  g_free (r->text);
  *r = (McvtInitRequest) { .pending = TRUE, .valid = FALSE, .text = g_strdup (text),
    .source = source };
}

static void
request_cancel (McvtInitRequest *r, GstMcvtInitSource source)
{
  g_free (r->text);
  *r = (McvtInitRequest) { .pending = TRUE, .cancel = TRUE, .source = source };
}

static gchar *
box_text (gdouble x, gdouble y, gdouble w, gdouble h)
{
  GString *s = g_string_new (NULL);
  GstMcvtBox box = { x, y, w, h };

  mcvt_box_append (s, &box);
  return g_string_free (s, FALSE);
}

void
mcvt_init_routes_init (McvtInitRoutes *routes)
{
  *routes = (McvtInitRoutes) { .init_roi_policy = MCVT_INIT_ROI_POLICY_DEFAULT,
    .init_roi_iou = MCVT_INIT_ROI_IOU_DEFAULT };
}

void
mcvt_init_routes_set_box (McvtInitRoutes *routes, const gchar *text)
{
  g_free (routes->init_box);
  /* "" is no box: kept as NULL, so that a flush does not warn about it. */
  routes->init_box = text && *text ? g_strdup (text) : NULL;
  if (routes->init_box)
    request_text (&routes->pending, text, GST_MCVT_INIT_SOURCE_PROPERTY);
  else
    request_cancel (&routes->pending, GST_MCVT_INIT_SOURCE_PROPERTY);
}

void
mcvt_init_routes_cancel (GstObject *owner, McvtInitRoutes *routes)
{
  GST_OBJECT_LOCK (owner);
  request_cancel (&routes->pending, GST_MCVT_INIT_SOURCE_SIGNAL);
  GST_OBJECT_UNLOCK (owner);
}

gboolean
mcvt_init_routes_signal (GstVideoFilter *owner, McvtInitRoutes *routes, gdouble x, gdouble y,
    gdouble w, gdouble h)
{
  gint width = GST_VIDEO_INFO_WIDTH (&owner->in_info);   /* 0 before caps */
  gint height = GST_VIDEO_INFO_HEIGHT (&owner->in_info);
  McvtBox box = { x, y, w, h }, clipped;
  McvtError error = { 0 };
  gboolean well_formed = isfinite (x) && isfinite (y) && isfinite (w) && isfinite (h)
      && w > 0 && h > 0;
  gchar *text;

  /* a box that does not parse is still requested: the next frame warns */
  if (well_formed && width > 0 && height > 0
      && mcvt_box_clip (&box, width, height, &clipped, &error) != MCVT_OK) {
    GST_WARNING_OBJECT (owner, "init refused: %s", error.message);
    return FALSE;
  }
  text = box_text (x, y, w, h);
  GST_OBJECT_LOCK (owner);
  request_text (&routes->pending, text, GST_MCVT_INIT_SOURCE_SIGNAL);
  GST_OBJECT_UNLOCK (owner);
  g_free (text);
  return well_formed;
}

void
mcvt_init_routes_event (GstObject *owner, McvtInitRoutes *routes, const guint *track_id,
    const GstStructure *s)
{
  gdouble x, y, w, h;
  gchar *text;
  guint id;

  GST_OBJECT_LOCK (owner);
  if (gst_structure_get_uint (s, "track-id", &id) && id != *track_id) {
    GST_OBJECT_UNLOCK (owner);
    GST_DEBUG_OBJECT (owner, "mcvt-init for track %u, not ours", id);
    return;
  }
  if (gst_structure_get_double (s, "x", &x) && gst_structure_get_double (s, "y", &y)
      && gst_structure_get_double (s, "w", &w) && gst_structure_get_double (s, "h", &h))
    text = box_text (x, y, w, h);
  else
    text = gst_structure_to_string (s);  /* does not parse: warned on the next frame */
  request_text (&routes->pending, text, GST_MCVT_INIT_SOURCE_EVENT);
  g_free (text);
  GST_OBJECT_UNLOCK (owner);
}

/* Whether the track on the last frame needs a new box whatever a detector
 * says of it. */
static gboolean
track_is_lost (const McvtInitTrack *track)
{
  return track->state == GST_MCVT_STATE_NOT_INITIALISED
      || track->state == GST_MCVT_STATE_DOUBTFUL || track->state == GST_MCVT_STATE_LOST;
}

/* The ROI meta of @roi_type on @buf that @policy starts the track on, given
 * @track (see mcvt_init_routes_take()), or NULL. */
static GstVideoRegionOfInterestMeta *
choose_roi (GstBuffer *buf, GQuark roi_type, GstMcvtInitRoiPolicy policy, gdouble min_iou,
    const McvtInitTrack *track)
{
  GstVideoRegionOfInterestMeta *roi, *first = NULL, *best = NULL;
  gboolean judged = policy == GST_MCVT_INIT_ROI_ON_DISAGREEMENT && !track_is_lost (track);
  gdouble best_iou = -1;

  for (gpointer state = NULL; (roi = (GstVideoRegionOfInterestMeta *)
          gst_buffer_iterate_meta_filtered (buf, &state,
              GST_VIDEO_REGION_OF_INTEREST_META_API_TYPE));) {
    GstMcvtBox box = { roi->x, roi->y, roi->w, roi->h };
    gdouble iou;

    if (roi->roi_type != roi_type)
      continue;
    if (!first)
      first = roi;
    if (!judged)
      break;
    if ((iou = mcvt_box_iou (&box, &track->box)) > best_iou) {
      best = roi;
      best_iou = iou;
    }
  }
  if (!first)
    return NULL;
  switch (policy) {
    case GST_MCVT_INIT_ROI_ALWAYS:
      return first;
    case GST_MCVT_INIT_ROI_WHEN_LOST:
      return track_is_lost (track) ? first : NULL;
    case GST_MCVT_INIT_ROI_ON_DISAGREEMENT:
      if (!judged)
        return first;
      return best_iou < min_iou ? best : NULL;
  }
  g_return_val_if_reached (NULL);
}

static gboolean
take_roi (GstBuffer *buf, GQuark roi_type, GstMcvtInitRoiPolicy policy, gdouble min_iou,
    const McvtInitTrack *track, McvtInitRequest *out)
{
  GstVideoRegionOfInterestMeta *roi = choose_roi (buf, roi_type, policy, min_iou, track);

  if (!roi)
    return FALSE;
  *out = (McvtInitRequest) { .pending = TRUE, .valid = TRUE,
    .box = { roi->x, roi->y, roi->w, roi->h },
    .text = g_strdup_printf ("%u,%u,%u,%u (region of interest \"%s\", id %d)", roi->x,
        roi->y, roi->w, roi->h, g_quark_to_string (roi->roi_type), roi->id),
    .source = GST_MCVT_INIT_SOURCE_ROI_META };
  return TRUE;
}

void
mcvt_init_routes_set_roi_type (McvtInitRoutes *routes, const gchar *roi_type)
{
  g_free (routes->init_roi_type);
  routes->init_roi_type = g_strdup (roi_type);
  /* Made once here, not per frame: a quark costs a global lock. */
  routes->init_roi_quark = roi_type ? g_quark_from_string (roi_type) : 0;
}

gboolean
mcvt_init_routes_take (GstObject *owner, McvtInitRoutes *routes, GstBuffer *buffer,
    const McvtInitTrack *track, McvtInitRequest *out)
{
  GstMcvtInitRoiPolicy policy;
  gdouble min_iou;
  GQuark roi_type;

  GST_OBJECT_LOCK (owner);
  *out = routes->pending;
  routes->pending = (McvtInitRequest) { 0 };
  roi_type = routes->init_roi_quark;
  policy = routes->init_roi_policy;
  min_iou = routes->init_roi_iou;
  GST_OBJECT_UNLOCK (owner);
  if (out->pending || !roi_type)
    return out->pending;
  return take_roi (buffer, roi_type, policy, min_iou, track, out);
}

void
mcvt_init_routes_reset (GstObject *owner, McvtInitRoutes *routes)
{
  GST_OBJECT_LOCK (owner);
  mcvt_init_request_clear (&routes->pending);
  if (routes->init_box)
    request_text (&routes->pending, routes->init_box, GST_MCVT_INIT_SOURCE_PROPERTY);
  GST_OBJECT_UNLOCK (owner);
}

void
mcvt_init_routes_clear (McvtInitRoutes *routes)
{
  g_free (routes->init_box);
  g_free (routes->init_roi_type);
  mcvt_init_request_clear (&routes->pending);
  mcvt_init_routes_init (routes);
}

void
mcvt_init_after_resize (GstElement *element, const GstMcvtBox *b, gint old_w, gint old_h,
    gint new_w, gint new_h, McvtInitRequest *out)
{
  gdouble sx = (gdouble) new_w / old_w, sy = (gdouble) new_h / old_h;

  GST_ELEMENT_WARNING (element, STREAM, FORMAT, ("Frame size changed while tracking"),
      ("from %dx%d to %dx%d: the track starts again on its last box scaled to the new size",
          old_w, old_h, new_w, new_h));
  *out = (McvtInitRequest) { .pending = TRUE, .valid = TRUE,
    .box = { b->x * sx, b->y * sy, b->width * sx, b->height * sy },
    .text = box_text (b->x * sx, b->y * sy, b->width * sx, b->height * sy),
    .source = GST_MCVT_INIT_SOURCE_RESIZE };
}

/* ----------------------------------------------------------- messages */

static void
post (GstElement *element, const gchar *name, const McvtInitRequest *request,
    guint track_id, guint64 frame, GstClockTime pts, const GstMcvtBox *box)
{
  GValue array = G_VALUE_INIT;
  GstStructure *s;

  mcvt_box_to_value (box, &array);
  s = gst_structure_new (name, "track-id", G_TYPE_UINT, track_id, "frame", G_TYPE_UINT64,
      frame, "pts", G_TYPE_UINT64, pts, "source", GST_TYPE_MCVT_INIT_SOURCE, request->source,
      NULL);
  gst_structure_take_value (s, "box", &array);
  gst_element_post_message (element, gst_message_new_element (GST_OBJECT (element), s));
}

void
mcvt_init_post_started (GstElement *element, const McvtInitRequest *init, guint track_id,
    guint64 frame, GstClockTime pts)
{
  post (element, "mcvt-init", init, track_id, frame, pts, &init->box);
}

void
mcvt_init_post_cancelled (GstElement *element, const McvtInitRequest *cancel,
    guint track_id, guint64 frame, GstClockTime pts, const GstMcvtBox *last)
{
  post (element, "mcvt-cancel", cancel, track_id, frame, pts, last);
}

/* ------------------------------------------------------- shared specs */

guint
mcvt_init_signal_new (GType type, GCallback handler)
{
  return g_signal_new_class_handler ("init", type, G_SIGNAL_RUN_LAST | G_SIGNAL_ACTION,
      handler, NULL, NULL, NULL, G_TYPE_BOOLEAN, 4, G_TYPE_DOUBLE, G_TYPE_DOUBLE,
      G_TYPE_DOUBLE, G_TYPE_DOUBLE);
}

guint
mcvt_init_cancel_signal_new (GType type, GCallback handler)
{
  return g_signal_new_class_handler ("cancel", type, G_SIGNAL_RUN_LAST | G_SIGNAL_ACTION,
      handler, NULL, NULL, NULL, G_TYPE_NONE, 0);
}

GParamSpec *
mcvt_init_param_roi_policy (void)
{
  return g_param_spec_enum ("init-roi-policy", "ROI-meta initialisation policy",
      "Which region-of-interest metas of init-roi-type start the track again: always "
      "(every one, even on a good track), when-lost (only with no track or after a "
      "doubtful or lost frame), on-disagreement (as when-lost, and when the meta's "
      "intersection over union with the last frame's box is below init-roi-iou). "
      "The default, on-disagreement, lets a detector that fires on every frame correct "
      "a track that drifted or lost the target without restarting a good one (and "
      "throwing its learned model away) on every frame",
      GST_TYPE_MCVT_INIT_ROI_POLICY, MCVT_INIT_ROI_POLICY_DEFAULT,
      G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING);
}

GParamSpec *
mcvt_init_param_roi_iou (void)
{
  return g_param_spec_double ("init-roi-iou", "ROI-meta disagreement threshold",
      "init-roi-policy=on-disagreement: a region-of-interest meta of init-roi-type "
      "starts the track again when its intersection over union with the last frame's "
      "box is below this (of several such metas, the one that overlaps most is judged "
      "and taken; 0: never, as when-lost)",
      0, 1, MCVT_INIT_ROI_IOU_DEFAULT,
      G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING);
}

gboolean
mcvt_init_request_fit (GstElement *element, McvtInitRequest *init, gint width, gint height)
{
  McvtBox box = { init->box.x, init->box.y, init->box.width, init->box.height }, clipped;
  McvtError error = { 0 };

  if (!init->valid) {
    GST_ELEMENT_WARNING (element, STREAM, FAILED, ("Cannot start the track"),
        ("\"%s\" is not a box x,y,w,h with a positive size", init->text));
    return FALSE;
  }
  if (mcvt_box_clip (&box, width, height, &clipped, &error) != MCVT_OK) {
    GST_ELEMENT_WARNING (element, STREAM, FAILED, ("Cannot start the track on %s",
            init->text), ("%s", error.message));
    return FALSE;
  }
  if (memcmp (&clipped, &box, sizeof box) != 0)
    GST_ELEMENT_WARNING (element, STREAM, FAILED, ("Init box %s cut to the frame",
            init->text), ("the track starts on %g,%g,%g,%g, the part of it inside the "
            "%dx%d frame", clipped.x, clipped.y, clipped.width, clipped.height, width,
            height));
  init->box = (GstMcvtBox) { clipped.x, clipped.y, clipped.width, clipped.height };
  return TRUE;
}
