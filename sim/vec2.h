/* vec2.h - two doubles at once where the compiler has vector types (gcc and clang: SSE2 on
 * x86-64), for loops whose two lanes each do what the scalar loop does, in its order: the same
 * numbers as the scalar code (C11 does not fuse a * b + c into one rounding). */
#ifndef ROVERLAB_SIM_VEC2_H
#define ROVERLAB_SIM_VEC2_H

#include <string.h>

#if defined(__GNUC__) && !defined(SIM_VEC2_OFF) /* SIM_VEC2_OFF: the scalar code (tests) */
typedef double SimV2 __attribute__((vector_size(16)));
#define SIM_V2 1
#define SIM_V2_INLINE inline __attribute__((always_inline))
#else
#define SIM_V2_INLINE inline
#endif

/* y[c] += x[c] a for c in [0, n) */
static SIM_V2_INLINE void vec2_add_scaled(double *y, double a, const double *x, int n) {
  int c = 0;
#ifdef SIM_V2
  for (; c + 2 <= n; c += 2) {
    SimV2 xv, yv;
    memcpy(&xv, x + c, sizeof xv);
    memcpy(&yv, y + c, sizeof yv);
    yv += xv * a;
    memcpy(y + c, &yv, sizeof yv);
  }
#endif
  for (; c < n; c++) y[c] += x[c] * a;
}

/* y[c] -= a x[c] for c in [c0, c1) */
static SIM_V2_INLINE void vec2_sub_scaled(double *y, double a, const double *x, int c0, int c1) {
  int c = c0;
#ifdef SIM_V2
  for (; c + 2 <= c1; c += 2) {
    SimV2 xv, yv;
    memcpy(&xv, x + c, sizeof xv);
    memcpy(&yv, y + c, sizeof yv);
    yv -= a * xv;
    memcpy(y + c, &yv, sizeof yv);
  }
#endif
  for (; c < c1; c++) y[c] -= a * x[c];
}

#endif
