/* run_wheels.c - each wheel of a run after the solver step: the motor's torque, its rate,
 * the ground's normal and tangential force, slip, sinkage, and its contact state (in the air,
 * soil, rolling, slipping, stone) with the transitions between states. */
#include <math.h>

#include "run_internal.h"
#include "soil_contact.h"
#include "vec3.h"

/* per-wheel torque, speed, contact forces and slip after the solver */
void sim_run_read_wheels(SimRun *run) {
  const SimRover *rv = run->rv;
  for (int w = 0; w < rv->nwheel; w++) {
    int ji = rv->wheel[w].joint, bi = rv->wheel[w].body;
    double ax[3];
    sim_run_hinge_axis(run, ji, ax);
    run->w_omega[w] = dJointGetHingeAngleRate(run->joint[ji]);
    run->w_fz[w] = 0;
    run->w_fx[w] = 0;
    run->w_fh[w] = 0;
    run->w_contact[w] = SIM_CONTACT_NONE;
    double nsum[3] = {0, 0, 0}, fsum[3] = {0, 0, 0};
    for (int c = 0; c < run->ncontact; c++) {
      if (run->contact_body[c] != bi) continue;
      const dJointFeedback *cf = &run->contact_fb[c];
      for (int k = 0; k < 3; k++) {
        fsum[k] += cf->f1[k];
        nsum[k] += run->contact_normal[c][k];
      }
      run->w_contact[w] = SIM_CONTACT_RIGID;
    }
    run->w_slip[w] = 0;
    run->w_sinkage[w] = 0;
    run->w_rw[w] = 0;
    run->w_vx[w] = 0;
    {
      /* rim speed and centre speed along the wheel's forward on the ground (axle x the ground
       * normal), for the slip metric over windows */
      const double *nrm = run->hf && run->wout[w].soil_slices ? run->wout[w].n : nsum;
      double fw[3];
      vec3_cross(ax, nrm, fw);
      double fl = sqrt(vec3_dot(fw, fw));
      const dReal *vb = dBodyGetLinearVel(run->body[bi]), *wb = dBodyGetAngularVel(run->body[bi]);
      if (fl > 1e-9) {
        double vv[3] = {vb[0], vb[1], vb[2]}, ww[3] = {wb[0], wb[1], wb[2]};
        run->w_vx[w] = vec3_dot(vv, fw) / fl;
        run->w_rw[w] = rv->wheel[w].radius_m * vec3_dot(ww, ax);
      }
    }
    if (run->hf && run->wout[w].soil_slices) {
      /* soft soil: the soil's force on the wheel (explicit part plus the shear joint's) */
      const TerraWheelOut *o = &run->wout[w];
      double f[3];
      sim_soil_contact_force(o, run->wjoint[w], &run->wfb[w], f);
      double fz = vec3_dot(f, o->n), fx = vec3_dot(f, o->d);
      /* heading sense: d follows the travel, the metric follows the wheel's forward */
      double fwd0[3];
      vec3_cross(ax, o->n, fwd0);
      double sgn = vec3_dot(fwd0, o->d) >= 0 ? 1 : -1;
      double fsn = 0, fsx = 0;
      if (run->w_contact[w] == SIM_CONTACT_RIGID) {
        for (int c = 0; c < run->ncontact; c++) {
          if (run->contact_body[c] != bi) continue;
          fsn += vec3_dot(run->contact_fb[c].f1, o->n);
          fsx += vec3_dot(run->contact_fb[c].f1, o->d);
        }
      }
      run->w_fz[w] = fz + fsn;
      run->w_fx[w] = sgn * (fx + fsx);
      run->w_fh[w] = vec3_dot(f, run->heading) + vec3_dot(fsum, run->heading);
      run->w_slip[w] = o->slip;
      run->w_sinkage[w] = o->sinkage_m;
      run->w_contact[w] = SIM_CONTACT_SOIL;
      continue;
    }
    if (run->w_contact[w] == SIM_CONTACT_NONE) continue;
    run->w_fh[w] = vec3_dot(fsum, run->heading);
    double nn = sqrt(vec3_dot(nsum, nsum));
    if (!(nn > 1e-9)) continue; /* normals that cancel: no defined heading */
    double n[3] = {nsum[0] / nn, nsum[1] / nn, nsum[2] / nn};
    if (vec3_dot(fsum, n) < 0)
      for (int k = 0; k < 3; k++) n[k] = -n[k];
    /* heading of the wheel on the ground: axle x normal */
    double fwd[3];
    vec3_cross(ax, n, fwd);
    double fl = sqrt(vec3_dot(fwd, fwd));
    if (fl < 1e-9) continue;
    for (int k = 0; k < 3; k++) fwd[k] /= fl;
    run->w_fz[w] = vec3_dot(fsum, n);
    run->w_fx[w] = vec3_dot(fsum, fwd);
    /* slip s = 1 - v / (r omega) from the wheel centre's speed along its heading */
    const dReal *v = dBodyGetLinearVel(run->body[bi]);
    double vv[3] = {v[0], v[1], v[2]};
    double vx = vec3_dot(vv, fwd);
    double rw = rv->wheel[w].radius_m * run->w_omega[w];
    /* s = 1 - v / (r omega) driving, r omega / v - 1 skidding (Ishigami 2007), on the larger
     * speed, regularised below SIM_SLIP_V_EPS so that a wheel at rest has no slip */
    double s = (rw - vx) / fmax(fmax(fabs(rw), fabs(vx)), SIM_SLIP_V_EPS);
    if (s > 1) s = 1;
    if (s < -1) s = -1;
    run->w_slip[w] = s;
  }
}

/* each wheel's contact state, and the transitions since the last step. A rigid contact is
 * slipping when its tangential force is on the friction limit (QuickStep's friction pyramid
 * bounds each direction by mu N: within 2 % of that in either) */
void sim_run_contact_states(SimRun *run) {
  const SimRover *rv = run->rv;
  for (int w = 0; w < rv->nwheel; w++) {
    int bi = rv->wheel[w].body, rock = 0, rigid = 0, slipping = 0;
    /* the wheel's tangential force against the sum of its contacts' friction limits; with
     * the friction pyramid (each of two directions bounded by mu N) the limit along a
     * direction lies between mu N and sqrt(2) mu N: slipping means at least the lower */
    double ft_sum[3] = {0, 0, 0}, limit = 0;
    for (int c = 0; c < run->ncontact; c++) {
      if (run->contact_body[c] != bi) continue;
      const double *f = run->contact_fb[c].f1, *nrm = run->contact_normal[c];
      double fn = vec3_dot(f, nrm);
      if (!(fabs(fn) > 1e-6)) continue;
      if (run->contact_rock[c]) rock = 1;
      else rigid = 1;
      for (int k = 0; k < 3; k++) ft_sum[k] += f[k] - fn * nrm[k];
      limit += run->contact_mu[c] * fabs(fn);
    }
    if (limit > 0 && sqrt(vec3_dot(ft_sum, ft_sum)) >= 0.98 * limit) slipping = 1;
    int st = SIM_CONTACT_NONE;
    if (rock) st = SIM_CONTACT_ROCK;
    else if (rigid) st = slipping ? SIM_CONTACT_SLIPPING : SIM_CONTACT_ROLLING;
    else if (run->hf && run->wout[w].soil_slices) st = SIM_CONTACT_SOIL;
    int prev = run->w_contact_prev[w]; /* the state the last step ended in */
    run->w_contact[w] = st;
    if (run->m.steps > 1 && st != prev) run->m.contact_transitions[prev][st]++;
    run->w_contact_prev[w] = st;
  }
}

const char *sim_contact_state_name(int state) {
  static const char *const names[SIM_CONTACT_STATES] = {"none", "soil", "rolling", "slipping",
                                                        "rock"};
  return state >= 0 && state < SIM_CONTACT_STATES ? names[state] : NULL;
}
