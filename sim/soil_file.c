/* soil_file.c - soil files (assets/soils/<name>.json) into TerraSoil, validated.
 *
 * File format (one JSON object; every key below is the whole set allowed, unknown keys are
 * errors, and a key may appear only once in an object):
 *
 *   {
 *     "name": "lete_sand",                 required, non-empty, printable
 *     "description": "free text",          optional string
 *     "model": "bekker_wong",              required: the soil-model plugin, [A-Za-z0-9_]+
 *                                          ("rigid" is the hard-ground model; whether a
 *                                          plugin of that name exists is checked elsewhere)
 *     "slip_sinkage": "lyasko",            optional: "none" (default), "lyasko", "ding"
 *     "parameters": {                      required object of parameter objects:
 *       "<key>": {"value": <number>, "unit": "<unit>", "source": "<where it comes from>"}
 *     }
 *   }
 *
 * A parameter object needs "value" (a plain finite JSON number, in the file unit below) and
 * a non-empty "source" string; "unit" is optional, but when present must be exactly the
 * file unit (a value written in kN with "unit": "kN/m^(n+1)" is refused, not converted).
 *
 *   key      file unit    TerraSoil field    range                  required
 *   n        -            n                  (0, 3]                 soft models
 *   kc       N/m^(n+1)    kc                 >= 0                   soft models
 *   kphi     N/m^(n+2)    kphi               >= 0                   soft models
 *   c        Pa           c_Pa               >= 0                   soft models
 *   phi_deg  deg          phi_rad (x pi/180) (0, 90)                soft models
 *   K        m            K_m                > 0                    soft models
 *   Ky       m            Ky_m               > 0                    no: defaults to K
 *   a0       -            a0                 [0, 1]                 soft models
 *   a1       -            a1                 [0, 1]                 soft models
 *   k0       Pa/m         k0_Pa_m            >= 0                   no: defaults to 0
 *   Au       Pa/m^2       Au_Pa_m2           >= 0                   no: defaults to 0
 *   rho      kg/m^3       rho_kg_m3          > 0                    soft models
 *   mu       -            mu                 [0, 5]                 model "rigid"; for the
 *                                                                   others it defaults to
 *                                                                   tan(phi)
 *   n1       -            n1                 [0, 2]                 when slip_sinkage is
 *                                                                   "ding", forbidden otherwise
 *
 * "-" is the unit string of dimensionless values. Soft models are all but "rigid"; for
 * "rigid" only mu is required, the others are validated when present and are 0 when absent
 * (the rigid model does not read them). Joint checks: kc + kphi > 0 (soft models), and
 * a0 + a1 <= 1 (the peak-stress angle (a0 + a1 s) theta1 stays inside the contact).
 *
 * Overrides (sim_soil_file_set) use the same keys, file units and checks. Two defaults follow
 * their source when it is overridden: Ky follows K while the two are equal (Ky absent from
 * the file, or given equal), and mu follows tan(phi) while it equals tan(phi) (mu absent from
 * a soft soil's file). Messages: "<file>: <JSON path>: value <v>: expected ..." and
 * "soil <name>: --set <key>=<value>: expected ...". */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "json_read.h"
#include "sim.h"
#include "soil_file.h"

#define DEG (M_PI / 180.0)

/* one soil parameter of the file */
typedef struct SoilParam {
  const char *key;
  const char *unit;    /* the file's unit; "-" when dimensionless */
  size_t offset;       /* offsetof(TerraSoil, field), a double */
  double scale;        /* SI value = file value * scale */
  double lo, hi;       /* bounds, in the file unit */
  int lo_open, hi_open;/* 1: the bound itself is excluded */
  int req_soft;        /* required by the soft (non-rigid) models */
  int req_rigid;       /* required by the rigid model */
  const char *hint;    /* appended to range messages, or NULL */
} SoilParam;

enum { P_N, P_KC, P_KPHI, P_C, P_PHI, P_K, P_KY, P_A0, P_A1, P_K0, P_AU, P_RHO, P_MU, P_N1,
       P_COUNT };

#define OFF(f) offsetof(TerraSoil, f)
static const SoilParam k_params[P_COUNT] = {
    {"n", "-", OFF(n), 1.0, 0, 3, 1, 0, 1, 0, NULL},
    {"kc", "N/m^(n+1)", OFF(kc), 1.0, 0, INFINITY, 0, 0, 1, 0,
     "a negative modulus is not physical"},
    {"kphi", "N/m^(n+2)", OFF(kphi), 1.0, 0, INFINITY, 0, 0, 1, 0,
     "a negative modulus is not physical"},
    {"c", "Pa", OFF(c_Pa), 1.0, 0, INFINITY, 0, 0, 1, 0, NULL},
    {"phi_deg", "deg", OFF(phi_rad), DEG, 0, 90, 1, 1, 1, 0, NULL},
    {"K", "m", OFF(K_m), 1.0, 0, INFINITY, 1, 0, 1, 0, NULL},
    {"Ky", "m", OFF(Ky_m), 1.0, 0, INFINITY, 1, 0, 0, 0, NULL},
    {"a0", "-", OFF(a0), 1.0, 0, 1, 0, 0, 1, 0, NULL},
    {"a1", "-", OFF(a1), 1.0, 0, 1, 0, 0, 1, 0, NULL},
    {"k0", "Pa/m", OFF(k0_Pa_m), 1.0, 0, INFINITY, 0, 0, 0, 0, NULL},
    {"Au", "Pa/m^2", OFF(Au_Pa_m2), 1.0, 0, INFINITY, 0, 0, 0, 0, NULL},
    {"rho", "kg/m^3", OFF(rho_kg_m3), 1.0, 0, INFINITY, 1, 0, 1, 0, NULL},
    {"mu", "-", OFF(mu), 1.0, 0, 5, 0, 0, 0, 1, NULL},
    {"n1", "-", OFF(n1), 1.0, 0, 2, 0, 0, 0, 0, NULL},
};
#undef OFF

static const char *const k_param_names[P_COUNT + 1] = {
    "n", "kc", "kphi", "c", "phi_deg", "K", "Ky", "a0", "a1", "k0", "Au", "rho", "mu", "n1",
    NULL};

static const char *const k_root_keys[] = {"name", "description", "model", "slip_sinkage",
                                          "parameters", NULL};
static const char *const k_item_keys[] = {"value", "unit", "source", NULL};

/* slip-sinkage names, indexed by TERRA_SLIP_SINKAGE_* */
static const char *const k_slip_names[] = {"none", "lyasko", "ding", NULL};

const char *const *sim_soil_file_param_names(void) { return k_param_names; }

static double *field(TerraSoil *t, const SoilParam *d) {
  return (double *)(void *)((char *)t + d->offset);
}

/* "kc >= 0 [N/m^(n+1)]; a negative modulus is not physical" */
static void expect_text(const SoilParam *d, char *buf, size_t size) {
  int k;
  if (isinf(d->hi))
    k = snprintf(buf, size, "%s %s %g", d->key, d->lo_open ? ">" : ">=", d->lo);
  else
    k = snprintf(buf, size, "%s in %c%g, %g%c", d->key, d->lo_open ? '(' : '[', d->lo, d->hi,
                 d->hi_open ? ')' : ']');
  if (k < 0 || (size_t)k >= size) return;
  if (strcmp(d->unit, "-") != 0) k += snprintf(buf + k, size - (size_t)k, " [%s]", d->unit);
  if (d->hint && (size_t)k < size) snprintf(buf + k, size - (size_t)k, "; %s", d->hint);
}

static int in_range(const SoilParam *d, double v) {
  return isfinite(v) && (d->lo_open ? v > d->lo : v >= d->lo) &&
         (d->hi_open ? v < d->hi : v <= d->hi);
}

/* sim_json_check_keys, and each allowed key at most once (cJSON keeps duplicates, and a
 * lookup would silently read the first) */
static int check_keys_once(SimJsonCtx *c, const cJSON *obj, const char *path,
                           const char *const *allowed) {
  if (sim_json_check_keys(c, obj, path, allowed)) return -1;
  unsigned char seen[32] = {0};
  for (const cJSON *it = obj->child; it; it = it->next) {
    for (int a = 0; a < (int)sizeof seen && allowed[a]; a++) {
      if (strcmp(it->string, allowed[a]) != 0) continue;
      if (seen[a]) {
        char p[256];
        return sim_json_fail(c, sim_json_path_key(p, sizeof p, path, allowed[a]),
                             "duplicate key \"%s\": expected each key once", allowed[a]);
      }
      seen[a] = 1;
    }
  }
  return 0;
}

/* an optional string member that must be a string when present; *out points into the tree */
static int get_string(SimJsonCtx *c, const cJSON *obj, const char *key, const char *path,
                      const char *expect, const char **out) {
  const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);
  *out = NULL;
  if (!v) return 0;
  if (!cJSON_IsString(v)) {
    char p[256], d[96];
    sim_json_describe(v, d, sizeof d);
    return sim_json_fail(c, sim_json_path_key(p, sizeof p, path, key), "value %s: expected %s",
                         d, expect);
  }
  *out = v->valuestring;
  return 0;
}

/* one parameter object at $.parameters.<key>. *given = 0 when absent and not required. */
static int read_param(SimJsonCtx *c, const cJSON *pars, const SoilParam *d, int required,
                      const char *why, double *value, int *given) {
  char path[128], p[192], ex[160];
  sim_json_path_key(path, sizeof path, "$.parameters", d->key);
  const cJSON *o = cJSON_GetObjectItemCaseSensitive(pars, d->key);
  *given = 0;
  if (!o) {
    if (!required) return 0;
    if (strcmp(d->unit, "-") == 0)
      return sim_json_fail(c, path,
                           "missing required field: expected {\"value\": <number>, "
                           "\"source\": \"...\"}%s",
                           why);
    return sim_json_fail(c, path,
                         "missing required field: expected {\"value\": <number in %s>, "
                         "\"unit\": \"%s\", \"source\": \"...\"}%s",
                         d->unit, d->unit, why);
  }
  if (check_keys_once(c, o, path, k_item_keys)) return -1;
  /* the unit first: a value in other units is wrong whatever its range */
  const char *unit, *source;
  if (get_string(c, o, "unit", path, "a unit string", &unit)) return -1;
  if (unit && strcmp(unit, d->unit) != 0) {
    char u[64];
    sim_json_printable(unit, u, sizeof u);
    return sim_json_fail(c, sim_json_path_key(p, sizeof p, path, "unit"),
                         "value \"%s\": expected \"%s\" (this file's values of %s are in %s; "
                         "convert the value or leave out the unit)",
                         u, d->unit, d->key, d->unit);
  }
  double v;
  if (sim_json_value(c, NULL, o, "value", path, 1, 0, SIM_ANY,
                     strcmp(d->unit, "-") ? d->unit : NULL, &v))
    return -1;
  if (!in_range(d, v)) {
    expect_text(d, ex, sizeof ex);
    return sim_json_fail(c, sim_json_path_key(p, sizeof p, path, "value"),
                         "value %.9g: expected %s", v, ex);
  }
  if (get_string(c, o, "source", path, "a non-empty string naming where the value comes from",
                 &source))
    return -1;
  if (!source || !source[0])
    return sim_json_fail(c, sim_json_path_key(p, sizeof p, path, "source"),
                         "%s: expected a non-empty string naming where the value comes from",
                         source ? "value \"\"" : "missing required field");
  *value = v;
  *given = 1;
  return 0;
}

/* the model name: a plugin name, [A-Za-z0-9_]+ */
static int valid_model(const char *m) {
  if (!*m) return 0;
  for (; *m; m++)
    if (!((*m >= 'a' && *m <= 'z') || (*m >= 'A' && *m <= 'Z') || (*m >= '0' && *m <= '9') ||
          *m == '_'))
      return 0;
  return 1;
}

static int is_rigid(const char *model) { return strcmp(model, "rigid") == 0; }

static int load_soil(SimJsonCtx *c, const cJSON *root, SimSoilFile *s) {
  if (check_keys_once(c, root, "$", k_root_keys)) return -1;
  /* name: shown in messages, any printable text */
  if (sim_json_string(c, root, "name", "$", 1, NULL, s->name, sizeof s->name)) return -1;
  int printable_name = s->name[0] != 0;
  for (const char *q = s->name; *q; q++)
    if (!(*q >= 32 && *q < 127)) printable_name = 0;
  if (!printable_name) {
    char d[80];
    sim_json_printable(s->name, d, sizeof d);
    return sim_json_fail(c, "$.name", "value \"%s\": expected a non-empty printable name", d);
  }
  const char *desc;
  if (get_string(c, root, "description", "$", "a string", &desc)) return -1;
  /* model */
  const cJSON *mv = cJSON_GetObjectItemCaseSensitive(root, "model");
  char d[96];
  if (mv && cJSON_IsString(mv) && strlen(mv->valuestring) < sizeof s->model &&
      valid_model(mv->valuestring)) {
    snprintf(s->model, sizeof s->model, "%s", mv->valuestring);
  } else if (!mv) {
    return sim_json_fail(c, "$.model", "missing required field: expected the name of a soil "
                                       "model, e.g. \"bekker_wong\" or \"rigid\"");
  } else {
    sim_json_describe(mv, d, sizeof d);
    return sim_json_fail(c, "$.model",
                         "value %s: expected a soil-model name of 1 to %zu letters, digits "
                         "and _, e.g. \"bekker_wong\" or \"rigid\"",
                         d, sizeof s->model - 1);
  }
  /* slip-sinkage form */
  const cJSON *sv = cJSON_GetObjectItemCaseSensitive(root, "slip_sinkage");
  int slip = TERRA_SLIP_SINKAGE_NONE;
  if (sv) {
    slip = -1;
    for (int i = 0; k_slip_names[i]; i++)
      if (cJSON_IsString(sv) && strcmp(sv->valuestring, k_slip_names[i]) == 0) slip = i;
    if (slip < 0) {
      sim_json_describe(sv, d, sizeof d);
      return sim_json_fail(c, "$.slip_sinkage",
                           "value %s: expected one of \"none\", \"lyasko\", \"ding\"", d);
    }
  }
  /* parameters */
  const cJSON *pars = cJSON_GetObjectItemCaseSensitive(root, "parameters");
  if (!pars)
    return sim_json_fail(c, "$.parameters",
                         "missing required field: expected an object of soil parameters");
  if (check_keys_once(c, pars, "$.parameters", k_param_names)) return -1;
  int rigid = is_rigid(s->model);
  TerraSoil *t = &s->soil;
  memset(t, 0, sizeof *t);
  double v[P_COUNT] = {0};
  int given[P_COUNT];
  for (int i = 0; i < P_COUNT; i++) {
    const SoilParam *p = &k_params[i];
    int req = rigid ? p->req_rigid : p->req_soft;
    const char *why = rigid ? " (required by the rigid model)" : "";
    if (i == P_N1) {
      req = slip == TERRA_SLIP_SINKAGE_DING;
      why = " (required with slip_sinkage \"ding\")";
    }
    if (read_param(c, pars, p, req, why, &v[i], &given[i])) return -1;
    if (given[i]) *field(t, p) = v[i] * p->scale;
  }
  if (given[P_N1] && slip != TERRA_SLIP_SINKAGE_DING)
    return sim_json_fail(c, "$.parameters.n1",
                         "value %.9g with slip_sinkage \"%s\": expected no n1 unless "
                         "slip_sinkage is \"ding\"",
                         v[P_N1], k_slip_names[slip]);
  if (!rigid && !(v[P_KC] + v[P_KPHI] > 0))
    return sim_json_fail(c, "$.parameters.kphi.value",
                         "value %.9g with kc = %.9g: expected kc + kphi > 0 (a soil without "
                         "stiffness carries no load)",
                         v[P_KPHI], v[P_KC]);
  if (!(v[P_A0] + v[P_A1] <= 1))
    return sim_json_fail(c, "$.parameters.a1.value",
                         "value %.9g with a0 = %.9g: expected a0 + a1 <= 1 (the peak-stress "
                         "angle (a0 + a1 s) theta1 stays within the contact)",
                         v[P_A1], v[P_A0]);
  if (!given[P_KY]) t->Ky_m = t->K_m;
  if (!given[P_MU]) t->mu = tan(t->phi_rad); /* soft models only: rigid requires mu */
  t->slip_sinkage = slip;
  t->struct_size = (uint32_t)sizeof(TerraSoil);
  return 0;
}

static int finish(SimJsonCtx *c, cJSON *root, const char *name, SimSoilFile *out, int *status) {
  int rc = -1;
  if (root) {
    SimSoilFile s;
    memset(&s, 0, sizeof s);
    snprintf(s.file, sizeof s.file, "%s", name);
    rc = load_soil(c, root, &s);
    cJSON_Delete(root);
    if (!rc) *out = s;
  }
  if (status) *status = rc ? (c->failed ? c->failed : SIM_EBADINPUT) : SIM_OK;
  return rc ? -1 : 0;
}

int sim_soil_file_load_status(const char *path, SimSoilFile *out, int *status, char *err,
                              size_t err_size) {
  SimJsonCtx c = {path, err, err_size, 0};
  return finish(&c, sim_json_load_file(&c, path), path, out, status);
}

int sim_soil_file_load(const char *path, SimSoilFile *out, char *err, size_t err_size) {
  return sim_soil_file_load_status(path, out, NULL, err, err_size);
}

int sim_soil_file_load_text(const char *name, const char *text, size_t len, SimSoilFile *out,
                            char *err, size_t err_size) {
  SimJsonCtx c = {name, err, err_size, 0};
  return finish(&c, sim_json_parse_text(&c, text, len), name, out, NULL);
}

/* "soil <name>: --set <key>=<value>: expected ..." */
static int set_fail(const SimSoilFile *s, const char *key, double value, const char *expect,
                    char *err, size_t err_size) {
  if (err && err_size) snprintf(err, err_size, "soil %s: --set %s=%.9g: expected %s", s->name,
                                key, value, expect);
  return -1;
}

int sim_soil_file_set(SimSoilFile *s, const char *name, double value, char *err, size_t err_size) {
  int i = 0;
  while (i < P_COUNT && strcmp(k_params[i].key, name) != 0) i++;
  if (i == P_COUNT) return 0;
  const SoilParam *p = &k_params[i];
  TerraSoil *t = &s->soil;
  char ex[192];
  if (!in_range(p, value)) {
    if (!isfinite(value)) {
      snprintf(ex, sizeof ex, "a finite number");
    } else {
      expect_text(p, ex, sizeof ex);
    }
    return set_fail(s, name, value, ex, err, err_size);
  }
  if (i == P_N1 && t->slip_sinkage != TERRA_SLIP_SINKAGE_DING) {
    int k = t->slip_sinkage;
    snprintf(ex, sizeof ex, "n1 only with slip_sinkage \"ding\" (this soil has \"%s\")",
             k >= 0 && k <= TERRA_SLIP_SINKAGE_DING ? k_slip_names[k] : "?");
    return set_fail(s, name, value, ex, err, err_size);
  }
  if ((i == P_KC || i == P_KPHI) && !is_rigid(s->model)) {
    double other = i == P_KC ? t->kphi : t->kc;
    if (!(value + other > 0)) {
      snprintf(ex, sizeof ex, "kc + kphi > 0 (%s is %.9g)", i == P_KC ? "kphi" : "kc", other);
      return set_fail(s, name, value, ex, err, err_size);
    }
  }
  if (i == P_A0 || i == P_A1) {
    double other = i == P_A0 ? t->a1 : t->a0;
    if (!(value + other <= 1)) {
      snprintf(ex, sizeof ex, "a0 + a1 <= 1 (%s is %.9g)", i == P_A0 ? "a1" : "a0", other);
      return set_fail(s, name, value, ex, err, err_size);
    }
  }
  double si = value * p->scale;
  /* defaults that follow their source (see the top of the file) */
  if (i == P_K && t->Ky_m == t->K_m) t->Ky_m = si;
  if (i == P_PHI && t->mu == tan(t->phi_rad) && !is_rigid(s->model)) t->mu = tan(si);
  *field(t, p) = si;
  return 1;
}
