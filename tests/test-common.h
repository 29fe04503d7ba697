/* Small helpers shared by the unit tests: checks that report file and line,
 * and the paths of the shared data the tests read. A test program returns
 * test_finish(): 0 when every check held, 1 otherwise. */
#ifndef MCVT_TEST_COMMON_H
#define MCVT_TEST_COMMON_H

#include <stdio.h>

extern int test_failures;
extern int test_checks;

#define CHECK(cond) test_check ((cond), #cond, __FILE__, __LINE__)
#define CHECK_NEAR(a, b, tol) test_check_near ((a), (b), (tol), #a, #b, __FILE__, __LINE__)

void test_check (int ok, const char *what, const char *file, int line);
void test_check_near (double a, double b, double tol, const char *an,
    const char *bn, const char *file, int line);

/* $MCVT_SHARED_DIR/<relative>, in a static buffer. */
const char *test_shared_path (const char *relative);

/* $MCVT_ASSETS_DIR/<relative>, in a static buffer. */
const char *test_assets_path (const char *relative);

/* Prints "N passed, M failed" and returns the exit status. */
int test_finish (void);

#endif
