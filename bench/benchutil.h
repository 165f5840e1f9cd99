/* benchutil.h - loading the default assets in the benchmarks (exits on a load error: a
 * benchmark has nothing to measure without them). */
#ifndef ROVERLAB_BENCH_UTIL_H
#define ROVERLAB_BENCH_UTIL_H
#include <stdio.h>
#include <stdlib.h>

#include "sim.h"

static inline SimRover *bu_rover(const char *family) {
  char path[1024], err[2048];
  snprintf(path, sizeof path, "%s/rovers/%s.json", ROVERLAB_ASSETS_BUILD, family);
  SimRover *r = sim_rover_load(path, NULL, 0, err, sizeof err);
  if (!r) {
    fprintf(stderr, "%s\n", err);
    exit(1);
  }
  return r;
}

static inline SimScenario *bu_scenario(const char *name, const SimOverride *o, int n) {
  char path[1024], err[2048];
  snprintf(path, sizeof path, "%s/scenarios/%s.json", ROVERLAB_ASSETS_BUILD, name);
  SimScenario *s = sim_scenario_load(path, o, n, NULL, err, sizeof err);
  if (!s) {
    fprintf(stderr, "%s\n", err);
    exit(1);
  }
  return s;
}

/* sets one of the scenario's numbers (sim_scenario_set) */
static inline void bu_set(SimScenario *s, SimScenarioKey key, double value) {
  char err[256];
  if (sim_scenario_set(s, key, value, err, sizeof err)) {
    fprintf(stderr, "%s\n", err);
    exit(1);
  }
}

#ifdef ROVERLAB_PLUGINS_BUILD
/* the soils of sc (or only `soil` when sc is NULL), `model` replacing theirs when not NULL */
static inline SimSoilSet *bu_soils(const SimScenario *sc, const char *soil, const char *model) {
  char err[2048];
  const char *dirs[] = {ROVERLAB_PLUGINS_BUILD, NULL};
  SimSoilSetRequest req = {.assets_dir = ROVERLAB_ASSETS_BUILD, .plugin_dirs = dirs, .soil = soil,
                           .model = model};
  SimSoilSet *ss = sim_soil_set_load(sc, &req, err, sizeof err);
  if (!ss) {
    fprintf(stderr, "%s\n", err);
    exit(1);
  }
  return ss;
}
#endif

#endif
