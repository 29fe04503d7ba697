/**
 * SECTION:element-mcvtselect
 * @title: mcvtselect
 *
 * Target selection from the ground station, on the board: listens on UDP
 * #GstMcvtSelect:port for the ground's commands (one datagram each, text:
 * "MCVT1 SELECT <frame-time> <x> <y> <w> <h>", "MCVT1 POINT <frame-time>
 * <x> <y>", "MCVT1 CANCEL"; docs/ground-station.md), and starts or cancels
 * the tracker named #GstMcvtSelect:tracker (an mcvttrack or mcvtbin right
 * after this element, no queue between) through its "init" and "cancel"
 * action signals.
 *
 * The ground draws its box on a frame it saw some time ago: the frame is
 * named by its capture time, which the KLV carries (ST 0601 tag 2; this
 * element attaches it to every frame as a timestamp/x-unix reference
 * timestamp meta, which mcvtklvenc writes). So the element keeps copies
 * of the last #GstMcvtSelect:history frames, and on the next frame after
 * a command: starts the track on the frame named, or the nearest one it
 * still has, pushes the frames from there up to the current one through
 * the tracker again (marked, and dropped by a probe on the tracker's source
 * pad, so nothing after the tracker sees them twice), then the current
 * frame, which carries the new track. A POINT gets a box of
 * #GstMcvtSelect:point-box-size around it. Each command applied posts an
 * element message "mcvt-select" (fields action, requested-time,
 * frame-time, pts, box, replayed); a bad datagram is a warning (the first
 * 10) and changes nothing.
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 videotestsrc num-buffers=60 pattern=ball ! video/x-raw,width=320,height=240,framerate=120/1 ! mcvtselect tracker=t port=0 ! mcvttrack name=t init-box=135,95,50,50 ! mcvtresults location=ball-select.txt ! fakesink
 * ]|
 * Tracks the ball, listening for the ground's commands on a port the system
 * picks (port=5601: "echo MCVT1 CANCEL > /dev/udp/BOARD/5601" cancels it).
 */
#include "gstmcvtselect.h"

#include "mcvtbox.h"
#include "mcvtcapturetime.h"
#include "mcvtprops.h"
#include "mcvttrackerref.h"
#include "mcvtwarnings.h"

GST_DEBUG_CATEGORY_STATIC (gst_mcvt_select_debug);
#define GST_CAT_DEFAULT gst_mcvt_select_debug

#define DEFAULT_PROP_PORT 5601
#define DEFAULT_PROP_ADDRESS "0.0.0.0"
#define DEFAULT_PROP_HISTORY 30
#define DEFAULT_PROP_POINT_BOX_SIZE "64,64"
/* The custom meta that marks a frame pushed a second time. */
#define REPLAY_META "McvtReplayMeta"

enum {
  PROP_0,
  PROP_PORT,
  PROP_ADDRESS,
  PROP_TRACKER,
  PROP_HISTORY,
  PROP_POINT_BOX_SIZE,
  PROP_BOUND_PORT,
  PROP_SELECTIONS,
  PROP_RECEIVED,
};

#define CAPS "video/x-raw(ANY)"

static GstStaticPadTemplate sink_template = GST_STATIC_PAD_TEMPLATE ("sink",
    GST_PAD_SINK, GST_PAD_ALWAYS, GST_STATIC_CAPS (CAPS));
static GstStaticPadTemplate src_template = GST_STATIC_PAD_TEMPLATE ("src",
    GST_PAD_SRC, GST_PAD_ALWAYS, GST_STATIC_CAPS (CAPS));

G_DEFINE_TYPE (GstMcvtSelect, gst_mcvt_select, GST_TYPE_ELEMENT);
GST_ELEMENT_REGISTER_DEFINE (mcvtselect, "mcvtselect", GST_RANK_NONE, GST_TYPE_MCVT_SELECT);

/* A frame kept: our own copy (a camera's few pool buffers must go back
 * to it) and its capture time. */
typedef struct {
  GstBuffer *copy;
  guint64 time_us;
} GstMcvtSelectFrame;

static void
frame_free (gpointer data)
{
  GstMcvtSelectFrame *f = data;

  gst_buffer_unref (f->copy);
  g_free (f);
}

static const GstMetaInfo *
replay_meta_info (void)
{
  static const GstMetaInfo *info;

  if (g_once_init_enter (&info)) {
    const gchar *tags[] = { NULL };
    g_once_init_leave (&info, gst_meta_register_custom (REPLAY_META, tags, NULL, NULL, NULL));
  }
  return info;
}

/* ------------------------------------------------------------ listener */

static void
warn_datagram (GstMcvtSelect *self, const gchar *from, const gchar *why)
{
  McvtWarningFate fate = mcvt_warning_count (&self->warnings, GST_OBJECT_GET_LOCK (self));

  if (fate == MCVT_WARNING_LOG) {
    GST_DEBUG_OBJECT (self, "datagram from %s ignored: %s", from, why);
    return;
  }
  GST_ELEMENT_WARNING (self, STREAM, FORMAT, ("Datagram from %s ignored: %s%s", from, why,
          fate == MCVT_WARNING_POST_LAST ? " (further bad datagrams are only logged)" : ""),
      (NULL));
}

static gchar *
address_text (GSocketAddress *address)
{
  gchar *ip, *text;

  if (!G_IS_INET_SOCKET_ADDRESS (address))
    return g_strdup ("?");
  ip = g_inet_address_to_string (g_inet_socket_address_get_address
      (G_INET_SOCKET_ADDRESS (address)));
  text = g_strdup_printf ("%s:%u", ip,
      g_inet_socket_address_get_port (G_INET_SOCKET_ADDRESS (address)));
  g_free (ip);
  return text;
}

/* The port the socket is bound to (the system's pick for port 0). */
static guint
bound_port (GSocket *socket)
{
  GSocketAddress *a = g_socket_get_local_address (socket, NULL);
  guint port = a ? g_inet_socket_address_get_port (G_INET_SOCKET_ADDRESS (a)) : 0;

  g_clear_object (&a);
  return port;
}

/* The listener's thread: each command replaces the one not yet applied
 * (the operator's last word counts). */
static gpointer
listen_thread (gpointer data)
{
  GstMcvtSelect *self = data;
  gchar buf[MCVT_SELECT_MAX_LENGTH + 1];

  for (;;) {
    GSocketAddress *from = NULL;
    GError *err = NULL;
    McvtSelectCommand command;
    gchar *why = NULL, *who;
    gssize n = g_socket_receive_from (self->socket, &from, buf, sizeof buf,
        self->cancellable, &err);

    if (n < 0) {
      gboolean cancelled = g_error_matches (err, G_IO_ERROR, G_IO_ERROR_CANCELLED);
      if (!cancelled)
        GST_ELEMENT_WARNING (self, RESOURCE, READ, ("The selection port stopped: %s",
                err->message), (NULL));
      g_error_free (err);
      return NULL;
    }
    who = address_text (from);
    g_clear_object (&from);
    if (mcvt_select_parse (buf, n, &command, &why)) {
      GST_INFO_OBJECT (self, "%s from %s", mcvt_select_action_name (command.action), who);
      GST_OBJECT_LOCK (self);
      self->command = command;
      self->has_command = TRUE;
      self->received++;
      GST_OBJECT_UNLOCK (self);
    } else {
      warn_datagram (self, who, why);
      g_free (why);
    }
    g_free (who);
  }
}

static gboolean
start_listener (GstMcvtSelect *self, const gchar *address, guint port)
{
  GInetAddress *inet = g_inet_address_new_from_string (address);
  GSocketAddress *sa;
  GError *err = NULL;

  if (!inet) {
    GST_ELEMENT_ERROR (self, RESOURCE, SETTINGS, ("address \"%s\" is not an IP address",
            address), (NULL));
    return FALSE;
  }
  sa = g_inet_socket_address_new (inet, port);
  self->socket = g_socket_new (g_inet_address_get_family (inet), G_SOCKET_TYPE_DATAGRAM,
      G_SOCKET_PROTOCOL_UDP, &err);
  g_object_unref (inet);
  /* No reuse: on UDP it would set SO_REUSEPORT, and a second process on
   * the port would share the commands silently instead of failing here. */
  if (!self->socket || !g_socket_bind (self->socket, sa, FALSE, &err)) {
    GST_ELEMENT_ERROR (self, RESOURCE, OPEN_READ, ("Cannot listen on UDP %s:%u: %s",
            address, port, err->message), (NULL));
    g_error_free (err);
    g_object_unref (sa);
    g_clear_object (&self->socket);
    return FALSE;
  }
  g_object_unref (sa);
  GST_OBJECT_LOCK (self);
  self->bound_port = bound_port (self->socket);
  GST_OBJECT_UNLOCK (self);
  GST_INFO_OBJECT (self, "listening on UDP %s:%u", address, self->bound_port);
  self->cancellable = g_cancellable_new ();
  self->thread = g_thread_new ("mcvtselect", listen_thread, self);
  return TRUE;
}

static void
stop_listener (GstMcvtSelect *self)
{
  if (self->cancellable)
    g_cancellable_cancel (self->cancellable);
  if (self->thread)
    g_thread_join (self->thread);
  self->thread = NULL;
  g_clear_object (&self->cancellable);
  GST_OBJECT_LOCK (self);
  self->bound_port = 0;
  GST_OBJECT_UNLOCK (self);
  if (self->socket)
    g_socket_close (self->socket, NULL);
  g_clear_object (&self->socket);
}

/* ------------------------------------------------------------- tracker */

/* Frames pushed again to catch up stop at the tracker. */
static GstPadProbeReturn
drop_replays (GstPad *pad, GstPadProbeInfo *info, gpointer data)
{
  GstBuffer *buf = GST_PAD_PROBE_INFO_BUFFER (info);

  return gst_buffer_get_custom_meta (buf, REPLAY_META) ? GST_PAD_PROBE_DROP
      : GST_PAD_PROBE_OK;
}

static gboolean
attach_tracker (GstMcvtSelect *self, const gchar *name)
{
  if (!(self->tracker_element = mcvt_tracker_ref_find (GST_ELEMENT (self), name,
              "name the mcvttrack or mcvtbin right after mcvtselect, e.g. mcvtselect "
              "tracker=t ! mcvtbin name=t")))
    return FALSE;
  self->tracker_src = gst_element_get_static_pad (self->tracker_element, "src");
  if (!self->tracker_src) {
    GST_ELEMENT_ERROR (self, RESOURCE, SETTINGS, ("The tracker \"%s\" has no src pad", name),
        (NULL));
    gst_clear_object (&self->tracker_element);
    return FALSE;
  }
  self->probe_id = gst_pad_add_probe (self->tracker_src, GST_PAD_PROBE_TYPE_BUFFER,
      drop_replays, NULL, NULL);
  return TRUE;
}

static void
detach_tracker (GstMcvtSelect *self)
{
  if (self->tracker_src && self->probe_id)
    gst_pad_remove_probe (self->tracker_src, self->probe_id);
  self->probe_id = 0;
  gst_clear_object (&self->tracker_src);
  gst_clear_object (&self->tracker_element);
}

/* --------------------------------------------------------------- frame */

/* The kept frame nearest in time to @time_us (0: the newest). */
static GList *
nearest_frame (GstMcvtSelect *self, guint64 time_us)
{
  GList *best = g_queue_peek_tail_link (&self->frames);
  guint64 best_d = G_MAXUINT64;

  if (time_us == 0)
    return best;
  for (GList *l = self->frames.head; l; l = l->next) {
    GstMcvtSelectFrame *f = l->data;
    guint64 d = f->time_us > time_us ? f->time_us - time_us : time_us - f->time_us;
    if (d < best_d)
      best = l, best_d = d;
  }
  return best;
}

static void
post_selected (GstMcvtSelect *self, const McvtSelectCommand *c, const GstMcvtSelectFrame *f,
    const GstMcvtBox *box, guint replayed)
{
  GstStructure *s = gst_structure_new ("mcvt-select",
      "action", G_TYPE_STRING, mcvt_select_action_name (c->action),
      "requested-time", G_TYPE_UINT64, c->frame_time_us,
      "frame-time", G_TYPE_UINT64, f->time_us,
      "pts", G_TYPE_UINT64, GST_BUFFER_PTS (f->copy),
      "replayed", G_TYPE_UINT, replayed, NULL);

  if (box) {
    GValue v = G_VALUE_INIT;
    mcvt_box_to_value (box, &v);
    gst_structure_take_value (s, "box", &v);
  }
  gst_element_post_message (GST_ELEMENT (self), gst_message_new_element (GST_OBJECT (self), s));
}

/* Pushes the kept frames from @from up to the current one (the newest,
 * not included) again, marked so that the tracker's probe drops them. */
static GstFlowReturn
replay (GstMcvtSelect *self, GList *from, guint *replayed)
{
  GstFlowReturn ret = GST_FLOW_OK;

  *replayed = 0;
  for (GList *l = from; l && l != self->frames.tail && ret == GST_FLOW_OK; l = l->next) {
    GstBuffer *again = gst_buffer_copy (((GstMcvtSelectFrame *) l->data)->copy);

    gst_buffer_add_custom_meta (again, REPLAY_META);
    ret = gst_pad_push (self->srcpad, again);
    (*replayed)++;
  }
  return ret;
}

static GstFlowReturn
apply_select (GstMcvtSelect *self, const McvtSelectCommand *c, gdouble pw, gdouble ph)
{
  GList *from = nearest_frame (self, c->frame_time_us);
  GstMcvtSelectFrame *f = from->data;
  GstMcvtBox box = { c->x, c->y, c->w, c->h };
  guint replayed = 0;
  GstFlowReturn ret;

  if (c->action == MCVT_SELECT_POINT)
    box = mcvt_box_centred_at (c->x, c->y, pw, ph);
  if (!mcvt_tracker_ref_init (self->tracker_element, &box)) {
    GST_ELEMENT_WARNING (self, STREAM, FAILED, ("The tracker refused the box %g,%g,%g,%g "
            "(less than half of it in the frame?)", box.x, box.y, box.width, box.height),
        (NULL));
    return GST_FLOW_OK;
  }
  GST_OBJECT_LOCK (self);
  self->selections++;
  GST_OBJECT_UNLOCK (self);
  ret = replay (self, from, &replayed);
  GST_INFO_OBJECT (self, "track started on the frame of %" G_GUINT64_FORMAT " us (asked: %"
      G_GUINT64_FORMAT "), %u frames replayed", f->time_us, c->frame_time_us, replayed);
  post_selected (self, c, f, &box, replayed);
  return ret;
}

/* The command received since the last frame, if any: applied before this
 * frame (the newest kept) goes on. */
static GstFlowReturn
apply_command (GstMcvtSelect *self)
{
  McvtSelectCommand c;
  gboolean has;
  gdouble pw, ph;

  GST_OBJECT_LOCK (self);
  has = self->has_command;
  c = self->command;
  pw = self->point_w;
  ph = self->point_h;
  self->has_command = FALSE;
  GST_OBJECT_UNLOCK (self);
  if (!has)
    return GST_FLOW_OK;
  if (c.action != MCVT_SELECT_CANCEL)
    return apply_select (self, &c, pw, ph);
  mcvt_tracker_ref_cancel (self->tracker_element);
  GST_OBJECT_LOCK (self);
  self->selections++;
  GST_OBJECT_UNLOCK (self);
  post_selected (self, &c, g_queue_peek_tail (&self->frames), NULL, 0);
  return GST_FLOW_OK;
}

/* Keeps a copy of @buf, the newest; FALSE when it cannot be copied (out of
 * memory, memory that cannot be mapped): then it is not kept, warned about
 * once per run. */
static gboolean
keep_frame (GstMcvtSelect *self, GstBuffer *buf, guint64 time_us, guint history)
{
  GstBuffer *copy = gst_buffer_copy_deep (buf);
  GstMcvtSelectFrame *f;

  if (!copy) {
    if (!self->copy_failed)
      GST_ELEMENT_WARNING (self, RESOURCE, NO_SPACE_LEFT, ("Cannot copy the frame of %"
              GST_TIME_FORMAT " to keep it: frames that cannot be copied are not kept, and "
              "a command waits for the next one that is", GST_TIME_ARGS (GST_BUFFER_PTS (buf))),
          (NULL));
    self->copy_failed = TRUE;
    return FALSE;
  }
  f = g_new (GstMcvtSelectFrame, 1);
  f->copy = copy;
  f->time_us = time_us;
  g_queue_push_tail (&self->frames, f);
  while (self->frames.length > history)
    frame_free (g_queue_pop_head (&self->frames));
  return TRUE;
}

static GstFlowReturn
gst_mcvt_select_chain (GstPad *pad, GstObject *parent, GstBuffer *buf)
{
  GstMcvtSelect *self = GST_MCVT_SELECT (parent);
  GstFlowReturn ret;
  guint64 time_us;
  guint history;

  GST_OBJECT_LOCK (self);
  history = self->history;
  GST_OBJECT_UNLOCK (self);
  time_us = mcvt_capture_time_ensure (GST_ELEMENT (self), &self->segment, &buf);
  /* a command is applied on a frame kept: the newest kept is the current */
  if (!keep_frame (self, buf, time_us, history))
    return gst_pad_push (self->srcpad, buf);
  ret = apply_command (self);
  if (ret != GST_FLOW_OK) {
    gst_buffer_unref (buf);
    return ret;
  }
  return gst_pad_push (self->srcpad, buf);
}

/* --------------------------------------------------------------- events */

static gboolean
gst_mcvt_select_sink_event (GstPad *pad, GstObject *parent, GstEvent *event)
{
  GstMcvtSelect *self = GST_MCVT_SELECT (parent);

  switch (GST_EVENT_TYPE (event)) {
    case GST_EVENT_SEGMENT:
      gst_event_copy_segment (event, &self->segment);
      break;
    case GST_EVENT_FLUSH_STOP:
      /* the frames before a flush are not the stream's any more */
      g_queue_clear_full (&self->frames, frame_free);
      gst_segment_init (&self->segment, GST_FORMAT_TIME);
      break;
    default:
      break;
  }
  return gst_pad_event_default (pad, parent, event);
}

static gboolean
start (GstMcvtSelect *self)
{
  gchar *address, *tracker;
  guint port;
  gboolean ok;

  GST_OBJECT_LOCK (self);
  address = g_strdup (self->address);
  tracker = g_strdup (self->tracker);
  port = self->port;
  self->has_command = FALSE;
  self->selections = 0;
  self->received = 0;
  self->warnings = 0;
  self->copy_failed = FALSE;
  GST_OBJECT_UNLOCK (self);
  gst_segment_init (&self->segment, GST_FORMAT_TIME);
  ok = attach_tracker (self, tracker) && start_listener (self, address, port);
  if (!ok)
    detach_tracker (self);
  g_free (address);
  g_free (tracker);
  return ok;
}

/* Undoes start(); harmless when it did not run. */
static void
stop (GstMcvtSelect *self)
{
  stop_listener (self);
  detach_tracker (self);
  g_queue_clear_full (&self->frames, frame_free);
}

static GstStateChangeReturn
gst_mcvt_select_change_state (GstElement *element, GstStateChange transition)
{
  GstMcvtSelect *self = GST_MCVT_SELECT (element);
  GstStateChangeReturn ret;

  if (transition == GST_STATE_CHANGE_READY_TO_PAUSED && !start (self))
    return GST_STATE_CHANGE_FAILURE;
  ret = GST_ELEMENT_CLASS (gst_mcvt_select_parent_class)->change_state (element, transition);
  /* stopped, or the start undone when the parent class refused it */
  if (transition == GST_STATE_CHANGE_PAUSED_TO_READY
      || (transition == GST_STATE_CHANGE_READY_TO_PAUSED && ret == GST_STATE_CHANGE_FAILURE))
    stop (self);
  return ret;
}

/* ----------------------------------------------------------- properties */

static void
gst_mcvt_select_set_property (GObject *object, guint prop_id, const GValue *value,
    GParamSpec *pspec)
{
  GstMcvtSelect *self = GST_MCVT_SELECT (object);
  gdouble w, h;

  if (!mcvt_props_settable (GST_ELEMENT (self), pspec))
    return;
  GST_OBJECT_LOCK (self);
  switch (prop_id) {
    case PROP_PORT:
      self->port = g_value_get_uint (value);
      break;
    case PROP_ADDRESS:
      g_free (self->address);
      self->address = g_value_dup_string (value);
      break;
    case PROP_TRACKER:
      g_free (self->tracker);
      self->tracker = g_value_dup_string (value);
      break;
    case PROP_HISTORY:
      self->history = g_value_get_uint (value);
      break;
    case PROP_POINT_BOX_SIZE:
      if (mcvt_box_parse_size (g_value_get_string (value), &w, &h)) {
        self->point_w = w;
        self->point_h = h;
      } else {
        g_warning ("mcvtselect: point-box-size \"%s\" is not \"w,h\" (two numbers above 0)",
            g_value_get_string (value));
      }
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK (self);
}

static void
gst_mcvt_select_get_property (GObject *object, guint prop_id, GValue *value,
    GParamSpec *pspec)
{
  GstMcvtSelect *self = GST_MCVT_SELECT (object);

  GST_OBJECT_LOCK (self);
  switch (prop_id) {
    case PROP_PORT:
      g_value_set_uint (value, self->port);
      break;
    case PROP_ADDRESS:
      g_value_set_string (value, self->address);
      break;
    case PROP_TRACKER:
      g_value_set_string (value, self->tracker);
      break;
    case PROP_HISTORY:
      g_value_set_uint (value, self->history);
      break;
    case PROP_POINT_BOX_SIZE:
      g_value_take_string (value, g_strdup_printf ("%g,%g", self->point_w, self->point_h));
      break;
    case PROP_BOUND_PORT:
      g_value_set_uint (value, self->bound_port);
      break;
    case PROP_SELECTIONS:
      g_value_set_uint64 (value, self->selections);
      break;
    case PROP_RECEIVED:
      g_value_set_uint64 (value, self->received);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK (self);
}

/* A running element unreffed without going to NULL: its thread and socket
 * would outlive it. */
static void
gst_mcvt_select_dispose (GObject *object)
{
  stop (GST_MCVT_SELECT (object));
  G_OBJECT_CLASS (gst_mcvt_select_parent_class)->dispose (object);
}

static void
gst_mcvt_select_finalize (GObject *object)
{
  GstMcvtSelect *self = GST_MCVT_SELECT (object);

  g_free (self->address);
  g_free (self->tracker);
  g_queue_clear_full (&self->frames, frame_free);
  G_OBJECT_CLASS (gst_mcvt_select_parent_class)->finalize (object);
}

static void
install_properties (GObjectClass *gobject_class)
{
  const GParamFlags at_start = G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS
      | GST_PARAM_MUTABLE_READY;
  const GParamFlags ro = G_PARAM_READABLE | G_PARAM_STATIC_STRINGS;

  g_object_class_install_property (gobject_class, PROP_PORT,
      g_param_spec_uint ("port", "Port", "UDP port to listen on for the ground's commands; "
          "0: one the system picks (bound-port says which); read at start", 0, 65535,
          DEFAULT_PROP_PORT, at_start));
  g_object_class_install_property (gobject_class, PROP_ADDRESS,
      g_param_spec_string ("address", "Address", "Local IP address to listen on (0.0.0.0: "
          "all; :: for IPv6); read at start", DEFAULT_PROP_ADDRESS, at_start));
  g_object_class_install_property (gobject_class, PROP_TRACKER,
      g_param_spec_string ("tracker", "Tracker", "Name of the mcvttrack or mcvtbin right "
          "after this element that the commands start and cancel; read at start", NULL,
          at_start));
  g_object_class_install_property (gobject_class, PROP_HISTORY,
      g_param_spec_uint ("history", "History", "Frames kept for a selection on a frame "
          "the ground saw late; 1: none but the current; each is a deep copy (1280x720 "
          "I420: 1.4 MB a frame, so the default 30 holds about 41 MB); read at start", 1, 1000,
          DEFAULT_PROP_HISTORY, at_start));
  g_object_class_install_property (gobject_class, PROP_POINT_BOX_SIZE,
      g_param_spec_string ("point-box-size", "Point box size", "\"w,h\" of the box a POINT "
          "command starts the track on, centred on the point; may change while playing",
          DEFAULT_PROP_POINT_BOX_SIZE,
          G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING));
  g_object_class_install_property (gobject_class, PROP_BOUND_PORT,
      g_param_spec_uint ("bound-port", "Bound port", "The UDP port listened on while "
          "running (0 when not)", 0, 65535, 0, ro));
  g_object_class_install_property (gobject_class, PROP_SELECTIONS,
      g_param_spec_uint64 ("selections", "Selections", "Commands applied since start: "
          "selections the tracker took and cancels (a box it refused is not counted)", 0,
          G_MAXUINT64, 0, ro));
  g_object_class_install_property (gobject_class, PROP_RECEIVED,
      g_param_spec_uint64 ("received", "Received", "Well-formed commands received since "
          "start; each is applied before the next frame, and one received before the "
          "last was applied replaces it", 0, G_MAXUINT64, 0, ro));
}

static void
gst_mcvt_select_class_init (GstMcvtSelectClass *klass)
{
  GObjectClass *gobject_class = G_OBJECT_CLASS (klass);
  GstElementClass *element_class = GST_ELEMENT_CLASS (klass);

  gobject_class->set_property = gst_mcvt_select_set_property;
  gobject_class->get_property = gst_mcvt_select_get_property;
  gobject_class->dispose = gst_mcvt_select_dispose;
  gobject_class->finalize = gst_mcvt_select_finalize;
  install_properties (gobject_class);

  gst_element_class_set_static_metadata (element_class, "MCVT target selection",
      "Filter/Video",
      "Listens on UDP for the ground station's target selection (MCVT1 SELECT / POINT / "
      "CANCEL) and starts or cancels the tracker after it on the frame the ground named, "
      "or the nearest one kept, replaying the frames since so the track catches up; "
      "stamps each frame with its capture time. Example: gst-launch-1.0 videotestsrc "
      "num-buffers=60 pattern=ball ! video/x-raw,width=320,height=240,framerate=120/1 ! "
      "mcvtselect tracker=t port=0 ! mcvttrack name=t init-box=135,95,50,50 ! "
      "mcvtresults location=ball-select.txt ! fakesink",
      "The mcvt project");
  gst_element_class_add_static_pad_template (element_class, &sink_template);
  gst_element_class_add_static_pad_template (element_class, &src_template);
  element_class->change_state = GST_DEBUG_FUNCPTR (gst_mcvt_select_change_state);

  replay_meta_info ();
  GST_DEBUG_CATEGORY_INIT (gst_mcvt_select_debug, "mcvtselect", 0, "MCVT target selection");
}

static void
gst_mcvt_select_init (GstMcvtSelect *self)
{
  self->port = DEFAULT_PROP_PORT;
  self->address = g_strdup (DEFAULT_PROP_ADDRESS);
  self->history = DEFAULT_PROP_HISTORY;
  mcvt_box_parse_size (DEFAULT_PROP_POINT_BOX_SIZE, &self->point_w, &self->point_h);
  g_queue_init (&self->frames);

  self->sinkpad = gst_pad_new_from_static_template (&sink_template, "sink");
  gst_pad_set_chain_function (self->sinkpad, GST_DEBUG_FUNCPTR (gst_mcvt_select_chain));
  gst_pad_set_event_function (self->sinkpad, GST_DEBUG_FUNCPTR (gst_mcvt_select_sink_event));
  GST_PAD_SET_PROXY_CAPS (self->sinkpad);
  GST_PAD_SET_PROXY_ALLOCATION (self->sinkpad);
  gst_element_add_pad (GST_ELEMENT (self), self->sinkpad);

  self->srcpad = gst_pad_new_from_static_template (&src_template, "src");
  GST_PAD_SET_PROXY_CAPS (self->srcpad);
  GST_PAD_SET_PROXY_ALLOCATION (self->srcpad);
  gst_element_add_pad (GST_ELEMENT (self), self->srcpad);
}
