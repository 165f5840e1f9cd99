/* test_soft_soil.c - the wheel-soil contact in the dynamic simulation, held against the soil
 * model's own quasi-static solution and against conservation:
 *   wheelbed   the dynamic single-wheel test bed equals the quasi-static steady state (3 %)
 *   rest       a rover at rest on flat_soft: each wheel sinks as one wheel at its own load (5 %)
 *   multipass  middle and rear wheels add less sinkage than the front wheel made
 *   volume     deformation conserves the soil volume (2 % of what it moved)
 *   slope      on slope_soft the slip rises with the angle; beyond its limit the rover digs in
 *              and ends stuck
 *   park       parked across a 15 deg soft side slope the rover stays put: the lateral shear
 *              near rest follows the shear displacement, not a slip angle
 * Usage: test_soft_soil CASE */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ensure.h"
#include "run_internal.h"
#include "testutil.h"
#include "wheelbed.h"

/* ---- the dynamic test bed against the quasi-static solution ------------------------------ */
static void wheelbed(void) {
  const char *dirs[] = {ROVERLAB_PLUGINS_BUILD, NULL};
  char err[2048];
  for (int textbook = 1; textbook >= 0; textbook--) {
    SimSoilSetRequest req = {.assets_dir = ROVERLAB_ASSETS_BUILD, .plugin_dirs = dirs,
                             .soil = "lete_sand", .textbook = textbook};
    SimSoilSet *ss = sim_soil_set_load(NULL, &req, err, sizeof err);
    ENSURE(ss != NULL);
    if (!ss) return;
    SimWheelBedSpec sp = sim_wheelbed_defaults();
    sp.duration_s = 12;
    const double slips[] = {0.1, 0.2, 0.4, 0.6, 0.8};
    for (int i = 0; i < 5; i++) {
      SimWheelBedPoint p;
      ENSURE(sim_wheelbed_run(&sp, ss, slips[i], &p, err, sizeof err) == 0);
      ENSURE(p.steady_ok);
      double W = sp.load_N;
      printf("%s s %.1f: sinkage %.3f mm (steady %.3f), DP %.3f N (%.3f), T %.4f N m (%.4f), "
             "slip seen %.4f\n", textbook ? "textbook" : "defaults", slips[i], 1e3 * p.sinkage_m,
             1e3 * p.steady_sinkage_m, p.drawbar_pull_N, p.steady_drawbar_pull_N, p.torque_Nm,
             p.steady_torque_Nm, p.slip_measured);
      /* 3 % (the bound). DP crosses zero at low slip, so it is held to 3 % of the
       * load (REFERENCES Part C: compare DP/W with an absolute tolerance). The support must
       * carry the load exactly on average (0.5 %: the averaging window's residual bounce). */
      ENSURE_NEAR(p.sinkage_m / p.steady_sinkage_m, 1.0, 0.03);
      ENSURE_NEAR(p.torque_Nm / p.steady_torque_Nm, 1.0, 0.03);
      ENSURE_NEAR(p.drawbar_pull_N / W, p.steady_drawbar_pull_N / W, 0.03);
      ENSURE_NEAR(p.fz_N / W, 1.0, 0.005);
      ENSURE_NEAR(p.slip_measured, slips[i], 0.01);
    }
    sim_soil_set_free(ss);
  }
}

/* a soft scenario's run, with its soils; the caller frees both */
static SimRun *soft_run(SimScenario *sc, SimSoilSet **ss, SimRover **rv) {
  *rv = tu_rover(sc->rover, NULL, 0);
  *ss = tu_soils(sc, 0);
  SimRunOptions opt = {.telemetry = NULL, .lock_passive = 0, .soils = *ss};
  return tu_run(*rv, sc, &opt);
}

/* ---- at rest: each wheel sinks as one wheel under its own load --------------------------- */
static void rest(void) {
  SimScenario *sc = tu_scenario("flat_soft", NULL, 0);
  sc->speed_m_s = 0;
  sc->duration_s = 8;
  SimSoilSet *ss;
  SimRover *rv;
  SimRun *run = soft_run(sc, &ss, &rv);
  /* average the last 2 s */
  double fz[SIM_MAX_WHEELS] = {0}, z[SIM_MAX_WHEELS] = {0};
  int n = 0;
  while (sim_run_step(run) == SIM_RUNNING)
    if (run->t > sc->duration_s - 2) {
      for (int w = 0; w < rv->nwheel; w++) {
        fz[w] += run->w_fz[w];
        z[w] += run->w_sinkage[w];
      }
      n++;
    }
  double total = 0;
  for (int w = 0; w < rv->nwheel; w++) {
    fz[w] /= n;
    z[w] /= n;
    total += fz[w];
    /* one wheel at rest (symmetric arc, no slip) on the same soil at the same load */
    TerraSteady st;
    ENSURE(terra_wheel_steady(&ss->table.e[0], &run->win[w], fz[w], 0, 1, &st) == 0);
    printf("%-9s load %6.1f N: sinkage %.3f mm, one wheel at rest %.3f mm (%+.2f %%)\n",
           rv->wheel[w].name, fz[w], 1e3 * z[w], 1e3 * st.sinkage_m,
           100 * (z[w] / st.sinkage_m - 1));
    ENSURE_NEAR(z[w] / st.sinkage_m, 1.0, 0.05); /* the 5 % */
  }
  const double *g = sc->gravity;
  double Mg = rv->mass_kg * sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  printf("sum of wheel loads %.2f N, M g %.2f N\n", total, Mg);
  ENSURE_NEAR(total / Mg, 1.0, 0.005); /* static equilibrium, as on hard ground */
  sim_run_free(run);
  sim_soil_set_free(ss);
  sim_rover_free(rv);
  sim_scenario_free(sc);
}

/* ---- multi-pass: the wheels behind add less than the front wheel made --------------------- */
static void multipass(void) {
  SimScenario *sc = tu_scenario("flat_soft", NULL, 0);
  SimSoilSet *ss;
  SimRover *rv;
  SimRun *run = soft_run(sc, &ss, &rv);
  /* exomars: front, middle, rear wheel on each side share a track; average the last 8 s,
   * when all three roll in the rut the front one makes */
  const char *names[3][2] = {{"fl", "fr"}, {"ml", "mr"},
                             {"rl", "rr"}};
  int idx[3][2];
  for (int a = 0; a < 3; a++)
    for (int s = 0; s < 2; s++) {
      idx[a][s] = -1;
      for (int w = 0; w < rv->nwheel; w++)
        if (strcmp(rv->wheel[w].name, names[a][s]) == 0) idx[a][s] = w;
      ENSURE(idx[a][s] >= 0);
    }
  double z[3] = {0};
  long n = 0;
  while (sim_run_step(run) == SIM_RUNNING)
    if (run->t > sc->duration_s - 8) {
      for (int a = 0; a < 3; a++)
        for (int s = 0; s < 2; s++) z[a] += 0.5 * run->w_sinkage[idx[a][s]];
      n++;
    }
  for (int a = 0; a < 3; a++) z[a] /= n;
  printf("sinkage below the virgin surface: front %.3f mm, middle %.3f mm (adds %.3f), "
         "rear %.3f mm (adds %.3f)\n", 1e3 * z[0], 1e3 * z[1], 1e3 * (z[1] - z[0]), 1e3 * z[2],
         1e3 * (z[2] - z[1]));
  ENSURE(sim_run_metrics(run)->outcome == SIM_COMPLETED);
  ENSURE(z[0] > 0);
  ENSURE(z[1] - z[0] < z[0]);
  ENSURE(z[2] - z[1] < z[0]);
  /* the rut is deeper behind the middle wheel than behind the front one: it does add */
  ENSURE(z[1] >= z[0]);
  sim_run_free(run);
  sim_soil_set_free(ss);
  sim_rover_free(rv);
  sim_scenario_free(sc);
}

/* ---- volume conservation ------------------------------------------------------------------ */
static void volume(void) {
  const char *soils[] = {"lete_sand", "toyoura_sand"};
  for (int k = 0; k < 2; k++) {
    SimScenario *sc = tu_scenario("flat_soft", NULL, 0);
    snprintf(sc->soil, sizeof sc->soil, "%s", soils[k]);
    sc->duration_s = 20;
    SimSoilSet *ss;
    SimRover *rv;
    SimRun *run = soft_run(sc, &ss, &rv);
    double v0 = terra_hf_volume(run->hf);
    sim_run_to_end(run);
    double v1 = terra_hf_volume(run->hf), moved = run->hf->moved_m3;
    printf("%s: volume change %.3e m^3 for %.3e m^3 displaced (%.4f %%), %.3e m^3 off the grid\n",
           soils[k], v1 - v0, moved, 100 * fabs(v1 - v0) / moved, run->hf->lost_m3);
    ENSURE(moved > 1e-4);
    /* 2 %: the bound; what remains is float rounding of the node heights */
    ENSURE(fabs(v1 - v0) <= 0.02 * moved);
    sim_run_free(run);
    sim_soil_set_free(ss);
    sim_rover_free(rv);
    sim_scenario_free(sc);
  }
}

/* ---- a soft slope: slip rises with the angle, then the rover digs in ---------------------- */
static void slope(void) {
  const double angles[] = {0, 5, 10, 20};
  double slip[4], sink[4];
  SimOutcome out[4];
  for (int i = 0; i < 4; i++) {
    SimOverride o = {"slope_deg", angles[i]};
    SimScenario *sc = tu_scenario("slope_soft", &o, 1);
    SimSoilSet *ss;
    SimRover *rv;
    SimRun *run = soft_run(sc, &ss, &rv);
    sim_run_to_end(run);
    const SimMetrics *m = sim_run_metrics(run);
    slip[i] = m->mean_slip;
    sink[i] = m->max_sinkage_m;
    out[i] = m->outcome;
    double Mg_sin = rv->mass_kg * run->gmag * sin(angles[i] * M_PI / 180);
    printf("slope %4.1f deg: %s (%s), mean slip %.3f, max sinkage %.2f mm, distance %.3f m, "
           "traction %.1f N (M g sin = %.1f N)\n", angles[i], sim_outcome_name(m->outcome),
           m->reason, slip[i], 1e3 * sink[i], m->distance_m, m->traction_sum_N, Mg_sin);
    /* climbing at a steady speed the soil's net traction along the slope carries the weight's
     * component (stresses in the local terrain frame): within 5 % (the ramp and settling are
     * in the mean) on the slopes it climbs */
    if (angles[i] > 0 && angles[i] <= 10) ENSURE_NEAR(m->traction_sum_N / Mg_sin, 1.0, 0.05);
    sim_run_free(run);
    sim_soil_set_free(ss);
    sim_rover_free(rv);
    sim_scenario_free(sc);
  }
  for (int i = 0; i < 3; i++) ENSURE(out[i] == SIM_COMPLETED);
  {
    /* downhill the wheels brake (skid) and sink about as on the flat: going down a slope is
     * not taken for the ground falling away under them */
    SimOverride o = {"slope_deg", -10};
    SimScenario *sc = tu_scenario("slope_soft", &o, 1);
    SimSoilSet *ss;
    SimRover *rv;
    SimRun *run = soft_run(sc, &ss, &rv);
    sim_run_to_end(run);
    const SimMetrics *m = sim_run_metrics(run);
    double Mg_sin = rv->mass_kg * run->gmag * sin(10 * M_PI / 180);
    printf("downhill 10 deg: %s, mean signed slip %.3f, max sinkage %.2f mm, traction %.1f N "
           "(-M g sin 10 deg = %.1f N)\n", sim_outcome_name(m->outcome), m->mean_slip_signed,
           1e3 * m->max_sinkage_m, m->traction_sum_N, -Mg_sin);
    ENSURE(m->outcome == SIM_COMPLETED);
    ENSURE(m->mean_slip_signed < 0); /* skid */
    ENSURE(m->mean_slip >= fabs(m->mean_slip_signed));
    ENSURE(m->max_sinkage_m < 1.3 * sink[0]);
    /* the wheels hold the rover back with M g sin(alpha) at constant speed (5 %: the ramp
     * and settling are in the mean) */
    ENSURE_NEAR(m->traction_sum_N / -Mg_sin, 1.0, 0.05);
    sim_run_free(run);
    sim_soil_set_free(ss);
    sim_rover_free(rv);
    sim_scenario_free(sc);
  }
  ENSURE(slip[0] < slip[1] && slip[1] < slip[2]);
  ENSURE(out[3] == SIM_STUCK);
  /* digging in: the stuck rover, spinning its wheels, sinks more than twice as deep as on
   * the flat (slip-sinkage) */
  ENSURE(sink[3] > 2 * sink[0]);
  ENSURE(slip[3] > slip[1]);
}

/* ---- parked on a soft slope: across it, then facing down it ------------------------------- */
static void park_one(double yaw_rad, const char *how) {
  SimOverride o = {"slope_deg", 15};
  SimScenario *sc = tu_scenario("slope_soft", &o, 1);
  sc->start_yaw_rad = yaw_rad; /* the slope rises along +x */
  sc->speed_m_s = 0;
  sc->duration_s = 22;
  SimSoilSet *ss;
  SimRover *rv;
  SimRun *run = soft_run(sc, &ss, &rv);
  double x0 = 0;
  while (sim_run_step(run) == SIM_RUNNING)
    if (fabs(run->t - 2.0) < 0.5 * sc->dt_s) x0 = dBodyGetPosition(run->body[0])[0];
  double x1 = dBodyGetPosition(run->body[0])[0];
  double Mg_sin = rv->mass_kg * run->gmag * sin(15 * M_PI / 180);
  printf("parked %s 15 deg of LETE sand: moved %+.2f mm along x (uphill +) in 20 s (M g sin = %.0f N "
         "held by the soil)\n", how, 1e3 * (x1 - x0), Mg_sin);
  /* 5 mm: a regularised slip at rest let it creep 8.7 mm/s across and 1.35 mm/s down the
   * slope, 170 mm and 27 mm over this time */
  ENSURE(fabs(x1 - x0) < 0.005);
  ENSURE(sim_run_metrics(run)->outcome == SIM_COMPLETED);
  sim_run_free(run);
  sim_soil_set_free(ss);
  sim_rover_free(rv);
  sim_scenario_free(sc);
}

static void park(void) {
  park_one(M_PI / 2, "across");
  park_one(0, "facing up");
}

/* the metrics a search reads move one way with the slope: climbing slope_soft from 0 to 20 deg
 * in steps of 2 deg, the static stability (its 5 % quantile over the supported driving phase)
 * falls, slip and sinkage rise. Noise allowed: 0.5 deg of stability (on the flat the margin
 * wanders 0.1 deg with the bogies' pitch), 0.03 of slip and 0.5 mm of sinkage (a window's
 * mean over a rut whose depth varies by a cell's resolution). Where the rover stops making
 * progress (stuck, it digs in) slip and sinkage have saturated and the run ends when the
 * stuck window has passed, at a depth that varies with it: from there the slip stays above
 * 0.6 and the sinkage above that of the steepest slope climbed */
static void slope_sweep(void) {
  double prev_ssm = INFINITY, prev_slip = -1, prev_sink = -1, climbed_sink = 0;
  int stuck_seen = 0;
  for (int a = 0; a <= 20; a += 2) {
    SimOverride o = {"slope_deg", a};
    SimScenario *sc = tu_scenario("slope_soft", &o, 1);
    SimSoilSet *ss;
    SimRover *rv;
    SimRun *run = soft_run(sc, &ss, &rv);
    sim_run_to_end(run);
    const SimMetrics *m = sim_run_metrics(run);
    printf("slope %2d deg: %-9s static stability p05 %.2f deg (min %.2f), |slip| %.3f, max sinkage %.2f mm\n",
           a, sim_outcome_name(m->outcome), m->static_stability_p05_deg, m->static_stability_deg,
           m->mean_slip, 1e3 * m->max_sinkage_m);
    ENSURE(m->outcome == SIM_COMPLETED || m->outcome == SIM_STUCK);
    ENSURE(m->static_stability_p05_deg < prev_ssm + 0.5);
    if (m->outcome == SIM_STUCK) stuck_seen = 1;
    if (!stuck_seen) {
      ENSURE(m->mean_slip > prev_slip - 0.03);
      ENSURE(m->max_sinkage_m > prev_sink - 5e-4);
      climbed_sink = m->max_sinkage_m;
    } else {
      ENSURE(m->mean_slip > 0.6);
      ENSURE(m->max_sinkage_m > climbed_sink);
    }
    prev_ssm = m->static_stability_p05_deg;
    prev_slip = m->mean_slip;
    prev_sink = m->max_sinkage_m;
    sim_run_free(run);
    sim_soil_set_free(ss);
    sim_rover_free(rv);
    sim_scenario_free(sc);
  }
  ENSURE(prev_ssm < 40); /* the sweep covered the range: 20 deg costs ~20 deg of margin */
}

/* at rest on either level of step_down the rover has the stability of the plain ground it
 * stands on: parked on the 10 deg slope before the drop it has the margin of slope_hard at
 * -10 deg (facing downhill), parked past the drop that of flat_hard, within 0.5 deg (the grid's
 * relief differs from a plane only at the drop; the rigid contacts settle within a millimetre) */
static double rest_margin(const char *scenario, double slope_deg, double x_m) {
  SimOverride o = {"slope_deg", slope_deg};
  SimScenario *sc = tu_scenario(scenario, &o, strcmp(scenario, "flat_hard") ? 1 : 0);
  sc->speed_m_s = 0;
  if (x_m > 0) sc->start[0] = x_m;
  sc->duration_s = sc->settle_s + 3;
  sc->goal_m = 0;
  SimRover *rv = tu_rover("exomars", NULL, 0);
  SimSoilSet *ss = tu_soils(sc, 0);
  SimRunOptions opt = {.soils = ss};
  SimRun *run = tu_run(rv, sc, &opt);
  sim_run_to_end(run);
  const SimMetrics *m = sim_run_metrics(run);
  printf("%-10s at rest at x = %.2f m: %s, static stability %.2f deg (p05 %.2f), force-angle min %.1f N m\n",
         scenario, x_m, sim_outcome_name(m->outcome), m->static_stability_deg,
         m->static_stability_p05_deg, m->force_angle_min);
  ENSURE(m->outcome == SIM_COMPLETED);
  double v = m->static_stability_deg;
  sim_run_free(run);
  sim_soil_set_free(ss);
  sim_rover_free(rv);
  sim_scenario_free(sc);
  return v;
}

static void step_down_rest(void) {
  double flat = rest_margin("flat_hard", 0, 0), slope = rest_margin("slope_hard", -10, 0);
  ENSURE(flat > 50);
  ENSURE(slope < flat - 5);
  ENSURE_NEAR(rest_margin("step_down", 10, 0), slope, 0.5);
  /* past the drop at x = 1.2 m: the rear wheels (0.65 m behind the reference) 0.45 m beyond it */
  ENSURE_NEAR(rest_margin("step_down", 10, 2.3), flat, 0.5);
}

int main(int argc, char **argv) {
  const char *c = argc > 1 ? argv[1] : "";
  if (strcmp(c, "wheelbed") == 0) wheelbed();
  else if (strcmp(c, "rest") == 0) rest();
  else if (strcmp(c, "multipass") == 0) multipass();
  else if (strcmp(c, "volume") == 0) volume();
  else if (strcmp(c, "slope") == 0) slope();
  else if (strcmp(c, "park") == 0) park();
  else if (strcmp(c, "slope_sweep") == 0) slope_sweep();
  else if (strcmp(c, "step_down_rest") == 0) step_down_rest();
  else {
    fprintf(stderr, "usage: test_soft_soil wheelbed|rest|multipass|volume|slope|park|slope_sweep|step_down_rest\n");
    return 2;
  }
  return ENSURE_DONE();
}
