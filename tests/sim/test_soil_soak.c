/* test_soil_soak.c - every soil of assets/soils under the exomars rover on flat_soft for 60 s
 * of simulated time (the scenario's settling, ramp and speed; its stuck rule may end a run
 * early): after every step the wheels' soil forces and the chassis position are finite and
 * the run is never unstable, and the soil contact does not flag a storm of degenerate slices
 * (fewer than 1 % of the slice evaluations). mars_simulant is too soft for this rover (the
 * model says it cannot tow itself), so it may end stuck, but never unstable or NaN.
 *
 *   test_soil_soak [SOIL...]    the given soils (names or files) instead of all seven */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "ensure.h"
#include "run_internal.h"
#include "testutil.h"

static const char *const k_soils[] = {"lete_sand",    "dry_sand",      "clayey_soil", "lunar_nominal",
                                      "toyoura_sand", "mars_simulant", "hard"};

#define SOAK_S 60.0
#define MAX_WARNING_SHARE 0.01

static int finite3(const double v[3]) { return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]); }

/* one soil: returns the wall time of the run [s] */
static double soak(const SimRover *rv, const char *soil) {
  SimScenario *sc = tu_scenario("flat_soft", NULL, 0);
  snprintf(sc->soil, sizeof sc->soil, "%s", soil);
  sc->duration_s = SOAK_S;
  SimSoilSet *soils = tu_soils(sc, 0);
  SimRunOptions opt = {.telemetry = NULL, .lock_passive = 0, .soils = soils};
  struct timespec t0, t1;
  clock_gettime(CLOCK_MONOTONIC, &t0);
  SimRun *run = tu_run(rv, sc, &opt);
  int nw = sim_rover_wheel_count(rv);
  long bad_forces = 0, bad_pos = 0, unstable = 0;
  double first_bad_t = -1, first_warning_t = -1;
  SimOutcome o = SIM_RUNNING;
  while (o == SIM_RUNNING) {
    o = sim_run_step(run);
    if (o == SIM_UNSTABLE) unstable++;
    int ok = 1;
    for (int w = 0; w < nw; w++) {
      const TerraWheelOut *wo = &run->wout[w];
      if (!(isfinite(wo->fz_N) && isfinite(wo->fx_N) && isfinite(wo->fy_N) &&
            isfinite(wo->torque_Nm) && finite3(wo->f_centre))) {
        bad_forces++;
        ok = 0;
      }
    }
    const dReal *p = dBodyGetPosition(run->body[0]);
    double pos[3] = {p[0], p[1], p[2]};
    if (!finite3(pos)) {
      bad_pos++;
      ok = 0;
    }
    if (!ok && first_bad_t < 0) first_bad_t = run->t;
    if (first_warning_t < 0)
      for (int w = 0; w < nw; w++)
        if (run->wst[w].warnings > 0) first_warning_t = run->t;
  }
  clock_gettime(CLOCK_MONOTONIC, &t1);
  double wall = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);

  const SimMetrics *m = sim_run_metrics(run);
  long warnings = 0;
  for (int w = 0; w < nw; w++) warnings += run->wst[w].warnings;
  double evals = (double)m->steps * nw * run->win[0].nslice;
  double share = evals > 0 ? (double)warnings / evals : 0;
  printf("%-14s %-9s after %5.1f s: max sinkage %.4f m, mean slip %.3f, %ld warnings (%.3f %% "
         "of %.0f slice evaluations), %.0fx real time%s%s\n",
         soil, sim_outcome_name(o), run->t, m->max_sinkage_m, m->mean_slip, warnings,
         100 * share, evals, m->real_time_factor, o == SIM_UNSTABLE ? ": " : "",
         o == SIM_UNSTABLE ? m->reason : "");
  if (warnings)
    printf("  first warning at t = %.3f s; max sinkage %.2f wheel radii\n", first_warning_t,
           m->max_sinkage_m / run->win[0].r_m);
  if (bad_forces || bad_pos)
    printf("  %ld non-finite wheel results, %ld non-finite chassis positions, first at "
           "t = %.3f s\n", bad_forces, bad_pos, first_bad_t);
  ENSURE(unstable == 0);
  ENSURE(o != SIM_UNSTABLE);
  ENSURE(bad_forces == 0);
  ENSURE(bad_pos == 0);
  ENSURE(m->soil_warnings == warnings);
  ENSURE(share < MAX_WARNING_SHARE);
  ENSURE(isfinite(m->max_sinkage_m) && isfinite(m->mean_slip));
  sim_run_free(run);
  sim_soil_set_free(soils);
  sim_scenario_free(sc);
  return wall;
}

int main(int argc, char **argv) {
  SimRover *rv = tu_rover("exomars", NULL, 0);
  double wall = 0;
  if (argc > 1)
    for (int i = 1; i < argc; i++) wall += soak(rv, argv[i]);
  else
    for (size_t i = 0; i < sizeof k_soils / sizeof k_soils[0]; i++) wall += soak(rv, k_soils[i]);
  printf("total wall time %.2f s\n", wall);
  sim_rover_free(rv);
  return ENSURE_DONE();
}
