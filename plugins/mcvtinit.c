/* The re-initialisation routes of the tracking elements (mcvtinit.h). */
#include "mcvtinit.h"

#include <math.h>

#include <gst/video/video.h>

#include "mcvtbox.h"

void
mcvt_init_request_clear (McvtInitRequest *r)
{
  g_free (r->text);
  *r = (McvtInitRequest) { 0 };
}

static void
request_box (McvtInitRequest *r, const GstMcvtBox *box, const gchar *text)
{
  g_free (r->text);
  *r = (McvtInitRequest) { TRUE, TRUE, *box, g_strdup (text) };
}

/* A text that does not parse is reported on the next frame, where the bus
 * is sure to exist. */
static void
request_text (McvtInitRequest *r, const gchar *text)
{
  GstMcvtBox box;

  if (mcvt_box_parse (text, &box)) {
    request_box (r, &box, text);
    return;
  }
  g_free (r->text);
  *r = (McvtInitRequest) { .pending = TRUE, .valid = FALSE, .text = g_strdup (text) };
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
mcvt_init_routes_set_box (McvtInitRoutes *routes, const gchar *text)
{
  g_free (routes->init_box);
  routes->init_box = g_strdup (text);
  if (text && *text)
    request_text (&routes->pending, text);
}

gboolean
mcvt_init_routes_signal (GstObject *owner, McvtInitRoutes *routes, gdouble x, gdouble y,
    gdouble w, gdouble h)
{
  gchar *text = box_text (x, y, w, h);

  GST_OBJECT_LOCK (owner);
  request_text (&routes->pending, text);
  GST_OBJECT_UNLOCK (owner);
  g_free (text);
  return isfinite (x) && isfinite (y) && isfinite (w) && isfinite (h) && w > 0 && h > 0;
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
  request_text (&routes->pending, text);
  g_free (text);
  GST_OBJECT_UNLOCK (owner);
}

static gboolean
take_roi (GstBuffer *buf, GQuark roi_type, McvtInitRequest *out)
{
  GstVideoRegionOfInterestMeta *roi;

  for (gpointer state = NULL; (roi = (GstVideoRegionOfInterestMeta *)
          gst_buffer_iterate_meta_filtered (buf, &state,
              GST_VIDEO_REGION_OF_INTEREST_META_API_TYPE));)
    if (roi->roi_type == roi_type)
      break;
  if (!roi)
    return FALSE;
  *out = (McvtInitRequest) { TRUE, TRUE, { roi->x, roi->y, roi->w, roi->h },
  g_strdup_printf ("%u,%u,%u,%u (region of interest \"%s\", id %d)", roi->x, roi->y,
        roi->w, roi->h, g_quark_to_string (roi->roi_type), roi->id) };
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
    McvtInitRequest *out)
{
  GQuark roi_type;

  GST_OBJECT_LOCK (owner);
  *out = routes->pending;
  routes->pending = (McvtInitRequest) { 0 };
  roi_type = routes->init_roi_quark;
  GST_OBJECT_UNLOCK (owner);
  if (out->pending || !roi_type)
    return out->pending;
  return take_roi (buffer, roi_type, out);
}

void
mcvt_init_routes_reset (GstObject *owner, McvtInitRoutes *routes)
{
  GST_OBJECT_LOCK (owner);
  mcvt_init_request_clear (&routes->pending);
  if (routes->init_box)
    request_text (&routes->pending, routes->init_box);
  GST_OBJECT_UNLOCK (owner);
}

void
mcvt_init_routes_clear (McvtInitRoutes *routes)
{
  g_free (routes->init_box);
  g_free (routes->init_roi_type);
  mcvt_init_request_clear (&routes->pending);
  *routes = (McvtInitRoutes) { 0 };
}

void
mcvt_init_after_resize (GstElement *element, const GstMcvtBox *b, gint old_w, gint old_h,
    gint new_w, gint new_h, McvtInitRequest *out)
{
  gdouble sx = (gdouble) new_w / old_w, sy = (gdouble) new_h / old_h;

  GST_ELEMENT_WARNING (element, STREAM, FORMAT, ("Frame size changed while tracking"),
      ("from %dx%d to %dx%d: the track starts again on its last box scaled to the new size",
          old_w, old_h, new_w, new_h));
  *out = (McvtInitRequest) { TRUE, TRUE, { b->x * sx, b->y * sy, b->width * sx,
      b->height * sy }, box_text (b->x * sx, b->y * sy, b->width * sx, b->height * sy) };
}

/* ------------------------------------------------------- shared specs */

guint
mcvt_init_signal_new (GType type, GCallback handler)
{
  return g_signal_new_class_handler ("init", type, G_SIGNAL_RUN_LAST | G_SIGNAL_ACTION,
      handler, NULL, NULL, NULL, G_TYPE_BOOLEAN, 4, G_TYPE_DOUBLE, G_TYPE_DOUBLE,
      G_TYPE_DOUBLE, G_TYPE_DOUBLE);
}
