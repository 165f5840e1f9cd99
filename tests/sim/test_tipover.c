/* test_tipover.c - lateral tip-over against the closed form, and the static margin on flat
 * ground against the geometry.
 * A rigid rover (passive joints locked) on a lateral slope tips when gravity passes over the
 * line through its downhill contacts: alpha_tip = atan(b/h), b the lateral distance from the
 * CoM to that line, h the CoM height above the ground. A rigid cylindrical wheel touches the
 * ground across its width, so the line is the outer rim edge of the downhill wheels:
 * b = half-track + half the wheel width. The slope is raised by turning gravity about x. */
#include <math.h>
#include <string.h>

#include "ensure.h"
#include "run_internal.h"
#include "testutil.h"

#define DEG (M_PI / 180.0)

/* does the rover tip on a lateral slope of a degrees? the slope is raised smoothly over 2 s
 * (quasi-static), then held 4 s; tipping = the chassis rolled 5 deg relative to the ground */
static int tips_at(const SimRover *rv, int lock, double a) {
  SimScenario *sc = tu_scenario("flat_hard", NULL, 0);
  sc->speed_m_s = 0;
  sc->mu = 3.0; /* tan(60 deg) = 1.7: it tips long before it could slide */
  sc->duration_s = 1e4;
  sc->tipped_deg = 179;
  SimRunOptions opt = {.telemetry = NULL, .lock_passive = lock, .soils = NULL};
  SimRun *run = tu_run(rv, sc, &opt);
  double gm = -sc->gravity[2], t0 = 1.0, ramp = 2.0, hold = 4.0;
  int tipped = 0;
  while (!tipped && run->t < t0 + ramp + hold && sim_run_step(run) == SIM_RUNNING) {
    double f = run->t < t0 ? 0 : fmin(1.0, (run->t - t0) / ramp);
    double ai = f * a * DEG;
    double g[3] = {0, -gm * sin(ai), -gm * cos(ai)};
    sim_run_set_gravity(run, g);
    const dReal *R = dBodyGetRotation(run->body[0]);
    if (fabs(atan2(R[9], R[10]) / DEG) > 5.0) tipped = 1;
  }
  sim_run_free(run);
  sim_scenario_free(sc);
  return tipped;
}

/* the tipping angle by bisection between lo (stands) and hi (tips), to tol degrees */
static double tip_angle(const SimRover *rv, int lock, double lo, double hi, double tol) {
  if (tips_at(rv, lock, lo) || !tips_at(rv, lock, hi)) return NAN;
  while (hi - lo > tol) {
    double mid = 0.5 * (lo + hi);
    if (tips_at(rv, lock, mid)) hi = mid;
    else lo = mid;
  }
  return 0.5 * (lo + hi);
}

static void check_rover(const char *family) {
  SimRover *rv = tu_rover(family, NULL, 0);
  double half_track = 0, w = rv->wheel[0].width_m;
  for (int i = 0; i < rv->nwheel; i++) {
    double y = fabs(rv->body[rv->wheel[i].body].ref[1]);
    if (y > half_track) half_track = y;
  }
  /* downhill side is -y: the line through the outer rims of the right-hand wheels. With
   * unequal tracks the tipping line is the hull edge of the outermost wheels, taken from
   * the first and last wheels on that side. */
  double b = half_track + 0.5 * w + rv->com[1];
  double h = rv->com[2];
  double want = atan(b / h) / DEG;
  double rigid = tip_angle(rv, 1, want - 10, want + 10, 0.1);
  double free_ = tip_angle(rv, 0, want - 30, want + 10, 0.1);
  printf("%s: b = %.4f m, h = %.4f m, atan(b/h) = %.2f deg; locked joints tip at %.2f deg, "
         "free suspension at %.2f deg (suspension changes it by %+.2f deg)\n",
         family, b, h, want, rigid, free_, free_ - rigid);
  /* 1.5 deg (the bound): bisection to 0.1 deg; the contacts sink ~1 mm, which moves
   * the rim edge by less than 0.1 deg; what remains is the solver's friction creep */
  ENSURE(!isnan(rigid));
  ENSURE_NEAR(rigid, want, 1.5);
  ENSURE(!isnan(free_));
  sim_rover_free(rv);
}

/* static_stability_deg on flat ground: min over the support edges of atan(d/h), d the
 * horizontal distance from the CoM to the edge through the outer contact points */
static void check_flat_margin(const char *family) {
  SimRover *rv = tu_rover(family, NULL, 0);
  SimScenario *sc = tu_scenario("flat_hard", NULL, 0);
  sc->duration_s = 6;
  SimRun *run = tu_run(rv, sc, NULL);
  sim_run_to_end(run);
  double xmax = -1e9, xmin = 1e9, ymax = 0, w = rv->wheel[0].width_m;
  for (int i = 0; i < rv->nwheel; i++) {
    const SimBody *b = &rv->body[rv->wheel[i].body];
    if (b->ref[0] > xmax) xmax = b->ref[0];
    if (b->ref[0] < xmin) xmin = b->ref[0];
    if (fabs(b->ref[1]) > ymax) ymax = fabs(b->ref[1]);
  }
  double h = rv->com[2];
  double lon = fmin(atan((xmax - rv->com[0]) / h), atan((rv->com[0] - xmin) / h));
  double lat = atan((ymax + 0.5 * w - fabs(rv->com[1])) / h);
  double want = fmin(lon, lat) / DEG;
  double got = sim_run_metrics(run)->static_stability_deg;
  printf("%s on flat ground: static_stability_deg %.3f, analytic %.3f\n", family, got, want);
  /* 0.5 deg (the bound): driving pitches the chassis by a few hundredths of a degree */
  ENSURE_NEAR(got, want, 0.5);
  sim_run_free(run);
  sim_scenario_free(sc);
  sim_rover_free(rv);
}

int main(int argc, char **argv) {
  const char *family = argc > 1 ? argv[1] : "exomars";
  check_flat_margin(family);
  check_rover(family);
  return ENSURE_DONE();
}
