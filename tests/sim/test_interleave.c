/* test_interleave.c - two live runs in one process, stepped in turn, each give exactly the
 * numbers of its solo run: every run carries its own copy of ODE's process-wide random state
 * (QuickStep reorders its rows with it) and swaps it in around its step. Also: a foreign use
 * of ODE's random state between the steps leaves a run's numbers alone, and the state does
 * matter (a run given another one mid-way ends elsewhere), so the comparisons can fail. */
#include <ode/ode.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ensure.h"
#include "run_internal.h"
#include "testutil.h"

#define STEPS 1500

/* what a run's steps accumulate, and where its chassis is */
typedef struct Result {
  double v[8];
  double wheel[SIM_MAX_WHEEL_METRICS];
  long steps;
} Result;

static void result_of(const SimRun *run, Result *r) {
  const SimMetrics *m = sim_run_metrics(run);
  memset(r, 0, sizeof *r);
  const dReal *p = dBodyGetPosition(run->body[0]);
  double v[8] = {m->energy_J, run->progress_m, m->static_stability_deg, m->force_angle_min,
                 m->traction_sum_N, p[0], p[1], p[2]};
  memcpy(r->v, v, sizeof v);
  memcpy(r->wheel, m->wheel_energy_J, sizeof r->wheel);
  r->steps = m->steps;
}

static int same(const Result *a, const Result *b) {
  return a->steps == b->steps && memcmp(a->v, b->v, sizeof a->v) == 0 &&
         memcmp(a->wheel, b->wheel, sizeof a->wheel) == 0;
}

typedef struct Case {
  SimRover *rv;
  SimScenario *sc;
} Case;

static Case make(const char *family, const char *scenario) {
  Case c = {tu_rover(family, NULL, 0), tu_scenario(scenario, NULL, 0)};
  c.sc->duration_s = 60; /* longer than the steps taken: no run ends on its own */
  c.sc->solver_direct = 0; /* QuickStep, the solver that draws on the random state */
  return c;
}

static void drop(Case *c) {
  sim_rover_free(c->rv);
  sim_scenario_free(c->sc);
}

/* STEPS steps alone; `foreign` draws on ODE's random state between the steps, `swap_at`
 * (> 0) gives the run another random state at that step */
static void solo(const Case *c, int foreign, int swap_at, Result *r) {
  SimRun *run = tu_run(c->rv, c->sc, NULL);
  for (int i = 0; i < STEPS; i++) {
    if (foreign) dRandSetSeed((unsigned long)dRandInt(1 << 20) * 7919u + 1u);
    if (swap_at > 0 && i == swap_at) run->ode_seed = run->ode_seed * 69069u + 12345u;
    sim_run_step(run);
  }
  result_of(run, r);
  sim_run_free(run);
}

int main(void) {
  Case a = make("exomars", "slope_hard");
  Case b = make("rocker_bogie", "plane_stones");
  Result ra, rb, ia, ib, fa, sa;
  solo(&a, 0, 0, &ra);
  solo(&b, 0, 0, &rb);
  printf("solo: slope_hard %.9f J, %.9f m; plane_stones %.9f J, %.9f m\n", ra.v[0], ra.v[1],
         rb.v[0], rb.v[1]);

  /* both live, stepped in turn; the second is created while the first is under way */
  SimRun *x = tu_run(a.rv, a.sc, NULL);
  for (int i = 0; i < 10; i++) sim_run_step(x);
  SimRun *y = tu_run(b.rv, b.sc, NULL);
  for (int i = 10; i < STEPS; i++) {
    sim_run_step(x);
    sim_run_step(y);
  }
  for (int i = 0; i < 10; i++) sim_run_step(y);
  result_of(x, &ia);
  result_of(y, &ib);
  sim_run_free(x);
  sim_run_free(y);
  printf("in turn: slope_hard %.9f J, %.9f m; plane_stones %.9f J, %.9f m\n", ia.v[0],
         ia.v[1], ib.v[0], ib.v[1]);
  ENSURE(ra.steps == STEPS && rb.steps == STEPS);
  ENSURE(same(&ia, &ra));
  ENSURE(same(&ib, &rb));

  /* others drawing on ODE's random state between the steps change nothing */
  solo(&a, 1, 0, &fa);
  ENSURE(same(&fa, &ra));

  /* the random state matters: another one from step 200 on gives other numbers */
  solo(&a, 0, 200, &sa);
  printf("another random state from step 200: %.9f J (solo %.9f J)\n", sa.v[0], ra.v[0]);
  ENSURE(!same(&sa, &ra));

  drop(&a);
  drop(&b);
  return ENSURE_DONE();
}
