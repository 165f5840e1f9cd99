/* run_control.c - a run's actuators before each solver step: the commanded speed, each
 * wheel's speed loop bounded by its motor, position-held joints and passive spring-dampers. */
#include <math.h>

#include "run_internal.h"

/* commanded forward speed now: zero while settling, then a linear ramp */
double sim_run_speed_command(const SimRun *run) {
  const SimScenario *sc = run->sc;
  double td = run->t - sc->settle_s;
  if (sc->init_speed_m_s > 0) return sc->speed_m_s; /* it starts moving: no hold, no ramp */
  if (td <= 0) return 0;
  if (sc->ramp_s > 0 && td < sc->ramp_s) return sc->speed_m_s * td / sc->ramp_s;
  return sc->speed_m_s;
}

/* the share of the stall torque below which a motor row goes to the solver unbounded */
#define MOTOR_UNBOUNDED_SHARE 0.5

/* actuators and passive spring-dampers, before the solver */
void sim_run_apply_controls(SimRun *run) {
  const SimRover *rv = run->rv;
  double v_cmd = sim_run_speed_command(run);
  for (int w = 0; w < rv->nwheel; w++) {
    const SimJoint *j = &rv->joint[rv->wheel[w].joint];
    dJointID id = run->joint[rv->wheel[w].joint];
    /* a PI speed loop on the wheel's rate relative to its carrier, bounded by the motor's
     * torque-speed line when motoring (the stall torque at rest, none from the no-load speed
     * on) and by the stall torque when braking. Both are ODE's motor row, solved with the
     * step: the torque is the one at the rate the wheel ends the step with. An explicit loop
     * (the torque from the rate the step starts with) chatters where a wheel turns only its
     * own inertia, slipping on rigid ground or in the air: h kp > 2 J and h stall / (w0 J)
     * > 2 for exomars at 5 ms. Up plane_step's wall its rear wheels alternated between
     * 44.5 N m and none each step, 3,049 reversals in 40 s against 4 now (test_motor).
     *   The loop, kp (w_cmd - w) + I, is a row at the velocity w_cmd + I / kp with CFM 1 / kp
     * (ODE's row: J v = vel - CFM lambda, lambda the torque); the line, (stall / w0) (w0 - w),
     * a row at w0 with CFM w0 / stall. Whichever asks the lesser torque at the rate now is the
     * row, its magnitude bounded by the stall torque; past the no-load speed, none. */
    double w_cmd = v_cmd / rv->wheel[w].radius_m;
    if (w_cmd > j->act_speed_rad_s) w_cmd = j->act_speed_rad_s;
    double omega = dJointGetHingeAngleRate(id), I = run->w_integral[w];
    double kp = j->act_kp, stall = j->act_torque_Nm, w0 = j->act_speed_rad_s;
    double tau = kp * (w_cmd - omega) + I, s = tau >= 0 ? 1.0 : -1.0;
    double line = stall * (1.0 - s * omega / w0); /* the line along s at the rate now */
    run->w_on_line[w] = s * tau > fmin(stall, line) ? (int)s : 0;
    dJointSetHingeParam(id, dParamVel, run->w_on_line[w] ? s * w0 : w_cmd + I / kp);
    dJointSetHingeParam(id, dParamCFM, run->w_on_line[w] ? w0 / stall : 1.0 / kp);
    /* past the no-load speed the motor gives no torque along s (no row). A row whose torque
     * now is well within the stall torque goes to the solver unbounded: ODE's direct solver
     * factors unbounded rows with the joints at once, where each bounded one costs a pass over
     * the factorization (six bounded motor rows made a step ~25 % dearer). A step whose
     * unbounded row ends beyond the bound is taken again with the bounds (run_world.c) */
    double ask = run->w_on_line[w] ? fabs(line) : fabs(tau);
    run->w_fmax[w] = run->w_on_line[w] && line <= 0 ? 0.0 : stall;
    run->w_unbounded[w] = run->w_fmax[w] > 0 && ask <= MOTOR_UNBOUNDED_SHARE * stall;
    dJointSetHingeParam(id, dParamFMax, run->w_unbounded[w] ? dInfinity : run->w_fmax[w]);
    run->w_cmd_rate[w] = w_cmd;
  }
  for (int i = 0; i < rv->njoint; i++) {
    const SimJoint *j = &rv->joint[i];
    if (j->type != SIM_JOINT_HINGE || run->welded[i]) continue;
    dJointID id = run->joint[i];
    if (j->act == SIM_ACT_POSITION) {
      double err = j->act_target_rad - dJointGetHingeAngle(id);
      double vel = j->act_gain * err;
      if (vel > j->act_speed_rad_s) vel = j->act_speed_rad_s;
      if (vel < -j->act_speed_rad_s) vel = -j->act_speed_rad_s;
      dJointSetHingeParam(id, dParamVel, vel);
      dJointSetHingeParam(id, dParamFMax, j->act_torque_Nm);
    }
    if (j->spring_k > 0 || j->damping > 0) {
      if (j->passive && run->opt.lock_passive) continue;
      double tau = -j->spring_k * (dJointGetHingeAngle(id) - j->spring_rest_rad) -
                   j->damping * dJointGetHingeAngleRate(id);
      dJointAddHingeTorque(id, tau);
    }
  }
}

/* the joint's torque on wheel w (the hinge's first body) about its axle after a step: the motor
 * row's; the hinge's other rows act across the axle or through the wheel's centre */
double sim_run_axle_torque(const SimRun *run, int w) {
  int ji = run->rv->wheel[w].joint;
  double ax[3];
  sim_run_hinge_axis(run, ji, ax);
  const dJointFeedback *fb = &run->joint_fb[ji];
  return ax[0] * fb->t1[0] + ax[1] * fb->t1[1] + ax[2] * fb->t1[2];
}

/* after the step: the loop's integral from the torque the motor row applied (read by
 * sim_run_read_motors). It grows while the torque is within its bounds, and while bounded only
 * in the direction that brings it back (anti-windup) */
void sim_run_motor_feedback(SimRun *run) {
  const SimRover *rv = run->rv;
  for (int w = 0; w < rv->nwheel; w++) {
    int ji = rv->wheel[w].joint;
    const SimJoint *j = &rv->joint[ji];
    double tau = run->w_torque[w];
    double e = run->w_cmd_rate[w] - dJointGetHingeAngleRate(run->joint[ji]);
    double di = j->act_ki * e * run->dt;
    int bound = run->w_on_line[w]; /* the direction the torque is bounded in, or 0 */
    if (fabs(tau) >= (1.0 - 1e-9) * j->act_torque_Nm) bound = tau > 0 ? 1 : -1;
    if (bound == 0 || (bound > 0 ? e < 0 : e > 0)) run->w_integral[w] += di;
  }
}

/* after a solve: the torque each wheel's motor row applied, into w_torque; 1 when a row that
 * went to the solver unbounded applied more than its bound */
int sim_run_read_motors(SimRun *run) {
  const SimRover *rv = run->rv;
  int over = 0;
  for (int w = 0; w < rv->nwheel; w++) {
    run->w_torque[w] = sim_run_axle_torque(run, w);
    if (run->w_unbounded[w] && fabs(run->w_torque[w]) > run->w_fmax[w]) over = 1;
  }
  return over;
}

/* after a solve: the lesser of the loop and the line at the rate the wheel ends the step
 * with. The row was chosen at the rate it starts with; a wheel that comes free in the step
 * (its grip gone at a wall, on a stone) is driven by a wound-up loop to its target rate, past
 * the no-load speed, where the line would have given less and less torque (exomars at
 * plane_step's wall: the middle wheels alternated between 16 N m and none each step). Where
 * the line asks less at the end rate the row becomes the line, and a line that ends braking
 * (past the no-load speed) no row: 1 when a row changed and the step is to be solved again.
 * Each wheel moves only from the loop to the line to none, so the passes end. */
int sim_run_motor_laws(SimRun *run) {
  const SimRover *rv = run->rv;
  int changed = 0;
  for (int w = 0; w < rv->nwheel; w++) {
    if (!(run->w_fmax[w] > 0)) continue;
    const SimJoint *j = &rv->joint[rv->wheel[w].joint];
    dJointID id = run->joint[rv->wheel[w].joint];
    double stall = j->act_torque_Nm, w0 = j->act_speed_rad_s;
    double tau = run->w_torque[w], omega = dJointGetHingeAngleRate(id);
    double s = tau >= 0 ? 1.0 : -1.0, line = stall * (1.0 - s * omega / w0);
    if (!run->w_on_line[w] && s * tau > fmax(line, 0.0) + 1e-9 * stall) {
      run->w_on_line[w] = (int)s;
      run->w_unbounded[w] = 0;
      dJointSetHingeParam(id, dParamVel, s * w0);
      dJointSetHingeParam(id, dParamCFM, w0 / stall);
      dJointSetHingeParam(id, dParamFMax, run->w_fmax[w]);
      changed = 1;
    } else if (run->w_on_line[w] && run->w_on_line[w] * tau < 0) {
      run->w_fmax[w] = 0;
      run->w_unbounded[w] = 0;
      dJointSetHingeParam(id, dParamFMax, 0.0);
      changed = 1;
    }
  }
  return changed;
}

/* every motor row bounded, for a step taken again */
void sim_run_bound_motors(SimRun *run) {
  const SimRover *rv = run->rv;
  for (int w = 0; w < rv->nwheel; w++) {
    if (!run->w_unbounded[w]) continue;
    dJointSetHingeParam(run->joint[rv->wheel[w].joint], dParamFMax, run->w_fmax[w]);
    run->w_unbounded[w] = 0;
  }
}
