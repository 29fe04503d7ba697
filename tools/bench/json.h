/* A small JSON writer on a FILE: objects one member per line, arrays on one
 * line, strings escaped (and made valid UTF-8), NaN and infinities written
 * as null. Enough for the report; no dependency. */
#ifndef BENCH_JSON_H
#define BENCH_JSON_H

#include <stdbool.h>
#include <stdio.h>

#define BENCH_JSON_MAX_DEPTH 32

typedef struct {
  FILE *f;
  int depth;
  bool has_items[BENCH_JSON_MAX_DEPTH];  /* per open container: write a comma first */
  bool inline_[BENCH_JSON_MAX_DEPTH];    /* per open container: arrays stay on one line */
  bool after_key;                         /* a key was written, its value comes next */
} BenchJson;

/* Starts writing one JSON value (the whole document) to @f. */
void bench_json_init (BenchJson *json, FILE *f);

/* Containers: objects take bench_json_key() before each member. */
void bench_json_begin_object (BenchJson *json);
void bench_json_end_object (BenchJson *json);
void bench_json_begin_array (BenchJson *json);
void bench_json_end_array (BenchJson *json);

/* The key of the next member of the current object. */
void bench_json_key (BenchJson *json, const char *key);

/* Values. A NULL string is null; a non-finite number is null. */
void bench_json_string (BenchJson *json, const char *value);
void bench_json_number (BenchJson *json, double value);
void bench_json_int (BenchJson *json, long long value);
void bench_json_bool (BenchJson *json, bool value);
void bench_json_null (BenchJson *json);

#endif
