/* test_wheel_modes.c - the wheels' inverse effective mass in the rover's joints
 * (sim_rover_wheel_mode) against closed forms. A wheel of mass m on the x axis at the origin,
 * a carrier of mass M with its CoM at (L, 0, 0); pushed at the wheel's centre, the two move as
 * one body of mass m + M whose CoM is at X = M L / (m + M): along x the push passes through it
 * (1 / (m + M)), along z it turns the pair about y, along y about z, each with the pair's
 * inertia about its CoM, in which the wheel's own inertia counts only about the axes the
 * joint locks:
 *   D_zz = 1 / (m + M) + X^2 / I_y,   D_yy = 1 / (m + M) + X^2 / I_z,
 *   I_y = I_c,yy + M (L - X)^2 + m X^2 (+ the wheel's I_yy unless the joint leaves y free). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ensure.h"
#include "run_internal.h"

typedef struct Pair {
  double m, M, L;
  double wheel_I[3]; /* the wheel's xx yy zz about its CoM [kg m^2] */
  double carrier_I[3];
} Pair;

static SimRover *pair_rover(const Pair *p, SimJointType type, SimActuatorType act, int hinges) {
  SimRover *rv = calloc(1, sizeof *rv);
  rv->nbody = 2;
  rv->body[0].mass_kg = p->M;
  rv->body[0].com[0] = p->L;
  rv->body[1].mass_kg = p->m;
  for (int q = 0; q < 3; q++) {
    rv->body[0].inertia[q] = p->carrier_I[q];
    rv->body[1].inertia[q] = p->wheel_I[q];
  }
  rv->njoint = hinges;
  for (int j = 0; j < hinges; j++) {
    SimJoint *jt = &rv->joint[j];
    jt->type = type;
    jt->act = act;
    jt->parent = 0;
    jt->child = 1;
    jt->axis[1] = 1;
    /* a second hinge on the same axis (a loop: its rows repeat the first's) */
    jt->anchor[1] = j == 0 ? 0 : 0.1 * j;
  }
  rv->nwheel = 1;
  rv->wheel[0].body = 1;
  rv->wheel[0].joint = hinges == 1 ? 0 : -1; /* the push at the wheel's CoM either way */
  strcpy(rv->wheel[0].name, "w");
  return rv;
}

/* the largest of D_xx, D_yy, D_zz (D is diagonal here: every mass on the x axis) */
static double expected(const Pair *p, int y_free, int z_free) {
  double mt = p->m + p->M, X = p->M * p->L / mt;
  double base = p->M * (p->L - X) * (p->L - X) + p->m * X * X;
  double Iy = p->carrier_I[1] + base + (y_free ? 0 : p->wheel_I[1]);
  double Iz = p->carrier_I[2] + base + (z_free ? 0 : p->wheel_I[2]);
  double dzz = 1 / mt + X * X / Iy, dyy = 1 / mt + X * X / Iz;
  return fmax(1 / mt, fmax(dzz, dyy));
}

static void check(const char *what, const Pair *p, SimJointType type, SimActuatorType act,
                  int hinges, int y_free, int z_free) {
  SimRover *rv = pair_rover(p, type, act, hinges);
  int w = -1;
  double got = sim_rover_wheel_mode(rv, &w), want = expected(p, y_free, z_free);
  printf("%-34s %.9g 1/kg (closed form %.9g)\n", what, got, want);
  /* double precision through a Cholesky or eigen solve of 5 to 12 rows: 1e-9 relative */
  ENSURE_NEAR(got, want, 1e-9 * want);
  ENSURE(w == 0);
  free(rv);
}

int main(void) {
  /* a free wheel: 1 / m */
  {
    Pair p = {2.0, 0, 0, {0.02, 0.03, 0.02}, {0}};
    SimRover *rv = calloc(1, sizeof *rv);
    rv->nbody = 1;
    rv->body[0].mass_kg = p.m;
    for (int q = 0; q < 3; q++) rv->body[0].inertia[q] = p.wheel_I[q];
    rv->nwheel = 1;
    rv->wheel[0].joint = -1;
    double got = sim_rover_wheel_mode(rv, NULL);
    printf("%-34s %.9g 1/kg (closed form %.9g)\n", "free wheel", got, 1 / p.m);
    ENSURE_NEAR(got, 1 / p.m, 1e-12);
    free(rv);
  }
  /* a light carrier about y, the wheel's axle: a push along z turns the pair about y, where
   * the wheel's own 5 kg m^2 about its axle does not count on a hinge; it does when welded */
  Pair py = {2.0, 10.0, 0.5, {0.5, 5.0, 0.5}, {4.0, 0.05, 4.0}};
  check("hinge, push along z", &py, SIM_JOINT_HINGE, SIM_ACT_NONE, 1, 1, 0);
  check("fixed joint, push along z", &py, SIM_JOINT_FIXED, SIM_ACT_NONE, 1, 0, 0);
  check("position-held hinge (as fixed)", &py, SIM_JOINT_HINGE, SIM_ACT_POSITION, 1, 0, 0);
  check("speed-driven hinge (axle free)", &py, SIM_JOINT_HINGE, SIM_ACT_SPEED, 1, 1, 0);
  check("two hinges on one axis (a loop)", &py, SIM_JOINT_HINGE, SIM_ACT_NONE, 2, 1, 0);
  /* a light carrier about z: a push along y turns the pair about z, where the wheel's own
   * inertia counts unless a ball joint leaves it free */
  Pair pz = {2.0, 10.0, 0.5, {0.5, 0.5, 5.0}, {4.0, 4.0, 0.05}};
  check("hinge, push along y", &pz, SIM_JOINT_HINGE, SIM_ACT_NONE, 1, 1, 0);
  check("ball joint, push along y", &pz, SIM_JOINT_BALL, SIM_ACT_NONE, 1, 1, 1);
  return ENSURE_DONE();
}
