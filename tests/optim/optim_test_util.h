/* optim_test_util.h - what the whole-search tests share (test_optim_search.c,
 * test_optim_seed.c): the output folder, running a search, reading its files, and killing a
 * search with SIGKILL in the middle of a generation for the resume tests. Header-only: every
 * function is static inline, each test takes what it uses. */
#ifndef ROVERLAB_OPTIM_TEST_UTIL_H
#define ROVERLAB_OPTIM_TEST_UTIL_H
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "optim.h"

static char g_base[512]; /* the test's output folder (set once in main) */

/* g_base/name; four calls may be held at once */
static inline const char *dir(const char *name) {
  static char buf[4][1024];
  static int k = 0;
  k = (k + 1) % 4;
  snprintf(buf[k], sizeof buf[k], "%s/%s", g_base, name);
  return buf[k];
}

/* optim_run with jobs workers into out (resume 0 or 1); prints the error */
static inline int run(OptimProblem *p, const OptimEvaluator *ev, const char *out, int jobs,
                      int resume, OptimRunSummary *s) {
  OptimRunOptions o = optim_run_options_default();
  o.out_dir = out;
  o.jobs = jobs;
  o.resume = resume;
  char err[2048];
  int rc = optim_run(p, ev, &o, s, err, sizeof err);
  if (rc) fprintf(stderr, "optim_run: %s\n", err);
  return rc;
}

/* a whole file, NUL-terminated (NULL when it cannot be read); its length into *len */
static inline char *slurp(const char *path, size_t *len) {
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *b = malloc((size_t)n + 1);
  if (b && fread(b, 1, (size_t)n, f) != (size_t)n) n = 0;
  fclose(f);
  if (b) b[n] = 0;
  if (len) *len = (size_t)n;
  return b;
}

/* 1 when both files exist with the same bytes (says which differ otherwise) */
static inline int same_file(const char *a, const char *b) {
  size_t la = 0, lb = 0;
  char *x = slurp(a, &la), *y = slurp(b, &lb);
  int same = x && y && la == lb && memcmp(x, y, la) == 0;
  if (!same) fprintf(stderr, "%s and %s differ\n", a, b);
  free(x);
  free(y);
  return same;
}

static inline long lines_of(const char *path) {
  char *t = slurp(path, NULL);
  long n = 0;
  for (const char *p = t; p && *p; p++) n += *p == '\n';
  free(t);
  return n;
}

/* the generation a checkpoint.json holds, -1 when there is none */
static inline int generation_of(const char *ckpt) {
  char *t = slurp(ckpt, NULL);
  const char *g = t ? strstr(t, "\"generation\":") : NULL;
  int gen = g ? atoi(g + 13) : -1;
  free(t);
  return gen;
}

/* starts the search of p with 2 workers into folder out (its checkpoint and journal removed
 * first) in a child process and kills it with SIGKILL once generation kill_gen is
 * checkpointed (-1: none yet) and between a quarter and three quarters of the next
 * generation's pop evaluations are in the journal, polling every poll_us. Returns the
 * journal's lines at the kill, or -1 when the moment never came or the child did not die by
 * the signal. */
static inline long kill_mid_generation(OptimProblem *p, const OptimEvaluator *ev, const char *out,
                                       int kill_gen, int pop, long poll_us) {
  char ckpt[1100], journal[1100];
  snprintf(ckpt, sizeof ckpt, "%s/checkpoint.json", out);
  snprintf(journal, sizeof journal, "%s/evaluations.journal", out);
  remove(ckpt);
  remove(journal);
  pid_t pid = fork();
  if (pid == 0) {
    OptimRunSummary s;
    _exit(run(p, ev, out, 2, 0, &s));
  }
  long at = -1;
  for (long t = 0; t < 10000000 / poll_us; t++) {
    long n = lines_of(journal);
    int gen = generation_of(ckpt);
    if (gen == kill_gen && n % pop >= pop / 4 && n % pop <= 3 * pop / 4 && n / pop == gen + 1) {
      kill(pid, SIGKILL);
      at = n;
      break;
    }
    struct timespec ts = {0, poll_us * 1000};
    nanosleep(&ts, NULL);
  }
  int st;
  waitpid(pid, &st, 0);
  return at > 0 && WIFSIGNALED(st) && WTERMSIG(st) == SIGKILL ? at : -1;
}

/* the files of a resumed search (folder a) against an uninterrupted one (b): the same
 * pareto.csv and evaluations.csv, as many history.csv rows */
static inline int same_search(const char *a, const char *b) {
  const char *files[] = {"pareto.csv", "evaluations.csv", "history.csv"};
  int ok = 1;
  for (int k = 0; k < 3; k++) {
    char fa[1100], fb[1100];
    snprintf(fa, sizeof fa, "%s/%s", a, files[k]);
    snprintf(fb, sizeof fb, "%s/%s", b, files[k]);
    if (k < 2) ok &= same_file(fa, fb);
    else if (lines_of(fa) != lines_of(fb)) {
      fprintf(stderr, "%s and %s: %ld and %ld rows\n", fa, fb, lines_of(fa), lines_of(fb));
      ok = 0;
    }
  }
  return ok;
}

#endif
