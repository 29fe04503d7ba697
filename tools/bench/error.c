/* The GError domain of mcvt-bench. */
#include "error.h"

#include <errno.h>

G_DEFINE_QUARK (mcvt-bench-error-quark, bench_error)

gboolean
bench_close_written (FILE *f, const char *path, GError **error)
{
  gboolean ok = !ferror (f);
  if (fclose (f) != 0)
    ok = FALSE;
  if (!ok)
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_IO, "%s: write failed: %s",
        path, g_strerror (errno));
  return ok;
}
