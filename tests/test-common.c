#include "test-common.h"

#include <math.h>
#include <stdlib.h>

int test_failures = 0;
int test_checks = 0;

void
test_check (int ok, const char *what, const char *file, int line)
{
  test_checks++;
  if (!ok) {
    test_failures++;
    fprintf (stderr, "%s:%d: check failed: %s\n", file, line, what);
  }
}

void
test_check_near (double a, double b, double tol, const char *an,
    const char *bn, const char *file, int line)
{
  test_checks++;
  if (!(fabs (a - b) <= tol)) {
    test_failures++;
    fprintf (stderr, "%s:%d: %s = %.9g, %s = %.9g, differ by more than %g\n",
        file, line, an, a, bn, b, tol);
  }
}

static const char *
env_path (const char *var, const char *relative)
{
  static char buf[4096];
  const char *dir = getenv (var);
  snprintf (buf, sizeof buf, "%s/%s", dir ? dir : ".", relative);
  return buf;
}

const char *
test_shared_path (const char *relative)
{
  return env_path ("MCVT_SHARED_DIR", relative);
}

const char *
test_assets_path (const char *relative)
{
  return env_path ("MCVT_ASSETS_DIR", relative);
}

int
test_finish (void)
{
  printf ("%d passed, %d failed\n", test_checks - test_failures, test_failures);
  return test_failures ? 1 : 0;
}
