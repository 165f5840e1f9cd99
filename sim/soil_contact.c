/* soil_contact.c - terra's wheel forces in the ODE step. */
#include "soil_contact.h"

#include <math.h>
#include <string.h>

/* share of critical damping in the soil support (plastic flow dissipates what the Bekker
 * curve, an elastic law in the step, would not) */
#define SOIL_DAMPING_RATIO 0.5
/* the largest share of the soil's lateral strength applied as an explicit preload */
#define LATERAL_PRELOAD_SHARE 0.9

/* the share of the lateral soil force applied explicitly (below) [N] */
static double lateral_preload(const TerraWheelOut *out) {
  double cap = LATERAL_PRELOAD_SHARE * out->lat_cap_N;
  return out->lat_N > cap ? cap : (out->lat_N < -cap ? -cap : out->lat_N);
}

void sim_soil_contact_wheel_state(dBodyID body, const double axle[3], TerraWheelIn *in) {
  const dReal *p = dBodyGetPosition(body), *v = dBodyGetLinearVel(body);
  const dReal *w = dBodyGetAngularVel(body);
  for (int k = 0; k < 3; k++) {
    in->c[k] = p[k];
    in->v[k] = v[k];
    in->axle[k] = axle[k];
  }
  in->omega = w[0] * axle[0] + w[1] * axle[1] + w[2] * axle[2];
}

dJointID sim_soil_contact_apply(dWorldID world, dJointGroupID group, dBodyID body,
                                const TerraWheelOut *out, double step_s, double gravity,
                                dJointFeedback *fb, dContact *spec) {
  if (!out->soil_slices) return 0;
  dBodyAddForce(body, out->f_centre[0], out->f_centre[1], out->f_centre[2]);
  double lp = lateral_preload(out);
  dBodyAddForceAtPos(body, lp * out->a[0], lp * out->a[1], lp * out->a[2], out->point[0],
                     out->point[1], out->point[2]);
  /* ODE's friction row with slip CFM enforces v_cp = motion - slip * F for the contact point
   * velocity along the direction, so F = (motion - v_cp) / slip. With v_cp = -u along d and
   * v.a along a, slip = 1/c and motion = F0/c - u0 (shear), F0/c + v0 (lateral) reproduce
   * the linearised forces; the box bounds +-cap are the soil's shear strength.
   * The normal row is a soft contact: stiffness k and damping cn as ERP/CFM, with the depth
   * that makes its force the soil's support now, k depth = fz. The solver then treats the
   * support implicitly and lets the wheel lift off (the force stays >= 0). */
  double h = step_s, k = out->normal_k;
  /* damping: a share of the critical value for the mass the support carries */
  double m = out->fz_N > 0 && gravity > 0 ? out->fz_N / gravity : 1.0;
  double cn = 2.0 * SOIL_DAMPING_RATIO * sqrt(k * m);
  dContact c;
  memset(&c, 0, sizeof c);
  c.surface.mode = dContactFDir1 | dContactMu2 | dContactSlip1 | dContactSlip2 |
                   dContactMotion1 | dContactMotion2 | dContactSoftCFM | dContactSoftERP;
  c.surface.mu = out->shear_cap_N;
  /* the lateral force at the current state goes on as an explicit force at the rim; the
   * row adds only its change with the lateral speed. QuickStep starts every row from zero,
   * and a stiff row between light wheels and a heavy chassis converges slowly: with the
   * whole force in the row, 20 iterations left a rover crossing a 10 deg slope drifting
   * 18.5 deg downhill against 12.8 deg at a quarter of the step (100 iterations: 12.3).
   * The explicit share is held to 0.9 of the soil's strength, the row takes the rest */
  double lat0 = lateral_preload(out);
  c.surface.mu2 = out->lat_cap_N - fabs(lat0);
  c.surface.slip1 = 1.0 / out->shear_c;
  c.surface.slip2 = 1.0 / out->lat_c;
  c.surface.motion1 = out->shear_N / out->shear_c - out->shear_u0;
  c.surface.motion2 = (out->lat_N - lat0) / out->lat_c + out->lat_v0;
  c.surface.soft_erp = h * k / (h * k + cn);
  c.surface.soft_cfm = 1.0 / (h * k + cn);
  c.geom.depth = (out->fz_N > 0 ? out->fz_N / k : 0) + dWorldGetContactSurfaceLayer(world);
  for (int q = 0; q < 3; q++) {
    c.geom.pos[q] = out->point[q];
    c.geom.normal[q] = out->n[q];
    c.fdir1[q] = out->d[q];
  }
  if (spec) *spec = c;
  dJointID j = dJointCreateContact(world, group, &c);
  dJointAttach(j, body, 0);
  dJointSetFeedback(j, fb);
  return j;
}

void sim_soil_contact_force(const TerraWheelOut *out, dJointID joint, const dJointFeedback *fb,
                            double f[3]) {
  double lp = out->soil_slices ? lateral_preload(out) : 0;
  for (int k = 0; k < 3; k++) f[k] = out->soil_slices ? out->f_centre[k] + lp * out->a[k] : 0;
  if (joint)
    for (int k = 0; k < 3; k++) f[k] += fb->f1[k];
}

dJointID sim_soil_contact_step(dWorldID world, dJointGroupID group, dBodyID body,
                               const double axle[3], const TerraHeightfield *hf,
                               const TerraSoilTable *table, TerraWheelIn *in,
                               TerraWheelState *st, TerraWheelOut *out, double step_s,
                               dJointFeedback *fb, dContact *spec) {
  sim_soil_contact_wheel_state(body, axle, in);
  terra_wheel_soil(hf, table, in, st, out);
  return sim_soil_contact_apply(world, group, body, out, step_s, in->gravity_m_s2, fb, spec);
}

dWorldID sim_ode_world_create(int quickstep_iterations) {
  dInitODE2(0);
  dAllocateODEDataForThread(dAllocateMaskAll);
  dRandSetSeed(0);
  dWorldID world = dWorldCreate();
  dWorldSetQuickStepNumIterations(world, quickstep_iterations);
  dWorldSetERP(world, 0.2);
  dWorldSetCFM(world, 1e-9);
  dWorldSetContactSurfaceLayer(world, 1e-4);
  dWorldSetAutoDisableFlag(world, 0);
  return world;
}
