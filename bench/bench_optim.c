/* bench_optim.c - the optimizer's figures: the median and worst HV/HV* over 11 seeds on ZDT1,
 * ZDT2, ZDT3 and DTLZ2 at 10,000 evaluations, population 100, reference point 1.1 in every
 * objective; the optimizer's own cost per evaluation on ZDT1; the checkpoint's cost against a
 * generation; the speed-up of 2 worker processes for a 10 ms evaluation.
 *
 * HV* is the hypervolume of the whole true front with that reference point:
 *   ZDT1 1.21 - 1/3 (the area under f2 = 1 - sqrt(f1)) = 0.876667,
 *   ZDT2 1.21 - 2/3 = 0.543333, ZDT3 1.331763 (its front's pieces reach f2 = -0.773),
 *   DTLZ2 1.1^3 - pi/6 (the unit sphere's octant) = 0.807401;
 * and TNK (no target) with its benchmark's reference point 1.2: HV* = 0.655039, the area under
 * the feasible region's lower-left boundary, integrated numerically (x1 steps of 2e-5, the
 * boundary's x2 by bisection to 1e-12; 0.655021 at a quarter of the resolution).
 * usage: bench_optim [seeds] [problem] [--alpha=A]: one problem prints every seed's value;
 * --alpha sets "alpha_domination" (0: Pareto ranking, the search before it) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "internal.h"
#include "optim.h"

static double now_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* this process's CPU time: the machine is shared, wall time counts the others' work too */
static double cpu_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double g_alpha = -1; /* --alpha, < 0: the problem's default */

static OptimProblem *bench_problem(const char *name, long evals, int pop) {
  char text[512], err[1024], extra[64] = "";
  if (g_alpha >= 0) snprintf(extra, sizeof extra, ", \"alpha_domination\": %.17g", g_alpha);
  snprintf(text, sizeof text,
           "{\"benchmark\": \"%s\", \"algorithm\": {\"population\": %d, \"evaluations\": %ld%s}}",
           name, pop, evals, extra);
  OptimProblem *p = optim_problem_parse(name, text, strlen(text), err, sizeof err);
  if (!p) fprintf(stderr, "bench_optim: %s\n", err);
  return p;
}

/* a ZDT1 that also sleeps 10 ms: the cost of a short simulation */
static int slow_eval(void *ctx, const double *x, double *f, double *g, char *outcome,
                     size_t outcome_size, char *detail, size_t detail_size) {
  const OptimEvaluator *inner = ctx;
  struct timespec ts = {0, 10000000};
  nanosleep(&ts, NULL);
  return inner->evaluate(inner->ctx, x, f, g, outcome, outcome_size, detail, detail_size);
}

/* the benchmark's temporary folder and what the searches wrote in it: 0, or 1 when it stays */
static int remove_dir(const char *dir) {
  char cmd[128];
  snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
  return system(cmd) != 0;
}

int main(int argc, char **argv) {
  int nseeds = 11;
  const char *only = NULL; /* one problem's quality figures only, with every seed's value */
  for (int i = 1; i < argc; i++) {
    if (strncmp(argv[i], "--alpha=", 8) == 0) g_alpha = atof(argv[i] + 8);
    else if (atoi(argv[i]) > 0) nseeds = atoi(argv[i]);
    else only = argv[i];
  }
  char dir[] = "/tmp/bench_optim_XXXXXX";
  if (!mkdtemp(dir)) return 1;
  char err[2048];

  /* ---- quality: HV / HV* over seeds ---- */
  const char *names[] = {"zdt1", "zdt2", "zdt3", "dtlz2", "tnk"};
  const double hvstar[] = {0.876667, 0.543333, 1.331763, 0.807401, 0.655039};
  const double target[] = {0.97, 0.93, 0.975, 0.90, NAN};
  printf("HV/HV* at 10,000 evaluations, population 100, reference 1.1 (TNK 1.2), %d seeds%s\n",
         nseeds, g_alpha >= 0 ? (g_alpha > 0 ? ", alpha_domination as given" : ", Pareto ranking") : "");
  printf("%-6s %8s %8s %8s %8s %7s  %s\n", "", "median", "worst", "best", "target", "s/run",
         "worst >= 0.95 median");
  for (int b = 0; b < 5; b++) {
    if (only && strcmp(only, names[b]) != 0) continue;
    double *r = malloc(sizeof(double) * (size_t)nseeds), t = 0;
    for (int k = 0; k < nseeds; k++) {
      OptimProblem *p = bench_problem(names[b], 10000, 100);
      if (!p) return 1;
      p->alg.seed = (uint64_t)(k + 1);
      OptimEvaluator ev;
      optim_benchmark_evaluator(p, &ev);
      OptimRunOptions o = optim_run_options_default();
      o.out_dir = dir;
      OptimRunSummary s;
      double t0 = now_s();
      if (optim_run(p, &ev, &o, &s, err, sizeof err)) {
        fprintf(stderr, "bench_optim: %s\n", err);
        return 1;
      }
      t += now_s() - t0;
      r[k] = s.hypervolume / hvstar[b];
      if (only) printf("  seed %d: %.4f\n", k + 1, r[k]);
      optim_problem_free(p);
    }
    qsort(r, (size_t)nseeds, sizeof *r, cmp_double);
    double med = r[nseeds / 2];
    char tg[16] = "-";
    if (!isnan(target[b])) snprintf(tg, sizeof tg, "%.3f", target[b]);
    printf("%-6s %8.4f %8.4f %8.4f %8s %7.2f  %s\n", names[b], med, r[0], r[nseeds - 1], tg,
           t / nseeds, r[0] >= 0.95 * med ? "yes" : "NO");
    free(r);
  }
  if (only) return remove_dir(dir);

  /* ---- the optimizer's own cost on ZDT1: the whole run less the evaluations ---- */
  {
    OptimProblem *p = bench_problem("zdt1", 20000, 100);
    OptimEvaluator ev;
    optim_benchmark_evaluator(p, &ev);
    /* the evaluations alone */
    double x[30], f[2], g[1];
    char oc[32], det[8];
    OptimRng rng;
    optim_rng_seed(&rng, 7);
    double t0 = cpu_s();
    for (int k = 0; k < 20000; k++) {
      for (int i = 0; i < 30; i++) x[i] = optim_rng_uniform(&rng);
      ev.evaluate(ev.ctx, x, f, g, oc, sizeof oc, det, sizeof det);
    }
    double te = cpu_s() - t0;
    OptimRunOptions o = optim_run_options_default();
    o.out_dir = dir;
    OptimRunSummary s;
    t0 = cpu_s();
    double w0 = now_s();
    optim_run(p, &ev, &o, &s, err, sizeof err);
    double tr = cpu_s() - t0, wr = now_s() - w0;
    printf("\noptimizer overhead on ZDT1 (in process, every output file written): %.2f us CPU per "
           "evaluation (run %.3f s CPU, %.3f s wall; evaluations alone %.4f s; 20,000 evaluations)\n",
           1e6 * (tr - te) / 20000, tr, wr, te);
    /* the rest of the CPU time, less the evaluations themselves, is the algorithm's (the
     * archive, selection, variation, hypervolume) */
    double alg = s.cpu_s - te - s.journal_s - s.tables_s - s.checkpoint_s;
    printf("  CPU time per evaluation: algorithm and archive %.2f us, journal %.2f us, "
           "evaluations.csv and history.csv %.2f us, checkpoint.json %.2f us\n",
           1e6 * alg / 20000, 1e6 * s.journal_s / 20000, 1e6 * s.tables_s / 20000,
           1e6 * s.checkpoint_s / 20000);
    double gen = s.cpu_s / s.generations, ck = s.checkpoint_s / s.generations;
    printf("  checkpoint: %.3f ms CPU each, %.1f %% of a ZDT1 generation of %.3f ms CPU (in "
           "process); %.3f %% of a generation of 100 10-ms evaluations on 2 workers (0.5 s)\n",
           1e3 * ck, 100 * ck / gen, 1e3 * gen, 100 * ck / 0.5);
    optim_problem_free(p);
  }

  /* ---- the exact hypervolume of a population's front, by the number of objectives ---- */
  {
    /* 100 mutually non-dominated points on the unit sphere's positive orthant, reference 1.1 */
    static double f[100 * OPTIM_HV_MAX_OBJECTIVES];
    double ref[OPTIM_HV_MAX_OBJECTIVES];
    OptimRng rng;
    optim_rng_seed(&rng, 11);
    printf("\nexact hypervolume of 100 non-dominated points (a population's front):");
    for (int m = 2; m <= OPTIM_HV_MAX_OBJECTIVES; m++) {
      for (int j = 0; j < m; j++) ref[j] = 1.1;
      for (int i = 0; i < 100; i++) {
        double r = 0;
        for (int j = 0; j < m; j++) {
          f[i * m + j] = optim_rng_uniform(&rng) + 1e-6;
          r += f[i * m + j] * f[i * m + j];
        }
        for (int j = 0; j < m; j++) f[i * m + j] /= sqrt(r);
      }
      int reps = m < 5 ? 200 : 5;
      double t0 = cpu_s(), hv = 0;
      for (int k = 0; k < reps; k++) hv += optim_hypervolume(100, m, f, ref);
      printf(" %d objectives %.3f ms;", m, 1e3 * (cpu_s() - t0) / reps);
      (void)hv;
    }
    printf("\n");
  }

  /* ---- speed-up of 2 workers for a 10 ms evaluation ---- */
  {
    OptimProblem *p = bench_problem("zdt1", 400, 40);
    OptimEvaluator inner, ev;
    optim_benchmark_evaluator(p, &inner);
    ev = inner;
    ev.ctx = &inner;
    ev.evaluate = slow_eval;
    double t[2];
    for (int j = 1; j <= 2; j++) {
      OptimRunOptions o = optim_run_options_default();
      o.out_dir = dir;
      o.jobs = j;
      OptimRunSummary s;
      double t0 = now_s();
      if (optim_run(p, &ev, &o, &s, err, sizeof err)) {
        fprintf(stderr, "bench_optim: %s\n", err);
        return 1;
      }
      t[j - 1] = now_s() - t0;
    }
    printf("10 ms evaluations, 400 of them: 1 worker %.2f s, 2 workers %.2f s: speed-up %.2f "
           "(target >= 1.8)\n", t[0], t[1], t[0] / t[1]);
    optim_problem_free(p);
  }
  return remove_dir(dir);
}
