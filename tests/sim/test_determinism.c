/* test_determinism.c - the same inputs give byte-identical telemetry, also when another run
 * (another rover, another scenario) ran before in the same process: ODE's process-wide
 * random state is reset at the start of every run. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ensure.h"
#include "testutil.h"

/* the whole telemetry of one run, in memory; *len gets its size */
static char *telemetry(const char *family, const char *scenario, size_t *len) {
  SimRover *rv = tu_rover(family, NULL, 0);
  SimScenario *sc = tu_scenario(scenario, NULL, 0);
  sc->duration_s = 8;
  sc->telemetry_hz = 100;
  char *buf = NULL;
  FILE *f = open_memstream(&buf, len);
  SimRunOptions opt = {f, 0, NULL};
  SimRun *run = tu_run(rv, sc, &opt);
  sim_run_to_end(run);
  sim_run_free(run);
  fclose(f);
  sim_scenario_free(sc);
  sim_rover_free(rv);
  return buf;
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
  free(a);
  free(b);
  free(c);
  free(other);
  return ENSURE_DONE();
}
