/* Another element's tracker, named by a property (mcvttrackerref.h). */
#include "mcvttrackerref.h"

static gboolean
has_action_signals (GstElement *tracker)
{
  GSignalQuery init = { 0 }, cancel = { 0 };

  g_signal_query (g_signal_lookup ("init", G_OBJECT_TYPE (tracker)), &init);
  g_signal_query (g_signal_lookup ("cancel", G_OBJECT_TYPE (tracker)), &cancel);
  return (init.signal_flags & G_SIGNAL_ACTION) && init.return_type == G_TYPE_BOOLEAN
      && init.n_params == 4 && (cancel.signal_flags & G_SIGNAL_ACTION) && cancel.n_params == 0;
}

GstElement *
mcvt_tracker_ref_find (GstElement *self, const gchar *name, const gchar *hint)
{
  GstObject *parent;
  GstElement *tracker = NULL;

  if (!name) {
    GST_ELEMENT_ERROR (self, RESOURCE, SETTINGS, ("No tracker: set the tracker property"),
        ("%s", hint));
    return NULL;
  }
  parent = gst_object_get_parent (GST_OBJECT (self));
  if (parent && GST_IS_BIN (parent))
    tracker = gst_bin_get_by_name_recurse_up (GST_BIN (parent), name);
  g_clear_object (&parent);
  if (!tracker) {
    GST_ELEMENT_ERROR (self, RESOURCE, NOT_FOUND, ("No element named \"%s\" in the pipeline "
            "(the tracker property)", name), ("%s", hint));
    return NULL;
  }
  if (!has_action_signals (tracker)) {
    GST_ELEMENT_ERROR (self, RESOURCE, SETTINGS, ("The tracker \"%s\" (%s) has no \"init\" "
            "and \"cancel\" action signals", name, G_OBJECT_TYPE_NAME (tracker)),
        ("name an mcvttrack or an mcvtbin"));
    gst_object_unref (tracker);
    return NULL;
  }
  return tracker;
}

gboolean
mcvt_tracker_ref_init (GstElement *tracker, const GstMcvtBox *box)
{
  gboolean taken = FALSE;

  g_signal_emit_by_name (tracker, "init", box->x, box->y, box->width, box->height, &taken);
  return taken;
}

void
mcvt_tracker_ref_cancel (GstElement *tracker)
{
  g_signal_emit_by_name (tracker, "cancel");
}
