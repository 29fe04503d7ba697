/**
 * SECTION:element-mcvtgpio
 * @title: mcvtgpio
 *
 * Puts a track's state on GPIO lines and lets a GPIO input start or cancel
 * the track, for a drone or gimbal controller, an LED or a button wired to
 * the board (libgpiod: the 1.x API, or the 2.x one, whichever the plugin
 * was built with). Placed after mcvttrack or mcvtbin; buffers pass
 * unchanged.
 *
 * Outputs: tracking-line is active on the frames whose #GstMcvtMeta says
 * tracking, verified, corrected or re-acquired, doubtful-line on doubtful
 * frames, lost-line on lost frames (the first #GstMcvtMeta of the buffer);
 * all are inactive on frames without one (before a track, after a cancel).
 * active-low makes active drive the lines low. The lines are requested
 * inactive when the element starts, stay so until the first frame, and go
 * inactive again at EOS and before they are released at stop.
 *
 * Input: trigger-line is watched on a thread of the element (the
 * streaming thread never waits for it), debounced (the kernel does it with
 * libgpiod 2.x, the element in software with 1.x: a change counts once the
 * line has kept its new level for debounce-ms), and each trigger-edge is
 * carried out on the next frame that passes: trigger-action init-point
 * starts the track on a box of trigger-box-size centred on trigger-point
 * (the frame's centre by default), init-last-box starts it again on the
 * last box of a confirmed frame, cancel stops it. The element does this
 * through the "init" and "cancel" action signals of the element named by
 * tracker (an mcvttrack or mcvtbin in the same pipeline), so a gst-launch
 * line needs no application code; the tracker applies it on the next frame
 * it tracks, and posts its "mcvt-init" or "mcvt-cancel" message.
 *
 * Errors: an absent chip, a line it does not have and a busy line are an
 * element error at start naming them (with on-missing=warn: an element
 * warning, and frames pass without GPIO); so are a missing tracker and
 * settings that contradict each other. The chip is a path (/dev/gpiochip4),
 * a name (gpiochip4), a number (4) or a label (pinctrl-rp1).
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 videotestsrc num-buffers=60 pattern=ball ! video/x-raw,width=320,height=240,framerate=120/1 ! mcvttrack name=t init-box=135,95,50,50 ! mcvtgpio chip=gpiochip0 tracking-line=17 lost-line=27 trigger-line=22 trigger-bias=pull-up tracker=t on-missing=warn ! fakesink
 * ]|
 * Lights GPIO17 while the ball is tracked and GPIO27 once it is lost, and
 * restarts the track on the frame's centre when a button pulls GPIO22 to
 * ground (a Raspberry Pi 4; on a machine without gpiochip0, a warning and
 * the frames pass).
 */
/* clock_gettime() under -std=c11 */
#define _POSIX_C_SOURCE 200809L

#include "gstmcvtgpio.h"

#include <errno.h>
#include <time.h>
#include <unistd.h>

#include <glib-unix.h>

#include "mcvtbox.h"
#include "mcvtprops.h"
#include "mcvttrackerref.h"

GST_DEBUG_CATEGORY_STATIC (gst_mcvt_gpio_debug);
#define GST_CAT_DEFAULT gst_mcvt_gpio_debug

#define DEFAULT_PROP_CHIP NULL
#define DEFAULT_PROP_LINE -1
#define DEFAULT_PROP_ACTIVE_LOW FALSE
#define DEFAULT_PROP_TRIGGER_EDGE MCVT_GPIO_TRIGGER_FALLING
#define DEFAULT_PROP_TRIGGER_BIAS MCVT_GPIO_BIAS_AS_IS
#define DEFAULT_PROP_DEBOUNCE_MS 30
#define DEFAULT_PROP_TRIGGER_ACTION GST_MCVT_GPIO_ACTION_INIT_POINT
#define DEFAULT_PROP_TRIGGER_POINT NULL
#define DEFAULT_PROP_TRIGGER_BOX_SIZE "64,64"
#define DEFAULT_PROP_TRACKER NULL
#define DEFAULT_PROP_ON_MISSING GST_MCVT_GPIO_ON_MISSING_ERROR

enum {
  PROP_0,
  PROP_CHIP,
  PROP_TRACKING_LINE,
  PROP_DOUBTFUL_LINE,
  PROP_LOST_LINE,
  PROP_ACTIVE_LOW,
  PROP_TRIGGER_LINE,
  PROP_TRIGGER_EDGE,
  PROP_TRIGGER_BIAS,
  PROP_DEBOUNCE_MS,
  PROP_TRIGGER_ACTION,
  PROP_TRIGGER_POINT,
  PROP_TRIGGER_BOX_SIZE,
  PROP_TRACKER,
  PROP_ON_MISSING,
};

/* Any video: only the metas are read, and the size for the default
 * trigger point. */
#define CAPS "video/x-raw(ANY)"

static GstStaticPadTemplate sink_template = GST_STATIC_PAD_TEMPLATE ("sink",
    GST_PAD_SINK, GST_PAD_ALWAYS, GST_STATIC_CAPS (CAPS));
static GstStaticPadTemplate src_template = GST_STATIC_PAD_TEMPLATE ("src",
    GST_PAD_SRC, GST_PAD_ALWAYS, GST_STATIC_CAPS (CAPS));

G_DEFINE_TYPE (GstMcvtGpio, gst_mcvt_gpio, GST_TYPE_BASE_TRANSFORM);
GST_ELEMENT_REGISTER_DEFINE (mcvtgpio, "mcvtgpio", GST_RANK_NONE, GST_TYPE_MCVT_GPIO);

/* ---------------------------------------------------------------- enums */

#define GST_TYPE_MCVT_GPIO_TRIGGER_EDGE (gst_mcvt_gpio_trigger_edge_get_type ())
static GType
gst_mcvt_gpio_trigger_edge_get_type (void)
{
  static const GEnumValue values[] = {
    {MCVT_GPIO_TRIGGER_RISING, "The line goes from low to high", "rising"},
    {MCVT_GPIO_TRIGGER_FALLING, "The line goes from high to low", "falling"},
    {MCVT_GPIO_TRIGGER_BOTH, "Either", "both"},
    {0, NULL, NULL},
  };
  static gsize type;

  if (g_once_init_enter (&type))
    g_once_init_leave (&type, g_enum_register_static ("GstMcvtGpioTriggerEdge", values));
  return type;
}

#define GST_TYPE_MCVT_GPIO_BIAS (gst_mcvt_gpio_bias_get_type ())
static GType
gst_mcvt_gpio_bias_get_type (void)
{
  static const GEnumValue values[] = {
    {MCVT_GPIO_BIAS_AS_IS, "Leave the bias as it is", "as-is"},
    {MCVT_GPIO_BIAS_PULL_UP, "Internal pull-up (a button to ground)", "pull-up"},
    {MCVT_GPIO_BIAS_PULL_DOWN, "Internal pull-down (a button to 3.3 V)", "pull-down"},
    {MCVT_GPIO_BIAS_DISABLED, "No internal bias (an external resistor or a driven signal)",
        "disabled"},
    {0, NULL, NULL},
  };
  static gsize type;

  if (g_once_init_enter (&type))
    g_once_init_leave (&type, g_enum_register_static ("GstMcvtGpioBias", values));
  return type;
}

#define GST_TYPE_MCVT_GPIO_ACTION (gst_mcvt_gpio_action_get_type ())
static GType
gst_mcvt_gpio_action_get_type (void)
{
  static const GEnumValue values[] = {
    {GST_MCVT_GPIO_ACTION_INIT_POINT, "Start the track on a box of trigger-box-size centred "
          "on trigger-point", "init-point"},
    {GST_MCVT_GPIO_ACTION_INIT_LAST_BOX, "Start the track again on the last box of a "
          "confirmed frame (tracking, verified, corrected, re-acquired)", "init-last-box"},
    {GST_MCVT_GPIO_ACTION_CANCEL, "Cancel the track", "cancel"},
    {0, NULL, NULL},
  };
  static gsize type;

  if (g_once_init_enter (&type))
    g_once_init_leave (&type, g_enum_register_static ("GstMcvtGpioAction", values));
  return type;
}

#define GST_TYPE_MCVT_GPIO_ON_MISSING (gst_mcvt_gpio_on_missing_get_type ())
static GType
gst_mcvt_gpio_on_missing_get_type (void)
{
  static const GEnumValue values[] = {
    {GST_MCVT_GPIO_ON_MISSING_ERROR, "An element error: the pipeline does not start", "error"},
    {GST_MCVT_GPIO_ON_MISSING_WARN, "An element warning; the frames pass without GPIO", "warn"},
    {0, NULL, NULL},
  };
  static gsize type;

  if (g_once_init_enter (&type))
    g_once_init_leave (&type, g_enum_register_static ("GstMcvtGpioOnMissing", values));
  return type;
}

/* -------------------------------------------------------------- outputs */

/* Drives the outputs to @levels where they differ from the lines' now.
 * A failure is an element error (FALSE), or with on-missing=warn a
 * warning after which the outputs are left alone. */
static gboolean
drive_outputs (GstMcvtGpio *self, const gboolean levels[MCVT_GPIO_N_OUTPUTS],
    GstMcvtGpioOnMissing on_missing)
{
  GError *error = NULL;

  if (!self->lines || self->outputs_failed)
    return TRUE;
  for (guint i = 0; i < MCVT_GPIO_N_OUTPUTS; i++) {
    if (self->outputs[i] < 0 || self->levels[i] == levels[i])
      continue;
    if (!mcvt_gpio_lines_set (self->lines, i, levels[i], &error)) {
      if (on_missing == GST_MCVT_GPIO_ON_MISSING_WARN) {
        GST_ELEMENT_WARNING (self, RESOURCE, WRITE, ("%s", error->message),
            ("on-missing=warn: the output lines are no longer driven"));
        self->outputs_failed = TRUE;
        g_error_free (error);
        return TRUE;
      }
      GST_ELEMENT_ERROR (self, RESOURCE, WRITE, ("%s", error->message), (NULL));
      g_error_free (error);
      return FALSE;
    }
    GST_DEBUG_OBJECT (self, "%s %s", mcvt_gpio_output_name (i), levels[i] ? "active" : "inactive");
    self->levels[i] = levels[i];
  }
  return TRUE;
}

/* ------------------------------------------------------------- trigger */

static guint64
monotonic_ns (void)
{
  struct timespec ts;

  clock_gettime (CLOCK_MONOTONIC, &ts);
  return (guint64) ts.tv_sec * G_GUINT64_CONSTANT (1000000000) + (guint64) ts.tv_nsec;
}

/* A debounced edge: counted for the next frame when it is a trigger-edge. */
static void
note_edge (GstMcvtGpio *self, McvtGpioEdge edge)
{
  if (!mcvt_gpio_edge_triggers (self->watch_edge, edge))
    return;
  GST_INFO_OBJECT (self, "trigger: %s edge", edge == MCVT_GPIO_EDGE_RISING ? "rising" : "falling");
  GST_OBJECT_LOCK (self);
  self->pending_triggers++;
  GST_OBJECT_UNLOCK (self);
}

/* The watcher thread: sleeps in poll() on the input's event fd (and the
 * stop pipe) until an edge comes or the debouncer's pending change
 * is due, so that the streaming thread never waits on the line. */
static gpointer
watch_input (gpointer data)
{
  GstMcvtGpio *self = data;
  GPollFD fds[2] = {{mcvt_gpio_lines_input_fd (self->lines), G_IO_IN, 0},
    {self->stop_pipe[0], G_IO_IN, 0}};
  McvtGpioRawEdge edges[16];
  GError *error = NULL;

  for (;;) {
    gint64 wait = mcvt_debounce_wait_ns (&self->debounce, monotonic_ns ());
    /* Rounded up: woken before the change is due, it would not settle. */
    gint timeout = wait < 0 ? -1 : (gint) MIN ((wait + 999999) / 1000000, G_MAXINT);

    if (g_poll (fds, 2, timeout) < 0 && errno != EINTR) {
      g_set_error (&error, MCVT_GPIO_LINES_ERROR, MCVT_GPIO_LINES_ERROR_FAILED,
          "trigger-line: poll() failed: %s", g_strerror (errno));
      break;
    }
    if (fds[1].revents)
      break;
    if (fds[0].revents & (G_IO_ERR | G_IO_HUP | G_IO_NVAL)) {
      g_set_error (&error, MCVT_GPIO_LINES_ERROR, MCVT_GPIO_LINES_ERROR_FAILED,
          "trigger-line %d of %s: the line's events stopped (the chip went away?)",
          self->watch_line, mcvt_gpio_lines_chip_text (self->lines));
      break;
    }
    if (fds[0].revents & G_IO_IN) {
      gint n = mcvt_gpio_lines_read_edges (self->lines, edges, G_N_ELEMENTS (edges), &error);

      if (n < 0)
        break;
      for (gint i = 0; i < n; i++)
        note_edge (self, mcvt_debounce_feed (&self->debounce, edges[i].timestamp_ns,
                edges[i].rising));
    }
    note_edge (self, mcvt_debounce_settle (&self->debounce, monotonic_ns ()));
  }
  if (error) {
    if (self->watch_on_missing == GST_MCVT_GPIO_ON_MISSING_WARN)
      GST_ELEMENT_WARNING (self, RESOURCE, READ, ("%s", error->message),
          ("on-missing=warn: the trigger is no longer watched"));
    else
      GST_ELEMENT_ERROR (self, RESOURCE, READ, ("%s", error->message), (NULL));
    g_error_free (error);
  }
  return NULL;
}

/* Carries out a trigger on the frame now passing, through the tracker's
 * action signals: the tracker takes it on the next frame it tracks. */
static void
apply_trigger (GstMcvtGpio *self, GstMcvtGpioAction action, gboolean have_point,
    const gdouble point[2], const gdouble size[2])
{
  GstMcvtBox box;

  switch (action) {
    case GST_MCVT_GPIO_ACTION_CANCEL:
      GST_INFO_OBJECT (self, "trigger on frame %" G_GUINT64_FORMAT ": cancel", self->frame);
      mcvt_tracker_ref_cancel (self->tracker_element);
      return;
    case GST_MCVT_GPIO_ACTION_INIT_POINT:
      if (!have_point && !self->have_info) {
        GST_ELEMENT_WARNING (self, STREAM, FAILED, ("Trigger not carried out: no frame size "
                "yet for the frame's centre"), ("set trigger-point, or trigger after caps"));
        return;
      }
      box = mcvt_box_centred_at (have_point ? point[0] : GST_VIDEO_INFO_WIDTH (&self->info) / 2.0,
          have_point ? point[1] : GST_VIDEO_INFO_HEIGHT (&self->info) / 2.0, size[0], size[1]);
      break;
    case GST_MCVT_GPIO_ACTION_INIT_LAST_BOX:
      if (!self->have_last_box) {
        GST_ELEMENT_WARNING (self, STREAM, FAILED, ("Trigger not carried out: no confirmed "
                "box to start the track from yet"), ("trigger-action=init-last-box takes the "
                "box of the last frame that was tracking, verified, corrected or re-acquired "
                "since start or flush; there was none"));
        return;
      }
      box = self->last_box;
      break;
    default:
      g_return_if_reached ();
  }
  GST_INFO_OBJECT (self, "trigger on frame %" G_GUINT64_FORMAT ": init %g,%g,%g,%g",
      self->frame, box.x, box.y, box.width, box.height);
  if (!mcvt_tracker_ref_init (self->tracker_element, &box))
    GST_ELEMENT_WARNING (self, STREAM, FAILED, ("The tracker %s refused the trigger's box "
            "%g,%g,%g,%g", GST_OBJECT_NAME (self->tracker_element), box.x, box.y, box.width,
            box.height), ("less than half of it is inside the frame, or it has no area"));
}

/* ---------------------------------------------------------------- frame */

static GstFlowReturn
gst_mcvt_gpio_transform_ip (GstBaseTransform *trans, GstBuffer *buf)
{
  GstMcvtGpio *self = GST_MCVT_GPIO (trans);
  GstMcvtMeta *meta = gst_buffer_get_mcvt_meta (buf);
  gboolean levels[MCVT_GPIO_N_OUTPUTS];
  GstMcvtGpioAction action;
  GstMcvtGpioOnMissing on_missing;
  gboolean have_point;
  gdouble point[2], size[2];
  guint triggers;

  GST_OBJECT_LOCK (self);
  triggers = self->pending_triggers;
  self->pending_triggers = 0;
  action = self->trigger_action;
  have_point = self->trigger_point != NULL;
  point[0] = self->point[0];
  point[1] = self->point[1];
  size[0] = self->box_size[0];
  size[1] = self->box_size[1];
  on_missing = self->on_missing;
  GST_OBJECT_UNLOCK (self);

  mcvt_gpio_levels_for_meta (meta, levels);
  if (!drive_outputs (self, levels, on_missing))
    return GST_FLOW_ERROR;
  if (meta && mcvt_gpio_state_is_confirmed (meta->state)) {
    self->last_box = meta->box;
    self->have_last_box = TRUE;
  }
  /* Edges since the last frame are one request: the tracker could not
   * start or stop more than once before its next frame anyway. */
  if (triggers > 0) {
    if (triggers > 1)
      GST_INFO_OBJECT (self, "%u triggers since the last frame: carried out once", triggers);
    apply_trigger (self, action, have_point, point, size);
  }
  self->frame++;
  return GST_FLOW_OK;
}

static gboolean
gst_mcvt_gpio_set_caps (GstBaseTransform *trans, GstCaps *incaps, GstCaps *outcaps)
{
  GstMcvtGpio *self = GST_MCVT_GPIO (trans);

  self->have_info = gst_video_info_from_caps (&self->info, incaps);
  if (!self->have_info)
    GST_ERROR_OBJECT (self, "caps without a frame size: %" GST_PTR_FORMAT, incaps);
  return self->have_info;
}

/* ------------------------------------------------------ events, states */

static gboolean
gst_mcvt_gpio_sink_event (GstBaseTransform *trans, GstEvent *event)
{
  GstMcvtGpio *self = GST_MCVT_GPIO (trans);
  static const gboolean inactive[MCVT_GPIO_N_OUTPUTS];
  GstMcvtGpioOnMissing on_missing;

  switch (GST_EVENT_TYPE (event)) {
    case GST_EVENT_EOS:
      GST_OBJECT_LOCK (self);
      on_missing = self->on_missing;
      GST_OBJECT_UNLOCK (self);
      /* No more frames, nothing tracked: a controller must not follow a
       * track that ended. */
      if (!drive_outputs (self, inactive, on_missing)) {
        gst_event_unref (event);
        return FALSE;
      }
      break;
    case GST_EVENT_FLUSH_STOP:
      /* The tracker drops its track on a flush: the box is of another
       * part of the stream. */
      self->have_last_box = FALSE;
      self->frame = 0;
      break;
    default:
      break;
  }
  return GST_BASE_TRANSFORM_CLASS (gst_mcvt_gpio_parent_class)->sink_event (trans, event);
}

/* Settings that contradict each other: an element error naming them. */
static gboolean
check_settings (GstMcvtGpio *self, const gchar *chip, const gint lines[MCVT_GPIO_N_OUTPUTS + 1],
    const gchar *tracker)
{
  static const gchar *const names[MCVT_GPIO_N_OUTPUTS + 1] = {
    "tracking-line", "doubtful-line", "lost-line", "trigger-line"
  };
  gboolean any = FALSE;

  for (guint i = 0; i <= MCVT_GPIO_N_OUTPUTS; i++) {
    any |= lines[i] >= 0;
    for (guint j = 0; j < i; j++)
      if (lines[i] >= 0 && lines[i] == lines[j]) {
        GST_ELEMENT_ERROR (self, RESOURCE, SETTINGS, ("%s and %s are both line %d",
                names[j], names[i], lines[i]), ("each line can do one thing"));
        return FALSE;
      }
  }
  if (!any) {
    GST_ELEMENT_ERROR (self, RESOURCE, SETTINGS, ("No GPIO line set"),
        ("set tracking-line, doubtful-line, lost-line and/or trigger-line"));
    return FALSE;
  }
  if (!chip || !*chip) {
    GST_ELEMENT_ERROR (self, RESOURCE, SETTINGS, ("No GPIO chip set"),
        ("set chip: a path (/dev/gpiochip0), a name (gpiochip0), a number or a label"));
    return FALSE;
  }
  if (lines[MCVT_GPIO_N_OUTPUTS] >= 0 && (!tracker || !*tracker)) {
    GST_ELEMENT_ERROR (self, RESOURCE, SETTINGS, ("trigger-line is set but tracker is not"),
        ("name the mcvttrack or mcvtbin the trigger starts and cancels"));
    return FALSE;
  }
  return TRUE;
}

static gboolean
gst_mcvt_gpio_start (GstBaseTransform *trans)
{
  GstMcvtGpio *self = GST_MCVT_GPIO (trans);
  McvtGpioLinesConfig config = { .consumer = GST_OBJECT_NAME (self) };
  gint lines[MCVT_GPIO_N_OUTPUTS + 1];
  gchar *chip, *tracker;
  GstMcvtGpioOnMissing on_missing;
  guint debounce_ms;
  GError *error = NULL;
  gboolean high, ok = FALSE;

  GST_OBJECT_LOCK (self);
  chip = g_strdup (self->chip);
  tracker = g_strdup (self->tracker);
  for (guint i = 0; i < MCVT_GPIO_N_OUTPUTS; i++)
    lines[i] = config.outputs[i] = self->outputs[i];
  lines[MCVT_GPIO_N_OUTPUTS] = config.input = self->trigger_line;
  config.active_low = self->active_low;
  config.bias = self->trigger_bias;
  debounce_ms = self->debounce_ms;
  config.debounce_us = debounce_ms * 1000;
  on_missing = self->on_missing;
  self->watch_edge = self->trigger_edge;
  self->watch_line = self->trigger_line;
  self->watch_on_missing = on_missing;
  self->pending_triggers = 0;
  GST_OBJECT_UNLOCK (self);

  self->frame = 0;
  self->have_last_box = FALSE;
  self->have_info = FALSE;
  self->outputs_failed = FALSE;
  for (guint i = 0; i < MCVT_GPIO_N_OUTPUTS; i++)
    self->levels[i] = FALSE;     /* as requested */

  if (!check_settings (self, chip, lines, tracker))
    goto done;
  if (config.input >= 0 && !(self->tracker_element = mcvt_tracker_ref_find (GST_ELEMENT (self),
              tracker, "name the mcvttrack or mcvtbin the trigger starts and cancels, e.g. "
              "mcvttrack name=t ... mcvtgpio tracker=t")))
    goto done;

  GST_INFO_OBJECT (self, "%s, chip %s", mcvt_gpio_lines_backend (), chip);
  self->lines = mcvt_gpio_lines_open (chip, &config, &error);
  if (!self->lines) {
    gboolean missing = error->code != MCVT_GPIO_LINES_ERROR_FAILED;

    if (missing && on_missing == GST_MCVT_GPIO_ON_MISSING_WARN) {
      GST_ELEMENT_WARNING (self, RESOURCE, NOT_FOUND, ("%s", error->message),
          ("on-missing=warn: the frames pass without GPIO"));
      ok = TRUE;
    } else {
      /* GST_ELEMENT_ERROR takes the code's name, not a value. */
      gst_element_message_full (GST_ELEMENT (self), GST_MESSAGE_ERROR, GST_RESOURCE_ERROR,
          error->code == MCVT_GPIO_LINES_ERROR_BUSY ? GST_RESOURCE_ERROR_BUSY : missing
          ? GST_RESOURCE_ERROR_NOT_FOUND : GST_RESOURCE_ERROR_OPEN_READ_WRITE,
          g_strdup (error->message), g_strdup (mcvt_gpio_lines_backend ()), __FILE__,
          GST_FUNCTION, __LINE__);
    }
    g_clear_error (&error);
    goto done;
  }

  if (config.input >= 0) {
    if (!mcvt_gpio_lines_input_level (self->lines, &high, &error)) {
      GST_ELEMENT_ERROR (self, RESOURCE, READ, ("%s", error->message), (NULL));
      g_clear_error (&error);
      goto done;
    }
    /* Debounced once: by the kernel where it does it (libgpiod 2.x), else
     * here. */
    mcvt_debounce_init (&self->debounce, mcvt_gpio_lines_kernel_debounces (self->lines) ? 0
        : (guint64) debounce_ms * 1000000, high);
    GST_INFO_OBJECT (self, "trigger-line %d is %s, debounced %s", config.input,
        high ? "high" : "low", mcvt_gpio_lines_kernel_debounces (self->lines) ? "by the kernel"
        : "in software");
    if (!g_unix_open_pipe (self->stop_pipe, FD_CLOEXEC, &error)) {
      GST_ELEMENT_ERROR (self, RESOURCE, FAILED, ("Cannot make the watcher's pipe: %s",
              error->message), (NULL));
      g_clear_error (&error);
      goto done;
    }
    self->watcher = g_thread_new ("mcvtgpio-watch", watch_input, self);
  }
  ok = TRUE;

done:
  if (!ok) {
    mcvt_gpio_lines_close (self->lines);
    self->lines = NULL;
    gst_clear_object (&self->tracker_element);
  }
  g_free (chip);
  g_free (tracker);
  return ok;
}

static gboolean
gst_mcvt_gpio_stop (GstBaseTransform *trans)
{
  GstMcvtGpio *self = GST_MCVT_GPIO (trans);
  static const gboolean inactive[MCVT_GPIO_N_OUTPUTS];

  if (self->watcher) {
    /* One byte into the empty pipe wakes the poll(); it cannot block. */
    if (write (self->stop_pipe[1], "", 1) != 1)
      GST_ERROR_OBJECT (self, "cannot stop the watcher: %s", g_strerror (errno));
    g_thread_join (self->watcher);
    self->watcher = NULL;
  }
  for (guint i = 0; i < 2; i++)
    if (self->stop_pipe[i] >= 0) {
      close (self->stop_pipe[i]);
      self->stop_pipe[i] = -1;
    }
  if (self->lines) {
    /* Released lines keep their last level: leave none active. A failure
     * is only a warning here, the lines are released anyway. */
    drive_outputs (self, inactive, GST_MCVT_GPIO_ON_MISSING_WARN);
    mcvt_gpio_lines_close (self->lines);
    self->lines = NULL;
  }
  gst_clear_object (&self->tracker_element);
  return TRUE;
}

/* ---------------------------------------------------------- properties */

/* Sets a "a,b" string property from @value: a g_warning and no change when
 * it does not parse or, @positive, a number is not above 0. */
static void
set_pair (GstMcvtGpio *self, const GValue *value, const gchar *name, gboolean nullable,
    gboolean positive, gchar **text, gdouble pair[2])
{
  const gchar *s = g_value_get_string (value);
  gdouble a, b;

  if (!s && nullable) {
    g_clear_pointer (text, g_free);
    return;
  }
  if (!(positive ? mcvt_box_parse_size : mcvt_box_parse_pair) (s, &a, &b)) {
    g_warning ("%s: %s \"%s\" is not %s: kept \"%s\"", GST_OBJECT_NAME (self), name,
        s ? s : "(null)", positive ? "two numbers above 0, \"w,h\"" : "two numbers, \"x,y\"",
        *text ? *text : "(null)");
    return;
  }
  g_free (*text);
  *text = g_strdup (s);
  pair[0] = a;
  pair[1] = b;
}

static void
gst_mcvt_gpio_set_property (GObject *object, guint prop_id, const GValue *value,
    GParamSpec *pspec)
{
  GstMcvtGpio *self = GST_MCVT_GPIO (object);

  if (!mcvt_props_settable (GST_ELEMENT (self), pspec))
    return;
  GST_OBJECT_LOCK (self);
  switch (prop_id) {
    case PROP_CHIP:
      g_free (self->chip);
      self->chip = g_value_dup_string (value);
      break;
    case PROP_TRACKING_LINE:
    case PROP_DOUBTFUL_LINE:
    case PROP_LOST_LINE:
      self->outputs[prop_id - PROP_TRACKING_LINE] = g_value_get_int (value);
      break;
    case PROP_ACTIVE_LOW:
      self->active_low = g_value_get_boolean (value);
      break;
    case PROP_TRIGGER_LINE:
      self->trigger_line = g_value_get_int (value);
      break;
    case PROP_TRIGGER_EDGE:
      self->trigger_edge = g_value_get_enum (value);
      break;
    case PROP_TRIGGER_BIAS:
      self->trigger_bias = g_value_get_enum (value);
      break;
    case PROP_DEBOUNCE_MS:
      self->debounce_ms = g_value_get_uint (value);
      break;
    case PROP_TRIGGER_ACTION:
      self->trigger_action = g_value_get_enum (value);
      break;
    case PROP_TRIGGER_POINT:
      set_pair (self, value, "trigger-point", TRUE, FALSE, &self->trigger_point, self->point);
      break;
    case PROP_TRIGGER_BOX_SIZE:
      set_pair (self, value, "trigger-box-size", FALSE, TRUE, &self->trigger_box_size,
          self->box_size);
      break;
    case PROP_TRACKER:
      g_free (self->tracker);
      self->tracker = g_value_dup_string (value);
      break;
    case PROP_ON_MISSING:
      self->on_missing = g_value_get_enum (value);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK (self);
}

static void
gst_mcvt_gpio_get_property (GObject *object, guint prop_id, GValue *value,
    GParamSpec *pspec)
{
  GstMcvtGpio *self = GST_MCVT_GPIO (object);

  GST_OBJECT_LOCK (self);
  switch (prop_id) {
    case PROP_CHIP:
      g_value_set_string (value, self->chip);
      break;
    case PROP_TRACKING_LINE:
    case PROP_DOUBTFUL_LINE:
    case PROP_LOST_LINE:
      g_value_set_int (value, self->outputs[prop_id - PROP_TRACKING_LINE]);
      break;
    case PROP_ACTIVE_LOW:
      g_value_set_boolean (value, self->active_low);
      break;
    case PROP_TRIGGER_LINE:
      g_value_set_int (value, self->trigger_line);
      break;
    case PROP_TRIGGER_EDGE:
      g_value_set_enum (value, self->trigger_edge);
      break;
    case PROP_TRIGGER_BIAS:
      g_value_set_enum (value, self->trigger_bias);
      break;
    case PROP_DEBOUNCE_MS:
      g_value_set_uint (value, self->debounce_ms);
      break;
    case PROP_TRIGGER_ACTION:
      g_value_set_enum (value, self->trigger_action);
      break;
    case PROP_TRIGGER_POINT:
      g_value_set_string (value, self->trigger_point);
      break;
    case PROP_TRIGGER_BOX_SIZE:
      g_value_set_string (value, self->trigger_box_size);
      break;
    case PROP_TRACKER:
      g_value_set_string (value, self->tracker);
      break;
    case PROP_ON_MISSING:
      g_value_set_enum (value, self->on_missing);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK (self);
}

static void
gst_mcvt_gpio_finalize (GObject *object)
{
  GstMcvtGpio *self = GST_MCVT_GPIO (object);

  g_free (self->chip);
  g_free (self->trigger_point);
  g_free (self->trigger_box_size);
  g_free (self->tracker);
  G_OBJECT_CLASS (gst_mcvt_gpio_parent_class)->finalize (object);
}

static GParamSpec *
line_param (const gchar *name, const gchar *nick, const gchar *blurb)
{
  return g_param_spec_int (name, nick, blurb, -1, G_MAXINT, DEFAULT_PROP_LINE,
      G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_READY);
}

static void
gst_mcvt_gpio_class_init (GstMcvtGpioClass *klass)
{
  GObjectClass *gobject_class = G_OBJECT_CLASS (klass);
  GstElementClass *element_class = GST_ELEMENT_CLASS (klass);
  GstBaseTransformClass *trans_class = GST_BASE_TRANSFORM_CLASS (klass);
  const GParamFlags at_start = G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS
      | GST_PARAM_MUTABLE_READY;
  const GParamFlags playing = G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS
      | GST_PARAM_MUTABLE_PLAYING;

  gobject_class->set_property = gst_mcvt_gpio_set_property;
  gobject_class->get_property = gst_mcvt_gpio_get_property;
  gobject_class->finalize = gst_mcvt_gpio_finalize;

  g_object_class_install_property (gobject_class, PROP_CHIP,
      g_param_spec_string ("chip", "GPIO chip",
          "The GPIO chip of the lines: a path (/dev/gpiochip4), a name (gpiochip4), a "
          "number (4) or a label (pinctrl-rp1 on a Raspberry Pi 5, pinctrl-bcm2711 on a "
          "Pi 4); opened when the element starts",
          DEFAULT_PROP_CHIP, at_start));
  g_object_class_install_property (gobject_class, PROP_TRACKING_LINE,
      line_param ("tracking-line", "Tracking line", "Offset of the output line that is "
          "active while the track is tracking, verified, corrected or re-acquired "
          "(-1: none)"));
  g_object_class_install_property (gobject_class, PROP_DOUBTFUL_LINE,
      line_param ("doubtful-line", "Doubtful line", "Offset of the output line that is "
          "active while the track is doubtful (-1: none)"));
  g_object_class_install_property (gobject_class, PROP_LOST_LINE,
      line_param ("lost-line", "Lost line", "Offset of the output line that is active "
          "while the track is lost (-1: none)"));
  g_object_class_install_property (gobject_class, PROP_ACTIVE_LOW,
      g_param_spec_boolean ("active-low", "Active low",
          "The output lines are active low (an LED from 3.3 V to the pin, an active-low "
          "input of the controller); all outputs are inactive from start to the first "
          "frame, on frames without a track, at EOS and at stop",
          DEFAULT_PROP_ACTIVE_LOW, at_start));
  g_object_class_install_property (gobject_class, PROP_TRIGGER_LINE,
      line_param ("trigger-line", "Trigger line", "Offset of the input line whose "
          "trigger-edge carries out trigger-action on the tracker named by tracker "
          "(-1: none)"));
  g_object_class_install_property (gobject_class, PROP_TRIGGER_EDGE,
      g_param_spec_enum ("trigger-edge", "Trigger edge",
          "Which change of trigger-line, once debounced, triggers (falling: a button to "
          "ground with a pull-up, pressed)",
          GST_TYPE_MCVT_GPIO_TRIGGER_EDGE, DEFAULT_PROP_TRIGGER_EDGE, at_start));
  g_object_class_install_property (gobject_class, PROP_TRIGGER_BIAS,
      g_param_spec_enum ("trigger-bias", "Trigger bias",
          "The internal bias of trigger-line",
          GST_TYPE_MCVT_GPIO_BIAS, DEFAULT_PROP_TRIGGER_BIAS, at_start));
  g_object_class_install_property (gobject_class, PROP_DEBOUNCE_MS,
      g_param_spec_uint ("debounce-ms", "Debounce (ms)",
          "A change of trigger-line counts once the line has kept its new level this long "
          "(by the kernel with libgpiod 2.x, in hardware where the chip can; in software "
          "with libgpiod 1.x); 0: every change counts at once",
          0, 10000, DEFAULT_PROP_DEBOUNCE_MS, at_start));
  g_object_class_install_property (gobject_class, PROP_TRIGGER_ACTION,
      g_param_spec_enum ("trigger-action", "Trigger action",
          "What a trigger does, on the next frame that passes, through the tracker's "
          "\"init\" or \"cancel\" action signal",
          GST_TYPE_MCVT_GPIO_ACTION, DEFAULT_PROP_TRIGGER_ACTION, playing));
  g_object_class_install_property (gobject_class, PROP_TRIGGER_POINT,
      g_param_spec_string ("trigger-point", "Trigger point",
          "\"x,y\" in frame pixels: the centre of init-point's box; NULL: the frame's centre",
          DEFAULT_PROP_TRIGGER_POINT, playing));
  g_object_class_install_property (gobject_class, PROP_TRIGGER_BOX_SIZE,
      g_param_spec_string ("trigger-box-size", "Trigger box size",
          "\"w,h\" in frame pixels: the size of init-point's box",
          DEFAULT_PROP_TRIGGER_BOX_SIZE, playing));
  g_object_class_install_property (gobject_class, PROP_TRACKER,
      g_param_spec_string ("tracker", "Tracker",
          "The name of the mcvttrack or mcvtbin in the same pipeline whose \"init\" and "
          "\"cancel\" action signals the trigger emits; needed with trigger-line",
          DEFAULT_PROP_TRACKER, at_start));
  g_object_class_install_property (gobject_class, PROP_ON_MISSING,
      g_param_spec_enum ("on-missing", "On missing",
          "What to do when the chip is absent, has no such line or a line is busy at start, "
          "or a line fails while playing: error stops the pipeline, warn posts a warning "
          "and lets the frames pass without GPIO (other failures are always errors)",
          GST_TYPE_MCVT_GPIO_ON_MISSING, DEFAULT_PROP_ON_MISSING, at_start));

  gst_element_class_set_static_metadata (element_class, "MCVT GPIO",
      "Filter/Analyzer/Video",
      "Drives GPIO output lines from the track's state (GstMcvtMeta) and starts or "
      "cancels the track from a debounced GPIO input (libgpiod); buffers pass unchanged. "
      "Example: gst-launch-1.0 videotestsrc num-buffers=60 pattern=ball ! "
      "video/x-raw,width=320,height=240,framerate=120/1 ! mcvttrack name=t "
      "init-box=135,95,50,50 ! mcvtgpio chip=gpiochip0 tracking-line=17 lost-line=27 "
      "trigger-line=22 trigger-bias=pull-up tracker=t on-missing=warn ! fakesink",
      "The mcvt project");
  gst_element_class_add_static_pad_template (element_class, &sink_template);
  gst_element_class_add_static_pad_template (element_class, &src_template);

  trans_class->transform_ip = GST_DEBUG_FUNCPTR (gst_mcvt_gpio_transform_ip);
  trans_class->set_caps = GST_DEBUG_FUNCPTR (gst_mcvt_gpio_set_caps);
  trans_class->sink_event = GST_DEBUG_FUNCPTR (gst_mcvt_gpio_sink_event);
  trans_class->start = GST_DEBUG_FUNCPTR (gst_mcvt_gpio_start);
  trans_class->stop = GST_DEBUG_FUNCPTR (gst_mcvt_gpio_stop);

  gst_type_mark_as_plugin_api (GST_TYPE_MCVT_GPIO_TRIGGER_EDGE, 0);
  gst_type_mark_as_plugin_api (GST_TYPE_MCVT_GPIO_BIAS, 0);
  gst_type_mark_as_plugin_api (GST_TYPE_MCVT_GPIO_ACTION, 0);
  gst_type_mark_as_plugin_api (GST_TYPE_MCVT_GPIO_ON_MISSING, 0);
  GST_DEBUG_CATEGORY_INIT (gst_mcvt_gpio_debug, "mcvtgpio", 0, "MCVT GPIO");
}

static void
gst_mcvt_gpio_init (GstMcvtGpio *self)
{
  /* Never touches the data: passthrough, transform_ip reads metas only. */
  gst_base_transform_set_passthrough (GST_BASE_TRANSFORM (self), TRUE);
  gst_base_transform_set_in_place (GST_BASE_TRANSFORM (self), TRUE);
  for (guint i = 0; i < MCVT_GPIO_N_OUTPUTS; i++)
    self->outputs[i] = DEFAULT_PROP_LINE;
  self->active_low = DEFAULT_PROP_ACTIVE_LOW;
  self->trigger_line = DEFAULT_PROP_LINE;
  self->trigger_edge = DEFAULT_PROP_TRIGGER_EDGE;
  self->trigger_bias = DEFAULT_PROP_TRIGGER_BIAS;
  self->debounce_ms = DEFAULT_PROP_DEBOUNCE_MS;
  self->trigger_action = DEFAULT_PROP_TRIGGER_ACTION;
  self->trigger_box_size = g_strdup (DEFAULT_PROP_TRIGGER_BOX_SIZE);
  mcvt_box_parse_pair (DEFAULT_PROP_TRIGGER_BOX_SIZE, &self->box_size[0], &self->box_size[1]);
  self->on_missing = DEFAULT_PROP_ON_MISSING;
  self->stop_pipe[0] = self->stop_pipe[1] = -1;
}
