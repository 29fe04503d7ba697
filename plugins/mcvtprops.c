/* The properties mcvttrack and mcvtfeatures share (mcvtprops.h). */
#include "mcvtprops.h"

#include <string.h>

static GParamSpec *
param_init_box (void)
{
  return g_param_spec_string ("init-box", "Initial box",
      "\"x,y,w,h\" in frame pixels: the track starts (again) on it on the next "
      "frame, and after each flush or restart; set to NULL or \"\" while tracking, it "
      "stops the track on the next frame as the cancel signal does",
      NULL, G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING);
}

static GParamSpec *
param_track_id (void)
{
  return g_param_spec_uint ("track-id", "Track id",
      "Id of the track in the metas and messages (the region-of-interest meta's id)",
      0, G_MAXINT, 0, G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING);
}

static GParamSpec *
param_init_roi_type (void)
{
  return g_param_spec_string ("init-roi-type", "Initialising ROI type",
      "When set, a region-of-interest meta of this roi_type on a buffer starts "
      "the track (again) on its box, on that buffer, when init-roi-policy says so; "
      "NULL: ignore them",
      NULL, G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING);
}

static GParamSpec *
param_cues (GstMcvtCues default_cues)
{
  return g_param_spec_flags ("cues", "Cues",
      default_cues == GST_MCVT_CUES_ALL
      ? "Features the correlation filters use (read when the element starts)"
      : "Features the correlation filters use (read when the element starts); with "
      "the network tracking beside them, fHOG alone places the target better than "
      "the three fused",
      GST_TYPE_MCVT_CUES, default_cues,
      G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_READY);
}

static GParamSpec *
param_colornames_location (void)
{
  return g_param_spec_string ("colornames-location", "Color-Names table",
      "The w2crs.f32 table the cn cue reads when the element starts; NULL: the "
      "library's default ($MCVT_COLORNAMES, $MCVT_ASSETS_DIR/colornames/w2crs.f32 "
      "or the installed data folder's)",
      NULL, G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_READY);
}

void
mcvt_track_props_install (GObjectClass *klass, guint first_id, GstMcvtCues default_cues)
{
  g_object_class_install_property (klass, first_id + MCVT_TRACK_PROPS_INIT_BOX, param_init_box ());
  g_object_class_install_property (klass, first_id + MCVT_TRACK_PROPS_TRACK_ID, param_track_id ());
  g_object_class_install_property (klass, first_id + MCVT_TRACK_PROPS_CUES,
      param_cues (default_cues));
  g_object_class_install_property (klass, first_id + MCVT_TRACK_PROPS_COLORNAMES_LOCATION,
      param_colornames_location ());
  g_object_class_install_property (klass, first_id + MCVT_TRACK_PROPS_INIT_ROI_TYPE,
      param_init_roi_type ());
  g_object_class_install_property (klass, first_id + MCVT_TRACK_PROPS_INIT_ROI_POLICY,
      mcvt_init_param_roi_policy ());
  g_object_class_install_property (klass, first_id + MCVT_TRACK_PROPS_INIT_ROI_IOU,
      mcvt_init_param_roi_iou ());
}

void
mcvt_track_props_init (McvtTrackProps *props, GstMcvtCues default_cues)
{
  memset (props, 0, sizeof *props);
  mcvt_init_routes_init (&props->routes);
  props->cues = default_cues;
}

gboolean
mcvt_track_props_set (McvtTrackProps *props, guint first_id, guint prop_id,
    const GValue *value)
{
  switch (prop_id - first_id) {
    case MCVT_TRACK_PROPS_INIT_BOX:
      mcvt_init_routes_set_box (&props->routes, g_value_get_string (value));
      return TRUE;
    case MCVT_TRACK_PROPS_TRACK_ID:
      props->track_id = g_value_get_uint (value);
      return TRUE;
    case MCVT_TRACK_PROPS_CUES:
      props->cues = g_value_get_flags (value);
      return TRUE;
    case MCVT_TRACK_PROPS_COLORNAMES_LOCATION:
      g_free (props->colornames_location);
      props->colornames_location = g_value_dup_string (value);
      return TRUE;
    case MCVT_TRACK_PROPS_INIT_ROI_TYPE:
      mcvt_init_routes_set_roi_type (&props->routes, g_value_get_string (value));
      return TRUE;
    case MCVT_TRACK_PROPS_INIT_ROI_POLICY:
      props->routes.init_roi_policy = g_value_get_enum (value);
      return TRUE;
    case MCVT_TRACK_PROPS_INIT_ROI_IOU:
      props->routes.init_roi_iou = g_value_get_double (value);
      return TRUE;
    default:
      return FALSE;
  }
}

gboolean
mcvt_track_props_get (const McvtTrackProps *props, guint first_id, guint prop_id,
    GValue *value)
{
  switch (prop_id - first_id) {
    case MCVT_TRACK_PROPS_INIT_BOX:
      g_value_set_string (value, props->routes.init_box);
      return TRUE;
    case MCVT_TRACK_PROPS_TRACK_ID:
      g_value_set_uint (value, props->track_id);
      return TRUE;
    case MCVT_TRACK_PROPS_CUES:
      g_value_set_flags (value, props->cues);
      return TRUE;
    case MCVT_TRACK_PROPS_COLORNAMES_LOCATION:
      g_value_set_string (value, props->colornames_location);
      return TRUE;
    case MCVT_TRACK_PROPS_INIT_ROI_TYPE:
      g_value_set_string (value, props->routes.init_roi_type);
      return TRUE;
    case MCVT_TRACK_PROPS_INIT_ROI_POLICY:
      g_value_set_enum (value, props->routes.init_roi_policy);
      return TRUE;
    case MCVT_TRACK_PROPS_INIT_ROI_IOU:
      g_value_set_double (value, props->routes.init_roi_iou);
      return TRUE;
    default:
      return FALSE;
  }
}

void
mcvt_track_props_clear (McvtTrackProps *props)
{
  mcvt_init_routes_clear (&props->routes);
  g_clear_pointer (&props->colornames_location, g_free);
}

gboolean
mcvt_props_settable (GstElement *element, const GParamSpec *pspec)
{
  GstState state;

  if (!(pspec->flags & GST_PARAM_MUTABLE_READY))
    return TRUE;
  GST_OBJECT_LOCK (element);
  state = GST_STATE (element);
  GST_OBJECT_UNLOCK (element);
  if (state <= GST_STATE_READY)
    return TRUE;
  GST_ELEMENT_WARNING (element, CORE, STATE_CHANGE, ("%s is read when the element starts: "
          "set it in the NULL or READY state", pspec->name), ("set while %s; the value "
          "was not taken", gst_element_state_get_name (state)));
  return FALSE;
}
