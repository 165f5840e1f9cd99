/* wheel_modes.c - how light the wheels are to a contact: the inverse effective mass of the
 * wheels' centres in the rover's joints (its Delassus operator). A contact pushes on a wheel
 * as a spring; the wheel does not move alone, it moves its carrier through its hinge, and
 * the carrier its own. For wheel rows J (a push at each wheel's centre along x, y and z, the
 * line of every tread contact's normal: it passes through the axle) and joint rows G, the
 * wheels answer a push f with the acceleration D f,
 *   D = J M^-1 J^T - J M^-1 G^T (G M^-1 G^T)^+ G M^-1 J^T,
 * M the bodies' masses and inertias. The largest eigenvalue of D is the inverse of the
 * lightest effective mass any combination of wheel contacts meets; with no joints, D is each
 * wheel's 1 / m. Hinges leave their axis free, balls their three rotations, fixed joints and
 * position-held hinges (their servo holds them within its torque) nothing. The eigenvalues
 * are LAPACK's (dsyev); the pseudo-inverse drops the joint rows a loop makes redundant. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "run_internal.h"
#include "vec3.h"
/* after ODE's headers: lapacke.h brings complex.h, whose I macro they use as a name */
#include <cblas.h>
#include <lapacke.h>
#undef I

/* symmetric eigenvalues (ascending) and, in a, the eigenvectors as columns; 0 on success */
static int eig(double *a, int n, double *w) {
  return LAPACKE_dsyev(LAPACK_ROW_MAJOR, 'V', 'U', n, a, n, w) != 0;
}

/* a row of body b at point p [m] along the linear direction e (lin) or the angular one (ang),
 * into the 6 nbody columns of g, with sign s */
static void put_row(double *g, const SimRover *rv, int b, const double p[3], const double e[3],
                    int ang, double s) {
  double *c = g + 6 * b;
  if (ang) {
    for (int q = 0; q < 3; q++) c[3 + q] += s * e[q];
    return;
  }
  double r[3] = {p[0] - rv->body[b].com[0], p[1] - rv->body[b].com[1], p[2] - rv->body[b].com[2]}, t[3];
  vec3_cross(r, e, t);
  for (int q = 0; q < 3; q++) c[q] += s * e[q], c[3 + q] += s * t[q];
}

/* y = M^-1 x for one row x of 6 nbody columns; -1 for a body without mass or inertia */
static int apply_minv(const SimRover *rv, const double *x, double *y) {
  for (int b = 0; b < rv->nbody; b++) {
    const SimBody *bd = &rv->body[b];
    const double *in = bd->inertia;
    double m[9] = {in[0], in[3], in[4], in[3], in[1], in[5], in[4], in[5], in[2]}, inv[9];
    if (!(bd->mass_kg > 0) || mat3_inverse(m, 3, inv)) return -1;
    const double *xb = x + 6 * b;
    double *yb = y + 6 * b;
    for (int q = 0; q < 3; q++) yb[q] = xb[q] / bd->mass_kg;
    for (int q = 0; q < 3; q++) yb[3 + q] = inv[3 * q] * xb[3] + inv[3 * q + 1] * xb[4] + inv[3 * q + 2] * xb[5];
  }
  return 0;
}

/* x . y over the columns of the bodies of row x (the rest of x is zero) */
static double dot_rows(const double *x, const int bodies[2], const double *y) {
  double s = 0;
  for (int k = 0; k < 2; k++) {
    if (bodies[k] < 0 || (k == 1 && bodies[1] == bodies[0])) continue;
    for (int q = 6 * bodies[k]; q < 6 * bodies[k] + 6; q++) s += x[q] * y[q];
  }
  return s;
}

/* the joints' rows into g (each 6 nbody wide) and their bodies; their count */
static int joint_rows(const SimRover *rv, double *g, int (*gb)[2]) {
  int n = rv->nbody * 6, nc = 0;
  for (int j = 0; j < rv->njoint; j++) {
    const SimJoint *jt = &rv->joint[j];
    for (int q = 0; q < 3; q++) { /* the anchor held together */
      double e[3] = {q == 0, q == 1, q == 2};
      gb[nc][0] = jt->child, gb[nc][1] = jt->parent;
      double *row = g + (size_t)nc++ * n;
      put_row(row, rv, jt->child, jt->anchor, e, 0, 1);
      put_row(row, rv, jt->parent, jt->anchor, e, 0, -1);
    }
    if (jt->type == SIM_JOINT_BALL) continue;
    double d[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    int nrot = 3;
    if (jt->type == SIM_JOINT_HINGE && jt->act != SIM_ACT_POSITION) {
      /* two directions across the axis */
      const double *a = jt->axis;
      double o[3] = {fabs(a[0]) < 0.6 ? 1 : 0, fabs(a[0]) < 0.6 ? 0 : 1, 0};
      vec3_cross(a, o, d[0]);
      double l = sqrt(vec3_dot(d[0], d[0]));
      for (int q = 0; q < 3; q++) d[0][q] /= l;
      vec3_cross(a, d[0], d[1]);
      nrot = 2;
    }
    for (int k = 0; k < nrot; k++) {
      gb[nc][0] = jt->child, gb[nc][1] = jt->parent;
      double *row = g + (size_t)nc++ * n;
      put_row(row, rv, jt->child, jt->anchor, d[k], 1, 1);
      put_row(row, rv, jt->parent, jt->anchor, d[k], 1, -1);
    }
  }
  return nc;
}

double sim_rover_wheel_mode(const SimRover *rv, int *wheel) {
  /* one thread: these matrices are small, and OpenBLAS's pool, once woken, spins between
   * calls (sched_yield) on the cores the other workers of a search run on: with two workers
   * on two cores it took 45 % more CPU time than the evaluation itself */
  openblas_set_num_threads(1);
  int nb = rv->nbody, n = 6 * nb, nw = rv->nwheel, nj = 3 * nw;
  if (nw == 0) return 0;
  int ncmax = 6 * rv->njoint > 1 ? 6 * rv->njoint : 1;
  double *g = calloc((size_t)ncmax * n, sizeof *g), *y = calloc((size_t)ncmax * n, sizeof *y);
  double *a = calloc((size_t)ncmax * ncmax, sizeof *a), *lam = calloc((size_t)ncmax + nj, sizeof *lam);
  double *jr = calloc((size_t)nj * n, sizeof *jr), *z = calloc((size_t)nj * n, sizeof *z);
  double *c = calloc((size_t)ncmax * nj, sizeof *c), *w = calloc((size_t)ncmax * nj, sizeof *w);
  double *d = calloc((size_t)nj * nj, sizeof *d);
  int(*gb)[2] = calloc((size_t)ncmax, sizeof *gb);
  double result = NAN;
  if (!g || !y || !a || !lam || !jr || !z || !c || !w || !d || !gb) goto done;
  int nc = joint_rows(rv, g, gb), jb[2] = {-1, -1};
  for (int k = 0; k < nw; k++) {
    const double *p = rv->body[rv->wheel[k].body].com;
    if (rv->wheel[k].joint >= 0) p = rv->joint[rv->wheel[k].joint].anchor;
    for (int q = 0; q < 3; q++) {
      double e[3] = {q == 0, q == 1, q == 2};
      put_row(jr + (size_t)(3 * k + q) * n, rv, rv->wheel[k].body, p, e, 0, 1);
    }
  }
  for (int i = 0; i < nc; i++)
    if (apply_minv(rv, g + (size_t)i * n, y + (size_t)i * n)) goto done;
  for (int i = 0; i < nj; i++)
    if (apply_minv(rv, jr + (size_t)i * n, z + (size_t)i * n)) goto done;
  /* A = G M^-1 G^T, C = G M^-1 J^T, D0 = J M^-1 J^T (each row of G and J touches one or two
   * bodies) */
  for (int i = 0; i < nc; i++)
    for (int k = 0; k < nc; k++) a[(size_t)i * nc + k] = dot_rows(g + (size_t)i * n, gb[i], y + (size_t)k * n);
  for (int i = 0; i < nc; i++)
    for (int k = 0; k < nj; k++) c[(size_t)i * nj + k] = dot_rows(g + (size_t)i * n, gb[i], z + (size_t)k * n);
  for (int i = 0; i < nj; i++) {
    jb[0] = rv->wheel[i / 3].body;
    for (int k = 0; k < nj; k++) d[(size_t)i * nj + k] = dot_rows(jr + (size_t)i * n, jb, z + (size_t)k * n);
  }
  /* D = D0 - C^T A^+ C: by Cholesky where the joints' rows are independent (a tree), else on
   * A's eigenvectors, dropping the modes a loop makes redundant */
  if (nc) {
    memcpy(w, c, (size_t)nc * nj * sizeof *w);
    double *af = y; /* y is done with: A's factor */
    memcpy(af, a, (size_t)nc * nc * sizeof *af);
    int chol = LAPACKE_dpotrf(LAPACK_ROW_MAJOR, 'L', nc, af, nc) == 0;
    for (int i = 0; i < nc && chol; i++) /* a pivot lost to rounding: the rows are dependent */
      if (!(af[(size_t)i * nc + i] * af[(size_t)i * nc + i] > 1e-10 * a[(size_t)i * nc + i])) chol = 0;
    if (chol && LAPACKE_dpotrs(LAPACK_ROW_MAJOR, 'L', nc, nj, af, nc, w, nj) == 0) {
      for (int i = 0; i < nj; i++)
        for (int k = 0; k < nj; k++) {
          double s = 0;
          for (int r = 0; r < nc; r++) s += c[(size_t)r * nj + i] * w[(size_t)r * nj + k];
          d[(size_t)i * nj + k] -= s;
        }
    } else {
      if (eig(a, nc, lam)) goto done;
      double top = lam[nc - 1];
      for (int m = 0; m < nc; m++) {
        if (!(lam[m] > 1e-12 * top)) continue;
        double u[3 * SIM_MAX_WHEELS];
        for (int k = 0; k < nj; k++) {
          double s = 0;
          for (int i = 0; i < nc; i++) s += a[(size_t)i * nc + m] * c[(size_t)i * nj + k];
          u[k] = s;
        }
        for (int i = 0; i < nj; i++)
          for (int k = 0; k < nj; k++) d[(size_t)i * nj + k] -= u[i] * u[k] / lam[m];
      }
    }
  }
  if (eig(d, nj, lam)) goto done;
  result = lam[nj - 1];
  if (wheel) { /* the wheel that moves most in that mode */
    int best = 0;
    double bv = -1;
    for (int k = 0; k < nw; k++) {
      double s = 0;
      for (int q = 0; q < 3; q++) s += d[(size_t)(3 * k + q) * nj + nj - 1] * d[(size_t)(3 * k + q) * nj + nj - 1];
      if (s > bv) bv = s, best = k;
    }
    *wheel = best;
  }
done:
  free(g), free(y), free(a), free(lam), free(jr), free(z), free(c), free(w), free(d), free(gb);
  return result;
}
