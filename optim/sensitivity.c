/* sensitivity.c - the local sensitivity of a design's objectives to its variables: a small
 * Latin hypercube around the design, evaluated through the worker pool, and for every
 * objective the least-squares plane through the results (LAPACK dgels), whose slopes are the
 * gradient; normalised as elasticities (g x0 / f0) and as the change over a variable's whole
 * range relative to f0. */
#include <cblas.h>
#include <errno.h>
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "internal.h"

void optim_sensitivity_free(OptimSensitivity *s) {
  if (!s) return;
  free(s->x0);
  free(s->f0);
  free(s->gradient);
  free(s->elasticity);
  free(s->range_effect);
  free(s->r2);
  free(s->varied);
  memset(s, 0, sizeof *s);
}

typedef struct SensProgress {
  const OptimSensitivityOptions *opt;
  long done, total;
} SensProgress;

static void on_done(void *user, int i) {
  (void)i;
  SensProgress *pr = user;
  pr->done++;
  if (pr->opt->progress) pr->opt->progress(pr->opt->user, pr->done, pr->total);
}

/* the half-widths of variable v's window around x, below and above, cut at the bounds */
static void window(const OptimVariable *v, double x, double step, double *below, double *above) {
  double half = step * (v->max - v->min);
  if (v->type == OPTIM_INTEGER && half < 1) half = 1;
  *below = fmin(half, x - v->min);
  *above = fmin(half, v->max - x);
}

/* a Latin hypercube of m points in (-1, 1)^nvar into u (row-major): each variable's m strata
 * shuffled, one point in each */
static void latin(OptimRng *rng, int nvar, int m, int *perm, double *u) {
  for (int v = 0; v < nvar; v++) {
    for (int k = 0; k < m; k++) perm[k] = k;
    for (int k = m - 1; k > 0; k--) {
      int r = optim_rng_below(rng, k + 1), t = perm[k];
      perm[k] = perm[r];
      perm[r] = t;
    }
    for (int k = 0; k < m; k++)
      u[(size_t)k * nvar + v] = 2 * (perm[k] + optim_rng_uniform(rng)) / m - 1;
  }
}

/* the sample: row 0 the design; then P mirrored pairs x0 + d, x0 - d of a Latin hypercube of P
 * offsets, then a Latin hypercube of the rest. The pairs make the fitted slopes exact for any
 * quadratic function (its even part is orthogonal to the offsets) where the window is not cut
 * by a bound; as many pairs as keep n - 1 - P independent directions, at least one per
 * variable that is not a choice. u in (-1, 1)
 * maps linearly onto each variable's window (x0 at its middle unless a bound cuts it). */
static void draw_sample(const OptimProblem *p, const double *x0, double step, uint64_t seed,
                        int n, double *x, double *u, int *perm) {
  int nvar = p->nvar, m = n - 1, nv = 0;
  for (int v = 0; v < nvar; v++) nv += p->vars[v].type != OPTIM_CHOICE;
  int pairs = m / 2 < m - nv ? m / 2 : m - nv, rest = m - 2 * pairs;
  OptimRng rng;
  optim_rng_seed(&rng, seed);
  if (pairs > 0) latin(&rng, nvar, pairs, perm, u);
  for (int k = 0; k < pairs; k++)
    for (int v = 0; v < nvar; v++)
      u[(size_t)(pairs + k) * nvar + v] = -u[(size_t)k * nvar + v];
  if (rest > 0) latin(&rng, nvar, rest, perm, u + (size_t)2 * pairs * nvar);
  for (int v = 0; v < nvar; v++) x[v] = x0[v];
  for (int v = 0; v < nvar; v++) {
    const OptimVariable *var = &p->vars[v];
    double below, above;
    window(var, x0[v], step, &below, &above);
    for (int k = 0; k < m; k++) {
      double uk = u[(size_t)k * nvar + v];
      double xv = x0[v] - below + 0.5 * (uk + 1) * (below + above);
      if (var->type == OPTIM_INTEGER)
        xv = fmin(var->max, fmax(var->min, x0[v] + round(xv - x0[v])));
      if (var->type == OPTIM_CHOICE) xv = x0[v];
      x[(size_t)(k + 1) * nvar + v] = xv;
    }
  }
}

int optim_sensitivity(const OptimProblem *p, const OptimEvaluator *ev, const double *x0,
                      const OptimSensitivityOptions *opt, OptimSensitivity *out, char *err,
                      size_t err_size) {
  memset(out, 0, sizeof *out);
  int nvar = p->nvar, nobj = p->nobj, ncon = p->ncon;
  if (ev->nvar != nvar || ev->nobj != nobj || ev->ncon != ncon) {
    snprintf(err, err_size, "%s: the evaluator's sizes do not match the problem", p->file);
    return 2;
  }
  double step = opt->step > 0 ? opt->step : 0.05;
  int n = opt->samples > 0 ? opt->samples : 2 * nvar + 1;
  if (n < nvar + 1) {
    snprintf(err, err_size, "--samples %d: expected at least the number of variables + 1 (%d)",
             n, nvar + 1);
    return 2;
  }
  if (!(step > 0 && step <= 1)) {
    snprintf(err, err_size, "--step %g: expected a number above 0 and at most 1", step);
    return 2;
  }
  for (int v = 0; v < nvar; v++) {
    const OptimVariable *var = &p->vars[v];
    if (!(x0[v] >= var->min && x0[v] <= var->max) ||
        (var->type != OPTIM_CONTINUOUS && x0[v] != floor(x0[v]))) {
      snprintf(err, err_size, "%s: value %.17g: expected %s from %.17g to %.17g", var->name,
               x0[v], var->type == OPTIM_CONTINUOUS ? "a number" : "a whole number", var->min,
               var->max);
      return 2;
    }
  }
  int rc = 0;
  size_t nn = (size_t)n;
  double *x = malloc(sizeof(double) * nn * (size_t)nvar);
  double *fg = malloc(sizeof(double) * nn * (size_t)(nobj + ncon) + 1);
  int *perm = malloc(sizeof(int) * nn);
  double *u = malloc(sizeof(double) * nn * (size_t)nvar);
  int *col = malloc(sizeof(int) * (size_t)nvar); /* fit column of each varied variable */
  OptimEval *res = calloc(nn, sizeof *res);
  double *a = NULL, *b = NULL;
  OptimPool *pool = NULL;
  out->nvar = nvar;
  out->nobj = nobj;
  out->samples = n;
  out->x0 = malloc(sizeof(double) * (size_t)nvar);
  out->f0 = malloc(sizeof(double) * (size_t)nobj);
  out->gradient = malloc(sizeof(double) * (size_t)nobj * (size_t)nvar);
  out->elasticity = malloc(sizeof(double) * (size_t)nobj * (size_t)nvar);
  out->range_effect = malloc(sizeof(double) * (size_t)nobj * (size_t)nvar);
  out->r2 = malloc(sizeof(double) * (size_t)nobj);
  out->varied = calloc((size_t)nvar, sizeof(int));
  if (!x || !fg || !perm || !u || !col || !res || !out->x0 || !out->f0 || !out->gradient ||
      !out->elasticity || !out->range_effect || !out->r2 || !out->varied) {
    snprintf(err, err_size, "out of memory");
    rc = 1;
    goto done;
  }
  memcpy(out->x0, x0, sizeof(double) * (size_t)nvar);
  draw_sample(p, x0, step, opt->seed, n, x, u, perm);
  for (int k = 0; k < n; k++) {
    res[k].f = fg + (size_t)k * (size_t)(nobj + ncon);
    res[k].g = res[k].f + nobj;
  }
  pool = optim_pool_create(ev, opt->jobs, p->alg.time_limit_s, err, err_size);
  if (!pool) {
    rc = 1;
    goto done;
  }
  SensProgress pr = {opt, 0, n};
  if (optim_pool_evaluate(pool, n, x, res, on_done, &pr, err, err_size)) {
    rc = 1;
    goto done;
  }
  int used = 0;
  for (int k = 0; k < n; k++) {
    used += res[k].status == OPTIM_OK;
    if (res[k].status != OPTIM_OK && !out->failure[0])
      snprintf(out->failure, sizeof out->failure, "%s", res[k].reason[0] ? res[k].reason :
               res[k].outcome[0] ? res[k].outcome : optim_status_name(res[k].status));
  }
  out->used = used;
  out->failed = n - used;
  /* every variable but a choice is in the fit; one the usable samples do not vary shows as
   * a zero diagonal of R below */
  int nv = 0;
  for (int v = 0; v < nvar; v++) {
    out->varied[v] = p->vars[v].type != OPTIM_CHOICE;
    col[v] = out->varied[v] ? ++nv : -1;
  }
  int nu = nv + 1; /* unknowns: f0 and a slope per varied variable */
  if (used < nu) {
    snprintf(err, err_size, "%d of %d sample evaluations failed (the first: %s): %d usable, "
             "expected at least %d (the number of varied variables + 1); more --samples may help",
             n - used, n, out->failure, used, nu);
    rc = 1;
    goto done;
  }
  /* the least-squares problem, row-major: A (used x nu) with columns 1 and (x - x0) / range,
   * B (used x nobj) the objective values */
  a = malloc(sizeof(double) * (size_t)used * (size_t)nu);
  b = malloc(sizeof(double) * (size_t)used * (size_t)nobj);
  if (!a || !b) {
    snprintf(err, err_size, "out of memory");
    rc = 1;
    goto done;
  }
  int r = 0;
  for (int k = 0; k < n; k++) {
    if (res[k].status != OPTIM_OK) continue;
    double *ar = a + (size_t)r * nu;
    ar[0] = 1;
    for (int v = 0; v < nvar; v++)
      if (col[v] > 0)
        ar[col[v]] = (x[(size_t)k * nvar + v] - x0[v]) / (p->vars[v].max - p->vars[v].min);
    for (int j = 0; j < nobj; j++) b[(size_t)r * nobj + j] = res[k].f[j];
    r++;
  }
  double *a_copy = malloc(sizeof(double) * (size_t)used * (size_t)nu);
  double *b_copy = malloc(sizeof(double) * (size_t)used * (size_t)nobj);
  if (!a_copy || !b_copy) {
    free(a_copy);
    free(b_copy);
    snprintf(err, err_size, "out of memory");
    rc = 1;
    goto done;
  }
  memcpy(a_copy, a, sizeof(double) * (size_t)used * (size_t)nu);
  memcpy(b_copy, b, sizeof(double) * (size_t)used * (size_t)nobj);
  openblas_set_num_threads(1); /* a small problem: OpenBLAS's pool would spin after it */
  lapack_int info = LAPACKE_dgels(LAPACK_ROW_MAJOR, 'N', used, nu, nobj, a, nu, b, nobj);
  if (info < 0) {
    snprintf(err, err_size, "dgels: argument %d is invalid", (int)-info);
    free(a_copy);
    free(b_copy);
    rc = 1;
    goto done;
  }
  /* A's QR factorisation is in a: a diagonal of R far below the largest means the usable
   * samples do not span the varied variables (e.g. both designs of a mirrored pair failed) */
  double rmax = 0, rmin = INFINITY;
  for (int c = 0; c < nu; c++) {
    double d = fabs(a[(size_t)c * nu + c]);
    rmax = fmax(rmax, d);
    rmin = fmin(rmin, d);
  }
  if (info > 0 || !(rmin > 1e-9 * rmax)) {
    snprintf(err, err_size, "the %d usable samples (%d of %d failed%s%s) do not span the %d "
             "varied variables: more --samples may help", used, n - used, n,
             out->failure[0] ? ", the first: " : "", out->failure, nv);
    free(a_copy);
    free(b_copy);
    rc = 1;
    goto done;
  }
  for (int j = 0; j < nobj; j++) {
    double f0 = b[j];
    out->f0[j] = f0;
    for (int v = 0; v < nvar; v++) {
      size_t q = (size_t)j * nvar + v;
      if (col[v] < 0) {
        out->gradient[q] = out->elasticity[q] = out->range_effect[q] = NAN;
        continue;
      }
      double range = p->vars[v].max - p->vars[v].min;
      double g = b[(size_t)col[v] * nobj + j] / range;
      out->gradient[q] = g;
      out->elasticity[q] = f0 != 0 ? g * x0[v] / f0 : NAN;
      out->range_effect[q] = f0 != 0 ? g * range / fabs(f0) : NAN;
    }
    /* R² = 1 - SS_res / SS_tot over the fitted samples */
    double mean = 0;
    for (int k = 0; k < used; k++) mean += b_copy[(size_t)k * nobj + j];
    mean /= used;
    double ss_tot = 0, ss_res = 0;
    for (int k = 0; k < used; k++) {
      double y = b_copy[(size_t)k * nobj + j], fit = 0;
      for (int c = 0; c < nu; c++) fit += a_copy[(size_t)k * nu + c] * b[(size_t)c * nobj + j];
      ss_tot += (y - mean) * (y - mean);
      ss_res += (y - fit) * (y - fit);
    }
    out->r2[j] = ss_tot > 0 ? 1 - ss_res / ss_tot : NAN;
  }
  free(a_copy);
  free(b_copy);
done:
  optim_pool_free(pool);
  for (int k = 0; res && k < n; k++) free(res[k].detail);
  free(res);
  free(x);
  free(fg);
  free(perm);
  free(u);
  free(col);
  free(a);
  free(b);
  if (rc) optim_sensitivity_free(out);
  return rc;
}

static void put_num(FILE *f, double v) {
  char b[48];
  if (isfinite(v)) {
    b[optim_format_g12(b, v)] = 0;
    fputs(b, f);
  }
}

/* a CSV field, quoted when it needs to be */
static void put_text(FILE *f, const char *t) {
  if (!strpbrk(t, ",\"\n\r")) {
    fputs(t, f);
    return;
  }
  fputc('"', f);
  for (; *t; t++) {
    if (*t == '"') fputc('"', f);
    fputc(*t, f);
  }
  fputc('"', f);
}

int optim_sensitivity_write_csv(const OptimProblem *p, const OptimSensitivity *s,
                                const char *path, char *err, size_t err_size) {
  FILE *f = fopen(path, "w");
  if (!f) {
    snprintf(err, err_size, "%s: cannot write (%s)", path, strerror(errno));
    return -1;
  }
  fputs("objective,variable,gradient,elasticity,range_effect,r2,samples,failed\n", f);
  for (int j = 0; j < s->nobj; j++)
    for (int v = 0; v < s->nvar; v++) {
      size_t q = (size_t)j * s->nvar + v;
      put_text(f, p->objs[j].name);
      fputc(',', f);
      put_text(f, p->vars[v].name);
      fputc(',', f);
      put_num(f, s->gradient[q]);
      fputc(',', f);
      put_num(f, s->elasticity[q]);
      fputc(',', f);
      put_num(f, s->range_effect[q]);
      fputc(',', f);
      put_num(f, s->r2[j]);
      fprintf(f, ",%d,%d\n", s->used, s->failed);
    }
  int bad = ferror(f);
  if (fclose(f) || bad) {
    snprintf(err, err_size, "%s: write error: no output written", path);
    struct stat st; /* what is left of a regular file goes; a device stays */
    if (stat(path, &st) == 0 && S_ISREG(st.st_mode)) remove(path);
    return -1;
  }
  return 0;
}
