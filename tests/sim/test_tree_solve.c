/* test_tree_solve.c - a run's direct solve on the rover's tree (run_solve.c, treesolve.c)
 * against ODE's dense direct solve (dWorldStep) of the same rows, side by side from the same
 * state:
 *  1. where every row is solved without its bounds or the bounded rows' answer is unique (box
 *     bounds: soft soil), the two runs are one, to the solves' rounding grown over the run:
 *     exomars on flat_hard (hinges, motors, rigid contacts) and flat_soft (terra's contacts);
 *  2. with friction bounded by the push (rigid contacts that slide), ODE's bound is mu times the
 *     push its solve has when it reaches the friction row and the tree's the final push: the
 *     runs part, and each case keeps its outcome and its metrics within the spread between
 *     the default step and half of it;
 *  3. a rover that is not a tree of hinges (rocker_bogie: ball joints, a loop through its
 *     differential) keeps ODE's solve.
 * Every step of the exomars runs is taken on the tree: none declined, and the pivoting settles
 * (its friction bounds follow the pushes) in all but a handful of solves. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ensure.h"
#include "run_internal.h"
#include "testutil.h"

static double apart(const SimRun *a, const SimRun *b) {
  double worst = 0;
  for (int i = 0; i < a->nsolid; i++) {
    const dReal *p = dBodyGetPosition(a->solid[i]), *q = dBodyGetPosition(b->solid[i]);
    for (int k = 0; k < 3; k++)
      if (fabs(p[k] - q[k]) > worst) worst = fabs(p[k] - q[k]);
  }
  return worst;
}

typedef struct Side {
  int tree_on;
  long steps, tree_steps, declined, frozen, guess_held, guess_failed;
  double apart_m, power[2]; /* tree, ODE [W] */
  SimOutcome outcome[2];
} Side;

static Side side_by_side(const char *family, const char *name, double t_end) {
  SimRover *rv = tu_rover(family, NULL, 0);
  SimScenario *sc = tu_scenario(name, NULL, 0);
  if (t_end > 0) sc->duration_s = t_end;
  SimSoilSet *soils = tu_soils(sc, 0);
  SimRunOptions oa = {.soils = soils}, ob = {.ode_solve = 1, .soils = soils};
  SimRun *a = tu_run(rv, sc, &oa), *b = tu_run(rv, sc, &ob);
  Side r = {0};
  SimOutcome oa_ = SIM_RUNNING, ob_ = SIM_RUNNING;
  while (oa_ == SIM_RUNNING || ob_ == SIM_RUNNING) {
    if (oa_ == SIM_RUNNING) oa_ = sim_run_step(a);
    if (ob_ == SIM_RUNNING) ob_ = sim_run_step(b);
    if (oa_ == SIM_RUNNING && ob_ == SIM_RUNNING) {
      double d = apart(a, b);
      if (d > r.apart_m) r.apart_m = d;
    }
  }
  r.tree_on = a->tree_on;
  r.steps = a->m.steps;
  r.tree_steps = a->tree_steps;
  r.declined = a->tree_declined;
  r.frozen = a->tree_frozen;
  r.guess_held = a->tree_guess[0];
  r.guess_failed = a->tree_guess[1];
  r.outcome[0] = sim_run_metrics(a)->outcome;
  r.outcome[1] = sim_run_metrics(b)->outcome;
  r.power[0] = sim_run_metrics(a)->avg_power_W;
  r.power[1] = sim_run_metrics(b)->avg_power_W;
  ENSURE(b->tree_on == 0 && b->tree_steps == 0);
  printf("%s on %s: %s; %ld of %ld steps on the tree, %ld declined, %ld solves with friction "
         "bounds frozen, guesses held in %ld and failed in %ld; runs %.3g m apart at most; power "
         "%.4f W (tree) and %.4f W (ODE)\n",
         family, name, r.tree_on ? "a tree" : "not a tree", r.tree_steps, r.steps, r.declined,
         r.frozen, r.guess_held, r.guess_failed, r.apart_m, r.power[0], r.power[1]);
  sim_run_free(a);
  sim_run_free(b);
  if (soils) sim_soil_set_free(soils);
  sim_scenario_free(sc);
  sim_rover_free(rv);
  return r;
}

int main(void) {
  /* 1. the same runs: 1.4e-15 m and 3.8e-13 m measured; a row solved differently parts them
   * by a contact's compression (1e-3 m) or a wheel's sinkage within a few steps */
  Side f = side_by_side("exomars", "flat_hard", 8.0);
  ENSURE(f.tree_on && f.declined == 0 && f.tree_steps >= f.steps);
  ENSURE(f.apart_m < 1e-9);
  Side s = side_by_side("exomars", "flat_soft", 20.0);
  ENSURE(s.tree_on && s.declined == 0 && s.tree_steps >= s.steps);
  ENSURE(s.apart_m < 1e-9);

  /* 2. friction on the push: three of exomars_robust's cases to the end. The outcome is the
   * same, the power within 3 %: ODE's own error at the default step. Measured, average power
   * at 5, 2.5 and 1.25 ms: tree step_down 10.035, 10.062, 10.062 W, plane_stones 3.253,
   * 3.255, 3.255 W, gaussian_stones 3.540, 3.537, 3.536 W; ODE at 5 and 2.5 ms 9.867 and
   * 9.957, 3.170 and 3.222, 3.542 and 3.542 W (2.6 % below the tree's converged figure) */
  const char *cases[] = {"step_down", "gaussian_stones", "plane_stones"};
  for (int c = 0; c < 3; c++) {
    Side r = side_by_side("exomars", cases[c], 0);
    ENSURE(r.tree_on && r.declined == 0);
    ENSURE(r.outcome[0] == r.outcome[1]);
    ENSURE_NEAR(r.power[0], r.power[1], 0.03 * r.power[1]);
    ENSURE(r.frozen * 100 <= r.steps); /* the pivoting settles in 99 % of the solves at least */
  }

  /* 3. not a tree */
  Side rb = side_by_side("rocker_bogie", "flat_hard", 4.0);
  ENSURE(!rb.tree_on && rb.tree_steps == 0);
  ENSURE(rb.apart_m == 0);
  return ENSURE_DONE();
}
