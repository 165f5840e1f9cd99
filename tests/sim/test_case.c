/* test_case.c - case assembly (sim_case_load): the overrides split between scenario, soils and
 * rover; explicit duration, speed and goal; the rover left to the caller; the checks and their
 * messages; a case loaded once runs twice with the same metrics. */
#include <string.h>

#include "ensure.h"
#include "sim.h"

static SimCaseDef base(const SimOverride *ovr, int n) {
  SimCaseDef d = {.scenario = "flat_soft", .ovr = ovr, .novr = n, .speed_m_s = -1,
                  .assets_dir = ROVERLAB_ASSETS_BUILD, .plugin_builtin = ROVERLAB_PLUGINS_BUILD};
  return d;
}

int main(void) {
  char err[4096];
  SimOverride o[3] = {{"wheel_radius", 0.16}, {"kphi", 900000}, {"speed", 0.02}};
  SimCaseDef d = base(o, 3);
  d.duration_s = 4;
  d.goal_m = 0.01;
  SimCase c;
  ENSURE(sim_case_load(&d, &c, err, sizeof err) == 0);
  if (c.scenario) {
    ENSURE(c.used[0] == 0 && c.used[1] == 1 && c.used[2] == 1);
    ENSURE(c.nrover_ovr == 1 && strcmp(c.rover_ovr[0].name, "wheel_radius") == 0);
    double r = 0;
    ENSURE(sim_rover_param(c.rover, "wheel_radius", &r) == 0);
    ENSURE_NEAR(r, 0.16, 0);
    ENSURE_NEAR(sim_scenario_get(c.scenario, SIM_SCENARIO_SPEED), 0.02, 0);
    ENSURE_NEAR(sim_scenario_get(c.scenario, SIM_SCENARIO_DURATION), 4, 0);
    ENSURE_NEAR(sim_scenario_get(c.scenario, SIM_SCENARIO_GOAL), 0.01, 0);
    ENSURE(c.soils != NULL);
    ENSURE(strstr(c.rover_path, "rovers/exomars.json") != NULL);
    /* the same case runs twice with the same numbers */
    double e[2];
    for (int k = 0; k < 2; k++) {
      SimRunOptions opt = {.soils = c.soils};
      SimRun *run = sim_run_create(c.rover, c.scenario, &opt, err, sizeof err);
      ENSURE(run != NULL);
      if (!run) break;
      sim_run_to_end(run);
      e[k] = sim_run_metrics(run)->energy_J;
      ENSURE(sim_run_metrics(run)->outcome == SIM_COMPLETED);
      ENSURE(strstr(sim_run_metrics(run)->reason, "goal") != NULL); /* the goal given */
      sim_run_free(run);
    }
    ENSURE(e[0] == e[1]);
    sim_case_free(&c);
  }
  ENSURE(c.scenario == NULL && c.rover == NULL && c.soils == NULL);

  /* without the rover: its file and overrides set aside */
  d = base(o, 3);
  d.no_rover = 1;
  ENSURE(sim_case_load(&d, &c, err, sizeof err) == 0);
  ENSURE(c.rover == NULL && c.nrover_ovr == 1 && c.scenario != NULL);
  sim_case_free(&c);

  /* the checks, with the labels the caller gives */
  d = base(o, 3);
  d.scenario = "no_such_scenario";
  ENSURE(sim_case_load(&d, &c, err, sizeof err) == -1);
  ENSURE(strstr(err, "unknown scenario \"no_such_scenario\"") != NULL);
  d = base(o, 3);
  d.duration_s = 1;
  d.duration_label = "p.json: $.cases[0].duration_s: value";
  ENSURE(sim_case_load(&d, &c, err, sizeof err) == -1);
  ENSURE(strstr(err, "p.json: $.cases[0].duration_s: value 1: expected more than the scenario's settle_s (2 s)") != NULL);
  SimOverride bad[1] = {{"wheel_radiuz", 0.1}};
  d = base(bad, 1);
  ENSURE(sim_case_load(&d, &c, err, sizeof err) == -1);
  ENSURE(strstr(err, "--set wheel_radiuz=0.1: unknown parameter \"wheel_radiuz\"") != NULL);
  ENSURE(strstr(err, "of its soil lete_sand") != NULL && strstr(err, "or of rover family exomars") != NULL);
  SimOverride fast[1] = {{"speed", 1}};
  d = base(fast, 1);
  d.set_label = "p.json: $.cases[0].set:";
  ENSURE(sim_case_load(&d, &c, err, sizeof err) == -1);
  ENSURE(strstr(err, "p.json: $.cases[0].set: speed=1: expected at most the motors' top speed") != NULL);
  d = base(NULL, 0);
  d.rover = "curiosity";
  d.rover_label = "--compare";
  ENSURE(sim_case_load(&d, &c, err, sizeof err) == -1);
  ENSURE(strstr(err, "--compare \"curiosity\": unknown rover family") != NULL);
  ENSURE(c.scenario == NULL);
  return ENSURE_DONE();
}
