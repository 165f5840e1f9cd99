/* test_scenario_set.c - the scenario's numbers through sim_scenario_get / sim_scenario_set: a
 * value the file could hold is taken, one it could not is refused with its message and the
 * scenario unchanged. */
#include <math.h>
#include <string.h>

#include "ensure.h"
#include "testutil.h"

int main(void) {
  char err[512];
  SimScenario *sc = tu_scenario("flat_hard", NULL, 0);
  double settle = sim_scenario_get(sc, SIM_SCENARIO_SETTLE);
  double dur = sim_scenario_get(sc, SIM_SCENARIO_DURATION);
  ENSURE(settle > 0 && dur > settle);
  ENSURE(strcmp(sim_scenario_name(sc), "flat_hard") == 0);
  ENSURE(sim_scenario_soil(sc)[0] == 0); /* rigid ground */
  ENSURE(sim_scenario_variant(sc) == 0);

  ENSURE(sim_scenario_set(sc, SIM_SCENARIO_DURATION, 30, err, sizeof err) == 0);
  ENSURE_NEAR(sim_scenario_get(sc, SIM_SCENARIO_DURATION), 30, 0);
  ENSURE(sim_scenario_set(sc, SIM_SCENARIO_DURATION, settle, err, sizeof err) == -1);
  ENSURE(strstr(err, "duration_s") && strstr(err, "expected more than settle_s"));
  ENSURE_NEAR(sim_scenario_get(sc, SIM_SCENARIO_DURATION), 30, 0);
  ENSURE(sim_scenario_set(sc, SIM_SCENARIO_DURATION, 1e9, err, sizeof err) == -1);
  ENSURE(sim_scenario_set(sc, SIM_SCENARIO_SETTLE, 30, err, sizeof err) == -1);
  ENSURE(strstr(err, "expected less than duration_s") != NULL);
  ENSURE(sim_scenario_set(sc, SIM_SCENARIO_SETTLE, 0, err, sizeof err) == 0);
  ENSURE(sim_scenario_set(sc, SIM_SCENARIO_DT, 0.06, err, sizeof err) == -1);
  ENSURE(strstr(err, "at most 0.05 s") != NULL);
  ENSURE(sim_scenario_set(sc, SIM_SCENARIO_DT, 0.002, err, sizeof err) == 0);
  ENSURE(sim_scenario_set(sc, SIM_SCENARIO_SPEED, -0.1, err, sizeof err) == -1);
  ENSURE(sim_scenario_set(sc, SIM_SCENARIO_SPEED, NAN, err, sizeof err) == -1);
  ENSURE(sim_scenario_set(sc, SIM_SCENARIO_SPEED, 0, err, sizeof err) == 0);
  ENSURE(sim_scenario_set(sc, SIM_SCENARIO_GOAL, 1.5, err, sizeof err) == 0);
  ENSURE(sim_scenario_set(sc, SIM_SCENARIO_TELEMETRY_HZ, 0, err, sizeof err) == -1);
  ENSURE(sim_scenario_set(sc, SIM_SCENARIO_MAX_WALL, 10, err, sizeof err) == 0);
  ENSURE(sim_scenario_set(sc, (SimScenarioKey)99, 1, err, sizeof err) == -1);
  ENSURE(isnan(sim_scenario_get(sc, (SimScenarioKey)99)));
  ENSURE_NEAR(sim_scenario_get(sc, SIM_SCENARIO_DT), 0.002, 0);
  ENSURE_NEAR(sim_scenario_get(sc, SIM_SCENARIO_GOAL), 1.5, 0);
  sim_scenario_free(sc);
  return ENSURE_DONE();
}
