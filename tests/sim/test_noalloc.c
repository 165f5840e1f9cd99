/* test_noalloc.c - no heap allocation inside the step loop.
 * malloc and friends are interposed for the whole process (ODE included) and counted over
 * 1,000 steps after the run is built; telemetry is written to a buffered stream as in the CLI. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ensure.h"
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

static void check(const char *family, const char *scenario) {
  SimRover *rv = tu_rover(family, NULL, 0);
  SimScenario *sc = tu_scenario(scenario, NULL, 0);
  sc->duration_s = 100;
  FILE *f = fopen("/dev/null", "w");
  static char buf[1 << 16];
  setvbuf(f, buf, _IOFBF, sizeof buf);
  SimRunOptions opt = {f, 0, NULL};
  SimRun *run = tu_run(rv, sc, &opt);
  long before = g_allocs;
  for (int i = 0; i < 1000; i++) sim_run_step(run);
  long during = g_allocs - before;
  printf("%s on %s: %ld allocations in 1000 steps (t = %.2f s)\n", family, scenario, during,
         run->t);
  ENSURE(during == 0);
  sim_run_free(run);
  fclose(f);
  sim_scenario_free(sc);
  sim_rover_free(rv);
}

int main(void) {
  check("exomars", "flat_hard");
  check("exomars", "plane_step");
  return ENSURE_DONE();
}
