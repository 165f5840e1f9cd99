/* scenario.c - scenario files: ground, gravity, start pose, drive command, run limits. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "json_read.h"
#include "params.h"
#include "scenario.h"
#include "sim.h"

#define DEG (M_PI / 180.0)

int sim_override_parse(const char *text, SimOverride *o, char *err, size_t err_size) {
  const char *eq = strchr(text, '=');
  if (!eq || eq == text) {
    snprintf(err, err_size, "--set \"%s\": expected name=value", text);
    return -1;
  }
  size_t n = (size_t)(eq - text);
  if (n >= sizeof o->name) {
    snprintf(err, err_size, "--set \"%s\": name too long (at most %zu characters)", text,
             sizeof o->name - 1);
    return -1;
  }
  memcpy(o->name, text, n);
  o->name[n] = 0;
  char *end = NULL;
  double v = strtod(eq + 1, &end);
  if (end == eq + 1 || *end != 0 || !isfinite(v)) {
    snprintf(err, err_size, "--set %s: value \"%s\": expected a finite number", o->name, eq + 1);
    return -1;
  }
  o->value = v;
  return 0;
}

static const char *const k_keys[] = {"name", "description", "rover", "parameters", "derived",
                                     "gravity", "ground", "start", "drive", "duration_s",
                                     "settle_s", "dt_s", "goal_m", "stuck", "tipped_deg",
                                     "max_wall_s", "telemetry_hz", "solver", "solver_iterations", "held_joints",
                                     "soil", "model", "terrain", "drawbar", "stones", "variations",
                                     "initial", NULL};
static const char *const k_initial_keys[] = {"speed_m_s", "joints_deg", NULL};
static const char *const k_terrain_keys[] = {"length_m", "width_m", "cell_m", "centre_m",
                                             "slices", "berm_fraction", "patches", "relief",
                                             NULL};
static const char *const k_relief_keys[] = {"type", "sigma_m", "corr_length_m", "seed", "file",
                                            "cell_m", "z0_m", "range_m", "origin_m", NULL};
static const char *const k_stone_keys[] = {"count", "density_per_m2", "d_min_m", "d_max_m",
                                           "exponent", "irregularity", "flatness", "burial",
                                           "x_m", "y_m", "keep_out_m", "gap_m", "seed",
                                           "friction", NULL};
static const char *const k_patch_keys[] = {"x_m", "y_m", "soil", NULL};
static const char *const k_drawbar_keys[] = {"loads_N", "stage_s", NULL};
static const char *const k_ground_keys[] = {"type", "friction", "slope_deg", "step_x_m",
                                            "step_height_m", "edge_m", NULL};
static const char *const k_start_keys[] = {"position_m", "yaw_deg", NULL};
static const char *const k_drive_keys[] = {"speed_m_s", "ramp_s", NULL};
static const char *const k_stuck_keys[] = {"window_s", "fraction", NULL};

/* gravity: a body name, a magnitude (downward) or a vector */
static int read_gravity(SimJsonCtx *c, const SimParams *p, const cJSON *root, double g[3]) {
  const cJSON *v = cJSON_GetObjectItemCaseSensitive(root, "gravity");
  g[0] = g[1] = 0;
  g[2] = -3.711; /* Mars unless the file says otherwise (REFERENCES B 1.1) */
  if (!v) return 0;
  if (cJSON_IsString(v)) {
    if (strcmp(v->valuestring, "mars") == 0) g[2] = -3.711;
    else if (strcmp(v->valuestring, "moon") == 0) g[2] = -1.62;
    else if (strcmp(v->valuestring, "earth") == 0) g[2] = -9.81;
    else return sim_json_fail(c, "$.gravity", "value \"%s\": expected mars, moon, earth, a magnitude in m/s^2 or a vector", v->valuestring);
    return 0;
  }
  if (cJSON_IsNumber(v)) {
    double m;
    if (sim_json_value(c, p, root, "gravity", "$", 1, 0, SIM_POSITIVE, "m/s^2", &m)) return -1;
    g[2] = -m;
    return 0;
  }
  if (sim_json_vec(c, p, root, "gravity", "$", 1, 3, NULL, g)) return -1;
  double n = sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  if (!(n > 0)) return sim_json_fail(c, "$.gravity", "value [0, 0, 0]: expected a non-zero vector");
  return 0;
}

static int is_name(const char *s) {
  if (!*s) return 0;
  for (; *s; s++)
    if (!(isalnum((unsigned char)*s) || *s == '_' || *s == '-' || *s == '.' || *s == '/')) return 0;
  return 1;
}

/* the relief on the grid: a Gaussian random surface or an elevation model */
static int read_relief(SimJsonCtx *c, const SimParams *p, const cJSON *r, SimScenario *s) {
  const char *path = "$.terrain.relief";
  char type[32];
  if (sim_json_check_keys(c, r, path, k_relief_keys) ||
      sim_json_string(c, r, "type", path, 1, NULL, type, sizeof type))
    return -1;
  if (strcmp(type, "gaussian") == 0) {
    double seed;
    s->relief = SIM_RELIEF_GAUSSIAN;
    if (sim_json_value(c, p, r, "sigma_m", path, 1, 0, SIM_NONNEG, "m", &s->gaussian.sigma_m) ||
        sim_json_value(c, p, r, "corr_length_m", path, 1, 0, SIM_POSITIVE, "m", &s->gaussian.corr_length_m) ||
        sim_json_value(c, p, r, "seed", path, 0, 1, SIM_NONNEG, NULL, &seed))
      return -1;
    if (seed != floor(seed) || seed > 9e15) return sim_json_fail(c, "$.terrain.relief.seed", "value %g: expected a whole number from 0 to 9e15", seed);
    s->gaussian.seed = (uint64_t)seed;
  } else if (strcmp(type, "dem") == 0) {
    s->relief = SIM_RELIEF_DEM;
    static const double zero2[2] = {0, 0};
    if (sim_json_string(c, r, "file", path, 1, NULL, s->dem_file, sizeof s->dem_file) ||
        sim_json_value(c, p, r, "cell_m", path, 1, 0, SIM_POSITIVE, "m", &s->dem_cell_m) ||
        sim_json_value(c, p, r, "z0_m", path, 0, 0, SIM_ANY, "m", &s->dem_z0_m) ||
        sim_json_value(c, p, r, "range_m", path, 0, 1, SIM_NONNEG, "m", &s->dem_range_m) ||
        sim_json_vec(c, p, r, "origin_m", path, 0, 2, zero2, s->dem_origin))
      return -1;
  } else {
    return sim_json_fail(c, "$.terrain.relief.type", "value \"%s\": expected gaussian or dem", type);
  }
  return 0;
}

/* a stone field */
static int read_stones(SimJsonCtx *c, const SimParams *p, const cJSON *o, SimScenario *s) {
  const char *path = "$.stones";
  TerraStoneSpec *t = &s->stones;
  double count, seed, region_x[2], region_y[2];
  double dx[2] = {s->terrain_centre[0] - 0.5 * s->terrain_length_m,
                  s->terrain_centre[0] + 0.5 * s->terrain_length_m};
  double dy[2] = {s->terrain_centre[1] - 0.5 * s->terrain_width_m,
                  s->terrain_centre[1] + 0.5 * s->terrain_width_m};
  double ko_dflt[4] = {s->start[0] - 1.0, s->start[0] + 1.0, s->start[1] - 1.0, s->start[1] + 1.0};
  if (sim_json_check_keys(c, o, path, k_stone_keys) ||
      sim_json_value(c, p, o, "count", path, 0, 0, SIM_NONNEG, NULL, &count) ||
      sim_json_value(c, p, o, "density_per_m2", path, 0, 0, SIM_NONNEG, "1/m^2", &t->density_per_m2) ||
      sim_json_value(c, p, o, "d_min_m", path, 1, 0, SIM_POSITIVE, "m", &t->d_min_m) ||
      sim_json_value(c, p, o, "d_max_m", path, 1, 0, SIM_POSITIVE, "m", &t->d_max_m) ||
      sim_json_value(c, p, o, "exponent", path, 0, 2.5, SIM_POSITIVE, NULL, &t->exponent) ||
      sim_json_value(c, p, o, "irregularity", path, 0, 0.5, SIM_UNIT, NULL, &t->irregularity) ||
      sim_json_value(c, p, o, "flatness", path, 0, 0.7, SIM_UNIT, NULL, &t->flatness) ||
      sim_json_value(c, p, o, "burial", path, 0, 0.2, SIM_UNIT, NULL, &t->burial) ||
      sim_json_vec(c, p, o, "x_m", path, 0, 2, dx, region_x) ||
      sim_json_vec(c, p, o, "y_m", path, 0, 2, dy, region_y) ||
      sim_json_vec(c, p, o, "keep_out_m", path, 0, 4, ko_dflt, t->keep_out) ||
      sim_json_value(c, p, o, "gap_m", path, 0, 0.01, SIM_NONNEG, "m", &t->gap_m) ||
      sim_json_value(c, p, o, "seed", path, 0, 1, SIM_NONNEG, NULL, &seed) ||
      sim_json_value(c, p, o, "friction", path, 0, 0.8, SIM_POSITIVE, NULL, &s->stone_mu))
    return -1;
  if (count != floor(count) || count > 4096) return sim_json_fail(c, "$.stones.count", "value %g: expected a whole number from 0 to 4096", count);
  if (count == 0 && t->density_per_m2 <= 0) return sim_json_fail(c, "$.stones", "neither count nor density_per_m2: expected one of them > 0");
  if (seed != floor(seed) || seed > 9e15) return sim_json_fail(c, "$.stones.seed", "value %g: expected a whole number from 0 to 9e15", seed);
  if (!(region_x[0] < region_x[1])) return sim_json_fail(c, "$.stones.x_m", "value [%g, %g]: expected [low, high] with low < high", region_x[0], region_x[1]);
  if (!(region_y[0] < region_y[1])) return sim_json_fail(c, "$.stones.y_m", "value [%g, %g]: expected [low, high] with low < high", region_y[0], region_y[1]);
  if (!(t->d_min_m <= t->d_max_m)) return sim_json_fail(c, "$.stones.d_max_m", "value %g: expected at least d_min_m (%g m)", t->d_max_m, t->d_min_m);
  if (!(t->flatness > 0)) return sim_json_fail(c, "$.stones.flatness", "value %g: expected a ratio in (0, 1]", t->flatness);
  if (t->burial > 0.9) return sim_json_fail(c, "$.stones.burial", "value %g: expected a buried share from 0 to 0.9", t->burial);
  t->count = (int)count;
  t->seed = (uint64_t)seed;
  memcpy(t->x_m, region_x, sizeof t->x_m);
  memcpy(t->y_m, region_y, sizeof t->y_m);
  s->has_stones = 1;
  return 0;
}

/* variations: {"name": [values...], ...}, a scenario parameter's numbers, or soil / gravity
 * names */
static int read_variations(SimJsonCtx *c, const SimParams *p, const cJSON *v, SimScenario *s) {
  if (sim_json_expect_object(c, v, "$.variations")) return -1;
  int na = 0;
  for (const cJSON *ax = v->child; ax; ax = ax->next) {
    char path[128];
    sim_json_path_key(path, sizeof path, "$.variations", ax->string);
    if (na >= SIM_MAX_VARIANT_AXES) return sim_json_fail(c, path, "more than %d variations: expected fewer", SIM_MAX_VARIANT_AXES);
    int is_text = strcmp(ax->string, "soil") == 0 || strcmp(ax->string, "gravity") == 0;
    int settable = 0;
    for (int i = 0; i < sim_params_count(p); i++)
      if (sim_params_is_settable(p, i) && strcmp(sim_params_name(p, i), ax->string) == 0)
        settable = 1;
    if (!is_text && !settable)
      return sim_json_fail(c, path, "unknown name \"%s\": expected soil, gravity or a parameter of $.parameters (not a derived name)", ax->string);
    if (!cJSON_IsArray(ax) || cJSON_GetArraySize(ax) < 1 || cJSON_GetArraySize(ax) > SIM_MAX_VARIANT_VALUES)
      return sim_json_fail(c, path, "expected an array of 1 to %d values", SIM_MAX_VARIANT_VALUES);
    snprintf(s->var_axis[na].name, sizeof s->var_axis[na].name, "%s", ax->string);
    int k = 0;
    for (const cJSON *it = ax->child; it; it = it->next, k++) {
      char pi[160];
      sim_json_path_index(pi, sizeof pi, path, k);
      if (is_text) {
        if (!cJSON_IsString(it) || !is_name(it->valuestring) || strlen(it->valuestring) >= 32)
          return sim_json_fail(c, pi, "expected a %s name (up to 31 characters)", ax->string);
        if (strcmp(ax->string, "gravity") == 0 && strcmp(it->valuestring, "mars") != 0 &&
            strcmp(it->valuestring, "moon") != 0 && strcmp(it->valuestring, "earth") != 0)
          return sim_json_fail(c, pi, "value \"%s\": expected mars, moon or earth", it->valuestring);
        snprintf(s->var_axis[na].text[k], sizeof s->var_axis[na].text[k], "%s", it->valuestring);
      } else {
        if (!cJSON_IsNumber(it) || !isfinite(it->valuedouble))
          return sim_json_fail(c, pi, "expected a finite number");
        s->var_axis[na].value[k] = it->valuedouble;
      }
    }
    s->var_axis[na].nvalue = k;
    na++;
  }
  s->nvar_axis = na;
  return 0;
}

/* soil, terrain grid and patches, drawbar load stages */
static int read_soft_ground(SimJsonCtx *c, const SimParams *p, const cJSON *root, SimScenario *s) {
  if (sim_json_string(c, root, "soil", "$", 0, "", s->soil, sizeof s->soil) ||
      sim_json_string(c, root, "model", "$", 0, "", s->model, sizeof s->model))
    return -1;
  snprintf(s->soil_origin, sizeof s->soil_origin, "%s", s->soil[0] ? "$.soil" : "");
  if (s->soil[0] && !is_name(s->soil)) return sim_json_fail(c, "$.soil", "value \"%s\": expected a soil name or file", s->soil);
  if (s->model[0] && !is_name(s->model)) return sim_json_fail(c, "$.model", "value \"%s\": expected a soil model name", s->model);
  const cJSON *t = cJSON_GetObjectItemCaseSensitive(root, "terrain");
  s->slices = 3; /* for a 0.12 m wheel on a 0.02 m grid: a slice spans two cells (narrower
                    slices sample the same nodes through the bilinear surface) */
  s->berm_fraction = 0.2;
  s->terrain_cell_m = 0.02;
  s->terrain_length_m = 10;
  s->terrain_width_m = 4;
  double centre_dflt[2] = {s->start[0] + 4, s->start[1]};
  memcpy(s->terrain_centre, centre_dflt, sizeof centre_dflt);
  if (t) {
    double sl;
    if (sim_json_check_keys(c, t, "$.terrain", k_terrain_keys) ||
        sim_json_value(c, p, t, "length_m", "$.terrain", 0, 10, SIM_POSITIVE, "m", &s->terrain_length_m) ||
        sim_json_value(c, p, t, "width_m", "$.terrain", 0, 4, SIM_POSITIVE, "m", &s->terrain_width_m) ||
        sim_json_value(c, p, t, "cell_m", "$.terrain", 0, 0.02, SIM_POSITIVE, "m", &s->terrain_cell_m) ||
        sim_json_vec(c, p, t, "centre_m", "$.terrain", 0, 2, centre_dflt, s->terrain_centre) ||
        sim_json_value(c, p, t, "slices", "$.terrain", 0, 3, SIM_POSITIVE, NULL, &sl) ||
        sim_json_value(c, p, t, "berm_fraction", "$.terrain", 0, 0.2, SIM_UNIT, NULL, &s->berm_fraction))
      return -1;
    if (!(s->terrain_cell_m >= 0.005 && s->terrain_cell_m <= 0.2))
      return sim_json_fail(c, "$.terrain.cell_m", "value %g: expected a cell size from 0.005 to 0.2 m", s->terrain_cell_m);
    if (sl != floor(sl) || sl > 32) return sim_json_fail(c, "$.terrain.slices", "value %g: expected a whole number from 1 to 32", sl);
    s->slices = (int)sl;
    if (s->terrain_length_m * s->terrain_width_m / (s->terrain_cell_m * s->terrain_cell_m) > 5e7)
      return sim_json_fail(c, "$.terrain", "%g x %g m at %g m cells: expected at most 5e7 cells", s->terrain_length_m, s->terrain_width_m, s->terrain_cell_m);
    const cJSON *rl = cJSON_GetObjectItemCaseSensitive(t, "relief");
    if (rl && read_relief(c, p, rl, s)) return -1;
    const cJSON *pa = cJSON_GetObjectItemCaseSensitive(t, "patches");
    if (pa) {
      if (sim_json_expect_array(c, pa, "$.terrain.patches")) return -1;
      int i = 0;
      for (const cJSON *o = pa->child; o; o = o->next, i++) {
        char path[64];
        sim_json_path_index(path, sizeof path, "$.terrain.patches", i);
        if (i >= SIM_MAX_PATCHES) return sim_json_fail(c, path, "too many patches: expected at most %d", SIM_MAX_PATCHES);
        if (sim_json_check_keys(c, o, path, k_patch_keys) ||
            sim_json_vec(c, p, o, "x_m", path, 1, 2, NULL, s->patch[i].x_m) ||
            sim_json_vec(c, p, o, "y_m", path, 1, 2, NULL, s->patch[i].y_m) ||
            sim_json_string(c, o, "soil", path, 1, NULL, s->patch[i].soil, sizeof s->patch[i].soil))
          return -1;
        char pp[96];
        if (!(s->patch[i].x_m[0] < s->patch[i].x_m[1]))
          return sim_json_fail(c, sim_json_path_key(pp, sizeof pp, path, "x_m"), "value [%g, %g]: expected [low, high] with low < high", s->patch[i].x_m[0], s->patch[i].x_m[1]);
        if (!(s->patch[i].y_m[0] < s->patch[i].y_m[1]))
          return sim_json_fail(c, sim_json_path_key(pp, sizeof pp, path, "y_m"), "value [%g, %g]: expected [low, high] with low < high", s->patch[i].y_m[0], s->patch[i].y_m[1]);
        if (!is_name(s->patch[i].soil)) return sim_json_fail(c, sim_json_path_key(pp, sizeof pp, path, "soil"), "value \"%s\": expected a soil name or file", s->patch[i].soil);
      }
      s->npatch = i;
    }
  }
  const cJSON *stn = cJSON_GetObjectItemCaseSensitive(root, "stones");
  if (stn && read_stones(c, p, stn, s)) return -1;
  const cJSON *var = cJSON_GetObjectItemCaseSensitive(root, "variations");
  if (var && read_variations(c, p, var, s)) return -1;
  /* relief and smooth or downhill ground need the grid: rigid ground unless a soil is named */
  if (!s->soil[0] && (t || s->relief != SIM_RELIEF_NONE || !terra_ground_is_plane(&s->ground))) {
    if (s->relief != SIM_RELIEF_NONE || s->ground.step_edge_m > 0 ||
        s->ground.type == TERRA_GROUND_DOWNHILL || t) {
      snprintf(s->soil, sizeof s->soil, "hard");
      s->soil_implicit = 1;
    }
  }
  const cJSON *db = cJSON_GetObjectItemCaseSensitive(root, "drawbar");
  if (db) {
    if (sim_json_check_keys(c, db, "$.drawbar", k_drawbar_keys) ||
        sim_json_value(c, p, db, "stage_s", "$.drawbar", 1, 0, SIM_POSITIVE, "s", &s->drawbar_stage_s))
      return -1;
    const cJSON *ld = cJSON_GetObjectItemCaseSensitive(db, "loads_N");
    if (!ld) return sim_json_fail(c, "$.drawbar.loads_N", "missing required field: expected an array of loads in N");
    if (sim_json_expect_array(c, ld, "$.drawbar.loads_N")) return -1;
    int n = cJSON_GetArraySize(ld);
    if (n < 1 || n > SIM_MAX_DRAWBAR) return sim_json_fail(c, "$.drawbar.loads_N", "%d loads: expected 1 to %d", n, SIM_MAX_DRAWBAR);
    if (sim_json_vec(c, p, db, "loads_N", "$.drawbar", 1, n, NULL, s->drawbar_N)) return -1;
    for (int i = 0; i < n; i++)
      if (!(s->drawbar_N[i] >= 0)) return sim_json_fail(c, "$.drawbar.loads_N", "value %g: expected loads >= 0 N", s->drawbar_N[i]);
    s->ndrawbar = n;
  }
  return 0;
}

static int load_scenario(SimJsonCtx *c, const cJSON *root, const SimOverride *ovr, int novr,
                         int *used, SimScenario *s) {
  if (sim_json_check_keys(c, root, "$", k_keys)) return -1;
  SimParams *p = sim_params_create();
  if (!p) return sim_json_fail_as(c, SIM_ENOMEM, "$", "out of memory");
  s->params = p;
  if (sim_json_string(c, root, "name", "$", 1, NULL, s->name, sizeof s->name)) return -1;
  if (sim_json_string(c, root, "rover", "$", 1, NULL, s->rover, sizeof s->rover)) return -1;
  if (sim_json_parameters(c, p, root, 0, NULL, NULL) || sim_json_derived(c, p, root, 0)) return -1;
  for (int i = 0; i < novr; i++) {
    int rc = sim_params_set(p, ovr[i].name, ovr[i].value);
    if (rc == -3) {
      char ex[160];
      c->failed = 1;
      snprintf(c->err, c->err_size, "--set %s=%g: expected %s (the bounds of parameter %s of scenario %s, %s)",
               ovr[i].name, ovr[i].value, sim_params_expect_text(p, ovr[i].name, ex, sizeof ex),
               ovr[i].name, s->name, sim_params_where(p, ovr[i].name));
      return -1;
    }
    if (rc == 0 && used) used[i] = 1;
  }
  char perr[1024];
  if (sim_params_resolve(p, perr, sizeof perr)) {
    c->failed = 1;
    snprintf(c->err, c->err_size, "%s", perr);
    return -1;
  }
  if (read_gravity(c, p, root, s->gravity)) return -1;
  /* ground */
  const cJSON *g = cJSON_GetObjectItemCaseSensitive(root, "ground");
  if (!g) return sim_json_fail(c, "$.ground", "missing required field: expected a ground object");
  if (sim_json_check_keys(c, g, "$.ground", k_ground_keys)) return -1;
  char type[32];
  if (sim_json_string(c, g, "type", "$.ground", 1, NULL, type, sizeof type)) return -1;
  if (sim_json_value(c, p, g, "friction", "$.ground", 1, 0, SIM_POSITIVE, NULL, &s->mu)) return -1;
  s->ground = terra_ground_default();
  if (strcmp(type, "plane") == 0) {
    s->ground.type = TERRA_GROUND_PLANE;
  } else if (strcmp(type, "slope") == 0) {
    double a;
    s->ground.type = TERRA_GROUND_SLOPE;
    if (sim_json_value(c, p, g, "slope_deg", "$.ground", 1, 0, SIM_ANY, "deg", &a)) return -1;
    if (!(fabs(a) < 80)) return sim_json_fail(c, "$.ground.slope_deg", "value %g: expected an angle within (-80, 80) degrees", a);
    s->ground.slope_rad = a * DEG;
  } else if (strcmp(type, "step") == 0) {
    s->ground.type = TERRA_GROUND_STEP;
    if (sim_json_value(c, p, g, "step_x_m", "$.ground", 1, 0, SIM_ANY, "m", &s->ground.step_x_m) ||
        sim_json_value(c, p, g, "step_height_m", "$.ground", 1, 0, SIM_ANY, "m", &s->ground.step_height_m))
      return -1;
    if (s->ground.step_height_m == 0) return sim_json_fail(c, "$.ground.step_height_m", "value 0: expected a non-zero step height in m");
  } else if (strcmp(type, "downhill") == 0) {
    double a;
    s->ground.type = TERRA_GROUND_DOWNHILL;
    if (sim_json_value(c, p, g, "slope_deg", "$.ground", 1, 0, SIM_ANY, "deg", &a) ||
        sim_json_value(c, p, g, "step_x_m", "$.ground", 1, 0, SIM_ANY, "m", &s->ground.step_x_m) ||
        sim_json_value(c, p, g, "step_height_m", "$.ground", 1, 0, SIM_ANY, "m", &s->ground.step_height_m))
      return -1;
    if (!(a >= 0 && a < 80)) return sim_json_fail(c, "$.ground.slope_deg", "value %g: expected a descent from 0 to 80 degrees", a);
    if (!(s->ground.step_height_m <= 0)) return sim_json_fail(c, "$.ground.step_height_m", "value %g: expected a step down (<= 0 m)", s->ground.step_height_m);
    s->ground.slope_rad = a * DEG;
  } else {
    return sim_json_fail(c, "$.ground.type", "value \"%s\": expected one of plane, slope, step, downhill", type);
  }
  if (sim_json_value(c, p, g, "edge_m", "$.ground", 0, 0, SIM_NONNEG, "m", &s->ground.step_edge_m)) return -1;
  if (s->ground.step_edge_m > 0 && terra_ground_is_plane(&s->ground))
    return sim_json_fail(c, "$.ground.edge_m", "value %g: expected only with a step or downhill ground", s->ground.step_edge_m);
  /* start pose */
  const cJSON *st = cJSON_GetObjectItemCaseSensitive(root, "start");
  static const double start_dflt[3] = {0, 0, 0.005};
  double yaw = 0;
  if (st) {
    if (sim_json_check_keys(c, st, "$.start", k_start_keys) ||
        sim_json_vec(c, p, st, "position_m", "$.start", 0, 3, start_dflt, s->start) ||
        sim_json_value(c, p, st, "yaw_deg", "$.start", 0, 0, SIM_ANY, "deg", &yaw))
      return -1;
    if (s->start[2] < 0) return sim_json_fail(c, "$.start.position_m[2]", "value %g: expected a height above the ground >= 0 m", s->start[2]);
  } else {
    memcpy(s->start, start_dflt, sizeof s->start);
  }
  s->start_yaw_rad = yaw * DEG;
  if (read_soft_ground(c, p, root, s)) return -1;
  const cJSON *ini = cJSON_GetObjectItemCaseSensitive(root, "initial");
  if (ini) {
    if (sim_json_check_keys(c, ini, "$.initial", k_initial_keys) ||
        sim_json_value(c, p, ini, "speed_m_s", "$.initial", 0, 0, SIM_NONNEG, "m/s", &s->init_speed_m_s))
      return -1;
    const cJSON *jd = cJSON_GetObjectItemCaseSensitive(ini, "joints_deg");
    if (jd) {
      if (sim_json_expect_object(c, jd, "$.initial.joints_deg")) return -1;
      for (const cJSON *it = jd->child; it; it = it->next) {
        char pp[160];
        sim_json_path_key(pp, sizeof pp, "$.initial.joints_deg", it->string);
        if (s->ninit_joint >= 16) return sim_json_fail(c, pp, "more than 16 joints: expected fewer");
        if (strlen(it->string) >= sizeof s->init_joint[0].name)
          return sim_json_fail(c, pp, "name too long: expected a joint name of the rover");
        double deg;
        if (sim_json_value(c, p, jd, it->string, "$.initial.joints_deg", 1, 0, SIM_ANY, "deg", &deg)) return -1;
        if (!(fabs(deg) <= 90)) return sim_json_fail(c, pp, "value %g: expected an angle within [-90, 90] degrees", deg);
        snprintf(s->init_joint[s->ninit_joint].name, sizeof s->init_joint[0].name, "%s", it->string);
        s->init_joint[s->ninit_joint++].angle_rad = deg * DEG;
      }
    }
  }
  /* drive command */
  const cJSON *dr = cJSON_GetObjectItemCaseSensitive(root, "drive");
  if (!dr) return sim_json_fail(c, "$.drive", "missing required field: expected {\"speed_m_s\": ...}");
  if (sim_json_check_keys(c, dr, "$.drive", k_drive_keys) ||
      sim_json_value(c, p, dr, "speed_m_s", "$.drive", 1, 0, SIM_NONNEG, "m/s", &s->speed_m_s) ||
      sim_json_value(c, p, dr, "ramp_s", "$.drive", 0, 1.0, SIM_NONNEG, "s", &s->ramp_s))
    return -1;
  /* --set speed=v is --speed v, also where the file writes the speed as a number */
  double dummy;
  if (sim_params_get(p, "speed", &dummy) != 0)
    for (int i = 0; i < novr; i++)
      if (strcmp(ovr[i].name, "speed") == 0) {
        if (!(ovr[i].value >= 0))
          return sim_json_fail(c, "$.drive.speed_m_s", "--set speed=%g: expected a speed >= 0 in m/s", ovr[i].value);
        s->speed_m_s = ovr[i].value;
        if (used) used[i] = 1;
      }
  /* run limits */
  double iters;
  if (sim_json_value(c, p, root, "duration_s", "$", 1, 0, SIM_POSITIVE, "s", &s->duration_s) ||
      sim_json_value(c, p, root, "settle_s", "$", 0, 1.0, SIM_NONNEG, "s", &s->settle_s) ||
      sim_json_value(c, p, root, "dt_s", "$", 0, 0.005, SIM_POSITIVE, "s", &s->dt_s) ||
      sim_json_value(c, p, root, "goal_m", "$", 0, 0, SIM_NONNEG, "m", &s->goal_m) ||
      sim_json_value(c, p, root, "tipped_deg", "$", 0, 80, SIM_POSITIVE, "deg", &s->tipped_deg) ||
      sim_json_value(c, p, root, "max_wall_s", "$", 0, SIM_DEFAULT_MAX_WALL_S, SIM_POSITIVE, "s", &s->max_wall_s) ||
      sim_json_value(c, p, root, "telemetry_hz", "$", 0, 10, SIM_POSITIVE, "Hz", &s->telemetry_hz) ||
      sim_json_value(c, p, root, "solver_iterations", "$", 0, 20, SIM_POSITIVE, NULL, &iters))
    return -1;
  if (s->duration_s > SIM_MAX_DURATION_S) return sim_json_fail(c, "$.duration_s", "value %g: expected at most %g s", s->duration_s, SIM_MAX_DURATION_S);
  if (s->dt_s > 0.05) return sim_json_fail(c, "$.dt_s", "value %g: expected a time step of at most 0.05 s", s->dt_s);
  if (s->settle_s >= s->duration_s) return sim_json_fail(c, "$.settle_s", "value %g: expected less than duration_s (%g)", s->settle_s, s->duration_s);
  if (s->init_speed_m_s > 0 && s->settle_s > 0)
    return sim_json_fail(c, "$.settle_s", "value %g: expected 0 with $.initial.speed_m_s (a rover that starts moving is not held to settle)", s->settle_s);
  if (iters > 1000 || iters != floor(iters)) return sim_json_fail(c, "$.solver_iterations", "value %g: expected a whole number from 1 to 1000", iters);
  s->solver_iterations = (int)iters;
  char solver[16];
  if (sim_json_string(c, root, "solver", "$", 0, "direct", solver, sizeof solver)) return -1;
  if (strcmp(solver, "direct") == 0) s->solver_direct = 1;
  else if (strcmp(solver, "iterative") == 0) s->solver_direct = 0;
  else return sim_json_fail(c, "$.solver", "value \"%s\": expected direct or iterative", solver);
  char held[16];
  if (sim_json_string(c, root, "held_joints", "$", 0, "weld", held, sizeof held)) return -1;
  if (strcmp(held, "weld") == 0) s->servo_held_joints = 0;
  else if (strcmp(held, "servo") == 0) s->servo_held_joints = 1;
  else return sim_json_fail(c, "$.held_joints", "value \"%s\": expected weld or servo", held);
  const cJSON *sk = cJSON_GetObjectItemCaseSensitive(root, "stuck");
  s->stuck_window_s = 10;
  s->stuck_fraction = 0.1;
  if (sk && (sim_json_check_keys(c, sk, "$.stuck", k_stuck_keys) ||
             sim_json_value(c, p, sk, "window_s", "$.stuck", 0, 10, SIM_POSITIVE, "s", &s->stuck_window_s) ||
             sim_json_value(c, p, sk, "fraction", "$.stuck", 0, 0.1, SIM_UNIT, NULL, &s->stuck_fraction)))
    return -1;
  return sim_json_check_unused(c, p);
}

static SimScenario *finish(SimJsonCtx *c, cJSON *root, const char *name, const SimOverride *ovr,
                           int novr, int *used, SimStatus *status) {
  SimStatus st_none;
  if (!status) status = &st_none;
  *status = SIM_OK;
  if (!root) {
    *status = c->failed ? (SimStatus)c->failed : SIM_EBADINPUT;
    return NULL;
  }
  SimScenario *s = calloc(1, sizeof *s);
  if (!s) {
    cJSON_Delete(root);
    snprintf(c->err, c->err_size, "%s: out of memory", name);
    *status = SIM_ENOMEM;
    return NULL;
  }
  snprintf(s->file, sizeof s->file, "%s", name);
  int rc = load_scenario(c, root, ovr, novr, used, s);
  if (rc && s->params) sim_json_misspelt_key(c, root, s->params);
  cJSON_Delete(root);
  if (rc) {
    *status = c->failed ? (SimStatus)c->failed : SIM_EBADINPUT;
    sim_scenario_free(s);
    return NULL;
  }
  return s;
}

SimScenario *sim_scenario_load_status(const char *path, const SimOverride *ovr, int novr,
                                      int *used, SimStatus *status, char *err,
                                      size_t err_size) {
  SimJsonCtx c = {path, err, err_size, 0};
  return finish(&c, sim_json_load_file(&c, path), path, ovr, novr, used, status);
}

SimScenario *sim_scenario_load(const char *path, const SimOverride *ovr, int novr, int *used,
                               char *err, size_t err_size) {
  return sim_scenario_load_status(path, ovr, novr, used, NULL, err, err_size);
}

SimScenario *sim_scenario_load_text(const char *name, const char *text, size_t len,
                                    const SimOverride *ovr, int novr, int *used, char *err,
                                    size_t err_size) {
  SimJsonCtx c = {name, err, err_size, 0};
  return finish(&c, sim_json_parse_text(&c, text, len), name, ovr, novr, used, NULL);
}

void sim_scenario_free(SimScenario *s) {
  if (!s) return;
  sim_params_free(s->params);
  free(s);
}

int sim_scenario_param_names(const SimScenario *s, char *buf, size_t size) {
  return sim_params_settable_names(s->params, buf, size);
}

int sim_scenario_variant_count(const SimScenario *s) {
  int n = 1;
  for (int a = 0; a < s->nvar_axis; a++) n *= s->var_axis[a].nvalue;
  return n;
}

/* the value index of each axis for instance k (1-based; the first axis varies slowest) */
static void variant_indices(const SimScenario *s, int k, int *idx) {
  int rem = k - 1;
  for (int a = s->nvar_axis - 1; a >= 0; a--) {
    idx[a] = rem % s->var_axis[a].nvalue;
    rem /= s->var_axis[a].nvalue;
  }
}

int sim_scenario_variant_text(const SimScenario *s, int k, char *buf, size_t size) {
  if (k < 1 || k > sim_scenario_variant_count(s)) return -1;
  int idx[SIM_MAX_VARIANT_AXES];
  variant_indices(s, k, idx);
  size_t used = 0;
  buf[0] = 0;
  for (int a = 0; a < s->nvar_axis && used < size; a++) {
    const char *sep = a ? " " : "";
    int w;
    if (s->var_axis[a].text[idx[a]][0])
      w = snprintf(buf + used, size - used, "%s%s=%s", sep, s->var_axis[a].name,
                   s->var_axis[a].text[idx[a]]);
    else
      w = snprintf(buf + used, size - used, "%s%s=%g", sep, s->var_axis[a].name,
                   s->var_axis[a].value[idx[a]]);
    if (w < 0) break;
    used += (size_t)w;
  }
  return 0;
}

SimScenario *sim_scenario_load_variant(const char *path, int k, const SimOverride *ovr, int novr,
                                       int *used, SimStatus *status, char *err,
                                       size_t err_size) {
  SimStatus st_none;
  if (!status) status = &st_none;
  SimScenario *s = sim_scenario_load_status(path, ovr, novr, used, status, err, err_size);
  if (!s || k == 0) return s;
  int n = sim_scenario_variant_count(s);
  if (k < 1 || k > n) {
    *status = SIM_EBADINPUT;
    snprintf(err, err_size, "%s: --variant %d: expected 1 to %d (roverlab scenarios %s lists "
             "them)", path, k, n, path);
    sim_scenario_free(s);
    return NULL;
  }
  /* the variant's numbers go first, the user's overrides after them (the user's win) */
  SimOverride all[SIM_MAX_VARIANT_AXES + 64];
  int na = 0, idx[SIM_MAX_VARIANT_AXES];
  char soil[32] = "", gravity[32] = "", soil_origin[48] = "";
  variant_indices(s, k, idx);
  for (int a = 0; a < s->nvar_axis; a++) {
    if (strcmp(s->var_axis[a].name, "soil") == 0) {
      snprintf(soil, sizeof soil, "%s", s->var_axis[a].text[idx[a]]);
      snprintf(soil_origin, sizeof soil_origin, "$.variations.soil[%d]", idx[a]);
    } else if (strcmp(s->var_axis[a].name, "gravity") == 0) {
      snprintf(gravity, sizeof gravity, "%s", s->var_axis[a].text[idx[a]]);
    } else {
      snprintf(all[na].name, sizeof all[na].name, "%s", s->var_axis[a].name);
      all[na++].value = s->var_axis[a].value[idx[a]];
    }
  }
  int nv = na;
  for (int i = 0; i < novr && na < (int)(sizeof all / sizeof all[0]); i++) all[na++] = ovr[i];
  int used_all[SIM_MAX_VARIANT_AXES + 64] = {0};
  sim_scenario_free(s);
  s = sim_scenario_load_status(path, all, na, used_all, status, err, err_size);
  if (!s) return NULL;
  for (int i = 0; used && i < novr; i++) used[i] = used_all[nv + i];
  if (soil[0]) {
    snprintf(s->soil, sizeof s->soil, "%s", soil);
    snprintf(s->soil_origin, sizeof s->soil_origin, "%s", soil_origin);
    s->soil_implicit = 0;
  }
  if (gravity[0]) {
    s->gravity[0] = s->gravity[1] = 0;
    s->gravity[2] = strcmp(gravity, "moon") == 0 ? -1.62 : (strcmp(gravity, "earth") == 0 ? -9.81 : -3.711);
  }
  s->variant = k;
  return s;
}

const char *sim_scenario_name(const SimScenario *s) { return s->name; }
const char *sim_scenario_rover(const SimScenario *s) { return s->rover; }
const char *sim_scenario_soil(const SimScenario *s) { return s->soil; }
const char *sim_scenario_model(const SimScenario *s) { return s->model; }
int sim_scenario_rigid_grid(const SimScenario *s) { return s->soil_implicit; }
int sim_scenario_has_stones(const SimScenario *s) { return s->has_stones; }
int sim_scenario_variant(const SimScenario *s) { return s->variant; }
int sim_scenario_variation_axes(const SimScenario *s) { return s->nvar_axis; }
const char *sim_scenario_file(const SimScenario *s) { return s->file; }
int sim_scenario_varies(const SimScenario *s, const char *name) {
  for (int a = 0; a < s->nvar_axis; a++)
    if (strcmp(s->var_axis[a].name, name) == 0) return 1;
  return 0;
}

/* the field a key names, its name in files, and the least it may be (open or closed) */
static double *key_field(SimScenario *s, SimScenarioKey key, const char **name) {
  switch (key) {
    case SIM_SCENARIO_DURATION: *name = "duration_s"; return &s->duration_s;
    case SIM_SCENARIO_SETTLE: *name = "settle_s"; return &s->settle_s;
    case SIM_SCENARIO_DT: *name = "dt_s"; return &s->dt_s;
    case SIM_SCENARIO_SPEED: *name = "speed_m_s"; return &s->speed_m_s;
    case SIM_SCENARIO_GOAL: *name = "goal_m"; return &s->goal_m;
    case SIM_SCENARIO_TELEMETRY_HZ: *name = "telemetry_hz"; return &s->telemetry_hz;
    case SIM_SCENARIO_MAX_WALL: *name = "max_wall_s"; return &s->max_wall_s;
    case SIM_SCENARIO_RAMP: *name = "ramp_s"; return &s->ramp_s;
  }
  *name = NULL;
  return NULL;
}

double sim_scenario_get(const SimScenario *s, SimScenarioKey key) {
  const char *name;
  const double *f = key_field((SimScenario *)s, key, &name);
  return f ? *f : NAN;
}

int sim_scenario_set(SimScenario *s, SimScenarioKey key, double v, char *err, size_t err_size) {
  const char *name;
  double *f = key_field(s, key, &name);
  if (!f) {
    snprintf(err, err_size, "scenario key %d: expected a SimScenarioKey", (int)key);
    return -1;
  }
  /* zero is allowed for the settling time, the speed, the goal and the ramp */
  int nonneg = key == SIM_SCENARIO_SETTLE || key == SIM_SCENARIO_SPEED ||
               key == SIM_SCENARIO_GOAL || key == SIM_SCENARIO_RAMP;
  if (!isfinite(v) || (nonneg ? !(v >= 0) : !(v > 0))) {
    snprintf(err, err_size, "%s %g: expected a %s number", name, v,
             nonneg ? "non-negative" : "positive");
    return -1;
  }
  if (key == SIM_SCENARIO_DURATION && v > SIM_MAX_DURATION_S) {
    snprintf(err, err_size, "%s %g: expected at most %g s", name, v, SIM_MAX_DURATION_S);
    return -1;
  }
  if (key == SIM_SCENARIO_DURATION && !(v > s->settle_s)) {
    snprintf(err, err_size, "%s %g: expected more than settle_s (%g s)", name, v, s->settle_s);
    return -1;
  }
  if (key == SIM_SCENARIO_SETTLE && !(v < s->duration_s)) {
    snprintf(err, err_size, "%s %g: expected less than duration_s (%g s)", name, v,
             s->duration_s);
    return -1;
  }
  if (key == SIM_SCENARIO_DT && v > 0.05) {
    snprintf(err, err_size, "%s %g: expected a time step of at most 0.05 s", name, v);
    return -1;
  }
  *f = v;
  return 0;
}
