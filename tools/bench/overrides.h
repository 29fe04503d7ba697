/* --param NAME=VALUE: McvtParams fields set on every MCVT tracker of a run. */
#ifndef BENCH_OVERRIDES_H
#define BENCH_OVERRIDES_H

#include "mcvt.h"

#include <glib.h>
#include <stdbool.h>

typedef struct _BenchOverrides BenchOverrides;

BenchOverrides *bench_overrides_new (void);
void bench_overrides_free (BenchOverrides *overrides);

/* Adds "NAME=VALUE"; fails on an unknown name, a value that is not a number,
 * or a fraction for a whole-number field. */
bool bench_overrides_add (BenchOverrides *overrides, const char *text, GError **error);

/* Sets the fields on @params, in the order they were added (NULL: none). */
void bench_overrides_apply (const BenchOverrides *overrides, McvtParams *params);

/* The names --param takes, comma-separated; free with g_free(). */
char *bench_overrides_names (void);

#endif
