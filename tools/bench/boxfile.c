/* Reading and writing "x,y,w,h" box files. */
#include "boxfile.h"

#include "error.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

static void
skip_blanks (const char **p)
{
  while (**p == ' ' || **p == '\t')
    (*p)++;
}

/* Blanks, a comma, or a comma between blanks: the separators OTB, UAV123,
 * DTB70 and UAVDT files use. Two commas in a row are not one separator, so
 * an empty field is an error rather than a shifted box. */
static bool
skip_separator (const char **p)
{
  const char *start = *p;
  skip_blanks (p);
  if (**p == ',') {
    (*p)++;
    skip_blanks (p);
  }
  return *p != start;
}

static bool
parse_box (const char *line, BenchBox *box)
{
  double v[4];
  const char *p = line;

  skip_blanks (&p);
  for (int i = 0; i < 4; i++) {
    char *end;
    if (i > 0 && !skip_separator (&p))
      return false;
    /* g_ascii_strtod: a '.' decimal point whatever the locale; it reads
     * "NaN" like strtod does. */
    v[i] = g_ascii_strtod (p, &end);
    if (end == p)
      return false;
    p = end;
  }
  skip_blanks (&p);
  if (*p != '\0')
    return false;
  *box = (BenchBox) { v[0], v[1], v[2], v[3] };
  return true;
}

static bool
is_blank (const char *line)
{
  return line[strspn (line, " \t\r")] == '\0';
}

GArray *
bench_boxfile_read (const char *path, GError **error)
{
  char *text;
  GError *read_error = NULL;

  if (!g_file_get_contents (path, &text, NULL, &read_error)) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_IO, "%s", read_error->message);
    g_error_free (read_error);
    return NULL;
  }

  char **lines = g_strsplit (text, "\n", -1);
  g_free (text);

  /* Blank lines only count as an error where a box follows them. */
  int n = g_strv_length (lines);
  while (n > 0 && is_blank (lines[n - 1]))
    n--;

  GArray *boxes = g_array_sized_new (FALSE, FALSE, sizeof (BenchBox), n);
  for (int i = 0; i < n; i++) {
    char *line = lines[i];
    size_t len = strlen (line);
    BenchBox box;

    if (len > 0 && line[len - 1] == '\r')
      line[len - 1] = '\0';
    if (!parse_box (line, &box)) {
      g_set_error (error, BENCH_ERROR, BENCH_ERROR_BAD_FILE,
          "%s:%d: expected four numbers x,y,w,h, found \"%.60s\"", path, i + 1, line);
      g_array_free (boxes, TRUE);
      g_strfreev (lines);
      return NULL;
    }
    g_array_append_val (boxes, box);
  }
  g_strfreev (lines);
  return boxes;
}

static void
put_number (FILE *f, double v, const char *after)
{
  char buf[G_ASCII_DTOSTR_BUF_SIZE];
  if (isfinite (v))
    fputs (g_ascii_formatd (buf, sizeof buf, "%.10g", v), f);
  else
    fputs ("NaN", f);
  fputs (after, f);
}

bool
bench_boxfile_write (const char *path, const BenchBox *boxes, int n,
    GError **error)
{
  FILE *f = fopen (path, "w");
  if (!f) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_IO, "%s: cannot write: %s",
        path, g_strerror (errno));
    return false;
  }
  for (int i = 0; i < n; i++) {
    put_number (f, boxes[i].x, ",");
    put_number (f, boxes[i].y, ",");
    put_number (f, boxes[i].w, ",");
    put_number (f, boxes[i].h, "\n");
  }
  return bench_close_written (f, path, error);
}
