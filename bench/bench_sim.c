/* bench_sim.c - speed of a run and the time-step convergence check.
 * Prints the real-time factor of each rover on flat_hard over 20 simulated seconds, and of
 * exomars on the cases of exomars_robust at their steps, with the time per step split into
 * the constraint solve with the integration (the tree solve or ODE's, and dWorldStep) and
 * roverlab's own work (collision, soil, controllers, metrics, telemetry), then the metrics at
 * dt, dt/2 and dt/4 on three scenarios. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "benchutil.h"
#include "sim.h"

/* dt 0: the scenario's */
static void speed(const char *family, const char *scen, const SimOverride *o, int n, double dt,
                  double duration) {
  SimRover *rv = bu_rover(family);
  SimScenario *sc = bu_scenario(scen, o, n);
  bu_set(sc, SIM_SCENARIO_DURATION, duration);
  if (dt > 0) bu_set(sc, SIM_SCENARIO_DT, dt);
  char err[512];
  FILE *f = fopen("/dev/null", "w");
  /* the soils of a scenario on a grid (step_down's rigid relief) */
  SimSoilSet *soils = sim_scenario_soil(sc)[0] ? bu_soils(sc, NULL, NULL) : NULL;
  SimRunOptions opt = {.telemetry = f, .lock_passive = 0, .soils = soils};
  /* best of 3 */
  double best_wall = 1e30, best_ode = 0;
  long steps = 0;
  for (int rep = 0; rep < 3; rep++) {
    SimRun *run = sim_run_create(rv, sc, &opt, err, sizeof err);
    if (!run) {
      fprintf(stderr, "bench_sim: %s on %s: %s\n", family, scen, err);
      exit(1);
    }
    sim_run_to_end(run);
    const SimMetrics *m = sim_run_metrics(run);
    if (m->wall_time_s < best_wall) {
      best_wall = m->wall_time_s;
      best_ode = m->ode_wall_s;
      steps = m->steps;
    }
    sim_run_free(run);
  }
  double us = 1e6 * best_wall / (double)steps, us_ode = 1e6 * best_ode / (double)steps;
  printf("%-12s %-15s dt %.4f s: %6.1fx real time, %6.2f us/step (solve and integration %6.2f, own work %5.2f)\n",
         family, scen, sim_scenario_get(sc, SIM_SCENARIO_DT), duration / best_wall, us, us_ode,
         us - us_ode);
  fclose(f);
  if (soils) sim_soil_set_free(soils);
  sim_scenario_free(sc);
  sim_rover_free(rv);
}

/* metrics at dt, dt/2, dt/4: the default step is converged when halving it moves each < 1 % */
static void convergence(const char *family, const char *scen, const SimOverride *o, int n) {
  SimRover *rv = bu_rover(family);
  SimScenario *sc = bu_scenario(scen, o, n);
  double dt0 = sim_scenario_get(sc, SIM_SCENARIO_DT);
  double prev[4] = {0};
  printf("%s on %s%s%s:\n", family, scen, n ? " " : "", n ? o[0].name : "");
  for (int k = 0; k < 3; k++) {
    bu_set(sc, SIM_SCENARIO_DT, dt0 / (1 << k));
    char err[512];
    SimRun *run = sim_run_create(rv, sc, NULL, err, sizeof err);
    sim_run_to_end(run);
    const SimMetrics *m = sim_run_metrics(run);
    double v[4] = {m->distance_m, m->avg_power_W, m->static_stability_deg, m->force_angle_min};
    printf("  dt %.5f: %-9s distance %.4f m, avg power %.4f W, static stability %.3f deg, "
           "force-angle %.2f N m",
           sim_scenario_get(sc, SIM_SCENARIO_DT), sim_outcome_name(m->outcome), v[0], v[1], v[2],
           v[3]);
    if (k > 0) {
      double worst = 0;
      for (int i = 0; i < 4; i++) {
        double d = fabs(v[i] - prev[i]) / fmax(fabs(prev[i]), 1e-9);
        if (d > worst) worst = d;
      }
      printf("  (largest change %.2f %%)", 100 * worst);
    }
    printf("\n");
    memcpy(prev, v, sizeof v);
    sim_run_free(run);
  }
  sim_scenario_free(sc);
  sim_rover_free(rv);
}

int main(int argc, char **argv) {
  int quick = argc > 1 && strcmp(argv[1], "--speed-only") == 0;
  printf("== speed (one core, best of 3)\n");
  speed("exomars", "flat_hard", NULL, 0, 0, 20);
  speed("exomars", "slope_hard", NULL, 0, 0, 20);
  speed("exomars", "plane_step", NULL, 0, 0, 20);
  speed("rocker_bogie", "flat_hard", NULL, 0, 0, 20);
  speed("four_wheel", "flat_hard", NULL, 0, 0, 20);
  /* exomars_robust's cases at their steps (assets/problems/exomars_robust.json) */
  SimOverride low = {"step_height", 0.1};
  speed("exomars", "step_down", NULL, 0, 0, 40);
  speed("exomars", "gaussian_stones", NULL, 0, 0.0075, 40);
  speed("exomars", "plane_step", &low, 1, 0.01, 40);
  speed("exomars", "plane_stones", NULL, 0, 0.0075, 40);
  if (quick) return 0;
  printf("== time-step convergence\n");
  convergence("exomars", "flat_hard", NULL, 0);
  SimOverride s20 = {"slope_deg", 20};
  convergence("exomars", "slope_hard", &s20, 1);
  convergence("rocker_bogie", "plane_step", NULL, 0);
  return 0;
}
