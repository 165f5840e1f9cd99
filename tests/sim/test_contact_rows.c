/* test_contact_rows.c - rigid contacts solved without their bounds where they stay within them
 * (run_contacts.c): the same motion as with ODE's contact joints.
 *  1. Within the bounds: exomars settling and driving on flat rigid ground, where every contact
 *     pushes and holds within its friction, moves as with contact joints to rounding. Both runs
 *     start from the same state; the two solves differ only in their elimination order.
 *  2. Beyond them: exomars standing on a rigid 30 deg slope with a friction of 0.35 slides
 *     down (tan 30 deg = 0.58). The unbounded solves end beyond the friction bound, the steps are
 *     solved again with contact joints, and the slide is the contact joints' slide. */
#include <math.h>
#include <stdio.h>

#include "ensure.h"
#include "run_internal.h"
#include "testutil.h"

/* the largest distance between the two runs' solids [m] */
static double apart(const SimRun *a, const SimRun *b) {
  double worst = 0;
  for (int i = 0; i < a->nsolid; i++) {
    const dReal *p = dBodyGetPosition(a->solid[i]), *q = dBodyGetPosition(b->solid[i]);
    double d = sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                    (p[2] - q[2]) * (p[2] - q[2]));
    if (d > worst) worst = d;
  }
  return worst;
}

/* what the side-by-side runs measured: a is solved with unbounded contact rows, b with
 * contact joints */
typedef struct Pair {
  double apart_m;             /* the largest distance between their solids over the run */
  double travel_m;            /* a's chassis travel */
  double accel[2];            /* each chassis' mean acceleration from t = 1 s to the end [m/s^2] */
  long resolves, unbounded_steps, steps;
} Pair;

static double speed(const SimRun *r) {
  const dReal *v = dBodyGetLinearVel(r->body[0]);
  return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

/* runs `name` (exomars) both ways side by side to t_end [s] */
static Pair compare(const char *name, const SimOverride *ovr, int novr, double t_end) {
  SimRover *rv = tu_rover("exomars", NULL, 0);
  SimScenario *sc = tu_scenario(name, ovr, novr);
  SimRun *a = tu_run(rv, sc, NULL), *b = tu_run(rv, sc, NULL);
  b->contacts_bounded = 1;
  Pair pr = {0};
  double p0[3], v1[2] = {0, 0};
  for (int k = 0; k < 3; k++) p0[k] = dBodyGetPosition(a->body[0])[k];
  while (a->t < t_end - 1e-9 && sim_run_step(a) == SIM_RUNNING && sim_run_step(b) == SIM_RUNNING) {
    double d = apart(a, b);
    if (d > pr.apart_m) pr.apart_m = d;
    if (fabs(a->t - 1.0) < 1e-9) {
      v1[0] = speed(a);
      v1[1] = speed(b);
    }
  }
  pr.accel[0] = (speed(a) - v1[0]) / (a->t - 1.0);
  pr.accel[1] = (speed(b) - v1[1]) / (b->t - 1.0);
  const dReal *p = dBodyGetPosition(a->body[0]);
  pr.travel_m = sqrt((p[0] - p0[0]) * (p[0] - p0[0]) + (p[1] - p0[1]) * (p[1] - p0[1]) +
                     (p[2] - p0[2]) * (p[2] - p0[2]));
  pr.resolves = a->contact_resolves;
  pr.unbounded_steps = a->contact_unbounded_steps;
  pr.steps = a->m.steps;
  ENSURE(b->contact_unbounded_steps == 0);
  sim_run_free(a);
  sim_run_free(b);
  sim_scenario_free(sc);
  sim_rover_free(rv);
  return pr;
}

int main(void) {
  /* 1. flat rigid ground: 2 s settling, 6 s driving at flat_hard's 0.02 m/s */
  Pair f = compare("flat_hard", NULL, 0, 8.0);
  printf("flat_hard: %ld of %ld steps solved with unbounded contacts, %ld solved again; "
         "the runs %.3g m apart at most over %.3f m of travel\n",
         f.unbounded_steps, f.steps, f.resolves, f.apart_m, f.travel_m);
  ENSURE(f.unbounded_steps > f.steps / 2); /* the path under test is the one taken */
  ENSURE(f.travel_m > 0.1);
  /* the same solution up to the solves' rounding, grown over 1,600 steps (1.4e-15 m
   * measured); a contact solved differently would part them by its compression, 1e-3 m */
  ENSURE(f.apart_m < 1e-9);

  /* 2. a slope beyond the friction: the rover slides, its wheels held at rest by the motors */
  SimOverride o[] = {{"slope_deg", 30}, {"mu", 0.35}, {"speed", 0}};
  Pair s = compare("slope_hard", o, 3, 4.0);
  double th = 30 * SIM_DEG, g = 3.711, want = g * (sin(th) - 0.35 * cos(th));
  printf("slope_hard 30 deg, mu 0.35: %ld of %ld steps solved again with contact joints, %ld "
         "with unbounded contacts; %.3f m of sliding, the runs %.3g m apart at most; "
         "acceleration from 1 s %.5f and %.5f m/s^2 (Coulomb: %.5f)\n",
         s.resolves, s.steps, s.unbounded_steps, s.travel_m, s.apart_m, s.accel[0], s.accel[1],
         want);
  ENSURE(s.resolves > 0);      /* the solve beyond the bounds was met and taken again */
  ENSURE(s.travel_m > 3.0);    /* it slides: 6.2 m in 4 s */
  /* sliding, both are Coulomb's block on a slope: ODE's friction box ends 0.25 % above mu
   * (its bound is mu times the normal force the solve has when it reaches the friction rows),
   * so the acceleration is 0.4 % below the closed form */
  ENSURE_NEAR(s.accel[0], want, 0.01 * want);
  ENSURE_NEAR(s.accel[1], want, 0.01 * want);
  /* and the same slide: the runs part only in the first steps, where the rover lands on the
   * slope with its wheels spinning (speeds 0.2 % apart at 0.5 s, then the same acceleration) */
  ENSURE_NEAR(s.accel[0], s.accel[1], 1e-4 * want);
  return ENSURE_DONE();
}
