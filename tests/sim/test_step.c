/* test_step.c - step climbing on hard ground: rocker_bogie climbs a step below its axles at
 * mu = 1.0 (0.75 r, the edge meets the rim ahead of the wheel) and is stuck at 2.5 diameters.
 * A face above the axle is a wall: rolling up it takes a rim torque of about the wheel's load
 * times r (about 26 N m for the front wheel against the motor's 30 N m stall torque) and a push
 * of the load from the wheels behind, with the friction at the face carrying the load. At
 * every step from 5 ms down, 0.75 diameters (1.5 r) is climbed at mu = 1.5 (9.44, 9.59, 9.63 W
 * at 5, 2.5, 1.25 ms) and one diameter is not at mu = 0.8. Between, the climb is a threshold
 * that turns on the step and is not asserted: one diameter at mu = 1.0 is climbed at 5, 2.5,
 * 1.25 and 0.625 ms; at mu = 1.5 it is climbed at 5 and 2.5 ms and stuck at 1.25 and 0.625 ms.
 * After the climb the wheels hold the commanded speed again: a speed loop wound up against
 * the step must not leave the rover coasting faster than commanded. */
#include <math.h>
#include <stdio.h>

#include "ensure.h"
#include "run_internal.h"
#include "testutil.h"

static SimOutcome climb(const char *family, double diameters, double mu, double *dist) {
  SimRover *rv = tu_rover(family, NULL, 0);
  double d = 2 * rv->wheel[0].radius_m;
  SimOverride o[2] = {{"step_height", diameters * d}, {"mu", mu}};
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
  printf("%s, step %.3f m (%.2f wheel diameters), mu %.1f: %s after %.1f s, %.3f m (%s)\n", family,
         diameters * d, diameters, mu, sim_outcome_name(out), m->sim_time_s, m->distance_m, m->reason);
  sim_run_free(run);
  sim_scenario_free(sc);
  sim_rover_free(rv);
  return out;
}

int main(void) {
  double d1, d25;
  double d1w, d1i;
  ENSURE(climb("rocker_bogie", 0.375, 1.0, &d1) == SIM_COMPLETED);
  ENSURE(climb("rocker_bogie", 2.5, 1.0, &d25) == SIM_STUCK);
  /* the wall: stuck at mu 0.8, climbed at mu 1.5 (grousers biting the edge), where the friction
   * at the face carries the load with a push the wheels behind can give */
  ENSURE(climb("rocker_bogie", 1.0, 0.8, &d1w) == SIM_STUCK);
  ENSURE(d1w < 1.0);
  ENSURE(climb("rocker_bogie", 0.75, 1.5, &d1i) == SIM_COMPLETED);
  /* the step is 1 m ahead of the rover's reference: stuck means it stopped at the step */
  ENSURE(d25 < 1.0);
  return ENSURE_DONE();
}
