/* mcvtgpio without GPIO hardware (this machine has no /dev/gpiochip*): an
 * absent chip is an element error at start naming it, whether named by
 * path, name, number or label; with on-missing=warn a warning naming it and
 * the frames pass; settings that contradict each other and a tracker that
 * is missing or is no tracker are errors naming them; the properties'
 * defaults, and "x,y" values that do not parse are refused. The lines
 * themselves: test-mcvtgpio-sim.c. */
#include "test-plugins-common.h"

#include <string.h>

#include "gstmcvtmeta.h"

#define SRC "videotestsrc num-buffers=3 ! video/x-raw,width=160,height=120 ! "

/* A chip no machine has, by each of the four ways of naming one. */
static const gchar *const absent[] = {
  "/dev/gpiochip-mcvt-absent", "gpiochip-mcvt-absent", "4242", "mcvt-absent-label",
};

GST_START_TEST (test_absent_chip_is_an_error)
{
  for (guint i = 0; i < G_N_ELEMENTS (absent); i++) {
    gchar *desc = g_strdup_printf (SRC "mcvtgpio chip=%s tracking-line=17 ! fakesink",
        absent[i]);
    gchar *expected = g_strdup_printf ("No GPIO chip \"%s\"", absent[i]);

    tp_expect_error (desc, TRUE, expected);
    g_free (expected);
    g_free (desc);
  }
  /* The trigger's input alone, the tracker found: the chip is the error. */
  tp_expect_error (SRC "mcvttrack name=t ! mcvtgpio chip=gpiochip-mcvt-absent trigger-line=22 "
      "tracker=t ! fakesink", TRUE, "No GPIO chip \"gpiochip-mcvt-absent\"");
}
GST_END_TEST;

/* on-missing=warn: a warning naming the chip, then every buffer passes
 * unchanged, and the stream ends normally. */
GST_START_TEST (test_absent_chip_warns_and_passes)
{
  GstElement *gpio = gst_element_factory_make ("mcvtgpio", NULL);
  GstBus *bus;
  GstHarness *h;
  GstMessage *msg;
  gchar *text;

  g_object_set (gpio, "chip", "gpiochip-mcvt-absent", "tracking-line", 17, "lost-line", 27,
      NULL);
  gst_util_set_object_arg (G_OBJECT (gpio), "on-missing", "warn");
  /* The bus before the harness starts the element: the warning comes then. */
  bus = tp_watch (gpio);
  h = gst_harness_new_with_element (gpio, "sink", "src");

  gst_harness_set_src_caps_str (h, "video/x-raw,format=I420,width=160,height=120,framerate=10/1");
  msg = tp_pop (bus, GST_MESSAGE_WARNING);
  fail_unless (msg != NULL, "no warning");
  text = tp_message_text (msg);
  fail_unless (strstr (text, "No GPIO chip \"gpiochip-mcvt-absent\"") != NULL, "%s", text);
  fail_unless (strstr (text, "on-missing=warn") != NULL, "%s", text);
  g_free (text);
  gst_message_unref (msg);

  for (guint i = 0; i < 3; i++) {
    GstBuffer *in = gst_buffer_new_allocate (NULL, 160 * 120 * 3 / 2, NULL), *out;

    gst_buffer_add_mcvt_meta (in)->state = GST_MCVT_STATE_TRACKING;
    fail_unless_equals_int (gst_harness_push (h, gst_buffer_ref (in)), GST_FLOW_OK);
    out = gst_harness_pull (h);
    fail_unless (out == in, "buffer %u did not pass through", i);
    gst_buffer_unref (out);
    gst_buffer_unref (in);
  }
  fail_unless (gst_harness_push_event (h, gst_event_new_eos ()));
  fail_unless (tp_pop (bus, GST_MESSAGE_ERROR) == NULL);

  gst_element_set_bus (gpio, NULL);
  gst_object_unref (bus);
  gst_object_unref (gpio);
  gst_harness_teardown (h);
}
GST_END_TEST;

/* Checked before the chip is opened, so they are errors here too. */
GST_START_TEST (test_settings_errors)
{
  tp_expect_error (SRC "mcvtgpio chip=gpiochip0 ! fakesink", TRUE, "No GPIO line set");
  tp_expect_error (SRC "mcvtgpio tracking-line=17 ! fakesink", TRUE, "No GPIO chip set");
  tp_expect_error (SRC "mcvtgpio chip=gpiochip0 tracking-line=17 lost-line=17 ! fakesink",
      TRUE, "tracking-line and lost-line are both line 17");
  tp_expect_error (SRC "mcvttrack name=t ! mcvtgpio chip=gpiochip0 doubtful-line=22 "
      "trigger-line=22 tracker=t ! fakesink", TRUE,
      "doubtful-line and trigger-line are both line 22");
  tp_expect_error (SRC "mcvtgpio chip=gpiochip0 trigger-line=22 ! fakesink", TRUE,
      "trigger-line is set but tracker is not");
  tp_expect_error (SRC "mcvttrack name=t ! mcvtgpio chip=gpiochip0 trigger-line=22 tracker=x "
      "! fakesink", TRUE, "No element named \"x\" in the pipeline");
  tp_expect_error (SRC "identity name=t ! mcvtgpio chip=gpiochip0 trigger-line=22 tracker=t "
      "! fakesink", TRUE, "The tracker \"t\" (GstIdentity) has no \"init\" and \"cancel\" "
      "action signals");
  /* on-missing=warn is about the hardware, not about the settings. */
  tp_expect_error (SRC "mcvtgpio chip=gpiochip0 trigger-line=22 on-missing=warn ! fakesink",
      TRUE, "trigger-line is set but tracker is not");
}
GST_END_TEST;

/* mcvtbin has the signals too (its mcvtfeatures'), so it is a tracker:
 * the error is then the chip's. */
GST_START_TEST (test_mcvtbin_is_a_tracker)
{
  tp_expect_error (SRC "mcvtbin name=t ! mcvtgpio chip=gpiochip-mcvt-absent trigger-line=22 "
      "tracker=t ! fakesink", TRUE, "No GPIO chip \"gpiochip-mcvt-absent\"");
}
GST_END_TEST;

GST_START_TEST (test_properties)
{
  GstElement *gpio = gst_element_factory_make ("mcvtgpio", NULL);
  gchar *chip, *point, *size, *tracker;
  gint tracking, doubtful, lost, trigger;
  guint debounce;
  gboolean active_low;

  fail_unless (gpio != NULL);
  g_object_get (gpio, "chip", &chip, "tracking-line", &tracking, "doubtful-line", &doubtful,
      "lost-line", &lost, "trigger-line", &trigger, "active-low", &active_low,
      "debounce-ms", &debounce, "trigger-point", &point, "trigger-box-size", &size,
      "tracker", &tracker, NULL);
  fail_unless (chip == NULL && point == NULL && tracker == NULL);
  fail_unless (tracking == -1 && doubtful == -1 && lost == -1 && trigger == -1);
  fail_unless (!active_low);
  fail_unless_equals_int (debounce, 30);
  fail_unless_equals_string (size, "64,64");
  g_free (size);

  g_object_set (gpio, "trigger-point", "100,80", "trigger-box-size", "40,30", NULL);
  /* Not "x,y", or a size of no area: refused with a warning, kept as it was. */
  ASSERT_WARNING (g_object_set (gpio, "trigger-point", "100", NULL));
  ASSERT_WARNING (g_object_set (gpio, "trigger-box-size", "0,30", NULL));
  ASSERT_WARNING (g_object_set (gpio, "trigger-box-size", NULL, NULL));
  g_object_get (gpio, "trigger-point", &point, "trigger-box-size", &size, NULL);
  fail_unless_equals_string (point, "100,80");
  fail_unless_equals_string (size, "40,30");
  g_free (point);
  g_free (size);
  /* NULL: back to the frame's centre. */
  g_object_set (gpio, "trigger-point", NULL, NULL);
  g_object_get (gpio, "trigger-point", &point, NULL);
  fail_unless (point == NULL);

  {
    GEnumClass *edge = g_type_class_ref (g_type_from_name ("GstMcvtGpioTriggerEdge"));
    GEnumClass *bias = g_type_class_ref (g_type_from_name ("GstMcvtGpioBias"));
    GEnumClass *action = g_type_class_ref (g_type_from_name ("GstMcvtGpioAction"));
    GEnumClass *missing = g_type_class_ref (g_type_from_name ("GstMcvtGpioOnMissing"));
    static const gchar *const edges[] = {"rising", "falling", "both"};
    static const gchar *const biases[] = {"as-is", "pull-up", "pull-down", "disabled"};
    static const gchar *const actions[] = {"init-point", "init-last-box", "cancel"};

    for (guint i = 0; i < G_N_ELEMENTS (edges); i++)
      fail_unless (g_enum_get_value_by_nick (edge, edges[i]) != NULL, "%s", edges[i]);
    for (guint i = 0; i < G_N_ELEMENTS (biases); i++)
      fail_unless (g_enum_get_value_by_nick (bias, biases[i]) != NULL, "%s", biases[i]);
    for (guint i = 0; i < G_N_ELEMENTS (actions); i++)
      fail_unless (g_enum_get_value_by_nick (action, actions[i]) != NULL, "%s", actions[i]);
    fail_unless (g_enum_get_value_by_nick (missing, "warn") != NULL);
    g_type_class_unref (edge);
    g_type_class_unref (bias);
    g_type_class_unref (action);
    g_type_class_unref (missing);
  }
  gst_object_unref (gpio);
}
GST_END_TEST;

static Suite *
mcvtgpio_suite (void)
{
  Suite *s = suite_create ("mcvtgpio");
  TCase *tc = tcase_create ("general");

  suite_add_tcase (s, tc);
  tcase_add_test (tc, test_absent_chip_is_an_error);
  tcase_add_test (tc, test_absent_chip_warns_and_passes);
  tcase_add_test (tc, test_settings_errors);
  tcase_add_test (tc, test_mcvtbin_is_a_tracker);
  tcase_add_test (tc, test_properties);
  return s;
}

GST_CHECK_MAIN (mcvtgpio);
