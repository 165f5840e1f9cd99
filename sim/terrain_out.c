/* terrain_out.c - a run's deformed terrain as pictures: DIR/terrain.png (shaded relief: soils,
 * ruts, deposits), DIR/terrain_height.png (16-bit heightmap) and DIR/terrain_height.json (the
 * "relief" object that imports that heightmap back into a scenario). */
#include <cJSON.h>
#include <stdio.h>
#include <stdlib.h>

#include "run_internal.h"
#include "terrain_png.h"

int sim_run_write_terrain(const SimRun *run, const char *dir, char *err, size_t err_size) {
  if (!run->hf) {
    snprintf(err, err_size, "scenario %s has no terrain grid (rigid ground without relief): "
             "nothing to write", run->sc->name);
    return -1;
  }
  char path[1100];
  int rigid[TERRA_MAX_SOILS] = {0};
  for (int i = 0; i < run->soils->table.n; i++)
    rigid[i] = (run->soils->table.e[i].model->flags & TERRA_MODEL_RIGID) != 0;
  /* ~2000 px across at most, and exaggerated relief so that centimetre ruts show */
  int scale = run->hf->nx < 500 ? 4 : (run->hf->nx < 1000 ? 2 : 1);
  snprintf(path, sizeof path, "%s/terrain.png", dir);
  if (terra_png_write_relief(run->hf, rigid, run->soils->table.n, path, scale, 8.0, err,
                             err_size))
    return -1;
  double z0, range;
  snprintf(path, sizeof path, "%s/terrain_height.png", dir);
  if (terra_png_write_heights(run->hf, path, &z0, &range, err, err_size)) return -1;
  cJSON *o = cJSON_CreateObject();
  if (!o) {
    snprintf(err, err_size, "out of memory");
    return -1;
  }
  cJSON_AddStringToObject(o, "type", "dem");
  cJSON_AddStringToObject(o, "file", "terrain_height.png");
  cJSON_AddNumberToObject(o, "cell_m", run->hf->cell_m);
  cJSON_AddNumberToObject(o, "z0_m", z0);
  cJSON_AddNumberToObject(o, "range_m", range);
  cJSON *org = cJSON_AddArrayToObject(o, "origin_m");
  cJSON_AddItemToArray(org, cJSON_CreateNumber(run->hf->x0));
  cJSON_AddItemToArray(org, cJSON_CreateNumber(run->hf->y0));
  char *text = cJSON_Print(o);
  cJSON_Delete(o);
  snprintf(path, sizeof path, "%s/terrain_height.json", dir);
  FILE *f = text ? fopen(path, "w") : NULL;
  int rc = f && fputs(text, f) >= 0 && fputc('\n', f) != EOF ? 0 : -1;
  if (f && fclose(f)) rc = -1;
  free(text);
  if (rc) snprintf(err, err_size, "%s: cannot write", path);
  return rc;
}
