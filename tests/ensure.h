/* ensure.h - minimal test assertions shared by every test program.
 * ENSURE(cond) and ENSURE_NEAR(x, want, tol) print the location and fail the test. */
#ifndef ROVERLAB_TEST_ENSURE_H
#define ROVERLAB_TEST_ENSURE_H
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static int ensure_failures = 0;

#define ENSURE(cond)                                                              \
  do {                                                                            \
    if (!(cond)) {                                                                \
      fprintf(stderr, "%s:%d: ENSURE failed: %s\n", __FILE__, __LINE__, #cond);   \
      ensure_failures++;                                                          \
    }                                                                             \
  } while (0)

#define ENSURE_NEAR(x, want, tol)                                                 \
  do {                                                                            \
    double ensure_x_ = (double)(x), ensure_w_ = (double)(want);                   \
    double ensure_t_ = (double)(tol);                                             \
    if (!(fabs(ensure_x_ - ensure_w_) <= ensure_t_)) {                            \
      fprintf(stderr, "%s:%d: ENSURE_NEAR failed: %s = %.9g, want %.9g +- %.3g\n", \
              __FILE__, __LINE__, #x, ensure_x_, ensure_w_, ensure_t_);           \
      ensure_failures++;                                                          \
    }                                                                             \
  } while (0)

#define ENSURE_DONE() (ensure_failures ? EXIT_FAILURE : EXIT_SUCCESS)

#endif
