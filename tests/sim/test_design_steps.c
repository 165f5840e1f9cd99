/* test_design_steps.c - the steps a search runs at converge over its design space, not only on
 * the default design: random designs of exomars_robust (its variables and bounds, and each
 * case with its overrides and its dt_s, read from assets/problems/exomars_robust.json), each
 * case at its step and at half of it, end with the same outcome and an average power within
 * 4 %.
 *   Measured over 30 designs (60 on the stone fields) at each case's step against half of it:
 * step_down at 5 ms 0.5 % apart in the median, 2.0 % at worst; plane_step (0.1 m) at 10 ms
 * 0.05 %, 0.2 %; gaussian_stones at 7.5 ms 0.3 %, 3.5 %; plane_stones at 7.5 ms 0.1 %, 0.9 %.
 * At 10 ms one gaussian_stones design of 60 read 12 % low (4.15 W; 4.67, 4.76, 4.72, 4.71 W at
 * 7.5, 5, 2.5, 1.25 ms). On plane_stones at 5 ms, with ODE's dense solve, whose friction bound
 * is mu times the push it has when it reaches the friction row, the median was 1.2 % and the
 * worst 13 %; without the wheel-stone contact checked along the axle one design of 30 ended
 * "unstable" at half the step, deep in a stone it was not touching.
 *   And two designs of an exomars_robust search that ODE's cylinder-convex collider ended
 * unstable on plane_stones (wheel_rl 35.7 mm, wheel_ml 36.4 mm "deep" in a stone beside the
 * wheel and under a millimetre from it) complete, with the wheel-stone contact checked along
 * the axle (run_contacts.c). */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ensure.h"
#include "optim.h"
#include "scenario.h"
#include "testutil.h"

#define DESIGNS 8
#define MAX_VARS 16

#define MAX_CASES 8
#define MAX_SETS 8

typedef struct Case {
  char scenario[512]; /* OptimCase.scenario: a name in assets/scenarios */
  SimOverride set[MAX_SETS];
  int nset;
  double dt_s; /* 0: the scenario's */
} Case;

static double run(const Case *k, const SimOverride *ovr, int novr, double dt_scale, SimOutcome *out) {
  SimRover *rv = tu_rover("exomars", ovr, novr);
  SimScenario *sc = tu_scenario(k->scenario, k->set, k->nset);
  if (k->dt_s > 0) sc->dt_s = k->dt_s;
  sc->dt_s *= dt_scale;
  SimSoilSet *soils = tu_soils(sc, 0);
  SimRunOptions o = {.soils = soils};
  SimRun *r = tu_run(rv, sc, &o);
  sim_run_to_end(r);
  const SimMetrics *m = sim_run_metrics(r);
  *out = m->outcome;
  double p = m->avg_power_W;
  sim_run_free(r);
  if (soils) sim_soil_set_free(soils);
  sim_scenario_free(sc);
  sim_rover_free(rv);
  return p;
}

int main(void) {
  char path[1024];
  snprintf(path, sizeof path, "%s/problems/exomars_robust.json", ROVERLAB_ASSETS_BUILD);
  /* the problem as the search reads it (optim_problem_load): its variables, and each case's
   * scenario, overrides and step */
  char err[2048];
  OptimProblem *p = optim_problem_load(path, err, sizeof err);
  if (!p) {
    fprintf(stderr, "%s\n", err);
    return EXIT_FAILURE;
  }
  int nv = p->nvar, nk = p->ncase;
  ENSURE(nv > 0 && nv <= MAX_VARS);
  ENSURE(nk > 0 && nk <= MAX_CASES);
  Case k[MAX_CASES];
  memset(k, 0, sizeof k);
  for (int c = 0; c < nk && c < MAX_CASES; c++) {
    const cJSON *set = cJSON_GetObjectItemCaseSensitive(p->cases[c].json, "set"), *it;
    snprintf(k[c].scenario, sizeof k[c].scenario, "%s", p->cases[c].scenario);
    k[c].dt_s = p->cases[c].dt_s;
    cJSON_ArrayForEach(it, set) {
      if (k[c].nset == MAX_SETS) break;
      snprintf(k[c].set[k[c].nset].name, sizeof k[c].set[0].name, "%s", it->string);
      k[c].set[k[c].nset++].value = it->valuedouble;
    }
  }
  unsigned long long s = 0x9E3779B97F4A7C15ULL;
  double worst[MAX_CASES] = {0}, sum[MAX_CASES] = {0};
  int completed[MAX_CASES] = {0};
  for (int d = 0; d < DESIGNS; d++) {
    SimOverride ovr[MAX_VARS];
    for (int v = 0; v < nv; v++) {
      s ^= s << 13;
      s ^= s >> 7;
      s ^= s << 17;
      double u = (double)(s >> 11) / 9007199254740992.0;
      snprintf(ovr[v].name, sizeof ovr[v].name, "%s", p->vars[v].name);
      ovr[v].value = p->vars[v].min + u * (p->vars[v].max - p->vars[v].min);
    }
    for (int c = 0; c < nk && c < MAX_CASES; c++) {
      SimOutcome o1, o2;
      double p1 = run(&k[c], ovr, nv, 1.0, &o1), p2 = run(&k[c], ovr, nv, 0.5, &o2);
      double rel = fabs(p1 - p2) / p2;
      printf("design %d on %s: %s %.4f W at the step, %s %.4f W at half of it (%.2f %%)\n", d,
             k[c].scenario, sim_outcome_name(o1), p1, sim_outcome_name(o2), p2, 100 * rel);
      ENSURE(o1 == o2);
      if (o1 != SIM_COMPLETED || o2 != SIM_COMPLETED) continue;
      completed[c]++;
      sum[c] += rel;
      if (rel > worst[c]) worst[c] = rel;
      ENSURE(rel < 0.04);
    }
  }
  static const double beside[2][7] = {
      {0.133465611337, 0.0851053677589, 1.56259275761, 0.624780730199, -0.536739682719,
       0.396972310043, 0.475928246647},
      {0.130428660417, 0.109055031068, 1.52912462045, 0.611479717535, -0.575991479078,
       0.582630310258, 0.600429865656}};
  static const char *const beside_names[7] = {"wheel_radius", "wheel_width", "track",
                                              "side_bogie_length", "rear_bogie_x",
                                              "pivot_height", "com_height"};
  for (int d = 0; d < 2; d++) {
    SimOverride ovr[7];
    for (int v = 0; v < 7; v++) {
      snprintf(ovr[v].name, sizeof ovr[v].name, "%s", beside_names[v]);
      ovr[v].value = beside[d][v];
    }
    SimOutcome o;
    Case stones = {.scenario = "plane_stones"};
    for (int c = 0; c < nk && c < MAX_CASES; c++)
      if (strcmp(k[c].scenario, "plane_stones") == 0) stones = k[c];
    double pw = run(&stones, ovr, 7, 1.0, &o);
    printf("design beside a stone %d: %s, %.3f W\n", d + 1, sim_outcome_name(o), pw);
    ENSURE(o == SIM_COMPLETED);
  }
  for (int c = 0; c < nk && c < MAX_CASES; c++) {
    printf("%s: %d of %d designs completed at both steps; power apart by %.2f %% on average, "
           "%.2f %% at worst\n", k[c].scenario, completed[c], DESIGNS,
           100 * sum[c] / (completed[c] ? completed[c] : 1), 100 * worst[c]);
    ENSURE(completed[c] >= DESIGNS - 1); /* the space is mostly feasible: 1,890 of 1,900 completed */
  }
  optim_problem_free(p);
  return ENSURE_DONE();
}
