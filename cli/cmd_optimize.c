/* cmd_optimize.c - roverlab optimize: the genetic design search of a problem file. */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "common.h"
#include "optim.h"
#include "plot.h"
#include "sim.h"

void usage_optimize(FILE *f) {
  fputs("usage: roverlab optimize PROBLEM [options]\n\n"
        "Searches the design space of PROBLEM (a name in assets/problems or a path) and writes\n"
        "DIR/pareto.csv, DIR/evaluations.csv, DIR/history.csv, DIR/search.json and\n"
        "DIR/checkpoint.json, and its figures in DIR/plots/ (front, parallel coordinates,\n"
        "hypervolume); a progress line per generation goes to stderr. A rover problem runs\n"
        "its rover in each of its cases per design (see the README's problem files).\n\n"
        "options:\n"
        "  --out DIR          output folder (default: runs/PROBLEM)\n"
        "  --seed S           random seed (overrides the problem's algorithm.seed)\n"
        "  --evaluations N    evaluation budget (overrides algorithm.evaluations)\n"
        "  --jobs N           worker processes (default: the number of cores)\n"
        "  --resume           continue the interrupted search in DIR from its checkpoint\n"
        "  --seed-map F       seed the first population from map F (a map.csv of roverlab map;\n"
        "                     overrides the problem's seed.map)\n"
        "  --assets DIR       assets folder (default: $ROVERLAB_ASSETS or the built-in one)\n"
        "  --quiet            print only errors\n\n"
        "exit codes: 0 success, 1 failed run, 2 bad usage or bad input.\n",
        f);
}

static void print_progress(void *user, const OptimProgress *p) {
  (void)user;
  char hv[32] = "-";
  if (!isnan(p->hypervolume)) snprintf(hv, sizeof hv, "%.6g", p->hypervolume);
  if (p->resumed) {
    fprintf(stderr, "roverlab optimize: resumed at generation %d: %ld/%ld evaluations, feasible "
            "%.1f%%, hypervolume %s, front %d\n", p->generation, p->evaluations, p->budget,
            100 * p->feasible_fraction, hv, p->front_size);
    return;
  }
  fprintf(stderr, "roverlab optimize: generation %d: %ld/%ld evaluations, feasible %.1f%%, "
          "hypervolume %s, front %d, %.4g evaluations/s, ETA %.0f s\n", p->generation,
          p->evaluations, p->budget, 100 * p->feasible_fraction, hv, p->front_size,
          p->evals_per_s, p->eta_s);
}

static int optimize(int argc, char **argv, int rank, int size);

int cmd_optimize(int argc, char **argv) {
  int rank = 0, size = 1;
#ifdef ROVERLAB_HAVE_MPI
  /* under mpirun: rank 0 searches, the other ranks evaluate */
  int r = optim_mpi_init(&argc, &argv, &rank, &size);
  if (r < 0) {
    fprintf(stderr, "roverlab optimize: cannot initialise MPI\n");
    return 1;
  }
  int rc = optimize(argc, argv, rank, size);
  /* a worker rank that stopped at bad input still waits to be released */
  if (r > 0 && rank > 0 && rc) optim_mpi_serve(NULL, 0);
  if (r > 0) optim_mpi_finish(rank, size);
  return rc;
#else
  return optimize(argc, argv, rank, size);
#endif
}

static int optimize(int argc, char **argv, int rank, int size) {
  const char *problem = NULL, *out = NULL, *assets_flag = NULL, *seed_map = NULL;
  double seed = -1, evals = -1, jobs = -1;
  int resume = 0, quiet = 0;
  const CliFlag flags[] = {{"--out", CLI_FLAG_TEXT, 0, 0, &out},
                           {"--assets", CLI_FLAG_TEXT, 0, 0, &assets_flag},
                           {"--seed-map", CLI_FLAG_TEXT, 0, 0, &seed_map},
                           {"--seed", CLI_FLAG_WHOLE, 0, 9007199254740992.0, &seed},
                           {"--evaluations", CLI_FLAG_WHOLE, 1, 1e9, &evals},
                           {"--jobs", CLI_FLAG_WHOLE, 1, 1024, &jobs},
                           {"--resume", CLI_FLAG_SWITCH, 0, 0, &resume},
                           {"--quiet", CLI_FLAG_SWITCH, 0, 0, &quiet}};
  int pr = cli_parse_problem_flags("optimize", argc, argv, flags,
                                   (int)(sizeof flags / sizeof flags[0]), usage_optimize, &problem);
  if (pr) return pr > 0 ? 0 : EXIT_BAD_INPUT;
  if (rank > 0) quiet = 1;
  if (!problem) {
    fprintf(stderr, "roverlab optimize: no problem: expected a name in assets/problems or a path "
            "(see roverlab optimize --help)\n");
    return EXIT_BAD_INPUT;
  }
  const char *assets = cli_assets_dir(assets_flag);
  char ppath[1024], err[2048];
  if (sim_path_resolve(problem, NULL, assets, "problems", ppath, sizeof ppath) < 0) {
    fprintf(stderr, "roverlab optimize: unknown problem \"%s\": expected a file in %s/problems or "
            "a path to a problem file\n", problem, assets);
    return EXIT_BAD_INPUT;
  }
  OptimProblem *p = optim_problem_load(ppath, err, sizeof err);
  if (!p) {
    fprintf(stderr, "roverlab optimize: %s\n", err);
    return EXIT_BAD_INPUT;
  }
  if (seed >= 0) p->alg.seed = (uint64_t)seed;
  if (evals > 0) {
    if (evals < p->alg.population) {
      fprintf(stderr, "roverlab optimize: --evaluations %.0f: expected at least the population "
              "(%d)\n", evals, p->alg.population);
      optim_problem_free(p);
      return EXIT_BAD_INPUT;
    }
    p->alg.evaluations = (long)evals;
  }
  if ((seed_map || p->seed_map[0]) && optim_seed_load(p, seed_map, err, sizeof err)) {
    if (rank == 0) fprintf(stderr, "roverlab optimize: %s\n", err);
    optim_problem_free(p);
    return EXIT_BAD_INPUT;
  }
  OptimEvaluator ev;
  int have_ev = 0, rover_ev = 0;
  if (p->benchmark[0]) {
    have_ev = optim_benchmark_evaluator(p, &ev) == 0;
  } else if (optim_rover_evaluator(p, assets, cli_plugin_builtin(), &ev, err, sizeof err) == 0) {
    have_ev = rover_ev = 1;
  } else if (rank == 0) {
    fprintf(stderr, "roverlab optimize: %s\n", err);
    optim_problem_free(p);
    return EXIT_BAD_INPUT;
  }
#ifdef ROVERLAB_HAVE_MPI
  if (rank > 0) {
    /* a worker rank: evaluate until rank 0 is done */
    int served = optim_mpi_serve(have_ev ? &ev : NULL, p->alg.time_limit_s);
    if (rover_ev) optim_rover_evaluator_free(&ev);
    optim_problem_free(p);
    return served ? 1 : 0;
  }
#endif
  char outdir[1024];
  if (out) snprintf(outdir, sizeof outdir, "%s", out);
  else snprintf(outdir, sizeof outdir, "runs/%s", p->name);
  if (jobs < 0) {
    long nc = sysconf(_SC_NPROCESSORS_ONLN);
    jobs = nc > 0 ? (double)nc : 1;
  }
  OptimRunOptions opt = optim_run_options_default();
  opt.out_dir = outdir;
  opt.jobs = (int)jobs;
  opt.resume = resume;
  opt.mpi_size = size;
  if (!quiet) opt.progress = print_progress;
  OptimRunSummary sum;
  int rc = optim_run(p, &ev, &opt, &sum, err, sizeof err);
  if (rc) {
    fprintf(stderr, "roverlab optimize: %s\n", err);
  } else if (!quiet) {
    printf("%s: %ld evaluations in %d generations (%ld failed), %d designs on the front, "
           "hypervolume %.6g\n", p->name, sum.evaluations, sum.generations, sum.failed,
           sum.front_size, sum.hypervolume);
    printf("  %s/pareto.csv, evaluations.csv, history.csv, search.json\n", outdir);
  }
  if (rc == 0) {
    /* the figures of the search */
    if (plot_optim_dir(outdir, err, sizeof err)) {
      fprintf(stderr, "roverlab optimize: plots: %s\n", err);
      rc = EXIT_OUTPUT;
    } else if (!quiet) {
      printf("  %s/plots/front.png, parallel.png, hypervolume.png\n", outdir);
    }
  }
  if (rover_ev) optim_rover_evaluator_free(&ev);
  optim_problem_free(p);
  return rc;
}
