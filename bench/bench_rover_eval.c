/* bench_rover_eval.c - the rover evaluator in one process: time per evaluation and resident
 * memory over many evaluations of a problem (default: tests/optim/rover/tiny.json), of random
 * designs or of the last N rows of a CSV with a column per variable by name (a search's
 * evaluations.csv: the designs it moved to, which cost more than random ones).
 *   bench_rover_eval [PROBLEM] [N] [ASSETS] [DESIGNS.csv] */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "optim.h"

static double now_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* resident set size [kB] from /proc/self/status */
static long rss_kb(void) {
  FILE *f = fopen("/proc/self/status", "r");
  char line[256];
  long kb = -1;
  while (f && fgets(line, sizeof line, f))
    if (strncmp(line, "VmRSS:", 6) == 0) kb = strtol(line + 6, NULL, 10);
  if (f) fclose(f);
  return kb;
}

/* field k of a CSV line (commas inside double quotes are part of a field) into out */
static int csv_field(const char *line, int k, char *out, size_t size) {
  int f = 0, quoted = 0;
  size_t n = 0;
  for (const char *c = line; *c && *c != '\n' && *c != '\r'; c++) {
    if (*c == '"') quoted = !quoted;
    else if (*c == ',' && !quoted) {
      if (f++ == k) break;
    } else if (f == k && n + 1 < size) out[n++] = *c;
  }
  out[n] = '\0';
  return f >= k ? 0 : -1;
}

/* the last n designs of a CSV, into x (n x nvar); returns how many were read, -1 on error */
static long read_designs(const char *path, const OptimProblem *p, long n, double *x) {
  FILE *f = fopen(path, "r");
  if (!f) {
    fprintf(stderr, "bench_rover_eval: %s: cannot open\n", path);
    return -1;
  }
  static char line[1 << 16];
  char cell[256];
  int col[64];
  if (!fgets(line, sizeof line, f) || p->nvar > 64) {
    fclose(f);
    return -1;
  }
  for (int v = 0; v < p->nvar; v++) {
    col[v] = -1;
    for (int k = 0; k < 256 && col[v] < 0 && csv_field(line, k, cell, sizeof cell) == 0; k++)
      if (strcmp(cell, p->vars[v].name) == 0) col[v] = k;
    if (col[v] < 0) {
      fprintf(stderr, "bench_rover_eval: %s: no column \"%s\"\n", path, p->vars[v].name);
      fclose(f);
      return -1;
    }
  }
  long rows = 0;
  while (fgets(line, sizeof line, f)) {
    double *row = x + (size_t)(rows % n) * (size_t)p->nvar; /* a ring: the last n remain */
    for (int v = 0; v < p->nvar; v++) {
      char *end;
      csv_field(line, col[v], cell, sizeof cell);
      row[v] = strtod(cell, &end);
      if (end == cell) {
        fprintf(stderr, "bench_rover_eval: %s: row %ld, %s: \"%s\" is not a number\n", path,
                rows + 1, p->vars[v].name, cell);
        fclose(f);
        return -1;
      }
    }
    rows++;
  }
  fclose(f);
  if (rows > n) { /* the ring's oldest entry first */
    double *tmp = malloc(sizeof(double) * (size_t)(n * p->nvar));
    long start = rows % n;
    for (long i = 0; i < n; i++)
      memcpy(tmp + i * p->nvar, x + ((start + i) % n) * p->nvar, sizeof(double) * (size_t)p->nvar);
    memcpy(x, tmp, sizeof(double) * (size_t)(n * p->nvar));
    free(tmp);
  }
  return rows < n ? rows : n;
}

int main(int argc, char **argv) {
  const char *path = argc > 1 ? argv[1] : ROVERLAB_SOURCE_DIR "/tests/optim/rover/tiny.json";
  long n = argc > 2 ? strtol(argv[2], NULL, 10) : 1000;
  const char *assets = argc > 3 ? argv[3] : ROVERLAB_SOURCE_DIR "/assets";
  char err[4096];
  OptimProblem *p = optim_problem_load(path, err, sizeof err);
  OptimEvaluator ev;
  if (!p || optim_rover_evaluator(p, assets, ROVERLAB_PLUGINS_BUILD, &ev, err, sizeof err)) {
    fprintf(stderr, "bench_rover_eval: %s\n", err);
    return 2;
  }
  if (ev.worker_init(ev.ctx)) return 1;
  double *designs = NULL;
  if (argc > 4) {
    designs = malloc(sizeof(double) * (size_t)(n * p->nvar));
    n = read_designs(argv[4], p, n, designs);
    if (n <= 0) return 2;
  }
  double *x = malloc(sizeof(double) * (size_t)p->nvar), *fg = malloc(sizeof(double) * (size_t)(p->nobj + p->ncon + 1));
  char outcome[OPTIM_OUTCOME_MAX], *detail = malloc(OPTIM_DETAIL_MAX);
  long rss_warm = 0, failed = 0;
  double t0 = now_s(), t_warm = t0;
  unsigned s = 12345;
  for (long i = 0; i < n; i++) {
    for (int v = 0; v < p->nvar; v++) {
      s = s * 1103515245u + 12345u;
      x[v] = designs ? designs[i * p->nvar + v]
                     : p->vars[v].min + (p->vars[v].max - p->vars[v].min) * ((s >> 8) & 0xffff) / 65535.0;
    }
    failed += ev.evaluate(ev.ctx, x, fg, fg + p->nobj, outcome, sizeof outcome, detail, OPTIM_DETAIL_MAX) != 0;
    if (i + 1 == n / 10) rss_warm = rss_kb(), t_warm = now_s();
    if ((i + 1) % (n / 10 > 0 ? n / 10 : 1) == 0)
      printf("%ld evaluations: RSS %ld kB\n", i + 1, rss_kb());
  }
  double t1 = now_s();
  printf("%s: %ld evaluations of %s (%ld failed) in %.1f s: %.1f ms each, %.2f evaluations/s in one "
         "process; RSS %ld kB after %ld, %ld kB after %ld (%+ld kB) over %.1f s\n",
         p->name, n, designs ? argv[4] : "random designs", failed, t1 - t0, 1e3 * (t1 - t0) / n, n / (t1 - t0), rss_warm, n / 10,
         rss_kb(), n, rss_kb() - rss_warm, t1 - t_warm);
  optim_rover_evaluator_free(&ev);
  optim_problem_free(p);
  free(x);
  free(fg);
  free(detail);
  free(designs);
  return 0;
}
