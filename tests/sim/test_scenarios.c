/* test_scenarios.c - every default scenario runs exomars and rocker_bogie to an outcome other
 * than unstable, with the state finite throughout and no energy made from nothing: at every
 * step the rover's mechanical energy (kinetic, potential, springs) has grown by no more than
 * the work its motors and the drawbar load put in, plus a small allowance for the soft
 * contacts (below). Usage: test_scenarios [ROVER] [SCENARIO...] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ensure.h"
#include "run_internal.h"
#include "testutil.h"

static const char *const k_scenarios[] = {"flat_hard",   "slope_hard",   "plane_step",
                                          "flat_soft",   "slope_soft",   "mixed_soil",
                                          "drawbar_pull", "step_down",   "gaussian_stones",
                                          "plane_stones", "plane_step_soft", "cross_slope_soft", NULL};

static int finite_state(const SimRun *run) {
  for (int i = 0; i < run->nsolid; i++) {
    const dReal *p = dBodyGetPosition(run->solid[i]), *v = dBodyGetLinearVel(run->solid[i]);
    for (int k = 0; k < 3; k++)
      if (!isfinite(p[k]) || !isfinite(v[k])) return 0;
  }
  for (int w = 0; w < run->rv->nwheel; w++)
    if (!isfinite(run->w_fz[w]) || !isfinite(run->w_fx[w]) || !isfinite(run->w_torque[w]))
      return 0;
  return 1;
}

static void check(const char *rover, const char *name) {
  SimScenario *sc = tu_scenario(name, NULL, 0);
  SimRover *rv = tu_rover(rover, NULL, 0);
  SimSoilSet *ss = tu_soils(sc, 0);
  SimRunOptions opt = {.telemetry = NULL, .lock_passive = 0, .soils = ss};
  SimRun *run = tu_run(rv, sc, &opt);
  double e0 = -1, work = 0, work_abs = 0, worst = -1e30, worst_t = 0, last = 0;
  double Mg = rv->mass_kg * run->gmag, r = rv->wheel[0].radius_m;
  int finite = 1;
  SimOutcome o;
  do {
    /* the work of this step: motors on their joints' relative rates, the drawbar load */
    o = sim_run_step(run);
    double h = sc->dt_s, p = sim_run_input_power(run, NULL);
    if (!finite_state(run)) finite = 0;
    double e = sim_run_mech_energy(run);
    if (e0 < -0.5) e0 = e; /* after the first step: the drop onto the ground starts from rest */
    work += p * h;
    work_abs += fabs(p) * h;
    double excess = (e - e0) - work;
    last = excess;
    if (excess > worst) {
      worst = excess;
      worst_t = run->t;
    }
  } while (o == SIM_RUNNING && finite);
  const SimMetrics *m = sim_run_metrics(run);
  /* allowance: the soft contacts hold elastic energy and their ERP correction can release a
   * little when a penetration is corrected: 2 % of M g r (the energy of lifting the rover by
   * 2 % of a wheel radius), plus 3 % of the motors' gross work (the torque is applied over
   * the step with the rate before it, an O(dt) error in the work integral) */
  double allow = 0.02 * Mg * r + 0.03 * work_abs;
  printf("%-12s %-16s %-9s %5.1f s: energy excess at most %+.3f J (at %.2f s; allowance %.3f J); "
         "motor work %.1f J, dissipated %.1f J%s\n", rover, name, sim_outcome_name(m->outcome),
         m->sim_time_s, worst, worst_t, allow, work, -last, finite ? "" : "  NON-FINITE STATE");
  /* how close the instability checks came: the run's worst against each bound */
  const SimHealth *hl = &run->health;
  printf("%29s wheel rate %.2f x no-load (limit %.2f x), joint error %.2f mm (limit %.1f), "
         "contact depth %.2f mm (limit %.1f)\n", "", hl->max_overspeed,
         hl->omega_limit[0] / rv->joint[rv->wheel[0].joint].act_speed_rad_s,
         1e3 * hl->max_joint_error_m, 1e3 * hl->joint_error_m, 1e3 * hl->max_depth_m,
         1e3 * hl->depth_limit_m);
  /* a sound run stays within half of each bound */
  ENSURE(hl->max_joint_error_m < 0.5 * hl->joint_error_m);
  ENSURE(hl->max_depth_m < 0.5 * hl->depth_limit_m);
  ENSURE(finite);
  ENSURE(m->outcome != SIM_UNSTABLE);
  ENSURE(worst <= allow);
  sim_run_free(run);
  sim_soil_set_free(ss);
  sim_rover_free(rv);
  sim_scenario_free(sc);
}

/* an elevation model from a CSV file, on rigid ground: a 0.1 m ridge across the path, end
 * to end through a scenario file that names it relative to itself */
static void dem(void) {
  char dir[] = "/tmp/roverlab-dem-XXXXXX";
  ENSURE(mkdtemp(dir) != NULL);
  char csv[256], json[256];
  snprintf(csv, sizeof csv, "%s/ridge.csv", dir);
  snprintf(json, sizeof json, "%s/ridge.json", dir);
  FILE *f = fopen(csv, "w");
  /* 41 x 21 heights at 0.1 m: 4 m along x, 2 m along y; a ridge of 0.1 m at x = 2 m */
  for (int j = 20; j >= 0; j--)
    for (int i = 0; i <= 40; i++) {
      double x = 0.1 * i, h = 0.1 * exp(-(x - 2) * (x - 2) / (2 * 0.15 * 0.15));
      fprintf(f, "%.5f%s", h, i < 40 ? "," : "\n");
    }
  fclose(f);
  f = fopen(json, "w");
  fprintf(f, "{\"name\": \"ridge\", \"rover\": \"exomars\", \"ground\": {\"type\": \"plane\", "
             "\"friction\": 0.8}, \"terrain\": {\"length_m\": 5, \"width_m\": 2.4, \"cell_m\": 0.02, "
             "\"centre_m\": [1.0, 0], \"relief\": {\"type\": \"dem\", \"file\": \"ridge.csv\", "
             "\"cell_m\": 0.1, \"origin_m\": [-0.5, -1.0]}}, \"drive\": {\"speed_m_s\": 0.05}, "
             "\"duration_s\": 60, \"goal_m\": 2.0}\n");
  fclose(f);
  char err[2048];
  SimScenario *sc = sim_scenario_load(json, NULL, 0, NULL, err, sizeof err);
  ENSURE(sc != NULL);
  if (!sc) {
    fprintf(stderr, "%s\n", err);
    return;
  }
  SimRover *rv = tu_rover("exomars", NULL, 0);
  SimSoilSet *ss = tu_soils(sc, 0);
  SimRunOptions opt = {.telemetry = NULL, .lock_passive = 0, .soils = ss};
  SimRun *run = tu_run(rv, sc, &opt);
  /* the ridge is in the grid: model x = 2 m is world x = 1.5 m */
  double top = terra_hf_height(run->hf, 1.5, 0), side = terra_hf_height(run->hf, 0.5, 0);
  double zmax = 0;
  while (sim_run_step(run) == SIM_RUNNING) {
    const dReal *p = dBodyGetPosition(run->body[rv->wheel[0].body]);
    if (p[2] - rv->wheel[0].radius_m > zmax) zmax = p[2] - rv->wheel[0].radius_m;
  }
  const SimMetrics *m = sim_run_metrics(run);
  printf("elevation model: ridge %.4f m in the grid (flat %.4f m); front wheel rose %.3f m; %s "
         "after %.3f m\n", top, side, zmax, sim_outcome_name(m->outcome), m->distance_m);
  ENSURE_NEAR(top, 0.1, 0.005); /* the grid's bilinear of the model's bilinear */
  ENSURE_NEAR(side, 0.0, 1e-4);
  ENSURE(zmax > 0.08);          /* the wheel went over the ridge */
  ENSURE(m->outcome == SIM_COMPLETED);
  sim_run_free(run);
  sim_soil_set_free(ss);
  sim_rover_free(rv);
  sim_scenario_free(sc);
  remove(csv);
  remove(json);
  rmdir(dir);
}

/* the initial state: a joint turned from nominal, the rover moving from the start */
static void initial(void) {
  char err[2048];
  const char *text =
      "{\"name\": \"init\", \"rover\": \"exomars\", \"ground\": {\"type\": \"plane\", "
      "\"friction\": 0.8}, \"initial\": {\"speed_m_s\": 0.05, \"joints_deg\": {\"side_pivot_l\": "
      "3}}, \"start\": {\"position_m\": [0, 0, 0.06]}, \"drive\": {\"speed_m_s\": 0.05}, "
      "\"settle_s\": 0, \"duration_s\": 5}";
  SimScenario *sc = sim_scenario_load_text("init.json", text, strlen(text), NULL, 0, NULL, err,
                                           sizeof err);
  ENSURE(sc != NULL);
  if (!sc) return;
  SimRover *rv = tu_rover("exomars", NULL, 0);
  SimRun *run = tu_run(rv, sc, NULL);
  int ji = -1;
  for (int i = 0; i < rv->njoint; i++)
    if (strcmp(rv->joint[i].name, "side_pivot_l") == 0) ji = i;
  ENSURE(ji >= 0);
  double a0 = dJointGetHingeAngle(run->joint[ji]) / (M_PI / 180);
  const dReal *v0 = dBodyGetLinearVel(run->body[0]);
  double vx0 = v0[0];
  sim_run_step(run);
  double vx1 = dBodyGetLinearVel(run->body[0])[0];
  printf("initial: side_pivot_l at %.6f deg (set 3), chassis vx %.4f m/s before the first step, "
         "%.4f after it (set 0.05; the rover starts 6 cm up, in the air)\n", a0, vx0, vx1);
  ENSURE_NEAR(a0, 3.0, 1e-6);
  ENSURE_NEAR(vx0, 0.05, 1e-9);
  ENSURE_NEAR(vx1, 0.05, 0.0025); /* 5 %: one step of free flight, the motors hold the speed */
  sim_run_free(run);
  sim_scenario_free(sc);
  /* a joint in the differential's loop cannot turn alone */
  const char *loop =
      "{\"name\": \"loop\", \"rover\": \"rocker_bogie\", \"ground\": {\"type\": \"plane\", "
      "\"friction\": 0.8}, \"initial\": {\"joints_deg\": {\"rocker_pivot_l\": 3}}, "
      "\"drive\": {\"speed_m_s\": 0.05}, \"duration_s\": 5}";
  sc = sim_scenario_load_text("loop.json", loop, strlen(loop), NULL, 0, NULL, err, sizeof err);
  SimRover *rb = tu_rover("rocker_bogie", NULL, 0);
  SimRun *bad = sim_run_create(rb, sc, NULL, err, sizeof err);
  printf("loop: %s\n", bad ? "(created)" : err);
  ENSURE(bad == NULL && strstr(err, "$.initial.joints_deg.rocker_pivot_l") &&
         strstr(err, "closed loop"));
  sim_rover_free(rb);
  sim_scenario_free(sc);
  sim_rover_free(rv);
}

int main(int argc, char **argv) {
  if (argc > 1 && strcmp(argv[1], "initial") == 0) {
    initial();
    return ENSURE_DONE();
  }
  if (argc > 1 && strcmp(argv[1], "dem") == 0) {
    dem();
    return ENSURE_DONE();
  }
  const char *rovers[] = {"exomars", "rocker_bogie", NULL};
  if (argc > 1) rovers[0] = argv[1], rovers[1] = NULL;
  for (int r = 0; rovers[r]; r++) {
    if (argc > 2)
      for (int i = 2; i < argc; i++) check(rovers[r], argv[i]);
    else
      for (int i = 0; k_scenarios[i]; i++) check(rovers[r], k_scenarios[i]);
  }
  return ENSURE_DONE();
}
