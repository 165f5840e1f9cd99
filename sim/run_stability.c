/* run_stability.c - a run's stability after each step: the static tip-over margin and the
 * force-angle measure (stability.c) from the supporting contacts, the CoM and the d'Alembert
 * forces of the low-passed body accelerations. */
#include <math.h>
#include <string.h>

#include "run_internal.h"
#include "stability.h"
#include "vec3.h"

/* the low-pass time constant on accelerations for the force-angle inertial term [s] */
#define ACC_FILTER_TAU 0.05

/* static margin and force-angle from the current contacts */
void sim_run_stability(SimRun *run) {
  const SimRover *rv = run->rv;
  double pts[SIM_STABILITY_MAX_POINTS][3];
  int n = 0;
  /* a body that carries load stands on all its contacts: the solver may put the whole load of
   * a wheel on one of the contact points across its width (the direct solver gives the others
   * exactly zero), but the rim between them is on the ground all the same */
  double load[SIM_MAX_BODIES];
  memset(load, 0, sizeof load);
  for (int c = 0; c < run->ncontact; c++)
    load[run->contact_body[c]] += fabs(vec3_dot(run->contact_fb[c].f1, run->contact_normal[c]));
  for (int c = 0; c < run->ncontact && n < SIM_STABILITY_MAX_POINTS; c++) {
    if (!(load[run->contact_body[c]] > 0)) continue; /* a body carrying nothing does not support */
    memcpy(pts[n++], run->contact_pos[c], sizeof pts[0]);
  }
  /* wheels on soft soil stand on their contact patches */
  for (int w = 0; run->hf && w < rv->nwheel; w++) {
    if (!run->wout[w].soil_slices || !(run->wout[w].fz_N > 0)) continue;
    for (int e = 0; e < 2 && n < SIM_STABILITY_MAX_POINTS; e++)
      memcpy(pts[n++], run->wout[w].patch[e], sizeof pts[0]);
  }
  /* CoM and the d'Alembert force and moment of every body */
  double com[3] = {0, 0, 0}, M = rv->mass_kg;
  for (int b = 0; b < run->nsolid; b++) {
    const dReal *p = dBodyGetPosition(run->solid[b]);
    for (int k = 0; k < 3; k++) com[k] += run->solid_mass[b] * p[k] / M;
  }
  double f[3] = {M * run->grav[0], M * run->grav[1], M * run->grav[2]}, mom[3] = {0, 0, 0};
  for (int b = 0; b < run->nsolid; b++) {
    const dReal *p = dBodyGetPosition(run->solid[b]);
    double m = run->solid_mass[b], fa[3], r[3], t[3];
    for (int k = 0; k < 3; k++) {
      fa[k] = -m * run->acc_filt[b][k];
      f[k] += fa[k];
      r[k] = p[k] - com[k];
    }
    vec3_cross(r, fa, t);
    for (int k = 0; k < 3; k++) mom[k] += t[k];
  }
  run->ssm_rad = sim_tipover_margin((const double(*)[3])pts, n, com, run->grav);
  run->beta = sim_force_angle((const double(*)[3])pts, n, com, f, mom, NULL);
}

/* filtered body accelerations for the inertial term, by finite differences */
void sim_run_accelerations(SimRun *run) {
  double h = run->dt, a = h / (ACC_FILTER_TAU + h);
  for (int b = 0; b < run->nsolid; b++) {
    const dReal *v = dBodyGetLinearVel(run->solid[b]);
    for (int k = 0; k < 3; k++) {
      double acc = (v[k] - run->vel_prev[b][k]) / h;
      run->acc_filt[b][k] += a * (acc - run->acc_filt[b][k]);
      run->vel_prev[b][k] = v[k];
    }
  }
}
