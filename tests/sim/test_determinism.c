/* test_determinism.c - the same inputs give byte-identical telemetry, also when another run
 * (another rover, another scenario) ran before in the same process: ODE's process-wide
 * random state is reset at the start of every run. Also on soft soil (flat_soft with its
 * soils): the deformed terrain and the wheels' soil state belong to the run. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ensure.h"
#include "testutil.h"

/* the whole telemetry of a run of `duration_s`, in memory; *len gets its size. A soft-soil
 * scenario runs with its soils (loaded afresh, with the built plugins). */
static char *telemetry_for(const char *family, const char *scenario, double duration_s,
                           size_t *len) {
  SimRover *rv = tu_rover(family, NULL, 0);
  SimScenario *sc = tu_scenario(scenario, NULL, 0);
  tu_set(sc, SIM_SCENARIO_DURATION, duration_s);
  tu_set(sc, SIM_SCENARIO_TELEMETRY_HZ, 100);
  SimSoilSet *soils = tu_soils(sc, 0);
  char *buf = NULL;
  FILE *f = open_memstream(&buf, len);
  SimRunOptions opt = {.telemetry = f, .lock_passive = 0, .soils = soils};
  SimRun *run = tu_run(rv, sc, &opt);
  sim_run_to_end(run);
  sim_run_free(run);
  fclose(f);
  sim_soil_set_free(soils);
  sim_scenario_free(sc);
  sim_rover_free(rv);
  return buf;
}

static char *telemetry(const char *family, const char *scenario, size_t *len) {
  return telemetry_for(family, scenario, 8, len);
}

int main(void) {
  size_t n1, n2, n3;
  char *a = telemetry("exomars", "slope_hard", &n1);
  char *b = telemetry("exomars", "slope_hard", &n2);
  char *other = telemetry("exomars", "plane_step", &n3);
  size_t n4;
  char *c = telemetry("exomars", "slope_hard", &n4);
  printf("telemetry: %zu, %zu, %zu bytes (another run between: %zu bytes)\n", n1, n2, n4, n3);
  ENSURE(n1 > 1000);
  ENSURE(n1 == n2 && memcmp(a, b, n1) == 0);
  ENSURE(n1 == n4 && memcmp(a, c, n1) == 0);

  /* soft soil: the deformable terrain, the soil contact and its per-wheel state start afresh
   * in every run (exomars on flat_soft, 6 s: settling, the ramp and rolling in the sand) */
  size_t s1, s2;
  char *sa = telemetry_for("exomars", "flat_soft", 6, &s1);
  char *sb = telemetry_for("exomars", "flat_soft", 6, &s2);
  printf("soft-soil telemetry: %zu, %zu bytes\n", s1, s2);
  ENSURE(s1 > 1000);
  ENSURE(s1 == s2 && memcmp(sa, sb, s1) == 0);
  free(sa);
  free(sb);
  /* relief and stones (generated from their seeds, met through the stones' broad phase):
   * gaussian_stones, 12 s, twice */
  sa = telemetry_for("exomars", "gaussian_stones", 12, &s1);
  sb = telemetry_for("exomars", "gaussian_stones", 12, &s2);
  printf("gaussian_stones telemetry: %zu, %zu bytes\n", s1, s2);
  ENSURE(s1 > 1000);
  ENSURE(s1 == s2 && memcmp(sa, sb, s1) == 0);
  free(sa);
  free(sb);
  free(a);
  free(b);
  free(c);
  free(other);
  return ENSURE_DONE();
}
