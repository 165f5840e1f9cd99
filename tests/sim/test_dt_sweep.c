/* test_dt_sweep.c - the time step against the instability checks. Every default scenario runs
 * at half the default step (the reference), the default, the rover's bound
 * (sim_rover_dt_max) and beyond it (accepted here with unchecked_step). Up to the bound each
 * run ends with the reference's outcome and metrics within the tolerances below (or, past the
 * default, "unstable"); beyond it what each run gives is printed. Usage: test_dt_sweep ROVER
 * [SCENARIO...] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ensure.h"
#include "scenario.h"
#include "testutil.h"

static const char *const k_scenarios[] = {"flat_hard",   "slope_hard",   "plane_step",
                                          "flat_soft",   "slope_soft",   "mixed_soil",
                                          "drawbar_pull", "step_down",   "gaussian_stones",
                                          "plane_stones", "plane_step_soft", "cross_slope_soft", NULL};

typedef struct Result {
  SimOutcome outcome;
  double distance, power, ssm, beta, slip, sink;
} Result;

/* plane_step's 0.25 m step is above both rovers' axles: the wheel meets a wall, and rolling
 * up it takes about the rim torque and the push the rover has at a friction of 1 (test_step).
 * exomars, the scenario's rover, climbs it at every step (10.3 / 10.6 / 10.6 W at 5 / 2.5 /
 * 1.25 ms); so does rocker_bogie, but with power 7 % apart (8.7 / 9.1 / 9.4 W) and near a
 * threshold (at a friction of 0.8 it is stuck), so its sweep climbs a 0.1 m step, below the
 * axles (the edge meets the rim ahead of the wheel) */
static SimScenario *scenario(const char *rover, const char *name) {
  SimOverride low = {"step_height", 0.1};
  int step = strcmp(name, "plane_step") == 0 && strcmp(rover, "rocker_bogie") == 0;
  return tu_scenario(name, step ? &low : NULL, step);
}

static Result run_at(const char *rover, const char *name, double dt) {
  SimScenario *sc = scenario(rover, name);
  SimRover *rv = tu_rover(rover, NULL, 0);
  SimSoilSet *ss = tu_soils(sc, 0);
  if (dt > 0) sc->dt_s = dt;
  SimRunOptions opt = {.soils = ss, .unchecked_step = 1};
  SimRun *run = tu_run(rv, sc, &opt);
  sim_run_to_end(run);
  const SimMetrics *m = sim_run_metrics(run);
  Result r = {m->outcome, m->distance_m, m->avg_power_W, m->static_stability_p05_deg,
              m->force_angle_p05, m->mean_slip, m->max_sinkage_m};
  if (m->outcome == SIM_UNSTABLE) printf("    unstable: %s\n", m->reason);
  sim_run_free(run);
  sim_soil_set_free(ss);
  sim_rover_free(rv);
  sim_scenario_free(sc);
  return r;
}

/* a metric agrees within a share of its value plus an absolute floor (metrics near zero, such
 * as the power on flat hard ground, ~0.2 W of controller ripple, are not ratios) */
static int near(double x, double ref, double rel, double abs_tol) {
  if (isnan(x) && isnan(ref)) return 1;
  return fabs(x - ref) <= rel * fabs(ref) + abs_tol;
}

/* the tolerances a sound run at the default step meets against the half step: 3 % of the
 * distance (+ 1 cm), 3 deg of the 5 % quantile of static stability, 25 % (+ 5 N m) of the
 * force-angle's (it holds the bodies' d'Alembert forces from differentiated velocities: at the
 * step_down drop rocker_bogie reads 140 / 182 / 163 N m at 5 / 2.5 / 5.2 ms), slip within
 * 0.03 + 10 %, the maximum sinkage within 50 % + 0.5 mm (a maximum over one wheel digging into
 * a bank: on plane_step_soft it reads 13.1 / 9.8 / 12.3 / 13.0 mm at 5 / 2.5 / 1.25 / 0.625 ms,
 * no trend, and 13.9 mm at the bound), and the power within 3 % + 0.5 W (ripple around 0.1 W
 * on flat hard ground is not a ratio). Power_rel widens the power tolerance where its
 * convergence is known to be first order (climbs over rigid steps and stones, below) */
static int agrees(const Result *a, const Result *ref, double power_rel) {
  return a->outcome == ref->outcome && near(a->distance, ref->distance, 0.03, 0.01) &&
         near(a->power, ref->power, power_rel, 0.5) && near(a->ssm, ref->ssm, 0, 3.0) &&
         near(a->beta, ref->beta, 0.25, 5.0) && near(a->slip, ref->slip, 0.10, 0.03) &&
         near(a->sink, ref->sink, 0.50, 5e-4);
}

/* the drive power of a rover climbing rigid steps or crossing stones: with QuickStep and the
 * stiffer contact it converged to first order in the step (exomars on plane_step 13.5 / 12.3 /
 * 11.0 / 10.8 W at 5 / 2.5 / 1.25 / 0.625 ms) and was held to 25 %. With the direct solve
 * and the resolved contact the largest gap up to the bound is 5 % (rocker_bogie on step_down:
 * 7.64 W at the bound, 8.04 W at the half step; exomars on plane_step 3.97 against 3.89 W),
 * held to 8 %; the other scenarios to 3 % */
static double power_tolerance(const char *name) {
  const char *const climbs[] = {"plane_step", "step_down", "gaussian_stones", "plane_stones", NULL};
  for (int i = 0; climbs[i]; i++)
    if (strcmp(name, climbs[i]) == 0) return 0.08;
  return 0.03;
}

static void print(const char *tag, double dt, const Result *r) {
  printf("  %-9s dt %.4f s: %-10s distance %.3f m, power %.2f W, ssm p05 %.1f deg, beta p05 %.1f N m, |slip| %.3f, sinkage %.1f mm\n",
         tag, dt, sim_outcome_name(r->outcome), r->distance, r->power, r->ssm, r->beta, r->slip,
         1e3 * r->sink);
}

static void sweep(const char *rover, const char *name) {
  SimScenario *sc = scenario(rover, name);
  SimRover *rv = tu_rover(rover, NULL, 0);
  double dt0 = sc->dt_s, dtmax = sim_rover_dt_max(rv, NULL, 0);
  sim_rover_free(rv);
  sim_scenario_free(sc);
  fflush(stderr);
  printf("%s on %s (default step %.4f s, bound %.4f s)\n", rover, name, dt0, dtmax);
  Result ref = run_at(rover, name, 0.5 * dt0);
  print("reference", 0.5 * dt0, &ref);
  ENSURE(ref.outcome != SIM_UNSTABLE);
  /* up to the bound: agrees with the reference (the default step, and the bound where it is
   * larger), or ends unstable beyond the default */
  double prel = power_tolerance(name);
  double within[2] = {dt0, dtmax};
  int nwithin = dtmax > dt0 * 1.0001 ? 2 : 1;
  for (int i = 0; i < nwithin; i++) {
    Result r = run_at(rover, name, within[i]);
    int ok = agrees(&r, &ref, prel);
    print(ok ? "agrees" : (r.outcome == SIM_UNSTABLE ? "unstable" : "DIFFERS"), within[i], &r);
    ENSURE(ok || (i > 0 && r.outcome == SIM_UNSTABLE));
  }
  /* beyond the bound runs are refused (sim_run_create; a CLI test); accepted here, what they
   * give is printed. (The direct solver keeps many of them stable but wrong: the refusal is
   * what guards them.) */
  const double beyond[] = {0.01, 0.02, 0.05};
  for (int i = 0; i < 3; i++) {
    Result r = run_at(rover, name, beyond[i]);
    int ok = agrees(&r, &ref, prel);
    print(ok ? "agrees" : (r.outcome == SIM_UNSTABLE ? "unstable" : "differs"), beyond[i], &r);
  }
}

int main(int argc, char **argv) {
  const char *rover = argc > 1 ? argv[1] : "exomars";
  if (argc > 2)
    for (int i = 2; i < argc; i++) sweep(rover, argv[i]);
  else
    for (int i = 0; k_scenarios[i]; i++) sweep(rover, k_scenarios[i]);
  return ENSURE_DONE();
}
