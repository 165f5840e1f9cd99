/* consumer.c - a user's program built against an installed roverlab: only the public header
 * and the library found through pkg-config.
 *
 *   consumer SCENARIO.json ROVER.json
 *   consumer --soft ASSETS_DIR
 *
 * loads both, runs the scenario for 3 s of simulated time and prints the outcome and the
 * rover's mass; exits 0 when the run ends without being unstable, 1 otherwise, 2 on bad
 * input. With --soft: the case flat_soft by name from the installed assets through the case
 * assembly, its soil models (bekker_wong) found by the library itself in the folder installed
 * beside it, no plugin folder given; prints the sinkage. */
#include <roverlab/sim.h>

#include <stdio.h>

static int soft(const char *assets) {
  char err[2048];
  SimCaseDef d = {0};
  d.scenario = "flat_soft";
  d.assets_dir = assets;
  d.speed_m_s = -1;
  d.duration_s = 3;
  SimCase c;
  if (sim_case_load(&d, &c, err, sizeof err)) {
    fprintf(stderr, "consumer: %s\n", err);
    return 2;
  }
  SimRunOptions opt = {.soils = c.soils};
  SimRun *run = sim_run_create(c.rover, c.scenario, &opt, err, sizeof err);
  if (!run) {
    fprintf(stderr, "consumer: %s\n", err);
    sim_case_free(&c);
    return 1;
  }
  SimOutcome o = sim_run_to_end(run);
  printf("soft outcome %s, max sinkage %.5f m\n", sim_outcome_name(o),
         sim_run_metrics(run)->max_sinkage_m);
  for (int i = 0; i < sim_soil_set_count(c.soils); i++)
    printf("soil %s: model %s%s\n", sim_soil_set_name(c.soils, i), sim_soil_set_model(c.soils, i),
           sim_soil_set_rigid(c.soils, i) ? " (rigid)" : "");
  int rc = (o == SIM_UNSTABLE || o == SIM_RUNNING) ? 1 : 0;
  sim_run_free(run);
  sim_case_free(&c);
  return rc;
}

int main(int argc, char **argv) {
  if (argc == 3 && argv[1][0] == '-' && argv[1][1] == '-') return soft(argv[2]);
  if (argc != 3) {
    fprintf(stderr, "usage: %s SCENARIO.json ROVER.json\n", argv[0]);
    return 2;
  }
  char err[2048];
  SimScenario *sc = sim_scenario_load(argv[1], NULL, 0, NULL, err, sizeof err);
  if (!sc) {
    fprintf(stderr, "consumer: %s\n", err);
    return 2;
  }
  SimRover *rv = sim_rover_load(argv[2], NULL, 0, err, sizeof err);
  if (!rv) {
    fprintf(stderr, "consumer: %s\n", err);
    sim_scenario_free(sc);
    return 2;
  }
  /* keep the test short; the scenario's settle_s is 2 s */
  if (sim_scenario_get(sc, SIM_SCENARIO_SETTLE) >= 3 &&
      sim_scenario_set(sc, SIM_SCENARIO_SETTLE, 1.5, err, sizeof err)) {
    fprintf(stderr, "consumer: %s\n", err);
    return 2;
  }
  if (sim_scenario_set(sc, SIM_SCENARIO_DURATION, 3, err, sizeof err)) {
    fprintf(stderr, "consumer: %s\n", err);
    return 2;
  }
  SimRun *run = sim_run_create(rv, sc, NULL, err, sizeof err);
  if (!run) {
    fprintf(stderr, "consumer: %s\n", err);
    sim_rover_free(rv);
    sim_scenario_free(sc);
    return 1;
  }
  SimOutcome o = sim_run_to_end(run);
  const SimMetrics *m = sim_run_metrics(run);
  printf("rover %s, %d wheels, %d parts\n", sim_rover_family(rv), sim_rover_wheel_count(rv),
         sim_rover_part_count(rv));
  printf("outcome %s (%s) after %.3f s\n", sim_outcome_name(o), m->reason, sim_run_time(run));
  printf("mass %.3f kg\n", sim_rover_mass(rv));
  printf("distance %.4f m, avg power %.4f W\n", m->distance_m, m->avg_power_W);
  int rc = (o == SIM_UNSTABLE || o == SIM_RUNNING) ? 1 : 0;
  sim_run_free(run);
  sim_rover_free(rv);
  sim_scenario_free(sc);
  return rc;
}
