/* The JSON writer of json.h. */
#include "json.h"

#include <glib.h>
#include <math.h>

void
bench_json_init (BenchJson *json, FILE *f)
{
  *json = (BenchJson) { .f = f };
}

static void
newline (BenchJson *json)
{
  fputc ('\n', json->f);
  for (int i = 0; i < json->depth; i++)
    fputs ("  ", json->f);
}

/* Whatever comes before a value or a key: a comma after the previous item,
 * and a new line inside objects. */
static void
before_item (BenchJson *json)
{
  if (json->after_key) {
    json->after_key = false;
    return;
  }
  if (json->depth == 0)
    return;
  if (json->has_items[json->depth])
    fputs (json->inline_[json->depth] ? ", " : ",", json->f);
  json->has_items[json->depth] = true;
  if (!json->inline_[json->depth])
    newline (json);
}

static void
open_container (BenchJson *json, char bracket, bool inline_)
{
  before_item (json);
  fputc (bracket, json->f);
  if (json->depth < BENCH_JSON_MAX_DEPTH - 1)
    json->depth++;
  json->has_items[json->depth] = false;
  json->inline_[json->depth] = inline_;
}

static void
close_container (BenchJson *json, char bracket)
{
  bool had_items = json->has_items[json->depth];
  bool inline_ = json->inline_[json->depth];
  if (json->depth > 0)
    json->depth--;
  if (had_items && !inline_)
    newline (json);
  fputc (bracket, json->f);
  if (json->depth == 0)
    fputc ('\n', json->f);
}

void
bench_json_begin_object (BenchJson *json)
{
  open_container (json, '{', false);
}

void
bench_json_end_object (BenchJson *json)
{
  close_container (json, '}');
}

void
bench_json_begin_array (BenchJson *json)
{
  open_container (json, '[', true);
}

void
bench_json_end_array (BenchJson *json)
{
  close_container (json, ']');
}

static void
put_string (FILE *f, const char *value)
{
  /* Paths are bytes; JSON must be UTF-8, so invalid bytes become U+FFFD. */
  char *valid = g_utf8_make_valid (value, -1);

  fputc ('"', f);
  for (const unsigned char *p = (const unsigned char *) valid; *p; p++) {
    switch (*p) {
      case '"': fputs ("\\\"", f); break;
      case '\\': fputs ("\\\\", f); break;
      case '\b': fputs ("\\b", f); break;
      case '\f': fputs ("\\f", f); break;
      case '\n': fputs ("\\n", f); break;
      case '\r': fputs ("\\r", f); break;
      case '\t': fputs ("\\t", f); break;
      default:
        if (*p < 0x20 || *p == 0x7f)
          fprintf (f, "\\u%04x", *p);
        else
          fputc (*p, f);
    }
  }
  fputc ('"', f);
  g_free (valid);
}

void
bench_json_key (BenchJson *json, const char *key)
{
  before_item (json);
  put_string (json->f, key);
  fputs (": ", json->f);
  json->after_key = true;
}

void
bench_json_string (BenchJson *json, const char *value)
{
  if (!value) {
    bench_json_null (json);
    return;
  }
  before_item (json);
  put_string (json->f, value);
}

void
bench_json_number (BenchJson *json, double value)
{
  char buf[G_ASCII_DTOSTR_BUF_SIZE];
  if (!isfinite (value)) {
    bench_json_null (json);
    return;
  }
  before_item (json);
  /* Enough digits for scores and milliseconds; '.' whatever the locale. */
  fputs (g_ascii_formatd (buf, sizeof buf, "%.10g", value), json->f);
}

void
bench_json_int (BenchJson *json, long long value)
{
  before_item (json);
  fprintf (json->f, "%lld", value);
}

void
bench_json_bool (BenchJson *json, bool value)
{
  before_item (json);
  fputs (value ? "true" : "false", json->f);
}

void
bench_json_null (BenchJson *json)
{
  before_item (json);
  fputs ("null", json->f);
}
