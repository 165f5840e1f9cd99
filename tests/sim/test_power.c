/* test_power.c - drive power up a rigid slope against the energy balance.
 * Climbing at speed v up a slope alpha needs at least M g v sin(alpha): avg_power_W must not
 * be below it. On rigid ground nothing rolls resistively, so the signed wheel work equals the
 * lift work plus what the wheels lose in slip (traction force times slip velocity) plus the
 * kinetic energy gained; the unsigned sum (the metric) exceeds the signed one by the work of
 * wheels that brake while others drive (six speed-controlled wheels on one rigid body). */
#include <math.h>

#include "ensure.h"
#include "run_internal.h"
#include "testutil.h"

static void check(double slope_deg) {
  SimRover *rv = tu_rover("exomars", NULL, 0);
  SimOverride ov = {"slope_deg", slope_deg};
  SimScenario *sc = tu_scenario("slope_hard", &ov, 1);
  SimRun *run = tu_run(rv, sc, NULL);
  double e_abs = 0, e_signed = 0, e_slip = 0, s0 = 0;
  int started = 0;
  double h = sc->dt_s;
  SimOutcome o;
  do {
    o = sim_run_step(run);
    if (run->t <= sc->settle_s + 0.5 * h) continue;
    if (!started) {
      started = 1;
      s0 = run->progress_m;
    }
    for (int w = 0; w < rv->nwheel; w++) {
      double p = run->w_torque[w] * run->w_omega[w];
      e_abs += fabs(p) * h;
      e_signed += p * h;
      /* slip loss: traction force times (r omega - v) at the contact */
      const dReal *v = dBodyGetLinearVel(run->body[rv->wheel[w].body]);
      double ca = cos(sc->ground.slope_rad), sa = sin(sc->ground.slope_rad);
      double vx = v[0] * ca + v[2] * sa; /* along the slope */
      e_slip += run->w_fx[w] * (rv->wheel[w].radius_m * run->w_omega[w] - vx) * h;
    }
  } while (o == SIM_RUNNING);
  const SimMetrics *m = sim_run_metrics(run);
  double g = sqrt(sc->gravity[0] * sc->gravity[0] + sc->gravity[2] * sc->gravity[2]);
  double ds = run->progress_m - s0, T = run->t - sc->settle_s;
  double e_lift = rv->mass_kg * g * sin(sc->ground.slope_rad) * ds;
  double v = ds / T;
  printf("slope %.0f deg: v = %.4f m/s, avg_power_W %.3f, M g v sin(a) %.3f W; signed %.3f W, "
         "slip %.3f W, braking wheels %.3f W\n",
         slope_deg, v, m->avg_power_W, e_lift / T, e_signed / T, e_slip / T,
         (e_abs - e_signed) / T);
  ENSURE(m->outcome == SIM_COMPLETED);
  ENSURE_NEAR(m->avg_power_W, e_abs / T, 1e-9 * e_abs / T + 1e-12);
  /* the bound of the issue, with no tolerance */
  ENSURE(m->avg_power_W >= e_lift / T);
  /* energy balance: signed work = lift + slip loss (+ kinetic energy of the start, which is
   * under 0.01 J here). 3 %: the contact's soft damping and the solver's friction creep */
  ENSURE_NEAR(e_signed, e_lift + e_slip, 0.03 * e_lift);
  sim_run_free(run);
  sim_scenario_free(sc);
  sim_rover_free(rv);
}

int main(void) {
  check(10);
  check(20);
  return ENSURE_DONE();
}
