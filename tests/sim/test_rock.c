/* test_rock.c - a wheel against a stone, and the contact states of the rover.
 *   stone       a driven wheel on a carriage (free to rise, free to roll forward, on rigid
 *               ground, mu 1) meets a fixed stone from terra's generator: one taller than the
 *               wheel radius stops it (the contact normal passes above the axle, so no
 *               friction of mu 1 can lift the wheel); one lower than half the radius is
 *               climbed. The contact reads "rock" while on it.
 *   states      the rover's contact states over a scripted sequence: dropped from a height
 *               (none, then rolling on landing), landing with a wheel on a stone (rock), and
 *               slipping when the drive torque exceeds mu N r (ice-like ground, mu 0.05).
 *   volume      soil volume is conserved with stones on the soil.
 * Usage: test_rock stone|states|volume */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ensure.h"
#include "run_internal.h"
#include "testutil.h"

/* ---- one wheel against one stone ---------------------------------------------------------- */
typedef struct Bed {
  dWorldID world;
  dJointGroupID group;
  dGeomID plane, wheel_geom, stone_geom;
  dBodyID cart, carriage, wheel;
  dJointID hinge;
  TerraStone stone;
  int on_rock;
} Bed;

static void bed_contacts(Bed *b) {
  dJointGroupEmpty(b->group);
  dContactGeom cg[8];
  b->on_rock = 0;
  for (int which = 0; which < 2; which++) {
    dGeomID other = which ? b->stone_geom : b->plane;
    int n = dCollide(b->wheel_geom, other, 8, cg, sizeof cg[0]);
    for (int k = 0; k < n; k++) {
      dContact c;
      memset(&c, 0, sizeof c);
      c.geom = cg[k];
      c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      c.surface.mu = 1.0;
      c.surface.soft_erp = 0.5;
      c.surface.soft_cfm = 1e-5;
      dJointID j = dJointCreateContact(b->world, b->group, &c);
      dJointAttach(j, b->wheel, 0);
      if (which) b->on_rock = 1;
    }
  }
}

/* returns the wheel's final x; *max_rise the most its centre rose [m], *rock_time the time in
 * contact with the stone [s] */
static double wheel_vs_stone(double stone_h, double *max_rise, double *rock_time) {
  const double r = 0.15, width = 0.1, g = 9.81, dt = 0.002;
  Bed b;
  memset(&b, 0, sizeof b);
  dInitODE2(0);
  b.world = dWorldCreate();
  b.group = dJointGroupCreate(0);
  dWorldSetGravity(b.world, 0, 0, -g);
  dWorldSetQuickStepNumIterations(b.world, 50);
  b.plane = dCreatePlane(0, 0, 0, 1, 0);
  /* the stone: one hull from the generator, centred 0.6 m ahead, flatness for its height */
  TerraStoneSpec sp;
  memset(&sp, 0, sizeof sp);
  sp.count = 1;
  double D = stone_h < 0.1 ? 0.3 : 0.4;
  sp.d_min_m = sp.d_max_m = D;
  sp.exponent = 2.5;
  sp.irregularity = 0;
  sp.flatness = stone_h / D;
  sp.burial = 0;
  sp.x_m[0] = 0.6;
  sp.x_m[1] = 0.6001;
  sp.y_m[0] = -0.0001;
  sp.y_m[1] = 0.0001;
  sp.seed = 7;
  TerraGround flat = terra_ground_default();
  int n = 0;
  char err[256];
  ENSURE(terra_stones_generate(&sp, NULL, &flat, &b.stone, 1, &n, err, sizeof err) == 0 && n == 1);
  printf("stone: height %.3f m (wheel radius %.3f m), diameter %.3f m, %d faces\n",
         b.stone.height_m, r, b.stone.size_m, b.stone.nf);
  b.stone_geom = dCreateConvex(0, &b.stone.plane[0][0], (unsigned)b.stone.nf, &b.stone.v[0][0],
                               (unsigned)b.stone.nv, b.stone.poly);
  dGeomSetPosition(b.stone_geom, b.stone.pos[0], b.stone.pos[1], b.stone.pos[2]);
  /* cart on a world slider along x, carriage on a slider along z on the cart, wheel on a
   * hinge (axis y) on the carriage with a speed motor of ample torque */
  dMass m;
  b.cart = dBodyCreate(b.world);
  dMassSetBoxTotal(&m, 2, 0.1, 0.1, 0.1);
  dBodySetMass(b.cart, &m);
  dBodySetPosition(b.cart, 0, 0, r);
  b.carriage = dBodyCreate(b.world);
  dMassSetBoxTotal(&m, 20, 0.1, 0.1, 0.1);
  dBodySetMass(b.carriage, &m);
  dBodySetPosition(b.carriage, 0, 0, r);
  b.wheel = dBodyCreate(b.world);
  dMassSetCylinderTotal(&m, 5, 2, r, width);
  dBodySetMass(b.wheel, &m);
  dBodySetPosition(b.wheel, 0, 0, r);
  dMatrix3 R;
  dRFromAxisAndAngle(R, 1, 0, 0, M_PI / 2); /* cylinder axis (local z) along y */
  dBodySetRotation(b.wheel, R);
  b.wheel_geom = dCreateCylinder(0, r, width);
  dGeomSetBody(b.wheel_geom, b.wheel);
  dJointID sx = dJointCreateSlider(b.world, 0);
  dJointAttach(sx, b.cart, 0);
  dJointSetSliderAxis(sx, 1, 0, 0);
  dJointID sz = dJointCreateSlider(b.world, 0);
  dJointAttach(sz, b.carriage, b.cart);
  dJointSetSliderAxis(sz, 0, 0, 1);
  b.hinge = dJointCreateHinge(b.world, 0);
  dJointAttach(b.hinge, b.wheel, b.carriage);
  dJointSetHingeAnchor(b.hinge, 0, 0, r);
  dJointSetHingeAxis(b.hinge, 0, 1, 0);
  /* torque: four times what rolling needs at mu 1 for the whole weight, so the wheel is
   * stopped by geometry, not by its motor */
  double W = (2 + 20 + 5) * g;
  dJointSetHingeParam(b.hinge, dParamVel, 0.1 / r);
  dJointSetHingeParam(b.hinge, dParamFMax, 4 * W * r);
  *max_rise = 0;
  *rock_time = 0;
  for (int i = 0; i < (int)(20.0 / dt); i++) {
    bed_contacts(&b);
    dWorldQuickStep(b.world, dt);
    const dReal *p = dBodyGetPosition(b.wheel);
    if (p[2] - r > *max_rise) *max_rise = p[2] - r;
    if (b.on_rock) *rock_time += dt;
  }
  double x = dBodyGetPosition(b.wheel)[0];
  dJointGroupDestroy(b.group);
  dGeomDestroy(b.plane);
  dGeomDestroy(b.wheel_geom);
  dGeomDestroy(b.stone_geom);
  dWorldDestroy(b.world);
  dCloseODE();
  return x;
}

static void stone(void) {
  double rise, t_rock;
  /* taller than the radius: stopped short of the stone's centre */
  double x_tall = wheel_vs_stone(0.20, &rise, &t_rock);
  printf("tall stone: wheel at x %.3f m after 20 s, rose %.3f m, %.1f s on the rock\n", x_tall,
         rise, t_rock);
  ENSURE(x_tall < 0.6);          /* it did not pass the stone's centre */
  ENSURE(rise < 0.5 * 0.20);     /* nor climb half of it */
  ENSURE(t_rock > 1.0);          /* it pushed against it */
  /* lower than half the radius: climbed and passed */
  double x_low = wheel_vs_stone(0.06, &rise, &t_rock);
  printf("low stone: wheel at x %.3f m after 20 s, rose %.3f m, %.1f s on the rock\n", x_low,
         rise, t_rock);
  ENSURE(x_low > 0.6 + 0.3);     /* past the stone */
  ENSURE(rise > 0.8 * 0.06);     /* over its top */
  ENSURE(t_rock > 0.1);
}

/* ---- scripted contact states of the rover ------------------------------------------------- */
static int state_seen(const SimRun *run, int w, int state) { return run->w_contact[w] == state; }

static void states(void) {
  /* 1. dropped from 5 cm: in the air first, then rolling on landing */
  {
    SimScenario *sc = tu_scenario("flat_hard", NULL, 0);
    sc->start[2] = 0.05;
    sc->duration_s = 4;
    SimRover *rv = tu_rover("exomars", NULL, 0);
    SimRun *run = tu_run(rv, sc, NULL);
    int none_first = 0, landed = 0;
    for (int i = 0; i < 400 && sim_run_step(run) == SIM_RUNNING; i++) {
      if (i == 2) none_first = state_seen(run, 0, SIM_CONTACT_NONE);
      if (state_seen(run, 0, SIM_CONTACT_ROLLING)) landed = 1;
    }
    const SimMetrics *m = sim_run_metrics(run);
    printf("drop: in the air at first %d, landed rolling %d, none->rolling transitions %ld\n",
           none_first, landed, m->contact_transitions[SIM_CONTACT_NONE][SIM_CONTACT_ROLLING]);
    ENSURE(none_first && landed);
    ENSURE(m->contact_transitions[SIM_CONTACT_NONE][SIM_CONTACT_ROLLING] >= rv->nwheel);
    sim_run_free(run);
    sim_rover_free(rv);
    sim_scenario_free(sc);
  }
  /* 2. landing with the front-left wheel on a stone under it */
  {
    SimScenario *sc = tu_scenario("plane_stones", NULL, 0);
    SimRover *rv = tu_rover("exomars", NULL, 0);
    const double *wc = rv->body[rv->wheel[0].body].com;
    sc->start[2] = 0.15;
    sc->duration_s = 3;
    sc->stones.count = 1;
    sc->stones.density_per_m2 = 0;
    sc->stones.d_min_m = sc->stones.d_max_m = 0.2;
    sc->stones.flatness = 0.4;
    sc->stones.x_m[0] = wc[0];
    sc->stones.x_m[1] = wc[0] + 1e-4;
    sc->stones.y_m[0] = wc[1];
    sc->stones.y_m[1] = wc[1] + 1e-4;
    memset(sc->stones.keep_out, 0, sizeof sc->stones.keep_out);
    SimRun *run = tu_run(rv, sc, NULL);
    int rock = 0, others_rolling = 0;
    while (sim_run_step(run) == SIM_RUNNING) {
      if (state_seen(run, 0, SIM_CONTACT_ROCK)) rock = 1;
      if (state_seen(run, 5, SIM_CONTACT_ROLLING)) others_rolling = 1;
    }
    const SimMetrics *m = sim_run_metrics(run);
    printf("stone landing: wheel %s on rock %d, wheel %s rolling %d, none->rock %ld\n",
           rv->wheel[0].name, rock, rv->wheel[5].name, others_rolling,
           m->contact_transitions[SIM_CONTACT_NONE][SIM_CONTACT_ROCK]);
    ENSURE(rock && others_rolling);
    ENSURE(m->contact_transitions[SIM_CONTACT_NONE][SIM_CONTACT_ROCK] >= 1);
    sim_run_free(run);
    sim_rover_free(rv);
    sim_scenario_free(sc);
  }
  /* 3. slip: on mu 0.05 the motors' torque soon exceeds mu N r */
  {
    SimOverride o[2] = {{"mu", 0.05}, {"speed", 0.05}};
    SimScenario *sc = tu_scenario("flat_hard", o, 2);
    sc->duration_s = 6;
    sc->ramp_s = 0.1;
    SimRover *rv = tu_rover("exomars", NULL, 0);
    SimRun *run = tu_run(rv, sc, NULL);
    int slipped = 0;
    double worst = 0;
    while (sim_run_step(run) == SIM_RUNNING)
      for (int w = 0; w < rv->nwheel; w++) {
        if (state_seen(run, w, SIM_CONTACT_SLIPPING)) slipped = 1;
        double ratio = fabs(run->w_torque[w]) / (0.05 * run->w_fz[w] * rv->wheel[w].radius_m);
        if (run->w_fz[w] > 1 && ratio > worst) worst = ratio;
      }
    const SimMetrics *m = sim_run_metrics(run);
    printf("ice: slipping seen %d, largest torque / (mu N r) %.2f, rolling->slipping %ld\n",
           slipped, worst, m->contact_transitions[SIM_CONTACT_ROLLING][SIM_CONTACT_SLIPPING]);
    ENSURE(slipped);
    ENSURE(worst > 1.0);
    ENSURE(m->contact_transitions[SIM_CONTACT_ROLLING][SIM_CONTACT_SLIPPING] >= 1);
    sim_run_free(run);
    sim_rover_free(rv);
    sim_scenario_free(sc);
  }
}

/* ---- soil volume with stones on the soil -------------------------------------------------- */
static void volume(void) {
  SimScenario *sc = tu_scenario("flat_soft", NULL, 0);
  sc->duration_s = 20;
  SimScenario *st = tu_scenario("plane_stones", NULL, 0);
  sc->has_stones = 1;
  sc->stones = st->stones;
  sc->stone_mu = st->stone_mu;
  /* small stones in the left wheels' track, just ahead of the front one: they reach them in
   * 20 s and climb them */
  SimRover *rv = tu_rover("exomars", NULL, 0);
  const double *wc = rv->body[rv->wheel[0].body].com;
  sc->stones.x_m[0] = wc[0] + 0.1;
  sc->stones.x_m[1] = wc[0] + 0.45;
  sc->stones.y_m[0] = wc[1] - 0.03;
  sc->stones.y_m[1] = wc[1] + 0.03;
  sc->stones.count = 3;
  sc->stones.density_per_m2 = 0;
  memset(sc->stones.keep_out, 0, sizeof sc->stones.keep_out);
  sc->stones.d_min_m = 0.06;
  sc->stones.d_max_m = 0.1;
  sc->stones.gap_m = 0.01;
  SimSoilSet *ss = tu_soils(sc, 0);
  SimRunOptions opt = {.telemetry = NULL, .lock_passive = 0, .soils = ss};
  SimRun *run = tu_run(rv, sc, &opt);
  double v0 = terra_hf_volume(run->hf);
  long rock_steps = 0;
  while (sim_run_step(run) == SIM_RUNNING)
    for (int w = 0; w < rv->nwheel; w++) rock_steps += run->w_contact[w] == SIM_CONTACT_ROCK;
  double v1 = terra_hf_volume(run->hf), moved = run->hf->moved_m3;
  printf("soil with %d stones: volume change %.3e m^3 for %.3e m^3 displaced, %ld wheel-steps "
         "on a stone, outcome %s\n", run->nstone, v1 - v0, moved, rock_steps,
         sim_outcome_name(sim_run_metrics(run)->outcome));
  ENSURE(run->nstone > 0);
  ENSURE(rock_steps > 0);
  ENSURE(moved > 1e-4);
  ENSURE(fabs(v1 - v0) <= 0.02 * moved); /* the 2 % */
  ENSURE(sim_run_metrics(run)->outcome != SIM_UNSTABLE);
  sim_run_free(run);
  sim_soil_set_free(ss);
  sim_rover_free(rv);
  sim_scenario_free(st);
  sim_scenario_free(sc);
}

int main(int argc, char **argv) {
  const char *c = argc > 1 ? argv[1] : "";
  if (strcmp(c, "stone") == 0) stone();
  else if (strcmp(c, "states") == 0) states();
  else if (strcmp(c, "volume") == 0) volume();
  else {
    fprintf(stderr, "usage: test_rock stone|states|volume\n");
    return 2;
  }
  return ENSURE_DONE();
}
