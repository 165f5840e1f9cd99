/* problem.c - problem files: design variables, objectives, constraints, cases and the
 * algorithm's settings, validated with messages that name the file, the JSON path, the value
 * and what was expected (the helpers of sim/json_read.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "benchmarks.h"
#include "json_read.h"
#include "optim.h"
#include "sim.h"

static const char *const k_top_keys[] = {"name", "description", "benchmark", "rover", "variables",
                                         "objectives", "constraints", "cases", "algorithm",
                                         "map", "seed", "scenario_parameters", NULL};
static const char *const k_spar_keys[] = {"name", "min", "max", "description", NULL};
static const char *const k_var_keys[] = {"name", "type", "min", "max", "values", "choice",
                                         "description", NULL};
static const char *const k_obj_keys[] = {"metric", "name", "sense", "aggregate", "q", "good",
                                         "bad", "description", NULL};
static const char *const k_con_keys[] = {"metric", "name", "op", "value", "aggregate", "outcome",
                                         "description", NULL};
static const char *const k_case_keys[] = {"name", "scenario", "variant", "duration_s", "dt_s", "speed",
                                          "goal_m", "soil", "model", "set", NULL};
static const char *const k_alg_keys[] = {"method", "population", "evaluations", "seed",
                                         "crossover_prob", "eta_c", "mutation_prob", "eta_m",
                                         "time_limit_s", "reference_point", "truncation",
                                         "alpha_domination", NULL};

/* a name usable as a CSV column and a parameter: a letter or '_', then letters, digits, '_' */
static int valid_name(const char *s) {
  if (!s[0] || strlen(s) >= OPTIM_NAME_MAX) return 0;
  if (!((s[0] >= 'a' && s[0] <= 'z') || (s[0] >= 'A' && s[0] <= 'Z') || s[0] == '_')) return 0;
  for (const char *c = s; *c; c++)
    if (!((*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') ||
          *c == '_'))
      return 0;
  return 1;
}

/* a name member checked by valid_name */
static int read_name(SimJsonCtx *c, const cJSON *obj, const char *key, const char *path,
                     int required, const char *dflt, char *out) {
  if (sim_json_string(c, obj, key, path, required, dflt, out, OPTIM_NAME_MAX)) return -1;
  if (!cJSON_GetObjectItemCaseSensitive(obj, key) && !required) return 0;
  if (valid_name(out)) return 0;
  char p[256], d[96];
  sim_json_path_key(p, sizeof p, path, key);
  sim_json_describe(cJSON_GetObjectItemCaseSensitive(obj, key), d, sizeof d);
  return sim_json_fail(c, p, "value %s: expected a name of letters, digits and '_' (not starting "
                       "with a digit, at most %d characters)", d, OPTIM_NAME_MAX - 1);
}

/* a whole number in [lo, hi] */
static int read_int(SimJsonCtx *c, const cJSON *obj, const char *key, const char *path,
                    int required, double dflt, double lo, double hi, double *out) {
  char p[256];
  sim_json_path_key(p, sizeof p, path, key);
  const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);
  if (!v) {
    if (required)
      return sim_json_fail(c, p, "missing required field: expected a whole number from %.0f to %.0f",
                           lo, hi);
    *out = dflt;
    return 0;
  }
  if (!cJSON_IsNumber(v) || !isfinite(v->valuedouble) || v->valuedouble != floor(v->valuedouble) ||
      v->valuedouble < lo || v->valuedouble > hi) {
    char d[96];
    sim_json_describe(v, d, sizeof d);
    return sim_json_fail(c, p, "value %s: expected a whole number from %.0f to %.0f", d, lo, hi);
  }
  *out = v->valuedouble;
  return 0;
}

/* one of the words in list (NULL-terminated); returns its index in *out */
static int read_word(SimJsonCtx *c, const cJSON *obj, const char *key, const char *path,
                     int required, int dflt, const char *const *list, int *out) {
  char p[256], text[64];
  sim_json_path_key(p, sizeof p, path, key);
  const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);
  if (!v && !required) {
    *out = dflt;
    return 0;
  }
  char expect[256] = {0};
  for (int i = 0; list[i]; i++)
    snprintf(expect + strlen(expect), sizeof expect - strlen(expect), "%s\"%s\"",
             i ? (list[i + 1] ? ", " : " or ") : "", list[i]);
  if (!v) return sim_json_fail(c, p, "missing required field: expected %s", expect);
  if (cJSON_IsString(v)) {
    for (int i = 0; list[i]; i++)
      if (strcmp(v->valuestring, list[i]) == 0) {
        *out = i;
        return 0;
      }
  }
  sim_json_describe(v, text, sizeof text);
  return sim_json_fail(c, p, "value %s: expected %s", text, expect);
}

static const char *const k_types[] = {"continuous", "integer", "choice", NULL};
static const char *const k_senses[] = {"min", "max", NULL};
static const char *const k_aggregates[] = {"worst", "mean", "per_case", "quantile", NULL};
static const char *const k_con_aggregates[] = {"worst", "mean", NULL};
static const char *const k_ops[] = {">=", "<=", NULL};
static const char *const k_methods[] = {"nsga2", "minmax", NULL};
static const char *const k_truncations[] = {"hypervolume", "crowding", NULL};

static int parse_variables(SimJsonCtx *c, const cJSON *arr, OptimProblem *p) {
  if (sim_json_expect_array(c, arr, "$.variables")) return -1;
  int n = cJSON_GetArraySize(arr);
  if (n < 1) return sim_json_fail(c, "$.variables", "value []: expected at least one variable");
  p->vars = calloc((size_t)n, sizeof *p->vars);
  if (!p->vars) return sim_json_fail(c, "$.variables", "out of memory");
  p->nvar = n;
  int i = 0;
  for (const cJSON *it = arr->child; it; it = it->next, i++) {
    char path[64];
    sim_json_path_index(path, sizeof path, "$.variables", i);
    OptimVariable *v = &p->vars[i];
    int type;
    if (sim_json_check_keys(c, it, path, k_var_keys) ||
        read_name(c, it, "name", path, 1, NULL, v->name) ||
        read_word(c, it, "type", path, 0, OPTIM_CONTINUOUS, k_types, &type))
      return -1;
    v->type = (OptimVarType)type;
    /* "choice": [...] is a choice with these values */
    const cJSON *values = cJSON_GetObjectItemCaseSensitive(it, "values");
    const cJSON *choice = cJSON_GetObjectItemCaseSensitive(it, "choice");
    const char *vkey = "values";
    if (choice) {
      char pk[96];
      if (cJSON_GetObjectItemCaseSensitive(it, "type") && v->type != OPTIM_CHOICE)
        return sim_json_fail(c, sim_json_path_key(pk, sizeof pk, path, "type"),
                             "value \"%s\" with \"choice\": expected no type, or \"choice\"",
                             k_types[v->type]);
      if (values)
        return sim_json_fail(c, path, "both \"choice\" and \"values\": expected one of them "
                             "(\"choice\": [...] stands for \"type\": \"choice\", \"values\": [...])");
      v->type = OPTIM_CHOICE;
      values = choice;
      vkey = "choice";
    }
    v->values_key = vkey;
    /* a soil or a rover family is chosen among names: the evaluator applies them itself */
    if ((strcmp(v->name, "soil") == 0 || strcmp(v->name, "rover") == 0) && v->type != OPTIM_CHOICE) {
      char pk[96];
      return sim_json_fail(c, sim_json_path_key(pk, sizeof pk, path, "name"),
                           "value \"%s\" on a %s variable: expected a choice of %s, e.g. "
                           "\"choice\": [%s]", v->name, k_types[v->type],
                           v->name[0] == 's' ? "soils" : "rover families",
                           v->name[0] == 's' ? "\"lete_sand\", \"mars_simulant\""
                                             : "\"exomars\", \"rocker_bogie\"");
    }
    for (int k = 0; k < i; k++)
      if (strcmp(p->vars[k].name, v->name) == 0) {
        char pk[96];
        return sim_json_fail(c, sim_json_path_key(pk, sizeof pk, path, "name"),
                             "value \"%s\": expected a name no other variable has ($.variables[%d])",
                             v->name, k);
      }
    if (v->type == OPTIM_CHOICE) {
      char pv[96];
      sim_json_path_key(pv, sizeof pv, path, vkey);
      if (cJSON_GetObjectItemCaseSensitive(it, "min") || cJSON_GetObjectItemCaseSensitive(it, "max"))
        return sim_json_fail(c, path, "a choice with min or max: expected only \"%s\" (the "
                             "choice ranges over its values)", vkey);
      if (!values) return sim_json_fail(c, pv, "missing required field: expected an array of the "
                                        "choice's values (names or numbers)");
      if (sim_json_expect_array(c, values, pv)) return -1;
      int k = cJSON_GetArraySize(values);
      if (k < 2) return sim_json_fail(c, pv, "an array of %d values: expected at least two", k);
      v->values = calloc((size_t)k, sizeof *v->values);
      if (!v->values) return sim_json_fail(c, pv, "out of memory");
      v->nvalues = k;
      int j = 0;
      for (const cJSON *e = values->child; e; e = e->next, j++) {
        char pe[128], d[96];
        sim_json_path_index(pe, sizeof pe, pv, j);
        if (cJSON_IsNumber(e) && isfinite(e->valuedouble)) {
          snprintf(v->values[j], OPTIM_NAME_MAX, "%.17g", e->valuedouble);
        } else if (cJSON_IsString(e) && e->valuestring[0] && strlen(e->valuestring) < OPTIM_NAME_MAX &&
                   !strpbrk(e->valuestring, ",\"\n\r")) {
          snprintf(v->values[j], OPTIM_NAME_MAX, "%s", e->valuestring);
        } else {
          sim_json_describe(e, d, sizeof d);
          return sim_json_fail(c, pe, "value %s: expected a finite number or a name (no comma or "
                               "quote, at most %d characters)", d, OPTIM_NAME_MAX - 1);
        }
        for (int q = 0; q < j; q++)
          if (strcmp(v->values[q], v->values[j]) == 0) {
            sim_json_describe(e, d, sizeof d);
            return sim_json_fail(c, pe, "value %s: expected a value not listed before", d);
          }
      }
      v->min = 0;
      v->max = k - 1;
      continue;
    }
    if (values) {
      char pv[96];
      return sim_json_fail(c, sim_json_path_key(pv, sizeof pv, path, "values"),
                           "values on a %s variable: expected \"type\": \"choice\" with values, "
                           "or min and max", k_types[v->type]);
    }
    if (v->type == OPTIM_INTEGER) {
      if (read_int(c, it, "min", path, 1, 0, -1e15, 1e15, &v->min) ||
          read_int(c, it, "max", path, 1, 0, -1e15, 1e15, &v->max))
        return -1;
    } else if (sim_json_value(c, NULL, it, "min", path, 1, 0, SIM_ANY, NULL, &v->min) ||
               sim_json_value(c, NULL, it, "max", path, 1, 0, SIM_ANY, NULL, &v->max)) {
      return -1;
    }
    if (!(v->min < v->max))
      return sim_json_fail(c, path, "min %.9g, max %.9g: expected min < max", v->min, v->max);
  }
  return 0;
}

/* the column name of an objective without a "name" */
static void objective_column(const OptimObjective *o, const OptimProblem *p, char *out) {
  switch (o->aggregate) {
    case OPTIM_MEAN: snprintf(out, OPTIM_COLUMN_MAX, "%s_mean", o->metric); break;
    case OPTIM_QUANTILE: snprintf(out, OPTIM_COLUMN_MAX, "%s_q%g", o->metric, 100 * o->q); break;
    case OPTIM_PER_CASE:
      snprintf(out, OPTIM_COLUMN_MAX, "%s@%s", o->metric, p->cases[o->case_index].name);
      break;
    default: snprintf(out, OPTIM_COLUMN_MAX, "%s", o->metric); break;
  }
}

static int parse_objectives(SimJsonCtx *c, const cJSON *arr, OptimProblem *p) {
  if (sim_json_expect_array(c, arr, "$.objectives")) return -1;
  int n = cJSON_GetArraySize(arr);
  if (n < 1) return sim_json_fail(c, "$.objectives", "value []: expected at least one objective");
  /* first pass: how many columns (per_case makes one per case) */
  int total = 0;
  for (const cJSON *it = arr->child; it; it = it->next) {
    const cJSON *a = cJSON_IsObject(it) ? cJSON_GetObjectItemCaseSensitive(it, "aggregate") : NULL;
    total += (cJSON_IsString(a) && strcmp(a->valuestring, "per_case") == 0) ? (p->ncase ? p->ncase : 1) : 1;
  }
  OptimObjective *objs = calloc((size_t)total, sizeof *objs);
  if (!objs) return sim_json_fail(c, "$.objectives", "out of memory");
  p->objs = objs;
  p->nobj = 0;
  int i = 0;
  for (const cJSON *it = arr->child; it; it = it->next, i++) {
    char path[64];
    sim_json_path_index(path, sizeof path, "$.objectives", i);
    OptimObjective o;
    memset(&o, 0, sizeof o);
    o.case_index = -1;
    int sense, agg;
    char name[OPTIM_NAME_MAX] = "";
    if (sim_json_check_keys(c, it, path, k_obj_keys) ||
        read_name(c, it, "metric", path, 1, NULL, o.metric) ||
        read_name(c, it, "name", path, 0, "", name) ||
        read_word(c, it, "sense", path, 1, 0, k_senses, &sense) ||
        read_word(c, it, "aggregate", path, 0, OPTIM_WORST, k_aggregates, &agg))
      return -1;
    o.sense = (OptimSense)sense;
    o.aggregate = (OptimAggregate)agg;
    const cJSON *q = cJSON_GetObjectItemCaseSensitive(it, "q");
    if (o.aggregate == OPTIM_QUANTILE) {
      if (sim_json_value(c, NULL, it, "q", path, 1, 0, SIM_UNIT, NULL, &o.q)) return -1;
    } else if (q) {
      char pq[96];
      return sim_json_fail(c, sim_json_path_key(pq, sizeof pq, path, "q"),
                           "a quantile with aggregate \"%s\": expected \"aggregate\": \"quantile\"",
                           k_aggregates[o.aggregate]);
    }
    const cJSON *good = cJSON_GetObjectItemCaseSensitive(it, "good");
    const cJSON *bad = cJSON_GetObjectItemCaseSensitive(it, "bad");
    if (good || bad) {
      if (sim_json_value(c, NULL, it, "good", path, 1, 0, SIM_ANY, NULL, &o.good) ||
          sim_json_value(c, NULL, it, "bad", path, 1, 0, SIM_ANY, NULL, &o.bad))
        return -1;
      /* good is the better end in the objective's sense */
      if (o.sense == OPTIM_MINIMIZE ? !(o.good < o.bad) : !(o.good > o.bad))
        return sim_json_fail(c, path, "good %.9g, bad %.9g: expected good %s bad for a %s "
                             "objective", o.good, o.bad, o.sense == OPTIM_MINIMIZE ? "<" : ">",
                             k_senses[o.sense]);
      o.has_good_bad = 1;
    }
    if (o.aggregate == OPTIM_PER_CASE && p->ncase == 0) {
      char pa[96];
      return sim_json_fail(c, sim_json_path_key(pa, sizeof pa, path, "aggregate"),
                           "value \"per_case\" without cases: expected a problem with \"cases\"");
    }
    int copies = o.aggregate == OPTIM_PER_CASE ? p->ncase : 1;
    for (int k = 0; k < copies; k++) {
      OptimObjective *d = &objs[p->nobj];
      *d = o;
      if (o.aggregate == OPTIM_PER_CASE) d->case_index = k;
      if (name[0] && copies == 1) snprintf(d->name, sizeof d->name, "%s", name);
      else if (name[0]) snprintf(d->name, sizeof d->name, "%s@%s", name, p->cases[k].name);
      else objective_column(d, p, d->name);
      for (int t = 0; t < p->nobj; t++)
        if (strcmp(objs[t].name, d->name) == 0)
          return sim_json_fail(c, path, "objective column \"%s\" twice: expected a \"name\" that "
                               "tells the objectives apart", d->name);
      p->nobj++;
    }
  }
  return 0;
}

static int parse_constraints(SimJsonCtx *c, const cJSON *arr, OptimProblem *p) {
  if (sim_json_expect_array(c, arr, "$.constraints")) return -1;
  int n = cJSON_GetArraySize(arr);
  if (n == 0) return 0;
  p->cons = calloc((size_t)n, sizeof *p->cons);
  if (!p->cons) return sim_json_fail(c, "$.constraints", "out of memory");
  int i = 0;
  for (const cJSON *it = arr->child; it; it = it->next, i++) {
    char path[64], name[OPTIM_NAME_MAX] = "";
    sim_json_path_index(path, sizeof path, "$.constraints", i);
    OptimConstraint *k = &p->cons[i];
    if (sim_json_check_keys(c, it, path, k_con_keys) ||
        read_name(c, it, "name", path, 0, "", name))
      return -1;
    const cJSON *outcome = cJSON_GetObjectItemCaseSensitive(it, "outcome");
    if (outcome) {
      if (cJSON_GetObjectItemCaseSensitive(it, "metric") || cJSON_GetObjectItemCaseSensitive(it, "op") ||
          cJSON_GetObjectItemCaseSensitive(it, "value"))
        return sim_json_fail(c, path, "an outcome constraint with metric, op or value: expected "
                             "either {\"outcome\": \"completed\"} or {\"metric\", \"op\", \"value\"}");
      static const char *const outcomes[] = {"completed", NULL};
      int w;
      if (read_word(c, it, "outcome", path, 1, 0, outcomes, &w)) return -1;
      k->kind = OPTIM_OUTCOME;
      snprintf(k->outcome, sizeof k->outcome, "%s", outcomes[w]);
      snprintf(k->metric, sizeof k->metric, "outcome");
      if (name[0]) snprintf(k->name, sizeof k->name, "%s", name);
      else snprintf(k->name, sizeof k->name, "outcome=%s", k->outcome);
    } else {
      int op, agg;
      if (read_name(c, it, "metric", path, 1, NULL, k->metric) ||
          read_word(c, it, "op", path, 1, 0, k_ops, &op) ||
          sim_json_value(c, NULL, it, "value", path, 1, 0, SIM_ANY, NULL, &k->value) ||
          read_word(c, it, "aggregate", path, 0, OPTIM_WORST, k_con_aggregates, &agg))
        return -1;
      k->kind = op == 0 ? OPTIM_GE : OPTIM_LE;
      k->aggregate = agg == 0 ? OPTIM_WORST : OPTIM_MEAN;
      if (name[0]) snprintf(k->name, sizeof k->name, "%s", name);
      else snprintf(k->name, sizeof k->name, "%s%s%s%.10g", agg ? "mean_" : "", k->metric,
                    k_ops[op], k->value);
    }
    for (int t = 0; t < i; t++)
      if (strcmp(p->cons[t].name, k->name) == 0)
        return sim_json_fail(c, path, "constraint \"%s\" twice: expected each constraint once "
                             "(or a \"name\" that tells them apart)", k->name);
    p->ncon++;
  }
  return 0;
}

static int parse_cases(SimJsonCtx *c, const cJSON *arr, OptimProblem *p) {
  if (sim_json_expect_array(c, arr, "$.cases")) return -1;
  int n = cJSON_GetArraySize(arr);
  if (n < 1) return sim_json_fail(c, "$.cases", "value []: expected at least one case");
  p->cases = calloc((size_t)n, sizeof *p->cases);
  if (!p->cases) return sim_json_fail(c, "$.cases", "out of memory");
  int i = 0;
  for (const cJSON *it = arr->child; it; it = it->next, i++) {
    char path[64];
    sim_json_path_index(path, sizeof path, "$.cases", i);
    OptimCase *k = &p->cases[i];
    p->ncase = i + 1;
    double variant;
    if (sim_json_check_keys(c, it, path, k_case_keys) ||
        sim_json_string(c, it, "scenario", path, 1, NULL, k->scenario, sizeof k->scenario) ||
        read_int(c, it, "variant", path, 0, 0, 1, 1e6, &variant) ||
        sim_json_value(c, NULL, it, "duration_s", path, 0, 0, SIM_POSITIVE, "s", &k->duration_s) ||
        sim_json_value(c, NULL, it, "dt_s", path, 0, 0, SIM_POSITIVE, "s", &k->dt_s) ||
        sim_json_value(c, NULL, it, "speed", path, 0, 0, SIM_POSITIVE, "m/s", &k->speed_m_s) ||
        sim_json_value(c, NULL, it, "goal_m", path, 0, 0, SIM_POSITIVE, "m", &k->goal_m))
      return -1;
    k->variant = (int)variant;
    if (!k->scenario[0]) {
      char ps[96];
      return sim_json_fail(c, sim_json_path_key(ps, sizeof ps, path, "scenario"),
                           "value \"\": expected a scenario name or path");
    }
    const cJSON *set = cJSON_GetObjectItemCaseSensitive(it, "set");
    if (set) {
      char ps[96];
      sim_json_path_key(ps, sizeof ps, path, "set");
      if (sim_json_expect_object(c, set, ps)) return -1;
      for (const cJSON *e = set->child; e; e = e->next) {
        char pe[192], key[OPTIM_NAME_MAX], d[96];
        sim_json_printable(e->string, key, sizeof key);
        sim_json_path_key(pe, sizeof pe, ps, key);
        if (!valid_name(e->string))
          return sim_json_fail(c, pe, "key \"%s\": expected a parameter name", key);
        if (!cJSON_IsNumber(e) || !isfinite(e->valuedouble)) {
          sim_json_describe(e, d, sizeof d);
          return sim_json_fail(c, pe, "value %s: expected a finite number", d);
        }
      }
    }
    /* the name: given, else the scenario's file name and the variant */
    if (cJSON_GetObjectItemCaseSensitive(it, "name")) {
      if (read_name(c, it, "name", path, 1, NULL, k->name)) return -1;
    } else {
      const char *base = strrchr(k->scenario, '/');
      base = base ? base + 1 : k->scenario;
      size_t len = strcspn(base, ".");
      if (len > 40) len = 40;
      if (k->variant) snprintf(k->name, sizeof k->name, "%.*s_%d", (int)len, base, k->variant);
      else snprintf(k->name, sizeof k->name, "%.*s", (int)len, base);
      if (!valid_name(k->name))
        return sim_json_fail(c, path, "scenario \"%s\" gives the case name \"%s\": expected a "
                             "\"name\" of letters, digits and '_'", k->scenario, k->name);
    }
    for (int t = 0; t < i; t++)
      if (strcmp(p->cases[t].name, k->name) == 0)
        return sim_json_fail(c, path, "case name \"%s\" twice (also $.cases[%d]): expected a "
                             "\"name\" that tells the cases apart", k->name, t);
    k->json = cJSON_Duplicate(it, 1);
    if (!k->json) return sim_json_fail(c, path, "out of memory");
  }
  return 0;
}

/* "map": {"variables": [names], "points": n or [n per variable]} */
static int parse_map(SimJsonCtx *c, const cJSON *map, OptimProblem *p) {
  static const char *const keys[] = {"variables", "points", "description", NULL};
  if (sim_json_expect_object(c, map, "$.map") || sim_json_check_keys(c, map, "$.map", keys))
    return -1;
  const cJSON *vars = cJSON_GetObjectItemCaseSensitive(map, "variables");
  if (!vars) return sim_json_fail(c, "$.map.variables", "missing required field: expected an array "
                                  "of two or more variable names");
  if (sim_json_expect_array(c, vars, "$.map.variables")) return -1;
  int n = cJSON_GetArraySize(vars);
  if (n < 2 || n > OPTIM_MAP_MAX)
    return sim_json_fail(c, "$.map.variables", "an array of %d names: expected 2 to %d", n,
                         OPTIM_MAP_MAX);
  int i = 0;
  for (const cJSON *e = vars->child; e; e = e->next, i++) {
    char pe[64], d[96];
    sim_json_path_index(pe, sizeof pe, "$.map.variables", i);
    int k = -1;
    for (int v = 0; cJSON_IsString(e) && v < p->nvar; v++)
      if (strcmp(p->vars[v].name, e->valuestring) == 0) k = v;
    if (k < 0) {
      char list[1024] = "";
      for (int v = 0; v < p->nvar; v++)
        snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", v ? ", " : "",
                 p->vars[v].name);
      sim_json_describe(e, d, sizeof d);
      return sim_json_fail(c, pe, "value %s: expected one of the problem's variables (%s)", d, list);
    }
    for (int t = 0; t < i; t++)
      if (p->map_var[t] == k)
        return sim_json_fail(c, pe, "value \"%s\" twice: expected each variable once",
                             e->valuestring);
    p->map_var[i] = k;
  }
  p->nmap = n;
  const cJSON *pts = cJSON_GetObjectItemCaseSensitive(map, "points");
  for (int t = 0; t < n; t++) {
    double v = 7;
    if (cJSON_IsArray(pts)) {
      if (cJSON_GetArraySize(pts) != n)
        return sim_json_fail(c, "$.map.points", "an array of %d numbers: expected %d, one per "
                             "mapped variable", cJSON_GetArraySize(pts), n);
      char pe[64];
      sim_json_path_index(pe, sizeof pe, "$.map.points", t);
      const cJSON *e = cJSON_GetArrayItem(pts, t);
      char d[96];
      sim_json_describe(e, d, sizeof d);
      if (!cJSON_IsNumber(e) || e->valuedouble != floor(e->valuedouble) || e->valuedouble < 2 ||
          e->valuedouble > 1000)
        return sim_json_fail(c, pe, "value %s: expected a whole number from 2 to 1000", d);
      v = e->valuedouble;
    } else if (pts && read_int(c, map, "points", "$.map", 1, 7, 2, 1000, &v)) {
      return -1;
    }
    const OptimVariable *var = &p->vars[p->map_var[t]];
    if (var->type == OPTIM_CHOICE) v = var->nvalues;
    else if (var->type == OPTIM_INTEGER && v > var->max - var->min + 1) v = var->max - var->min + 1;
    p->map_points[t] = (int)v;
  }
  double total = 1;
  for (int t = 0; t < n; t++) total *= p->map_points[t];
  if (total > 1e6)
    return sim_json_fail(c, "$.map.points", "a grid of %.0f points: expected at most 1000000",
                         total);
  return 0;
}

/* "seed": {"map": "PATH/map.csv", "share": s}: the map resolved against the problem's folder */
static int parse_seed(SimJsonCtx *c, const cJSON *seed, OptimProblem *p) {
  static const char *const keys[] = {"map", "share", "description", NULL};
  if (!cJSON_IsObject(seed)) {
    char d[96];
    sim_json_describe(seed, d, sizeof d);
    return sim_json_fail(c, "$.seed", "value %s: expected {\"map\": \"PATH/map.csv\", \"share\": "
                         "0.5} (the random seed is algorithm.seed)", d);
  }
  if (sim_json_check_keys(c, seed, "$.seed", keys)) return -1;
  char map[1024];
  const cJSON *m = cJSON_GetObjectItemCaseSensitive(seed, "map");
  if (!m) return sim_json_fail(c, "$.seed.map", "missing required field: expected the path of a "
                               "map.csv (roverlab map), relative to the problem file");
  if (!cJSON_IsString(m) || !m->valuestring[0]) {
    char d[96];
    sim_json_describe(m, d, sizeof d);
    return sim_json_fail(c, "$.seed.map", "value %s: expected the path of a map.csv", d);
  }
  snprintf(map, sizeof map, "%s", m->valuestring);
  int n = sim_path_resolve(map, p->file, NULL, NULL, p->seed_map, sizeof p->seed_map);
  if ((size_t)n >= sizeof p->seed_map)
    return sim_json_fail(c, "$.seed.map", "a path of %d characters: expected at most %zu", n,
                         sizeof p->seed_map - 1);
  p->seed_share = 0.5;
  const cJSON *sh = cJSON_GetObjectItemCaseSensitive(seed, "share");
  if (sh) {
    if (!cJSON_IsNumber(sh) || !(sh->valuedouble > 0) || sh->valuedouble > 1) {
      char d[96];
      sim_json_describe(sh, d, sizeof d);
      return sim_json_fail(c, "$.seed.share", "value %s: expected a number in (0, 1], the share "
                           "of the first population taken from the map", d);
    }
    p->seed_share = sh->valuedouble;
  }
  return 0;
}

/* "scenario_parameters": [{"name", "min", "max"}]: scenario parameters the sensitivity varies
 * around each case's value; without bounds the scenario file's */
static int parse_scenario_parameters(SimJsonCtx *c, const cJSON *arr, OptimProblem *p) {
  const char *path0 = "$.scenario_parameters";
  if (sim_json_expect_array(c, arr, path0)) return -1;
  int n = cJSON_GetArraySize(arr);
  p->spar = calloc((size_t)(n ? n : 1), sizeof *p->spar);
  if (!p->spar) return sim_json_fail(c, path0, "out of memory");
  int i = 0;
  for (const cJSON *it = arr->child; it; it = it->next, i++) {
    char path[64], pk[96];
    sim_json_path_index(path, sizeof path, path0, i);
    OptimScenarioParam *sp = &p->spar[i];
    if (sim_json_check_keys(c, it, path, k_spar_keys) ||
        read_name(c, it, "name", path, 1, NULL, sp->name))
      return -1;
    p->nspar = i + 1;
    for (int k = 0; k < i; k++)
      if (strcmp(p->spar[k].name, sp->name) == 0)
        return sim_json_fail(c, sim_json_path_key(pk, sizeof pk, path, "name"), "value \"%s\": "
                             "expected a parameter not listed before (%s[%d])", sp->name, path0, k);
    for (int v = 0; v < p->nvar; v++)
      if (strcmp(p->vars[v].name, sp->name) == 0)
        return sim_json_fail(c, sim_json_path_key(pk, sizeof pk, path, "name"), "value \"%s\": "
                             "a design variable ($.variables[%d]): expected a scenario parameter",
                             sp->name, v);
    const cJSON *mn = cJSON_GetObjectItemCaseSensitive(it, "min");
    const cJSON *mx = cJSON_GetObjectItemCaseSensitive(it, "max");
    if (!mn != !mx)
      return sim_json_fail(c, path, "%s without %s: expected both, or neither (the scenario "
                           "file's bounds)", mn ? "min" : "max", mn ? "max" : "min");
    if (mn) {
      if (sim_json_value(c, NULL, it, "min", path, 1, 0, SIM_ANY, NULL, &sp->min) ||
          sim_json_value(c, NULL, it, "max", path, 1, 0, SIM_ANY, NULL, &sp->max))
        return -1;
      if (!(sp->min < sp->max))
        return sim_json_fail(c, path, "min %.9g, max %.9g: expected min < max", sp->min, sp->max);
      sp->has_bounds = 1;
    }
  }
  return 0;
}

static int parse_algorithm(SimJsonCtx *c, const cJSON *alg, OptimProblem *p) {
  OptimAlgorithm *a = &p->alg;
  double pop = 100, evals = 10000, seed = 1;
  int method = OPTIM_NSGA2, trunc = OPTIM_TRUNCATE_HYPERVOLUME;
  a->crossover_prob = 0.9;
  a->eta_c = 20;
  a->mutation_prob = 1.0 / p->nvar;
  a->eta_m = 20;
  a->alpha = 0.05;
  if (alg) {
    const char *path = "$.algorithm";
    if (sim_json_check_keys(c, alg, path, k_alg_keys) ||
        read_word(c, alg, "method", path, 0, OPTIM_NSGA2, k_methods, &method) ||
        read_word(c, alg, "truncation", path, 0, OPTIM_TRUNCATE_HYPERVOLUME, k_truncations, &trunc) ||
        /* the non-dominated sort keeps a (2 population)^2 table: 5000 designs take 400 MB */
        read_int(c, alg, "population", path, 0, 100, 4, 5000, &pop) ||
        read_int(c, alg, "evaluations", path, 0, 10000, 4, 1e9, &evals) ||
        read_int(c, alg, "seed", path, 0, 1, 0, 9007199254740992.0, &seed) ||
        sim_json_value(c, NULL, alg, "crossover_prob", path, 0, 0.9, SIM_UNIT, NULL, &a->crossover_prob) ||
        sim_json_value(c, NULL, alg, "eta_c", path, 0, 20, SIM_NONNEG, NULL, &a->eta_c) ||
        sim_json_value(c, NULL, alg, "mutation_prob", path, 0, 1.0 / p->nvar, SIM_UNIT, NULL, &a->mutation_prob) ||
        sim_json_value(c, NULL, alg, "eta_m", path, 0, 20, SIM_NONNEG, NULL, &a->eta_m) ||
        sim_json_value(c, NULL, alg, "time_limit_s", path, 0, 0, SIM_POSITIVE, "s", &a->time_limit_s) ||
        sim_json_value(c, NULL, alg, "alpha_domination", path, 0, 0.05, SIM_UNIT, NULL, &a->alpha))
      return -1;
    if (!(a->alpha < 1))
      return sim_json_fail(c, "$.algorithm.alpha_domination", "value %g: expected a number in "
                           "[0, 1) (0: Pareto dominance)", a->alpha);
    if ((long)pop % 2)
      return sim_json_fail(c, "$.algorithm.population", "value %.0f: expected an even number "
                           "(children come in pairs)", pop);
    if (evals < pop)
      return sim_json_fail(c, "$.algorithm.evaluations", "value %.0f: expected at least the "
                           "population (%.0f)", evals, pop);
    const cJSON *ref = cJSON_GetObjectItemCaseSensitive(alg, "reference_point");
    if (ref) {
      char d[96];
      sim_json_describe(ref, d, sizeof d);
      if (!cJSON_IsArray(ref) || cJSON_GetArraySize(ref) != p->nobj)
        return sim_json_fail(c, "$.algorithm.reference_point", "value %s: expected an array of "
                             "%d numbers, one per objective column", cJSON_IsArray(ref) ? "an array of the wrong size" : d, p->nobj);
      free(a->reference);
      a->reference = malloc(sizeof(double) * (size_t)p->nobj);
      if (!a->reference) return sim_json_fail(c, "$.algorithm.reference_point", "out of memory");
      int j = 0;
      for (const cJSON *e = ref->child; e; e = e->next, j++) {
        if (!cJSON_IsNumber(e) || !isfinite(e->valuedouble)) {
          char pe[96];
          sim_json_describe(e, d, sizeof d);
          return sim_json_fail(c, sim_json_path_index(pe, sizeof pe, "$.algorithm.reference_point", j),
                               "value %s: expected a finite number", d);
        }
        a->reference[j] = e->valuedouble;
      }
      a->has_reference = 2;
    }
  }
  a->method = (OptimMethod)method;
  a->truncation = (OptimTruncation)trunc;
  a->population = (int)pop;
  a->evaluations = (long)evals;
  a->seed = (uint64_t)seed;
  if (a->method == OPTIM_MINMAX)
    for (int j = 0; j < p->nobj; j++)
      if (!p->objs[j].has_good_bad) {
        char po[64];
        return sim_json_fail(c, sim_json_path_index(po, sizeof po, "$.objectives", j),
                             "objective \"%s\" without good and bad: expected both for "
                             "\"method\": \"minmax\" (the criterion runs from good to bad)",
                             p->objs[j].name);
      }
  return 0;
}

/* a benchmark's own objectives may be restated, to give them good and bad values */
static int benchmark_objectives(SimJsonCtx *c, const cJSON *arr, OptimProblem *p) {
  if (sim_json_expect_array(c, arr, "$.objectives")) return -1;
  if (cJSON_GetArraySize(arr) != p->nobj)
    return sim_json_fail(c, "$.objectives", "an array of %d objectives: expected the benchmark's "
                         "%d (f1..f%d)", cJSON_GetArraySize(arr), p->nobj, p->nobj);
  int i = 0;
  for (const cJSON *it = arr->child; it; it = it->next, i++) {
    char path[64], metric[OPTIM_NAME_MAX];
    sim_json_path_index(path, sizeof path, "$.objectives", i);
    static const char *const keys[] = {"metric", "sense", "good", "bad", "description", NULL};
    static const char *const min_only[] = {"min", NULL};
    int sense;
    if (sim_json_check_keys(c, it, path, keys) ||
        read_name(c, it, "metric", path, 1, NULL, metric) ||
        read_word(c, it, "sense", path, 0, 0, min_only, &sense))
      return -1;
    if (strcmp(metric, p->objs[i].metric) != 0) {
      char pm[96];
      return sim_json_fail(c, sim_json_path_key(pm, sizeof pm, path, "metric"),
                           "value \"%s\": expected \"%s\" (the benchmark's objectives in order)",
                           metric, p->objs[i].metric);
    }
    OptimObjective *o = &p->objs[i];
    if (cJSON_GetObjectItemCaseSensitive(it, "good") || cJSON_GetObjectItemCaseSensitive(it, "bad")) {
      if (sim_json_value(c, NULL, it, "good", path, 1, 0, SIM_ANY, NULL, &o->good) ||
          sim_json_value(c, NULL, it, "bad", path, 1, 0, SIM_ANY, NULL, &o->bad))
        return -1;
      if (!(o->good < o->bad))
        return sim_json_fail(c, path, "good %.9g, bad %.9g: expected good < bad for a min "
                             "objective", o->good, o->bad);
      o->has_good_bad = 1;
    }
  }
  return 0;
}

static OptimProblem *parse_root(SimJsonCtx *c, cJSON *root, const char *file) {
  OptimProblem *p = calloc(1, sizeof *p);
  if (!p) {
    sim_json_fail(c, "$", "out of memory");
    return NULL;
  }
  snprintf(p->file, sizeof p->file, "%s", file);
  /* the default name: the file's base name */
  const char *base = strrchr(file, '/');
  base = base ? base + 1 : file;
  snprintf(p->name, sizeof p->name, "%.*s", (int)strcspn(base, "."), base);
  if (sim_json_check_keys(c, root, "$", k_top_keys)) goto fail;
  if (cJSON_GetObjectItemCaseSensitive(root, "name") &&
      read_name(c, root, "name", "$", 1, NULL, p->name))
    goto fail;
  const cJSON *desc = cJSON_GetObjectItemCaseSensitive(root, "description");
  if (desc && !cJSON_IsString(desc)) {
    char d[96];
    sim_json_describe(desc, d, sizeof d);
    sim_json_fail(c, "$.description", "value %s: expected a string", d);
    goto fail;
  }
  const cJSON *bench = cJSON_GetObjectItemCaseSensitive(root, "benchmark");
  if (bench) {
    int which;
    if (read_word(c, root, "benchmark", "$", 1, 0, optim_benchmark_names(), &which)) goto fail;
    snprintf(p->benchmark, sizeof p->benchmark, "%s", optim_benchmark_names()[which]);
    static const char *const rover_only[] = {"rover", "variables", "constraints", "cases",
                                             "scenario_parameters", NULL};
    for (int k = 0; rover_only[k]; k++)
      if (cJSON_GetObjectItemCaseSensitive(root, rover_only[k])) {
        char pk[64];
        sim_json_path_key(pk, sizeof pk, "$", rover_only[k]);
        sim_json_fail(c, pk, "\"%s\" in a benchmark problem: expected none (benchmark \"%s\" "
                      "defines its variables and constraints)", rover_only[k], p->benchmark);
        goto fail;
      }
    if (optim_benchmark_define(p, p->benchmark)) {
      sim_json_fail(c, "$.benchmark", "out of memory");
      goto fail;
    }
    const cJSON *objs = cJSON_GetObjectItemCaseSensitive(root, "objectives");
    if (objs && benchmark_objectives(c, objs, p)) goto fail;
  } else {
    const cJSON *rover = cJSON_GetObjectItemCaseSensitive(root, "rover");
    /* a variable may choose the rover: then the member is optional, its first value the
     * baseline */
    int rover_chosen = 0;
    const cJSON *vars = cJSON_GetObjectItemCaseSensitive(root, "variables");
    for (const cJSON *it = cJSON_IsArray(vars) ? vars->child : NULL; it; it = it->next) {
      const cJSON *nm = cJSON_GetObjectItemCaseSensitive(it, "name");
      if (cJSON_IsString(nm) && strcmp(nm->valuestring, "rover") == 0) rover_chosen = 1;
    }
    if (!rover && !rover_chosen) {
      sim_json_fail(c, "$.rover", "missing required field: expected a rover (a name in "
                    "assets/rovers or a path), a variable \"rover\" that chooses it, or a "
                    "\"benchmark\"");
      goto fail;
    }
    if (!rover) {
      /* set from the variable below */
    } else if (cJSON_IsString(rover)) {
      if (sim_json_string(c, root, "rover", "$", 1, NULL, p->rover, sizeof p->rover)) goto fail;
    } else if (!cJSON_IsObject(rover)) {
      char d[96];
      sim_json_describe(rover, d, sizeof d);
      sim_json_fail(c, "$.rover", "value %s: expected a rover name, a path or an object", d);
      goto fail;
    }
    if (rover) p->rover_json = cJSON_Duplicate(rover, 1);
    static const char *const required[] = {"variables", "objectives", "cases", NULL};
    for (int k = 0; required[k]; k++)
      if (!cJSON_GetObjectItemCaseSensitive(root, required[k])) {
        char pk[64];
        sim_json_fail(c, sim_json_path_key(pk, sizeof pk, "$", required[k]),
                      "missing required field: expected an array of %s", required[k]);
        goto fail;
      }
    /* cases first: per_case objectives expand over them */
    if (parse_cases(c, cJSON_GetObjectItemCaseSensitive(root, "cases"), p) ||
        parse_variables(c, cJSON_GetObjectItemCaseSensitive(root, "variables"), p) ||
        parse_objectives(c, cJSON_GetObjectItemCaseSensitive(root, "objectives"), p))
      goto fail;
    const cJSON *cons = cJSON_GetObjectItemCaseSensitive(root, "constraints");
    if (cons && parse_constraints(c, cons, p)) goto fail;
    const cJSON *spar = cJSON_GetObjectItemCaseSensitive(root, "scenario_parameters");
    if (spar && parse_scenario_parameters(c, spar, p)) goto fail;
    for (int i = 0; i < p->nvar; i++) {
      const OptimVariable *v = &p->vars[i];
      if (strcmp(v->name, "rover") != 0) continue;
      if (!rover) {
        snprintf(p->rover, sizeof p->rover, "%s", v->values[0]);
        break;
      }
      /* the rover member names the baseline: one of the choice's values */
      int k = 0;
      while (k < v->nvalues && strcmp(v->values[k], p->rover) != 0) k++;
      if (k == v->nvalues) {
        char list[1024];
        size_t n = 0;
        list[0] = 0;
        for (int j = 0; j < v->nvalues && n < sizeof list; j++)
          n += (size_t)snprintf(list + n, sizeof list - n, "%s\"%s\"", j ? ", " : "", v->values[j]);
        sim_json_fail(c, "$.rover", "value %s%s%s while $.variables[%d] chooses the rover: "
                      "expected one of its values (%s), or no rover member", p->rover[0] ? "\"" : "",
                      p->rover[0] ? p->rover : "an object", p->rover[0] ? "\"" : "", i, list);
        goto fail;
      }
    }
  }
  const cJSON *map = cJSON_GetObjectItemCaseSensitive(root, "map");
  if (map && p->nvar < 2) {
    sim_json_fail(c, "$.map", "a map of a problem with %d variable: expected two or more", p->nvar);
    goto fail;
  }
  if (map && parse_map(c, map, p)) goto fail;
  p->seed_share = 0.5;
  const cJSON *seed = cJSON_GetObjectItemCaseSensitive(root, "seed");
  if (seed && parse_seed(c, seed, p)) goto fail;
  const cJSON *alg = cJSON_GetObjectItemCaseSensitive(root, "algorithm");
  if (alg && sim_json_expect_object(c, alg, "$.algorithm")) goto fail;
  if (parse_algorithm(c, alg, p)) goto fail;
  return p;
fail:
  optim_problem_free(p);
  return NULL;
}

OptimProblem *optim_problem_load(const char *path, char *err, size_t err_size) {
  SimJsonCtx c = {path, err, err_size, 0};
  cJSON *root = sim_json_load_file(&c, path);
  if (!root) return NULL;
  OptimProblem *p = parse_root(&c, root, path);
  cJSON_Delete(root);
  return p;
}

OptimProblem *optim_problem_parse(const char *name, const char *text, size_t len, char *err,
                                  size_t err_size) {
  SimJsonCtx c = {name, err, err_size, 0};
  cJSON *root = sim_json_parse_text(&c, text, len);
  if (!root) return NULL;
  OptimProblem *p = parse_root(&c, root, name);
  cJSON_Delete(root);
  return p;
}

void optim_problem_free(OptimProblem *p) {
  if (!p) return;
  if (p->vars)
    for (int i = 0; i < p->nvar; i++) free(p->vars[i].values);
  free(p->vars);
  free(p->objs);
  free(p->cons);
  if (p->cases)
    for (int i = 0; i < p->ncase; i++) cJSON_Delete(p->cases[i].json);
  free(p->cases);
  free(p->alg.reference);
  free(p->seed_x);
  cJSON_Delete(p->rover_json);
  free(p->spar);
  free(p);
}

void optim_variable_text(const OptimVariable *v, double x, char *buf, size_t size) {
  if (v->type == OPTIM_CHOICE) {
    int k = (int)x;
    if (k < 0) k = 0;
    if (k >= v->nvalues) k = v->nvalues - 1;
    snprintf(buf, size, "%s", v->values[k]);
  } else {
    snprintf(buf, size, "%.17g", x);
  }
}
