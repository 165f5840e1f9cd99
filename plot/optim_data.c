/* optim_data.c - an optimizer folder's evaluations and Pareto set as numbers: variables (a
 * choice's name as the index of its value, the same in both files) and objectives per
 * design, feasibility from the violation column; without pareto.csv the Pareto set is the
 * non-dominated feasible evaluations. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot_data.h"

/* the numbers of one table's variables, objectives and violation */
static int table_values(const PlotTable *t, const PlotSearch *s, double **var, double **obj,
                        int **feasible, char *err, size_t err_size) {
  int n = t->nrow, rc = PLOT_OK;
  double *col = malloc(sizeof(double) * (size_t)(n ? n : 1));
  *var = malloc(sizeof(double) * (size_t)(n ? n : 1) * (size_t)(s->nvar ? s->nvar : 1));
  *obj = malloc(sizeof(double) * (size_t)(n ? n : 1) * (size_t)s->nobj);
  *feasible = malloc(sizeof(int) * (size_t)(n ? n : 1));
  if (!col || !*var || !*obj || !*feasible) {
    free(col);
    return plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: out of memory", t->path);
  }
  for (int k = 0; k < s->nvar && !rc; k++) {
    rc = plot_table_variable(t, s, k, col, err, err_size);
    for (int i = 0; i < n; i++) (*var)[(size_t)i * s->nvar + k] = col[i];
  }
  for (int k = 0; k < s->nobj && !rc; k++) {
    rc = plot_table_numbers(t, plot_table_find(t, s->obj[k]), 1, col, err, err_size);
    for (int i = 0; i < n; i++) (*obj)[(size_t)i * s->nobj + k] = col[i];
  }
  int vc = plot_table_find(t, "violation");
  if (!rc && vc >= 0) rc = plot_table_violations(t, vc, col, err, err_size);
  for (int i = 0; i < n; i++) {
    int ok = vc < 0 || (isfinite(col[i]) && col[i] <= 0);
    for (int k = 0; k < s->nobj; k++) ok &= isfinite((*obj)[(size_t)i * s->nobj + k]) != 0;
    (*feasible)[i] = ok;
  }
  free(col);
  return rc;
}

/* a dominates b: no worse in every objective, better in one */
static int dominates(const double *a, const double *b, const PlotSearch *s) {
  int better = 0;
  for (int k = 0; k < s->nobj; k++) {
    double x = s->maximize[k] ? -a[k] : a[k], y = s->maximize[k] ? -b[k] : b[k];
    if (x > y) return 0;
    if (x < y) better = 1;
  }
  return better;
}

static int compute_front(PlotOptimData *d) {
  const PlotSearch *s = &d->s;
  int m = 0;
  d->par_obj = malloc(sizeof(double) * (size_t)(d->neval ? d->neval : 1) * (size_t)s->nobj);
  d->par_var = malloc(sizeof(double) * (size_t)(d->neval ? d->neval : 1) * (size_t)(s->nvar ? s->nvar : 1));
  if (!d->par_obj || !d->par_var) return -1;
  for (int i = 0; i < d->neval; i++) {
    if (!d->eval_feasible[i]) continue;
    const double *a = d->eval_obj + (size_t)i * s->nobj;
    int dominated = 0;
    for (int j = 0; j < d->neval && !dominated; j++)
      if (j != i && d->eval_feasible[j]) dominated = dominates(d->eval_obj + (size_t)j * s->nobj, a, s);
    if (dominated) continue;
    memcpy(d->par_obj + (size_t)m * s->nobj, a, sizeof(double) * (size_t)s->nobj);
    if (s->nvar) memcpy(d->par_var + (size_t)m * s->nvar, d->eval_var + (size_t)i * s->nvar, sizeof(double) * (size_t)s->nvar);
    m++;
  }
  d->npar = m;
  d->front_computed = 1;
  return 0;
}


int plot_table_violations(const PlotTable *t, int vc, double *col, char *err, size_t err_size) {
  /* a failed evaluation's violation is infinite (evaluations.csv writes "inf") */
  for (int i = 0; i < t->nrow; i++) {
    const char *cell = plot_table_cell(t, i, vc);
    char *end = NULL;
    double v = strtod(cell, &end);
    if (!cell[0]) col[i] = NAN;
    else if (end != cell && *end == 0 && !isnan(v) && (isfinite(v) || v > 0)) col[i] = v;
    else
      return plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: line %d, column \"violation\": %s: "
                       "expected a number (inf for a failed evaluation) or an empty cell",
                       t->path, t->line[i], cell);
  }
  return 0;
}

int plot_optim_load(const char *input, const char *objectives, PlotOptimData *d, char *err,
                    size_t err_size) {
  memset(d, 0, sizeof *d);
  PlotInput in;
  int rc = plot_input_resolve(input, &in, err, err_size);
  if (rc) return rc;
  /* which files: a pareto.csv given names the front, any other file the evaluations */
  const char *base = strrchr(in.file, '/');
  base = base ? base + 1 : in.file;
  int have_par = plot_input_file(&in, "pareto.csv", d->par_path, sizeof d->par_path);
  int have_eval = 0;
  if (in.file[0] && strcmp(base, "pareto.csv") != 0) {
    snprintf(d->eval_path, sizeof d->eval_path, "%s", in.file);
    have_eval = 1;
  } else {
    have_eval = plot_input_file(&in, "evaluations.csv", d->eval_path, sizeof d->eval_path);
  }
  if (!have_par && !have_eval)
    return plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: no evaluations.csv or pareto.csv: expected the optimizer's output folder or one of those files",
                     in.dir);
  PlotTable te = {0}, tp = {0};
  if (have_eval && (rc = plot_table_read(d->eval_path, &te, err, err_size))) return rc;
  if (have_par && (rc = plot_table_read(d->par_path, &tp, err, err_size))) {
    plot_table_free(&te);
    return rc;
  }
  const PlotTable *first = have_eval ? &te : &tp;
  rc = plot_search_load(&in, first, objectives, &d->s, err, err_size);
  if (!rc && have_eval) rc = plot_search_check(&d->s, &te, err, err_size);
  if (!rc && have_par) rc = plot_search_check(&d->s, &tp, err, err_size);
  if (!rc && have_eval) rc = plot_table_nonempty(&te, err, err_size);
  if (!rc && !have_eval) rc = plot_table_nonempty(&tp, err, err_size);
  /* a choice's names number the same in both files */
  const PlotTable *tables[2];
  int nt = 0;
  if (have_eval) tables[nt++] = &te;
  if (have_par) tables[nt++] = &tp;
  for (int k = 0; !rc && k < d->s.nvar; k++) rc = plot_search_levels(&d->s, k, tables, nt, err, err_size);
  if (!rc && have_eval) {
    d->neval = te.nrow;
    rc = table_values(&te, &d->s, &d->eval_var, &d->eval_obj, &d->eval_feasible, err, err_size);
  }
  if (!rc && have_par) {
    int *feas = NULL;
    d->npar = tp.nrow;
    rc = table_values(&tp, &d->s, &d->par_var, &d->par_obj, &feas, err, err_size);
    free(feas);
  }
  if (!rc && !have_par && compute_front(d)) rc = plot_fail(err, err_size, PLOT_ERR_INPUT, "out of memory");
  plot_table_free(&te);
  plot_table_free(&tp);
  if (rc) plot_optim_free(d);
  return rc;
}

void plot_optim_free(PlotOptimData *d) {
  free(d->eval_var);
  free(d->eval_obj);
  free(d->eval_feasible);
  free(d->par_var);
  free(d->par_obj);
  d->eval_var = d->eval_obj = d->par_var = d->par_obj = NULL;
  d->eval_feasible = NULL;
}

void plot_objective_label(PlotAxis *a, const PlotSearch *s, int k, double extent) {
  plot_axis_label(a, s->obj[k], extent);
  size_t n = strlen(a->label);
  snprintf(a->label + n, sizeof a->label - n, "%s", s->maximize[k] ? "  (max)" : "  (min)");
}
