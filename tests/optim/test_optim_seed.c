/* test_optim_seed.c - seeding the first population from a feasible-region map:
 *   front    a ZDT1 map over x1, x2 (5 x 5 points): the seeded search's generation 0 holds
 *            the map's front designs (x1, x2 from the map), the other variables and the other
 *            designs are the unseeded search's Latin hypercube values; the share caps the
 *            number of seeded designs, spread along the front; a map without on_front
 *            seeds its feasible points front after front by the objectives
 *   resume   a seeded search killed with SIGKILL mid-generation (after a checkpoint), and one
 *            killed in the initial population (before any), each resumed, end with the files
 *            of an uninterrupted seeded search and evaluate nothing twice
 * usage: test_optim_seed OUTDIR front|resume */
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

/* a ZDT1 problem of population 20 whose map is out/m/map.csv (made here by optim_map) */
static OptimProblem *seeded_problem(const char *mapdir, double share, long evals, int seeded) {
  char text[2048], seed[1200] = "", err[2048];
  if (seeded)
    snprintf(seed, sizeof seed, "\"seed\": {\"map\": \"%s/map.csv\", \"share\": %.17g}, ", mapdir,
             share);
  snprintf(text, sizeof text,
           "{\"benchmark\": \"zdt1\", \"map\": {\"variables\": [\"x1\", \"x2\"], \"points\": 5}, "
           "%s\"algorithm\": {\"population\": 20, \"evaluations\": %ld, \"seed\": 11}}", seed, evals);
  OptimProblem *p = optim_problem_parse("seed_test.json", text, strlen(text), err, sizeof err);
  if (!p) {
    fprintf(stderr, "problem: %s\n", err);
    exit(1);
  }
  if (seeded && optim_seed_load(p, NULL, err, sizeof err)) {
    fprintf(stderr, "optim_seed_load: %s\n", err);
    exit(1);
  }
  return p;
}

static void make_map(const char *mapdir) {
  OptimProblem *p = seeded_problem(mapdir, 0, 200, 0);
  OptimEvaluator ev;
  ENSURE(optim_benchmark_evaluator(p, &ev) == 0);
  OptimMapOptions mo = {mapdir, 0, NULL, NULL};
  OptimMapSummary ms;
  char err[2048];
  ENSURE(optim_map(p, &ev, &mo, &ms, err, sizeof err) == 0);
  ENSURE(ms.points == 25 && ms.on_front == 5); /* the row x2 = 0 */
  optim_problem_free(p);
}

/* the designs of generation 0 of out/evaluations.csv: 20 rows of 30 values */
static void generation0(const char *out, double x[20][30]) {
  char path[1100];
  snprintf(path, sizeof path, "%s/evaluations.csv", out);
  FILE *f = fopen(path, "r");
  ENSURE(f != NULL);
  char line[65536];
  ENSURE(fgets(line, sizeof line, f) != NULL);
  ENSURE(strncmp(line, "index,generation,x1,x2,", 23) == 0);
  for (int i = 0; i < 20; i++) {
    ENSURE(fgets(line, sizeof line, f) != NULL);
    char *q = line;
    ENSURE(strtol(q, &q, 10) == i && *q == ',');
    ENSURE(strtol(q + 1, &q, 10) == 0 && *q == ',');
    for (int v = 0; v < 30; v++) {
      x[i][v] = strtod(q + 1, &q);
      ENSURE(*q == ',');
    }
  }
  fclose(f);
}

static void test_front(void) {
  const char *mapdir = dir("seed_map");
  make_map(mapdir);
  OptimEvaluator ev;
  OptimProblem *plain = seeded_problem(mapdir, 0, 200, 0);
  ENSURE(optim_benchmark_evaluator(plain, &ev) == 0);
  OptimProblem *p = seeded_problem(mapdir, 0.5, 200, 1);
  ENSURE(p->nseed == 5); /* the whole front: fewer than half of 20 */
  OptimRunSummary s;
  char a[1024], b[1024];
  snprintf(a, sizeof a, "%s", dir("seed_plain"));
  snprintf(b, sizeof b, "%s", dir("seed_seeded"));
  ENSURE(run(plain, &ev, a, 0, 0, &s) == 0);
  ENSURE(run(p, &ev, b, 0, 0, &s) == 0);
  static double xa[20][30], xb[20][30];
  generation0(a, xa);
  generation0(b, xb);
  /* the front of the map: x2 = 0, x1 = 0, 0.25, ..., 1, by the first objective (f1 = x1) */
  for (int i = 0; i < 5; i++) {
    ENSURE(fabs(xb[i][0] - 0.25 * i) < 1e-12);
    ENSURE(xb[i][1] == 0);
    for (int v = 2; v < 30; v++) ENSURE(fabs(xb[i][v] - xa[i][v]) < 1e-9);
  }
  for (int i = 5; i < 20; i++)
    for (int v = 0; v < 30; v++) ENSURE(fabs(xb[i][v] - xa[i][v]) < 1e-9);
  optim_problem_free(p);
  /* share 0.15 of 20: 3 designs, the ends of the front and its middle */
  p = seeded_problem(mapdir, 0.15, 200, 1);
  ENSURE(p->nseed == 3);
  ENSURE(p->seed_x[0] == 0 && p->seed_x[30] == 0.5 && p->seed_x[60] == 1);
  ENSURE(isnan(p->seed_x[2]) && p->seed_x[1] == 0);
  optim_problem_free(p);
  /* no on_front column: the feasible points front after front by the objectives; here
   * (0.5, 0) and (0, 0.5) are the first front, (1, 1) the second, (0.2, 0.2) is infeasible */
  char hand[1100];
  snprintf(hand, sizeof hand, "%s/hand", mapdir);
  mkdir(hand, 0777);
  char csv[1200];
  snprintf(csv, sizeof csv, "%s/map.csv", hand);
  FILE *f = fopen(csv, "w");
  ENSURE(f != NULL);
  fputs("x1,x2,f1,f2,feasible\n1,1,1,1,1\n0.5,0,0.5,0.5,1\n0.2,0.2,,,0\n0,0.5,0,0.9,1\n", f);
  fclose(f);
  p = seeded_problem(hand, 0.1, 200, 1);
  ENSURE(p->nseed == 2);
  ENSURE(p->seed_x[0] == 0 && p->seed_x[1] == 0.5 && p->seed_x[30] == 0.5 && p->seed_x[31] == 0);
  optim_problem_free(p);
  p = seeded_problem(hand, 0.5, 200, 1);
  ENSURE(p->nseed == 3 && p->seed_x[60] == 1 && p->seed_x[61] == 1);
  optim_problem_free(p);
  optim_problem_free(plain);
  fprintf(stderr, "front: generation 0 holds the map's 5 front designs\n");
}

/* ZDT1, a little slow, so that a kill lands mid-generation */
static int slow_zdt1(void *ctx, const double *x, double *f, double *g, char *outcome,
                     size_t outcome_size, char *detail, size_t detail_size) {
  const OptimEvaluator *inner = ctx;
  struct timespec ts = {0, 3000000};
  nanosleep(&ts, NULL);
  return inner->evaluate(inner->ctx, x, f, g, outcome, outcome_size, detail, detail_size);
}

/* kill_gen -1: killed in generation 0, before any checkpoint; 3: mid-generation 4 */
static void resume_once(const char *mapdir, int kill_gen) {
  OptimProblem *p = seeded_problem(mapdir, 0.5, 200, 1);
  OptimEvaluator zdt;
  ENSURE(optim_benchmark_evaluator(p, &zdt) == 0);
  OptimEvaluator ev = zdt;
  ev.ctx = &zdt;
  ev.evaluate = slow_zdt1;
  char a[1024], b[1024], journal[1100];
  snprintf(a, sizeof a, "%s", dir(kill_gen < 0 ? "seed_resume0_killed" : "seed_resume_killed"));
  snprintf(b, sizeof b, "%s", dir(kill_gen < 0 ? "seed_resume0_straight" : "seed_resume_straight"));
  snprintf(journal, sizeof journal, "%s/evaluations.journal", a);
  ENSURE(kill_mid_generation(p, &ev, a, kill_gen, 20, 300) > 0);
  long before = lines_of(journal);
  OptimRunSummary sr, su;
  ENSURE(run(p, &ev, a, 2, 1, &sr) == 0);
  ENSURE(run(p, &ev, b, 1, 0, &su) == 0);
  ENSURE(same_search(a, b));
  fprintf(stderr, "resume (killed %s): %ld in the journal, %ld evaluated after resuming, %ld "
          "straight\n", kill_gen < 0 ? "in generation 0" : "mid-generation 4", before,
          sr.evaluated, su.evaluated);
  ENSURE(sr.evaluated == su.evaluated - before);
  /* resuming without the seeding (or with another map) is refused */
  OptimProblem *plain = seeded_problem(mapdir, 0, 200, 0);
  OptimRunOptions o = optim_run_options_default();
  o.out_dir = a;
  o.resume = 1;
  char err[2048];
  ENSURE(optim_run(plain, &zdt, &o, NULL, err, sizeof err) == 2);
  ENSURE(strstr(err, "seed map") != NULL);
  optim_problem_free(plain);
  optim_problem_free(p);
}

static void test_resume(void) {
  const char *mapdir = dir("seed_map_resume");
  make_map(mapdir);
  char m[1024];
  snprintf(m, sizeof m, "%s", mapdir);
  resume_once(m, -1);
  resume_once(m, 3);
}

int main(int argc, char **argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: test_optim_seed OUTDIR front|resume\n");
    return 2;
  }
  snprintf(g_base, sizeof g_base, "%s", argv[1]);
  mkdir(g_base, 0777);
  if (strcmp(argv[2], "front") == 0) test_front();
  else if (strcmp(argv[2], "resume") == 0) test_resume();
  else return 2;
  return ENSURE_DONE();
}
