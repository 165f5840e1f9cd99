/* test_rut.c - a wheel keeps its support where it rolls into a rut: the following wheels of a
 * rover on soft soil meet the ruts (and the deeper imprints left while settling) of the wheels
 * ahead. At several speeds and time steps, each wheel's normal force stays above a fraction
 * of its static load, and it never reads "no contact" while over the soil.
 * Usage: test_rut [ROVER] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ensure.h"
#include "testutil.h"
#include "view.h"

/* the smallest share of its static load a wheel carries while driving over ruts at steady
 * speed. The wheels sink deeper at rest than rolling, so the imprints the wheels ahead left
 * while settling are 1-2 mm deeper than their ruts: a following wheel unloads while it
 * descends into one (down to 0.46 of its static load at dt 2.5 ms, 0.54 at 5 ms, measured on
 * exomars). A wheel losing more than 60 % of its load is a contact fault, not that descent */
#define MIN_LOAD_SHARE 0.4

static void drive(const char *rover, double speed, double dt) {
  SimScenario *sc = tu_scenario("flat_soft", NULL, 0);
  tu_set(sc, SIM_SCENARIO_SPEED, speed);
  tu_set(sc, SIM_SCENARIO_DT, dt);
  double settle = sim_scenario_get(sc, SIM_SCENARIO_SETTLE);
  double ramp = sim_scenario_get(sc, SIM_SCENARIO_RAMP);
  /* long enough for the rear wheels to cross the imprints of the front and middle ones */
  tu_set(sc, SIM_SCENARIO_DURATION, settle + ramp + 1.6 / speed);
  SimRover *rv = tu_rover(rover, NULL, 0);
  int nwheel = sim_rover_wheel_count(rv);
  SimSoilSet *ss = tu_soils(sc, 0);
  SimRunOptions opt = {.telemetry = NULL, .lock_passive = 0, .soils = ss};
  SimRun *run = tu_run(rv, sc, &opt);
  double f_static[SIM_MAX_WHEELS] = {0}, share[SIM_MAX_WHEELS];
  double worst_t[SIM_MAX_WHEELS] = {0};
  int lost[SIM_MAX_WHEELS] = {0};
  for (int w = 0; w < nwheel; w++) share[w] = 1e30;
  SimOutcome out;
  while ((out = sim_run_step(run)) == SIM_RUNNING) {
    double t = sim_run_time(run);
    SimViewWheel wv[SIM_MAX_WHEELS];
    for (int w = 0; w < nwheel; w++) sim_view_wheel(run, w, &wv[w]);
    if (t <= settle) {
      for (int w = 0; w < nwheel; w++) f_static[w] = wv[w].fz_N;
      continue;
    }
    /* from a second after the ramp: the start tilts the bogies and moves load between wheels */
    if (t < settle + ramp + 1.0) continue;
    for (int w = 0; w < nwheel; w++) {
      if (wv[w].contact == SIM_CONTACT_NONE) lost[w]++;
      double s = wv[w].fz_N / f_static[w];
      if (s < share[w]) {
        share[w] = s;
        worst_t[w] = t;
      }
    }
  }
  printf("%-12s speed %.3f m/s dt %.4f s: %s, %.2f m;", rover, speed, dt,
         sim_outcome_name(out), sim_run_metrics(run)->distance_m);
  for (int w = 0; w < nwheel; w++) printf(" w%d %.2f@%.2fs", w, share[w], worst_t[w]);
  printf("\n");
  ENSURE(out == SIM_COMPLETED);
  for (int w = 0; w < nwheel; w++) {
    ENSURE(f_static[w] > 0);
    ENSURE(lost[w] == 0);
    ENSURE(share[w] >= MIN_LOAD_SHARE);
  }
  sim_run_free(run);
  sim_soil_set_free(ss);
  sim_rover_free(rv);
  sim_scenario_free(sc);
}

int main(int argc, char **argv) {
  const char *rover = argc > 1 ? argv[1] : "exomars";
  const double speeds[] = {0.025, 0.05, 0.1};
  const double steps[] = {0.005, 0.0025};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 2; j++) drive(rover, speeds[i], steps[j]);
  return ENSURE_DONE();
}
