/* mcvtgpio's libgpiod calls against the kernel's GPIO simulator (gpio-sim,
 * configfs /sys/kernel/config/gpio-sim): a simulated chip of 8 lines per
 * test, found by its label, path and name; its output lines follow
 * mcvttrack's states on real boat5 frames (and are inactive from start, at
 * EOS and after stop, active-low inverted); a busy line and a line the chip
 * does not have are errors naming them; the simulated pull of the input
 * line is the button: its falling edge cancels the track, then starts it
 * on the frame's centre. Where the machine has no gpio-sim (no configfs, no
 * module, not root: a container), the test prints why and exits 77, which
 * meson counts as skipped. */
/* getpid(), getuid() under -std=c11 */
#define _XOPEN_SOURCE 700

#include "test-plugins-common.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <glib/gstdio.h>

#include "gstmcvtmeta.h"

#define CONFIGFS "/sys/kernel/config/gpio-sim"

/* The simulated chip of one test. */
typedef struct {
  gchar *dir;          /* its configfs folder */
  gchar *label;        /* the bank's label, what the tests name the chip by */
  gchar *chip_name;    /* gpiochipN */
  gchar *sysfs;        /* /sys/devices/platform/gpio-sim.M/gpiochipN */
} Sim;

static Sim sim;

/* In place: g_file_set_contents() would write a temporary file and rename
 * it, which configfs and sysfs attributes do not take. */
static void
write_text (const gchar *path, const gchar *text)
{
  FILE *f = g_fopen (path, "w");

  fail_unless (f != NULL, "cannot open %s: %s", path, g_strerror (errno));
  fail_unless (fputs (text, f) >= 0 && fclose (f) == 0, "cannot write %s to %s", text, path);
}

static gchar *
read_text (const gchar *path)
{
  gchar *text;

  fail_unless (g_file_get_contents (path, &text, NULL, NULL), "cannot read %s", path);
  return g_strstrip (text);
}

static void
sim_create (void)
{
  gchar *bank, *path, *dev_name;

  sim.dir = g_strdup_printf (CONFIGFS "/mcvt-test-%d", (int) getpid ());
  sim.label = g_strdup_printf ("mcvt-sim-%d", (int) getpid ());
  fail_unless (g_mkdir (sim.dir, 0755) == 0, "mkdir %s: %s", sim.dir, g_strerror (errno));
  bank = g_build_filename (sim.dir, "bank0", NULL);
  fail_unless (g_mkdir (bank, 0755) == 0, "mkdir %s: %s", bank, g_strerror (errno));
  path = g_build_filename (bank, "num_lines", NULL);
  write_text (path, "8");
  g_free (path);
  path = g_build_filename (bank, "label", NULL);
  write_text (path, sim.label);
  g_free (path);
  path = g_build_filename (sim.dir, "live", NULL);
  write_text (path, "1");
  g_free (path);

  path = g_build_filename (sim.dir, "dev_name", NULL);
  dev_name = read_text (path);
  g_free (path);
  path = g_build_filename (bank, "chip_name", NULL);
  sim.chip_name = read_text (path);
  g_free (path);
  sim.sysfs = g_build_filename ("/sys/devices/platform", dev_name, sim.chip_name, NULL);
  g_free (dev_name);
  g_free (bank);
}

static void
sim_destroy (void)
{
  gchar *path = g_build_filename (sim.dir, "live", NULL);
  gchar *bank = g_build_filename (sim.dir, "bank0", NULL);

  write_text (path, "0");
  g_rmdir (bank);
  g_rmdir (sim.dir);
  g_free (bank);
  g_free (path);
  g_free (sim.dir);
  g_free (sim.label);
  g_free (sim.chip_name);
  g_free (sim.sysfs);
}

/* The level of line @offset now: what the element drives, for an output. */
static gint
sim_value (guint offset)
{
  gchar *path = g_strdup_printf ("%s/sim_gpio%u/value", sim.sysfs, offset);
  gchar *text = read_text (path);
  gint value = atoi (text);

  g_free (text);
  g_free (path);
  return value;
}

/* The simulated world pulling input line @offset up or down: the button. */
static void
sim_pull (guint offset, gboolean up)
{
  gchar *path = g_strdup_printf ("%s/sim_gpio%u/pull", sim.sysfs, offset);

  write_text (path, up ? "pull-up" : "pull-down");
  g_free (path);
}

/* Lines 0, 1, 2 are tracking, doubtful, lost; @active_low inverts them. */
static void
check_outputs (const GstMcvtMeta *meta, gboolean active_low, const gchar *what)
{
  gint want[3] = { 0, 0, 0 };

  if (meta) {
    switch (meta->state) {
      case GST_MCVT_STATE_TRACKING:
      case GST_MCVT_STATE_VERIFIED:
      case GST_MCVT_STATE_CORRECTED:
      case GST_MCVT_STATE_REACQUIRED:
        want[0] = 1;
        break;
      case GST_MCVT_STATE_DOUBTFUL:
        want[1] = 1;
        break;
      case GST_MCVT_STATE_LOST:
        want[2] = 1;
        break;
      default:
        break;
    }
  }
  for (guint i = 0; i < 3; i++)
    fail_unless_equals_int (sim_value (i), active_low ? !want[i] : want[i]);
  GST_LOG ("%s: lines %d %d %d", what, sim_value (0), sim_value (1), sim_value (2));
}

/* mcvttrack on boat5 from a box of sky: tracking, doubtful, lost and
 * re-acquired within 30 frames (test-mcvtgpiologic.c checks that). */
static void
run_outputs (const gchar *chip, gboolean active_low)
{
  GstCaps *caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, 30, NULL, 0, 0, &caps);
  gchar *desc = g_strdup_printf ("mcvttrack init-box=20,20,40,40 lost-after=3 ! mcvtgpio "
      "chip=%s tracking-line=0 doubtful-line=1 lost-line=2 active-low=%d", chip, active_low);
  GstHarness *h = gst_harness_new_parse (desc);

  /* Started, no frame yet: all inactive. */
  check_outputs (NULL, active_low, "before the first frame");
  gst_harness_set_src_caps (h, caps);
  for (guint i = 0; i < frames->len; i++) {
    GstBuffer *out;

    fail_unless_equals_int (gst_harness_push (h, gst_buffer_ref (frames->pdata[i])), GST_FLOW_OK);
    out = gst_harness_pull (h);
    check_outputs (gst_buffer_get_mcvt_meta (out), active_low, "a frame");
    gst_buffer_unref (out);
  }
  fail_unless (gst_harness_push_event (h, gst_event_new_eos ()));
  check_outputs (NULL, active_low, "after EOS");
  gst_harness_teardown (h);
  g_ptr_array_unref (frames);
  g_free (desc);
}

GST_START_TEST (test_outputs_follow_the_state)
{
  gchar *path;

  sim_create ();
  run_outputs (sim.label, FALSE);
  path = g_build_filename ("/dev", sim.chip_name, NULL);
  run_outputs (path, TRUE);
  g_free (path);
  run_outputs (sim.chip_name, FALSE);
  sim_destroy ();
}
GST_END_TEST;

GST_START_TEST (test_busy_and_missing_lines)
{
  gchar *desc, *expected;
  GstHarness *h;

  sim_create ();
  desc = g_strdup_printf ("mcvtgpio name=first chip=%s tracking-line=5", sim.label);
  h = gst_harness_new_parse (desc);
  g_free (desc);

  desc = g_strdup_printf ("videotestsrc num-buffers=3 ! mcvtgpio chip=%s lost-line=5 ! fakesink",
      sim.label);
  expected = g_strdup_printf ("lost-line 5 of %s (%s) is busy: used by first", sim.chip_name,
      sim.label);
  tp_expect_error (desc, TRUE, expected);
  g_free (expected);
  g_free (desc);

  desc = g_strdup_printf ("videotestsrc num-buffers=3 ! mcvtgpio chip=%s tracking-line=8 ! "
      "fakesink", sim.label);
  expected = g_strdup_printf ("tracking-line 8: %s (%s) has no such line", sim.chip_name,
      sim.label);
  tp_expect_error (desc, TRUE, expected);
  g_free (expected);
  g_free (desc);

  /* Released at stop: the line can be had again. */
  gst_harness_teardown (h);
  desc = g_strdup_printf ("mcvtgpio chip=%s lost-line=5", sim.label);
  h = gst_harness_new_parse (desc);
  gst_harness_teardown (h);
  g_free (desc);
  sim_destroy ();
}
GST_END_TEST;

/* Pushes frame @i and returns the meta the tracker gave it (NULL: none). */
static gboolean
push_tracked (GstHarness *h, GPtrArray *frames, guint i, GstMcvtBox *box)
{
  GstBuffer *out;
  GstMcvtMeta *meta;
  gboolean tracked;

  fail_unless_equals_int (gst_harness_push (h, gst_buffer_ref (frames->pdata[i])), GST_FLOW_OK);
  out = gst_harness_pull (h);
  meta = gst_buffer_get_mcvt_meta (out);
  tracked = meta != NULL;
  if (meta && box)
    *box = meta->box;
  gst_buffer_unref (out);
  return tracked;
}

GST_START_TEST (test_button_cancels_and_starts)
{
  GstCaps *caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, 8, NULL, 0, 0, &caps);
  gdouble gt[4];
  gchar *init, *desc;
  GstHarness *h;
  GstElement *tracker, *gpio;
  GstBus *bus;
  GPtrArray *all, *messages;
  GstMcvtBox box;
  gint width, height;

  sim_create ();
  tp_groundtruth (TP_SEQUENCE, 1, gt);
  init = tp_box_text (gt[0], gt[1], gt[2], gt[3]);
  /* A button to ground: the pull-up holds the line high. */
  desc = g_strdup_printf ("mcvttrack name=t init-box=%s ! mcvtgpio chip=%s trigger-line=3 "
      "trigger-bias=pull-up debounce-ms=10 trigger-action=cancel tracker=t", init, sim.label);
  h = gst_harness_new_parse (desc);
  tracker = gst_harness_find_element (h, "mcvttrack");
  gpio = gst_harness_find_element (h, "mcvtgpio");
  bus = tp_watch (tracker);
  gst_harness_set_src_caps (h, gst_caps_ref (caps));
  fail_unless_equals_int (sim_value (3), 1);

  fail_unless (push_tracked (h, frames, 0, NULL));
  /* Pressed: after the debounce, the next frame cancels, the one after
   * passes untracked. */
  sim_pull (3, FALSE);
  g_usleep (200 * 1000);
  fail_unless (push_tracked (h, frames, 1, NULL));
  fail_if (push_tracked (h, frames, 2, NULL));
  all = tp_pop_element_messages (bus);
  messages = tp_named (all, "mcvt-cancel");
  fail_unless_equals_int (messages->len, 1);
  tp_check_control_message (messages->pdata[0], GST_OBJECT (tracker), 0, 2, "signal", gt);
  g_ptr_array_unref (messages);
  g_ptr_array_unref (all);

  /* Released: a rising edge, not the trigger's. */
  g_object_set (gpio, "trigger-action", 0 /* init-point */, NULL);
  sim_pull (3, TRUE);
  g_usleep (200 * 1000);
  fail_if (push_tracked (h, frames, 3, NULL));
  fail_if (push_tracked (h, frames, 4, NULL));
  /* Pressed again: a 64 x 64 box on the frame's centre. */
  sim_pull (3, FALSE);
  g_usleep (200 * 1000);
  fail_if (push_tracked (h, frames, 5, NULL));
  fail_unless (push_tracked (h, frames, 6, &box));
  fail_unless (gst_structure_get_int (gst_caps_get_structure (caps, 0), "width", &width));
  fail_unless (gst_structure_get_int (gst_caps_get_structure (caps, 0), "height", &height));
  fail_unless (box.x == width / 2.0 - 32 && box.y == height / 2.0 - 32 && box.width == 64
      && box.height == 64, "box %g,%g,%g,%g", box.x, box.y, box.width, box.height);

  gst_element_set_bus (tracker, NULL);
  gst_object_unref (bus);
  gst_object_unref (gpio);
  gst_object_unref (tracker);
  gst_harness_teardown (h);
  sim_destroy ();
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
  g_free (desc);
  g_free (init);
}
GST_END_TEST;

/* Why this machine cannot run the test, or NULL. */
static const gchar *
sim_unavailable (void)
{
  if (getuid () != 0)
    return "gpio-sim needs root (configfs and sysfs writes)";
  if (!g_file_test ("/sys/kernel/config", G_FILE_TEST_IS_DIR))
    return "no configfs at /sys/kernel/config (a container without it, or not mounted)";
  if (!g_file_test (CONFIGFS, G_FILE_TEST_IS_DIR))
    return "no " CONFIGFS ": the gpio-sim module is not loaded (modprobe gpio-sim)";
  return NULL;
}

static Suite *
mcvtgpio_sim_suite (void)
{
  Suite *s = suite_create ("mcvtgpio-sim");
  TCase *tc = tcase_create ("general");

  suite_add_tcase (s, tc);
  tcase_add_test (tc, test_outputs_follow_the_state);
  tcase_add_test (tc, test_busy_and_missing_lines);
  tcase_add_test (tc, test_button_cancels_and_starts);
  return s;
}

int
main (int argc, char **argv)
{
  const gchar *reason = sim_unavailable ();

  if (reason) {
    g_print ("SKIP: %s\n", reason);
    return 77;
  }
  gst_check_init (&argc, &argv);
  return gst_check_run_suite (mcvtgpio_sim_suite (), "mcvtgpio-sim", __FILE__);
}
