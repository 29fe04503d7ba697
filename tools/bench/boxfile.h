/* Box files: one "x,y,w,h" line per frame. The OTB ground truth
 * (groundtruth_rect.txt), a tracker's stored results, and what --results
 * writes all have this form. */
#ifndef BENCH_BOXFILE_H
#define BENCH_BOXFILE_H

#include "box.h"

#include <glib.h>
#include <stdbool.h>

/* Reads @path into a new array of BenchBox, one per line. Fields may be
 * separated by a comma, spaces or tabs (or a comma between blanks); "NaN" is
 * a valid number; CRLF line ends and blank lines at the end are accepted.
 * Returns NULL and sets @error (naming the file and the line) when the file
 * cannot be read or a line does not hold exactly four numbers. */
GArray *bench_boxfile_read (const char *path, GError **error);

/* Writes @n boxes to @path, one "x,y,w,h" line each, with enough digits to
 * read back the same doubles' pixel values (non-finite fields as NaN). */
bool bench_boxfile_write (const char *path, const BenchBox *boxes, int n,
    GError **error);

#endif
