/* cmd_scenarios.c - roverlab scenarios [FILE...]: the scenarios and their numbered variants. */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common.h"
#include "sim.h"

void usage_scenarios(FILE *f) {
  fputs("usage: roverlab scenarios [SCENARIO...] [--assets DIR]\n\n"
        "Lists the scenarios (default: every file in the assets' scenarios folder) and, for\n"
        "one with variations, its numbered instances: run one with\n"
        "roverlab sim SCENARIO --variant K.\n",
        f);
}

static int show(const char *assets, const char *name) {
  char path[1024], err[2048];
  if (sim_path_resolve(name, NULL, assets, "scenarios", path, sizeof path) < 0) {
    fprintf(stderr, "roverlab scenarios: unknown scenario \"%s\": expected a file in %s/scenarios or a path to a scenario file\n", name, assets);
    return EXIT_BAD_INPUT;
  }
  SimScenario *sc = sim_scenario_load(path, NULL, 0, NULL, err, sizeof err);
  if (!sc) {
    fprintf(stderr, "roverlab scenarios: %s\n", err);
    return EXIT_BAD_INPUT;
  }
  int n = sim_scenario_variant_count(sc);
  printf("%-16s rover %-12s soil %-13s %s%d variant%s\n", sim_scenario_name(sc),
         sim_scenario_rover(sc),
         sim_scenario_soil(sc)[0] && !sim_scenario_rigid_grid(sc) ? sim_scenario_soil(sc) : "rigid",
         sim_scenario_has_stones(sc) ? "stones, " : "",
         n, n == 1 ? "" : "s");
  if (sim_scenario_variation_axes(sc) > 0)
    for (int k = 1; k <= n; k++) {
      char text[512];
      sim_scenario_variant_text(sc, k, text, sizeof text);
      printf("  %3d  %s\n", k, text);
    }
  sim_scenario_free(sc);
  return 0;
}

static int cmp_str(const void *a, const void *b) {
  return strcmp(*(const char *const *)a, *(const char *const *)b);
}

int cmd_scenarios(int argc, char **argv) {
  const char *assets_flag = NULL;
  const char *names[256];
  int nn = 0;
  for (int i = 0; i < argc; i++) {
    if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
      usage_scenarios(stdout);
      return 0;
    }
    if (strcmp(argv[i], "--assets") == 0) {
      if (i + 1 >= argc) {
        fprintf(stderr, "roverlab scenarios: --assets needs a value\n");
        return EXIT_BAD_INPUT;
      }
      assets_flag = argv[++i];
    } else if (argv[i][0] == '-') {
      fprintf(stderr, "roverlab scenarios: unknown option \"%s\" (see roverlab scenarios --help)\n", argv[i]);
      return EXIT_BAD_INPUT;
    } else if (nn < 256) {
      names[nn++] = argv[i];
    }
  }
  const char *assets = cli_assets_dir(assets_flag);
  int rc = 0;
  if (nn > 0) {
    for (int i = 0; i < nn; i++)
      if (show(assets, names[i])) rc = EXIT_BAD_INPUT;
    return rc;
  }
  char dir[1024];
  snprintf(dir, sizeof dir, "%s/scenarios", assets);
  DIR *d = opendir(dir);
  if (!d) {
    fprintf(stderr, "roverlab scenarios: %s: cannot open the folder\n", dir);
    return EXIT_BAD_INPUT;
  }
  char *found[256];
  int nf = 0;
  struct dirent *e;
  while ((e = readdir(d)) && nf < 256) {
    size_t L = strlen(e->d_name);
    if (L > 5 && strcmp(e->d_name + L - 5, ".json") == 0) {
      found[nf] = strdup(e->d_name);
      if (found[nf]) found[nf++][L - 5] = 0;
    }
  }
  closedir(d);
  qsort(found, (size_t)nf, sizeof found[0], cmp_str);
  for (int i = 0; i < nf; i++) {
    if (show(assets, found[i])) rc = EXIT_BAD_INPUT;
    free(found[i]);
  }
  return rc;
}
