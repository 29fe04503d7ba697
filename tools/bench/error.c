/* The GError domain of mcvt-bench. */
#include "error.h"

G_DEFINE_QUARK (mcvt-bench-error-quark, bench_error)
