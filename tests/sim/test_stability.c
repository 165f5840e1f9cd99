/* test_stability.c - support hull, tip-over margin and force-angle measure against the
 * REFERENCES Part B §2 worked example and against geometric invariances. */
#include "stability.h"

#include "ensure.h"

#include <math.h>
#include <string.h>

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

/* ExoMars-like rover of the worked example */
static const double A_HALF = 0.65; /* half wheelbase [m] */
static const double B_HALF = 0.62; /* half track [m] */
static const double H_COM = 0.50;  /* CoM height [m] */
static const double MG = 300.0 * 3.711; /* weight on Mars [N] */

/* rectangle FL, FR, RR, RL (clockwise seen from above, as in REFERENCES) */
static void rect(double pts[4][3], double a, double b) {
  const double p[4][3] = {{a, b, 0.0}, {a, -b, 0.0}, {-a, -b, 0.0}, {-a, b, 0.0}};
  memcpy(pts, p, sizeof p);
}

/* weight on a lateral slope alpha, downhill to the right (-y) [N] */
static void lateral_weight(double alpha, double f[3]) {
  f[0] = 0.0;
  f[1] = -MG * sin(alpha);
  f[2] = -MG * cos(alpha);
}

/* rotation matrix about unit axis u by angle t (rodrigues) */
static void rot_matrix(const double u[3], double t, double r[3][3]) {
  double c = cos(t), s = sin(t), v = 1.0 - c;
  r[0][0] = c + u[0] * u[0] * v;
  r[0][1] = u[0] * u[1] * v - u[2] * s;
  r[0][2] = u[0] * u[2] * v + u[1] * s;
  r[1][0] = u[1] * u[0] * v + u[2] * s;
  r[1][1] = c + u[1] * u[1] * v;
  r[1][2] = u[1] * u[2] * v - u[0] * s;
  r[2][0] = u[2] * u[0] * v - u[1] * s;
  r[2][1] = u[2] * u[1] * v + u[0] * s;
  r[2][2] = c + u[2] * u[2] * v;
}

static void mat_vec(const double r[3][3], const double x[3], double y[3]) {
  double t[3];
  for (int i = 0; i < 3; i++) t[i] = r[i][0] * x[0] + r[i][1] * x[1] + r[i][2] * x[2];
  memcpy(y, t, sizeof t);
}

static void mat_t_vec(const double r[3][3], const double x[3], double y[3]) {
  double t[3];
  for (int i = 0; i < 3; i++) t[i] = r[0][i] * x[0] + r[1][i] * x[1] + r[2][i] * x[2];
  memcpy(y, t, sizeof t);
}

/* deterministic pseudo-random numbers in [0, 1) */
static unsigned lcg_state = 12345u;
static double lcg(void) {
  lcg_state = lcg_state * 1664525u + 1013904223u;
  return (double)(lcg_state >> 8) / 16777216.0;
}

/* fisher-yates shuffle of n points */
static void shuffle(double (*pts)[3], int n) {
  for (int i = n - 1; i > 0; i--) {
    int j = (int)(lcg() * (i + 1));
    double t[3];
    memcpy(t, pts[i], sizeof t);
    memcpy(pts[i], pts[j], sizeof t);
    memcpy(pts[j], t, sizeof t);
  }
}

/* expected downhill-axis beta on the lateral slope: theta |l| sin(theta) m g [N m] */
static double downhill_beta(double alpha) {
  double th = atan(B_HALF / H_COM) - alpha;
  return th * hypot(B_HALF, H_COM) * sin(th) * MG;
}

static void test_worked_example(void) {
  double pts[4][3];
  rect(pts, A_HALF, B_HALF);
  const double com[3] = {0.0, 0.0, H_COM};
  const double zero[3] = {0.0, 0.0, 0.0};
  const double slope_deg[4] = {0.0, 20.0, 40.0, 51.1};
  const double beta_table[4] = {615.8, 248.9, 33.2, 0.0};
  const double theta_table_deg[4] = {51.12, 31.12, 11.12, 0.02};
  for (int i = 0; i < 4; i++) {
    double f[3], theta = -99.0;
    lateral_weight(slope_deg[i] * DEG, f);
    double beta = sim_force_angle((const double (*)[3])pts, 4, com, f, zero, &theta);
    /* the table is rounded to 0.1 N m */
    ENSURE_NEAR(beta, beta_table[i], 0.05 + 1e-9);
    /* the closed form theta |l| sin(theta) m g agrees to rounding error only */
    ENSURE_NEAR(beta, downhill_beta(slope_deg[i] * DEG), 1e-9);
    /* the table's angles are rounded to 0.01 deg */
    ENSURE_NEAR(theta / DEG, theta_table_deg[i], 0.005 + 1e-9);
    ENSURE_NEAR(theta, atan(B_HALF / H_COM) - slope_deg[i] * DEG, 1e-12); /* exact geometry, fp only */
  }
  /* at exactly the static tip angle the downhill line of action meets the axis: beta ~ 0 up to
     fp cancellation in theta (~1e-16 rad times |l x f| ~ 1e3 N m) */
  {
    double f[3];
    lateral_weight(atan(B_HALF / H_COM), f);
    ENSURE_NEAR(sim_force_angle((const double (*)[3])pts, 4, com, f, zero, NULL), 0.0, 1e-9);
    /* one degree beyond it the rover is tipping */
    lateral_weight(atan(B_HALF / H_COM) + 1.0 * DEG, f);
    double theta = 0.0;
    ENSURE(sim_force_angle((const double (*)[3])pts, 4, com, f, zero, &theta) < 0.0);
    ENSURE_NEAR(theta, -1.0 * DEG, 1e-12); /* exact geometry, fp only */
  }
  /* front/rear column: widen the track so the front axis is the minimum (its geometry does not
     depend on b); values 662, 622, 507 N m are rounded to 1 N m */
  {
    double wide[4][3];
    rect(wide, A_HALF, 5.0);
    const double front_table[3] = {662.0, 622.0, 507.0};
    for (int i = 0; i < 3; i++) {
      double f[3], theta = 0.0;
      lateral_weight(slope_deg[i] * DEG, f);
      double beta = sim_force_angle((const double (*)[3])wide, 4, com, f, NULL, &theta);
      ENSURE_NEAR(beta, front_table[i], 0.5 + 1e-9); /* table rounded to 1 N m */
      ENSURE_NEAR(theta / DEG, 52.43, 0.005 + 1e-9); /* table rounded to 0.01 deg */
    }
  }
}

static void test_tipover_margin(void) {
  double pts[4][3];
  rect(pts, A_HALF, B_HALF);
  const double com[3] = {0.0, 0.0, H_COM};
  const double g[3] = {0.0, 0.0, -3.711};
  /* flat ground: lateral axis is the closer one; exact geometry, fp rounding only */
  ENSURE_NEAR(sim_tipover_margin((const double (*)[3])pts, 4, com, g), atan(B_HALF / H_COM), 1e-12);
  /* the scale of gravity does not matter: same angle to fp rounding */
  const double g_earth[3] = {0.0, 0.0, -9.81};
  ENSURE_NEAR(sim_tipover_margin((const double (*)[3])pts, 4, com, g_earth), atan(B_HALF / H_COM), 1e-12);
  /* lateral slope alpha (either side) and longitudinal slope (either way): fp rounding only */
  for (int i = 1; i <= 5; i++) {
    double al = 10.0 * i * DEG;
    double gl[3] = {0.0, -3.711 * sin(al), -3.711 * cos(al)};
    ENSURE_NEAR(sim_tipover_margin((const double (*)[3])pts, 4, com, gl), atan(B_HALF / H_COM) - al, 1e-12);
    gl[1] = -gl[1];
    ENSURE_NEAR(sim_tipover_margin((const double (*)[3])pts, 4, com, gl), atan(B_HALF / H_COM) - al, 1e-12);
    double gp[3] = {3.711 * sin(al), 0.0, -3.711 * cos(al)};
    double want = fmin(atan(A_HALF / H_COM) - al, atan(B_HALF / H_COM));
    ENSURE_NEAR(sim_tipover_margin((const double (*)[3])pts, 4, com, gp), want, 1e-12);
    gp[0] = -gp[0];
    ENSURE_NEAR(sim_tipover_margin((const double (*)[3])pts, 4, com, gp), want, 1e-12);
  }
  /* CoM 0.18 m outside the left edge: negative by atan(0.18/0.5); fp rounding only */
  const double out[3] = {0.0, B_HALF + 0.18, H_COM};
  double t = sim_tipover_margin((const double (*)[3])pts, 4, out, g);
  ENSURE(t < 0.0);
  ENSURE_NEAR(t, -atan(0.18 / H_COM), 1e-12);
  /* CoM behind the rear axis: negative as well */
  const double behind[3] = {-A_HALF - 0.1, 0.0, H_COM};
  ENSURE_NEAR(sim_tipover_margin((const double (*)[3])pts, 4, behind, g), -atan(0.1 / H_COM), 1e-12);
  /* gravity pulling away from the contacts (lift-off) and CoM below the contacts: unsupported */
  const double g_up[3] = {0.0, 0.0, 3.711};
  ENSURE(sim_tipover_margin((const double (*)[3])pts, 4, com, g_up) < 0.0);
  const double below[3] = {0.0, 0.0, -H_COM};
  ENSURE(sim_tipover_margin((const double (*)[3])pts, 4, below, g) < 0.0);
  /* CoM on the ground plane itself, centred: a quarter turn about every edge; fp rounding only */
  const double low[3] = {0.0, 0.0, 0.0};
  ENSURE_NEAR(sim_tipover_margin((const double (*)[3])pts, 4, low, g), PI / 2.0, 1e-12);
}

/* independent oracle for flat contacts (z = 0) and a centred CoM at height h: per edge with
   in-plane outward unit normal nout and horizontal distance s, the tip angle is
   atan(s / h) minus the tilt of gravity towards that edge, atan2(g . nout, -g_z) */
static double flat_oracle(const double (*pts)[3], int n, const double com[3], const double g[3]) {
  double best = HUGE_VAL;
  for (int i = 0; i < n; i++) {
    const double *p = pts[i], *q = pts[(i + 1) % n];
    double ex = q[0] - p[0], ey = q[1] - p[1], len = hypot(ex, ey);
    /* outward normal for a clockwise (seen from above) polygon is to the left of the edge */
    double nx = -ey / len, ny = ex / len;
    double s = (p[0] - com[0]) * nx + (p[1] - com[1]) * ny;
    double t = atan(s / com[2]) - atan2(g[0] * nx + g[1] * ny, -g[2]);
    if (t < best) best = t;
  }
  return best;
}

static void test_triangle(void) {
  /* two front wheels and a single rear pivot (transverse rear bogie), clockwise from above */
  const double tri[3][3] = {{A_HALF, B_HALF, 0.0}, {A_HALF, -B_HALF, 0.0}, {-A_HALF, 0.0, 0.0}};
  const double com[3] = {0.0, 0.0, H_COM};
  const double g[3] = {0.0, 0.0, -3.711};
  /* side edge FL -> rear pivot: horizontal distance from the CoM foot point */
  double ex = -2.0 * A_HALF, ey = -B_HALF;
  double s = fabs(A_HALF * ey - B_HALF * ex) / hypot(ex, ey);
  double want = atan(s / H_COM);
  /* exact geometry, fp rounding only */
  ENSURE_NEAR(sim_tipover_margin(tri, 3, com, g), want, 1e-12);
  ENSURE_NEAR(want, 29.23 * DEG, 0.01 * DEG); /* sanity of the hand value, rounded to 0.01 deg */
  /* tilted gravity in several directions against the 2-d oracle; fp rounding only */
  for (int i = 0; i < 12; i++) {
    double az = 30.0 * i * DEG, tilt = 15.0 * DEG;
    double gt[3] = {3.711 * sin(tilt) * cos(az), 3.711 * sin(tilt) * sin(az), -3.711 * cos(tilt)};
    ENSURE_NEAR(sim_tipover_margin(tri, 3, com, gt), flat_oracle(tri, 3, com, gt), 1e-12);
  }
  /* the triangle is less stable in roll than the rectangle */
  double pts[4][3];
  rect(pts, A_HALF, B_HALF);
  ENSURE(sim_tipover_margin(tri, 3, com, g) < sim_tipover_margin((const double (*)[3])pts, 4, com, g));
  /* force-angle on the triangle: beta = theta |l| sin(theta) m g for the side edge; fp only */
  const double f[3] = {0.0, 0.0, -MG};
  double theta = 0.0;
  double beta = sim_force_angle(tri, 3, com, f, NULL, &theta);
  ENSURE_NEAR(theta, want, 1e-12);
  ENSURE_NEAR(beta, want * hypot(s, H_COM) * sin(want) * MG, 1e-9);
}

static int has_index(const int *idx, int n, int v) {
  for (int i = 0; i < n; i++)
    if (idx[i] == v) return 1;
  return 0;
}

static void test_hull(void) {
  const double down[3] = {0.0, 0.0, -1.0};
  /* rectangle corners at 0, 3, 6, 8; the rest are interior, edge-midpoint (collinear) and
     duplicate (exact and within 1e-10 m) points */
  const double pts[10][3] = {
      {0.65, 0.62, 0.0},  {0.0, 0.0, 0.0},     {0.65, 0.0, 0.0},   {0.65, -0.62, 0.0},
      {0.3, -0.2, 0.05},  {0.65, 0.62, 0.0},   {-0.65, -0.62, 0.0}, {0.0, -0.62, 0.0},
      {-0.65, 0.62, 0.0}, {-0.65, 0.62 + 1e-10, 1e-10}};
  int idx[10];
  int m = sim_support_hull(pts, 10, down, idx);
  ENSURE(m == 4);
  ENSURE(has_index(idx, m, 0) || has_index(idx, m, 5));
  ENSURE(has_index(idx, m, 3));
  ENSURE(has_index(idx, m, 6));
  ENSURE(has_index(idx, m, 8) || has_index(idx, m, 9));
  /* counter-clockwise seen from above: positive shoelace area in (x, y), which is 4 a b */
  double area = 0.0;
  for (int i = 0; i < m; i++) {
    const double *p = pts[idx[i]], *q = pts[idx[(i + 1) % m]];
    area += 0.5 * (p[0] * q[1] - q[0] * p[1]);
  }
  ENSURE_NEAR(area, 4.0 * A_HALF * B_HALF, 1e-9); /* the 1e-10 m duplicate may be the vertex */
  /* looking along the opposite direction reverses the order: negative area */
  const double updir[3] = {0.0, 0.0, 1.0};
  int idx2[10];
  int m2 = sim_support_hull(pts, 10, updir, idx2);
  ENSURE(m2 == 4);
  double area2 = 0.0;
  for (int i = 0; i < m2; i++) {
    const double *p = pts[idx2[i]], *q = pts[idx2[(i + 1) % m2]];
    area2 += 0.5 * (p[0] * q[1] - q[0] * p[1]);
  }
  ENSURE(area2 < 0.0);
  /* the extra points change nothing in the metrics (same hull vertices up to a 1e-10 m shift) */
  double rp[4][3];
  rect(rp, A_HALF, B_HALF);
  const double com[3] = {0.1, -0.05, H_COM};
  const double f[3] = {5.0, -300.0, -MG};
  const double nm[3] = {10.0, -20.0, 5.0};
  double t1 = 0.0, t2 = 0.0;
  double b1 = sim_force_angle((const double (*)[3])rp, 4, com, f, nm, &t1);
  double b2 = sim_force_angle(pts, 10, com, f, nm, &t2);
  /* a 1e-10 m shift of one vertex moves beta by ~1e-7 N m at most (|f| ~ 1e3 N) */
  ENSURE_NEAR(b2, b1, 1e-6);
  ENSURE_NEAR(t2, t1, 1e-9); /* 1e-10 m over 0.5 m lever arms */
  /* degenerate inputs */
  ENSURE(sim_support_hull(pts, 0, down, idx) == 0);
  ENSURE(sim_support_hull(pts, 1, down, idx) == 1);
  ENSURE(sim_support_hull(pts, 2, down, idx) == 2);
  const double dup3[3][3] = {{1.0, 1.0, 0.0}, {1.0, 1.0, 0.0}, {1.0, 1.0 + 1e-11, 0.0}};
  ENSURE(sim_support_hull(dup3, 3, down, idx) == 1);
  const double line[4][3] = {{0.0, 0.0, 0.0}, {1.0, 1.0, 0.0}, {2.0, 2.0, 0.0}, {0.5, 0.5, 0.3}};
  ENSURE(sim_support_hull(line, 4, down, idx) == 2); /* collinear seen from above */
  const double zero[3] = {0.0, 0.0, 0.0};
  ENSURE(sim_support_hull(pts, 10, zero, idx) == 0);
  /* points beyond SIM_STABILITY_MAX_POINTS are ignored: 96 points on a circle, then one far out */
  static double many[SIM_STABILITY_MAX_POINTS + 1][3];
  for (int i = 0; i < SIM_STABILITY_MAX_POINTS; i++) {
    many[i][0] = cos(2.0 * PI * i / SIM_STABILITY_MAX_POINTS);
    many[i][1] = sin(2.0 * PI * i / SIM_STABILITY_MAX_POINTS);
    many[i][2] = 0.0;
  }
  many[SIM_STABILITY_MAX_POINTS][0] = 100.0;
  many[SIM_STABILITY_MAX_POINTS][1] = 0.0;
  many[SIM_STABILITY_MAX_POINTS][2] = 0.0;
  int big[SIM_STABILITY_MAX_POINTS + 1];
  int mb = sim_support_hull((const double (*)[3])many, SIM_STABILITY_MAX_POINTS + 1, down, big);
  ENSURE(mb == SIM_STABILITY_MAX_POINTS);
  ENSURE(!has_index(big, mb, SIM_STABILITY_MAX_POINTS));
}

static void test_permutations(void) {
  /* six wheels on rough ground plus interior points */
  double pts[9][3] = {{0.65, 0.62, 0.02},  {0.0, 0.66, 0.10},  {-0.65, 0.60, -0.03},
                      {0.66, -0.61, 0.0},  {0.02, -0.63, 0.05}, {-0.64, -0.62, 0.01},
                      {0.1, 0.1, 0.0},     {-0.2, 0.3, 0.04},   {0.0, -0.3, 0.0}};
  const double com[3] = {0.05, 0.03, 0.55};
  const double f[3] = {-30.0, 150.0, -MG};
  const double nm[3] = {20.0, -15.0, 3.0};
  const double g[3] = {0.3, -0.5, -3.711};
  double t0 = 0.0;
  double b0 = sim_force_angle((const double (*)[3])pts, 9, com, f, nm, &t0);
  double m0 = sim_tipover_margin((const double (*)[3])pts, 9, com, g);
  ENSURE(b0 > 0.0);
  ENSURE(m0 > 0.0);
  for (int trial = 0; trial < 50; trial++) {
    shuffle(pts, 9);
    double t = 0.0;
    double b = sim_force_angle((const double (*)[3])pts, 9, com, f, nm, &t);
    /* same edges in another order: only the fp rounding of the per-edge sums differs */
    ENSURE_NEAR(b, b0, 1e-9);
    ENSURE_NEAR(t, t0, 1e-12);
    ENSURE_NEAR(sim_tipover_margin((const double (*)[3])pts, 9, com, g), m0, 1e-12);
  }
  /* reversed order */
  double rev[9][3];
  for (int i = 0; i < 9; i++) memcpy(rev[i], pts[8 - i], sizeof rev[i]);
  ENSURE_NEAR(sim_force_angle((const double (*)[3])rev, 9, com, f, nm, NULL), b0, 1e-9); /* fp only */
  /* mirror y -> -y: handedness flips, values must not (the moment is a pseudo-vector:
     mirrored n = -M n); fp rounding only */
  double mir[9][3];
  for (int i = 0; i < 9; i++) {
    mir[i][0] = pts[i][0];
    mir[i][1] = -pts[i][1];
    mir[i][2] = pts[i][2];
  }
  const double mcom[3] = {com[0], -com[1], com[2]};
  const double mf[3] = {f[0], -f[1], f[2]};
  const double mnm[3] = {-nm[0], nm[1], -nm[2]};
  const double mg[3] = {g[0], -g[1], g[2]};
  double tm = 0.0;
  ENSURE_NEAR(sim_force_angle((const double (*)[3])mir, 9, mcom, mf, mnm, &tm), b0, 1e-9);
  ENSURE_NEAR(tm, t0, 1e-12);
  ENSURE_NEAR(sim_tipover_margin((const double (*)[3])mir, 9, mcom, mg), m0, 1e-12);
}

static void test_rotation_invariance(void) {
  double pts[4][3];
  rect(pts, A_HALF, B_HALF);
  const double com[3] = {0.05, -0.02, H_COM};
  const double nm[3] = {12.0, -7.0, 2.0};
  const double u[3] = {0.48, -0.6, 0.64}; /* unit axis */
  for (int i = 1; i <= 6; i++) {
    double r[3][3];
    rot_matrix(u, 0.13 * i, r);
    /* (a) rover level, gravity tilted by R^T  vs  (b) gravity straight down, rover rotated by R */
    const double gdown[3] = {0.0, 0.0, -MG};
    double gt[3];
    mat_t_vec(r, gdown, gt);
    double rp[4][3], rc[3], rn[3];
    for (int k = 0; k < 4; k++) mat_vec(r, pts[k], rp[k]);
    mat_vec(r, com, rc);
    mat_vec(r, nm, rn);
    double ta = 0.0, tb = 0.0;
    double ba = sim_force_angle((const double (*)[3])pts, 4, com, gt, nm, &ta);
    double bb = sim_force_angle((const double (*)[3])rp, 4, rc, gdown, rn, &tb);
    /* rotations are exact up to fp rounding of the matrix products (~1e-16 relative) */
    ENSURE_NEAR(ba, bb, 1e-9);
    ENSURE_NEAR(ta, tb, 1e-12);
    double ma = sim_tipover_margin((const double (*)[3])pts, 4, com, gt);
    double mb = sim_tipover_margin((const double (*)[3])rp, 4, rc, gdown);
    ENSURE_NEAR(ma, mb, 1e-12); /* fp rounding only */
    /* (c) everything rotated together with a translation: unchanged as well */
    double tp[4][3], tc[3], tg[3];
    for (int k = 0; k < 4; k++) {
      mat_vec(r, pts[k], tp[k]);
      tp[k][0] += 123.0;
      tp[k][1] -= 45.0;
      tp[k][2] += 6.0;
    }
    mat_vec(r, com, tc);
    tc[0] += 123.0;
    tc[1] -= 45.0;
    tc[2] += 6.0;
    mat_vec(r, gt, tg);
    /* a 100 m offset costs ~1e-14 m of position resolution, harmless at 1e-9 N m */
    ENSURE_NEAR(sim_force_angle((const double (*)[3])tp, 4, tc, tg, rn, NULL), ba, 1e-9);
  }
}

static void test_inertial_term(void) {
  double pts[4][3];
  rect(pts, A_HALF, B_HALF);
  const double com[3] = {0.0, 0.0, H_COM};
  /* braking at 0.1 m/s^2 while driving +x: -m a = +30 N forward */
  const double f[3] = {300.0 * 0.1, 0.0, -MG};
  double shift = atan(30.0 / MG);
  ENSURE_NEAR(shift / DEG, 1.5, 0.05); /* REFERENCES quotes "approx 1.5 deg" (1.544 deg) */
  /* the front axis is now the smallest angle: fp rounding only */
  ENSURE_NEAR(sim_tipover_margin((const double (*)[3])pts, 4, com, f), atan(A_HALF / H_COM) - shift, 1e-12);
  /* with a wide track the force-angle minimum is on the front axis too */
  double wide[4][3];
  rect(wide, A_HALF, 5.0);
  double t0 = 0.0, t1 = 0.0;
  const double f0[3] = {0.0, 0.0, -MG};
  double b0 = sim_force_angle((const double (*)[3])wide, 4, com, f0, NULL, &t0);
  double b1 = sim_force_angle((const double (*)[3])wide, 4, com, f, NULL, &t1);
  ENSURE_NEAR(t0 - t1, shift, 1e-12); /* exact geometry, fp rounding only */
  ENSURE(b1 < b0);
  /* beta of the front axis from its definition: theta |l| sin(theta) |f_i|; fp only */
  double th = atan(A_HALF / H_COM) - shift;
  ENSURE_NEAR(b1, th * hypot(A_HALF, H_COM) * sin(th) * hypot(30.0, MG), 1e-9);
  /* accelerating instead shifts the rear axis the same way (and leaves the front larger) */
  const double fa[3] = {-30.0, 0.0, -MG};
  double ta = 0.0;
  sim_force_angle((const double (*)[3])wide, 4, com, fa, NULL, &ta);
  ENSURE_NEAR(ta, t1, 1e-12); /* symmetric rectangle, fp rounding only */
}

static void test_moment(void) {
  double pts[4][3];
  rect(pts, A_HALF, B_HALF);
  const double com[3] = {0.0, 0.0, H_COM};
  const double f[3] = {0.0, 0.0, -MG};
  /* a moment +x of m g b rolls the body to the right (-y): it cancels the weight's restoring
     moment about the right axis, so that axis is exactly at tip-over */
  const double crit[3] = {MG * B_HALF, 0.0, 0.0};
  double t = 1.0;
  double b = sim_force_angle((const double (*)[3])pts, 4, com, f, crit, &t);
  ENSURE_NEAR(b, 0.0, 1e-9); /* fp cancellation only */
  ENSURE_NEAR(t, 0.0, 1e-12);
  /* a larger one tips the rover, the opposite one is also at tip-over on the left axis */
  const double over[3] = {1.2 * MG * B_HALF, 0.0, 0.0};
  ENSURE(sim_force_angle((const double (*)[3])pts, 4, com, f, over, NULL) < 0.0);
  const double crit_l[3] = {-MG * B_HALF, 0.0, 0.0};
  ENSURE_NEAR(sim_force_angle((const double (*)[3])pts, 4, com, f, crit_l, NULL), 0.0, 1e-9);
  /* a small moment lowers beta monotonically; a yaw moment (along the support normal) changes
     nothing because it has no component along any edge; fp rounding only */
  const double zero[3] = {0.0, 0.0, 0.0};
  const double half[3] = {0.5 * MG * B_HALF, 0.0, 0.0};
  const double yaw[3] = {0.0, 0.0, 500.0};
  double b0 = sim_force_angle((const double (*)[3])pts, 4, com, f, zero, NULL);
  ENSURE(sim_force_angle((const double (*)[3])pts, 4, com, f, half, NULL) < b0);
  ENSURE_NEAR(sim_force_angle((const double (*)[3])pts, 4, com, f, yaw, NULL), b0, 1e-9);
  ENSURE_NEAR(sim_force_angle((const double (*)[3])pts, 4, com, f, NULL, NULL), b0, 0.0); /* same code path */
}

static void test_degenerate(void) {
  const double two[2][3] = {{0.65, 0.62, 0.0}, {-0.65, -0.62, 0.0}};
  const double com[3] = {0.0, 0.0, H_COM};
  const double g[3] = {0.0, 0.0, -3.711};
  const double f[3] = {0.0, 0.0, -MG};
  double t = 7.0;
  ENSURE(sim_tipover_margin(two, 2, com, g) == 0.0);
  ENSURE(sim_force_angle(two, 2, com, f, NULL, &t) == 0.0);
  ENSURE(t == 0.0);
  ENSURE(sim_tipover_margin(two, 1, com, g) == 0.0);
  ENSURE(sim_tipover_margin(two, 0, com, g) == 0.0);
  ENSURE(sim_force_angle(NULL, 0, com, f, NULL, NULL) == 0.0);
  /* three collinear points are not a support polygon */
  const double line[3][3] = {{1.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}};
  ENSURE(sim_tipover_margin(line, 3, com, g) == 0.0);
  ENSURE(sim_force_angle(line, 3, com, f, NULL, NULL) == 0.0);
  /* zero force or gravity */
  double pts[4][3];
  rect(pts, A_HALF, B_HALF);
  const double zero[3] = {0.0, 0.0, 0.0};
  ENSURE(sim_tipover_margin((const double (*)[3])pts, 4, com, zero) == 0.0);
  ENSURE(sim_force_angle((const double (*)[3])pts, 4, com, zero, NULL, NULL) == 0.0);
}

/* six wheels on level ground, two contacts across each wheel, as a run reads them: the x of
 * one axle's contacts agree only to rounding (1e-12 m). A tolerance in the hull's turn test
 * once dropped a front corner here (38.55 deg for 54.37) */
static void test_axle_rounding(void) {
  const double pts[12][3] = {
      {0.65784775191477374,0.56000000039352138,-0.00052789952905388238},
      {0.65784775191545808,0.68000000039352126,-0.00052789942358713593},
      {0.65784775191545819,-0.68000000039352126,-0.00052789942358710817},
      {0.65784775191477363,-0.56000000039352138,-0.00052789952905385462},
      {0.0078477519503347658,0.5600000003973683,-0.00053469891830698613},
      {0.0078477519510192183,0.68000000039736819,-0.00053469881283801923},
      {0.00784775195101922,-0.68000000039736819,-0.00053469881283801923},
      {0.0078477519503347675,-0.5600000003973683,-0.00053469891830698613},
      {-0.64212928810443926,0.56000000000000005,-0.00061428358713674913},
      {-0.64212928810443926,0.67999999999999994,-0.00061428358713674913},
      {-0.64212928810443926,-0.67999999999999994,-0.00061428358713677689},
      {-0.64212928810443926,-0.56000000000000005,-0.00061428358713677689}};
  const double com[3] = {-0.030229773436051398, -2.2551405187698492e-17, 0.43793804134844388}, g[3] = {0, 0, -3.711};
  int h[12];
  int n = sim_support_hull(pts, 12, g, h);
  ENSURE(n == 4);
  /* the margin from the outer contacts: the nearer side edge, y = 0.68 m at a height of
   * 0.4385 m (com z less the contacts' -0.0005 m), against the front and rear edges */
  double side = atan2(0.68, com[2] + 0.00053) / (M_PI / 180);
  double front = atan2(0.65785 - com[0], com[2] + 0.00053) / (M_PI / 180);
  double rear = atan2(com[0] + 0.64215, com[2] + 0.00057) / (M_PI / 180);
  double want = fmin(side, fmin(front, rear));
  printf("axle rounding: hull of %d points, margin %.3f deg (edges %.3f / %.3f / %.3f)\n", n,
         sim_tipover_margin(pts, 12, com, g) / (M_PI / 180), side, front, rear);
  ENSURE_NEAR(sim_tipover_margin(pts, 12, com, g) / (M_PI / 180), want, 0.01);
}

int main(void) {
  test_worked_example();
  test_tipover_margin();
  test_triangle();
  test_hull();
  test_permutations();
  test_rotation_invariance();
  test_inertial_term();
  test_moment();
  test_degenerate();
  test_axle_rounding();
  return ENSURE_DONE();
}
