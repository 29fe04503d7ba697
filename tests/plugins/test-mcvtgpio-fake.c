/* mcvtgpio's own code (plugins/gstmcvtgpio.c, compiled in) over the
 * in-process fake chip of mcvtgpio-fake.c, in place of libgpiod: the
 * outputs on synthetic GstMcvtMeta buffers of every state (inactive before
 * the first frame, at EOS and at stop; active-low; written only when they
 * change), the input watched on the element's thread and debounced in
 * software or left to the "kernel", each trigger action carried out on the
 * next frame through the action signals of a fake tracker (init-point on
 * the centre or on trigger-point, init-last-box, cancel, a refused box),
 * and a line that fails while playing. The plugin is not loaded (it would
 * register the same types): its GST_PLUGIN_PATH is empty. */
#include <gst/check/gstcheck.h>
#include <gst/check/gstharness.h>

#include <string.h>
#include <time.h>

#include "gstmcvtgpio.h"
#include "gstmcvtmeta.h"
#include "mcvtgpio-fake.h"

#define CAPS "video/x-raw,format=I420,width=320,height=240,framerate=10/1"
#define MS (G_GUINT64_CONSTANT (1000000))

/* ------------------------------------------------- a fake tracker */

/* A passthrough element with mcvttrack's "init" and "cancel" action
 * signals, which records the calls. */
typedef struct {
  GstBaseTransform parent;
  guint inits, cancels;
  gdouble box[4];
  gboolean refuse;
} FakeTracker;
typedef struct {
  GstBaseTransformClass parent_class;
} FakeTrackerClass;

GType fake_tracker_get_type (void);
G_DEFINE_TYPE (FakeTracker, fake_tracker, GST_TYPE_BASE_TRANSFORM);

static GstStaticPadTemplate any_sink = GST_STATIC_PAD_TEMPLATE ("sink", GST_PAD_SINK,
    GST_PAD_ALWAYS, GST_STATIC_CAPS_ANY);
static GstStaticPadTemplate any_src = GST_STATIC_PAD_TEMPLATE ("src", GST_PAD_SRC,
    GST_PAD_ALWAYS, GST_STATIC_CAPS_ANY);

static gboolean
fake_tracker_init_action (FakeTracker *self, gdouble x, gdouble y, gdouble w, gdouble h)
{
  GST_OBJECT_LOCK (self);
  self->inits++;
  self->box[0] = x;
  self->box[1] = y;
  self->box[2] = w;
  self->box[3] = h;
  GST_OBJECT_UNLOCK (self);
  return !self->refuse;
}

static void
fake_tracker_cancel_action (FakeTracker *self)
{
  GST_OBJECT_LOCK (self);
  self->cancels++;
  GST_OBJECT_UNLOCK (self);
}

static void
fake_tracker_class_init (FakeTrackerClass *klass)
{
  GstElementClass *element_class = GST_ELEMENT_CLASS (klass);

  g_signal_new_class_handler ("init", G_TYPE_FROM_CLASS (klass),
      G_SIGNAL_RUN_LAST | G_SIGNAL_ACTION, G_CALLBACK (fake_tracker_init_action), NULL, NULL,
      NULL, G_TYPE_BOOLEAN, 4, G_TYPE_DOUBLE, G_TYPE_DOUBLE, G_TYPE_DOUBLE, G_TYPE_DOUBLE);
  g_signal_new_class_handler ("cancel", G_TYPE_FROM_CLASS (klass),
      G_SIGNAL_RUN_LAST | G_SIGNAL_ACTION, G_CALLBACK (fake_tracker_cancel_action), NULL,
      NULL, NULL, G_TYPE_NONE, 0);
  gst_element_class_set_static_metadata (element_class, "Fake tracker", "Filter",
      "init and cancel action signals that record their calls", "The mcvt project");
  gst_element_class_add_static_pad_template (element_class, &any_sink);
  gst_element_class_add_static_pad_template (element_class, &any_src);
}

static void
fake_tracker_init (FakeTracker *self)
{
  gst_base_transform_set_passthrough (GST_BASE_TRANSFORM (self), TRUE);
}

/* ------------------------------------------------------- helpers */

static guint64
now_ns (void)
{
  struct timespec ts;

  clock_gettime (CLOCK_MONOTONIC, &ts);
  return (guint64) ts.tv_sec * 1000000000 + ts.tv_nsec;
}

/* Pushes a frame with a GstMcvtMeta of @state on @box (@state < 0: no
 * meta) and pulls it back, checking that it passed unchanged. */
static void
push_state (GstHarness *h, gint state, const GstMcvtBox *box)
{
  GstBuffer *in = gst_buffer_new_allocate (NULL, 320 * 240 * 3 / 2, NULL), *out;

  if (state >= 0) {
    GstMcvtMeta *meta = gst_buffer_add_mcvt_meta (in);
    meta->state = state;
    if (box)
      meta->box = *box;
  }
  fail_unless_equals_int (gst_harness_push (h, gst_buffer_ref (in)), GST_FLOW_OK);
  out = gst_harness_pull (h);
  fail_unless (out == in);
  gst_buffer_unref (out);
  gst_buffer_unref (in);
}

static void
check_levels (gint tracking, gint doubtful, gint lost)
{
  fail_unless_equals_int (fake_gpio_level (0), tracking);
  fail_unless_equals_int (fake_gpio_level (1), doubtful);
  fail_unless_equals_int (fake_gpio_level (2), lost);
}

static FakeTracker *
find_tracker (GstHarness *h)
{
  GstElement *t = gst_harness_find_element (h, "faketracker");

  fail_unless (t != NULL);
  gst_object_unref (t);   /* the harness's bin keeps it */
  return (FakeTracker *) t;
}

/* Waits until the watcher has taken the edges written so far and whatever
 * it had to time out for (it polls a pipe; the debounce periods here are
 * tens of milliseconds). */
static void
let_watcher_run (guint ms)
{
  g_usleep (ms * 1000);
}

/* ---------------------------------------------------------- tests */

GST_START_TEST (test_outputs_follow_the_state)
{
  GstHarness *h;

  fake_gpio_reset ();
  h = gst_harness_new_parse ("mcvtgpio chip=fakechip tracking-line=0 doubtful-line=1 "
      "lost-line=2");
  gst_harness_set_src_caps_str (h, CAPS);
  check_levels (0, 0, 0);           /* requested inactive, no frame yet */
  fail_unless_equals_int (fake_gpio_config ().input, -1);

  push_state (h, GST_MCVT_STATE_TRACKING, NULL);
  check_levels (1, 0, 0);
  push_state (h, GST_MCVT_STATE_DOUBTFUL, NULL);
  check_levels (0, 1, 0);
  push_state (h, GST_MCVT_STATE_LOST, NULL);
  check_levels (0, 0, 1);
  push_state (h, GST_MCVT_STATE_REACQUIRED, NULL);
  check_levels (1, 0, 0);
  push_state (h, GST_MCVT_STATE_VERIFIED, NULL);
  push_state (h, GST_MCVT_STATE_CORRECTED, NULL);
  check_levels (1, 0, 0);
  push_state (h, -1, NULL);         /* a cancelled track: no meta */
  check_levels (0, 0, 0);
  push_state (h, GST_MCVT_STATE_TRACKING, NULL);
  /* Written when they change only: tracking on 1, doubtful 2, lost 2,
   * re-acquired 2, verified and corrected 0, no meta 1, tracking 1. */
  fail_unless_equals_int (fake_gpio_sets (), 9);
  fail_unless (gst_harness_push_event (h, gst_event_new_eos ()));
  check_levels (0, 0, 0);           /* EOS: nothing tracked */
  gst_harness_teardown (h);

  /* Stopped while a line is active: inactive before the release. */
  h = gst_harness_new_parse ("mcvtgpio chip=fakechip tracking-line=0 doubtful-line=1 "
      "lost-line=2");
  gst_harness_set_src_caps_str (h, CAPS);
  push_state (h, GST_MCVT_STATE_LOST, NULL);
  check_levels (0, 0, 1);
  gst_harness_teardown (h);
  check_levels (0, 0, 0);
  fail_if (fake_gpio_open ());
}
GST_END_TEST;

GST_START_TEST (test_active_low)
{
  GstHarness *h;

  fake_gpio_reset ();
  h = gst_harness_new_parse ("mcvtgpio chip=fake-label tracking-line=0 lost-line=2 "
      "active-low=true");
  gst_harness_set_src_caps_str (h, CAPS);
  fail_unless_equals_int (fake_gpio_level (0), 1);   /* inactive: high */
  fail_unless_equals_int (fake_gpio_level (1), -1);  /* not requested */
  push_state (h, GST_MCVT_STATE_TRACKING, NULL);
  fail_unless_equals_int (fake_gpio_level (0), 0);
  fail_unless_equals_int (fake_gpio_level (2), 1);
  gst_harness_teardown (h);
  fail_unless_equals_int (fake_gpio_level (0), 1);
}
GST_END_TEST;

/* A falling edge cancels; nothing happens before the next frame, and a
 * rising edge does not trigger on trigger-edge=falling. The debounce is
 * the element's: 30 ms of quiet after the last bounce. */
GST_START_TEST (test_trigger_cancel_debounced_in_software)
{
  GstHarness *h;
  FakeTracker *t;
  guint64 t0;

  fake_gpio_reset ();
  fake_gpio_set_input_level (TRUE);   /* a pull-up, the button open */
  h = gst_harness_new_parse ("faketracker name=t ! mcvtgpio chip=fakechip trigger-line=3 "
      "trigger-bias=pull-up debounce-ms=30 trigger-action=cancel tracker=t");
  t = find_tracker (h);
  gst_harness_set_src_caps_str (h, CAPS);
  fail_unless_equals_int (fake_gpio_config ().bias, MCVT_GPIO_BIAS_PULL_UP);
  fail_unless_equals_int (fake_gpio_config ().debounce_us, 30000);

  /* Pressed, chattering for 3 ms. */
  t0 = now_ns ();
  fake_gpio_edge (t0, FALSE);
  fake_gpio_edge (t0 + 1 * MS, TRUE);
  fake_gpio_edge (t0 + 3 * MS, FALSE);
  let_watcher_run (10);
  push_state (h, GST_MCVT_STATE_TRACKING, NULL);
  fail_unless_equals_int (t->cancels, 0);    /* not settled yet */
  let_watcher_run (100);
  fail_unless_equals_int (t->cancels, 0);    /* settled: waits for a frame */
  push_state (h, GST_MCVT_STATE_TRACKING, NULL);
  fail_unless_equals_int (t->cancels, 1);
  push_state (h, GST_MCVT_STATE_TRACKING, NULL);
  fail_unless_equals_int (t->cancels, 1);    /* once */

  /* Released: rising, not a trigger. */
  fake_gpio_edge (now_ns (), TRUE);
  let_watcher_run (100);
  push_state (h, -1, NULL);
  fail_unless_equals_int (t->cancels, 1);
  /* A glitch shorter than the period: nothing. */
  t0 = now_ns ();
  fake_gpio_edge (t0, FALSE);
  fake_gpio_edge (t0 + 5 * MS, TRUE);
  let_watcher_run (100);
  push_state (h, -1, NULL);
  fail_unless_equals_int (t->cancels, 1);
  fail_unless_equals_int (t->inits, 0);
  gst_harness_teardown (h);
}
GST_END_TEST;

/* Where the kernel debounces (libgpiod 2.x), the element does not wait a
 * second period: an edge counts as soon as the watcher reads it. */
GST_START_TEST (test_trigger_debounced_by_the_kernel)
{
  GstHarness *h;
  FakeTracker *t;

  fake_gpio_reset ();
  fake_gpio_set_input_level (TRUE);
  fake_gpio_set_kernel_debounces (TRUE);
  h = gst_harness_new_parse ("faketracker name=t ! mcvtgpio chip=fakechip trigger-line=3 "
      "debounce-ms=1000 trigger-action=cancel tracker=t");
  t = find_tracker (h);
  gst_harness_set_src_caps_str (h, CAPS);
  fake_gpio_edge (now_ns (), FALSE);
  let_watcher_run (50);
  push_state (h, GST_MCVT_STATE_TRACKING, NULL);
  fail_unless_equals_int (t->cancels, 1);
  gst_harness_teardown (h);
}
GST_END_TEST;

GST_START_TEST (test_trigger_init_point)
{
  GstHarness *h;
  FakeTracker *t;
  GstElement *gpio;

  fake_gpio_reset ();
  h = gst_harness_new_parse ("faketracker name=t ! mcvtgpio chip=fakechip trigger-line=3 "
      "trigger-edge=rising debounce-ms=0 tracker=t");
  t = find_tracker (h);
  gpio = gst_harness_find_element (h, "mcvtgpio");
  gst_harness_set_src_caps_str (h, CAPS);

  /* The default: a 64 x 64 box on the frame's centre. */
  fake_gpio_edge (now_ns (), TRUE);
  let_watcher_run (50);
  push_state (h, -1, NULL);
  fail_unless_equals_int (t->inits, 1);
  fail_unless (t->box[0] == 128 && t->box[1] == 88 && t->box[2] == 64 && t->box[3] == 64,
      "%g,%g,%g,%g", t->box[0], t->box[1], t->box[2], t->box[3]);

  /* Set while playing: taken on the next trigger. */
  g_object_set (gpio, "trigger-point", "100,50", "trigger-box-size", "40,20", NULL);
  fake_gpio_edge (now_ns (), FALSE);
  fake_gpio_edge (now_ns (), TRUE);
  let_watcher_run (50);
  push_state (h, -1, NULL);
  fail_unless_equals_int (t->inits, 2);
  fail_unless (t->box[0] == 80 && t->box[1] == 40 && t->box[2] == 40 && t->box[3] == 20,
      "%g,%g,%g,%g", t->box[0], t->box[1], t->box[2], t->box[3]);
  gst_object_unref (gpio);
  gst_harness_teardown (h);
}
GST_END_TEST;

/* Warnings: no confirmed box yet (and none after a flush), a box the
 * tracker refuses. */
GST_START_TEST (test_trigger_init_last_box)
{
  GstHarness *h;
  FakeTracker *t;
  GstElement *gpio;
  GstBus *bus = gst_bus_new ();
  GstMessage *msg;
  GstMcvtBox good = { 10, 20, 30, 40 }, drifted = { 200, 100, 30, 40 };

  fake_gpio_reset ();
  h = gst_harness_new_parse ("faketracker name=t ! mcvtgpio chip=fakechip trigger-line=3 "
      "trigger-edge=both debounce-ms=0 trigger-action=init-last-box tracker=t");
  t = find_tracker (h);
  gpio = gst_harness_find_element (h, "mcvtgpio");
  gst_element_set_bus (gpio, bus);
  gst_harness_set_src_caps_str (h, CAPS);

  fake_gpio_edge (now_ns (), TRUE);
  let_watcher_run (50);
  push_state (h, GST_MCVT_STATE_DOUBTFUL, &drifted);
  fail_unless_equals_int (t->inits, 0);
  msg = gst_bus_pop_filtered (bus, GST_MESSAGE_WARNING);
  fail_unless (msg != NULL);
  gst_message_unref (msg);

  push_state (h, GST_MCVT_STATE_TRACKING, &good);
  push_state (h, GST_MCVT_STATE_DOUBTFUL, &drifted);
  push_state (h, GST_MCVT_STATE_LOST, &drifted);
  fake_gpio_edge (now_ns (), FALSE);
  let_watcher_run (50);
  push_state (h, GST_MCVT_STATE_LOST, &drifted);
  fail_unless_equals_int (t->inits, 1);
  fail_unless (t->box[0] == 10 && t->box[1] == 20 && t->box[2] == 30 && t->box[3] == 40);

  /* Refused: a warning naming the tracker. */
  t->refuse = TRUE;
  fake_gpio_edge (now_ns (), TRUE);
  let_watcher_run (50);
  push_state (h, GST_MCVT_STATE_LOST, &drifted);
  fail_unless_equals_int (t->inits, 2);
  msg = gst_bus_pop_filtered (bus, GST_MESSAGE_WARNING);
  fail_unless (msg != NULL);
  {
    GError *e;
    gst_message_parse_warning (msg, &e, NULL);
    fail_unless (strstr (e->message, "The tracker t refused the trigger's box 10,20,30,40")
        != NULL, "%s", e->message);
    g_error_free (e);
  }
  gst_message_unref (msg);

  /* After a flush the box is of another part of the stream. */
  t->refuse = FALSE;
  fail_unless (gst_harness_push_event (h, gst_event_new_flush_start ()));
  fail_unless (gst_harness_push_event (h, gst_event_new_flush_stop (TRUE)));
  {
    GstSegment segment;
    gst_segment_init (&segment, GST_FORMAT_TIME);
    fail_unless (gst_harness_push_event (h, gst_event_new_segment (&segment)));
  }
  fake_gpio_edge (now_ns (), FALSE);
  let_watcher_run (50);
  push_state (h, GST_MCVT_STATE_LOST, &drifted);
  fail_unless_equals_int (t->inits, 2);
  msg = gst_bus_pop_filtered (bus, GST_MESSAGE_WARNING);
  fail_unless (msg != NULL);
  gst_message_unref (msg);

  gst_element_set_bus (gpio, NULL);
  gst_object_unref (bus);
  gst_object_unref (gpio);
  gst_harness_teardown (h);
}
GST_END_TEST;

/* A busy line at start, and an output that fails while playing: errors,
 * or with on-missing=warn warnings and the frames pass. */
GST_START_TEST (test_failures)
{
  GstElement *gpio;
  GstBus *bus = gst_bus_new ();
  GstHarness *h;
  GstMessage *msg;
  GError *e;

  fake_gpio_reset ();
  fake_gpio_set_busy (1);
  gpio = gst_element_factory_make ("mcvtgpio", NULL);
  g_object_set (gpio, "chip", "fakechip", "tracking-line", 0, "doubtful-line", 1, NULL);
  gst_element_set_bus (gpio, bus);
  fail_unless_equals_int (gst_element_set_state (gpio, GST_STATE_PAUSED),
      GST_STATE_CHANGE_FAILURE);
  msg = gst_bus_pop_filtered (bus, GST_MESSAGE_ERROR);
  fail_unless (msg != NULL);
  gst_message_parse_error (msg, &e, NULL);
  fail_unless_equals_string (e->message, "doubtful-line 1 of fakechip (fake-label) is busy: "
      "used by someone");
  fail_unless (g_error_matches (e, GST_RESOURCE_ERROR, GST_RESOURCE_ERROR_BUSY));
  g_error_free (e);
  gst_message_unref (msg);
  gst_element_set_state (gpio, GST_STATE_NULL);
  fail_if (fake_gpio_open ());

  /* warn: passes without GPIO. */
  gst_util_set_object_arg (G_OBJECT (gpio), "on-missing", "warn");
  h = gst_harness_new_with_element (gpio, "sink", "src");
  gst_harness_set_src_caps_str (h, CAPS);
  fail_unless ((msg = gst_bus_pop_filtered (bus, GST_MESSAGE_WARNING)) != NULL);
  gst_message_unref (msg);
  push_state (h, GST_MCVT_STATE_TRACKING, NULL);
  fail_if (fake_gpio_open ());
  gst_harness_teardown (h);

  /* Failing while playing, warn: one warning, then the frames pass. */
  fake_gpio_reset ();
  h = gst_harness_new_with_element (gpio, "sink", "src");
  gst_harness_set_src_caps_str (h, CAPS);
  push_state (h, GST_MCVT_STATE_TRACKING, NULL);
  fake_gpio_fail_sets (TRUE);
  push_state (h, GST_MCVT_STATE_DOUBTFUL, NULL);
  push_state (h, GST_MCVT_STATE_TRACKING, NULL);
  fail_unless ((msg = gst_bus_pop_filtered (bus, GST_MESSAGE_WARNING)) != NULL);
  gst_message_unref (msg);
  fail_unless (gst_bus_pop_filtered (bus, GST_MESSAGE_WARNING) == NULL);
  gst_harness_teardown (h);

  /* error: the flow stops. */
  fake_gpio_reset ();
  gst_util_set_object_arg (G_OBJECT (gpio), "on-missing", "error");
  h = gst_harness_new_with_element (gpio, "sink", "src");
  gst_harness_set_src_caps_str (h, CAPS);
  fake_gpio_fail_sets (TRUE);
  {
    GstBuffer *in = gst_buffer_new_allocate (NULL, 320 * 240 * 3 / 2, NULL);
    gst_buffer_add_mcvt_meta (in)->state = GST_MCVT_STATE_TRACKING;
    fail_unless_equals_int (gst_harness_push (h, in), GST_FLOW_ERROR);
  }
  fail_unless ((msg = gst_bus_pop_filtered (bus, GST_MESSAGE_ERROR)) != NULL);
  gst_message_parse_error (msg, &e, NULL);
  fail_unless (strstr (e->message, "tracking-line 0 of fakechip (fake-label): cannot set it")
      != NULL, "%s", e->message);
  g_error_free (e);
  gst_message_unref (msg);
  gst_harness_teardown (h);

  gst_element_set_bus (gpio, NULL);
  gst_object_unref (bus);
  gst_object_unref (gpio);
}
GST_END_TEST;

static Suite *
mcvtgpio_fake_suite (void)
{
  Suite *s = suite_create ("mcvtgpio-fake");
  TCase *tc = tcase_create ("general");

  gst_element_register (NULL, "faketracker", GST_RANK_NONE, fake_tracker_get_type ());
  GST_ELEMENT_REGISTER (mcvtgpio, NULL);
  suite_add_tcase (s, tc);
  tcase_add_test (tc, test_outputs_follow_the_state);
  tcase_add_test (tc, test_active_low);
  tcase_add_test (tc, test_trigger_cancel_debounced_in_software);
  tcase_add_test (tc, test_trigger_debounced_by_the_kernel);
  tcase_add_test (tc, test_trigger_init_point);
  tcase_add_test (tc, test_trigger_init_last_box);
  tcase_add_test (tc, test_failures);
  return s;
}

GST_CHECK_MAIN (mcvtgpio_fake);
