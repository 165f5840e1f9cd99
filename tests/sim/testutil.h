/* testutil.h - loading the default assets in tests. */
#ifndef ROVERLAB_TEST_UTIL_H
#define ROVERLAB_TEST_UTIL_H
#include <stdio.h>
#include <stdlib.h>

#include "sim.h"

static inline SimRover *tu_rover(const char *family, const SimOverride *ovr, int novr) {
  char path[1024], err[2048];
  snprintf(path, sizeof path, "%s/rovers/%s.json", ROVERLAB_ASSETS_BUILD, family);
  SimRover *r = sim_rover_load(path, ovr, novr, err, sizeof err);
  if (!r) {
    fprintf(stderr, "cannot load %s: %s\n", path, err);
    exit(1);
  }
  return r;
}

static inline SimScenario *tu_scenario(const char *name, const SimOverride *ovr, int novr) {
  char path[1024], err[2048];
  snprintf(path, sizeof path, "%s/scenarios/%s.json", ROVERLAB_ASSETS_BUILD, name);
  SimScenario *s = sim_scenario_load(path, ovr, novr, NULL, err, sizeof err);
  if (!s) {
    fprintf(stderr, "cannot load %s: %s\n", path, err);
    exit(1);
  }
  return s;
}

/* the scenario's soils with the built plugins (NULL for a rigid-ground scenario) */
static inline SimSoilSet *tu_soils(const SimScenario *sc, int textbook) {
  if (!sim_scenario_soil(sc)[0]) return NULL;
  char err[2048];
  const char *dirs[] = {ROVERLAB_PLUGINS_BUILD, NULL};
  SimSoilSetRequest req = {.assets_dir = ROVERLAB_ASSETS_BUILD, .plugin_dirs = dirs,
                           .model = sim_scenario_model(sc), .textbook = textbook};
  SimSoilSet *ss = sim_soil_set_load(sc, &req, err, sizeof err);
  if (!ss) {
    fprintf(stderr, "cannot load the soils of %s: %s\n", sim_scenario_name(sc), err);
    exit(1);
  }
  return ss;
}

/* sets one of the scenario's numbers (sim_scenario_set) */
static inline void tu_set(SimScenario *s, SimScenarioKey key, double value) {
  char err[256];
  if (sim_scenario_set(s, key, value, err, sizeof err)) {
    fprintf(stderr, "%s\n", err);
    exit(1);
  }
}

static inline SimRun *tu_run(const SimRover *r, const SimScenario *s, const SimRunOptions *o) {
  char err[1024];
  SimRun *run = sim_run_create(r, s, o, err, sizeof err);
  if (!run) {
    fprintf(stderr, "cannot create the run: %s\n", err);
    exit(1);
  }
  return run;
}

/* solves A x = b (n <= 8) by Gaussian elimination with partial pivoting; 0 on success */
static inline int tu_solve(int n, double A[8][8], double b[8], double x[8]) {
  for (int c = 0; c < n; c++) {
    int p = c;
    for (int r = c + 1; r < n; r++)
      if (fabs(A[r][c]) > fabs(A[p][c])) p = r;
    if (fabs(A[p][c]) < 1e-12) return -1;
    for (int k = 0; k < n; k++) {
      double t = A[c][k];
      A[c][k] = A[p][k];
      A[p][k] = t;
    }
    double t = b[c];
    b[c] = b[p];
    b[p] = t;
    for (int r = c + 1; r < n; r++) {
      double f = A[r][c] / A[c][c];
      for (int k = c; k < n; k++) A[r][k] -= f * A[c][k];
      b[r] -= f * b[c];
    }
  }
  for (int r = n - 1; r >= 0; r--) {
    double s = b[r];
    for (int k = r + 1; k < n; k++) s -= A[r][k] * x[k];
    x[r] = s / A[r][r];
  }
  return 0;
}

#endif
