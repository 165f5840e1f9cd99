/* run.c - one headless run: creating it (the world from run_world.c on the terrain from
 * run_terrain.c), the step loop (controllers, contacts, solver, wheels, stability, metrics,
 * telemetry and the end checks, each in its run_*.c file) and freeing it.
 * Nothing in the step loop allocates: every buffer lives in SimRun. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "run_internal.h"
#include "soil_contact.h"
#include "vec3.h"

/* the low quantile of the stability measures reported beside their minimum */
#define STABILITY_QUANTILE 0.05

double sim_run_now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

const char *sim_outcome_name(SimOutcome o) {
  switch (o) {
    case SIM_RUNNING: return "running";
    case SIM_COMPLETED: return "completed";
    case SIM_STUCK: return "stuck";
    case SIM_TIPPED: return "tipped";
    case SIM_UNSTABLE: return "unstable";
    case SIM_TIMEOUT: return "timeout";
    case SIM_LEFT_TERRAIN: return "left_terrain";
    case SIM_INTERRUPTED: return "interrupted";
  }
  return "unknown";
}

SimRun *sim_run_create(const SimRover *rv, const SimScenario *sc, const SimRunOptions *opt,
                       char *err, size_t err_size) {
  SimRun *run = calloc(1, sizeof *run);
  if (!run) {
    snprintf(err, err_size, "out of memory creating the run");
    return NULL;
  }
  run->rv = rv;
  run->sc = sc;
  if (opt) run->opt = *opt;
  /* the step: the scenario's, divided down to the rover's bound when a design needs it
   * (a lighter effective wheel mass), unless the caller asked for exactly that step */
  run->dt = sc->dt_s;
  if (!run->opt.unchecked_step) {
    char why[256];
    double dt_max = sim_rover_dt_max(rv, why, sizeof why);
    if (sc->dt_s > dt_max && run->opt.strict_step) {
      snprintf(err, err_size, "time step %g s: expected at most %.4g s, the largest step rover %s is resolved at (%s)",
               sc->dt_s, dt_max, rv->family, why);
      free(run);
      return NULL;
    }
    if (sc->dt_s > dt_max) run->dt = sc->dt_s / ceil(sc->dt_s / dt_max);
  }
  /* the random state is reset too: every run is the same */
  run->world = sim_ode_world_create(sc->solver_iterations);
  run->contact_group = dJointGroupCreate(0);
  run->rigid_group = dJointGroupCreate(0);
  sim_run_set_gravity(run, sc->gravity);
  if (sim_run_build_soil(run, err, err_size)) {
    sim_run_free(run); /* what sim_run_build_soil made so far, and the world */
    return NULL;
  }
  sim_run_start_transform(run);
  sim_run_build_ground(run);
  sim_run_rim_table(run);
  if (sim_run_build_stones(run, err, err_size)) {
    sim_run_free(run);
    return NULL;
  }
  sim_run_build_bodies(run);
  sim_run_build_joints(run);
  sim_run_tree_init(run);
  /* progress is measured along the start heading (along the slope on a slope) */
  double fwd[3] = {1, 0, 0};
  mat3_vec(run->R0, fwd, run->heading);
  double hn = sqrt(vec3_dot(run->heading, run->heading));
  for (int k = 0; k < 3; k++) run->heading[k] /= hn;
  const dReal *p0 = dBodyGetPosition(run->body[0]);
  for (int k = 0; k < 3; k++) run->start_pos[k] = p0[k];
  for (int i = 0; i < run->nsolid; i++) {
    const dReal *v = dBodyGetLinearVel(run->solid[i]);
    for (int k = 0; k < 3; k++) run->vel_prev[i][k] = v[k];
  }
  run->hist_dt = 0.25;
  run->ssm_rad = NAN;
  run->beta = NAN;
  run->m.mass_kg = rv->mass_kg;
  run->m.static_stability_deg = INFINITY;
  run->m.force_angle_min = INFINITY;
  sim_quantile_init(&run->ssm_q, STABILITY_QUANTILE);
  sim_quantile_init(&run->beta_q, STABILITY_QUANTILE);
  run->m.nwheel = rv->nwheel;
  run->m.dt_s = run->dt;
  run->m.outcome = SIM_RUNNING;
  if (sim_run_initial_state(run, err, err_size)) {
    sim_run_free(run);
    return NULL;
  }
  for (int i = 0; i < run->nsolid; i++) {
    const dReal *v = dBodyGetLinearVel(run->solid[i]);
    for (int k = 0; k < 3; k++) run->vel_prev[i][k] = v[k];
  }
  sim_run_warm_up(run);
  sim_health_init(run);
  run->soil_wall_s = 0;
  run->ode_wall_s = 0;
  sim_run_write_header(run);
  run->wall_start = sim_run_now_s();
  run->ode_seed = dRandGetSeed(); /* the run's own random state from here on */
  return run;
}

void sim_run_free(SimRun *run) {
  if (!run) return;
  for (int i = 0; i < run->rv->nbody; i++)
    if (run->geom[i]) dGeomDestroy(run->geom[i]);
  for (int i = 0; i < run->nground; i++) dGeomDestroy(run->ground[i]);
  if (run->hf_data) dGeomHeightfieldDataDestroy(run->hf_data);
  if (run->stone_space) dSpaceDestroy(run->stone_space); /* destroys the stones' geoms */
  free(run->stone_geom);
  free(run->stones);
  terra_hf_free(run->hf);
  sim_run_tree_free(run);
  dJointGroupDestroy(run->contact_group);
  if (run->rigid_group) dJointGroupDestroy(run->rigid_group);
  dWorldDestroy(run->world);
  dCloseODE();
  free(run);
}

double sim_run_time(const SimRun *run) { return run->t; }
const SimMetrics *sim_run_metrics(const SimRun *run) { return &run->m; }

/* a stuck rover with a wheel pressed against a rigid face steeper than 60 deg, carrying load:
 * a step higher than the axle, whose climb turns on the friction, the motors and, at its
 * threshold, the step size and the contact model (README: The solver) */
static void wall_note(const SimRun *run, char *out, size_t out_size) {
  double up[3] = {-run->grav[0] / run->gmag, -run->grav[1] / run->gmag, -run->grav[2] / run->gmag};
  for (int c = 0; c < run->ncontact; c++) {
    int b = run->contact_body[c];
    if (!run->is_wheel[b]) continue;
    double ang = acos(fmax(-1, fmin(1, vec3_dot(run->contact_normal[c], up)))) / SIM_DEG;
    if (ang < 60 || !(fabs(vec3_dot(run->contact_fb[c].f1, run->contact_normal[c])) > 1.0)) continue;
    snprintf(out, out_size, "; wheel %s is against a wall (contact normal %.0f deg from vertical)",
             run->rv->wheel[run->wheel_of[b]].name, ang);
    return;
  }
}

static SimOutcome run_step(SimRun *run) {
  const SimScenario *sc = run->sc;
  const SimRover *rv = run->rv;
  if (run->m.outcome != SIM_RUNNING) return run->m.outcome;
  double h = run->dt;

  /* controllers, contacts, solver */
  sim_run_apply_controls(run);
  int stage = sim_run_drawbar_stage(run);
  if (stage >= 0) {
    /* the drawbar load pulls the chassis back along the start heading */
    double F = sc->drawbar_N[stage];
    dBodyAddForce(run->body[0], -F * run->heading[0], -F * run->heading[1], -F * run->heading[2]);
  }
  sim_run_collide(run);
  double t_ode = sim_run_now_s();
  sim_run_world_step(run, h);
  run->ode_wall_s += sim_run_now_s() - t_ode;
  sim_run_motor_feedback(run);
  run->t += h;
  run->m.steps++;
  if (run->hf && run->grid_has_soft) {
    /* the ruts: each wheel presses the soil behind its lowest point */
    double t_soil = sim_run_now_s();
    for (int w = 0; w < rv->nwheel; w++)
      terra_wheel_deform(run->hf, &run->soils->table, &run->win[w], &run->wst[w], &run->wout[w]);
    run->soil_wall_s += sim_run_now_s() - t_soil;
  }

  /* a broken state ends the run before anything reads it */
  char why[256];
  if (sim_health_check(run, why, sizeof why)) return sim_run_finish(run, SIM_UNSTABLE, why);
  sim_run_read_wheels(run);
  sim_run_contact_states(run);
  sim_run_accelerations(run);
  sim_run_stability(run);

  /* metrics accumulate after the settling phase */
  int driving = run->t > sc->settle_s + 0.5 * h;
  const dReal *p = dBodyGetPosition(run->body[0]);
  /* progress counts from the end of settling */
  if (!driving || !run->drive_started) {
    for (int k = 0; k < 3; k++) run->start_pos[k] = p[k];
    run->drive_started = driving;
  }
  double d[3] = {p[0] - run->start_pos[0], p[1] - run->start_pos[1], p[2] - run->start_pos[2]};
  run->progress_m = vec3_dot(d, run->heading);
  if (driving) {
    /* slip: wheels on the ground that turn or move, while a speed is commanded */
    double v_cmd = sim_run_speed_command(run), v_min = SIM_SLIP_SPEED_SHARE * v_cmd;
    int nsupport = 0;
    for (int w = 0; w < rv->nwheel; w++) {
      double e = fabs(run->w_torque[w] * run->w_omega[w]) * h;
      run->m.energy_J += e;
      if (w < SIM_MAX_WHEEL_METRICS) run->m.wheel_energy_J[w] += e;
      if (run->w_contact[w] == SIM_CONTACT_NONE) continue;
      nsupport++;
      /* the window's travel of rim and centre, and sinkage, while on the ground */
      run->win_rim_m[w] += run->w_rw[w] * h;
      run->win_centre_m[w] += run->w_vx[w] * h;
      run->win_sink_ms[w] += run->w_sinkage[w] * h;
      run->win_contact_s[w] += h;
    }
    run->win_t += h;
    if (run->win_t >= SIM_METRIC_WINDOW_S - 0.5 * h) sim_run_close_window(run, v_min, v_cmd > 0);
    double traction = 0;
    for (int w = 0; w < rv->nwheel; w++) traction += run->w_fh[w];
    /* stability counts while the rover stands on at least three wheels */
    if (nsupport >= 3 && isfinite(run->ssm_rad) && isfinite(run->beta)) {
      if (run->ssm_rad / SIM_DEG < run->m.static_stability_deg)
        run->m.static_stability_deg = run->ssm_rad / SIM_DEG;
      if (run->beta < run->m.force_angle_min) run->m.force_angle_min = run->beta;
      sim_quantile_add(&run->ssm_q, run->ssm_rad / SIM_DEG);
      sim_quantile_add(&run->beta_q, run->beta);
    } else {
      run->unsupported_s += h;
    }
    run->traction_sum += traction;
    run->traction_n++;
    if (stage >= 0) {
      /* the second half of each stage, once the rover has settled to the load */
      double ts = run->t - sc->settle_s - stage * sc->drawbar_stage_s;
      if (ts > 0.5 * sc->drawbar_stage_s) {
        double sl = 0;
        int nc = 0;
        for (int w = 0; w < rv->nwheel; w++)
          if (run->w_contact[w] != SIM_CONTACT_NONE) {
            sl += run->w_slip[w];
            nc++;
          }
        const dReal *v0 = dBodyGetLinearVel(run->body[0]);
        double vv[3] = {v0[0], v0[1], v0[2]};
        run->db_slip[stage] += nc ? sl / nc : 0;
        run->db_dp[stage] += traction;
        run->db_speed[stage] += vec3_dot(vv, run->heading);
        run->db_n[stage]++;
      }
    }
  }

  /* telemetry at its rate */
  if (run->t + 0.5 * h >= run->next_sample_t) {
    sim_run_write_row(run);
    run->next_sample_t += 1.0 / sc->telemetry_hz;
  }

  /* tipped: the chassis' up axis far from vertical */
  const dReal *R = dBodyGetRotation(run->body[0]);
  double up[3] = {R[2], R[6], R[10]};
  double cos_tilt = -vec3_dot(up, run->grav) / run->gmag;
  if (cos_tilt < cos(sc->tipped_deg * SIM_DEG)) {
    snprintf(why, sizeof why, "chassis tilted %.1f deg from vertical (limit %.1f)",
             acos(fmax(-1, fmin(1, cos_tilt))) / SIM_DEG, sc->tipped_deg);
    return sim_run_finish(run, SIM_TIPPED, why);
  }

  /* stuck: too little progress over the window */
  if (driving && run->t >= run->next_hist_t) {
    run->next_hist_t = run->t + run->hist_dt;
    int cap = SIM_PROGRESS_HISTORY;
    int win = (int)ceil(sc->stuck_window_s / run->hist_dt);
    if (win >= cap) win = cap - 1;
    run->hist[run->hist_n % cap] = run->progress_m;
    run->hist_n++;
    double t_ramped = run->t - sc->settle_s - sc->ramp_s;
    if (run->hist_n > win && t_ramped >= sc->stuck_window_s && sc->speed_m_s > 0) {
      double before = run->hist[(run->hist_n - 1 - win) % cap];
      double made = run->progress_m - before;
      double want = sc->stuck_fraction * sc->speed_m_s * win * run->hist_dt;
      if (made < want) {
        int n = snprintf(why, sizeof why, "made %.3f m in the last %.1f s (needs %.3f m)", made,
                         win * run->hist_dt, want);
        wall_note(run, why + n, sizeof why - (size_t)n);
        return sim_run_finish(run, SIM_STUCK, why);
      }
    }
  }

  /* a wheel off the terrain grid: the ground beyond is not the scenario's */
  if (run->hf) {
    for (int w = 0; w < rv->nwheel; w++) {
      const dReal *c = dBodyGetPosition(run->body[rv->wheel[w].body]);
      if (terra_hf_node(run->hf, c[0], c[1]) < 0) {
        snprintf(why, sizeof why, "wheel %d left the terrain grid at (%.2f, %.2f) m", w, c[0], c[1]);
        return sim_run_finish(run, SIM_LEFT_TERRAIN, why);
      }
    }
  }
  if (run->opt.stop && *run->opt.stop) {
    snprintf(why, sizeof why, "interrupted at t = %.3f s", run->t);
    return sim_run_finish(run, SIM_INTERRUPTED, why);
  }

  /* goal, wall clock, duration */
  if (sc->goal_m > 0 && run->progress_m >= sc->goal_m)
    return sim_run_finish(run, SIM_COMPLETED, "reached the goal distance");
  if (sc->max_wall_s > 0 && (run->m.steps % 64) == 0 && sim_run_now_s() - run->wall_start > sc->max_wall_s) {
    snprintf(why, sizeof why, "wall-clock limit of %g s reached at t = %.2f s", sc->max_wall_s, run->t);
    run->wall_limited = 1;
    return sim_run_finish(run, SIM_TIMEOUT, why);
  }
  if (run->t >= sc->duration_s - 0.5 * h) {
    if (sc->goal_m > 0) return sim_run_finish(run, SIM_TIMEOUT, "duration elapsed before the goal");
    return sim_run_finish(run, SIM_COMPLETED, "duration elapsed");
  }
  return SIM_RUNNING;
}

/* a step with the run's own ODE random state, swapped in and out around it */
SimOutcome sim_run_step(SimRun *run) {
  unsigned long outer = dRandGetSeed();
  dRandSetSeed(run->ode_seed);
  SimOutcome o = run_step(run);
  run->ode_seed = dRandGetSeed();
  dRandSetSeed(outer);
  return o;
}

SimOutcome sim_run_to_end(SimRun *run) {
  SimOutcome o;
  while ((o = sim_run_step(run)) == SIM_RUNNING) {
  }
  return o;
}
