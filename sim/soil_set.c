/* soil_set.c - loading a scenario's soils and their models. */
#include "soil_set.h"

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* --textbook: the classic steady-state Wong-Reece solution. These model parameters are set
 * to these values where the model has them: no rebound (exit angle 0), no slip-sinkage (also
 * none under skid), no bulldozing, no grousers, and the straight-line stress-peak law
 * theta_m = (a0 + a1 s) theta1 over the whole slip range (peak_slip 1) */
static const struct {
  const char *name;
  double value;
} k_textbook[] = {{"rebound", 0},  {"slip_sinkage", 0}, {"bulldozing", 0}, {"grousers", 0},
                  {"skid_sinkage", 0}, {"peak_slip", 1}, {NULL, 0}};

static int add_soil(SimSoilSet *set, const char *name, const SimSoilSetRequest *req,
                    const char *origin, char *err, size_t err_size);

/* a soil named in a scenario file: a relative path is relative to that file's folder; origin
 * is the JSON path that names it */
static int add_scenario_soil(SimSoilSet *set, const SimScenario *sc, const char *name,
                             const SimSoilSetRequest *req, const char *path, char *err,
                             size_t err_size) {
  char origin[2048];
  if (path[0] == '$') snprintf(origin, sizeof origin, "%s: %s: value \"%s\"", sc->file, path, name);
  else snprintf(origin, sizeof origin, "%s \"%s\"", path[0] ? path : "soil", name);
  /* a soil the caller gave (--soil) is not relative to the scenario */
  if (path[0] && path[0] != '$') return add_soil(set, name, req, origin, err, err_size);
  if (sim_path_is_name(name)) return add_soil(set, name, req, origin, err, err_size);
  char joined[600];
  sim_path_resolve(name, sc->file, NULL, NULL, joined, sizeof joined);
  return add_soil(set, joined, req, origin, err, err_size);
}

static int cmp_name(const void *a, const void *b) {
  return strcmp(*(const char *const *)a, *(const char *const *)b);
}

/* "clayey_soil, dry_sand, ...": the soil files of assets/soils, sorted */
static void list_soils(const char *assets_dir, char *buf, size_t size) {
  char dir[600];
  snprintf(dir, sizeof dir, "%s/soils", assets_dir ? assets_dir : ".");
  buf[0] = 0;
  DIR *d = opendir(dir);
  if (!d) return;
  char names[64][64];
  const char *sorted[64];
  int n = 0;
  struct dirent *e;
  while ((e = readdir(d)) && n < 64) {
    size_t L = strlen(e->d_name);
    if (L > 5 && L - 5 < sizeof names[0] && strcmp(e->d_name + L - 5, ".json") == 0) {
      snprintf(names[n], sizeof names[n], "%.*s", (int)(L - 5), e->d_name);
      sorted[n] = names[n];
      n++;
    }
  }
  closedir(d);
  qsort(sorted, (size_t)n, sizeof sorted[0], cmp_name);
  size_t k = 0;
  for (int i = 0; i < n && k < size; i++) {
    int w = snprintf(buf + k, size - k, "%s%s", i ? ", " : "", sorted[i]);
    if (w > 0) k += (size_t)w;
  }
}

static int add_soil(SimSoilSet *set, const char *name, const SimSoilSetRequest *req,
                    const char *origin, char *err, size_t err_size) {
  for (int i = 0; i < set->n; i++)
    if (strcmp(set->soil[i].name, name) == 0 || strcmp(set->soil[i].file, name) == 0) return i;
  if (set->n >= TERRA_MAX_SOILS) {
    snprintf(err, err_size, "soil \"%s\": more than %d soils in one terrain", name,
             TERRA_MAX_SOILS);
    return -1;
  }
  int i = set->n;
  char path[600];
  SimSoilFile *s = &set->soil[i];
  sim_path_resolve(name, NULL, req->assets_dir, "soils", path, sizeof path);
  if (access(path, F_OK) != 0) {
    if (sim_path_is_name(name)) {
      char list[700];
      list_soils(req->assets_dir, list, sizeof list);
      snprintf(err, err_size, "%s: unknown soil (no file %s): expected one of %s (the soils in "
               "%s/soils) or a path to a soil file", origin, path, list[0] ? list : "(none)",
               req->assets_dir ? req->assets_dir : ".");
    } else {
      snprintf(err, err_size, "%s: no such file %s: expected a soil file", origin, path);
    }
    return -1;
  }
  if (sim_soil_file_load_status(path, s, &set->status, err, err_size)) return -1;
  const char *model = s->model;
  if (req->model && *req->model && strcmp(s->model, "rigid") != 0) model = req->model;
  char merr[1536];
  if (terra_plugin_open(&set->plugin[i], model, req->plugin_dirs, merr, sizeof merr)) {
    if (model == req->model)
      snprintf(err, err_size, "--model \"%s\": %s", model, merr);
    else
      snprintf(err, err_size, "%s: $.model: value \"%s\": %s", s->file, model, merr);
    return -1;
  }
  set->n++;
  TerraSoilTableEntry *e = &set->table.e[i];
  memcpy(e->name, s->name, sizeof e->name);
  e->name[sizeof e->name - 1] = 0;
  e->model = set->plugin[i].m;
  terra_model_param_defaults(e->model, e->param);
  if (req->textbook)
    for (int k = 0; k_textbook[k].name; k++) {
      int pi = terra_model_param_index(e->model, k_textbook[k].name);
      if (pi >= 0) e->param[pi] = k_textbook[k].value;
    }
  /* overrides: soil parameters, then model parameters */
  for (int k = 0; k < req->novr; k++) {
    int rc = sim_soil_file_set(s, req->ovr[k].name, req->ovr[k].value, err, err_size);
    if (rc < 0) return -1;
    int pi = terra_model_param_index(e->model, req->ovr[k].name);
    if (pi >= 0) {
      const TerraParamInfo *p = &e->model->param[pi];
      double v = req->ovr[k].value;
      /* unit "0/1": an on/off setting; unit "count": a whole number (soil_plugin.h) */
      int flag = p->unit && strcmp(p->unit, "0/1") == 0;
      int count = p->unit && strcmp(p->unit, "count") == 0;
      if (flag && v != 0 && v != 1) {
        snprintf(err, err_size, "soil model %s: --set %s=%g: expected 0 (off) or 1 (on)",
                 e->model->name, p->name, v);
        return -1;
      }
      if (count && v != floor(v)) {
        snprintf(err, err_size, "soil model %s: --set %s=%g: expected a whole number from %g to %g",
                 e->model->name, p->name, v, p->lo, p->hi);
        return -1;
      }
      if (!(v >= p->lo && v <= p->hi)) {
        int unitless = !p->unit || !*p->unit || strcmp(p->unit, "-") == 0;
        snprintf(err, err_size, "soil model %s: --set %s=%g: expected %g to %g%s%s",
                 e->model->name, p->name, v, p->lo, p->hi, unitless ? "" : " ",
                 unitless ? "" : p->unit);
        return -1;
      }
      e->param[pi] = v;
    }
    if ((rc > 0 || pi >= 0) && req->used) req->used[k] = 1;
  }
  e->soil = s->soil;
  set->table.n = set->n;
  return i;
}

SimSoilSet *sim_soil_set_load_status(const SimScenario *sc, const SimSoilSetRequest *req,
                                     SimStatus *status, char *err, size_t err_size) {
  SimStatus st_none;
  if (!status) status = &st_none;
  *status = SIM_OK;
  /* no folders given: the search path */
  char pbuf[4096];
  const char *dirs[16];
  SimSoilSetRequest with_dirs = *req;
  if (!with_dirs.plugin_dirs) {
    terra_plugin_search_path(req->plugin_builtin, pbuf, sizeof pbuf, dirs, 16);
    with_dirs.plugin_dirs = dirs;
  }
  req = &with_dirs;
  SimSoilSet *set = calloc(1, sizeof *set);
  if (!set) {
    snprintf(err, err_size, "out of memory");
    *status = SIM_ENOMEM;
    return NULL;
  }
  const char *base = req->soil && *req->soil ? req->soil : (sc ? sc->soil : "");
  if (!*base) {
    snprintf(err, err_size, "no soil: expected a soil name (--soil) or a scenario with one");
    *status = SIM_EBADINPUT;
    free(set);
    return NULL;
  }
  set->table.berm_fraction = sc ? sc->berm_fraction : 0.2;
  set->table.own_unloading = 0;
  if (req->textbook) set->table.berm_fraction = 0;
  char origin[600];
  snprintf(origin, sizeof origin, "--soil \"%s\"", base);
  int base_rc = req->soil && *req->soil
                    ? add_soil(set, base, req, origin, err, err_size)
                    : add_scenario_soil(set, sc, base, req, sc->soil_origin, err, err_size);
  if (base_rc < 0) goto fail;
  for (int p = 0; sc && p < sc->npatch; p++) {
    char pp[64];
    snprintf(pp, sizeof pp, "$.terrain.patches[%d].soil", p);
    if ((set->patch_soil[p] = add_scenario_soil(set, sc, sc->patch[p].soil, req, pp, err,
                                                err_size)) < 0)
      goto fail;
  }
  return set;
fail:
  *status = set->status ? (SimStatus)set->status : SIM_EBADINPUT;
  sim_soil_set_free(set);
  return NULL;
}

SimSoilSet *sim_soil_set_load(const SimScenario *sc, const SimSoilSetRequest *req, char *err,
                              size_t err_size) {
  return sim_soil_set_load_status(sc, req, NULL, err, err_size);
}

void sim_soil_set_free(SimSoilSet *set) {
  if (!set) return;
  for (int i = 0; i < TERRA_MAX_SOILS; i++)
    if (set->plugin[i].dl) terra_plugin_close(&set->plugin[i]);
  free(set);
}

int sim_soil_set_count(const SimSoilSet *set) { return set ? set->n : 0; }

const char *sim_soil_set_name(const SimSoilSet *set, int i) {
  return set && i >= 0 && i < set->n ? set->soil[i].name : NULL;
}

const char *sim_soil_set_model(const SimSoilSet *set, int i) {
  return set && i >= 0 && i < set->n ? set->table.e[i].model->name : NULL;
}

int sim_soil_set_slice(const SimSoilSet *set, int i, const TerraSliceIn *in, TerraSliceOut *out) {
  if (!set || i < 0 || i >= set->n) return -1;
  const TerraSoilTableEntry *e = &set->table.e[i];
  return e->model->slice(&e->soil, e->param, in, out);
}

int sim_soil_set_rigid(const SimSoilSet *set, int i) {
  if (!set || i < 0 || i >= set->n) return -1;
  return (set->table.e[i].model->flags & TERRA_MODEL_RIGID) != 0;
}
