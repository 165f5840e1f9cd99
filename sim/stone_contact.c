/* stone_contact.c - a wheel against a stone, by sampled rim points in the hull and hull
 * vertices in the wheel. ODE's cylinder-convex collider (libccd's MPR) estimates the depth
 * along the line between the shapes' centres: with a stone beside a wheel (its vertex at the
 * wheel's side face) it reported depths of 0.3 to 37 mm from step to step, while no rim point
 * was inside the stone and its nearest vertex 0.6 mm outside the wheel, and the 37 mm ended
 * the run as unstable. Here the depth is a distance to a face: exact for the sampled points. */
#include <math.h>

#include "stone_contact.h"

/* how deep x (relative to the stone's reference point) is inside the hull, and the face */
static double hull_depth(const TerraStone *st, const double x[3], int *face) {
  double best = INFINITY;
  for (int f = 0; f < st->nf; f++) {
    const double *p = st->plane[f];
    double d = p[3] - (p[0] * x[0] + p[1] * x[1] + p[2] * x[2]);
    if (d < best) {
      best = d;
      *face = f;
    }
    if (best <= 0) break; /* outside this face: outside the hull */
  }
  return best;
}

int sim_stone_wheel_contacts(const double c[3], const double a[3], double r, double w,
                             const TerraStone *st, SimStoneContact out[SIM_STONE_CONTACTS]) {
  int n = 0;
  /* the circles' frame: d0 towards the lowest point (world -z across the axis), d1 = a x d0 */
  double d0[3] = {a[2] * a[0], a[2] * a[1], a[2] * a[2] - 1.0};
  double l = sqrt(d0[0] * d0[0] + d0[1] * d0[1] + d0[2] * d0[2]);
  if (l < 1e-6) { /* the axis vertical (a wheel on its side): any direction across it */
    d0[0] = 1.0;
    d0[1] = d0[2] = 0.0;
    double s = d0[0] * a[0];
    for (int i = 0; i < 3; i++) d0[i] -= s * a[i];
    l = sqrt(d0[0] * d0[0] + d0[1] * d0[1] + d0[2] * d0[2]);
    if (l < 1e-6) {
      d0[0] = 0.0;
      d0[1] = 1.0;
      d0[2] = 0.0;
      s = a[1];
      for (int i = 0; i < 3; i++) d0[i] -= s * a[i];
      l = sqrt(d0[0] * d0[0] + d0[1] * d0[1] + d0[2] * d0[2]);
    }
  }
  for (int i = 0; i < 3; i++) d0[i] /= l;
  double d1[3] = {a[1] * d0[2] - a[2] * d0[1], a[2] * d0[0] - a[0] * d0[2],
                  a[0] * d0[1] - a[1] * d0[0]};
  /* the stone's bounding radius about its reference point, to skip points far from it */
  double rs2 = 0;
  for (int k = 0; k < st->nv; k++) {
    double q = st->v[k][0] * st->v[k][0] + st->v[k][1] * st->v[k][1] + st->v[k][2] * st->v[k][2];
    if (q > rs2) rs2 = q;
  }
  /* the two edges, and the middle only where neither edge meets the stone (a ridge or a
   * corner under the tread): a wheel on a stone's face is held at its two edges, as on the
   * ground (run_contacts.c), with the same stiffness */
  static const int order[3] = {0, 2, 1};
  for (int oi = 0; oi < 3; oi++) {
    int e = order[oi];
    if (e == 1 && n > 0) break;
    double off = (e - 1) * 0.5 * w; /* along the axis: an edge, the middle, the other edge */
    double best = 0;
    int best_q = -1, best_f = -1;
    for (int q = 0; q < SIM_STONE_RIM_SAMPLES; q++) {
      double th = 2.0 * M_PI * q / SIM_STONE_RIM_SAMPLES, ct = cos(th), st_ = sin(th), x[3];
      for (int i = 0; i < 3; i++)
        x[i] = c[i] + off * a[i] + r * (ct * d0[i] + st_ * d1[i]) - st->pos[i];
      if (x[0] * x[0] + x[1] * x[1] + x[2] * x[2] > rs2) continue;
      int f = -1;
      double d = hull_depth(st, x, &f);
      if (d > best) {
        best = d;
        best_q = q;
        best_f = f;
      }
    }
    if (best_q < 0) continue;
    double th = 2.0 * M_PI * best_q / SIM_STONE_RIM_SAMPLES;
    SimStoneContact *o = &out[n++];
    for (int i = 0; i < 3; i++) {
      o->pos[i] = c[i] + off * a[i] + r * (cos(th) * d0[i] + sin(th) * d1[i]);
      o->normal[i] = st->plane[best_f][i];
    }
    o->depth_m = best;
    o->tag = e;
  }
  /* the hull vertex deepest inside the cylinder */
  double best = 0, bn[3] = {0, 0, 0};
  int best_k = -1;
  for (int k = 0; k < st->nv; k++) {
    double x[3];
    for (int i = 0; i < 3; i++) x[i] = st->pos[i] + st->v[k][i] - c[i];
    double ax = x[0] * a[0] + x[1] * a[1] + x[2] * a[2], rad[3], rr = 0;
    for (int i = 0; i < 3; i++) {
      rad[i] = x[i] - ax * a[i];
      rr += rad[i] * rad[i];
    }
    rr = sqrt(rr);
    double side = 0.5 * w - fabs(ax), tread = r - rr;
    double d = fmin(side, tread);
    if (!(d > best)) continue;
    best = d;
    best_k = k;
    /* the wheel moves away from the vertex: across its axis (tread) or along it (side) */
    if (tread <= side && rr > 1e-9)
      for (int i = 0; i < 3; i++) bn[i] = -rad[i] / rr;
    else
      for (int i = 0; i < 3; i++) bn[i] = ax >= 0 ? -a[i] : a[i];
  }
  if (best_k >= 0) {
    SimStoneContact *o = &out[n++];
    for (int i = 0; i < 3; i++) {
      o->pos[i] = st->pos[i] + st->v[best_k][i];
      o->normal[i] = bn[i];
    }
    o->depth_m = best;
    o->tag = 3;
  }
  return n;
}
