/* The target-selection datagrams (mcvtselectproto.h). */
#include "mcvtselectproto.h"

#include <math.h>
#include <string.h>

#define MAGIC "MCVT1"

const gchar *
mcvt_select_action_name (McvtSelectAction action)
{
  switch (action) {
    case MCVT_SELECT_BOX:
      return "SELECT";
    case MCVT_SELECT_POINT:
      return "POINT";
    case MCVT_SELECT_CANCEL:
      return "CANCEL";
  }
  return "?";
}

static gboolean
parse_number (const gchar *word, gdouble *v)
{
  gchar *end;

  *v = g_ascii_strtod (word, &end);
  return end != word && *end == '\0' && isfinite (*v);
}

static gboolean
parse_time (const gchar *word, guint64 *v)
{
  gchar *end;

  if (!g_ascii_isdigit (word[0]))
    return FALSE;
  *v = g_ascii_strtoull (word, &end, 10);
  return *end == '\0' && *v != G_MAXUINT64;
}

/* The fields after the command word: the time, then @n numbers. */
static gboolean
parse_fields (gchar **w, guint n, McvtSelectCommand *c, gchar **error)
{
  gdouble *out[4] = { &c->x, &c->y, &c->w, &c->h };

  if (g_strv_length (w) != n + 1) {
    *error = g_strdup_printf ("%s takes a frame time and %u numbers, not %u fields",
        mcvt_select_action_name (c->action), n, g_strv_length (w));
    return FALSE;
  }
  if (!parse_time (w[0], &c->frame_time_us)) {
    *error = g_strdup_printf ("frame time '%s' is not a whole number of microseconds", w[0]);
    return FALSE;
  }
  for (guint i = 0; i < n; i++)
    if (!parse_number (w[1 + i], out[i])) {
      *error = g_strdup_printf ("'%s' is not a finite number", w[1 + i]);
      return FALSE;
    }
  if (c->action == MCVT_SELECT_BOX && !(c->w > 0 && c->h > 0)) {
    *error = g_strdup_printf ("box %gx%g has no area", c->w, c->h);
    return FALSE;
  }
  return TRUE;
}

static gboolean
parse_words (gchar **w, McvtSelectCommand *c, gchar **error)
{
  if (!w[0] || strcmp (w[0], MAGIC) != 0 || !w[1]) {
    *error = g_strdup ("not an " MAGIC " command (it starts \"" MAGIC " SELECT\", \"" MAGIC
        " POINT\" or \"" MAGIC " CANCEL\")");
    return FALSE;
  }
  memset (c, 0, sizeof *c);
  if (strcmp (w[1], "SELECT") == 0) {
    c->action = MCVT_SELECT_BOX;
    return parse_fields (w + 2, 4, c, error);
  }
  if (strcmp (w[1], "POINT") == 0) {
    c->action = MCVT_SELECT_POINT;
    return parse_fields (w + 2, 2, c, error);
  }
  if (strcmp (w[1], "CANCEL") == 0) {
    c->action = MCVT_SELECT_CANCEL;
    if (w[2]) {
      *error = g_strdup ("CANCEL takes no fields");
      return FALSE;
    }
    return TRUE;
  }
  *error = g_strdup_printf ("unknown command '%s'", w[1]);
  return FALSE;
}

gboolean
mcvt_select_parse (const gchar *data, gsize size, McvtSelectCommand *command, gchar **error)
{
  gchar *line, **words;
  gboolean ok;

  if (size > MCVT_SELECT_MAX_LENGTH) {
    *error = g_strdup_printf ("%" G_GSIZE_FORMAT " bytes: longer than a command (%d)", size,
        MCVT_SELECT_MAX_LENGTH);
    return FALSE;
  }
  if (size && data[size - 1] == '\n')
    size--;
  if (size && data[size - 1] == '\r')
    size--;
  if (memchr (data, '\0', size) || memchr (data, '\n', size)) {
    *error = g_strdup ("not one line of text");
    return FALSE;
  }
  line = g_strndup (data, size);
  /* one or more blanks between fields */
  words = g_regex_split_simple ("[ \t]+", g_strstrip (line), 0, 0);
  ok = parse_words (words, command, error);
  g_strfreev (words);
  g_free (line);
  return ok;
}

static void
append_number (GString *s, gdouble v)
{
  gchar buf[G_ASCII_DTOSTR_BUF_SIZE];

  g_string_append_c (s, ' ');
  g_string_append (s, g_ascii_formatd (buf, sizeof buf, "%.10g", v));
}

gchar *
mcvt_select_format (const McvtSelectCommand *c)
{
  GString *s = g_string_new (MAGIC " ");

  g_string_append (s, mcvt_select_action_name (c->action));
  if (c->action != MCVT_SELECT_CANCEL) {
    g_string_append_printf (s, " %" G_GUINT64_FORMAT, c->frame_time_us);
    append_number (s, c->x);
    append_number (s, c->y);
    if (c->action == MCVT_SELECT_BOX) {
      append_number (s, c->w);
      append_number (s, c->h);
    }
  }
  g_string_append_c (s, '\n');
  return g_string_free (s, FALSE);
}
