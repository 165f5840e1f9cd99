/* test_noalloc.c - no heap allocation inside the step loop.
 * malloc and friends are interposed for the whole process (ODE included) and counted over
 * 1,000 steps after the run is built; telemetry is written to a buffered stream as in the CLI.
 * On soft soil (flat_soft with its soils) both from the start and once the drive has started. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ensure.h"
#include "run_internal.h"
#include "testutil.h"

extern void *__libc_malloc(size_t);
extern void *__libc_calloc(size_t, size_t);
extern void *__libc_realloc(void *, size_t);
extern void __libc_free(void *);

static long g_allocs = 0;

void *malloc(size_t n) {
  g_allocs++;
  return __libc_malloc(n);
}
void *calloc(size_t a, size_t b) {
  g_allocs++;
  return __libc_calloc(a, b);
}
void *realloc(void *p, size_t n) {
  g_allocs++;
  return __libc_realloc(p, n);
}
void free(void *p) { __libc_free(p); }

/* counts the allocations of 1000 steps, after `skip_s` of simulated time stepped first; the
 * scenario's soils (with the built plugins) when it has any */
static void check(const char *family, const char *scenario, double skip_s) {
  SimRover *rv = tu_rover(family, NULL, 0);
  SimScenario *sc = tu_scenario(scenario, NULL, 0);
  sc->duration_s = 100;
  SimSoilSet *soils = tu_soils(sc, 0);
  FILE *f = fopen("/dev/null", "w");
  static char buf[1 << 16];
  setvbuf(f, buf, _IOFBF, sizeof buf);
  SimRunOptions opt = {.telemetry = f, .lock_passive = 0, .soils = soils};
  SimRun *run = tu_run(rv, sc, &opt);
  while (run->t < skip_s && sim_run_step(run) == SIM_RUNNING) {
  }
  ENSURE(sim_run_metrics(run)->outcome == SIM_RUNNING);
  double t0 = run->t;
  long before = g_allocs;
  for (int i = 0; i < 1000; i++) sim_run_step(run);
  long during = g_allocs - before;
  printf("%s on %s: %ld allocations in 1000 steps (t = %.2f to %.2f s%s)\n", family, scenario,
         during, t0, run->t, run->drive_started ? ", driving" : "");
  ENSURE(during == 0);
  ENSURE(sim_run_metrics(run)->outcome == SIM_RUNNING);
  if (soils && !sc->soil_implicit) { /* the steps counted went through the soil contact */
    int in_soil = 0;
    for (int w = 0; w < sim_rover_wheel_count(rv); w++) in_soil += run->wout[w].soil_slices > 0;
    ENSURE(run->drive_started);
    ENSURE(in_soil == sim_rover_wheel_count(rv));
  }
  sim_run_free(run);
  fclose(f);
  sim_soil_set_free(soils);
  sim_scenario_free(sc);
  sim_rover_free(rv);
}

int main(void) {
  check("exomars", "flat_hard", 0);
  check("exomars", "plane_step", 0);
  /* soft soil: from the start (settling into the sand), and once the drive has started (past
   * settle_s and the speed ramp: rolling, slipping, pressing a rut) */
  check("exomars", "flat_soft", 0);
  SimScenario *sc = tu_scenario("flat_soft", NULL, 0);
  double driving_s = sc->settle_s + sc->ramp_s + 0.5;
  sim_scenario_free(sc);
  check("exomars", "flat_soft", driving_s);
  /* relief, stones (the broad phase of their space), mixed soils, a rigid downhill grid:
   * 1000 steps after the drive has started */
  check("exomars", "gaussian_stones", driving_s);
  check("exomars", "plane_stones", driving_s);
  check("exomars", "mixed_soil", driving_s);
  check("exomars", "step_down", driving_s);
  return ENSURE_DONE();
}
