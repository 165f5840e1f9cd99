/* test_tree_solve.c - the direct solve on the rover's tree (run_solve.c, treesolve.c) against
 * ODE's own direct solve (dWorldStep) of the same rows. */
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

static void side_by_side(const char *family, const char *name, double t_end) {
  SimRover *rv = tu_rover(family, NULL, 0);
  SimScenario *sc = tu_scenario(name, NULL, 0);
  SimSoilSet *soils = tu_soils(sc, 0);
  SimRunOptions oa = {.soils = soils}, ob = {.ode_solve = 1, .soils = soils};
  SimRun *a = tu_run(rv, sc, &oa), *b = tu_run(rv, sc, &ob);
  double worst = 0;
  long first = -1;
  while (a->t < t_end - 1e-9 && sim_run_step(a) == SIM_RUNNING && sim_run_step(b) == SIM_RUNNING) {
    double d = apart(a, b);
    if (d > 1e-9 && first < 0) first = a->m.steps;
    if (d > worst) worst = d;
  }
  printf("%s on %s: tree %d, %ld steps on the tree, %ld declined; runs %.3g m apart at most, "
         "first beyond 1e-9 m at step %ld of %ld\n",
         family, name, a->tree_on, a->tree_steps, a->tree_declined, worst, first, a->m.steps);
  printf("  per tree step: %.1f rows, %.1f bounded, %.2f passes; %ld solves with friction bounds frozen\n", a->tree_stat[0] / a->tree_steps,
         a->tree_stat[1] / a->tree_steps, a->tree_stat[2] / a->tree_steps, a->tree_frozen);
  sim_run_free(a);
  sim_run_free(b);
  if (soils) sim_soil_set_free(soils);
  sim_scenario_free(sc);
  sim_rover_free(rv);
}

int main(void) {
  side_by_side("exomars", "flat_hard", 8.0);
  side_by_side("exomars", "plane_stones", 60.0);
  side_by_side("exomars", "gaussian_stones", 60.0);
  side_by_side("exomars", "step_down", 60.0);
  return ENSURE_DONE();
}
