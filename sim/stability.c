/* stability.c - support hull, static tip-over margin and force-angle stability measure
 * (REFERENCES Part B §2). re-implemented from the published formulas (Papadopoulos & Rey 1996).
 *
 * sign convention, independent of the hull's vertex ordering:
 *  - the support normal nrm is the hull's newell normal oriented towards the CoM (the side the
 *    contacts push on); only when the CoM lies within 1e-9 m of the support plane is it oriented
 *    against the force instead;
 *  - each edge axis a_i is re-oriented on its own so that the hull centroid lies on its left
 *    seen from nrm, i.e. (a_i x (centroid - p_i)) . nrm > 0;
 *  - theta_i = atan2((l_i x f_i) . a_i, l_i . f_i), l_i = shortest vector from the CoM to the
 *    axis, f_i = force component normal to the axis. this is positive when f_i points to the
 *    inner side of l_i (line of action inside the polygon) and crosses zero exactly when the
 *    line of action meets the axis.
 *  beta_i = theta_i |d_i| |f_i| with |d_i| = |l_i| |sin theta_i|, so beta_i = theta_i |l_i x f_i|. */
#include "stability.h"

#include <math.h>
#include <stddef.h>

#include "vec3.h"

/* points closer than this [m] are duplicates, vertices closer than this to a hull edge collinear */
#define STAB_TOL 1e-9

static void v_sub(const double a[3], const double b[3], double r[3]) {
  r[0] = a[0] - b[0];
  r[1] = a[1] - b[1];
  r[2] = a[2] - b[2];
}

static int v_finite(const double a[3]) {
  return isfinite(a[0]) && isfinite(a[1]) && isfinite(a[2]);
}

/* 2-d cross product of (a - o) and (b - o): > 0 for a left turn o -> a -> b */
static double cross2(const double o[2], const double a[2], const double b[2]) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

/* squared distance [m^2]: the tests below compare squares (hypot's care for overflow and
 * its cost are not needed at a rover's scale) */
static double dist_sq(const double a[2], const double b[2]) {
  double dx = a[0] - b[0], dy = a[1] - b[1];
  return dx * dx + dy * dy;
}

/* true when o -> a -> b is not a strict left turn: a lies within STAB_TOL of line o-b or right of it */
static int not_left(const double o[2], const double a[2], const double b[2]) {
  double c = cross2(o, a, b);
  return c <= 0 || c * c <= STAB_TOL * STAB_TOL * dist_sq(o, b);
}

/* lexicographic (x, then y) order for the monotone chain */
static int before(const double a[2], const double b[2]) {
  return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]);
}

int sim_support_hull(const double (*pts)[3], int n, const double down[3], int *hull_idx) {
  if (!pts || !down || !hull_idx || n <= 0 || !v_finite(down)) return 0;
  int cap = n; /* hull_idx capacity */
  if (n > SIM_STABILITY_MAX_POINTS) n = SIM_STABILITY_MAX_POINTS;
  double dn = vec3_norm(down);
  if (!(dn > 0.0)) return 0;
  double up[3] = {-down[0] / dn, -down[1] / dn, -down[2] / dn};

  /* in-plane basis e1, e2 with e1 x e2 = up, so ccw in (e1, e2) is ccw seen from above */
  double helper[3] = {0.0, 0.0, 0.0};
  int k_min = 0;
  for (int k = 1; k < 3; k++)
    if (fabs(up[k]) < fabs(up[k_min])) k_min = k;
  helper[k_min] = 1.0;
  double e1[3], e2[3];
  double hu = vec3_dot(helper, up);
  for (int k = 0; k < 3; k++) e1[k] = helper[k] - hu * up[k];
  double e1n = vec3_norm(e1);
  for (int k = 0; k < 3; k++) e1[k] /= e1n;
  vec3_cross(up, e1, e2);

  /* project the finite points, relative to the first one for conditioning */
  double q[SIM_STABILITY_MAX_POINTS][2];
  int order[SIM_STABILITY_MAX_POINTS];
  int m = 0;
  const double *ref = NULL;
  for (int i = 0; i < n; i++) {
    if (!v_finite(pts[i])) continue;
    if (!ref) ref = pts[i];
    double r[3];
    v_sub(pts[i], ref, r);
    q[i][0] = vec3_dot(r, e1);
    q[i][1] = vec3_dot(r, e2);
    order[m++] = i;
  }
  if (m == 0) return 0;

  /* insertion sort of the indices (n <= 96) */
  for (int i = 1; i < m; i++) {
    int v = order[i];
    int j = i - 1;
    while (j >= 0 && before(q[v], q[order[j]])) {
      order[j + 1] = order[j];
      j--;
    }
    order[j + 1] = v;
  }

  /* andrew's monotone chain: lower hull left to right, then upper hull right to left */
  int h[2 * SIM_STABILITY_MAX_POINTS + 1];
  int k = 0;
  /* the chain pops on the exact turn test: with a tolerance here, points whose x agree to
   * within rounding (the wheels of one axle on level ground) popped a corner of the hull; the
   * clean-up below drops the near-collinear vertices the exact test keeps */
  for (int i = 0; i < m; i++) {
    while (k >= 2 && cross2(q[h[k - 2]], q[h[k - 1]], q[order[i]]) <= 0) k--;
    h[k++] = order[i];
  }
  int lower = k + 1;
  for (int i = m - 2; i >= 0; i--) {
    while (k >= lower && cross2(q[h[k - 2]], q[h[k - 1]], q[order[i]]) <= 0) k--;
    h[k++] = order[i];
  }
  /* the last point repeats the first */
  int c = (m > 1) ? k - 1 : 1;

  /* clean-up: drop near-duplicate neighbours and non-strict turns left by near-ties in the sort */
  int changed = 1;
  while (changed && c > 1) {
    changed = 0;
    for (int i = 0; i < c && !changed; i++) {
      int j = (i + 1) % c;
      if (dist_sq(q[h[i]], q[h[j]]) <= STAB_TOL * STAB_TOL) {
        for (int t = j; t < c - 1; t++) h[t] = h[t + 1];
        c--;
        changed = 1;
      }
    }
    for (int i = 0; i < c && !changed && c >= 3; i++) {
      int j = (i + 1) % c, t2 = (i + 2) % c;
      if (not_left(q[h[i]], q[h[j]], q[h[t2]])) {
        for (int t = j; t < c - 1; t++) h[t] = h[t + 1];
        c--;
        changed = 1;
      }
    }
  }
  if (c > cap) c = cap; /* cannot happen (c <= m <= n); keeps the write in bounds */
  for (int i = 0; i < c; i++) hull_idx[i] = h[i];
  return c;
}

/* per-edge evaluation shared by both metrics. returns 0 (outputs untouched) when the hull
   is degenerate or the force is zero. beta_min [N m] and theta_at_beta [rad] belong to the
   edge of minimum beta, theta_min [rad] is the minimum angle over all edges. */
static int stab_eval(const double (*pts)[3], int n, const double com[3], const double f[3],
                     const double mom[3], double *beta_min, double *theta_at_beta,
                     double *theta_min) {
  if (!pts || !com || !f || !v_finite(com) || !v_finite(f)) return 0;
  if (mom && !v_finite(mom)) return 0;
  if (n > SIM_STABILITY_MAX_POINTS) n = SIM_STABILITY_MAX_POINTS;
  double fn = vec3_norm(f);
  if (!(fn > 0.0)) return 0;
  int hull[SIM_STABILITY_MAX_POINTS];
  int m = sim_support_hull(pts, n, f, hull);
  if (m < 3) return 0;

  /* hull vertex centroid (strictly inside a convex polygon) */
  double cen[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < m; i++)
    for (int k = 0; k < 3; k++) cen[k] += pts[hull[i]][k];
  for (int k = 0; k < 3; k++) cen[k] /= m;

  /* newell normal of the hull polygon, oriented towards the CoM */
  double nrm[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < m; i++) {
    double a[3], b[3], x[3];
    v_sub(pts[hull[i]], cen, a);
    v_sub(pts[hull[(i + 1) % m]], cen, b);
    vec3_cross(a, b, x);
    for (int k = 0; k < 3; k++) nrm[k] += x[k];
  }
  double nn = vec3_norm(nrm);
  if (!(nn > 0.0)) return 0;
  double rc[3];
  v_sub(com, cen, rc);
  double side = vec3_dot(rc, nrm) / nn;
  if (fabs(side) <= STAB_TOL) side = -vec3_dot(f, nrm);
  if (side < 0.0)
    for (int k = 0; k < 3; k++) nrm[k] = -nrm[k];

  double bmin = HUGE_VAL, tb = 0.0, tmin = HUGE_VAL;
  for (int i = 0; i < m; i++) {
    const double *p = pts[hull[i]];
    const double *pn = pts[hull[(i + 1) % m]];

    /* axis unit vector, centroid on its left seen from nrm */
    double ax[3];
    v_sub(pn, p, ax);
    double an = vec3_norm(ax);
    for (int k = 0; k < 3; k++) ax[k] /= an;
    double rp[3], x[3];
    v_sub(cen, p, rp);
    vec3_cross(ax, rp, x);
    if (vec3_dot(x, nrm) < 0.0)
      for (int k = 0; k < 3; k++) ax[k] = -ax[k];

    /* l = P (p - com): shortest vector from the CoM to the axis [m] */
    double l[3];
    v_sub(p, com, l);
    double la = vec3_dot(l, ax);
    for (int k = 0; k < 3; k++) l[k] -= la * ax[k];

    /* f_i = P f [N], plus the couple equivalent of the moment about the axis */
    double fi[3];
    double fa = vec3_dot(f, ax);
    for (int k = 0; k < 3; k++) fi[k] = f[k] - fa * ax[k];
    double ll = vec3_dot(l, l);
    if (mom && ll > 0.0) {
      double ma = vec3_dot(mom, ax), mi[3], fm[3];
      for (int k = 0; k < 3; k++) mi[k] = ma * ax[k];
      vec3_cross(l, mi, fm); /* (l_hat x n_i) / |l| = (l x n_i) / |l|^2 */
      for (int k = 0; k < 3; k++) fi[k] += fm[k] / ll;
    }

    /* signed angle from l to f_i about the axis [rad], and beta = theta |l x f_i| [N m] */
    double lf[3];
    vec3_cross(l, fi, lf);
    double theta = atan2(vec3_dot(lf, ax), vec3_dot(l, fi));
    double beta = theta * vec3_norm(lf);
    if (beta < bmin) {
      bmin = beta;
      tb = theta;
    }
    if (theta < tmin) tmin = theta;
  }
  if (beta_min) *beta_min = bmin;
  if (theta_at_beta) *theta_at_beta = tb;
  if (theta_min) *theta_min = tmin;
  return 1;
}

double sim_tipover_margin(const double (*pts)[3], int n, const double com[3], const double gravity[3]) {
  double theta = 0.0;
  if (!stab_eval(pts, n, com, gravity, NULL, NULL, NULL, &theta)) return 0.0;
  return theta;
}

double sim_force_angle(const double (*pts)[3], int n, const double com[3], const double f_r[3],
                       const double n_r[3], double *theta_min) {
  double beta = 0.0, theta = 0.0;
  if (!stab_eval(pts, n, com, f_r, n_r, &beta, &theta, NULL)) {
    beta = 0.0;
    theta = 0.0;
  }
  if (theta_min) *theta_min = theta;
  return beta;
}
