/* --param NAME=VALUE: changes to the McvtParams of every MCVT tracker of a
 * run, so that a protocol (docs/protocol.md) can sweep a parameter with the
 * benchmark itself instead of a scratch driver. */
#include "overrides.h"

#include "error.h"

#include <stddef.h>
#include <stdlib.h>
#include <string.h>

typedef enum { FIELD_DOUBLE, FIELD_INT } FieldType;

typedef struct {
  const char *name;
  FieldType type;
  size_t offset;
} Field;

#define DOUBLE_FIELD(f) { #f, FIELD_DOUBLE, offsetof (McvtParams, f) }
#define INT_FIELD(f) { #f, FIELD_INT, offsetof (McvtParams, f) }

static const Field fields[] = {
  DOUBLE_FIELD (padding), DOUBLE_FIELD (output_sigma_factor), DOUBLE_FIELD (lambda),
  DOUBLE_FIELD (learning_rate), INT_FIELD (cell_size), DOUBLE_FIELD (max_patch_area),
  DOUBLE_FIELD (scale_step), INT_FIELD (scale_model_min_cells),
  DOUBLE_FIELD (gate_g1), DOUBLE_FIELD (gate_g2), DOUBLE_FIELD (gate_g3),
  DOUBLE_FIELD (tau1), DOUBLE_FIELD (tau2), DOUBLE_FIELD (correct_margin),
  DOUBLE_FIELD (correct_peak_ratio), DOUBLE_FIELD (hidden_score),
  INT_FIELD (lost_check_interval), INT_FIELD (network_interval),
  INT_FIELD (sticky_doubt),
};

struct _BenchOverrides {
  GArray *names;   /* const Field * */
  GArray *values;  /* double */
};

static const Field *
find_field (const char *name)
{
  for (size_t i = 0; i < G_N_ELEMENTS (fields); i++)
    if (strcmp (fields[i].name, name) == 0)
      return &fields[i];
  return NULL;
}

BenchOverrides *
bench_overrides_new (void)
{
  BenchOverrides *o = g_new0 (BenchOverrides, 1);
  o->names = g_array_new (FALSE, FALSE, sizeof (const Field *));
  o->values = g_array_new (FALSE, FALSE, sizeof (double));
  return o;
}

void
bench_overrides_free (BenchOverrides *o)
{
  if (!o)
    return;
  g_array_free (o->names, TRUE);
  g_array_free (o->values, TRUE);
  g_free (o);
}

bool
bench_overrides_add (BenchOverrides *o, const char *text, GError **error)
{
  const char *eq = strchr (text, '=');
  char *name = eq ? g_strndup (text, eq - text) : g_strdup (text);
  const Field *field = find_field (name);
  char *end = NULL;
  double value = eq ? strtod (eq + 1, &end) : 0;
  bool ok = false;

  if (!field)
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_USAGE,
        "--param %s: no such parameter (see --help for the list)", text);
  else if (!eq || end == eq + 1 || *end)
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_USAGE,
        "--param %s: wants NAME=NUMBER", text);
  else if (field->type == FIELD_INT && value != (int) value)
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_USAGE,
        "--param %s: %s is a whole number", text, name);
  else {
    g_array_append_val (o->names, field);
    g_array_append_val (o->values, value);
    ok = true;
  }
  g_free (name);
  return ok;
}

void
bench_overrides_apply (const BenchOverrides *o, McvtParams *params)
{
  for (guint i = 0; o && i < o->names->len; i++) {
    const Field *f = g_array_index (o->names, const Field *, i);
    double v = g_array_index (o->values, double, i);
    char *at = (char *) params + f->offset;
    if (f->type == FIELD_DOUBLE)
      *(double *) at = v;
    else
      *(int *) at = (int) v;
  }
}

char *
bench_overrides_names (void)
{
  GString *s = g_string_new (NULL);
  for (size_t i = 0; i < G_N_ELEMENTS (fields); i++)
    g_string_append_printf (s, "%s%s", i ? ", " : "", fields[i].name);
  return g_string_free (s, FALSE);
}
