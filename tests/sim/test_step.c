/* test_step.c - step climbing on hard ground with mu = 1.0: rocker_bogie climbs a step of one
 * wheel diameter and is stuck at 2.5 diameters (the rocker-bogie limit is about 2 diameters).
 * After the climb the wheels hold the commanded speed again: a speed loop wound up against
 * the step must not leave the rover coasting faster than commanded. */
#include <math.h>
#include <stdio.h>

#include "ensure.h"
#include "run_internal.h"
#include "testutil.h"

static SimOutcome climb(const char *family, double diameters, double *dist) {
  SimRover *rv = tu_rover(family, NULL, 0);
  double d = 2 * rv->wheel[0].radius_m;
  SimOverride o[2] = {{"step_height", diameters * d}, {"mu", 1.0}};
  SimScenario *sc = tu_scenario("plane_step", o, 2);
  SimRun *run = tu_run(rv, sc, NULL);
  SimOutcome out = sim_run_to_end(run);
  const SimMetrics *m = sim_run_metrics(run);
  *dist = m->distance_m;
  if (out == SIM_COMPLETED) {
    /* the run ends at the goal, 1.5 m past the step: the last 0.5 m are on the upper level */
    printf("  mean speed %.4f m/s over the run, commanded %.4f m/s\n", m->mean_speed_m_s,
           sc->speed_m_s);
    ENSURE(m->mean_speed_m_s <= 1.02 * sc->speed_m_s);
    const dReal *v = dBodyGetLinearVel(run->body[0]);
    double speed = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    printf("  chassis speed at the goal %.4f m/s\n", speed);
    /* 10 %: the speed loop's ripple on rigid ground is a few per cent */
    ENSURE_NEAR(speed, sc->speed_m_s, 0.1 * sc->speed_m_s);
  }
  printf("%s, step %.3f m (%.1f wheel diameters): %s after %.1f s, %.3f m (%s)\n", family,
         diameters * d, diameters, sim_outcome_name(out), m->sim_time_s, m->distance_m, m->reason);
  sim_run_free(run);
  sim_scenario_free(sc);
  sim_rover_free(rv);
  return out;
}

int main(void) {
  double d1, d25;
  ENSURE(climb("rocker_bogie", 1.0, &d1) == SIM_COMPLETED);
  ENSURE(climb("rocker_bogie", 2.5, &d25) == SIM_STUCK);
  /* the step is 1 m ahead of the rover's reference: stuck means it stopped at the step */
  ENSURE(d25 < 1.0);
  return ENSURE_DONE();
}
