/* test_statics.c - static equilibrium on flat hard ground.
 * (1) sum of wheel normal forces = M g; (2) for exomars, each wheel's load equals the statics
 * of the 3-bogie geometry: six unknown loads, three rigid-body equations of the whole rover
 * and one moment balance per bogie about its pivot axis (the 3-bogie layout is statically
 * determinate), all computed here from the model's part masses, CoMs and pivot positions. */
#include <math.h>
#include <string.h>

#include "ensure.h"
#include "run_internal.h"
#include "testutil.h"

/* wheel loads averaged over the last second of a 4 s rest */
static void rest_loads(const char *family, double *loads, double *sum_fx_abs, SimRover **out_rv,
                       double *g_out) {
  SimRover *rv = tu_rover(family, NULL, 0);
  SimScenario *sc = tu_scenario("flat_hard", NULL, 0);
  sc->speed_m_s = 0;
  sc->duration_s = 4.0;
  sc->settle_s = 3.9;
  SimRun *run = tu_run(rv, sc, NULL);
  int n = 0;
  memset(loads, 0, sizeof(double) * SIM_MAX_WHEELS);
  *sum_fx_abs = 0;
  while (sim_run_step(run) == SIM_RUNNING) {
    if (run->t < 3.0) continue;
    for (int w = 0; w < rv->nwheel; w++) {
      loads[w] += run->w_fz[w];
      *sum_fx_abs += fabs(run->w_fx[w]);
    }
    n++;
  }
  for (int w = 0; w < rv->nwheel; w++) loads[w] /= n;
  *sum_fx_abs /= n;
  *g_out = -sc->gravity[2];
  ENSURE(sim_run_metrics(run)->outcome == SIM_COMPLETED);
  sim_run_free(run);
  sim_scenario_free(sc);
  *out_rv = rv;
}

/* first-moment sums of the bodies of a subsystem: mass and mass * coordinate */
static void moments(const SimRover *rv, const int *in, double *m, double *mx, double *my) {
  *m = *mx = *my = 0;
  for (int b = 0; b < rv->nbody; b++) {
    if (!in[b]) continue;
    *m += rv->body[b].mass_kg;
    *mx += rv->body[b].mass_kg * rv->body[b].com[0];
    *my += rv->body[b].mass_kg * rv->body[b].com[1];
  }
}

/* marks a body and everything hanging from it, not crossing `stop` */
static void mark_subtree(const SimRover *rv, int b, int *in) {
  in[b] = 1;
  for (int j = 0; j < rv->njoint; j++)
    if (rv->joint[j].parent == b && !in[rv->joint[j].child]) mark_subtree(rv, rv->joint[j].child, in);
}

static int joint_named(const SimRover *rv, const char *name) {
  for (int j = 0; j < rv->njoint; j++)
    if (strcmp(rv->joint[j].name, name) == 0) return j;
  return -1;
}

static void check_total(const char *family) {
  double loads[SIM_MAX_WHEELS], fx, g;
  SimRover *rv;
  rest_loads(family, loads, &fx, &rv, &g);
  double sum = 0;
  for (int w = 0; w < rv->nwheel; w++) sum += loads[w];
  double mg = rv->mass_kg * g;
  printf("%s: sum Fz = %.3f N, M g = %.3f N (%.3f %%), mean |Fx| per wheel %.3f N\n", family, sum,
         mg, 100 * (sum - mg) / mg, fx / rv->nwheel);
  /* the 0.5 %: at rest nothing but the contacts carries the weight */
  ENSURE_NEAR(sum, mg, 0.005 * mg);
  sim_rover_free(rv);
}

static void check_exomars(void) {
  double loads[SIM_MAX_WHEELS], fx, g;
  SimRover *rv;
  rest_loads("exomars", loads, &fx, &rv, &g);
  /* the six wheels, their contact points under the wheel centres */
  double x[6], y[6];
  for (int w = 0; w < 6; w++) {
    const SimBody *b = &rv->body[rv->wheel[w].body];
    x[w] = b->ref[0];
    y[w] = b->ref[1];
  }
  double A[8][8] = {{0}}, rhs[8] = {0}, N[8];
  /* whole rover: vertical force and moments about the x and y axes through the origin */
  for (int w = 0; w < 6; w++) {
    A[0][w] = 1;
    A[1][w] = y[w];
    A[2][w] = x[w];
  }
  rhs[0] = rv->mass_kg * g;
  rhs[1] = rv->mass_kg * g * rv->com[1];
  rhs[2] = rv->mass_kg * g * rv->com[0];
  /* each bogie: moment about its pivot axis of its wheel loads and its own weight */
  const char *pivots[3] = {"side_pivot_l", "side_pivot_r", "rear_pivot"};
  for (int k = 0; k < 3; k++) {
    int j = joint_named(rv, pivots[k]);
    ENSURE(j >= 0);
    const SimJoint *jt = &rv->joint[j];
    int in[SIM_MAX_BODIES] = {0};
    mark_subtree(rv, jt->child, in);
    double m, mx, my;
    moments(rv, in, &m, &mx, &my);
    int row = 3 + k;
    /* a pivot about y balances moments in x; about x balances moments in y */
    int about_y = fabs(jt->axis[1]) > 0.9;
    for (int w = 0; w < 6; w++) {
      if (!in[rv->wheel[w].body]) continue;
      A[row][w] = about_y ? x[w] - jt->anchor[0] : y[w] - jt->anchor[1];
    }
    rhs[row] = g * (about_y ? mx - m * jt->anchor[0] : my - m * jt->anchor[1]);
  }
  ENSURE(tu_solve(6, A, rhs, N) == 0);
  double mean = rv->mass_kg * g / 6;
  for (int w = 0; w < 6; w++) {
    printf("exomars wheel %s: simulated %.2f N, 3-bogie statics %.2f N (%+.2f %%)\n",
           rv->wheel[w].name, loads[w], N[w], 100 * (loads[w] - N[w]) / N[w]);
    /* 1.5 % of the mean wheel load: the horizontal contact forces locked in when the rover
     * lands are statically indeterminate; their moment arm about the pivots (0.45 m) moves
     * load between the wheels of a bogie. The printed mean |Fx| bounds that effect. */
    ENSURE_NEAR(loads[w], N[w], 0.015 * mean);
  }
  sim_rover_free(rv);
}

int main(void) {
  check_total("exomars");
  check_total("rocker_bogie");
  check_total("four_wheel");
  check_exomars();
  return ENSURE_DONE();
}
