/* health.c - is the run still a simulation of the rover? Checks after every step that end a
 * run as "unstable" with the reason and the time, before a broken state reaches a metric:
 * a non-finite or exploding state, a wheel spun past its motor's no-load speed, more power
 * in the drive than its motors can take or give, mechanical energy made from nothing, joints
 * pulled apart, and bodies sunk into rigid ground. Every bound is a margin on a physical
 * limit of the model, far from where a sound run goes (tests/sim/test_scenarios.c prints how
 * close each default scenario comes). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "run_internal.h"
#include "vec3.h"

#define MAX_SPEED 50.0  /* [m/s] any body: far beyond any rover */
#define MAX_OMEGA 500.0 /* [rad/s] any body */
/* a wheel's rate relative to its carrier: its motor's no-load speed with a margin, plus
 * rolling at the speed of a fall from a wheel diameter, sqrt(2 g 2r) / r (a wheel back-driven
 * off a step or a stone). The default scenarios reach 10x the no-load speed on stones (exomars,
 * 4.9 rad/s against a limit of 11.6); a step beyond the explicit limits spins them to 80 */
#define OVERSPEED_FACTOR 1.5
/* the drive's mechanical power sum |tau omega| against what the motors can deliver or absorb:
 * the stall torque at the overspeed limit, summed over the wheels. (A bound of 3 tau_s omega_0
 * per wheel flagged small-wheel designs back-driven down a step's edge, where the wheels
 * legitimately turn several times the no-load speed) */
/* energy made from nothing: the growth of kinetic + potential + spring energy beyond the
 * work of motors and loads. The soft contacts store and release a little (0.02 M g r and 3 %
 * of the gross motor work at most on the default scenarios); five times that is a fault */
#define ENERGY_ALLOW_MGR 0.1
#define ENERGY_ALLOW_WORK 0.15
/* joints: anchors of the two bodies apart by more than this share of the smallest wheel
 * radius (ODE's error correction keeps them within a fraction of a millimetre) */
#define JOINT_ERROR_SHARE 0.1
/* rigid contacts deeper than this share of the smallest wheel radius (the contact stiffness
 * sinks a wheel by about a millimetre) */
#define PENETRATION_SHARE 0.25

double sim_run_mech_energy(const SimRun *run) {
  double e = 0;
  for (int i = 0; i < run->nsolid; i++) {
    dBodyID b = run->solid[i];
    const dReal *v = dBodyGetLinearVel(b), *w = dBodyGetAngularVel(b), *p = dBodyGetPosition(b);
    dMass m;
    dBodyGetMass(b, &m);
    /* omega in body axes (R^T w), with the inertia given in the body frame */
    const dReal *R = dBodyGetRotation(b);
    double wb[3];
    for (int k = 0; k < 3; k++) wb[k] = R[0 * 4 + k] * w[0] + R[1 * 4 + k] * w[1] + R[2 * 4 + k] * w[2];
    double Iw[3];
    for (int k = 0; k < 3; k++)
      Iw[k] = m.I[k * 4 + 0] * wb[0] + m.I[k * 4 + 1] * wb[1] + m.I[k * 4 + 2] * wb[2];
    e += 0.5 * m.mass * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    e += 0.5 * (wb[0] * Iw[0] + wb[1] * Iw[1] + wb[2] * Iw[2]);
    e -= m.mass * (run->grav[0] * p[0] + run->grav[1] * p[1] + run->grav[2] * p[2]);
  }
  for (int j = 0; j < run->rv->njoint; j++) {
    const SimJoint *jt = &run->rv->joint[j];
    if (jt->type != SIM_JOINT_HINGE || run->welded[j] || !(jt->spring_k > 0)) continue;
    double d = dJointGetHingeAngle(run->joint[j]) - jt->spring_rest_rad;
    e += 0.5 * jt->spring_k * d * d;
  }
  return e;
}

double sim_run_input_power(const SimRun *run, double *gross) {
  double p = 0, g = 0;
  for (int w = 0; w < run->rv->nwheel; w++) {
    double pw = run->w_torque[w] * run->w_omega[w];
    p += pw;
    g += fabs(pw);
  }
  const SimScenario *sc = run->sc;
  if (sc->ndrawbar > 0 && run->t > sc->settle_s) {
    int k = (int)((run->t - sc->settle_s) / sc->drawbar_stage_s);
    if (k >= sc->ndrawbar) k = sc->ndrawbar - 1;
    const dReal *v = dBodyGetLinearVel(run->body[0]);
    double vv[3] = {v[0], v[1], v[2]};
    p -= sc->drawbar_N[k] * vec3_dot(vv, run->heading);
  }
  if (gross) *gross = g;
  return p;
}

void sim_health_init(SimRun *run) {
  const SimRover *rv = run->rv;
  SimHealth *h = &run->health;
  memset(h, 0, sizeof *h);
  double rmin = INFINITY, pmax = 0;
  for (int w = 0; w < rv->nwheel; w++) {
    const SimJoint *j = &rv->joint[rv->wheel[w].joint];
    double r = rv->wheel[w].radius_m;
    h->omega_limit[w] = OVERSPEED_FACTOR * j->act_speed_rad_s + sqrt(4 * run->gmag * r) / r;
    pmax += j->act_torque_Nm * h->omega_limit[w];
    if (rv->wheel[w].radius_m < rmin) rmin = rv->wheel[w].radius_m;
  }
  if (!isfinite(rmin)) rmin = 0.1;
  h->power_limit_W = pmax + 1.0;
  h->joint_error_m = JOINT_ERROR_SHARE * rmin;
  h->depth_limit_m = PENETRATION_SHARE * rmin;
  h->energy_base_J = ENERGY_ALLOW_MGR * rv->mass_kg * run->gmag * rmin;
  h->e0 = NAN;
}

/* a reason in why and 1 when the state after this step is broken */
int sim_health_check(SimRun *run, char *why, size_t size) {
  const SimRover *rv = run->rv;
  SimHealth *h = &run->health;
  double t = run->t;
  /* non-finite, or bodies flying apart */
  for (int b = 0; b < run->nsolid; b++) {
    const dReal *p = dBodyGetPosition(run->solid[b]);
    const dReal *v = dBodyGetLinearVel(run->solid[b]);
    const dReal *w = dBodyGetAngularVel(run->solid[b]);
    for (int k = 0; k < 3; k++) {
      if (!isfinite(p[k]) || !isfinite(v[k]) || !isfinite(w[k])) {
        snprintf(why, size, "non-finite state at t = %.3f s", t);
        return 1;
      }
      if (fabs(v[k]) > MAX_SPEED || fabs(w[k]) > MAX_OMEGA) {
        snprintf(why, size, "exploding state at t = %.3f s (a body beyond %g m/s or %g rad/s)", t,
                 MAX_SPEED, MAX_OMEGA);
        return 1;
      }
    }
  }
  /* wheels past their motors' no-load speed */
  for (int w = 0; w < rv->nwheel; w++) {
    double om = dJointGetHingeAngleRate(run->joint[rv->wheel[w].joint]);
    double ratio = fabs(om) / rv->joint[rv->wheel[w].joint].act_speed_rad_s;
    if (ratio > h->max_overspeed) h->max_overspeed = ratio;
    if (fabs(om) > h->omega_limit[w]) {
      snprintf(why, size, "wheel %d spins at %.2f rad/s at t = %.3f s, beyond %.2f rad/s (its motor's no-load speed and a fall from a wheel diameter)",
               w, fabs(om), t, h->omega_limit[w]);
      return 1;
    }
  }
  /* power in the drive */
  double gross = 0, p = sim_run_input_power(run, &gross);
  if (gross > h->power_limit_W) {
    snprintf(why, size, "drive power %.1f W at t = %.3f s, beyond %.1f W (what the motors can deliver or absorb)",
             gross, t, h->power_limit_W);
    return 1;
  }
  /* energy from nothing: counted from the first step (the drop onto the ground starts at rest) */
  double e = sim_run_mech_energy(run);
  if (isnan(h->e0)) h->e0 = e;
  h->work_J += p * run->dt;
  h->work_abs_J += gross * run->dt;
  double excess = (e - h->e0) - h->work_J;
  if (excess > h->max_excess_J) h->max_excess_J = excess;
  double allow = h->energy_base_J + ENERGY_ALLOW_WORK * h->work_abs_J;
  if (excess > allow) {
    snprintf(why, size, "energy from nothing at t = %.3f s: %.1f J more than the motors and loads put in (allowed %.1f J)",
             t, excess, allow);
    return 1;
  }
  /* joints pulled apart */
  for (int j = 0; j < rv->njoint; j++) {
    const SimJoint *jt = &rv->joint[j];
    if (run->welded[j] || jt->type == SIM_JOINT_FIXED) continue;
    dVector3 a1, a2;
    if (jt->type == SIM_JOINT_HINGE) {
      dJointGetHingeAnchor(run->joint[j], a1);
      dJointGetHingeAnchor2(run->joint[j], a2);
    } else {
      dJointGetBallAnchor(run->joint[j], a1);
      dJointGetBallAnchor2(run->joint[j], a2);
    }
    double d[3] = {a1[0] - a2[0], a1[1] - a2[1], a1[2] - a2[2]};
    double err = sqrt(vec3_dot(d, d));
    if (err > h->max_joint_error_m) h->max_joint_error_m = err;
    if (err > h->joint_error_m) {
      snprintf(why, size, "joint %s pulled %.1f mm apart at t = %.3f s (limit %.1f mm)", jt->name,
               1e3 * err, t, 1e3 * h->joint_error_m);
      return 1;
    }
  }
  /* bodies sunk into rigid ground or stones */
  for (int c = 0; c < run->ncontact; c++) {
    if (run->contact_depth[c] > h->max_depth_m) h->max_depth_m = run->contact_depth[c];
    if (run->contact_depth[c] > h->depth_limit_m) {
      snprintf(why, size, "body %s %.1f mm deep in %s at t = %.3f s (limit %.1f mm)",
               rv->body[run->contact_body[c]].name, 1e3 * run->contact_depth[c],
               run->contact_rock[c] ? "a stone" : "rigid ground", t, 1e3 * h->depth_limit_m);
      return 1;
    }
  }
  return 0;
}

/* inertia of body b about the axis a (unit) through point o [kg m^2] */
static double inertia_about(const SimBody *b, const double a[3], const double o[3]) {
  const double *I = b->inertia; /* xx yy zz xy xz yz about the com, world axes */
  double Ia = a[0] * a[0] * I[0] + a[1] * a[1] * I[1] + a[2] * a[2] * I[2] +
              2 * (a[0] * a[1] * I[3] + a[0] * a[2] * I[4] + a[1] * a[2] * I[5]);
  double r[3] = {b->com[0] - o[0], b->com[1] - o[1], b->com[2] - o[2]};
  double ra = vec3_dot(r, a), r2 = vec3_dot(r, r) - ra * ra; /* squared distance from the axis */
  return Ia + b->mass_kg * (r2 > 0 ? r2 : 0);
}

double sim_joint_inertia(const SimRover *rv, int j) {
  const SimJoint *jt = &rv->joint[j];
  double Ip = inertia_about(&rv->body[jt->parent], jt->axis, jt->anchor);
  double Ic = inertia_about(&rv->body[jt->child], jt->axis, jt->anchor);
  if (!(Ip > 0) || !(Ic > 0)) return 0;
  return Ip * Ic / (Ip + Ic);
}

/* safety factors on the explicit stability limits: the loops below, and the contact */
#define DT_SAFETY 0.5
#define DT_CONTACT_SHARE 0.6

double sim_rover_dt_max(const SimRover *rv, char *why, size_t why_size) {
  double best = INFINITY;
  char what[200] = "no contact or explicit loop";
  /* the rigid contact: the spring SIM_CONTACT_STIFFNESS on the wheels. ODE's contact rows are
   * implicit, but a wheel's contact oscillation must be resolved: 0.6 of the explicit limit
   * 2 sqrt(m / k), 5.2 steps per period, m the least effective mass a wheel contact meets in
   * the rover's joints (wheel_modes.c: a wheel moves its carrier with it). At the explicit limit
   * itself (the bound of a stiffer contact before) climbs over rigid steps did not converge:
   * the wheel bounced and the loads, slips and power read from it followed the step. With the
   * wheel's own mass for m (1.96 kg on exomars: 5.3 ms, against 9.53 kg effective: 11.7 ms)
   * the bound held light-wheeled designs to half the scenario's step that the sweep shows
   * them converged at (tests/sim/test_dt_sweep.c: each rover agrees with the half step at its
   * bound, at 10 ms and at 20 ms). A rover whose bodies LAPACK cannot take keeps its lightest
   * wheel's own mass */
  int mw = -1;
  double lam = sim_rover_wheel_mode(rv, &mw);
  if (lam > 0 && mw >= 0) {
    double m = 1.0 / lam, h = DT_CONTACT_SHARE * 2 * sqrt(m / SIM_CONTACT_STIFFNESS);
    best = h;
    snprintf(what, sizeof what,
             "wheel %s: effective mass %.3g kg in the rover's joints on the contact stiffness %.3g N/m, 1.2 sqrt(m/k)",
             rv->wheel[mw].name, m, SIM_CONTACT_STIFFNESS);
  } else {
    for (int w = 0; w < rv->nwheel; w++) {
      double m = rv->body[rv->wheel[w].body].mass_kg;
      double h = DT_CONTACT_SHARE * 2 * sqrt(m / SIM_CONTACT_STIFFNESS);
      if (m > 0 && h < best) {
        best = h;
        snprintf(what, sizeof what, "wheel %s: %.3g kg on the contact stiffness %.3g N/m, 1.2 sqrt(m/k)",
                 rv->wheel[w].name, m, SIM_CONTACT_STIFFNESS);
      }
    }
  }
  for (int j = 0; j < rv->njoint; j++) {
    const SimJoint *jt = &rv->joint[j];
    if (jt->type != SIM_JOINT_HINGE) continue;
    double J = sim_joint_inertia(rv, j);
    if (!(J > 0)) continue;
    /* an explicit rate feedback c on inertia J is stable for h < 2 J / c, an explicit spring
     * k for h < 2 sqrt(J / k) (the forward- and symplectic-Euler limits). The wheels' speed
     * loops are ODE motor rows, solved with the step (run_control.c): no bound */
    double c = jt->damping;
    if (c > 0 && DT_SAFETY * 2 * J / c < best) {
      best = DT_SAFETY * 2 * J / c;
      snprintf(what, sizeof what, "joint %s: damping %.3g N m s/rad on %.3g kg m^2, 2 J/c x %.1f",
               jt->name, c, J, DT_SAFETY);
    }
    if (jt->spring_k > 0 && DT_SAFETY * 2 * sqrt(J / jt->spring_k) < best) {
      best = DT_SAFETY * 2 * sqrt(J / jt->spring_k);
      snprintf(what, sizeof what, "joint %s: spring %.3g N m/rad on %.3g kg m^2, 2 sqrt(J/k) x %.1f",
               jt->name, jt->spring_k, J, DT_SAFETY);
    }
  }
  if (why) snprintf(why, why_size, "%s", what);
  return best;
}
