/* map.c - the feasible-region map: a full grid over some of the problem's variables, each
 * point evaluated through the worker pool, written as map.csv with its feasibility and its
 * membership of the non-dominated feasible set S (Schäfer, Leite, Rebele: the contour S of the
 * feasible objective region, from which a search may be seeded). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "internal.h"

static double now_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int mkdir_p(const char *dir) {
  char buf[1024];
  snprintf(buf, sizeof buf, "%s", dir);
  for (char *q = buf + 1; *q; q++) {
    if (*q != '/') continue;
    *q = 0;
    if (mkdir(buf, 0777) && errno != EEXIST) return -1;
    *q = '/';
  }
  return mkdir(buf, 0777) && errno != EEXIST ? -1 : 0;
}

/* the value of grid step k of n over variable v */
static double grid_value(const OptimVariable *v, int k, int n) {
  if (v->type == OPTIM_CHOICE) return k;
  double x = v->min + (v->max - v->min) * k / (n - 1);
  if (v->type == OPTIM_INTEGER) x = round(x);
  return k == n - 1 ? v->max : x;
}

static double middle(const OptimVariable *v) {
  if (v->type == OPTIM_CHOICE) return 0;
  double x = 0.5 * (v->min + v->max);
  return v->type == OPTIM_INTEGER ? floor(x) : x;
}

static void put_num(FILE *f, double v) {
  char b[48];
  if (isfinite(v)) {
    b[optim_format_g12(b, v)] = 0;
    fputs(b, f);
  }
}

static int write_search_json(const OptimProblem *p, const char *path) {
  cJSON *root = cJSON_CreateObject();
  cJSON_AddStringToObject(root, "problem", p->file);
  cJSON_AddStringToObject(root, "name", p->name);
  cJSON_AddStringToObject(root, "kind", "map");
  cJSON *vars = cJSON_AddArrayToObject(root, "variables");
  for (int t = 0; t < p->nmap; t++) {
    const OptimVariable *v = &p->vars[p->map_var[t]];
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "name", v->name);
    if (v->type == OPTIM_CHOICE) {
      /* as search.json of a search: the values in their order (map.csv holds them as text) */
      cJSON_AddStringToObject(o, "type", "choice");
      cJSON *vals = cJSON_AddArrayToObject(o, "values");
      for (int k = 0; k < v->nvalues; k++) cJSON_AddItemToArray(vals, cJSON_CreateString(v->values[k]));
    } else {
      cJSON_AddNumberToObject(o, "min", v->min);
      cJSON_AddNumberToObject(o, "max", v->max);
    }
    cJSON_AddNumberToObject(o, "points", p->map_points[t]);
    cJSON_AddItemToArray(vars, o);
  }
  cJSON *objs = cJSON_AddArrayToObject(root, "objectives");
  for (int j = 0; j < p->nobj; j++) {
    cJSON *e = cJSON_CreateObject();
    cJSON_AddStringToObject(e, "name", p->objs[j].name);
    cJSON_AddStringToObject(e, "metric", p->objs[j].metric);
    cJSON_AddStringToObject(e, "sense", p->objs[j].sense == OPTIM_MAXIMIZE ? "max" : "min");
    cJSON_AddItemToArray(objs, e);
  }
  cJSON *cons = cJSON_AddArrayToObject(root, "constraints");
  for (int k = 0; k < p->ncon; k++) cJSON_AddItemToArray(cons, cJSON_CreateString(p->cons[k].name));
  return optim_write_json(root, path);
}

typedef struct Progress {
  const OptimMapOptions *opt;
  long done, total;
} Progress;

static void on_done(void *user, int i) {
  (void)i;
  Progress *pr = user;
  pr->done++;
  if (pr->opt->progress) pr->opt->progress(pr->opt->user, pr->done, pr->total);
}

int optim_map(const OptimProblem *p, const OptimEvaluator *ev, const OptimMapOptions *opt,
              OptimMapSummary *summary, char *err, size_t err_size) {
  double t0 = now_s();
  if (p->nmap < 2) {
    snprintf(err, err_size, "%s: $.map: missing: expected {\"variables\": [two or more names], "
             "\"points\": n} to map", p->file);
    return 2;
  }
  int nvar = p->nvar, nobj = p->nobj, ncon = p->ncon;
  long n = 1;
  for (int t = 0; t < p->nmap; t++) n *= p->map_points[t];
  double *x = malloc(sizeof(double) * (size_t)n * (size_t)nvar);
  double *fg = malloc(sizeof(double) * (size_t)n * (size_t)(nobj + ncon) + 1);
  double *fmin = malloc(sizeof(double) * (size_t)n * (size_t)nobj + 1);
  OptimEval *out = calloc((size_t)n, sizeof *out);
  char *feas = calloc((size_t)n, 1), *front = calloc((size_t)n, 1);
  int rc = 0;
  OptimPool *pool = NULL;
  FILE *f = NULL;
  if (!x || !fg || !fmin || !out || !feas || !front) {
    snprintf(err, err_size, "out of memory");
    rc = 1;
    goto done;
  }
  /* the grid, the first mapped variable fastest */
  for (long i = 0; i < n; i++) {
    double *xi = x + (size_t)i * (size_t)nvar;
    for (int v = 0; v < nvar; v++) xi[v] = middle(&p->vars[v]);
    long r = i;
    for (int t = 0; t < p->nmap; t++) {
      int k = (int)(r % p->map_points[t]);
      r /= p->map_points[t];
      xi[p->map_var[t]] = grid_value(&p->vars[p->map_var[t]], k, p->map_points[t]);
    }
    out[i].f = fg + (size_t)i * (size_t)(nobj + ncon);
    out[i].g = out[i].f + nobj;
  }
  if (mkdir_p(opt->out_dir)) {
    snprintf(err, err_size, "--out %s: cannot create the folder (%s)", opt->out_dir, strerror(errno));
    rc = 1;
    goto done;
  }
  pool = optim_pool_create(ev, opt->jobs, p->alg.time_limit_s, err, err_size);
  if (!pool) {
    rc = 1;
    goto done;
  }
  Progress pr = {opt, 0, n};
  if (optim_pool_evaluate(pool, (int)n, x, out, on_done, &pr, err, err_size)) {
    rc = 1;
    goto done;
  }
  /* feasible, then the non-dominated feasible points (objectives as minimised) */
  long nfeas = 0, nfront = 0, nfailed = 0;
  for (long i = 0; i < n; i++) {
    int ok = out[i].status == OPTIM_OK;
    for (int k = 0; ok && k < ncon; k++) ok = out[i].g[k] == 0;
    feas[i] = (char)ok;
    nfeas += ok;
    nfailed += out[i].status != OPTIM_OK;
    for (int j = 0; j < nobj; j++)
      fmin[(size_t)i * nobj + j] = p->objs[j].sense == OPTIM_MAXIMIZE ? -out[i].f[j] : out[i].f[j];
  }
  for (long i = 0; i < n; i++) {
    if (!feas[i]) continue;
    int dominated = 0;
    for (long k = 0; k < n && !dominated; k++) {
      if (k == i || !feas[k]) continue;
      dominated = optim_dominates(nobj, fmin + (size_t)k * nobj, 0, fmin + (size_t)i * nobj, 0) == 1;
    }
    front[i] = (char)!dominated;
    nfront += !dominated;
  }
  char path[1100];
  snprintf(path, sizeof path, "%s/map.csv", opt->out_dir);
  f = fopen(path, "w");
  if (!f) {
    snprintf(err, err_size, "%s: cannot write (%s)", path, strerror(errno));
    rc = 1;
    goto done;
  }
  for (int t = 0; t < p->nmap; t++) fprintf(f, "%s,", p->vars[p->map_var[t]].name);
  for (int j = 0; j < nobj; j++) fprintf(f, "%s,", p->objs[j].name);
  for (int k = 0; k < ncon; k++) fprintf(f, "%s,", p->cons[k].name);
  fputs("feasible,on_front\n", f);
  for (long i = 0; i < n; i++) {
    const double *xi = x + (size_t)i * (size_t)nvar;
    int ok = out[i].status == OPTIM_OK;
    for (int t = 0; t < p->nmap; t++) {
      const OptimVariable *v = &p->vars[p->map_var[t]];
      if (v->type == OPTIM_CHOICE) {
        char b[OPTIM_NAME_MAX + 8];
        optim_variable_text(v, xi[p->map_var[t]], b, sizeof b);
        fputs(b, f);
      } else {
        put_num(f, xi[p->map_var[t]]);
      }
      fputc(',', f);
    }
    for (int j = 0; j < nobj + ncon; j++) {
      if (ok) put_num(f, out[i].f[j]);
      fputc(',', f);
    }
    fprintf(f, "%d,%d\n", feas[i], front[i]);
  }
  int bad = ferror(f);
  if (fclose(f) || bad) {
    snprintf(err, err_size, "%s: write error", path);
    rc = 1;
  }
  f = NULL;
  snprintf(path, sizeof path, "%s/search.json", opt->out_dir);
  if (!rc && write_search_json(p, path)) {
    snprintf(err, err_size, "%s: cannot write (%s)", path, strerror(errno));
    rc = 1;
  }
  if (summary) {
    summary->points = n;
    summary->feasible = nfeas;
    summary->on_front = nfront;
    summary->failed = nfailed;
    summary->elapsed_s = now_s() - t0;
  }
done:
  if (f) fclose(f);
  optim_pool_free(pool);
  for (long i = 0; out && i < n; i++) free(out[i].detail);
  free(out);
  free(x);
  free(fg);
  free(fmin);
  free(feas);
  free(front);
  return rc;
}
