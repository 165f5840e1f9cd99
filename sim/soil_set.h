/* soil_set.h - the soils of a scenario, loaded with their soil models, ready for a run (the
 * loader is declared in sim.h). */
#ifndef ROVERLAB_SIM_SOIL_SET_H
#define ROVERLAB_SIM_SOIL_SET_H
#include "scenario.h"
#include "sim.h"
#include "soil_file.h"
#include "wheel_soil.h"

struct SimSoilSet {
  int n;
  SimSoilFile soil[TERRA_MAX_SOILS];      /* [0] is the scenario's soil, then its patches' */
  TerraPlugin plugin[TERRA_MAX_SOILS]; /* the plugin each soil uses */
  TerraSoilTable table;               /* what terra reads */
  int patch_soil[SIM_MAX_PATCHES];    /* soil index of each of the scenario's patches */
  int status;                         /* while loading: the failure's SimStatus */
};

#endif
