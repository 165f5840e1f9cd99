/* consumer.c - a user's program built against an installed roverlab: only the public header
 * and the library found through pkg-config.
 *
 *   consumer SCENARIO.json ROVER.json
 *
 * loads both, runs the scenario for 3 s of simulated time and prints the outcome and the
 * rover's mass; exits 0 when the run ends without being unstable, 1 otherwise, 2 on bad
 * input. */
#include <roverlab/sim.h>

#include <stdio.h>

int main(int argc, char **argv) {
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
  sc->duration_s = 3; /* keep the test short; the scenario's settle_s is 2 s */
  if (sc->settle_s >= sc->duration_s) sc->settle_s = 0.5 * sc->duration_s;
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
