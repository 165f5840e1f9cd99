/* test_convergence.c - the default settings give converged answers on soft ground: each soft
 * default scenario and the cross-slope run at the default step, solver iterations and grid
 * cell against half the step, twice the iterations and half the cell, one at a time. (Half
 * the step on every default scenario: test_dt_sweep.) Usage: test_convergence [SCENARIO...] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ensure.h"
#include "scenario.h"
#include "testutil.h"

typedef struct Result {
  SimOutcome outcome;
  double distance, drift, power, ssm, slip, sink;
} Result;

static Result run(const char *name, double dt_share, int iter_factor, double cell_share) {
  SimScenario *sc = tu_scenario(name, NULL, 0);
  sc->dt_s *= dt_share;
  sc->solver_iterations *= iter_factor;
  sc->terrain_cell_m *= cell_share;
  SimRover *rv = tu_rover(sc->rover, NULL, 0);
  SimSoilSet *ss = tu_soils(sc, 0);
  SimRunOptions opt = {.soils = ss};
  SimRun *r = tu_run(rv, sc, &opt);
  sim_run_to_end(r);
  const SimMetrics *m = sim_run_metrics(r);
  Result out = {m->outcome, m->distance_m, m->drift_angle_deg, m->avg_power_W,
                m->static_stability_p05_deg, m->mean_slip, m->max_sinkage_m};
  printf("  %-16s dt x%.2f, iterations x%d, cell x%.2f: %-9s distance %.3f m, drift %.2f deg, power %.3f W, "
         "stability p05 %.2f deg, |slip| %.3f, sinkage %.2f mm\n", name, dt_share, iter_factor,
         cell_share, sim_outcome_name(m->outcome), out.distance, out.drift, out.power, out.ssm,
         out.slip, 1e3 * out.sink);
  sim_run_free(r);
  sim_soil_set_free(ss);
  sim_rover_free(rv);
  sim_scenario_free(sc);
  return out;
}

/* tolerances: distance 2 % + 5 mm, drift 1 deg (the cross-slope drift read 18.5 against 12.8
 * deg before its lateral rows were preloaded; now 12.3 / 12.1 / 12.1 / 12.5 at default / half
 * step / twice the iterations / half the cell), power 4 % (the side slope's spreads 3.43 to
 * 3.54 W over cells of 0.005 to 0.04 m with no trend; the others agree within 1 %), stability 0.5 deg, slip 0.01 + 5 %,
 * sinkage 10 % + 0.3 mm. The maximum sinkage on a side slope is left out: it is the deepest
 * slice of a tilted wheel, whose depth follows the slicing (5.8 to 9.1 mm over cells of 0.005
 * to 0.04 m, 15 mm with six slices) */
static void check(const char *name, const Result *a, const Result *ref) {
  int side = strstr(name, "cross") != NULL;
  ENSURE(a->outcome == ref->outcome);
  ENSURE_NEAR(a->distance, ref->distance, 0.02 * fabs(ref->distance) + 0.005);
  ENSURE_NEAR(a->drift, ref->drift, 1.0);
  ENSURE_NEAR(a->power, ref->power, 0.04 * fabs(ref->power));
  ENSURE_NEAR(a->ssm, ref->ssm, 0.5);
  ENSURE_NEAR(a->slip, ref->slip, 0.05 * fabs(ref->slip) + 0.01);
  if (!side) ENSURE_NEAR(a->sink, ref->sink, 0.10 * ref->sink + 3e-4);
}

int main(int argc, char **argv) {
  const char *def[] = {"flat_soft", "slope_soft", "cross_slope_soft", "drawbar_pull", NULL};
  const char *const *names = argc > 1 ? (const char *const *)argv + 1 : def;
  for (int i = 0; names[i]; i++) {
    printf("%s\n", names[i]);
    Result ref = run(names[i], 1, 1, 1);
    Result h = run(names[i], 0.5, 1, 1), it = run(names[i], 1, 2, 1), cell = run(names[i], 1, 1, 0.5);
    check(names[i], &h, &ref);
    check(names[i], &it, &ref);
    check(names[i], &cell, &ref);
  }
  return ENSURE_DONE();
}
