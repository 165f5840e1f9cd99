/* params.c - parameter table with libmatheval expressions, resolved in dependency order. */
#include "params.h"

#include <math.h>
#include <matheval.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct SimParamEntry {
  char name[SIM_NAME_MAX];
  char where[256];
  double value;
  int settable;
  void *eval;   /* libmatheval evaluator, NULL for plain values */
  int resolved; /* 0 unvisited, 1 in progress, 2 done (for the depth-first resolve) */
  int bounded;  /* lo, hi, integer hold */
  double lo, hi;
  int integer;
  char unit[24];
  int used;     /* read by an expression or sim_params_get */
} SimParamEntry;

struct SimParams {
  SimParamEntry *e;
  int n, cap;
  char unknown[SIM_NAME_MAX]; /* the last unknown name an expression asked for */
};

SimParams *sim_params_create(void) { return calloc(1, sizeof(SimParams)); }

void sim_params_free(SimParams *p) {
  if (!p) return;
  for (int i = 0; i < p->n; i++)
    if (p->e[i].eval) evaluator_destroy(p->e[i].eval);
  free(p->e);
  free(p);
}

static int find(const SimParams *p, const char *name) {
  for (int i = 0; i < p->n; i++)
    if (strcmp(p->e[i].name, name) == 0) return i;
  return -1;
}

/* the entry an expression names, or -1 with the name kept in p->unknown and err saying which
 * expression named it */
static int find_named(SimParams *p, const char *name, const char *where, const char *expr_text,
                      char *err, size_t err_size) {
  int j = find(p, name);
  if (j < 0) {
    snprintf(p->unknown, sizeof p->unknown, "%s", name);
    snprintf(err, err_size, "%s: \"%s\": unknown name '%s' (expected a parameter or derived name)",
             where, expr_text, name);
  }
  return j;
}

static int valid_name(const char *s) {
  if (!s[0] || strlen(s) >= SIM_NAME_MAX) return 0;
  if (!((s[0] >= 'a' && s[0] <= 'z') || (s[0] >= 'A' && s[0] <= 'Z') || s[0] == '_')) return 0;
  for (const char *c = s; *c; c++)
    if (!((*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') ||
          *c == '_'))
      return 0;
  return 1;
}

static SimParamEntry *add_entry(SimParams *p, const char *name, const char *where, char *err,
                                size_t err_size) {
  if (!valid_name(name)) {
    snprintf(err, err_size, "%s: name \"%s\": expected letters, digits and '_' (not first digit)",
             where, name);
    return NULL;
  }
  if (find(p, name) >= 0) {
    snprintf(err, err_size, "%s: name \"%s\" is defined twice (first at %s)", where, name,
             p->e[find(p, name)].where);
    return NULL;
  }
  if (p->n == p->cap) {
    int cap = p->cap ? 2 * p->cap : 32;
    SimParamEntry *e = realloc(p->e, (size_t)cap * sizeof *e);
    if (!e) {
      snprintf(err, err_size, "%s: out of memory", where);
      return NULL;
    }
    p->e = e;
    p->cap = cap;
  }
  SimParamEntry *en = &p->e[p->n++];
  memset(en, 0, sizeof *en);
  snprintf(en->name, sizeof en->name, "%s", name);
  snprintf(en->where, sizeof en->where, "%s", where);
  return en;
}

int sim_params_add_value(SimParams *p, const char *name, double value, int settable,
                         const char *where, char *err, size_t err_size) {
  if (!isfinite(value)) {
    snprintf(err, err_size, "%s: value %g: expected a finite number", where, value);
    return -1;
  }
  SimParamEntry *en = add_entry(p, name, where, err, err_size);
  if (!en) return -1;
  en->value = value;
  en->settable = settable;
  en->resolved = 2;
  return 0;
}

/* libmatheval wants a writable string; returns NULL on a syntax error */
static void *parse_expr(const char *expr) {
  size_t len = strlen(expr);
  char *buf = malloc(len + 1);
  if (!buf) return NULL;
  memcpy(buf, expr, len + 1);
  void *f = evaluator_create(buf);
  free(buf);
  return f;
}

int sim_params_add_expr(SimParams *p, const char *name, const char *expr, const char *where,
                        char *err, size_t err_size) {
  void *f = parse_expr(expr);
  if (!f) {
    snprintf(err, err_size, "%s: \"%s\": expected a valid arithmetic expression", where, expr);
    return -1;
  }
  SimParamEntry *en = add_entry(p, name, where, err, err_size);
  if (!en) {
    evaluator_destroy(f);
    return -1;
  }
  en->eval = f;
  return 0;
}

static int within(const SimParamEntry *en, double v) {
  if (!isfinite(v)) return 0;
  if (!en->bounded) return 1;
  return v >= en->lo && v <= en->hi && (!en->integer || v == floor(v));
}

int sim_params_set_bounds(SimParams *p, const char *name, double lo, double hi, int integer,
                          const char *unit, char *err, size_t err_size) {
  int i = find(p, name);
  if (i < 0 || p->e[i].eval) {
    snprintf(err, err_size, "\"%s\": bounds for a name that is not a plain value", name);
    return -1;
  }
  SimParamEntry *en = &p->e[i];
  if (!(lo <= hi)) {
    snprintf(err, err_size, "%s: bounds [%g, %g]: expected min <= max", en->where, lo, hi);
    return -1;
  }
  en->bounded = 1;
  en->lo = lo;
  en->hi = hi;
  en->integer = integer;
  snprintf(en->unit, sizeof en->unit, "%s", unit ? unit : "");
  if (!within(en, en->value)) {
    char ex[160];
    snprintf(err, err_size, "%s: value %.9g: expected %s", en->where, en->value,
             sim_params_expect_text(p, name, ex, sizeof ex));
    return -1;
  }
  return 0;
}

int sim_params_set(SimParams *p, const char *name, double value) {
  int i = find(p, name);
  if (i < 0) return -1;
  if (!p->e[i].settable) return -2;
  if (!within(&p->e[i], value)) return -3;
  p->e[i].value = value;
  return 0;
}

const char *sim_params_expect_text(const SimParams *p, const char *name, char *buf,
                                   size_t size) {
  int i = find(p, name);
  const SimParamEntry *en = i >= 0 ? &p->e[i] : NULL;
  if (!en || !en->bounded) {
    snprintf(buf, size, "a finite number");
    return buf;
  }
  const char *what = en->integer ? "a whole number " : "a value ";
  const char *sp = en->unit[0] && strcmp(en->unit, "-") != 0 ? " " : "";
  const char *u = *sp ? en->unit : "";
  if (isfinite(en->lo) && isfinite(en->hi))
    snprintf(buf, size, "%sfrom %.9g to %.9g%s%s", what, en->lo, en->hi, sp, u);
  else if (isfinite(en->lo))
    snprintf(buf, size, "%s>= %.9g%s%s", what, en->lo, sp, u);
  else if (isfinite(en->hi))
    snprintf(buf, size, "%s<= %.9g%s%s", what, en->hi, sp, u);
  else
    snprintf(buf, size, "%s", en->integer ? "a whole number" : "a finite number");
  return buf;
}

const char *sim_params_where(const SimParams *p, const char *name) {
  int i = find(p, name);
  return i >= 0 ? p->e[i].where : "";
}

int sim_params_first_unused(const SimParams *p) {
  for (int i = 0; i < p->n; i++)
    if (p->e[i].settable && !p->e[i].used) return i;
  return -1;
}

/* edit distance (insertions, deletions, substitutions, swaps of neighbours), capped at 3 */
static int distance(const char *a, const char *b) {
  int la = (int)strlen(a), lb = (int)strlen(b);
  if (la >= SIM_NAME_MAX || lb >= SIM_NAME_MAX || abs(la - lb) > 2) return 3;
  int d[SIM_NAME_MAX + 1][SIM_NAME_MAX + 1];
  for (int i = 0; i <= la; i++) d[i][0] = i;
  for (int j = 0; j <= lb; j++) d[0][j] = j;
  for (int i = 1; i <= la; i++)
    for (int j = 1; j <= lb; j++) {
      int c = d[i - 1][j - 1] + (a[i - 1] != b[j - 1]);
      if (d[i - 1][j] + 1 < c) c = d[i - 1][j] + 1;
      if (d[i][j - 1] + 1 < c) c = d[i][j - 1] + 1;
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] && d[i - 2][j - 2] + 1 < c)
        c = d[i - 2][j - 2] + 1;
      d[i][j] = c;
    }
  return d[la][lb] < 3 ? d[la][lb] : 3;
}

int sim_params_near(const SimParams *p, const char *name) {
  int best = -1, bd = 3;
  for (int i = 0; i < p->n; i++) {
    if (!p->e[i].settable || strcmp(p->e[i].name, name) == 0) continue;
    int dd = distance(p->e[i].name, name);
    if (dd < bd) bd = dd, best = i;
  }
  return bd <= 2 ? best : -1;
}

int sim_params_settable_names(const SimParams *p, char *buf, size_t size) {
  size_t k = 0;
  int n = 0;
  if (size) buf[0] = 0;
  for (int i = 0; i < p->n; i++) {
    if (!p->e[i].settable) continue;
    if (k < size) {
      int w = snprintf(buf + k, size - k, "%s%s", n ? ", " : "", p->e[i].name);
      if (w > 0) k += (size_t)w;
    }
    n++;
  }
  return n;
}

const char *sim_params_last_unknown(const SimParams *p) { return p->unknown; }

int sim_params_set_internal(SimParams *p, const char *name, double value) {
  int i = find(p, name);
  if (i < 0 || p->e[i].eval) return -1;
  p->e[i].value = value;
  return 0;
}

/* evaluates f with values from the table; unresolved dependencies are resolved first. */
static int eval_with(SimParams *p, void *f, const char *what, const char *where,
                     const char *expr_text, int depth, double *out, char *err, size_t err_size);

static int resolve_one(SimParams *p, int i, int depth, char *err, size_t err_size) {
  SimParamEntry *en = &p->e[i];
  if (en->resolved == 2) return 0;
  if (en->resolved == 1) {
    snprintf(err, err_size, "%s: \"%s\": cyclic definition (the name depends on itself)",
             en->where, en->name);
    return -1;
  }
  en->resolved = 1;
  double v;
  if (eval_with(p, en->eval, en->name, en->where, evaluator_get_string(en->eval), depth + 1, &v,
                err, err_size))
    return -1;
  /* entries may have moved if a nested resolve reallocated: they cannot, no adds here */
  en->value = v;
  en->resolved = 2;
  return 0;
}

static int eval_with(SimParams *p, void *f, const char *what, const char *where,
                     const char *expr_text, int depth, double *out, char *err, size_t err_size) {
  char **names = NULL;
  int count = 0;
  evaluator_get_variables(f, &names, &count);
  double vals[64];
  if (count > 64) {
    snprintf(err, err_size, "%s: \"%s\": more than 64 names in one expression", where, expr_text);
    return -1;
  }
  for (int k = 0; k < count; k++) {
    int j = find_named(p, names[k], where, expr_text, err, err_size);
    if (j < 0) return -1;
    if (p->e[j].resolved != 2 && resolve_one(p, j, depth, err, err_size)) return -1;
    p->e[j].used = 1;
    vals[k] = p->e[j].value;
  }
  double v = evaluator_evaluate(f, count, names, vals);
  if (!isfinite(v)) {
    snprintf(err, err_size, "%s: %s = \"%s\" evaluates to %g: expected a finite number", where,
             what, expr_text, v);
    return -1;
  }
  *out = v;
  return 0;
}

int sim_params_resolve(SimParams *p, char *err, size_t err_size) {
  for (int i = 0; i < p->n; i++)
    if (p->e[i].eval) p->e[i].resolved = 0;
  for (int i = 0; i < p->n; i++)
    if (resolve_one(p, i, 0, err, err_size)) return -1;
  return 0;
}

int sim_params_get(const SimParams *p, const char *name, double *value) {
  int i = find(p, name);
  if (i < 0) return -1;
  ((SimParams *)p)->e[i].used = 1; /* bookkeeping only: the value is not changed */
  *value = p->e[i].value;
  return 0;
}

int sim_params_count(const SimParams *p) { return p->n; }
const char *sim_params_name(const SimParams *p, int i) { return p->e[i].name; }
int sim_params_is_settable(const SimParams *p, int i) { return p->e[i].settable; }

int sim_params_eval(const SimParams *p, const char *expr, const char *where, double *out,
                    char *err, size_t err_size) {
  void *f = parse_expr(expr);
  if (!f) {
    snprintf(err, err_size, "%s: \"%s\": expected a number or a valid arithmetic expression",
             where, expr);
    return -1;
  }
  /* the table is resolved: eval_with only reads it */
  int rc = eval_with((SimParams *)p, f, "expression", where, expr, 0, out, err, err_size);
  evaluator_destroy(f);
  return rc;
}

/* ---- compiled form ------------------------------------------------------------------------ */

int sim_params_index(const SimParams *p, const char *name) { return find(p, name); }
double sim_params_value_at(const SimParams *p, int i) { return p->e[i].value; }
void sim_params_set_value_at(SimParams *p, int i, double value) { p->e[i].value = value; }
void sim_params_mark_used(SimParams *p, int i) { p->e[i].used = 1; }

/* binds an evaluator's names to table indices; -1 with err as eval_with words it */
static int bind(SimParams *p, void *f, const char *where, const char *expr_text, SimExpr *out,
                char *err, size_t err_size) {
  char **names = NULL;
  int count = 0;
  evaluator_get_variables(f, &names, &count);
  if (count > 64) {
    snprintf(err, err_size, "%s: \"%s\": more than 64 names in one expression", where, expr_text);
    return -1;
  }
  out->eval = f;
  out->names = names;
  out->nvar = count;
  out->var = count ? malloc((size_t)count * sizeof *out->var) : NULL;
  if (count && !out->var) {
    snprintf(err, err_size, "%s: out of memory", where);
    return -1;
  }
  for (int k = 0; k < count; k++) {
    int j = find_named(p, names[k], where, expr_text, err, err_size);
    if (j < 0) return -1;
    p->e[j].used = 1;
    out->var[k] = j;
  }
  out->single = count == 1 && strcmp(evaluator_get_string(f), names[0]) == 0;
  out->constant = count == 0 ? evaluator_evaluate(f, 0, NULL, NULL) : 0.0;
  return 0;
}

int sim_params_compile(SimParams *p, const char *expr, const char *where, SimExpr *out,
                       char *err, size_t err_size) {
  memset(out, 0, sizeof *out);
  void *f = parse_expr(expr);
  if (!f) {
    snprintf(err, err_size, "%s: \"%s\": expected a number or a valid arithmetic expression",
             where, expr);
    return -1;
  }
  if (bind(p, f, where, expr, out, err, err_size)) {
    free(out->var);
    evaluator_destroy(f);
    memset(out, 0, sizeof *out);
    return -1;
  }
  return 0;
}

double sim_expr_eval(const SimExpr *e, const double *values) {
  if (e->single) return values[e->var[0]];
  if (e->nvar == 0) return e->constant;
  double vals[64];
  for (int k = 0; k < e->nvar; k++) vals[k] = values[e->var[k]];
  return evaluator_evaluate(e->eval, e->nvar, e->names, vals);
}

void sim_expr_free(SimExpr *e) {
  if (!e) return;
  if (e->eval) evaluator_destroy(e->eval);
  free(e->var);
  memset(e, 0, sizeof *e);
}

/* the depth-first order of resolve_one, without evaluating: state 0 unvisited, 1 in progress,
 * 2 planned */
static int plan_visit(SimParams *p, int i, unsigned char *state, SimParamsPlan *pl) {
  SimParamEntry *en = &p->e[i];
  if (!en->eval || state[i] == 2) return 0;
  if (state[i] == 1) {
    snprintf(pl->fail, sizeof pl->fail,
             "%s: \"%s\": cyclic definition (the name depends on itself)", en->where, en->name);
    return -1;
  }
  state[i] = 1;
  SimExpr *ex = &pl->expr[pl->n];
  if (bind(p, en->eval, en->where, evaluator_get_string(en->eval), ex, pl->fail,
           sizeof pl->fail)) {
    free(ex->var);
    memset(ex, 0, sizeof *ex);
    return -1;
  }
  /* dependencies first, in the order the expression names them */
  for (int k = 0; k < ex->nvar; k++) {
    int j = ex->var[k];
    if (p->e[j].eval && state[j] != 2) {
      /* the slot is taken while its dependencies are planned after it: move it on */
      SimExpr keep = *ex;
      memset(ex, 0, sizeof *ex);
      int rc = plan_visit(p, j, state, pl);
      pl->expr[pl->n] = keep;
      ex = &pl->expr[pl->n];
      if (rc) {
        free(ex->var);
        memset(ex, 0, sizeof *ex);
        return -1;
      }
    }
  }
  pl->entry[pl->n] = i;
  int dep = 0;
  for (int k = 0; k < ex->nvar; k++) dep |= pl->depends[ex->var[k]];
  pl->depends[i] = (unsigned char)dep;
  pl->n++;
  state[i] = 2;
  return 0;
}

int sim_params_plan(SimParams *p, int on, SimParamsPlan *plan) {
  memset(plan, 0, sizeof *plan);
  plan->fail_at = -1;
  int n = p->n > 0 ? p->n : 1;
  plan->entry = calloc((size_t)n, sizeof *plan->entry);
  plan->expr = calloc((size_t)n + 1, sizeof *plan->expr);
  plan->depends = calloc((size_t)n, sizeof *plan->depends);
  unsigned char *state = calloc((size_t)n, 1);
  if (!plan->entry || !plan->expr || !plan->depends || !state) {
    free(state);
    sim_params_plan_free(plan);
    return -1;
  }
  if (on >= 0) plan->depends[on] = 1;
  for (int i = 0; i < p->n; i++)
    if (plan_visit(p, i, state, plan)) {
      plan->fail_at = plan->n;
      break;
    }
  free(state);
  return 0;
}

void sim_params_plan_free(SimParamsPlan *plan) {
  if (plan->expr)
    for (int k = 0; k <= plan->n; k++) free(plan->expr[k].var);
  free(plan->expr);
  free(plan->entry);
  free(plan->depends);
  memset(plan, 0, sizeof *plan);
}

double sim_params_plan_eval(const SimParams *p, const SimParamsPlan *plan, int k,
                            double *values, char *err, size_t err_size) {
  int i = plan->entry[k];
  double v = sim_expr_eval(&plan->expr[k], values);
  if (!isfinite(v)) {
    const SimParamEntry *en = &p->e[i];
    snprintf(err, err_size, "%s: %s = \"%s\" evaluates to %g: expected a finite number",
             en->where, en->name, evaluator_get_string(en->eval), v);
  }
  values[i] = v;
  return v;
}

SimParams *sim_params_clone_values(const SimParams *p) {
  SimParams *c = calloc(1, sizeof *c);
  if (!c) return NULL;
  int cap = p->n > 0 ? p->n : 1;
  c->e = malloc((size_t)cap * sizeof *c->e);
  if (!c->e) {
    free(c);
    return NULL;
  }
  memcpy(c->e, p->e, (size_t)p->n * sizeof *c->e);
  for (int i = 0; i < p->n; i++) {
    c->e[i].eval = NULL;
    c->e[i].resolved = 2;
  }
  c->n = p->n;
  c->cap = cap;
  return c;
}
