/* test_motor.c - the wheel motors as rows of the step's solve (run_control.c).
 *  1. No chatter: exomars pushing itself up plane_step's 0.25 m wall at 5 ms, where its wheels
 *     slip on rigid ground. An explicit speed loop there alternated a rear wheel between 44.5 N m
 *     and none every step for seconds; now a jump of a tenth of the stall torque and straight
 *     back happens only at the transients of the climb.
 *  2. The bound: a motor row sent to the solver unbounded that asks for more than its bound is
 *     solved again with it (a wheel forced towards 20 rad/s, bounded at 2 N m).
 *  3. The torque-speed line: a wheel past its no-load speed gets no drive torque (no row), even
 *     with a loop wound up to ask for it. */
#include <math.h>
#include <stdio.h>

#include "ensure.h"
#include "run_internal.h"
#include "testutil.h"

static void no_chatter(void) {
  SimRover *rv = tu_rover("exomars", NULL, 0);
  SimScenario *sc = tu_scenario("plane_step", NULL, 0);
  SimRun *run = tu_run(rv, sc, NULL);
  double stall = rv->joint[rv->wheel[0].joint].act_torque_Nm, big = 0.1 * stall;
  double prev[SIM_MAX_WHEELS] = {0}, dprev[SIM_MAX_WHEELS] = {0};
  int reversals = 0, slipping_steps = 0;
  while (sim_run_step(run) == SIM_RUNNING && run->t < 40.0) {
    for (int w = 0; w < rv->nwheel; w++) {
      double d = run->w_torque[w] - prev[w];
      /* a torque that jumps by a tenth of the stall torque and straight back */
      if (run->t > 4.0 && d * dprev[w] < 0 && fabs(d) > big && fabs(dprev[w]) > big) {
        reversals++;
        printf("  t %.3f s wheel %s: %+.2f then %+.2f N m\n", run->t, rv->wheel[w].name, dprev[w], d);
      }
      if (run->t > 4.0 && fabs(run->w_slip[w]) > 0.5) slipping_steps++;
      prev[w] = run->w_torque[w];
      dprev[w] = d;
    }
  }
  printf("exomars on plane_step to t = %.1f s: %d torque reversals beyond %.1f N m (a tenth of the "
         "stall torque), %d wheel-steps at a slip above 0.5\n",
         run->t, reversals, big, slipping_steps);
  ENSURE(slipping_steps > 1000); /* the climb does make wheels slip */
  /* the transients where the front wheels come free of the wall and the rear ones meet it: a
   * reversal each; the explicit loop reversed every step while a wheel slipped */
  ENSURE(reversals <= 8);
  sim_run_free(run);
  sim_scenario_free(sc);
  sim_rover_free(rv);
}

static void bound_enforced(void) {
  SimRover *rv = tu_rover("exomars", NULL, 0);
  SimScenario *sc = tu_scenario("flat_hard", NULL, 0);
  SimRun *run = tu_run(rv, sc, NULL);
  for (int i = 0; i < 200; i++) sim_run_step(run);
  /* the controls of a step, then wheel 0's row replaced by an unbounded one far off its speed */
  sim_run_apply_controls(run);
  dJointID id = run->joint[rv->wheel[0].joint];
  dJointSetHingeParam(id, dParamVel, 20.0);
  dJointSetHingeParam(id, dParamCFM, 0.0);
  dJointSetHingeParam(id, dParamFMax, dInfinity);
  run->w_unbounded[0] = 1;
  run->w_fmax[0] = 2.0;
  sim_run_collide(run);
  sim_run_world_step(run, run->dt);
  double tau = sim_run_axle_torque(run, 0);
  printf("unbounded row asking for 20 rad/s, bound 2 N m: %.6f N m, bounded again: %d\n", tau,
         !run->w_unbounded[0]);
  ENSURE(!run->w_unbounded[0]);
  /* the LCP's own accuracy on a bound: within 1e-6 of it */
  ENSURE(fabs(tau) <= 2.0 + 1e-6);
  ENSURE(fabs(tau) > 1.9); /* at its bound: the row wanted far more */
  sim_run_free(run);
  sim_scenario_free(sc);
  sim_rover_free(rv);
}

static void past_no_load_speed(void) {
  SimRover *rv = tu_rover("exomars", NULL, 0);
  SimScenario *sc = tu_scenario("flat_hard", NULL, 0);
  SimRun *run = tu_run(rv, sc, NULL);
  for (int i = 0; i < 5; i++) sim_run_step(run);
  /* spin wheel 0 past its no-load speed against a forward command, then one step */
  const SimJoint *j = &rv->joint[rv->wheel[0].joint];
  dBodyID wb = run->body[rv->wheel[0].body];
  run->w_integral[0] = 0.9 * j->act_torque_Nm; /* a wound-up loop asks to drive forward */
  double ax[3];
  sim_run_hinge_axis(run, rv->wheel[0].joint, ax);
  const dReal *w0 = dBodyGetAngularVel(wb);
  double over = 1.5 * j->act_speed_rad_s, rate = dJointGetHingeAngleRate(run->joint[rv->wheel[0].joint]);
  dBodySetAngularVel(wb, w0[0] + (over - rate) * ax[0], w0[1] + (over - rate) * ax[1],
                     w0[2] + (over - rate) * ax[2]);
  sim_run_apply_controls(run);
  printf("wheel at %.2f rad/s (no-load %.2f): row on the line %d, bound %.3f N m\n",
         dJointGetHingeAngleRate(run->joint[rv->wheel[0].joint]), j->act_speed_rad_s,
         run->w_on_line[0], run->w_fmax[0]);
  ENSURE(run->w_on_line[0] == 1);
  ENSURE(run->w_fmax[0] == 0.0);
  sim_run_free(run);
  sim_scenario_free(sc);
  sim_rover_free(rv);
}

int main(void) {
  no_chatter();
  bound_enforced();
  past_no_load_speed();
  return ENSURE_DONE();
}
