/* load_case.c - a case from command-line flags (sim_case_load), its error printed. */
#include "load_case.h"

#include <stdio.h>

int cli_case_load(const CliCaseArgs *a, SimCase *c) {
  SimCaseDef d = {.scenario = a->scenario, .variant = a->variant, .rover = a->rover,
                  .rover_label = a->rover_flag, .soil = a->soil, .model = a->model,
                  .ovr = a->sets, .novr = a->nset, .duration_s = a->duration,
                  .dt_s = a->dt, .solver = a->solver, .speed_m_s = a->speed, .assets_dir = a->assets,
                  .plugin_builtin = cli_plugin_builtin()};
  char err[4096];
  if (sim_case_load(&d, c, err, sizeof err)) {
    fprintf(stderr, "roverlab %s: %s\n", a->cmd, err);
    return EXIT_BAD_INPUT;
  }
  return 0;
}
