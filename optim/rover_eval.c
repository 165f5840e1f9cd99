/* rover_eval.c - the evaluator of a rover problem: each design is the problem's rover with the
 * design's variable values as parameter overrides, run in every case of the problem (telemetry
 * off, metrics only); objectives and constraints aggregate the cases' metrics.
 *
 * Two choice variables are not rover parameters: "soil" sets the base soil of every case (as
 * roverlab sim --soil does), "rover" the rover family (a name in assets/rovers or a path). Each
 * family is compiled into a template once, and a worker loads each case once per soil.
 *
 * A worker loads the cases' scenarios and soils once (worker_init) and keeps them for its
 * life; the rover file's text is read once, by the master, and every design is built from it.
 * A case that ends other than "completed" makes the design infeasible: through the outcome
 * constraint when the problem has one (its violation counts those cases), else as a failed
 * evaluation; a run with no result (unstable, its wall-clock limit, a run that cannot start)
 * always fails the evaluation. The outcome and per-case metrics go to the detail text. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "optim.h"
#include "sim.h"

/* the metrics objectives and constraints may name; all deterministic (no wall times) */
typedef struct MetricDef {
  const char *name;
  size_t offset;
  int is_long, is_int;
} MetricDef;

#define M_DBL(f) {#f, offsetof(SimMetrics, f), 0, 0}
static const MetricDef k_metrics[] = {
    M_DBL(mass_kg), M_DBL(avg_power_W), M_DBL(energy_J), M_DBL(static_stability_deg),
    M_DBL(static_stability_p05_deg), M_DBL(force_angle_min), M_DBL(force_angle_p05),
    M_DBL(unsupported_s), M_DBL(distance_m), M_DBL(drift_angle_deg), M_DBL(mean_slip),
    M_DBL(mean_slip_signed), M_DBL(max_sinkage_m), M_DBL(traction_sum_N), M_DBL(sim_time_s),
    M_DBL(mean_speed_m_s), {"soil_warnings", offsetof(SimMetrics, soil_warnings), 1, 0},
    {"failed", offsetof(SimMetrics, failed), 0, 1}, {NULL, 0, 0, 0}};

static int metric_index(const char *name) {
  for (int i = 0; k_metrics[i].name; i++)
    if (strcmp(k_metrics[i].name, name) == 0) return i;
  return -1;
}

static double metric_value(const SimMetrics *m, int k) {
  const char *base = (const char *)m + k_metrics[k].offset;
  if (k_metrics[k].is_long) return (double)*(const long *)(const void *)base;
  if (k_metrics[k].is_int) return (double)*(const int *)(const void *)base;
  return *(const double *)(const void *)base;
}

static void metric_list(char *buf, size_t size) {
  size_t k = 0;
  buf[0] = 0;
  for (int i = 0; k_metrics[i].name && k < size; i++) {
    int n = snprintf(buf + k, size - k, "%s%s", i ? ", " : "", k_metrics[i].name);
    if (n > 0) k += (size_t)n;
  }
}

typedef struct EvalCase {
  char name[OPTIM_NAME_MAX];
  char scenario[1024], soil[1024], model[64];
  int has_soil, has_model;
  int variant;
  double duration_s, dt_s, speed_m_s, goal_m;
  SimOverride ovr[SIM_CASE_MAX_OVERRIDES];
  int novr;
  char labels[6][1700]; /* rover, soil, duration, speed, dt, set: where values came from */
  SimCase *loaded;     /* in a worker, per soil of the soil variable (one without it): scenario,
                          soils and the rover's overrides */
  int *is_loaded;
} EvalCase;

/* a rover family of the problem: the problem's rover, or each value of the rover variable */
typedef struct RoverFamily {
  char path[1024];
  char *text;
  size_t len;
  SimRoverTemplate *tpl; /* the rover file compiled once: each design is a build */
} RoverFamily;

typedef struct RoverEval {
  const OptimProblem *p;
  char assets[1024], plugins[1024];
  int soil_var, rover_var;  /* the variables that choose them, -1 when none */
  int has_scenario_vars;    /* variables that are scenario parameters (the sensitivity's) */
  int nsoil, nfam;          /* the soils a case is loaded with (1: its own), the families */
  char (*soils)[1024];      /* nsoil soil names or paths (relative to the problem file) */
  char (*soil_labels)[160]; /* where each came from, for messages */
  RoverFamily *fam;
  int ncase;
  EvalCase *cases;
  int *obj_metric, *con_metric; /* metric index per objective / constraint (-1: outcome) */
  int has_outcome_con;
  /* per-evaluation scratch (in each process) */
  SimMetrics *m;
  double *vals;
  SimOverride *ovr;
} RoverEval;

/* a path in the problem file is relative to its folder */
static void relative_to(const char *file, const char *name, char *out, size_t size) {
  if (sim_path_is_name(name)) snprintf(out, size, "%s", name);
  else sim_path_resolve(name, file, NULL, NULL, out, size);
}

/* case c with family fam and soil s of the soil variable */
static SimCaseDef case_def(const RoverEval *r, const EvalCase *c, int no_rover, int fam, int s) {
  const char *soil = c->has_soil ? c->soil : NULL;
  if (r->soil_var >= 0) soil = r->soils[s];
  SimCaseDef d = {.scenario = c->scenario, .variant = c->variant, .rover = r->fam[fam].path,
                  .soil = soil, .model = c->has_model ? c->model : NULL,
                  .ovr = c->ovr, .novr = c->novr, .duration_s = c->duration_s, .dt_s = c->dt_s,
                  .speed_m_s = c->speed_m_s > 0 ? c->speed_m_s : -1, .goal_m = c->goal_m,
                  .assets_dir = r->assets, .plugin_builtin = r->plugins[0] ? r->plugins : NULL,
                  .no_rover = no_rover, .rover_label = c->labels[0],
                  .soil_label = r->soil_var >= 0 ? r->soil_labels[s] : c->labels[1],
                  .duration_label = c->labels[2], .speed_label = c->labels[3],
                  .dt_label = c->labels[4], .set_label = c->labels[5]};
  return d;
}

static int read_text(const char *path, char **text, size_t *len) {
  FILE *f = fopen(path, "rb");
  if (!f) return -1;
  size_t cap = 1 << 16, n = 0;
  char *b = malloc(cap);
  while (b) {
    size_t got = fread(b + n, 1, cap - n, f);
    n += got;
    if (n < cap) break;
    char *nb = realloc(b, cap * 2);
    if (!nb) {
      free(b);
      b = NULL;
      break;
    }
    b = nb;
    cap *= 2;
  }
  int bad = ferror(f);
  fclose(f);
  if (!b || bad) {
    free(b);
    return -1;
  }
  *text = b;
  *len = n;
  return 0;
}

static void rover_eval_free(RoverEval *r) {
  if (!r) return;
  for (int k = 0; k < r->ncase && r->cases; k++) {
    EvalCase *c = &r->cases[k];
    for (int t = 0; t < r->nsoil && c->is_loaded; t++)
      if (c->is_loaded[t]) sim_case_free(&c->loaded[t]);
    free(c->loaded);
    free(c->is_loaded);
  }
  free(r->cases);
  for (int f = 0; f < r->nfam && r->fam; f++) {
    free(r->fam[f].text);
    sim_rover_template_free(r->fam[f].tpl);
  }
  free(r->fam);
  free(r->soils);
  free(r->soil_labels);
  free(r->obj_metric);
  free(r->con_metric);
  free(r->m);
  free(r->vals);
  free(r->ovr);
  free(r);
}

/* the value index of choice v at x, within its values */
static int choice_index(const OptimVariable *v, double x) {
  int k = (int)x;
  if (k < 0) k = 0;
  if (k >= v->nvalues) k = v->nvalues - 1;
  return k;
}

/* the design's values as overrides, then the case's own ones for the rover */
static int design_overrides(const RoverEval *r, const double *x, const SimCase *c,
                            SimOverride *out) {
  const OptimProblem *p = r->p;
  int n = 0;
  for (int i = 0; i < p->nvar; i++) {
    const OptimVariable *v = &p->vars[i];
    if (i == r->soil_var || i == r->rover_var || v->scenario_case) continue; /* not rover parameters */
    snprintf(out[n].name, sizeof out[n].name, "%s", v->name);
    if (v->type == OPTIM_CHOICE) {
      out[n].value = strtod(v->values[choice_index(v, x[i])], NULL);
    } else {
      out[n].value = x[i];
    }
    n++;
  }
  if (c)
    for (int i = 0; i < c->nrover_ovr; i++) out[n++] = c->rover_ovr[i];
  return n;
}

static int worker_init(void *ctx) {
  RoverEval *r = ctx;
  char err[4096];
  for (int k = 0; k < r->ncase; k++) {
    EvalCase *c = &r->cases[k];
    for (int t = 0; t < r->nsoil; t++) {
      if (c->is_loaded[t]) continue;
      SimCaseDef d = case_def(r, c, 1, 0, t);
      if (sim_case_load(&d, &c->loaded[t], err, sizeof err)) {
        fprintf(stderr, "roverlab: case %s: %s\n", c->name, err);
        return -1;
      }
      c->is_loaded[t] = 1;
    }
  }
  return 0;
}

static void add_text(char *buf, size_t size, size_t *k, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
static void add_text(char *buf, size_t size, size_t *k, const char *fmt, ...) {
  if (*k >= size) return;
  va_list ap;
  va_start(ap, fmt);
  int n = vsnprintf(buf + *k, size - *k, fmt, ap);
  va_end(ap);
  if (n > 0) *k = *k + (size_t)n < size ? *k + (size_t)n : size;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* the aggregate of v[n] */
static double aggregate(double *v, int n, OptimAggregate agg, OptimSense sense, double q, int ci) {
  double acc;
  switch (agg) {
    case OPTIM_PER_CASE: return v[ci];
    case OPTIM_MEAN:
      acc = 0;
      for (int k = 0; k < n; k++) acc += v[k];
      return acc / n;
    case OPTIM_QUANTILE: {
      /* linear between order statistics (Hyndman and Fan 1996, type 7) */
      qsort(v, (size_t)n, sizeof *v, cmp_double);
      double h = (n - 1) * q;
      int lo = (int)floor(h);
      if (lo >= n - 1) return v[n - 1];
      return v[lo] + (h - lo) * (v[lo + 1] - v[lo]);
    }
    default:
      acc = v[0];
      for (int k = 1; k < n; k++)
        acc = sense == OPTIM_MINIMIZE ? fmax(acc, v[k]) : fmin(acc, v[k]);
      for (int k = 0; k < n; k++)
        if (isnan(v[k])) acc = NAN;
      return acc;
  }
}

static int evaluate(void *ctx, const double *x, double *f, double *g, char *outcome,
                    size_t outcome_size, char *detail, size_t detail_size) {
  RoverEval *r = ctx;
  const OptimProblem *p = r->p;
  char err[2048];
  size_t dk = 0;
  detail[0] = 0;
  if (worker_init(r)) {
    snprintf(outcome, outcome_size, "case_error");
    return 1;
  }
  SimRover *shared = NULL;
  int failed = 0, undecided = 0;
  outcome[0] = 0;
  int fam = r->rover_var >= 0 ? choice_index(&p->vars[r->rover_var], x[r->rover_var]) : 0;
  int soil = r->soil_var >= 0 ? choice_index(&p->vars[r->soil_var], x[r->soil_var]) : 0;
  const SimRoverTemplate *tpl = r->fam[fam].tpl;
  for (int k = 0; k < r->ncase; k++) {
    EvalCase *c = &r->cases[k];
    SimCase *lc = &c->loaded[soil], fresh;
    /* scenario parameters varied by the sensitivity: this case loaded with their values */
    int reload = 0, ns = 0;
    SimOverride so[SIM_CASE_MAX_OVERRIDES];
    if (r->has_scenario_vars) {
      ns = c->novr;
      memcpy(so, c->ovr, sizeof(SimOverride) * (size_t)c->novr);
      for (int i = 0; i < p->nvar; i++) {
        if (p->vars[i].scenario_case != k + 1) continue;
        int t = 0;
        while (t < ns && strcmp(so[t].name, p->vars[i].param) != 0) t++;
        if (t == ns && ns == SIM_CASE_MAX_OVERRIDES) continue;
        if (t == ns) snprintf(so[ns++].name, sizeof so[0].name, "%s", p->vars[i].param);
        so[t].value = x[i];
        reload = 1;
      }
      if (reload) {
        SimCaseDef d = case_def(r, c, 1, fam, soil);
        d.ovr = so;
        d.novr = ns;
        if (sim_case_load(&d, &fresh, err, sizeof err)) {
          snprintf(outcome, outcome_size, "refused@%.20s", c->name);
          add_text(detail, detail_size, &dk, "%s%s: refused: %s", dk ? "; " : "", c->name, err);
          failed = 1;
          break;
        }
        lc = &fresh;
      }
    }
    /* the design's rover: one for every case without rover overrides of its own */
    SimRover *rv = lc->nrover_ovr ? NULL : shared;
    if (!rv) {
      int n = design_overrides(r, x, lc, r->ovr);
      rv = sim_rover_template_build(tpl, r->ovr, n, err, sizeof err);
      if (!rv) {
        if (reload) sim_case_free(&fresh);
        snprintf(outcome, outcome_size, "bad_design");
        add_text(detail, detail_size, &dk, "%s%s: rover: %s", dk ? "; " : "", c->name, err);
        failed = 1;
        break;
      }
      if (!lc->nrover_ovr) shared = rv;
    }
    SimMetrics *m = &r->m[k];
    SimCaseDef d = case_def(r, c, 1, fam, soil);
    if (reload) {
      d.ovr = so;
      d.novr = ns;
    }
    int rc = -1;
    if (sim_case_check_speed(&d, lc->scenario, rv, err, sizeof err) == 0) {
      SimRunOptions opt = {.telemetry = NULL, .soils = lc->soils};
      SimRun *run = sim_run_create(rv, lc->scenario, &opt, err, sizeof err);
      if (run) {
        sim_run_to_end(run);
        *m = *sim_run_metrics(run);
        sim_run_free(run);
        rc = 0;
      }
    }
    if (rv != shared) sim_rover_free(rv);
    if (reload) sim_case_free(&fresh);
    if (rc) {
      snprintf(outcome, outcome_size, "refused@%.20s", c->name);
      add_text(detail, detail_size, &dk, "%s%s: refused: %s", dk ? "; " : "", c->name, err);
      failed = 1;
      break;
    }
    add_text(detail, detail_size, &dk, "%s%s: %s", dk ? "; " : "", c->name,
             sim_outcome_name(m->outcome));
    if (m->outcome != SIM_COMPLETED) add_text(detail, detail_size, &dk, " (%s)", m->reason);
    for (int i = 0; k_metrics[i].name; i++) {
      int used = i == 0 || strcmp(k_metrics[i].name, "distance_m") == 0 ||
                 strcmp(k_metrics[i].name, "sim_time_s") == 0;
      for (int j = 0; j < p->nobj && !used; j++) used = r->obj_metric[j] == i;
      for (int j = 0; j < p->ncon && !used; j++) used = r->con_metric[j] == i;
      if (used) add_text(detail, detail_size, &dk, ", %s %.6g", k_metrics[i].name, metric_value(m, i));
    }
    if (m->outcome != SIM_COMPLETED) {
      if (!outcome[0]) {
        snprintf(outcome, outcome_size, "%s@%.20s", sim_outcome_name(m->outcome), c->name);
      }
      if (m->failed || !r->has_outcome_con) {
        /* no result, or nothing in the problem grades the miss: the design fails here */
        failed = 1;
        break;
      }
      undecided++;
    }
  }
  sim_rover_free(shared);
  if (failed) return 1;
  if (!outcome[0]) snprintf(outcome, outcome_size, "completed");
  for (int j = 0; j < p->nobj; j++) {
    const OptimObjective *o = &p->objs[j];
    for (int k = 0; k < r->ncase; k++) r->vals[k] = metric_value(&r->m[k], r->obj_metric[j]);
    f[j] = aggregate(r->vals, r->ncase, o->aggregate, o->sense, o->q, o->case_index);
  }
  for (int j = 0; j < p->ncon; j++) {
    const OptimConstraint *c = &p->cons[j];
    if (c->kind == OPTIM_OUTCOME) {
      g[j] = undecided;
      continue;
    }
    /* the shortfall of the worst case, or of the mean */
    OptimSense worst = c->kind == OPTIM_GE ? OPTIM_MAXIMIZE : OPTIM_MINIMIZE;
    for (int k = 0; k < r->ncase; k++) r->vals[k] = metric_value(&r->m[k], r->con_metric[j]);
    double v = aggregate(r->vals, r->ncase, c->aggregate == OPTIM_MEAN ? OPTIM_MEAN : OPTIM_WORST,
                         worst, 0, -1);
    g[j] = c->kind == OPTIM_GE ? fmax(0, c->value - v) : fmax(0, v - c->value);
    if (isnan(v)) g[j] = NAN;
  }
  return 0;
}

/* ---- set-up: the problem checked against its rover and cases -------------------------- */

static int fail(char *err, size_t size, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static int fail(char *err, size_t size, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(err, size, fmt, ap);
  va_end(ap);
  return -1;
}

/* the case's members beyond OptimCase's: soil, model and set */
static int read_case(RoverEval *r, int k, char *err, size_t err_size) {
  const OptimProblem *p = r->p;
  const OptimCase *oc = &p->cases[k];
  EvalCase *c = &r->cases[k];
  snprintf(c->name, sizeof c->name, "%s", oc->name);
  relative_to(p->file, oc->scenario, c->scenario, sizeof c->scenario);
  c->variant = oc->variant;
  c->duration_s = oc->duration_s;
  c->dt_s = oc->dt_s;
  c->speed_m_s = oc->speed_m_s;
  c->goal_m = oc->goal_m;
  const cJSON *soil = cJSON_GetObjectItemCaseSensitive(oc->json, "soil");
  const cJSON *model = cJSON_GetObjectItemCaseSensitive(oc->json, "model");
  const cJSON *set = cJSON_GetObjectItemCaseSensitive(oc->json, "set");
  if (soil) {
    if (!cJSON_IsString(soil) || !soil->valuestring[0])
      return fail(err, err_size, "%s: $.cases[%d].soil: expected a soil name or path", p->file, k);
    if (r->soil_var >= 0)
      return fail(err, err_size, "%s: $.cases[%d].soil: value \"%s\" while $.variables[%d] "
                  "chooses the soil of every case: expected one or the other", p->file, k,
                  soil->valuestring, r->soil_var);
    relative_to(p->file, soil->valuestring, c->soil, sizeof c->soil);
    c->has_soil = 1;
  }
  if (model) {
    if (!cJSON_IsString(model) || !model->valuestring[0] ||
        strlen(model->valuestring) >= sizeof c->model)
      return fail(err, err_size, "%s: $.cases[%d].model: expected a soil-model name (roverlab "
                  "plugins)", p->file, k);
    snprintf(c->model, sizeof c->model, "%s", model->valuestring);
    c->has_model = 1;
  }
  for (const cJSON *e = set ? set->child : NULL; e; e = e->next) {
    if (c->novr == SIM_CASE_MAX_OVERRIDES - 1)
      return fail(err, err_size, "%s: $.cases[%d].set: more than %d parameters: expected fewer",
                  p->file, k, SIM_CASE_MAX_OVERRIDES - 1);
    for (int i = 0; i < p->nvar; i++)
      if (strcmp(p->vars[i].name, e->string) == 0)
        return fail(err, err_size, "%s: $.cases[%d].set.%s: a design variable ($.variables[%d]): "
                    "expected a parameter the design does not set", p->file, k, e->string, i);
    snprintf(c->ovr[c->novr].name, sizeof c->ovr[c->novr].name, "%s", e->string);
    c->ovr[c->novr++].value = e->valuedouble;
  }
  snprintf(c->labels[0], sizeof c->labels[0], "%s: $.rover: value", p->file);
  snprintf(c->labels[1], sizeof c->labels[1], "$.cases[%d].soil", k);
  snprintf(c->labels[2], sizeof c->labels[2], "%s: $.cases[%d].duration_s: value", p->file, k);
  snprintf(c->labels[3], sizeof c->labels[3], "%s: $.cases[%d].speed: value", p->file, k);
  if (oc->dt_s > 0)
    snprintf(c->labels[4], sizeof c->labels[4], "%s: $.cases[%d].dt_s: value", p->file, k);
  else
    snprintf(c->labels[4], sizeof c->labels[4], "%s: $.cases[%d] (scenario %s): dt_s", p->file, k,
             oc->scenario);
  snprintf(c->labels[5], sizeof c->labels[5], "%s: $.cases[%d].set:", p->file, k);
  return 0;
}

static const char *values_key(const OptimVariable *v) {
  return v->values_key ? v->values_key : "values";
}

/* each variable a settable parameter of the family's rover, its bounds within the
 * parameter's */
static int check_variables(RoverEval *r, const RoverFamily *fm, const SimRover *base, char *err,
                           size_t err_size) {
  const OptimProblem *p = r->p;
  char names[4096], lerr[2048];
  sim_rover_param_names(base, names, sizeof names);
  for (int i = 0; i < p->nvar; i++) {
    const OptimVariable *v = &p->vars[i];
    if (i == r->soil_var || i == r->rover_var || v->scenario_case) continue;
    int known = 0;
    size_t n = strlen(v->name);
    for (const char *s = names; (s = strstr(s, v->name)) != NULL; s += n)
      known |= (s == names || s[-1] == ' ') && (s[n] == ',' || s[n] == 0);
    if (!known)
      return fail(err, err_size, "%s: $.variables[%d].name: value \"%s\": unknown parameter: "
                  "expected a parameter of rover family %s (%s: %s)", p->file, i, v->name,
                  sim_rover_family(base), fm->path, names);
    if (v->type == OPTIM_CHOICE)
      for (int k = 0; k < v->nvalues; k++) {
        char *end;
        strtod(v->values[k], &end);
        if (end == v->values[k] || *end)
          return fail(err, err_size, "%s: $.variables[%d].%s[%d]: value \"%s\": expected a "
                      "number (the value of rover parameter %s; only the variables \"soil\" "
                      "and \"rover\" choose among names)", p->file, i, values_key(v), k,
                      v->values[k], v->name);
      }
    /* both ends build */
    for (int end = 0; end < 2; end++) {
      SimOverride o;
      snprintf(o.name, sizeof o.name, "%s", v->name);
      double val = end ? v->max : v->min;
      if (v->type == OPTIM_CHOICE) val = strtod(v->values[end ? v->nvalues - 1 : 0], NULL);
      o.value = val;
      SimRover *t = sim_rover_load_text(fm->path, fm->text, fm->len, &o, 1, lerr, sizeof lerr);
      if (!t) {
        const char *why = strstr(lerr, "expected");
        return fail(err, err_size, "%s: $.variables[%d].%s: value %.9g: %s%s%s", p->file, i,
                    v->type == OPTIM_CHOICE ? values_key(v) : end ? "max" : "min", val,
                    why ? why : lerr, r->nfam > 1 ? " for rover " : "",
                    r->nfam > 1 ? fm->path : "");
      }
      sim_rover_free(t);
    }
  }
  return 0;
}

int optim_rover_evaluator(const OptimProblem *p, const char *assets_dir,
                          const char *plugin_builtin, OptimEvaluator *ev, char *err,
                          size_t err_size) {
  memset(ev, 0, sizeof *ev);
  if (p->benchmark[0] || p->ncase < 1)
    return fail(err, err_size, "%s: a benchmark problem: expected a rover problem", p->file);
  RoverEval *r = calloc(1, sizeof *r);
  if (!r) return fail(err, err_size, "out of memory");
  r->p = p;
  snprintf(r->assets, sizeof r->assets, "%s", assets_dir ? assets_dir : ".");
  snprintf(r->plugins, sizeof r->plugins, "%s", plugin_builtin ? plugin_builtin : "");
  r->ncase = p->ncase;
  r->cases = calloc((size_t)p->ncase, sizeof *r->cases);
  r->obj_metric = calloc((size_t)p->nobj + 1, sizeof *r->obj_metric);
  r->con_metric = calloc((size_t)p->ncon + 1, sizeof *r->con_metric);
  r->m = calloc((size_t)p->ncase, sizeof *r->m);
  r->vals = calloc((size_t)p->ncase, sizeof *r->vals);
  r->ovr = calloc((size_t)(p->nvar + SIM_CASE_MAX_OVERRIDES), sizeof *r->ovr);
  if (!r->cases || !r->obj_metric || !r->con_metric || !r->m || !r->vals || !r->ovr) {
    rover_eval_free(r);
    return fail(err, err_size, "out of memory");
  }
  char list[600];
  metric_list(list, sizeof list);
  for (int j = 0; j < p->nobj; j++)
    if ((r->obj_metric[j] = metric_index(p->objs[j].metric)) < 0) {
      /* per_case columns come from one objective of the file: name the first */
      int fi = 0;
      for (int t = 0; t < j; t++)
        if (p->objs[t].case_index <= 0) fi++;
      fail(err, err_size, "%s: $.objectives[%d].metric: value \"%s\": unknown metric: expected "
           "one of %s", p->file, fi, p->objs[j].metric, list);
      rover_eval_free(r);
      return -1;
    }
  for (int j = 0; j < p->ncon; j++) {
    if (p->cons[j].kind == OPTIM_OUTCOME) {
      r->con_metric[j] = -1;
      r->has_outcome_con = 1;
    } else if ((r->con_metric[j] = metric_index(p->cons[j].metric)) < 0) {
      fail(err, err_size, "%s: $.constraints[%d].metric: value \"%s\": unknown metric: expected "
           "one of %s", p->file, j, p->cons[j].metric, list);
      rover_eval_free(r);
      return -1;
    }
  }
  if (!p->rover[0]) {
    rover_eval_free(r);
    return fail(err, err_size, "%s: $.rover: an object: expected a rover family name or a path "
                "to a rover file", p->file);
  }
  /* the soil and the rover variables */
  r->soil_var = r->rover_var = -1;
  for (int i = 0; i < p->nvar; i++) {
    if (strcmp(p->vars[i].name, "soil") == 0) r->soil_var = i;
    if (strcmp(p->vars[i].name, "rover") == 0) r->rover_var = i;
  }
  for (int i = 0; i < p->nvar; i++) r->has_scenario_vars |= p->vars[i].scenario_case > 0;
  r->nsoil = r->soil_var >= 0 ? p->vars[r->soil_var].nvalues : 1;
  r->nfam = r->rover_var >= 0 ? p->vars[r->rover_var].nvalues : 1;
  r->soils = calloc((size_t)r->nsoil, sizeof *r->soils);
  r->soil_labels = calloc((size_t)r->nsoil, sizeof *r->soil_labels);
  r->fam = calloc((size_t)r->nfam, sizeof *r->fam);
  if (!r->soils || !r->soil_labels || !r->fam) {
    rover_eval_free(r);
    return fail(err, err_size, "out of memory");
  }
  for (int t = 0; t < r->nsoil && r->soil_var >= 0; t++) {
    const OptimVariable *v = &p->vars[r->soil_var];
    relative_to(p->file, v->values[t], r->soils[t], sizeof r->soils[t]);
    snprintf(r->soil_labels[t], sizeof r->soil_labels[t], "$.variables[%d].%s[%d]", r->soil_var,
             values_key(v), t);
  }
  /* the families' rover files, as the cases find them (names in assets/rovers) */
  char rnames[64][1024];
  if (r->nfam > 64) {
    fail(err, err_size, "%s: $.variables[%d]: %d rover families: expected at most 64", p->file,
         r->rover_var, r->nfam);
    rover_eval_free(r);
    return -1;
  }
  for (int f = 0; f < r->nfam; f++)
    relative_to(p->file, r->rover_var >= 0 ? p->vars[r->rover_var].values[f] : p->rover,
                rnames[f], sizeof rnames[f]);
  for (int k = 0; k < p->ncase; k++) {
    EvalCase *c = &r->cases[k];
    c->loaded = calloc((size_t)r->nsoil, sizeof *c->loaded);
    c->is_loaded = calloc((size_t)r->nsoil, sizeof *c->is_loaded);
    if (!c->loaded || !c->is_loaded) {
      rover_eval_free(r);
      return fail(err, err_size, "out of memory");
    }
    if (read_case(r, k, err, err_size)) {
      rover_eval_free(r);
      return -1;
    }
  }
  /* every case loads with every family's baseline rover and every soil: the checks of
   * roverlab sim, once */
  for (int f = 0; f < r->nfam; f++)
    for (int k = 0; k < p->ncase; k++)
      for (int t = 0; t < r->nsoil; t++) {
        EvalCase *c = &r->cases[k];
        SimCaseDef d = case_def(r, c, 0, f, t);
        d.rover = rnames[f];
        SimCase full;
        char cerr[4096], where[160] = "", rlabel[1400];
        if (r->rover_var >= 0) {
          const OptimVariable *rv = &p->vars[r->rover_var];
          snprintf(where, sizeof where, " with rover $.variables[%d].%s[%d] (%s)", r->rover_var,
                   values_key(rv), f, rv->values[f]);
          snprintf(rlabel, sizeof rlabel, "%s: $.variables[%d].%s[%d]: value", p->file,
                   r->rover_var, values_key(rv), f);
          d.rover_label = rlabel;
        }
        if (sim_case_load(&d, &full, cerr, sizeof cerr)) {
          /* a soil of the soil variable: the message from its place in the problem file */
          const char *at = r->soil_var >= 0 ? strstr(cerr, r->soil_labels[t]) : NULL;
          if (at) fail(err, err_size, "%s: %s", p->file, at);
          else if (strncmp(cerr, p->file, strlen(p->file)) == 0) snprintf(err, err_size, "%s", cerr);
          else if (strncmp(cerr, "unknown scenario", 16) == 0)
            fail(err, err_size, "%s: $.cases[%d].scenario: %s", p->file, k, cerr);
          else fail(err, err_size, "%s: $.cases[%d] (%s)%s: %s", p->file, k, c->name, where, cerr);
          rover_eval_free(r);
          return -1;
        }
        RoverFamily *fm = &r->fam[f];
        if (k == 0 && t == 0) {
          snprintf(fm->path, sizeof fm->path, "%s", full.rover_path);
          if (read_text(fm->path, &fm->text, &fm->len)) {
            fail(err, err_size, "%s: cannot read (%s)", fm->path, strerror(errno));
            sim_case_free(&full);
            rover_eval_free(r);
            return -1;
          }
          fm->tpl = sim_rover_template_load_text(fm->path, fm->text, fm->len, cerr, sizeof cerr);
          if (!fm->tpl) {
            fail(err, err_size, "%s", cerr);
            sim_case_free(&full);
            rover_eval_free(r);
            return -1;
          }
          if (check_variables(r, fm, full.rover, err, err_size)) {
            sim_case_free(&full);
            rover_eval_free(r);
            return -1;
          }
        }
        sim_case_free(&full);
      }
  ev->nvar = p->nvar;
  ev->nobj = p->nobj;
  ev->ncon = p->ncon;
  ev->ctx = r;
  ev->evaluate = evaluate;
  ev->worker_init = worker_init;
  return 0;
}

void optim_rover_evaluator_free(OptimEvaluator *ev) {
  if (!ev || ev->evaluate != evaluate) return;
  rover_eval_free(ev->ctx);
  memset(ev, 0, sizeof *ev);
}

/* ---- scenario parameters for the sensitivity ------------------------------------------- */

/* the "parameters" entry `name` of scenario file `file`: its value and, when given, bounds.
 * 0, 1 when the file has no such entry, -1 when the file cannot be read */
static int scenario_file_param(const char *file, const char *name, double *value, int *bounded,
                               double *lo, double *hi) {
  char *text = NULL;
  size_t len = 0;
  if (read_text(file, &text, &len)) return -1;
  cJSON *root = cJSON_ParseWithLength(text, len);
  free(text);
  if (!root) return -1;
  const cJSON *pars = cJSON_GetObjectItemCaseSensitive(root, "parameters");
  const cJSON *e = pars ? cJSON_GetObjectItemCaseSensitive(pars, name) : NULL;
  int rc = 1;
  *bounded = 0;
  if (cJSON_IsNumber(e)) {
    *value = e->valuedouble;
    rc = 0;
  } else if (cJSON_IsObject(e)) {
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(e, "value");
    const cJSON *mn = cJSON_GetObjectItemCaseSensitive(e, "min");
    const cJSON *mx = cJSON_GetObjectItemCaseSensitive(e, "max");
    if (cJSON_IsNumber(v)) {
      *value = v->valuedouble;
      rc = 0;
      if (cJSON_IsNumber(mn) && cJSON_IsNumber(mx)) {
        *bounded = 1;
        *lo = mn->valuedouble;
        *hi = mx->valuedouble;
      }
    }
  }
  cJSON_Delete(root);
  return rc;
}

int optim_rover_scenario_variables(OptimProblem *p, const char *assets_dir,
                                   const char *plugin_builtin, double **base, char *err,
                                   size_t err_size) {
  *base = NULL;
  if (p->nspar == 0) return 0;
  int cap = p->nspar * p->ncase, added = 0;
  double *b = malloc(sizeof(double) * (size_t)cap);
  OptimVariable *vars = realloc(p->vars, sizeof *vars * (size_t)(p->nvar + cap));
  if (!b || !vars) {
    free(b);
    if (vars) p->vars = vars;
    return fail(err, err_size, "out of memory");
  }
  p->vars = vars;
  int nvar0 = p->nvar;
  char *found = calloc((size_t)p->nspar, 1);
  char known[4096] = "";
  size_t nk = 0;
  int rc = -1;
  if (!found) {
    fail(err, err_size, "out of memory");
    goto done;
  }
  for (int k = 0; k < p->ncase; k++) {
    const OptimCase *oc = &p->cases[k];
    /* the case as the evaluator loads it: scenario, variant, soil, model and "set" */
    char scen[1024], soil[1024], names[2048];
    relative_to(p->file, oc->scenario, scen, sizeof scen);
    const cJSON *js = cJSON_GetObjectItemCaseSensitive(oc->json, "soil");
    const cJSON *jm = cJSON_GetObjectItemCaseSensitive(oc->json, "model");
    const cJSON *set = cJSON_GetObjectItemCaseSensitive(oc->json, "set");
    if (cJSON_IsString(js)) relative_to(p->file, js->valuestring, soil, sizeof soil);
    SimOverride ovr[SIM_CASE_MAX_OVERRIDES];
    int novr = 0;
    for (const cJSON *e = set ? set->child : NULL; e && novr < SIM_CASE_MAX_OVERRIDES; e = e->next) {
      snprintf(ovr[novr].name, sizeof ovr[novr].name, "%s", e->string);
      ovr[novr++].value = e->valuedouble;
    }
    SimCaseDef d = {.scenario = scen, .variant = oc->variant, .soil = cJSON_IsString(js) ? soil : NULL,
                    .model = cJSON_IsString(jm) ? jm->valuestring : NULL, .ovr = ovr, .novr = novr,
                    .speed_m_s = -1, .assets_dir = assets_dir, .plugin_builtin = plugin_builtin,
                    .no_rover = 1};
    SimCase sc;
    char cerr[4096];
    if (sim_case_load(&d, &sc, cerr, sizeof cerr)) {
      fail(err, err_size, "%s: $.cases[%d] (%s): %s", p->file, k, oc->name, cerr);
      goto done;
    }
    sim_scenario_param_names(sc.scenario, names, sizeof names);
    nk += (size_t)snprintf(known + nk, nk < sizeof known ? sizeof known - nk : 0, "%s%s: %s",
                           nk ? "; " : "", oc->name, names[0] ? names : "none");
    if (nk >= sizeof known) nk = sizeof known - 1;
    for (int i = 0; i < p->nspar; i++) {
      const OptimScenarioParam *sp = &p->spar[i];
      size_t n = strlen(sp->name);
      int has = 0;
      for (const char *q = names; (q = strstr(q, sp->name)) != NULL; q += n)
        has |= (q == names || q[-1] == ' ') && (q[n] == ',' || q[n] == 0);
      if (!has) continue;
      found[i] = 1;
      double value = NAN, lo = sp->min, hi = sp->max, flo = 0, fhi = 0;
      int bounded = 0;
      int fr = scenario_file_param(sim_scenario_file(sc.scenario), sp->name, &value, &bounded, &flo, &fhi);
      for (int t = 0; t < novr; t++)
        if (strcmp(ovr[t].name, sp->name) == 0) {
          value = ovr[t].value;
          fr = 0;
        }
      if (oc->variant > 0 && sim_scenario_varies(sc.scenario, sp->name)) fr = 2;
      if (fr) {
        fail(err, err_size, "%s: $.scenario_parameters[%d].name: value \"%s\": %s in case %s "
             "(%s): expected a parameter of the scenario's \"parameters\" block that its "
             "variant does not vary", p->file, i, sp->name,
             fr == 2 ? "varied by the variant" : fr < 0 ? "the scenario file cannot be read"
                                                         : "a derived parameter",
             oc->name, sim_scenario_file(sc.scenario));
        sim_case_free(&sc);
        goto done;
      }
      if (!sp->has_bounds) {
        if (!bounded) {
          fail(err, err_size, "%s: $.scenario_parameters[%d]: \"%s\" without min and max, and "
               "the scenario file %s gives none: expected min and max", p->file, i, sp->name,
               sim_scenario_file(sc.scenario));
          sim_case_free(&sc);
          goto done;
        }
        lo = flo;
        hi = fhi;
      }
      if (!(value >= lo && value <= hi)) {
        fail(err, err_size, "%s: $.scenario_parameters[%d]: \"%s\" is %.9g in case %s: expected "
             "bounds that hold it (min %.9g, max %.9g)", p->file, i, sp->name, value, oc->name,
             lo, hi);
        sim_case_free(&sc);
        goto done;
      }
      OptimVariable *v = &p->vars[p->nvar];
      memset(v, 0, sizeof *v);
      if (snprintf(v->name, sizeof v->name, "%s@%s", sp->name, oc->name) >= (int)sizeof v->name) {
        fail(err, err_size, "%s: $.scenario_parameters[%d].name: \"%s@%s\": expected a column "
             "name of at most %d characters", p->file, i, sp->name, oc->name, OPTIM_NAME_MAX - 1);
        sim_case_free(&sc);
        goto done;
      }
      v->type = OPTIM_CONTINUOUS;
      v->min = lo;
      v->max = hi;
      v->scenario_case = k + 1;
      snprintf(v->param, sizeof v->param, "%s", sp->name);
      b[added++] = value;
      p->nvar++;
    }
    sim_case_free(&sc);
  }
  for (int i = 0; i < p->nspar; i++)
    if (!found[i]) {
      fail(err, err_size, "%s: $.scenario_parameters[%d].name: value \"%s\": no case's scenario "
           "has it: expected a scenario parameter (%s)", p->file, i, p->spar[i].name, known);
      goto done;
    }
  rc = added;
done:
  free(found);
  if (rc < 0) {
    p->nvar = nvar0;
    free(b);
  } else {
    *base = b;
  }
  return rc;
}
