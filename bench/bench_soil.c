/* bench_soil.c - speed and memory of the soil contact.
 * Prints: ns per slice evaluation of each soil model; exomars on flat_soft (LETE sand, 0.02 m
 * grid) at the default step, real-time factor with us/step split into ODE's step and the soil
 * work, and the soil/ODE ratio, against the same rover on flat_hard (terramechanics off); us
 * per wheel per step; the memory of a 20 m x 5 m terrain at 0.01 m and the process's peak
 * resident size; the time-step convergence of flat_soft (dt, dt/2). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "benchutil.h"
#include "sim.h"

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* one slice, the exomars wheel at its static load on LETE sand, mid slip */
static void slice_speed(const char *model) {
  SimSoilSet *ss = bu_soils(NULL, "lete_sand", model);
  TerraSliceIn in;
  memset(&in, 0, sizeof in);
  in.struct_size = sizeof in;
  in.r_m = 0.1425;
  in.b_m = 0.12;
  in.ds_m = 0.03;
  in.slip = in.sinkage_slip = 0.2;
  in.tan_beta = 0.05;
  in.gravity_m_s2 = 3.711;
  in.grouser_count = 12;
  in.grouser_height_m = 0.01;
  TerraSliceOut out;
  const int n = 2000000;
  double sink = 0, t0 = now_s();
  for (int i = 0; i < n; i++) {
    in.theta1_rad = 0.25 + 1e-8 * (i & 1023); /* defeat caching of identical calls */
    sim_soil_set_slice(ss, 0, &in, &out);
    sink += out.fz_N;
  }
  double t = now_s() - t0;
  printf("%-13s %6.1f ns per slice evaluation (checksum %.3g)\n", model, 1e9 * t / n, sink);
  sim_soil_set_free(ss);
}

/* best of 3 runs; returns the wall time */
static double run_speed(const char *scen, const char *soil, double duration, double dt,
                        SimMetrics *best) {
  SimRover *rv = bu_rover("exomars");
  SimScenario *sc = bu_scenario(scen, NULL, 0);
  bu_set(sc, SIM_SCENARIO_DURATION, duration);
  if (dt > 0) bu_set(sc, SIM_SCENARIO_DT, dt);
  SimSoilSet *ss = sim_scenario_soil(sc)[0] || soil ? bu_soils(sc, soil, NULL) : NULL;
  SimRunOptions opt = {.telemetry = NULL, .lock_passive = 0, .soils = ss};
  double best_wall = 1e30;
  char err[1024];
  for (int rep = 0; rep < 3; rep++) {
    SimRun *run = sim_run_create(rv, sc, &opt, err, sizeof err);
    if (!run) {
      fprintf(stderr, "%s\n", err);
      exit(1);
    }
    sim_run_to_end(run);
    const SimMetrics *m = sim_run_metrics(run);
    if (m->wall_time_s < best_wall) {
      best_wall = m->wall_time_s;
      *best = *m;
    }
    sim_run_free(run);
  }
  sim_soil_set_free(ss);
  sim_scenario_free(sc);
  sim_rover_free(rv);
  return best_wall;
}

static void rover_speed(void) {
  SimMetrics soft, hard;
  double ws = run_speed("flat_soft", NULL, 30, 0, &soft);
  double wh = run_speed("flat_hard", NULL, 30, 0, &hard);
  double st = (double)soft.steps;
  printf("exomars flat_soft (lete_sand, 0.02 m grid), dt 0.005 s: %6.1fx real time, %6.2f us/step "
         "(ODE %6.2f, soil %5.2f, rest %5.2f)\n", soft.sim_time_s / ws, 1e6 * ws / st,
         1e6 * soft.ode_wall_s / st, 1e6 * soft.soil_wall_s / st,
         1e6 * (ws - soft.ode_wall_s - soft.soil_wall_s) / st);
  printf("  soil work / ODE step = %.2f; per wheel and step %.2f us (contact + rut)\n",
         soft.soil_wall_s / soft.ode_wall_s, 1e6 * soft.soil_wall_s / st / 6);
  printf("exomars flat_hard (terramechanics off),      dt 0.005 s: %6.1fx real time, %6.2f us/step "
         "(ODE %6.2f)\n", hard.sim_time_s / wh, 1e6 * wh / (double)hard.steps,
         1e6 * hard.ode_wall_s / (double)hard.steps);
}

static void memory(void) {
  TerraGround g = terra_ground_default();
  char err[256];
  TerraHeightfield *hf = terra_hf_create(&g, 0, 0, 20, 5, 0.01, 0, err, sizeof err);
  if (!hf) {
    fprintf(stderr, "%s\n", err);
    return;
  }
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  printf("terrain 20 m x 5 m at 0.01 m: %d x %d nodes, %.1f MB; peak resident size of this "
         "process %.1f MB\n", hf->nx, hf->ny, terra_hf_bytes(hf) / 1048576.0, ru.ru_maxrss / 1024.0);
  terra_hf_free(hf);
}

static void convergence(void) {
  printf("flat_soft time-step convergence (exomars, 30 s):\n");
  double prev[4] = {0};
  for (int k = 0; k < 2; k++) {
    SimMetrics m;
    run_speed("flat_soft", NULL, 30, 0.005 / (1 << k), &m);
    double v[4] = {m.distance_m, m.avg_power_W, m.max_sinkage_m, m.mean_slip};
    printf("  dt %.5f: distance %.4f m, avg power %.4f W, max sinkage %.3f mm, mean slip %.4f",
           0.005 / (1 << k), v[0], v[1], 1e3 * v[2], v[3]);
    if (k)
      printf("  (changes %+.2f %%, %+.2f %%, %+.2f %%, %+.2f %%)", 100 * (v[0] / prev[0] - 1),
             100 * (v[1] / prev[1] - 1), 100 * (v[2] / prev[2] - 1), 100 * (v[3] / prev[3] - 1));
    printf("\n");
    memcpy(prev, v, sizeof prev);
  }
}

int main(void) {
  slice_speed("bekker_wong");
  slice_speed("bekker_closed");
  rover_speed();
  memory();
  convergence();
  return 0;
}
