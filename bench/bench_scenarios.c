/* bench_scenarios.c - speed of every default scenario.
 * For each scenario of assets/scenarios as written (its own duration and goal), exomars at the
 * scenario's default step on one core (the process pinned to the CPU it starts on): the
 * real-time factor (best of 2 runs), the microseconds per step split into ODE's step, the soil
 * contact and deformation, and the rest (controllers, contacts with the rigid ground and the
 * stones, metrics, telemetry to /dev/null), the outcome and the number of stones. Ends with
 * whether gaussian_stones runs at 40x real time or faster. */
#define _GNU_SOURCE /* sched_getcpu, sched_setaffinity */
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "benchutil.h"
#include "sim.h"

#define TARGET_RTF 40.0

/* best of 2 runs by wall time; returns its real-time factor */
static double bench(const SimRover *rv, const char *name) {
  SimScenario *sc = bu_scenario(name, NULL, 0);
  SimSoilSet *ss = sim_scenario_soil(sc)[0] ? bu_soils(sc, NULL, NULL) : NULL;
  FILE *devnull = fopen("/dev/null", "w");
  SimRunOptions opt = {.telemetry = devnull, .lock_passive = 0, .soils = ss};
  SimMetrics best;
  memset(&best, 0, sizeof best);
  double best_wall = 1e30;
  char err[2048];
  for (int rep = 0; rep < 2; rep++) {
    SimRun *run = sim_run_create(rv, sc, &opt, err, sizeof err);
    if (!run) {
      fprintf(stderr, "%s\n", err);
      exit(1);
    }
    sim_run_to_end(run);
    const SimMetrics *m = sim_run_metrics(run);
    if (m->wall_time_s < best_wall) {
      best_wall = m->wall_time_s;
      best = *m;
    }
    sim_run_free(run);
  }
  double st = best.steps > 0 ? (double)best.steps : 1;
  double rtf = best.sim_time_s / best_wall;
  const char *soil = !sim_scenario_soil(sc)[0]
                         ? "rigid"
                         : (sim_scenario_rigid_grid(sc) ? "rigid grid" : sim_scenario_soil(sc));
  printf("%-16s %-11s %5.1f s %6.1fx %8.2f %8.2f %8.2f %8.2f  %-9s %6d\n", name, soil,
         best.sim_time_s, rtf, 1e6 * best_wall / st, 1e6 * best.ode_wall_s / st,
         1e6 * best.soil_wall_s / st, 1e6 * (best_wall - best.ode_wall_s - best.soil_wall_s) / st,
         sim_outcome_name(best.outcome), best.nstones);
  fclose(devnull);
  sim_soil_set_free(ss);
  sim_scenario_free(sc);
  return rtf;
}

int main(void) {
  static const char *const k_scenarios[] = {"flat_hard", "slope_hard", "plane_step",
                                            "flat_soft", "slope_soft", "mixed_soil",
                                            "drawbar_pull", "step_down", "gaussian_stones",
                                            "plane_stones", "plane_step_soft", NULL};
  int cpu = sched_getcpu();
  cpu_set_t set;
  CPU_ZERO(&set);
  if (cpu >= 0) CPU_SET(cpu, &set);
  int pinned = cpu >= 0 && sched_setaffinity(0, sizeof set, &set) == 0;
  SimRover *rv = bu_rover("exomars");
  printf("== exomars on the default scenarios, default step, one core (%s), best of 2\n",
         pinned ? "pinned" : "not pinned");
  printf("%-16s %-11s %7s %7s %8s %8s %8s %8s  %-9s %6s\n", "scenario", "ground", "sim", "RTF",
         "us/step", "ODE", "soil", "rest", "outcome", "stones");
  double rtf_gs = 0;
  for (int i = 0; k_scenarios[i]; i++) {
    double rtf = bench(rv, k_scenarios[i]);
    if (strcmp(k_scenarios[i], "gaussian_stones") == 0) rtf_gs = rtf;
  }
  printf("gaussian_stones %s %.0fx real time: %.1fx\n",
         rtf_gs >= TARGET_RTF ? "reaches" : "does NOT reach", TARGET_RTF, rtf_gs);
  sim_rover_free(rv);
  return 0;
}
