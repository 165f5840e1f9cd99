/* cmd_map.c - roverlab map: the feasible-region map of a problem over a grid of its
 * variables. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "common.h"
#include "optim.h"
#include "plot.h"
#include "sim.h"

void usage_map(FILE *f) {
  fputs("usage: roverlab map PROBLEM [options]\n\n"
        "Evaluates PROBLEM (a name in assets/problems or a path) on the grid its \"map\" member\n"
        "names ({\"variables\": [...], \"points\": n}; the other variables at the middle of\n"
        "their range) and writes DIR/map.csv (a column per mapped variable, per objective and\n"
        "per constraint, then feasible and on_front: the non-dominated feasible set S),\n"
        "DIR/search.json and DIR/plots/map.png.\n\n"
        "options:\n"
        "  --out DIR          output folder (default: runs/PROBLEM_map)\n"
        "  --points N         points per mapped variable (overrides map.points)\n"
        "  --jobs N           worker processes (default: the number of cores)\n"
        "  --assets DIR       assets folder (default: $ROVERLAB_ASSETS or the built-in one)\n"
        "  --quiet            print only errors\n\n"
        "exit codes: 0 success, 1 failed run, 2 bad usage or bad input.\n",
        f);
}

typedef struct MapProgress {
  double start, next;
} MapProgress;

static double wall_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void print_progress(void *user, long done, long total) {
  MapProgress *mp = user;
  double t = wall_s();
  if (done < total && t < mp->next) return;
  mp->next = t + 10;
  double el = t - mp->start, rate = el > 0 ? done / el : 0;
  fprintf(stderr, "roverlab map: %ld/%ld points, %.3g evaluations/s, ETA %.0f s\n", done, total,
          rate, rate > 0 ? (total - done) / rate : 0);
}

int cmd_map(int argc, char **argv) {
  const char *problem = NULL, *out = NULL, *assets_flag = NULL;
  double jobs = -1, points = -1;
  int quiet = 0;
  const CliFlag flags[] = {{"--out", CLI_FLAG_TEXT, 0, 0, &out},
                           {"--assets", CLI_FLAG_TEXT, 0, 0, &assets_flag},
                           {"--jobs", CLI_FLAG_WHOLE, 1, 1024, &jobs},
                           {"--points", CLI_FLAG_WHOLE, 2, 1000, &points},
                           {"--quiet", CLI_FLAG_SWITCH, 0, 0, &quiet}};
  int pr = cli_parse_problem_flags("map", argc, argv, flags, (int)(sizeof flags / sizeof flags[0]),
                                   usage_map, &problem);
  if (pr) return pr > 0 ? 0 : EXIT_BAD_INPUT;
  if (!problem) {
    fprintf(stderr, "roverlab map: no problem: expected a name in assets/problems or a path (see "
            "roverlab map --help)\n");
    return EXIT_BAD_INPUT;
  }
  const char *assets = cli_assets_dir(assets_flag);
  char ppath[1024], err[4096];
  if (sim_path_resolve(problem, NULL, assets, "problems", ppath, sizeof ppath) < 0) {
    fprintf(stderr, "roverlab map: unknown problem \"%s\": expected a file in %s/problems or a "
            "path to a problem file\n", problem, assets);
    return EXIT_BAD_INPUT;
  }
  OptimProblem *p = optim_problem_load(ppath, err, sizeof err);
  if (!p) {
    fprintf(stderr, "roverlab map: %s\n", err);
    return EXIT_BAD_INPUT;
  }
  if (p->nmap < 2) {
    fprintf(stderr, "roverlab map: %s: $.map: missing: expected {\"variables\": [two or more of "
            "the problem's variables], \"points\": n}\n", p->file);
    optim_problem_free(p);
    return EXIT_BAD_INPUT;
  }
  if (points > 0)
    for (int t = 0; t < p->nmap; t++) {
      const OptimVariable *v = &p->vars[p->map_var[t]];
      int np = (int)points;
      if (v->type == OPTIM_CHOICE) np = v->nvalues;
      else if (v->type == OPTIM_INTEGER && np > v->max - v->min + 1) np = (int)(v->max - v->min + 1);
      p->map_points[t] = np;
    }
  OptimEvaluator ev;
  int rover_ev = 0, rc;
  if (p->benchmark[0]) {
    rc = optim_benchmark_evaluator(p, &ev);
  } else {
    rc = optim_rover_evaluator(p, assets, cli_plugin_builtin(), &ev, err, sizeof err);
    rover_ev = rc == 0;
  }
  if (rc) {
    fprintf(stderr, "roverlab map: %s\n", err);
    optim_problem_free(p);
    return EXIT_BAD_INPUT;
  }
  char outdir[1024];
  if (out) snprintf(outdir, sizeof outdir, "%s", out);
  else snprintf(outdir, sizeof outdir, "runs/%s_map", p->name);
  if (jobs < 0) {
    long nc = sysconf(_SC_NPROCESSORS_ONLN);
    jobs = nc > 0 ? (double)nc : 1;
  }
  MapProgress mp = {wall_s(), wall_s() + 10};
  OptimMapOptions opt = {outdir, (int)jobs, quiet ? NULL : print_progress, &mp};
  OptimMapSummary sum;
  rc = optim_map(p, &ev, &opt, &sum, err, sizeof err);
  if (rc) {
    fprintf(stderr, "roverlab map: %s\n", err);
  } else {
    if (!quiet)
      printf("%s: %ld points in %.1f s (%.3g evaluations/s), %ld feasible, %ld in S, %ld failed\n"
             "  %s/map.csv, search.json\n", p->name, sum.points, sum.elapsed_s,
             sum.elapsed_s > 0 ? sum.points / sum.elapsed_s : 0, sum.feasible, sum.on_front,
             sum.failed, outdir);
    if (plot_optim_dir(outdir, err, sizeof err)) {
      fprintf(stderr, "roverlab map: plots: %s\n", err);
      rc = EXIT_OUTPUT;
    } else if (!quiet) {
      printf("  %s/plots/map.png\n", outdir);
    }
  }
  if (rover_ev) optim_rover_evaluator_free(&ev);
  optim_problem_free(p);
  return rc;
}
