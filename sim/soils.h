/* soils.h - the soils of a scenario, loaded with their soil models, ready for a run. */
#ifndef ROVERLAB_SIM_SOILS_H
#define ROVERLAB_SIM_SOILS_H
#include "sim.h"
#include "soil.h"
#include "wheel_soil.h"

typedef struct SimSoilSet {
  int n;
  SimSoil soil[TERRA_MAX_SOILS];      /* [0] is the scenario's soil, then its patches' */
  TerraModel model[TERRA_MAX_SOILS];  /* the plugin each soil uses */
  TerraSoilTable table;               /* what terra reads */
} SimSoilSet;

/* what to load: soil files are "<assets>/soils/<name>.json" unless the name is a path */
typedef struct SimSoilRequest {
  const char *assets_dir;
  const char *const *plugin_dirs;  /* NULL-terminated search path for models */
  const char *soil;                /* replaces the scenario's base soil when not NULL/"" */
  const char *model;               /* replaces every soft soil's model when not NULL/"" */
  int textbook;                    /* the classic steady-state solution: no rebound, no
                                      slip-sinkage, no bulldozing, no grousers, no own
                                      unloading, no berm */
  const SimOverride *ovr;          /* soil and model parameters by name */
  int novr;
  int *used;                       /* flags the overrides applied (may be NULL) */
} SimSoilRequest;

/* resolves a soil name to its file path into buf */
const char *sim_soil_path(const char *assets_dir, const char *name, char *buf, size_t size);

/* loads the soils the scenario names (NULL scenario: only req->soil). returns NULL with err on
 * a bad soil file, an unknown or refused model, a model parameter out of its bounds. */
SimSoilSet *sim_soils_load(const SimScenario *sc, const SimSoilRequest *req, char *err,
                           size_t err_size);
void sim_soils_free(SimSoilSet *set);

#endif
