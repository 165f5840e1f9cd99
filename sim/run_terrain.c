/* run_terrain.c - the terrain a run is built on: the deformable soil grid of a soft-soil
 * scenario (soils, patches, gaussian or DEM relief, each wheel's slice model input) and the
 * stone field as convex geoms. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "run_internal.h"
#include "vec3.h"

/* the stone field: generated on the grid (or the analytic ground), each stone a convex geom */
int sim_run_build_stones(SimRun *run, char *err, size_t err_size) {
  const SimScenario *sc = run->sc;
  if (!sc->has_stones) return 0;
  const int max = 4096;
  run->stones = malloc((size_t)max * sizeof *run->stones);
  if (!run->stones) {
    snprintf(err, err_size, "out of memory for %d stones", max);
    return -1;
  }
  char serr[512];
  if (terra_stones_generate(&sc->stones, run->hf, &sc->ground, run->stones, max, &run->nstone,
                            serr, sizeof serr)) {
    snprintf(err, err_size, "%s: $.stones: %s", sc->file, serr);
    return -1;
  }
  run->stone_space = dHashSpaceCreate(0);
  run->stone_geom = calloc((size_t)(run->nstone > 0 ? run->nstone : 1), sizeof *run->stone_geom);
  if (!run->stone_geom) {
    snprintf(err, err_size, "out of memory for %d stones", run->nstone);
    return -1;
  }
  for (int i = 0; i < run->nstone; i++) {
    TerraStone *st = &run->stones[i];
    /* ODE keeps pointers to these arrays: they live in run->stones, of dReal = double */
    dGeomID g = dCreateConvex(run->stone_space, &st->plane[0][0], (unsigned)st->nf, &st->v[0][0],
                              (unsigned)st->nv, st->poly);
    dGeomSetPosition(g, st->pos[0], st->pos[1], st->pos[2]);
    dGeomSetData(g, (void *)(intptr_t)(i + 1)); /* its index, for the contacts' identity */
    run->stone_geom[i] = g;
  }
  run->m.nstones = run->nstone;
  return 0;
}

/* the deformable terrain of a soft-soil scenario */
int sim_run_build_soil(SimRun *run, char *err, size_t err_size) {
  const SimScenario *sc = run->sc;
  for (int w = 0; w < run->rv->nwheel; w++) {
    run->is_wheel[run->rv->wheel[w].body] = 1;
    run->wheel_of[run->rv->wheel[w].body] = w;
  }
  if (!sc->soil[0]) return 0;
  const SimSoilSet *ss = run->opt.soils;
  if (!ss || ss->n < 1) {
    snprintf(err, err_size, "%s: soil \"%s\": expected the scenario's soils loaded "
             "(sim_soil_set_load) and passed in SimRunOptions.soils", sc->file, sc->soil);
    return -1;
  }
  run->soils = ss;
  if (ss->table.e[0].model->flags & TERRA_MODEL_RIGID) run->grid_has_rigid = 1;
  else run->grid_has_soft = 1;
  char herr[256];
  run->hf = terra_hf_create(&sc->ground, sc->terrain_centre[0], sc->terrain_centre[1],
                            sc->terrain_length_m, sc->terrain_width_m, sc->terrain_cell_m, 0,
                            herr, sizeof herr);
  if (!run->hf) {
    snprintf(err, err_size, "%s: $.terrain: %s", sc->file, herr);
    return -1;
  }
  for (int p = 0; p < sc->npatch; p++) {
    int id = ss->patch_soil[p];
    if (ss->table.e[id].model->flags & TERRA_MODEL_RIGID) run->grid_has_rigid = 1;
    else run->grid_has_soft = 1;
    terra_hf_set_soil_rect(run->hf, sc->patch[p].x_m[0], sc->patch[p].x_m[1], sc->patch[p].y_m[0],
                           sc->patch[p].y_m[1], (uint8_t)id);
  }
  if (sc->relief == SIM_RELIEF_GAUSSIAN) {
    if (terra_relief_gaussian(run->hf, &sc->gaussian, herr, sizeof herr)) {
      snprintf(err, err_size, "%s: $.terrain.relief: %s", sc->file, herr);
      return -1;
    }
  } else if (sc->relief == SIM_RELIEF_DEM) {
    /* a relative path is relative to the scenario file's folder */
    char path[1100];
    sim_path_resolve(sc->dem_file, sc->file, NULL, NULL, path, sizeof path);
    TerraDem dem;
    size_t L = strlen(path);
    int rc = L > 4 && strcmp(path + L - 4, ".csv") == 0
                 ? terra_dem_load_csv(path, sc->dem_cell_m, &dem, herr, sizeof herr)
                 : terra_dem_load_png(path, sc->dem_cell_m, sc->dem_z0_m, sc->dem_range_m, &dem,
                                      herr, sizeof herr);
    if (rc) {
      snprintf(err, err_size, "%s: $.terrain.relief.file: %s", sc->file, herr);
      return -1;
    }
    terra_relief_add_dem(run->hf, &dem, sc->dem_origin[0], sc->dem_origin[1]);
    terra_dem_free(&dem);
  }
  double gmag = sqrt(vec3_dot(sc->gravity, sc->gravity));
  for (int w = 0; w < run->rv->nwheel; w++) {
    const SimWheel *wh = &run->rv->wheel[w];
    TerraWheelIn *in = &run->win[w];
    in->r_m = wh->radius_m;
    in->b_m = wh->width_m;
    in->nslice = sc->slices;
    in->grouser_count = wh->grouser_count;
    in->grouser_height_m = wh->grouser_height_m;
    in->gravity_m_s2 = gmag;
    in->dt_s = run->dt;
  }
  return 0;
}
