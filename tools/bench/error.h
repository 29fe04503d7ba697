/* The GError domain of mcvt-bench. Every message names the file or folder it
 * is about, so main() only has to print it. */
#ifndef BENCH_ERROR_H
#define BENCH_ERROR_H

#include <glib.h>
#include <stdio.h>

G_BEGIN_DECLS

#define BENCH_ERROR (bench_error_quark ())

typedef enum {
  BENCH_ERROR_NOT_A_SEQUENCE,  /* a folder without img/ or groundtruth_rect.txt */
  BENCH_ERROR_BAD_FILE,        /* a file was read but its content is wrong */
  BENCH_ERROR_IO,              /* a file or folder could not be read or written */
  BENCH_ERROR_TRACKER,         /* a tracker could not be created or started */
  BENCH_ERROR_USAGE,           /* a bad command line */
} BenchErrorCode;

GQuark bench_error_quark (void);

/* Closes @f, which was written to @path; false with @error when a write or
 * the close failed (data may be missing on disk). */
gboolean bench_close_written (FILE *f, const char *path, GError **error);

G_END_DECLS

#endif
