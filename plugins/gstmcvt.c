/* The mcvt plugin: mcvttrack, mcvtoverlay, mcvtresults, the stage by stage
 * elements mcvtfeatures ... mcvtupdate, mcvtklvenc and mcvtklvdec (the
 * track as KLV to a ground station and back), mcvtselect (target selection
 * from the ground), and mcvtgpio where libgpiod is
 * found (docs/plugins.md). */
#include <gst/gst.h>

#include "gstmcvtbin.h"
#include "gstmcvtcftrack.h"
#include "gstmcvtfeatures.h"
#include "gstmcvtfusion.h"
#ifdef HAVE_MCVT_GPIO
#include "gstmcvtgpio.h"
#endif
#include "gstmcvtgate.h"
#include "gstmcvtklvdec.h"
#include "gstmcvtklvenc.h"
#include "gstmcvtoverlay.h"
#include "gstmcvtresults.h"
#include "gstmcvtselect.h"
#include "gstmcvttrack.h"
#include "gstmcvtupdate.h"
#include "gstmcvtverify.h"

static gboolean
plugin_init (GstPlugin *plugin)
{
  gboolean ok = FALSE;

  ok |= GST_ELEMENT_REGISTER (mcvttrack, plugin);
  ok |= GST_ELEMENT_REGISTER (mcvtoverlay, plugin);
  ok |= GST_ELEMENT_REGISTER (mcvtresults, plugin);
  ok |= GST_ELEMENT_REGISTER (mcvtfeatures, plugin);
  ok |= GST_ELEMENT_REGISTER (mcvtcftrack, plugin);
  ok |= GST_ELEMENT_REGISTER (mcvtfusion, plugin);
  ok |= GST_ELEMENT_REGISTER (mcvtgate, plugin);
  ok |= GST_ELEMENT_REGISTER (mcvtverify, plugin);
  ok |= GST_ELEMENT_REGISTER (mcvtupdate, plugin);
  ok |= GST_ELEMENT_REGISTER (mcvtklvenc, plugin);
  ok |= GST_ELEMENT_REGISTER (mcvtklvdec, plugin);
  ok |= GST_ELEMENT_REGISTER (mcvtselect, plugin);
#ifdef HAVE_MCVT_GPIO
  ok |= GST_ELEMENT_REGISTER (mcvtgpio, plugin);
#endif
  /* After its children: its class looks their properties up. */
  ok |= GST_ELEMENT_REGISTER (mcvtbin, plugin);
  return ok;
}

GST_PLUGIN_DEFINE (GST_VERSION_MAJOR, GST_VERSION_MINOR, mcvt,
    "MCVT single-object tracking (libmcvt): tracker, its stages, overlay, results writer",
    plugin_init, VERSION, "LGPL", "mcvt", "Unknown package origin")
