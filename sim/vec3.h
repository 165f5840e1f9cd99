/* vec3.h - small 3-vector and 3x3 matrix helpers (row-major double[9]) shared by sim/. */
#ifndef ROVERLAB_SIM_VEC3_H
#define ROVERLAB_SIM_VEC3_H
#include <math.h>

static inline double vec3_dot(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* r = a x b; r may be a or b */
static inline void vec3_cross(const double a[3], const double b[3], double r[3]) {
  double x = a[1] * b[2] - a[2] * b[1];
  double y = a[2] * b[0] - a[0] * b[2];
  double z = a[0] * b[1] - a[1] * b[0];
  r[0] = x;
  r[1] = y;
  r[2] = z;
}

static inline double vec3_norm(const double a[3]) { return sqrt(vec3_dot(a, a)); }

/* out = R v */
static inline void mat3_vec(const double R[9], const double v[3], double out[3]) {
  for (int i = 0; i < 3; i++) out[i] = R[3 * i] * v[0] + R[3 * i + 1] * v[1] + R[3 * i + 2] * v[2];
}

/* out = a^-1 for the 3x3 matrix a with row stride lda (3, or ODE's 4); -1 when singular */
static inline int mat3_inverse(const double *a, int lda, double out[9]) {
  double c00 = a[lda + 1] * a[2 * lda + 2] - a[lda + 2] * a[2 * lda + 1];
  double c01 = a[lda + 2] * a[2 * lda + 0] - a[lda + 0] * a[2 * lda + 2];
  double c02 = a[lda + 0] * a[2 * lda + 1] - a[lda + 1] * a[2 * lda + 0];
  double det = a[0] * c00 + a[1] * c01 + a[2] * c02;
  if (!(fabs(det) > 0)) return -1;
  double id = 1.0 / det;
  out[0] = c00 * id;
  out[1] = (a[2] * a[2 * lda + 1] - a[1] * a[2 * lda + 2]) * id;
  out[2] = (a[1] * a[lda + 2] - a[2] * a[lda + 1]) * id;
  out[3] = c01 * id;
  out[4] = (a[0] * a[2 * lda + 2] - a[2] * a[2 * lda + 0]) * id;
  out[5] = (a[2] * a[lda + 0] - a[0] * a[lda + 2]) * id;
  out[6] = c02 * id;
  out[7] = (a[1] * a[2 * lda + 0] - a[0] * a[2 * lda + 1]) * id;
  out[8] = (a[0] * a[lda + 1] - a[1] * a[lda + 0]) * id;
  return 0;
}

#endif
