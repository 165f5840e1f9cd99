/* test_optim_search.c - whole searches through the library:
 *   zdt1      ZDT1 at a small budget clears a hypervolume threshold
 *   zdt2      ZDT2 keeps its front's spread on a seed where Pareto ranking loses it
 *   tnk       the constrained benchmark's front is feasible and lies on the constraint
 *   dtlz2     three objectives: the front reaches the unit sphere
 *   many      four objectives (DTLZ2 with M = 4 behind a rover problem's names): the
 *             progress figures carry the exact hypervolume, which approaches the true front's
 *             (1.1^4 - pi^2/32 below the reference 1.1)
 *   minmax    the min-max compromise of TNK sits at the front's corner f1 = f2
 *   faults    an evaluator that fails, returns NaN, crashes its worker or hangs: the search
 *             ends, every such design recorded with its reason; 1 and 2 workers agree
 *   resume    a search killed with SIGKILL mid-generation and resumed ends with the files of
 *             an uninterrupted one, repeating no evaluation
 *   resume0   the same, killed in the initial population, before any checkpoint
 *   stop      the same through the library's stop hook, in this process
 *   signature a rover problem's search (a stand-in evaluator) refuses to resume after any edit
 *             of a choice's values, an objective's or a constraint's aggregation, operator or
 *             value, a case or the rover; unchanged it resumes to the files of a straight run */
#include <errno.h>
#include <stdint.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "ensure.h"
#include "optim.h"
#include "optim_test_util.h"

static OptimProblem *problem(const char *text) {
  char err[1024];
  OptimProblem *p = optim_problem_parse("test.json", text, strlen(text), err, sizeof err);
  if (!p) {
    fprintf(stderr, "problem: %s\n", err);
    exit(1);
  }
  return p;
}

/* the rows of a CSV file after its header, parsed as numbers in the first ncol columns */
static int read_rows(const char *path, int ncol, double *out, int max_rows) {
  FILE *f = fopen(path, "r");
  if (!f) return -1;
  char line[65536];
  int n = 0;
  if (!fgets(line, sizeof line, f)) {
    fclose(f);
    return -1;
  }
  while (n < max_rows && fgets(line, sizeof line, f)) {
    char *p = line;
    for (int c = 0; c < ncol; c++) {
      out[(size_t)n * (size_t)ncol + (size_t)c] = strtod(p, &p);
      if (*p == ',') p++;
    }
    n++;
  }
  fclose(f);
  return n;
}

/* ZDT1, population 100, 5000 evaluations (50 generations). A random search of 5000 designs
 * scores 0: its best g = 1 + 9 mean(x2..x30) stays above 3, so no f2 falls below 1.1 (the
 * reference). This search reaches 0.61-0.72 on seeds 1-11 (the front near g = 1.1); the
 * threshold 0.4 (46 % of HV* = 0.876667) leaves room for any seed and fails a search that
 * does not bring g below ~1.25. */
static void test_zdt1(void) {
  OptimProblem *p = problem("{\"benchmark\": \"zdt1\", \"algorithm\": {\"population\": 100, "
                            "\"evaluations\": 5000, \"seed\": 3}}");
  OptimEvaluator ev;
  ENSURE(optim_benchmark_evaluator(p, &ev) == 0);
  OptimRunSummary s;
  ENSURE(run(p, &ev, dir("zdt1"), 0, 0, &s) == 0);
  fprintf(stderr, "zdt1: hypervolume %.4f after %ld evaluations\n", s.hypervolume, s.evaluations);
  ENSURE(s.hypervolume > 0.4);
  ENSURE(s.evaluations == 5000 && s.generations == 50);
  optim_problem_free(p);
}

/* ZDT2 at the benchmark's settings (population 100, 10,000 evaluations) on seed 13. While g is
 * large its front is nearly flat in f2, so designs with x1 near 0 are beaten by hardly anything
 * and Pareto ranking lets them take the population: on this seed it ends with x1 < 0.49 and
 * HV/HV* 0.447 ("alpha_domination": 0). Ranked by alpha-domination it keeps the whole front:
 * 0.939 here, 0.908-0.955 over seeds 1-31. The threshold 0.85 (HV* = 0.543333) leaves room for
 * any seed and fails a search whose front stops short of f1 = 1 (all of f1 > 0.7 lost costs
 * more than 0.15). */
static void test_zdt2(void) {
  OptimProblem *p = problem("{\"benchmark\": \"zdt2\", \"algorithm\": {\"population\": 100, "
                            "\"evaluations\": 10000, \"seed\": 13}}");
  OptimEvaluator ev;
  ENSURE(optim_benchmark_evaluator(p, &ev) == 0);
  OptimRunSummary s;
  ENSURE(run(p, &ev, dir("zdt2"), 0, 0, &s) == 0);
  double r = s.hypervolume / 0.543333;
  fprintf(stderr, "zdt2: HV/HV* %.4f after %ld evaluations\n", r, s.evaluations);
  ENSURE(r > 0.85);
  /* the front reaches both ends */
  double rows[100 * 32];
  int n = read_rows(dir("zdt2/pareto.csv"), 32, rows, 100);
  double lo = 1, hi = 0;
  for (int i = 0; i < n; i++) {
    lo = fmin(lo, rows[(size_t)i * 32 + 30]);
    hi = fmax(hi, rows[(size_t)i * 32 + 30]);
  }
  fprintf(stderr, "zdt2: %d designs, f1 from %.3f to %.3f\n", n, lo, hi);
  ENSURE(n >= 50 && lo < 0.02 && hi > 0.95);
  optim_problem_free(p);
}

/* TNK: every design of pareto.csv is feasible (violation 0, and its own constraints hold when
 * recomputed from x1 = f1, x2 = f2), and the front has come to the C1 boundary x1^2 + x2^2 -
 * 1 - 0.1 cos(16 atan(x1/x2)) = 0, where the true front lies: after 4000 evaluations at least
 * 90 % of its designs within 0.05 of it (59 or 60 of 60 on seeds 1-6, the rest within 0.07: a
 * design facing a gap of the disconnected front may lag), none beyond 0.2 */
static void test_tnk(void) {
  OptimProblem *p = problem("{\"benchmark\": \"tnk\", \"algorithm\": {\"population\": 60, "
                            "\"evaluations\": 4000, \"seed\": 2}}");
  OptimEvaluator ev;
  ENSURE(optim_benchmark_evaluator(p, &ev) == 0);
  OptimRunSummary s;
  ENSURE(run(p, &ev, dir("tnk"), 0, 0, &s) == 0);
  char path[1100];
  snprintf(path, sizeof path, "%s/pareto.csv", dir("tnk"));
  double rows[100 * 5];
  int n = read_rows(path, 5, rows, 100);
  fprintf(stderr, "tnk: %d designs on the front\n", n);
  ENSURE(n >= 20);
  int near = 0;
  for (int i = 0; i < n; i++) {
    double x1 = rows[5 * i], x2 = rows[5 * i + 1], f1 = rows[5 * i + 2], f2 = rows[5 * i + 3];
    double viol = rows[5 * i + 4];
    ENSURE(viol == 0);
    ENSURE(f1 == x1 && f2 == x2);
    double c1 = x1 * x1 + x2 * x2 - 1 - 0.1 * cos(16 * atan2(x1, x2));
    double c2 = (x1 - 0.5) * (x1 - 0.5) + (x2 - 0.5) * (x2 - 0.5);
    ENSURE(c1 >= 0 && c2 <= 0.5);
    ENSURE(c1 < 0.2);
    near += c1 < 0.05;
  }
  ENSURE(near >= 0.9 * n);
  optim_problem_free(p);
}

/* DTLZ2 with NSGA-III selection: after 6000 evaluations the front's mean distance from the
 * origin is within 3 % of the unit sphere's 1 (1.009-1.016 on seeds 1-7; about 1.7 in the
 * initial population) and the front spreads over the octant (HV 0.717-0.729 on seeds 1-7 of
 * 0.807 at reference 1.1; above 0.6) */
static void test_dtlz2(void) {
  OptimProblem *p = problem("{\"benchmark\": \"dtlz2\", \"algorithm\": {\"population\": 100, "
                            "\"evaluations\": 6000, \"seed\": 4}}");
  OptimEvaluator ev;
  ENSURE(optim_benchmark_evaluator(p, &ev) == 0);
  OptimRunSummary s;
  ENSURE(run(p, &ev, dir("dtlz2"), 0, 0, &s) == 0);
  char path[1100];
  snprintf(path, sizeof path, "%s/pareto.csv", dir("dtlz2"));
  static double rows[200 * 16];
  int n = read_rows(path, 16, rows, 200);
  ENSURE(n >= 50);
  double mean = 0;
  for (int i = 0; i < n; i++) {
    const double *f = rows + 16 * i + 12;
    mean += sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]) / n;
  }
  fprintf(stderr, "dtlz2: %d designs, mean radius %.4f, hypervolume %.4f\n", n, mean, s.hypervolume);
  ENSURE(mean >= 1.0 - 1e-12);
  ENSURE(mean < 1.03);
  ENSURE(s.hypervolume > 0.6);
  optim_problem_free(p);
}

/* DTLZ2 with four objectives on x in [0.1, 0.9]^5 (x1..x3 placed from [0,1] so the whole front
 * is reachable, x4, x5 the distance variables with their optimum at 0.5): a rover problem's
 * variable and metric names on a stand-in evaluator, since the benchmarks stop at three
 * objectives */
static int dtlz2_4_eval(void *ctx, const double *x, double *f, double *g, char *outcome,
                        size_t outcome_size, char *detail, size_t detail_size) {
  (void)ctx;
  (void)g;
  double u[5];
  for (int i = 0; i < 5; i++) u[i] = (x[i] - 0.1) / 0.8;
  double q = (u[3] - 0.5) * (u[3] - 0.5) + (u[4] - 0.5) * (u[4] - 0.5);
  double h = 2 * atan(1.0);
  double c1 = cos(u[0] * h), s1 = sin(u[0] * h), c2 = cos(u[1] * h), s2 = sin(u[1] * h);
  double c3 = cos(u[2] * h), s3 = sin(u[2] * h);
  f[0] = (1 + q) * c1 * c2 * c3;
  f[1] = (1 + q) * c1 * c2 * s3;
  f[2] = (1 + q) * c1 * s2;
  f[3] = (1 + q) * s1;
  snprintf(outcome, outcome_size, "completed");
  detail[0] = 0;
  (void)detail_size;
  return 0;
}

static void test_many(void) {
  OptimProblem *p = problem(
      "{\"name\": \"many\", \"rover\": \"exomars\",\n"
      " \"variables\": [{\"name\": \"wheel_radius\", \"min\": 0.1, \"max\": 0.9},\n"
      "   {\"name\": \"wheel_width\", \"min\": 0.1, \"max\": 0.9},\n"
      "   {\"name\": \"track\", \"min\": 0.1, \"max\": 0.9},\n"
      "   {\"name\": \"side_bogie_length\", \"min\": 0.1, \"max\": 0.9},\n"
      "   {\"name\": \"pivot_height\", \"min\": 0.1, \"max\": 0.9}],\n"
      " \"cases\": [{\"scenario\": \"flat_hard\"}],\n"
      " \"objectives\": [{\"metric\": \"mass_kg\", \"sense\": \"min\"},\n"
      "   {\"metric\": \"avg_power_W\", \"sense\": \"min\"},\n"
      "   {\"metric\": \"energy_J\", \"sense\": \"min\"},\n"
      "   {\"metric\": \"distance_m\", \"sense\": \"min\"}],\n"
      " \"algorithm\": {\"population\": 120, \"evaluations\": 6000, \"seed\": 3,\n"
      "   \"reference_point\": [1.1, 1.1, 1.1, 1.1]}}");
  OptimEvaluator ev = {.nvar = 5, .nobj = 4, .ncon = 0, .evaluate = dtlz2_4_eval};
  OptimRunSummary s;
  ENSURE(run(p, &ev, dir("many"), 0, 0, &s) == 0);
  double hvstar = pow(1.1, 4) - pow(4 * atan(1.0), 2) / 32;
  char path[1100];
  snprintf(path, sizeof path, "%s/history.csv", dir("many"));
  static double rows[100 * 6];
  int n = read_rows(path, 6, rows, 100), finite = 0;
  for (int i = 0; i < n; i++) finite += isfinite(rows[6 * i + 3]);
  fprintf(stderr, "many: hypervolume %.4f of %.4f after %ld evaluations (%.4f at generation 0); "
          "%d of %d generations with a hypervolume\n", s.hypervolume, hvstar, s.evaluations,
          rows[3], finite, n);
  ENSURE(n >= 40);
  ENSURE(finite == n);
  /* no volume beyond the true front's, and near what 120 points can cover of it: 0.893 at
   * 40,000 evaluations, 0.877 to 0.881 on seeds 1, 2, 3 and 5 at this budget */
  ENSURE(s.hypervolume <= hvstar);
  ENSURE(s.hypervolume > 0.85 * hvstar);
  /* and grown from the random initial population's */
  ENSURE(s.hypervolume > 1.2 * rows[3]);
  optim_problem_free(p);
}

/* min-max with good 0 and bad 1 on both TNK objectives: the best compromise is the corner
 * x1 = x2 of the feasible region, on C1 at 16 atan(1) = 4 pi: 2 x^2 = 1.1, x = sqrt(0.55) =
 * 0.741620 (away from the diagonal max(x1, x2) grows: the cosine term lowers the boundary
 * by less than the max gains). After 1000 evaluations the best design is within 0.012 of it
 * (0.7418-0.7489 on seeds 1-5) and never below it (a design below would be infeasible). */
static void test_minmax(void) {
  OptimProblem *p = problem(
      "{\"benchmark\": \"tnk\", \"objectives\": [{\"metric\": \"f1\", \"good\": 0, \"bad\": 1},"
      " {\"metric\": \"f2\", \"good\": 0, \"bad\": 1}],"
      " \"algorithm\": {\"method\": \"minmax\", \"population\": 20, \"evaluations\": 1000, \"seed\": 2}}");
  OptimEvaluator ev;
  ENSURE(optim_benchmark_evaluator(p, &ev) == 0);
  OptimRunSummary s;
  ENSURE(run(p, &ev, dir("minmax"), 0, 0, &s) == 0);
  char path[1100];
  snprintf(path, sizeof path, "%s/pareto.csv", dir("minmax"));
  double rows[20 * 6];
  int n = read_rows(path, 6, rows, 20);
  ENSURE(n >= 1);
  double best = rows[4]; /* x1, x2, f1, f2, minmax, violation */
  double opt = sqrt(0.55);
  fprintf(stderr, "minmax: %d rows, best criterion %.5f (optimum %.5f)\n", n, best, opt);
  ENSURE(rows[5] == 0);
  ENSURE(best >= opt - 1e-9);
  ENSURE(best < opt + 0.012);
  ENSURE_NEAR(fmax(rows[2], rows[3]), best, 1e-12);
  optim_problem_free(p);
}

/* ---- an evaluator with faults: ZDT1 plus designs that fail in each way, chosen by a hash of
 * the design's bits (so every generation has some, wherever the search goes) ---- */
typedef struct FaultCtx {
  OptimEvaluator zdt;
  double sleep_s; /* every evaluation's duration */
} FaultCtx;

static double design_hash(const double *x, int n) {
  uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (int i = 0; i < n; i++) {
    uint64_t u;
    memcpy(&u, &x[i], sizeof u);
    /* splitmix64's finaliser after each word: designs that share most variables still spread */
    h ^= u;
    h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ULL;
    h = (h ^ (h >> 27)) * 0x94d049bb133111ebULL;
    h ^= h >> 31;
  }
  return (double)(h >> 11) * 0x1.0p-53;
}

static int fault_eval(void *ctx, const double *x, double *f, double *g, char *outcome,
                      size_t outcome_size, char *detail, size_t detail_size) {
  const FaultCtx *c = ctx;
  if (c->sleep_s > 0) {
    struct timespec ts = {0, (long)(c->sleep_s * 1e9)};
    nanosleep(&ts, NULL);
  }
  int rc = c->zdt.evaluate(c->zdt.ctx, x, f, g, outcome, outcome_size, detail, detail_size);
  snprintf(detail, detail_size, "case_a,%.3f,\"quoted\"", x[0]);
  double u = design_hash(x, c->zdt.nvar);
  if (u < 0.03) {
    snprintf(outcome, outcome_size, "unstable");
    return 1;
  }
  if (u < 0.06) f[1] = NAN;
  else if (u < 0.08) abort();           /* the worker dies */
  else if (u < 0.09) for (;;) pause();  /* the worker hangs */
  return rc;
}

static int count_in(const char *path, const char *needle) {
  char *t = slurp(path, NULL);
  int n = 0;
  for (const char *p = t; p && (p = strstr(p, needle)); p++) n++;
  free(t);
  return n;
}

static void test_faults(void) {
  OptimProblem *p = problem("{\"benchmark\": \"zdt1\", \"algorithm\": {\"population\": 40, "
                            "\"evaluations\": 400, \"seed\": 11, \"time_limit_s\": 0.3}}");
  FaultCtx c;
  ENSURE(optim_benchmark_evaluator(p, &c.zdt) == 0);
  c.sleep_s = 0;
  OptimEvaluator ev = c.zdt;
  ev.ctx = &c;
  ev.evaluate = fault_eval;
  OptimRunSummary s1, s2;
  ENSURE(run(p, &ev, dir("faults1"), 1, 0, &s1) == 0);
  ENSURE(run(p, &ev, dir("faults2"), 2, 0, &s2) == 0);
  char e1[1100], e2[1100], p1[1100], p2[1100];
  snprintf(e1, sizeof e1, "%s/evaluations.csv", dir("faults1"));
  snprintf(e2, sizeof e2, "%s/evaluations.csv", dir("faults2"));
  snprintf(p1, sizeof p1, "%s/pareto.csv", dir("faults1"));
  snprintf(p2, sizeof p2, "%s/pareto.csv", dir("faults2"));
  int failed = count_in(e1, "evaluation failed (code 1): unstable");
  int nonfinite = count_in(e1, "non-finite objective 2");
  int crashed = count_in(e1, "worker crashed: signal 6");
  int hung = count_in(e1, "exceeded the wall-time limit of 0.3 s");
  fprintf(stderr, "faults: %d failed, %d NaN, %d crashed, %d timed out of %ld; %ld failed in all\n",
          failed, nonfinite, crashed, hung, s1.evaluations, s1.failed);
  ENSURE(failed >= 1 && nonfinite >= 1 && crashed >= 1 && hung >= 1);
  ENSURE(s1.evaluations == 400);
  /* every evaluation has its row; the failed ones are infeasible and off the front */
  double rows[401 * 2];
  ENSURE(read_rows(e1, 1, rows, 401) == 400);
  ENSURE(count_in(p1, ",completed") >= 1 && count_in(p1, "crashed") == 0 && count_in(p1, "unstable") == 0);
  /* failures are deterministic: one worker or two, the same files */
  ENSURE(same_file(p1, p2));
  ENSURE(same_file(e1, e2));
  ENSURE(s1.failed == s2.failed);
  optim_problem_free(p);
}

/* ---- resume ---- */

/* each evaluation index at most once in the journal: nothing was evaluated twice */
static int journal_unique(const char *path, long *count) {
  FILE *f = fopen(path, "r");
  if (!f) return 0;
  static char seen[100000];
  memset(seen, 0, sizeof seen);
  char line[65536];
  int ok = 1;
  *count = 0;
  while (fgets(line, sizeof line, f)) {
    long i = atol(line);
    if (i < 0 || i >= (long)sizeof seen || seen[i]) ok = 0;
    else seen[i] = 1;
    (*count)++;
  }
  fclose(f);
  return ok;
}

/* kill_gen 3: killed mid-generation 4, after generation 3's checkpoint; kill_gen -1: killed
 * in the initial population, before any checkpoint (resumed from the journal alone) */
static void test_resume(int kill_gen) {
  OptimProblem *p = problem("{\"benchmark\": \"zdt1\", \"algorithm\": {\"population\": 20, "
                            "\"evaluations\": 240, \"seed\": 5, \"time_limit_s\": 0.3}}");
  FaultCtx c;
  ENSURE(optim_benchmark_evaluator(p, &c.zdt) == 0);
  c.sleep_s = 0.004;
  OptimEvaluator ev = c.zdt;
  ev.ctx = &c;
  ev.evaluate = fault_eval; /* the faults too: a resumed run must also recover failures */
  const char *a = dir(kill_gen < 0 ? "resume0_killed" : "resume_killed");
  const char *b = dir(kill_gen < 0 ? "resume0_straight" : "resume_straight");
  char ckpt[1100], journal[1100];
  snprintf(ckpt, sizeof ckpt, "%s/checkpoint.json", a);
  snprintf(journal, sizeof journal, "%s/evaluations.journal", a);
  /* kill it mid-generation: after generation 3 is checkpointed, with some of generation 4's
   * evaluations in the journal and not all */
  ENSURE(kill_mid_generation(p, &ev, a, kill_gen, 20, 500) > 0);
  long before;
  ENSURE(journal_unique(journal, &before));
  fprintf(stderr, "resume: killed with %ld evaluations in the journal (checkpoint at generation %d)\n",
          before, generation_of(ckpt));
  OptimRunSummary sr, su;
  ENSURE(run(p, &ev, a, 2, 1, &sr) == 0);
  ENSURE(run(p, &ev, b, 1, 0, &su) == 0);
  ENSURE(same_search(a, b));
  long after;
  ENSURE(journal_unique(journal, &after));
  /* the resumed run evaluated exactly what the killed one had not */
  fprintf(stderr, "resume: %ld evaluated after resuming, %ld straight\n", sr.evaluated, su.evaluated);
  ENSURE(sr.evaluated == su.evaluated - before);
  ENSURE(after == su.evaluated);
  optim_problem_free(p);
}

/* the stop hook: 3 generations, then resume in this process, equals a straight run */
static void test_stop(void) {
  OptimProblem *p = problem("{\"benchmark\": \"dtlz2\", \"algorithm\": {\"population\": 40, "
                            "\"evaluations\": 400, \"seed\": 9}}");
  OptimEvaluator ev;
  ENSURE(optim_benchmark_evaluator(p, &ev) == 0);
  OptimRunOptions o = optim_run_options_default();
  o.out_dir = dir("stop_a");
  o.stop_after_generations = 3;
  char err[1024];
  OptimRunSummary s;
  ENSURE(optim_run(p, &ev, &o, &s, err, sizeof err) == 0);
  ENSURE(s.evaluations == 120);
  ENSURE(run(p, &ev, dir("stop_a"), 0, 1, &s) == 0);
  /* (designs met before are taken from the cache, not evaluated) */
  ENSURE(s.evaluations == 400 && s.evaluated > 200 && s.evaluated <= 280);
  ENSURE(run(p, &ev, dir("stop_b"), 0, 0, &s) == 0);
  char a[1100], b[1100];
  snprintf(a, sizeof a, "%s/pareto.csv", dir("stop_a"));
  snprintf(b, sizeof b, "%s/pareto.csv", dir("stop_b"));
  ENSURE(same_file(a, b));
  /* a resume with another seed is refused as bad input */
  p->alg.seed = 10;
  o.resume = 1;
  o.stop_after_generations = 0;
  ENSURE(optim_run(p, &ev, &o, &s, err, sizeof err) == 2);
  ENSURE(strstr(err, "another problem, seed") != NULL);
  optim_problem_free(p);
}

/* ---- the checkpoint's signature ---- */

/* a rover problem for the signature: a continuous variable, a choice, two objectives and a
 * constraint, two cases; the objectives and constraints are named, so that their columns
 * stay the same under each edit */
static const char k_sig_problem[] =
    "{\"name\": \"sig\", \"rover\": \"exomars\",\n"
    " \"variables\": [{\"name\": \"wheel_radius\", \"min\": 0.1, \"max\": 0.2},\n"
    "   {\"name\": \"soil\", \"choice\": [\"lete_sand\", \"mars_simulant\", \"dry_sand\"]}],\n"
    " \"cases\": [{\"name\": \"a\", \"scenario\": \"flat_soft\", \"duration_s\": 4},\n"
    "   {\"name\": \"b\", \"scenario\": \"slope\", \"set\": {\"slope_deg\": 10}}],\n"
    " \"objectives\": [{\"name\": \"m\", \"metric\": \"mass_kg\", \"sense\": \"min\", \"aggregate\": \"worst\"},\n"
    "   {\"name\": \"p\", \"metric\": \"avg_power_W\", \"sense\": \"min\", \"aggregate\": \"quantile\", \"q\": 0.5}],\n"
    " \"constraints\": [{\"name\": \"c\", \"metric\": \"distance_m\", \"op\": \">=\", \"value\": 1, \"aggregate\": \"worst\"}],\n"
    " \"algorithm\": {\"population\": 8, \"evaluations\": 16, \"seed\": 2}}";

/* each edit of k_sig_problem that makes another problem: the text replaced and its
 * replacement */
static const char *const k_sig_edits[][2] = {
    {"[\"lete_sand\", \"mars_simulant\", \"dry_sand\"]", "[\"mars_simulant\", \"lete_sand\", \"dry_sand\"]"},
    {"[\"lete_sand\", \"mars_simulant\", \"dry_sand\"]", "[\"lete_sand\", \"mars_simulant\", \"clayey_soil\"]"},
    {"\"aggregate\": \"worst\"}", "\"aggregate\": \"mean\"}"},
    {"\"q\": 0.5", "\"q\": 0.9"},
    {"\"metric\": \"mass_kg\"", "\"metric\": \"wheel_mass_kg\""},
    {"\"op\": \">=\"", "\"op\": \"<=\""},
    {"\"value\": 1,", "\"value\": 2,"},
    {"\"value\": 1, \"aggregate\": \"worst\"", "\"value\": 1, \"aggregate\": \"mean\""},
    {"\"duration_s\": 4", "\"duration_s\": 5"},
    {"\"scenario\": \"slope\"", "\"scenario\": \"slope_steep\""},
    {"\"slope_deg\": 10", "\"slope_deg\": 12"},
    {"\"set\": {\"slope_deg\": 10}", "\"variant\": 2, \"set\": {\"slope_deg\": 10}"},
    {"\"duration_s\": 4}", "\"duration_s\": 4, \"soil\": \"dry_sand\"}"},
    {"\"rover\": \"exomars\"", "\"rover\": \"rocker_bogie\""},
};

/* stands in for the rover evaluator: smooth in the radius, a step per soil */
static int sig_eval(void *ctx, const double *x, double *f, double *g, char *outcome,
                    size_t outcome_size, char *detail, size_t detail_size) {
  (void)ctx;
  f[0] = x[0] + 0.1 * x[1];
  f[1] = 1.0 / x[0] + x[1];
  g[0] = 0;
  snprintf(outcome, outcome_size, "completed");
  detail[0] = 0;
  (void)detail_size;
  return 0;
}

/* k_sig_problem with edit e (-1: none) and the budget `evaluations` */
static OptimProblem *sig_problem(int e, long evaluations) {
  char text[4096];
  snprintf(text, sizeof text, "%s", k_sig_problem);
  if (e >= 0) {
    char *at = strstr(text, k_sig_edits[e][0]);
    if (!at) {
      fprintf(stderr, "signature: edit %d: \"%s\" is not in the problem\n", e, k_sig_edits[e][0]);
      exit(1);
    }
    char rest[4096];
    snprintf(rest, sizeof rest, "%s", at + strlen(k_sig_edits[e][0]));
    snprintf(at, sizeof text - (size_t)(at - text), "%s%s", k_sig_edits[e][1], rest);
  }
  OptimProblem *p = problem(text);
  p->alg.evaluations = evaluations;
  return p;
}

static void test_signature(void) {
  OptimEvaluator ev = {.nvar = 2, .nobj = 2, .ncon = 1, .ctx = NULL, .evaluate = sig_eval};
  const char *a = dir("signature"), *b = dir("signature_straight");
  OptimRunSummary s;
  OptimProblem *p = sig_problem(-1, 16);
  ENSURE(run(p, &ev, a, 0, 0, &s) == 0 && s.evaluations == 16);
  optim_problem_free(p);
  char ckpt[1100];
  snprintf(ckpt, sizeof ckpt, "%s/checkpoint.json", a);
  int nedit = (int)(sizeof k_sig_edits / sizeof k_sig_edits[0]);
  for (int e = 0; e < nedit; e++) {
    p = sig_problem(e, 24);
    OptimRunOptions o = optim_run_options_default();
    o.out_dir = a;
    o.resume = 1;
    char err[2048] = "";
    int rc = optim_run(p, &ev, &o, &s, err, sizeof err);
    if (rc != 2 || !strstr(err, ckpt) || !strstr(err, "written by a search with another problem"))
      fprintf(stderr, "signature: edit \"%s\" -> \"%s\": resume returned %d: %s\n",
              k_sig_edits[e][0], k_sig_edits[e][1], rc, err);
    ENSURE(rc == 2);
    ENSURE(strstr(err, ckpt) != NULL && strstr(err, "written by a search with another problem") != NULL);
    optim_problem_free(p);
  }
  /* unchanged (also after the refusals), the search resumes and extends to a straight run's */
  p = sig_problem(-1, 24);
  ENSURE(run(p, &ev, a, 0, 1, &s) == 0 && s.evaluations == 24 && s.evaluated == 8);
  ENSURE(run(p, &ev, b, 0, 0, &s) == 0);
  ENSURE(same_search(a, b));
  optim_problem_free(p);
}

int main(int argc, char **argv) {
  if (argc < 3) {
    fprintf(stderr, "usage: test_optim_search OUTDIR zdt1|zdt2|tnk|dtlz2|many|minmax|faults|resume|resume0|stop|signature\n");
    return 2;
  }
  snprintf(g_base, sizeof g_base, "%s", argv[1]);
  mkdir(g_base, 0777);
  const char *t = argv[2];
  if (strcmp(t, "zdt1") == 0) test_zdt1();
  else if (strcmp(t, "zdt2") == 0) test_zdt2();
  else if (strcmp(t, "tnk") == 0) test_tnk();
  else if (strcmp(t, "dtlz2") == 0) test_dtlz2();
  else if (strcmp(t, "many") == 0) test_many();
  else if (strcmp(t, "minmax") == 0) test_minmax();
  else if (strcmp(t, "faults") == 0) test_faults();
  else if (strcmp(t, "resume") == 0) test_resume(3);
  else if (strcmp(t, "resume0") == 0) test_resume(-1);
  else if (strcmp(t, "stop") == 0) test_stop();
  else if (strcmp(t, "signature") == 0) test_signature();
  else {
    fprintf(stderr, "unknown test %s\n", t);
    return 2;
  }
  return ENSURE_DONE();
}
