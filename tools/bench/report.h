/* The report: tables on stdout and the JSON file of --json. */
#ifndef BENCH_REPORT_H
#define BENCH_REPORT_H

#include "cpu.h"
#include "results.h"

#include <glib.h>
#include <stdbool.h>
#include <stdio.h>

/* What the report says about the run beyond the scores. */
typedef struct {
  int argc;
  char **argv;           /* the command line, recorded in the JSON */
  int threads;           /* --threads */
  const char *pixels;    /* the decoding: "bgr" or "i420" (--pixels) */
  const char *idct;      /* and its inverse DCT, "slow" or "fast" (--idct, or
                          * the decoding's default) */
  double start;          /* --start: the fraction of each sequence cut before its run */
  const char *opencv_version;  /* of mcvt-bench-opencv.so; NULL when the run
                                * did not load it (no OpenCV tracker, no plots) */
  int opencv_threads;    /* what the module's OpenCV then reported; unused when
                          * not loaded */
  const BenchCpu *cpu;   /* the processor, and whether OpenCV's AVX-512 ran */
  double peak_rss_mb;    /* peak resident memory of the whole run, MB (VmHWM) */
  double wall_s;         /* wall-clock seconds of the whole run */
  const GPtrArray *skipped;  /* char *: why each skipped sequence folder did
                              * not load; NULL or empty: none */
} BenchReportContext;

/* Prints to @out the overall table (a row per tracker), the per-sequence
 * table (a row per sequence, a column per tracker) and, when any sequence
 * has attributes, the per-attribute table. */
void bench_report_print (FILE *out, const BenchResults *results,
    const BenchReportContext *context);

/* Writes the JSON report to @path (schema: see the comment in report.c).
 * Fails, naming @path, when it cannot be written. */
bool bench_report_write_json (const char *path, const BenchResults *results,
    const BenchReportContext *context, GError **error);

#endif
