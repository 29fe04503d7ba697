/* mcvtgpio's decisions without GPIO (plugins/mcvtgpiologic.c): the output
 * levels on every state and on the metas mcvttrack attaches to real boat5
 * frames (tracking, doubtful, lost, re-acquired, then cancelled), the
 * debouncer on synthetic edge timestamps, the trigger's edges, pairs and
 * box. */
#include "test-plugins-common.h"

#include "gstmcvtmeta.h"
#include "mcvtbox.h"
#include "mcvtgpiologic.h"

#define MS (G_GUINT64_CONSTANT (1000000))

/* What each state drives, written out here rather than derived from the
 * code under test: tracking, doubtful, lost. */
static void
expected_levels (const GstMcvtMeta *meta, gboolean out[MCVT_GPIO_N_OUTPUTS])
{
  static const struct { GstMcvtState state; gboolean t, d, l; } table[] = {
    {GST_MCVT_STATE_NOT_INITIALISED, FALSE, FALSE, FALSE},
    {GST_MCVT_STATE_TRACKING, TRUE, FALSE, FALSE},
    {GST_MCVT_STATE_DOUBTFUL, FALSE, TRUE, FALSE},
    {GST_MCVT_STATE_VERIFIED, TRUE, FALSE, FALSE},
    {GST_MCVT_STATE_CORRECTED, TRUE, FALSE, FALSE},
    {GST_MCVT_STATE_LOST, FALSE, FALSE, TRUE},
    {GST_MCVT_STATE_REACQUIRED, TRUE, FALSE, FALSE},
  };

  out[0] = out[1] = out[2] = FALSE;
  if (!meta)
    return;
  for (guint i = 0; i < G_N_ELEMENTS (table); i++)
    if (table[i].state == meta->state) {
      out[MCVT_GPIO_OUT_TRACKING] = table[i].t;
      out[MCVT_GPIO_OUT_DOUBTFUL] = table[i].d;
      out[MCVT_GPIO_OUT_LOST] = table[i].l;
      return;
    }
  fail ("state %d is not in the table", meta->state);
}

static void
check_levels (const GstMcvtMeta *meta, const gchar *what)
{
  gboolean got[MCVT_GPIO_N_OUTPUTS], want[MCVT_GPIO_N_OUTPUTS];

  mcvt_gpio_levels_for_meta (meta, got);
  expected_levels (meta, want);
  for (guint i = 0; i < MCVT_GPIO_N_OUTPUTS; i++)
    fail_unless (got[i] == want[i], "%s: %s is %s", what, mcvt_gpio_output_name (i),
        got[i] ? "active" : "inactive");
}

GST_START_TEST (test_levels_every_state)
{
  GstBuffer *buf = gst_buffer_new ();
  GstMcvtMeta *meta = gst_buffer_add_mcvt_meta (buf);

  check_levels (NULL, "no meta");
  for (GstMcvtState s = GST_MCVT_STATE_NOT_INITIALISED; s <= GST_MCVT_STATE_REACQUIRED; s++) {
    meta->state = s;
    check_levels (meta, gst_mcvt_state_get_name (s));
  }
  fail_unless_equals_string (mcvt_gpio_output_name (MCVT_GPIO_OUT_LOST), "lost-line");
  gst_buffer_unref (buf);
}
GST_END_TEST;

/* mcvttrack on boat5 from a box of sky (20,20,40,40) with lost-after=3:
 * the gate fails within a few frames, the track is lost, found again, lost
 * again; cancelled on frame 24, the last frames carry no meta. */
GST_START_TEST (test_levels_on_tracked_frames)
{
  GstCaps *caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, 30, NULL, 0, 0, &caps);
  GstHarness *h = gst_harness_new_parse ("mcvttrack init-box=20,20,40,40 lost-after=3");
  GstElement *tracker = gst_harness_find_element (h, "mcvttrack");
  guint seen[GST_MCVT_STATE_REACQUIRED + 1] = { 0 }, without_meta = 0;

  gst_harness_set_src_caps (h, caps);
  for (guint i = 0; i < frames->len; i++) {
    GstBuffer *out;
    GstMcvtMeta *meta;
    gchar *what;

    if (i == 24)
      g_signal_emit_by_name (tracker, "cancel");
    fail_unless_equals_int (gst_harness_push (h, gst_buffer_ref (frames->pdata[i])), GST_FLOW_OK);
    out = gst_harness_pull (h);
    meta = gst_buffer_get_mcvt_meta (out);
    what = g_strdup_printf ("frame %u (%s)", i, meta ? gst_mcvt_state_get_name (meta->state)
        : "no meta");
    check_levels (meta, what);
    if (meta)
      seen[meta->state]++;
    else
      without_meta++;
    fail_unless ((meta == NULL) == (i >= 24), "%s", what);
    g_free (what);
    gst_buffer_unref (out);
  }
  fail_unless (seen[GST_MCVT_STATE_TRACKING] > 0);
  fail_unless (seen[GST_MCVT_STATE_DOUBTFUL] > 0);
  fail_unless (seen[GST_MCVT_STATE_LOST] > 0);
  fail_unless (seen[GST_MCVT_STATE_REACQUIRED] > 0);
  fail_unless_equals_int (without_meta, 6);

  gst_object_unref (tracker);
  gst_harness_teardown (h);
  g_ptr_array_unref (frames);
}
GST_END_TEST;

/* ------------------------------------------------------------- debounce */

/* Runs the debouncer as the watcher thread does, in 1 ms steps from 0 to
 * @end_ms: the raw edges (time in ms, level; in time order) of each step
 * fed as they come, then a settle (the poll() timeout). The debounced edges
 * and the steps they came on into @edges and @at; returns their number. */
static guint
run (guint64 period_ms, gboolean start, const guint64 (*raw)[2], guint n, guint64 end_ms,
    McvtGpioEdge *edges, guint64 *at)
{
  McvtDebounce d;
  guint count = 0, next = 0;

  mcvt_debounce_init (&d, period_ms * MS, start);
  for (guint64 t = 0; t <= end_ms; t++) {
    McvtGpioEdge e;

    for (; next < n && raw[next][0] == t; next++)
      if ((e = mcvt_debounce_feed (&d, raw[next][0] * MS, raw[next][1])) != MCVT_GPIO_EDGE_NONE) {
        edges[count] = e;
        at[count++] = t;
      }
    if ((e = mcvt_debounce_settle (&d, t * MS)) != MCVT_GPIO_EDGE_NONE) {
      edges[count] = e;
      at[count++] = t;
    }
  }
  fail_unless_equals_int (next, n);
  return count;
}

GST_START_TEST (test_debounce_clean_press)
{
  McvtDebounce d;
  static const guint64 raw[][2] = {{100, 0}, {400, 1}};
  McvtGpioEdge edges[4];
  guint64 at[4];

  mcvt_debounce_init (&d, 30 * MS, TRUE);
  fail_unless_equals_int (mcvt_debounce_wait_ns (&d, 0), -1);
  mcvt_debounce_edge (&d, 100 * MS, FALSE);
  fail_unless_equals_int64 (mcvt_debounce_wait_ns (&d, 110 * MS), 20 * MS);
  fail_unless_equals_int (mcvt_debounce_settle (&d, 129 * MS), MCVT_GPIO_EDGE_NONE);
  fail_unless_equals_int (mcvt_debounce_settle (&d, 130 * MS), MCVT_GPIO_EDGE_FALLING);
  /* Once. */
  fail_unless_equals_int (mcvt_debounce_settle (&d, 200 * MS), MCVT_GPIO_EDGE_NONE);
  fail_unless_equals_int (mcvt_debounce_wait_ns (&d, 200 * MS), -1);

  /* Pressed at 100 ms, released at 400 ms: one edge each way, 30 ms late. */
  fail_unless_equals_int (run (30, TRUE, raw, 2, 1000, edges, at), 2);
  fail_unless_equals_int (edges[0], MCVT_GPIO_EDGE_FALLING);
  fail_unless_equals_int (at[0], 130);
  fail_unless_equals_int (edges[1], MCVT_GPIO_EDGE_RISING);
  fail_unless_equals_int (at[1], 430);
}
GST_END_TEST;

/* A switch that chatters for 6 ms on press and 4 ms on release. */
GST_START_TEST (test_debounce_chatter)
{
  static const guint64 raw[][2] = {
    {100, 0}, {101, 1}, {102, 0}, {104, 1}, {106, 0},
    {500, 1}, {501, 0}, {503, 1}, {504, 0}, {504, 1},
  };
  McvtGpioEdge edges[16];
  guint64 at[16];

  fail_unless_equals_int (run (30, TRUE, raw, G_N_ELEMENTS (raw), 1000, edges, at), 2);
  fail_unless_equals_int (edges[0], MCVT_GPIO_EDGE_FALLING);
  fail_unless_equals_int (at[0], 136);   /* 30 ms after the last bounce */
  fail_unless_equals_int (edges[1], MCVT_GPIO_EDGE_RISING);
  fail_unless_equals_int (at[1], 534);

  /* Without debouncing every change counts: 10 edges, alternating. */
  fail_unless_equals_int (run (0, TRUE, raw, G_N_ELEMENTS (raw), 1000, edges, at), 10);
  for (guint i = 0; i < 10; i++)
    fail_unless_equals_int (edges[i], i % 2 ? MCVT_GPIO_EDGE_RISING : MCVT_GPIO_EDGE_FALLING);
  /* Each at once; the two edges of one batch (504 ms) in their order. */
  fail_unless_equals_int (at[0], 100);
  fail_unless_equals_int (at[8], 504);
  fail_unless_equals_int (at[9], 504);
}
GST_END_TEST;

/* A glitch shorter than the period, and a level the line already had. */
GST_START_TEST (test_debounce_glitch)
{
  static const guint64 glitch[][2] = {{100, 0}, {110, 1}};
  static const guint64 repeat[][2] = {{100, 1}, {200, 1}};
  static const guint64 boundary[][2] = {{100, 0}, {129, 1}, {159, 0}};
  McvtGpioEdge edges[4];
  guint64 at[4];

  fail_unless_equals_int (run (30, TRUE, glitch, 2, 1000, edges, at), 0);
  /* A missed edge in between (the kernel's queue full): nothing changes. */
  fail_unless_equals_int (run (30, TRUE, repeat, 2, 1000, edges, at), 0);
  /* 29 ms low is a glitch; 30 ms high after it is not a change (it was
   * high); low from 159 ms on counts at 189 ms. */
  fail_unless_equals_int (run (30, TRUE, boundary, 3, 1000, edges, at), 1);
  fail_unless_equals_int (edges[0], MCVT_GPIO_EDGE_FALLING);
  fail_unless_equals_int (at[0], 189);
}
GST_END_TEST;

GST_START_TEST (test_trigger_edges)
{
  fail_unless (mcvt_gpio_edge_triggers (MCVT_GPIO_TRIGGER_FALLING, MCVT_GPIO_EDGE_FALLING));
  fail_if (mcvt_gpio_edge_triggers (MCVT_GPIO_TRIGGER_FALLING, MCVT_GPIO_EDGE_RISING));
  fail_unless (mcvt_gpio_edge_triggers (MCVT_GPIO_TRIGGER_RISING, MCVT_GPIO_EDGE_RISING));
  fail_if (mcvt_gpio_edge_triggers (MCVT_GPIO_TRIGGER_RISING, MCVT_GPIO_EDGE_FALLING));
  fail_unless (mcvt_gpio_edge_triggers (MCVT_GPIO_TRIGGER_BOTH, MCVT_GPIO_EDGE_RISING));
  fail_unless (mcvt_gpio_edge_triggers (MCVT_GPIO_TRIGGER_BOTH, MCVT_GPIO_EDGE_FALLING));
  for (McvtGpioTriggerEdge w = MCVT_GPIO_TRIGGER_RISING; w <= MCVT_GPIO_TRIGGER_BOTH; w++)
    fail_if (mcvt_gpio_edge_triggers (w, MCVT_GPIO_EDGE_NONE));
}
GST_END_TEST;

GST_START_TEST (test_pairs_and_box)
{
  gdouble a = -1, b = -1;
  GstMcvtBox box;

  fail_unless (mcvt_box_parse_pair ("320,240", &a, &b));
  fail_unless (a == 320 && b == 240);
  fail_unless (mcvt_box_parse_pair (" 12.5 , -3 ", &a, &b));
  fail_unless (a == 12.5 && b == -3);
  for (guint i = 0; i < 7; i++) {
    static const gchar *const bad[] = {"", "1", "1,", "1,2,3", "a,b", "nan,1", "0x10,2"};
    fail_if (mcvt_box_parse_pair (bad[i], &a, &b), "\"%s\" parsed", bad[i]);
    fail_unless (a == 12.5 && b == -3, "\"%s\" changed the values", bad[i]);
  }
  fail_if (mcvt_box_parse_pair (NULL, &a, &b));
  /* a size: both above 0, the values untouched otherwise */
  fail_unless (mcvt_box_parse_size ("64, 48", &a, &b));
  fail_unless (a == 64 && b == 48);
  fail_if (mcvt_box_parse_size ("12.5,-3", &a, &b));
  fail_if (mcvt_box_parse_size ("0,4", &a, &b));
  fail_unless (a == 64 && b == 48);

  /* a box: four decimal numbers, blanks around the commas, a positive size */
  fail_unless (mcvt_box_parse (" 10 , 20.5,3e1 ,40 ", &box));
  fail_unless (box.x == 10 && box.y == 20.5 && box.width == 30 && box.height == 40);
  for (guint i = 0; i < 6; i++) {
    static const gchar *const bad[] = {"10,20,30", "10,20,30,40,", "0x10,20,30,40",
      "10,20,0,40", "10,20,30,inf", "10;20;30;40"};
    fail_if (mcvt_box_parse (bad[i], &box), "\"%s\" parsed as a box", bad[i]);
  }

  box = mcvt_box_centred_at (160, 120, 64, 48);
  fail_unless (box.x == 128 && box.y == 96 && box.width == 64 && box.height == 48);
}
GST_END_TEST;

static Suite *
mcvtgpiologic_suite (void)
{
  Suite *s = suite_create ("mcvtgpiologic");
  TCase *tc = tcase_create ("general");

  suite_add_tcase (s, tc);
  tcase_add_test (tc, test_levels_every_state);
  tcase_add_test (tc, test_levels_on_tracked_frames);
  tcase_add_test (tc, test_debounce_clean_press);
  tcase_add_test (tc, test_debounce_chatter);
  tcase_add_test (tc, test_debounce_glitch);
  tcase_add_test (tc, test_trigger_edges);
  tcase_add_test (tc, test_pairs_and_box);
  return s;
}

GST_CHECK_MAIN (mcvtgpiologic);
