/* cmd_sim.c - roverlab sim: one headless run of a scenario. */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "common.h"
#include "sim.h"
#include "load_case.h"

void usage_sim(FILE *f) {
  fputs("usage: roverlab sim [SCENARIO] [options]\n\n"
        "Runs one scenario headless (default: flat_hard) and writes DIR/telemetry.csv and\n"
        "DIR/metrics.json.\n\n"
        "options:\n"
        "  --rover F          rover family (exomars, rocker_bogie, four_wheel) or rover file\n"
        "  --soil S           soil (assets/soils name or file) for the whole terrain: makes a\n"
        "                     rigid-ground scenario soft\n"
        "  --model M          soil-contact model for the soft soils (see roverlab plugins)\n"
        "  --variant K        instance K of the scenario's variations (roverlab scenarios F)\n"
        "  --terrain          also write the deformed terrain: DIR/terrain.png (shaded relief),\n"
        "                     DIR/terrain_height.png + .json (a heightmap scenarios can import)\n"
        "  --set name=value   override a design parameter of the rover, a parameter of the\n"
        "                     scenario (e.g. step_height, slope_deg), of the soil (kphi, n,\n"
        "                     phi_deg...) or of its model (rebound...); repeatable\n"
        "  --duration s       simulated time [s]\n"
        "  --speed m/s        commanded speed [m/s], 0 to stand still; at most the motors'\n"
        "                     top speed (the same as --set speed=...)\n"
        "  --dt s             time step [s]\n"
        "  --solver S         direct (the default: ODE's exact LCP solve of each step) or\n"
        "                     iterative (QuickStep: cheaper on rigid ground, not converged\n"
        "                     on climbs; the scenario key \"solver\" sets it too)\n"
        "  --telemetry-hz N   telemetry rows per simulated second\n"
        "  --max-wall s       wall-clock limit [s]: the run ends \"timeout\" (default: the\n"
        "                     scenario's max_wall_s, else 1800 s)\n"
        "  --out DIR          output folder (default: runs/SCENARIO)\n"
        "  --assets DIR       assets folder (default: $ROVERLAB_ASSETS or the built-in one)\n"
        "  --quiet            print only errors\n\n"
        "SIGINT or SIGTERM end the run after the step under way: the telemetry's last row is\n"
        "complete and metrics.json says \"interrupted\".\n\n"
        "exit codes: 0 a run that ended (completed, stuck, tipped, left_terrain, or timeout\n"
        "before the goal: metrics.json says which), 1 a run with no result (unstable,\n"
        "interrupted, the wall-clock limit) or an output error (a file that cannot be written\n"
        "is named and removed), 2 bad usage or bad input (nothing runs).\n",
        f);
}

int cmd_sim(int argc, char **argv) {
  const char *scenario = NULL, *rover = NULL, *out = NULL, *assets_flag = NULL;
  const char *soil = NULL, *model = NULL, *solver = NULL;
  int variant = 0, terrain = 0;
  double duration = 0, speed = -1, dt = 0, hz = 0, max_wall = 0;
  int quiet = 0;
  SimOverride sets[MAX_SETS];
  int nset = 0;
  char err[2048];
  for (int i = 0; i < argc; i++) {
    const char *a = argv[i];
    const char *val = (i + 1 < argc) ? argv[i + 1] : NULL;
    int takes = strcmp(a, "--rover") == 0 || strcmp(a, "--set") == 0 ||
                strcmp(a, "--duration") == 0 || strcmp(a, "--speed") == 0 ||
                strcmp(a, "--dt") == 0 || strcmp(a, "--out") == 0 ||
                strcmp(a, "--max-wall") == 0 ||
                strcmp(a, "--telemetry-hz") == 0 || strcmp(a, "--assets") == 0 ||
                strcmp(a, "--soil") == 0 || strcmp(a, "--model") == 0 ||
                strcmp(a, "--variant") == 0 || strcmp(a, "--solver") == 0;
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      usage_sim(stdout);
      return 0;
    }
    if (takes && !val) {
      fprintf(stderr, "roverlab sim: %s needs a value\n", a);
      return EXIT_BAD_INPUT;
    }
    if (strcmp(a, "--rover") == 0) rover = argv[++i];
    else if (strcmp(a, "--soil") == 0) soil = argv[++i];
    else if (strcmp(a, "--model") == 0) model = argv[++i];
    else if (strcmp(a, "--variant") == 0) {
      double k;
      if (cli_flag_number(a, argv[++i], &k)) return EXIT_BAD_INPUT;
      if (!(k <= 1e9) || k != floor(k)) { /* the scenario's count bounds it after loading */
        fprintf(stderr, "roverlab sim: --variant \"%s\": expected a whole number from 1\n", argv[i]);
        return EXIT_BAD_INPUT;
      }
      variant = (int)k;
    }
    else if (strcmp(a, "--out") == 0) out = argv[++i];
    else if (strcmp(a, "--solver") == 0) solver = argv[++i];
    else if (strcmp(a, "--assets") == 0) assets_flag = argv[++i];
    else if (strcmp(a, "--set") == 0) {
      if (nset == MAX_SETS) {
        fprintf(stderr, "roverlab sim: more than %d --set options\n", MAX_SETS);
        return EXIT_BAD_INPUT;
      }
      if (sim_override_parse(argv[++i], &sets[nset], err, sizeof err)) {
        fprintf(stderr, "roverlab sim: %s\n", err);
        return EXIT_BAD_INPUT;
      }
      nset++;
    } else if (strcmp(a, "--duration") == 0) {
      if (cli_flag_number(a, argv[++i], &duration)) return EXIT_BAD_INPUT;
      if (duration > SIM_MAX_DURATION_S) {
        fprintf(stderr, "roverlab sim: --duration %s: expected at most %g s of simulated time\n", argv[i], SIM_MAX_DURATION_S);
        return EXIT_BAD_INPUT;
      }
    } else if (strcmp(a, "--max-wall") == 0) {
      if (cli_flag_number(a, argv[++i], &max_wall)) return EXIT_BAD_INPUT;
    } else if (strcmp(a, "--speed") == 0) {
      if (cli_flag_speed(argv[++i], &speed)) return EXIT_BAD_INPUT;
    } else if (strcmp(a, "--dt") == 0) {
      if (cli_flag_number(a, argv[++i], &dt)) return EXIT_BAD_INPUT;
    } else if (strcmp(a, "--telemetry-hz") == 0) {
      if (cli_flag_number(a, argv[++i], &hz)) return EXIT_BAD_INPUT;
    } else if (strcmp(a, "--quiet") == 0) {
      quiet = 1;
    } else if (strcmp(a, "--terrain") == 0) {
      terrain = 1;
    } else if (a[0] == '-') {
      fprintf(stderr, "roverlab sim: unknown option \"%s\" (see roverlab sim --help)\n", a);
      return EXIT_BAD_INPUT;
    } else if (!scenario) {
      scenario = a;
    } else {
      fprintf(stderr, "roverlab sim: a second scenario \"%s\": expected one\n", a);
      return EXIT_BAD_INPUT;
    }
  }
  if (!scenario) scenario = "flat_hard";
  const char *assets = cli_assets_dir(assets_flag);

  /* load and validate everything before anything runs */
  CliCaseArgs ca = {.cmd = "sim", .scenario = scenario, .rover = rover, .soil = soil,
                    .model = model, .assets = assets, .variant = variant, .duration = duration,
                    .speed = speed, .dt = dt, .solver = solver, .sets = sets, .nset = nset};
  SimCase cs;
  if (cli_case_load(&ca, &cs)) return EXIT_BAD_INPUT;
  SimScenario *sc = cs.scenario;
  SimSoilSet *soils = cs.soils;
  SimRover *rv = cs.rover;
  char serr[256];
  if ((hz > 0 && sim_scenario_set(sc, SIM_SCENARIO_TELEMETRY_HZ, hz, serr, sizeof serr)) ||
      (max_wall > 0 && sim_scenario_set(sc, SIM_SCENARIO_MAX_WALL, max_wall, serr, sizeof serr))) {
    fprintf(stderr, "roverlab sim: %s\n", serr);
    sim_case_free(&cs);
    return EXIT_BAD_INPUT;
  }
  if (terrain && !sim_scenario_soil(sc)[0]) {
    fprintf(stderr, "roverlab sim: --terrain: scenario %s has no terrain grid (rigid ground without relief): expected a scenario with soil or relief, or --soil\n", sim_scenario_name(sc));
    sim_case_free(&cs);
    return EXIT_BAD_INPUT;
  }

  /* outputs */
  char outdir[1024], tpath[1100], mpath[1100];
  if (out) snprintf(outdir, sizeof outdir, "%s", out);
  else if (sim_scenario_variant(sc))
    snprintf(outdir, sizeof outdir, "runs/%s_%d", sim_scenario_name(sc), sim_scenario_variant(sc));
  else snprintf(outdir, sizeof outdir, "runs/%s", sim_scenario_name(sc));
  if (cli_mkdir_p(outdir)) {
    fprintf(stderr, "roverlab sim: --out %s: cannot create the folder (%s)\n", outdir, strerror(errno));
    sim_case_free(&cs);
    return EXIT_OUTPUT;
  }
  snprintf(tpath, sizeof tpath, "%s/telemetry.csv", outdir);
  snprintf(mpath, sizeof mpath, "%s/metrics.json", outdir);
  FILE *tf = fopen(tpath, "w");
  if (!tf) {
    fprintf(stderr, "roverlab sim: %s: cannot write (%s)\n", tpath, strerror(errno));
    sim_case_free(&cs);
    return EXIT_OUTPUT;
  }
  static char tbuf[1 << 16];
  setvbuf(tf, tbuf, _IOFBF, sizeof tbuf);
  SimRunOptions opt = {.telemetry = tf, .lock_passive = 0, .soils = soils, .stop = cli_stop_on_signals(),
                       .strict_step = dt > 0};
  SimRun *run = sim_run_create(rv, sc, &opt, err, sizeof err);
  int rc = 0;
  if (!run) {
    fprintf(stderr, "roverlab sim: %s\n", err);
    rc = EXIT_BAD_INPUT; /* a bad relief file or stone field: bad input, no outputs left */
    remove(tpath);
  } else {
    CliProgress pr;
    cli_progress_init(&pr, sim_scenario_name(sc), sim_scenario_get(sc, SIM_SCENARIO_DURATION),
                      quiet);
    while (sim_run_step(run) == SIM_RUNNING) cli_progress_update(&pr, sim_run_time(run));
    cli_progress_end(&pr);
    const SimMetrics *m = sim_run_metrics(run);
    int t_ok = cli_close_output("sim", tf, tpath), m_ok = 1;
    tf = NULL;
    if (sim_metrics_write_json(m, rv, sc, mpath)) m_ok = cli_output_failed("sim", mpath, errno);
    if (!t_ok || !m_ok) rc = EXIT_OUTPUT;
    if (m->failed) rc = 1;
    int terrain_ok = terrain;
    if (terrain && sim_run_write_terrain(run, outdir, err, sizeof err)) {
      fprintf(stderr, "roverlab sim: --terrain: %s\n", err);
      rc = EXIT_OUTPUT;
      terrain_ok = 0;
    }
    if (!quiet) {
      char vtext[512] = "";
      if (sim_scenario_variant(sc)) {
        char vt[480];
        sim_scenario_variant_text(sc, sim_scenario_variant(sc), vt, sizeof vt);
        snprintf(vtext, sizeof vtext, " variant %d (%s)", sim_scenario_variant(sc), vt);
      }
      printf("%s on %s%s: %s (%s)\n", sim_rover_family(rv), sim_scenario_name(sc), vtext,
             sim_outcome_name(m->outcome), m->reason);
      printf("  mass %.1f kg, distance %.3f m in %.1f s, avg power %.3f W, static stability %.1f deg, force-angle min %.1f N m\n",
             m->mass_kg, m->distance_m, m->sim_time_s, m->avg_power_W, m->static_stability_deg, m->force_angle_min);
      if (sim_scenario_soil(sc)[0])
        printf("  soil %s: max sinkage %.4f m, mean |slip| %.3f, traction (sum) %.2f N, %ld soil warnings\n",
               sim_scenario_soil(sc), m->max_sinkage_m, m->mean_slip, m->traction_sum_N,
               m->soil_warnings);
      for (int k = 0; k < m->ndrawbar; k++)
        printf("  drawbar load %7.2f N: slip %.3f, traction %7.2f N, speed %.4f m/s\n",
               m->drawbar_load_N[k], m->drawbar_slip[k], m->drawbar_traction_N[k], m->drawbar_speed_m_s[k]);
      printf("  %.0fx real time (%ld steps of %.4g s)\n", m->real_time_factor, m->steps, m->dt_s);
      const char *lead = "  outputs:";
      if (t_ok) printf("%s %s\n", lead, tpath), lead = "          ";
      if (m_ok) printf("%s %s\n", lead, mpath), lead = "          ";
      if (terrain_ok) printf("%s %s/terrain.png, terrain_height.png, terrain_height.json\n", lead, outdir);
    }
    sim_run_free(run);
  }
  if (tf) fclose(tf);
  sim_case_free(&cs);
  return rc;
}

