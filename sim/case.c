/* case.c - one case assembled from its definition: the scenario (and variant), its soils and
 * their models, the rover; the overrides split between them, and the checks that need them
 * together (the commanded speed against the motors, parameter names nobody knows). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sim.h"
#include "plugin_host.h"
#include "soil_set.h"

static const char *const k_families[] = {"exomars", "rocker_bogie", "four_wheel", NULL};

static const char *label(const char *l, const char *dflt) { return l ? l : dflt; }

void sim_case_free(SimCase *c) {
  if (!c) return;
  sim_rover_free(c->rover);
  sim_soil_set_free(c->soils);
  sim_scenario_free(c->scenario);
  memset(c, 0, sizeof *c);
}

/* the rover's file: the definition's, or the scenario's relative to the scenario file */
static int rover_path(const SimCaseDef *d, const SimScenario *sc, const char *spath, char *out,
                      size_t size, char *err, size_t err_size) {
  const char *name = d->rover ? d->rover : sc->rover;
  if (sim_path_resolve(name, d->rover ? NULL : spath, d->assets_dir, "rovers", out, size) >= 0 &&
      (d->rover || access(out, F_OK) == 0))
    return 0;
  char list[256] = {0};
  for (int i = 0; k_families[i]; i++)
    snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", i ? ", " : "", k_families[i]);
  if (d->rover)
    snprintf(err, err_size, "%s \"%s\": unknown rover family: expected one of %s (files in "
             "%s/rovers) or a path to a rover file", label(d->rover_label, "--rover"), name, list,
             d->assets_dir);
  else
    snprintf(err, err_size, "%s: $.rover: value \"%s\": unknown rover family (no file %s): "
             "expected one of %s (files in %s/rovers) or a path to a rover file", sc->file,
             sc->rover, out, list, d->assets_dir);
  return -1;
}

int sim_case_load(const SimCaseDef *d, SimCase *c, char *err, size_t err_size) {
  char spath[1024];
  memset(c, 0, sizeof *c);
  if (d->novr < 0 || d->novr > SIM_CASE_MAX_OVERRIDES) {
    snprintf(err, err_size, "%d parameter overrides: expected at most %d", d->novr,
             SIM_CASE_MAX_OVERRIDES);
    c->status = SIM_EBADINPUT;
    return -1;
  }
  if (!d->scenario ||
      sim_path_resolve(d->scenario, NULL, d->assets_dir, "scenarios", spath, sizeof spath) < 0) {
    snprintf(err, err_size, "unknown scenario \"%s\": expected a file in %s/scenarios or a path "
             "to a scenario file", d->scenario ? d->scenario : "", d->assets_dir);
    c->status = SIM_EBADINPUT;
    return -1;
  }
  SimStatus st = SIM_OK;
  SimScenario *sc = sim_scenario_load_variant(spath, d->variant, d->ovr, d->novr, c->used, &st,
                                              err, err_size);
  if (!sc) {
    c->status = st;
    return -1;
  }
  c->scenario = sc;
  if (d->duration_s > 0) sc->duration_s = d->duration_s;
  if (d->speed_m_s >= 0) sc->speed_m_s = d->speed_m_s;
  if (d->dt_s > 0) sc->dt_s = d->dt_s;
  if (d->goal_m > 0) sc->goal_m = d->goal_m;
  if (d->solver) {
    if (strcmp(d->solver, "direct") == 0) sc->solver_direct = 1;
    else if (strcmp(d->solver, "iterative") == 0) sc->solver_direct = 0;
    else {
      snprintf(err, err_size, "%s \"%s\": expected direct or iterative",
               label(d->solver_label, "--solver"), d->solver);
      goto fail;
    }
  }
  if (sc->settle_s >= sc->duration_s) {
    snprintf(err, err_size, "%s %g: expected more than the scenario's settle_s (%g s)",
             label(d->duration_label, "--duration"), sc->duration_s, sc->settle_s);
    goto fail;
  }
  if (sc->dt_s > 0.05) {
    snprintf(err, err_size, "%s %g: expected a time step of at most 0.05 s",
             label(d->dt_label, "--dt"), sc->dt_s);
    goto fail;
  }
  if (rover_path(d, sc, spath, c->rover_path, sizeof c->rover_path, err, err_size)) goto fail;
  if (d->soil) {
    /* a relative path is taken from the current folder */
    char full[4096];
    const char *use = d->soil;
    if (!sim_path_is_name(d->soil) && d->soil[0] != '/' && realpath(d->soil, full)) use = full;
    if (strlen(use) >= sizeof sc->soil) {
      snprintf(err, err_size, "%s \"%s\": path too long (at most %zu characters)",
               label(d->soil_label, "--soil"), d->soil, sizeof sc->soil - 1);
      goto fail;
    }
    snprintf(sc->soil, sizeof sc->soil, "%s", use);
    snprintf(sc->soil_origin, sizeof sc->soil_origin, "%s", label(d->soil_label, "--soil"));
    sc->soil_implicit = 0;
  }
  if (d->model) snprintf(sc->model, sizeof sc->model, "%s", d->model);
  if (sc->soil[0]) {
    SimSoilSetRequest req = {.assets_dir = d->assets_dir, .plugin_dirs = d->plugin_dirs,
                             .model = sc->model, .ovr = d->ovr, .novr = d->novr,
                             .used = c->used, .plugin_builtin = d->plugin_builtin};
    c->soils = sim_soil_set_load_status(sc, &req, &st, err, err_size);
    if (!c->soils) goto fail;
  }
  /* the rover takes the overrides nobody else did */
  for (int i = 0; i < d->novr; i++)
    if (!c->used[i]) c->rover_ovr[c->nrover_ovr++] = d->ovr[i];
  if (d->no_rover) return 0;
  c->rover = sim_rover_load_status(c->rover_path, c->rover_ovr, c->nrover_ovr, &st, err,
                                   err_size);
  if (!c->rover) {
    sim_case_explain_override(d, sc, c->soils, c->rover_path, c->rover_ovr, c->nrover_ovr, err,
                              err_size);
    goto fail;
  }
  if (sim_case_check_speed(d, sc, c->rover, err, err_size)) goto fail;
  return 0;
fail:
  sim_case_free(c);
  c->status = st != SIM_OK ? st : SIM_EBADINPUT;
  return -1;
}

int sim_case_check_speed(const SimCaseDef *d, const SimScenario *sc, const SimRover *rv,
                         char *err, size_t err_size) {
  int w = 0;
  double top = sim_rover_top_speed(rv, &w);
  if (!(sc->speed_m_s > top * (1 + 1e-9))) return 0;
  char from[700];
  int set = -1;
  for (int i = 0; i < d->novr; i++)
    if (strcmp(d->ovr[i].name, "speed") == 0) set = i;
  if (d->speed_m_s >= 0)
    snprintf(from, sizeof from, "%s %g", label(d->speed_label, "--speed"), d->speed_m_s);
  else if (set >= 0)
    snprintf(from, sizeof from, "%s speed=%g", label(d->set_label, "--set"), d->ovr[set].value);
  else
    snprintf(from, sizeof from, "%s: $.drive.speed_m_s: value %g", sc->file, sc->speed_m_s);
  double rad, nl;
  sim_rover_wheel_drive(rv, w, &rad, &nl);
  snprintf(err, err_size, "%s: expected at most the motors' top speed %.4g m/s (no-load speed %g "
           "rad/s x wheel radius %g m, rover family %s)", from, top, nl, rad, sim_rover_family(rv));
  return -1;
}

/* "n, kc, ..." of the soil file keys */
static void soil_keys(char *buf, size_t size) {
  size_t k = 0;
  buf[0] = 0;
  const char *const *names = sim_soil_file_param_names();
  for (int i = 0; names[i] && k < size; i++) {
    int n = snprintf(buf + k, size - k, "%s%s", i ? ", " : "", names[i]);
    if (n > 0) k += (size_t)n;
  }
}

void sim_case_explain_override(const SimCaseDef *d, const SimScenario *sc,
                               const SimSoilSet *soils, const char *rpath, const SimOverride *rsets,
                               int nr, char *err, size_t err_size) {
  char e2[256];
  SimRover *base = sim_rover_load(rpath, NULL, 0, e2, sizeof e2);
  if (!base) return; /* the rover file itself is bad: its own message says so */
  int bad = -1;
  double v;
  for (int i = 0; i < nr && bad < 0; i++)
    if (sim_rover_param(base, rsets[i].name, &v) != 0) bad = i;
  if (bad < 0) {
    sim_rover_free(base);
    return;
  }
  char own[600], rov[1200], keys[200];
  int nown = sim_scenario_param_names(sc, own, sizeof own);
  int has_speed = strcmp(own, "speed") == 0 || strstr(own, ", speed") || strncmp(own, "speed,", 6) == 0;
  sim_rover_param_names(base, rov, sizeof rov);
  soil_keys(keys, sizeof keys);
  size_t k = 0;
  k += (size_t)snprintf(err + k, err_size - k,
                        "%s %s=%g: unknown parameter \"%s\": expected one of the parameters "
                        "of scenario %s (%s%s%s)",
                        label(d->set_label, "--set"), rsets[bad].name, rsets[bad].value,
                        rsets[bad].name, sc->name, nown ? own : "", nown && !has_speed ? ", " : "",
                        has_speed ? "" : "speed: the commanded speed");
  if (soils && soils->n > 0 && k < err_size) {
    k += (size_t)snprintf(err + k, err_size - k, ", of its soil%s ", soils->n > 1 ? "s" : "");
    for (int i = 0; i < soils->n && k < err_size; i++)
      k += (size_t)snprintf(err + k, err_size - k, "%s%s", i ? ", " : "", soils->soil[i].name);
    if (k < err_size) k += (size_t)snprintf(err + k, err_size - k, " (%s)", keys);
    /* each model once */
    for (int i = 0; i < soils->n && k < err_size; i++) {
      const TerraSoilModel *m = soils->plugin[i].m;
      int seen = 0;
      for (int j = 0; j < i; j++) seen |= soils->plugin[j].m == m;
      if (seen || m->nparam == 0) continue;
      k += (size_t)snprintf(err + k, err_size - k, ", of soil model %s (", m->name);
      for (int j = 0; j < m->nparam && k < err_size; j++)
        k += (size_t)snprintf(err + k, err_size - k, "%s%s", j ? ", " : "", m->param[j].name);
      if (k < err_size) k += (size_t)snprintf(err + k, err_size - k, ")");
    }
  }
  if (k < err_size)
    k += (size_t)snprintf(err + k, err_size - k, " or of rover family %s (%s: %s)",
                          sim_rover_family(base), rpath, rov);
  if (k < err_size && !sc->soil[0])
    snprintf(err + k, err_size - k, "; scenario %s has no soil: soil parameters (%s) and "
             "soil-model parameters (roverlab plugins) need a soft scenario or --soil S",
             sc->name, keys);
  sim_rover_free(base);
}
