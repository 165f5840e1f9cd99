/* wheelbed.c - the single-wheel test bed in ODE. */
#include "wheelbed.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "soil_contact.h"
#include "soil_set.h"

SimWheelBedSpec sim_wheelbed_defaults(void) {
  SimWheelBedSpec s;
  memset(&s, 0, sizeof s);
  s.radius_m = 0.15;
  s.width_m = 0.10;
  s.load_N = 100;
  s.nslice = 4;
  s.rim_speed_m_s = 0.05;
  s.duration_s = 20;
  s.settle_fraction = 0.5;
  s.dt_s = 0.005;
  s.cell_m = 0.01;
  s.gravity_m_s2 = 9.81;
  s.deep_fraction = 0.3;
  s.gap_tolerance = 0.03;
  return s;
}

/* the point's flags from its numbers */
static unsigned judge(const SimWheelBedSpec *sp, const SimWheelBedPoint *p) {
  unsigned f = 0;
  double r = sp->radius_m, W = sp->load_N, tol = sp->gap_tolerance;
  if (p->warnings > 0) f |= SIM_WHEELBED_DEGENERATE;
  if (p->sinkage_m > sp->deep_fraction * r) f |= SIM_WHEELBED_DEEP;
  if (!p->steady_ok) return f | SIM_WHEELBED_NO_STEADY;
  if (p->steady_sinkage_m > sp->deep_fraction * r) f |= SIM_WHEELBED_DEEP;
  if (!(fabs(p->sinkage_m / p->steady_sinkage_m - 1) <= tol)) f |= SIM_WHEELBED_GAP_SINKAGE;
  if (!(fabs(p->torque_Nm - p->steady_torque_Nm) <=
        tol * fmax(fabs(p->steady_torque_Nm), 0.01 * r * W)))
    f |= SIM_WHEELBED_GAP_TORQUE;
  if (!(fabs(p->drawbar_pull_N - p->steady_drawbar_pull_N) <= tol * W))
    f |= SIM_WHEELBED_GAP_PULL;
  return f;
}

/* appends "sep" and the formatted text to buf at *used */
static void add(char *buf, size_t size, size_t *used, const char *sep, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
static void add(char *buf, size_t size, size_t *used, const char *sep, const char *fmt, ...) {
  if (*used >= size) return;
  if (*used > 0) {
    int k = snprintf(buf + *used, size - *used, "%s", sep);
    *used += k > 0 ? (size_t)k : 0;
    if (*used >= size) return;
  }
  va_list ap;
  va_start(ap, fmt);
  int k = vsnprintf(buf + *used, size - *used, fmt, ap);
  va_end(ap);
  *used += k > 0 ? (size_t)k : 0;
}

const char *sim_wheelbed_flag_names(const SimWheelBedPoint *p, char *buf, size_t size) {
  size_t u = 0;
  if (size) buf[0] = 0;
  if (p->flags & SIM_WHEELBED_DEEP) add(buf, size, &u, ";", "deep_sinkage");
  if (p->flags & SIM_WHEELBED_GAP_SINKAGE) add(buf, size, &u, ";", "gap_sinkage");
  if (p->flags & SIM_WHEELBED_GAP_TORQUE) add(buf, size, &u, ";", "gap_torque");
  if (p->flags & SIM_WHEELBED_GAP_PULL) add(buf, size, &u, ";", "gap_drawbar_pull");
  if (p->flags & SIM_WHEELBED_NO_STEADY) add(buf, size, &u, ";", "no_steady_state");
  if (p->flags & SIM_WHEELBED_DEGENERATE)
    add(buf, size, &u, ";", "degenerate_slices=%ld", p->warnings);
  return buf;
}

const char *sim_wheelbed_flag_text(const SimWheelBedSpec *sp, const SimWheelBedPoint *p,
                                   char *buf, size_t size) {
  size_t u = 0;
  double r = sp->radius_m, W = sp->load_N, tol = sp->gap_tolerance;
  if (size) buf[0] = 0;
  if (p->flags & SIM_WHEELBED_DEEP)
    add(buf, size, &u, "; ", "sinkage %.4g m (quasi-static %.4g m) is %.2f of the radius, "
        "beyond %.2f", p->sinkage_m, p->steady_ok ? p->steady_sinkage_m : NAN,
        fmax(p->sinkage_m, p->steady_ok ? p->steady_sinkage_m : 0) / r, sp->deep_fraction);
  if (p->flags & SIM_WHEELBED_GAP_SINKAGE)
    add(buf, size, &u, "; ", "dynamic sinkage %.4g m against %.4g m quasi-static (%+.1f %%, "
        "tolerance %.1f %%)", p->sinkage_m, p->steady_sinkage_m,
        100 * (p->sinkage_m / p->steady_sinkage_m - 1), 100 * tol);
  if (p->flags & SIM_WHEELBED_GAP_TORQUE)
    add(buf, size, &u, "; ", "dynamic torque %.4g N m against %.4g N m quasi-static "
        "(tolerance %.1f %%)", p->torque_Nm, p->steady_torque_Nm, 100 * tol);
  if (p->flags & SIM_WHEELBED_GAP_PULL)
    add(buf, size, &u, "; ", "dynamic drawbar pull %.4g N against %.4g N quasi-static "
        "(tolerance %.1f %% of the load)", p->drawbar_pull_N, p->steady_drawbar_pull_N,
        100 * tol);
  if (p->flags & SIM_WHEELBED_NO_STEADY)
    add(buf, size, &u, "; ", "no quasi-static state: the soil carries %.4g N only with the "
        "wheel buried past its axle", W);
  if (p->flags & SIM_WHEELBED_DEGENERATE)
    add(buf, size, &u, "; ", "%ld degenerate-slice episode(s) (a slice buried past the "
        "model's arc)", p->warnings);
  return buf;
}

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int sim_wheelbed_run(const SimWheelBedSpec *sp, const SimSoilSet *soils, double slip,
                     SimWheelBedPoint *out, char *err, size_t err_size) {
  memset(out, 0, sizeof *out);
  out->slip = slip;
  if (!(slip > -0.9 && slip <= 1)) {
    snprintf(err, err_size, "slip %g: expected a value in (-0.9, 1]", slip);
    return -1;
  }
  if (!(sp->radius_m > 0 && sp->width_m > 0 && sp->load_N > 0 && sp->rim_speed_m_s > 0 &&
        sp->duration_s > 0 && sp->dt_s > 0 && sp->dt_s <= 0.05 && sp->gravity_m_s2 > 0)) {
    snprintf(err, err_size, "wheel test bed: radius, width, load, speed, duration, dt and "
             "gravity must be positive (dt at most 0.05 s)");
    return -1;
  }
  double wall0 = now_s();
  /* the towing speed that imposes the slip: s = 1 - v/(r w) driving, (r w - v)/v skidding */
  double rw = sp->rim_speed_m_s;
  double v = slip >= 0 ? rw * (1 - slip) : rw / (1 + slip);
  double omega = rw / sp->radius_m;
  double travel = v * sp->duration_s;
  double x0 = 0.5;
  TerraGround flat = terra_ground_default();
  char herr[256];
  double len = x0 + travel + 4 * sp->radius_m + 0.5;
  double wid = sp->width_m + 0.4;
  TerraHeightfield *hf = terra_hf_create(&flat, 0.5 * len, 0, len, wid, sp->cell_m, 0, herr,
                                         sizeof herr);
  if (!hf) {
    snprintf(err, err_size, "wheel test bed: %s", herr);
    return -1;
  }
  dWorldID world = sim_ode_world_create(40);
  dJointGroupID group = dJointGroupCreate(0);
  dWorldSetGravity(world, 0, 0, -sp->gravity_m_s2);
  /* wheel 20 % and carriage 80 % of the load's mass; a kinematic trolley tows the carriage */
  double mtot = sp->load_N / sp->gravity_m_s2, r = sp->radius_m;
  double z0 = r - 0.001;
  dBodyID trolley = dBodyCreate(world);
  dBodySetKinematic(trolley);
  dBodySetPosition(trolley, x0, 0, z0);
  dBodySetLinearVel(trolley, v, 0, 0);
  dBodyID carriage = dBodyCreate(world);
  dMass m;
  dMassSetBoxTotal(&m, 0.8 * mtot, 0.2, 0.2, 0.2);
  dBodySetMass(carriage, &m);
  dBodySetPosition(carriage, x0, 0, z0);
  dBodySetLinearVel(carriage, v, 0, 0);
  dBodyID wheel = dBodyCreate(world);
  dMassSetCylinderTotal(&m, 0.2 * mtot, 2, r, sp->width_m);
  dBodySetMass(wheel, &m);
  dBodySetPosition(wheel, x0, 0, z0);
  dBodySetLinearVel(wheel, v, 0, 0);
  dBodySetAngularVel(wheel, 0, omega, 0);
  dJointID slider = dJointCreateSlider(world, 0);
  dJointAttach(slider, carriage, trolley);
  dJointSetSliderAxis(slider, 0, 0, 1);
  dJointID hinge = dJointCreateHinge(world, 0);
  dJointAttach(hinge, wheel, carriage);
  dJointSetHingeAnchor(hinge, x0, 0, z0);
  dJointSetHingeAxis(hinge, 0, 1, 0);
  dJointSetHingeParam(hinge, dParamVel, omega);
  dJointSetHingeParam(hinge, dParamFMax, 1e4);
  dJointFeedback hfb, sfb;
  dJointSetFeedback(hinge, &hfb);

  TerraWheelIn in;
  memset(&in, 0, sizeof in);
  in.r_m = r;
  in.b_m = sp->width_m;
  in.nslice = sp->nslice;
  in.grouser_count = sp->grouser_count;
  in.grouser_height_m = sp->grouser_height_m;
  in.gravity_m_s2 = sp->gravity_m_s2;
  in.dt_s = sp->dt_s;
  TerraWheelState st;
  memset(&st, 0, sizeof st);
  st.dir = 1;
  TerraWheelOut wo;
  const double axle[3] = {0, 1, 0};
  long steps = (long)ceil(sp->duration_s / sp->dt_s);
  long settle = (long)(sp->settle_fraction * steps);
  double n = 0, sum_z = 0, sum_dp = 0, sum_t = 0, sum_fz = 0, sum_s = 0;
  int rc = 0;
  for (long i = 0; i < steps; i++) {
    dJointGroupEmpty(group);
    dJointID sj = sim_soil_contact_step(world, group, wheel, axle, hf, &soils->table, &in, &st,
                                        &wo, sp->dt_s, &sfb, NULL);
    dWorldQuickStep(world, sp->dt_s);
    terra_wheel_deform(hf, &soils->table, &in, &st, &wo);
    const dReal *p = dBodyGetPosition(wheel);
    if (!isfinite(p[2]) || p[2] < -r || p[2] > 10 * r) {
      snprintf(err, err_size, "wheel test bed: slip %g: the wheel's state went unstable at "
               "t = %.3f s", slip, (i + 1) * sp->dt_s);
      rc = -1;
      break;
    }
    if (i < settle) continue;
    double f[3];
    sim_soil_contact_force(&wo, sj, &sfb, f);
    /* the motor's torque on the wheel about its axle balances the soil's at steady state */
    double tq = hfb.t1[1];
    sum_z += wo.sinkage_m;
    sum_dp += f[0];
    sum_fz += f[2];
    sum_t += tq;
    sum_s += wo.slip;
    n++;
  }
  if (rc == 0 && n > 0) {
    out->sinkage_m = sum_z / n;
    out->drawbar_pull_N = sum_dp / n;
    out->torque_Nm = sum_t / n;
    out->fz_N = sum_fz / n;
    out->slip_measured = sum_s / n;
  }
  out->warnings = st.warnings;
  out->sim_s = steps * sp->dt_s;
  TerraSteady ss;
  if (terra_wheel_steady(&soils->table.e[0], &in, sp->load_N, slip, 0, &ss) == 0) {
    out->steady_ok = 1;
    out->steady_sinkage_m = ss.sinkage_m;
    out->steady_drawbar_pull_N = ss.drawbar_pull_N;
    out->steady_torque_Nm = ss.torque_Nm;
  }
  if (rc == 0) out->flags = judge(sp, out);
  dJointGroupDestroy(group);
  dWorldDestroy(world);
  dCloseODE();
  terra_hf_free(hf);
  out->wall_s = now_s() - wall0;
  return rc;
}
