/* The mcvt plugin: mcvttrack, mcvtoverlay, mcvtresults (docs/plugins.md). */
#include <gst/gst.h>

#include "gstmcvtoverlay.h"
#include "gstmcvtresults.h"
#include "gstmcvttrack.h"

static gboolean
plugin_init (GstPlugin *plugin)
{
  gboolean ok = FALSE;

  ok |= GST_ELEMENT_REGISTER (mcvttrack, plugin);
  ok |= GST_ELEMENT_REGISTER (mcvtoverlay, plugin);
  ok |= GST_ELEMENT_REGISTER (mcvtresults, plugin);
  return ok;
}

GST_PLUGIN_DEFINE (GST_VERSION_MAJOR, GST_VERSION_MINOR, mcvt,
    "MCVT single-object tracking (libmcvt): tracker, overlay, results writer",
    plugin_init, VERSION, "LGPL", "mcvt", "Unknown package origin")
