/* The target-selection datagrams (plugins/mcvtselectproto.c): the three
 * commands as documented, their text and back, and bad datagrams refused
 * with a reason. */
#include "test-plugins-common.h"

#include <string.h>

#include "mcvtselectproto.h"

static McvtSelectCommand
parse_ok (const gchar *text)
{
  McvtSelectCommand c;
  gchar *error = NULL;

  fail_unless (mcvt_select_parse (text, strlen (text), &c, &error), "'%s': %s", text, error);
  return c;
}

static void
parse_bad (const gchar *text, gsize size, const gchar *reason)
{
  McvtSelectCommand c;
  gchar *error = NULL;

  fail_if (mcvt_select_parse (text, size, &c, &error), "'%s' was taken", text);
  fail_unless (error && strstr (error, reason), "'%s': the reason is '%s', not '%s'", text,
      error, reason);
  g_free (error);
}

GST_START_TEST (test_commands)
{
  McvtSelectCommand c = parse_ok ("MCVT1 SELECT 1765939093123456 541 296.5 188 130\n");

  fail_unless_equals_int (c.action, MCVT_SELECT_BOX);
  fail_unless_equals_uint64 (c.frame_time_us, G_GUINT64_CONSTANT (1765939093123456));
  fail_unless (c.x == 541 && c.y == 296.5 && c.w == 188 && c.h == 130);
  c = parse_ok ("MCVT1  POINT\t0 320 -12.25\r\n");
  fail_unless_equals_int (c.action, MCVT_SELECT_POINT);
  fail_unless_equals_uint64 (c.frame_time_us, 0);
  fail_unless (c.x == 320 && c.y == -12.25);
  c = parse_ok ("MCVT1 CANCEL");
  fail_unless_equals_int (c.action, MCVT_SELECT_CANCEL);
}
GST_END_TEST;

GST_START_TEST (test_format_round_trip)
{
  McvtSelectCommand c = { MCVT_SELECT_BOX, 42, 1.5, 2.25, 100, 50.125 }, back;
  gchar *text = mcvt_select_format (&c), *error = NULL;

  fail_unless_equals_string (text, "MCVT1 SELECT 42 1.5 2.25 100 50.125\n");
  fail_unless (mcvt_select_parse (text, strlen (text), &back, &error), "%s", error);
  fail_unless (back.action == c.action && back.frame_time_us == c.frame_time_us
      && back.x == c.x && back.y == c.y && back.w == c.w && back.h == c.h);
  g_free (text);
  c = (McvtSelectCommand) { .action = MCVT_SELECT_CANCEL };
  text = mcvt_select_format (&c);
  fail_unless_equals_string (text, "MCVT1 CANCEL\n");
  g_free (text);
}
GST_END_TEST;

GST_START_TEST (test_bad)
{
  gchar long_line[MCVT_SELECT_MAX_LENGTH + 10];

  parse_bad ("", 0, "not an MCVT1 command");
  parse_bad ("HELLO", 5, "not an MCVT1 command");
  parse_bad ("MCVT2 CANCEL", 12, "not an MCVT1 command");
  parse_bad ("MCVT1 ZOOM 3", 12, "unknown command 'ZOOM'");
  parse_bad ("MCVT1 SELECT 1 2 3 4", 20, "4 numbers, not 4 fields");
  parse_bad ("MCVT1 SELECT 1 2 3 4 5 6", 24, "not 6 fields");
  parse_bad ("MCVT1 SELECT -1 2 3 4 5", 23, "frame time '-1'");
  parse_bad ("MCVT1 SELECT 1 2 nan 4 5", 24, "'nan' is not a finite number");
  parse_bad ("MCVT1 SELECT 1 2 3x 4 5", 23, "'3x' is not a finite number");
  parse_bad ("MCVT1 SELECT 1 2 3 0 5", 22, "has no area");
  parse_bad ("MCVT1 POINT 1 2", 15, "2 numbers, not 2 fields");
  parse_bad ("MCVT1 CANCEL 5", 14, "CANCEL takes no fields");
  parse_bad ("MCVT1 CANCEL\nMCVT1 CANCEL", 25, "not one line");
  parse_bad ("MCVT1 CAN\0CEL", 13, "not one line");
  memset (long_line, ' ', sizeof long_line);
  parse_bad (long_line, sizeof long_line, "longer than a command");
}
GST_END_TEST;

static Suite *
mcvtselectproto_suite (void)
{
  Suite *s = suite_create ("mcvtselectproto");
  TCase *tc = tcase_create ("general");

  suite_add_tcase (s, tc);
  tcase_add_test (tc, test_commands);
  tcase_add_test (tc, test_format_round_trip);
  tcase_add_test (tc, test_bad);
  return s;
}

GST_CHECK_MAIN (mcvtselectproto);
