/**
 * SECTION:element-mcvtbin
 * @title: mcvtbin
 *
 * MCVT stage by stage in one element (docs/architecture.md):
 * |[
 * mcvtfeatures ! mcvtcftrack ! mcvtfusion ! mcvtgate ! tee
 *   tee. ! queue leaky=downstream max-size-buffers=1 ! mcvtverify ! fakesink sync=false async=false
 *   tee. ! mcvtupdate
 * ]|
 * with a sink pad on mcvtfeatures and a source pad on mcvtupdate. The
 * verifier's branch is the tee's first, so that in sync mode it has each
 * frame before mcvtupdate waits for its verdict; its queue holds one frame
 * and drops the older one when a newer comes, so in async mode at most one
 * verification runs and the frames that come meanwhile are not verified.
 * The branch's fakesink is kept in PLAYING whatever the bin's state: a sink
 * in PAUSED holds its first buffer until the pipeline plays, and a
 * downstream that prerolls late (x264enc's lookahead, a muxer) would keep
 * the verifier from giving the verdicts mcvtupdate waits for in sync mode.
 *
 * The children's main properties are the bin's own, under the same names:
 * mcvtfeatures' init-box, track-id, cues, colornames-location,
 * init-roi-type, init-roi-policy, init-roi-iou, tau1, tau2, hidden-score,
 * lost-check-interval, network-interval; mcvtfusion's
 * response-map; mcvtgate's gate-g1, gate-g2, gate-g3;
 * mcvtverify's backbone-location, head-location, dnn-threads and
 * verifications; mcvtupdate's mode, verdict-timeout, lost-after, lost-roi,
 * active-mode, waits, verdicts and late-corrections. The "init" and
 * "cancel" action signals and the "mcvt-init" event reach mcvtfeatures
 * (send the event into the bin's sink pad: gst_element_send_event() on the
 * bin blocks while the pipeline prerolls, and one sent to the pipeline
 * never arrives from a source in pull mode such as filesrc ! decodebin;
 * docs/plugins.md).
 *
 * The track's element messages, "mcvt-state" (posted by mcvtupdate),
 * "mcvt-init" and "mcvt-cancel" (posted by mcvtfeatures), leave the bin as
 * its own: their source (GST_MESSAGE_SRC) is the bin, not the child. Other
 * messages of the children (warnings, errors) keep the child as source.
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 videotestsrc num-buffers=60 pattern=ball ! video/x-raw,width=320,height=240,framerate=120/1 ! mcvtbin init-box=135,95,50,50 track-id=1 mode=sync ! mcvtresults location=ball-bin.txt ! fakesink
 * ]|
 * Follows the ball and writes its boxes, the main branch waiting for the
 * verifier as mcvttrack's library would.
 */
#include "gstmcvtbin.h"

#include "mcvtimage.h"
#include "mcvtinit.h"

GST_DEBUG_CATEGORY_STATIC (gst_mcvt_bin_debug);
#define GST_CAT_DEFAULT gst_mcvt_bin_debug

/* The bin's properties: the n-th is proxies[n - 1] of its child. */
typedef struct {
  const gchar *name;
  GstMcvtBinChild child;
} Proxy;

static const Proxy proxies[] = {
  {"init-box", GST_MCVT_BIN_FEATURES},
  {"track-id", GST_MCVT_BIN_FEATURES},
  {"cues", GST_MCVT_BIN_FEATURES},
  {"colornames-location", GST_MCVT_BIN_FEATURES},
  {"init-roi-type", GST_MCVT_BIN_FEATURES},
  {"init-roi-policy", GST_MCVT_BIN_FEATURES},
  {"init-roi-iou", GST_MCVT_BIN_FEATURES},
  {"tau1", GST_MCVT_BIN_FEATURES},
  {"tau2", GST_MCVT_BIN_FEATURES},
  {"hidden-score", GST_MCVT_BIN_FEATURES},
  {"lost-check-interval", GST_MCVT_BIN_FEATURES},
  {"network-interval", GST_MCVT_BIN_FEATURES},
  {"lost-roi", GST_MCVT_BIN_UPDATE},
  {"response-map", GST_MCVT_BIN_FUSION},
  {"gate-g1", GST_MCVT_BIN_GATE},
  {"gate-g2", GST_MCVT_BIN_GATE},
  {"gate-g3", GST_MCVT_BIN_GATE},
  {"backbone-location", GST_MCVT_BIN_VERIFY},
  {"head-location", GST_MCVT_BIN_VERIFY},
  {"dnn-threads", GST_MCVT_BIN_VERIFY},
  {"verifications", GST_MCVT_BIN_VERIFY},
  {"mode", GST_MCVT_BIN_UPDATE},
  {"verdict-timeout", GST_MCVT_BIN_UPDATE},
  {"lost-after", GST_MCVT_BIN_UPDATE},
  {"active-mode", GST_MCVT_BIN_UPDATE},
  {"waits", GST_MCVT_BIN_UPDATE},
  {"verdicts", GST_MCVT_BIN_UPDATE},
  {"late-corrections", GST_MCVT_BIN_UPDATE},
};

static const gchar *const child_factories[GST_MCVT_BIN_N_PROXIED] = {
  "mcvtfeatures", "mcvtfusion", "mcvtgate", "mcvtverify", "mcvtupdate",
};

enum {
  SIGNAL_INIT,
  SIGNAL_CANCEL,
  LAST_SIGNAL,
};

/* The children's messages the bin posts as its own. */
static const gchar *const track_messages[] = { "mcvt-state", "mcvt-init", "mcvt-cancel" };

static guint gst_mcvt_bin_signals[LAST_SIGNAL];

#define CAPS GST_VIDEO_CAPS_MAKE (MCVT_VIDEO_FORMATS)

static GstStaticPadTemplate sink_template = GST_STATIC_PAD_TEMPLATE ("sink",
    GST_PAD_SINK, GST_PAD_ALWAYS, GST_STATIC_CAPS (CAPS));
static GstStaticPadTemplate src_template = GST_STATIC_PAD_TEMPLATE ("src",
    GST_PAD_SRC, GST_PAD_ALWAYS, GST_STATIC_CAPS (CAPS));

G_DEFINE_TYPE (GstMcvtBin, gst_mcvt_bin, GST_TYPE_BIN);
GST_ELEMENT_REGISTER_DEFINE (mcvtbin, "mcvtbin", GST_RANK_NONE, GST_TYPE_MCVT_BIN);

/* ---------------------------------------------------------- properties */

/* A spec like @src under the same name, for the bin: a spec belongs to
 * one class, so the child's cannot be installed again. */
static GParamSpec *
clone_spec (GParamSpec *src)
{
  const gchar *name = g_param_spec_get_name (src), *nick = g_param_spec_get_nick (src);
  const gchar *blurb = g_param_spec_get_blurb (src);
  GParamFlags flags = src->flags | G_PARAM_STATIC_STRINGS;
  GType type = G_PARAM_SPEC_VALUE_TYPE (src);

  if (G_IS_PARAM_SPEC_BOOLEAN (src))
    return g_param_spec_boolean (name, nick, blurb,
        G_PARAM_SPEC_BOOLEAN (src)->default_value, flags);
  if (G_IS_PARAM_SPEC_STRING (src))
    return g_param_spec_string (name, nick, blurb, G_PARAM_SPEC_STRING (src)->default_value,
        flags);
  if (G_IS_PARAM_SPEC_UINT (src)) {
    GParamSpecUInt *s = G_PARAM_SPEC_UINT (src);
    return g_param_spec_uint (name, nick, blurb, s->minimum, s->maximum, s->default_value,
        flags);
  }
  if (G_IS_PARAM_SPEC_INT (src)) {
    GParamSpecInt *s = G_PARAM_SPEC_INT (src);
    return g_param_spec_int (name, nick, blurb, s->minimum, s->maximum, s->default_value,
        flags);
  }
  if (G_IS_PARAM_SPEC_UINT64 (src)) {
    GParamSpecUInt64 *s = G_PARAM_SPEC_UINT64 (src);
    return g_param_spec_uint64 (name, nick, blurb, s->minimum, s->maximum, s->default_value,
        flags);
  }
  if (G_IS_PARAM_SPEC_DOUBLE (src)) {
    GParamSpecDouble *s = G_PARAM_SPEC_DOUBLE (src);
    return g_param_spec_double (name, nick, blurb, s->minimum, s->maximum, s->default_value,
        flags);
  }
  if (G_IS_PARAM_SPEC_ENUM (src))
    return g_param_spec_enum (name, nick, blurb, type,
        G_PARAM_SPEC_ENUM (src)->default_value, flags);
  if (G_IS_PARAM_SPEC_FLAGS (src))
    return g_param_spec_flags (name, nick, blurb, type,
        G_PARAM_SPEC_FLAGS (src)->default_value, flags);
  g_error ("mcvtbin cannot proxy property %s of type %s", name, g_type_name (type));
  return NULL;
}

static void
install_proxies (GObjectClass *gobject_class)
{
  GObjectClass *child_class[GST_MCVT_BIN_N_PROXIED];

  for (guint c = 0; c < GST_MCVT_BIN_N_PROXIED; c++) {
    GstElementFactory *factory = gst_element_factory_find (child_factories[c]);
    g_assert (factory != NULL);
    child_class[c] = g_type_class_ref (gst_element_factory_get_element_type (factory));
    gst_object_unref (factory);
  }
  for (guint i = 0; i < G_N_ELEMENTS (proxies); i++) {
    GParamSpec *spec = g_object_class_find_property (child_class[proxies[i].child],
        proxies[i].name);
    g_assert (spec != NULL);
    g_object_class_install_property (gobject_class, i + 1, clone_spec (spec));
  }
  for (guint c = 0; c < GST_MCVT_BIN_N_PROXIED; c++)
    g_type_class_unref (child_class[c]);
}

static void
gst_mcvt_bin_set_property (GObject *object, guint prop_id, const GValue *value,
    GParamSpec *pspec)
{
  GstMcvtBin *self = GST_MCVT_BIN (object);

  if (prop_id == 0 || prop_id > G_N_ELEMENTS (proxies)) {
    G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    return;
  }
  /* The child locks its own state. */
  g_object_set_property (G_OBJECT (self->proxied[proxies[prop_id - 1].child]),
      proxies[prop_id - 1].name, value);
}

static void
gst_mcvt_bin_get_property (GObject *object, guint prop_id, GValue *value,
    GParamSpec *pspec)
{
  GstMcvtBin *self = GST_MCVT_BIN (object);

  if (prop_id == 0 || prop_id > G_N_ELEMENTS (proxies)) {
    G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    return;
  }
  g_object_get_property (G_OBJECT (self->proxied[proxies[prop_id - 1].child]),
      proxies[prop_id - 1].name, value);
}

static gboolean
gst_mcvt_bin_init_action (GstMcvtBin *self, gdouble x, gdouble y, gdouble w, gdouble h)
{
  gboolean ok = FALSE;

  g_signal_emit_by_name (self->proxied[GST_MCVT_BIN_FEATURES], "init", x, y, w, h, &ok);
  return ok;
}

static void
gst_mcvt_bin_cancel_action (GstMcvtBin *self)
{
  g_signal_emit_by_name (self->proxied[GST_MCVT_BIN_FEATURES], "cancel");
}

/* ------------------------------------------------------------ messages */

static gboolean
is_track_message (GstMessage *message)
{
  const GstStructure *s;

  if (GST_MESSAGE_TYPE (message) != GST_MESSAGE_ELEMENT
      || !(s = gst_message_get_structure (message)))
    return FALSE;
  for (guint i = 0; i < G_N_ELEMENTS (track_messages); i++)
    if (gst_structure_has_name (s, track_messages[i]))
      return TRUE;
  return FALSE;
}

/* A child's track message goes on as the bin's: the same structure and
 * seqnum, the bin as its source. */
static void
gst_mcvt_bin_handle_message (GstBin *bin, GstMessage *message)
{
  if (GST_MESSAGE_SRC (message) != GST_OBJECT (bin) && is_track_message (message)) {
    GstMessage *own = gst_message_new_element (GST_OBJECT (bin),
        gst_structure_copy (gst_message_get_structure (message)));

    gst_message_set_seqnum (own, gst_message_get_seqnum (message));
    gst_message_unref (message);
    message = own;
  }
  GST_BIN_CLASS (gst_mcvt_bin_parent_class)->handle_message (bin, message);
}

/* The verifier's fakesink plays from the bin's READY -> PAUSED on, before
 * any frame flows, and stops with the bin (see the section comment). */
static GstStateChangeReturn
gst_mcvt_bin_change_state (GstElement *element, GstStateChange transition)
{
  GstMcvtBin *self = GST_MCVT_BIN (element);
  GstStateChangeReturn ret;

  if (transition == GST_STATE_CHANGE_NULL_TO_READY && self->missing) {
    GST_ELEMENT_ERROR (self, CORE, MISSING_PLUGIN, ("mcvtbin needs the element \"%s\", "
            "which is not installed", self->missing), ("it is one of GStreamer's core "
            "elements (Debian: libgstreamer1.0-0); check GST_PLUGIN_SYSTEM_PATH"));
    return GST_STATE_CHANGE_FAILURE;
  }
  if (transition == GST_STATE_CHANGE_READY_TO_PAUSED
      && gst_element_set_state (self->verify_sink, GST_STATE_PLAYING) == GST_STATE_CHANGE_FAILURE)
    return GST_STATE_CHANGE_FAILURE;
  ret = GST_ELEMENT_CLASS (gst_mcvt_bin_parent_class)->change_state (element, transition);
  if (transition == GST_STATE_CHANGE_PAUSED_TO_READY)
    gst_element_set_state (self->verify_sink, GST_STATE_READY);
  else if (transition == GST_STATE_CHANGE_READY_TO_NULL)
    gst_element_set_state (self->verify_sink, GST_STATE_NULL);
  return ret;
}

/* ------------------------------------------------------------- class */

static void
gst_mcvt_bin_class_init (GstMcvtBinClass *klass)
{
  GObjectClass *gobject_class = G_OBJECT_CLASS (klass);
  GstElementClass *element_class = GST_ELEMENT_CLASS (klass);
  GstBinClass *bin_class = GST_BIN_CLASS (klass);

  gobject_class->set_property = gst_mcvt_bin_set_property;
  gobject_class->get_property = gst_mcvt_bin_get_property;
  element_class->change_state = gst_mcvt_bin_change_state;
  bin_class->handle_message = gst_mcvt_bin_handle_message;
  install_proxies (gobject_class);

  /**
   * GstMcvtBin::init:
   * @self: the element
   * @x, @y, @w, @h: the box in frame pixels
   *
   * mcvtfeatures' "init": starts the track again on the box, on the next frame.
   */
  gst_mcvt_bin_signals[SIGNAL_INIT] = mcvt_init_signal_new (G_TYPE_FROM_CLASS (klass),
      G_CALLBACK (gst_mcvt_bin_init_action));
  /**
   * GstMcvtBin::cancel:
   * @self: the element
   *
   * mcvtfeatures' "cancel": stops the track on the next frame; the bin
   * posts "mcvt-cancel".
   */
  gst_mcvt_bin_signals[SIGNAL_CANCEL] = mcvt_init_cancel_signal_new (G_TYPE_FROM_CLASS
      (klass), G_CALLBACK (gst_mcvt_bin_cancel_action));

  gst_element_class_set_static_metadata (element_class, "MCVT stage by stage",
      "Filter/Analyzer/Video",
      "The MCVT stage elements with the Siamese verifier on its own branch and thread, in "
      "sync or async mode. Example: gst-launch-1.0 videotestsrc num-buffers=60 pattern=ball "
      "! video/x-raw,width=320,height=240,framerate=120/1 ! mcvtbin init-box=135,95,50,50 "
      "track-id=1 mode=sync ! mcvtresults location=ball-bin.txt ! fakesink",
      "The mcvt project");
  gst_element_class_add_static_pad_template (element_class, &sink_template);
  gst_element_class_add_static_pad_template (element_class, &src_template);

  GST_DEBUG_CATEGORY_INIT (gst_mcvt_bin_debug, "mcvtbin", 0, "MCVT stage by stage");
}

/* The child made from @factory, or NULL when @factory is not installed
 * (tee, queue and fakesink are GStreamer's core elements: a registry
 * without them, e.g. GST_PLUGIN_SYSTEM_PATH naming only this plugin's
 * folder): the bin is still made, so that gst-inspect-1.0 shows it, and
 * refuses to start, naming the element. */
static GstElement *
add_child (GstMcvtBin *self, const gchar *factory)
{
  GstElement *e = gst_element_factory_make (factory, NULL);

  if (!e) {
    if (!self->missing)
      self->missing = factory;
    return NULL;
  }
  gst_bin_add (GST_BIN (self), e);
  return e;
}

/* A ghost of @child's pad @name, or one without a target when the child is
 * missing. */
static void
ghost (GstMcvtBin *self, GstElement *child, const gchar *name, GstStaticPadTemplate *templ)
{
  GstPad *target = child ? gst_element_get_static_pad (child, name) : NULL;
  GstPadTemplate *t = gst_static_pad_template_get (templ);

  gst_element_add_pad (GST_ELEMENT (self), target
      ? gst_ghost_pad_new_from_template (name, target, t)
      : gst_ghost_pad_new_no_target_from_template (name, t));
  gst_object_unref (t);
  if (target)
    gst_object_unref (target);
}

static void
gst_mcvt_bin_init (GstMcvtBin *self)
{
  GstElement *features = add_child (self, "mcvtfeatures");
  GstElement *cftrack = add_child (self, "mcvtcftrack");
  GstElement *fusion = add_child (self, "mcvtfusion");
  GstElement *gate = add_child (self, "mcvtgate");
  GstElement *tee = add_child (self, "tee");
  GstElement *queue = add_child (self, "queue");
  GstElement *verify = add_child (self, "mcvtverify");
  GstElement *sink = add_child (self, "fakesink");
  GstElement *update = add_child (self, "mcvtupdate");

  self->proxied[GST_MCVT_BIN_FEATURES] = features;
  self->proxied[GST_MCVT_BIN_FUSION] = fusion;
  self->proxied[GST_MCVT_BIN_GATE] = gate;
  self->proxied[GST_MCVT_BIN_VERIFY] = verify;
  self->proxied[GST_MCVT_BIN_UPDATE] = update;
  if (self->missing) {
    ghost (self, NULL, "sink", &sink_template);
    ghost (self, NULL, "src", &src_template);
    return;
  }

  /* One frame waits for the verifier, the older one is dropped for a newer. */
  g_object_set (queue, "leaky", 2, "max-size-buffers", 1, "max-size-bytes", 0,
      "max-size-time", (guint64) 0, NULL);
  /* The last sample would keep a frame, and with it the context, alive. */
  g_object_set (sink, "sync", FALSE, "async", FALSE, "enable-last-sample", FALSE, NULL);
  gst_element_set_locked_state (sink, TRUE);
  self->verify_sink = sink;
  /* The verifier's branch first: the tee pushes to its pads in this order. */
  if (!gst_element_link_many (features, cftrack, fusion, gate, tee, queue, verify, sink, NULL)
      || !gst_element_link (tee, update))
    g_error ("mcvtbin: cannot link its children");
  ghost (self, features, "sink", &sink_template);
  ghost (self, update, "src", &src_template);
}
