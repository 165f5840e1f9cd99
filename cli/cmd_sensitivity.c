/* cmd_sensitivity.c - roverlab sensitivity: the local sensitivity of a design's objectives to
 * its variables, the design read from a row of a pareto.csv or evaluations.csv. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "common.h"
#include "optim.h"
#include "sim.h"

void usage_sensitivity(FILE *f) {
  fputs("usage: roverlab sensitivity PROBLEM --design FILE:ROW --out F.csv [options]\n\n"
        "The sensitivity of each objective of PROBLEM (a name in assets/problems or a path) to\n"
        "each design variable at one design: the variable columns of data row ROW (from 1) of\n"
        "FILE, a pareto.csv or evaluations.csv of the problem; and to each scenario parameter\n"
        "the problem lists in \"scenario_parameters\", one variable param@case per case that\n"
        "has it, at the case's value. A Latin hypercube of designs\n"
        "within +-STEP of each variable's range around it (within the bounds) is evaluated,\n"
        "and each objective fitted by least squares as f0 + sum g_i (x_i - x0_i). F.csv has a\n"
        "row per objective and variable: objective, variable, gradient (g_i), elasticity\n"
        "(g_i x0_i / f0), range_effect (g_i range_i / |f0|), r2 (of the objective's fit),\n"
        "samples (in the fit), failed (left out).\n\n"
        "options:\n"
        "  --design FILE:ROW  the design (required)\n"
        "  --out F.csv        the output file (required)\n"
        "  --samples N        designs in the sample, the design itself included (default:\n"
        "                     2 x variables + 1; at least variables + 1)\n"
        "  --step REL         half-width of the sample window per variable, relative to its\n"
        "                     range (default 0.05)\n"
        "  --seed S           seed of the sample (default: the problem's algorithm.seed)\n"
        "  --jobs N           worker processes (default: the number of cores)\n"
        "  --assets DIR       assets folder (default: $ROVERLAB_ASSETS or the built-in one)\n"
        "  --quiet            print only errors\n\n"
        "exit codes: 0 success, 1 failed run or output error, 2 bad usage or bad input.\n",
        f);
}

/* ---- the design from a CSV row ----------------------------------------------------------- */

/* the next field of a CSV record starting at *pos into buf; sets *eol at the record's end.
 * Returns 0, or -1 at the end of the text. */
static int csv_field(const char *t, size_t len, size_t *pos, char *buf, size_t size, int *eol) {
  size_t i = *pos, o = 0;
  if (i >= len) return -1;
  int quoted = t[i] == '"';
  if (quoted) i++;
  for (; i < len; i++) {
    char c = t[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < len && t[i + 1] == '"') i++;
        else {
          quoted = 0;
          continue;
        }
      }
    } else if (c == ',' || c == '\n' || c == '\r') {
      break;
    }
    if (o + 1 < size) buf[o++] = t[i];
  }
  buf[o] = 0;
  *eol = 1;
  if (i < len && t[i] == ',') {
    *eol = 0;
    i++;
  } else {
    if (i < len && t[i] == '\r') i++;
    if (i < len && t[i] == '\n') i++;
  }
  *pos = i;
  return 0;
}

/* skips one record; -1 at the end of the text */
static int csv_skip(const char *t, size_t len, size_t *pos) {
  char dummy[8];
  int eol = 0;
  if (*pos >= len) return -1;
  while (!eol)
    if (csv_field(t, len, pos, dummy, sizeof dummy, &eol)) break;
  return 0;
}

/* reads the design of data row `row` of `file` into x (nvar values). 0, or prints the error
 * and returns EXIT_BAD_INPUT. */
static int read_design(const OptimProblem *p, const char *file, long row, double *x) {
  FILE *f = fopen(file, "rb");
  if (!f) {
    fprintf(stderr, "roverlab sensitivity: --design %s: cannot open the file: expected a "
            "pareto.csv or evaluations.csv\n", file);
    return EXIT_BAD_INPUT;
  }
  char *t = NULL;
  size_t len = 0, cap = 0;
  for (;;) {
    if (len + 65536 > cap) {
      cap = cap ? 2 * cap : 65536 * 2;
      char *nt = realloc(t, cap);
      if (!nt) {
        free(t);
        fclose(f);
        fprintf(stderr, "roverlab sensitivity: %s: out of memory\n", file);
        return EXIT_BAD_INPUT;
      }
      t = nt;
    }
    size_t got = fread(t + len, 1, cap - len, f);
    len += got;
    if (got == 0) break;
  }
  fclose(f);
  int rc = EXIT_BAD_INPUT;
  int nvar = p->nvar;
  int *colof = malloc(sizeof(int) * (size_t)nvar);
  char field[1024];
  size_t pos = 0;
  int eol = 0, ncol = 0;
  if (!colof) goto done;
  for (int v = 0; v < nvar; v++) colof[v] = -1;
  /* the header: which column holds each variable */
  while (!eol && csv_field(t, len, &pos, field, sizeof field, &eol) == 0) {
    for (int v = 0; v < nvar; v++)
      if (colof[v] < 0 && strcmp(field, p->vars[v].name) == 0) colof[v] = ncol;
    ncol++;
  }
  for (int v = 0; v < nvar; v++)
    if (colof[v] < 0) {
      fprintf(stderr, "roverlab sensitivity: %s: no column \"%s\": expected a pareto.csv or "
              "evaluations.csv of problem %s (a column per variable)\n", file, p->vars[v].name,
              p->name);
      goto done;
    }
  /* the row */
  long r = 1;
  while (r < row && csv_skip(t, len, &pos) == 0) r++;
  if (pos >= len) {
    long rows = r - 1;
    while (csv_skip(t, len, &pos) == 0) rows++;
    if (rows == 0)
      fprintf(stderr, "roverlab sensitivity: %s: row %ld: the file has no data rows\n", file, row);
    else
      fprintf(stderr, "roverlab sensitivity: %s: row %ld: out of range: expected a row from 1 "
              "to %ld\n", file, row, rows);
    goto done;
  }
  char **cells = calloc((size_t)ncol, sizeof *cells);
  if (!cells) goto done;
  eol = 0;
  for (int c = 0; !eol && csv_field(t, len, &pos, field, sizeof field, &eol) == 0; c++)
    if (c < ncol) {
      size_t l = strlen(field) + 1;
      cells[c] = malloc(l);
      if (cells[c]) memcpy(cells[c], field, l);
    }
  int ok = 1;
  for (int v = 0; v < nvar && ok; v++) {
    const OptimVariable *var = &p->vars[v];
    const char *cell = cells[colof[v]];
    if (!cell || !cell[0]) {
      fprintf(stderr, "roverlab sensitivity: %s: row %ld, column \"%s\": missing value: "
              "expected the variable's value\n", file, row, var->name);
      ok = 0;
      break;
    }
    if (var->type == OPTIM_CHOICE) {
      int k = -1;
      for (int i = 0; i < var->nvalues && k < 0; i++)
        if (strcmp(cell, var->values[i]) == 0) k = i;
      if (k < 0) {
        fprintf(stderr, "roverlab sensitivity: %s: row %ld, column \"%s\": value \"%s\": "
                "expected one of the choice's values\n", file, row, var->name, cell);
        ok = 0;
      }
      x[v] = k;
      continue;
    }
    char *end = NULL;
    double xv = strtod(cell, &end);
    int whole = var->type == OPTIM_INTEGER;
    if (end == cell || *end || !isfinite(xv) || xv < var->min || xv > var->max ||
        (whole && xv != floor(xv))) {
      fprintf(stderr, "roverlab sensitivity: %s: row %ld, column \"%s\": value \"%s\": expected "
              "%s from %.17g to %.17g\n", file, row, var->name, cell,
              whole ? "a whole number" : "a number", var->min, var->max);
      ok = 0;
    }
    x[v] = xv;
  }
  for (int c = 0; c < ncol; c++) free(cells[c]);
  free(cells);
  if (ok) rc = 0;
done:
  free(colof);
  free(t);
  return rc;
}

static void on_progress(void *user, long done, long total) {
  (void)total;
  cli_progress_update(user, (double)done);
}

int cmd_sensitivity(int argc, char **argv) {
  const char *problem = NULL, *out = NULL, *design = NULL, *assets_flag = NULL, *step_text = NULL;
  double jobs = -1, samples = 0, seed = -1, step = 0.05;
  int quiet = 0;
  const CliFlag flags[] = {{"--out", CLI_FLAG_TEXT, 0, 0, &out},
                           {"--assets", CLI_FLAG_TEXT, 0, 0, &assets_flag},
                           {"--design", CLI_FLAG_TEXT, 0, 0, &design},
                           {"--jobs", CLI_FLAG_WHOLE, 1, 1024, &jobs},
                           {"--samples", CLI_FLAG_WHOLE, 2, 100000, &samples},
                           {"--seed", CLI_FLAG_WHOLE, 0, 9007199254740992.0, &seed},
                           {"--step", CLI_FLAG_TEXT, 0, 0, &step_text},
                           {"--quiet", CLI_FLAG_SWITCH, 0, 0, &quiet}};
  int pr = cli_parse_problem_flags("sensitivity", argc, argv, flags,
                                   (int)(sizeof flags / sizeof flags[0]), usage_sensitivity, &problem);
  if (pr) return pr > 0 ? 0 : EXIT_BAD_INPUT;
  if (step_text) {
    char *end = NULL;
    step = strtod(step_text, &end);
    if (end == step_text || *end || !(step > 0 && step <= 1)) {
      fprintf(stderr, "roverlab sensitivity: --step \"%s\": expected a number above 0 and at "
              "most 1 (a fraction of each variable's range)\n", step_text);
      return EXIT_BAD_INPUT;
    }
  }
  if (!problem) {
    fprintf(stderr, "roverlab sensitivity: no problem: expected a name in assets/problems or a "
            "path (see roverlab sensitivity --help)\n");
    return EXIT_BAD_INPUT;
  }
  if (!design || !out) {
    fprintf(stderr, "roverlab sensitivity: %s: expected --design FILE:ROW and --out F.csv\n",
            !design ? "no --design" : "no --out");
    return EXIT_BAD_INPUT;
  }
  /* FILE:ROW, split at the last colon */
  char dfile[1024];
  long row = 0;
  const char *colon = strrchr(design, ':');
  {
    char *end = NULL;
    double rv = colon ? strtod(colon + 1, &end) : 0;
    if (!colon || colon == design || end == colon + 1 || *end || rv != floor(rv) || rv < 1 ||
        rv > 1e12 || (size_t)(colon - design) >= sizeof dfile) {
      fprintf(stderr, "roverlab sensitivity: --design \"%s\": expected FILE:ROW, a pareto.csv or "
              "evaluations.csv and a data row from 1\n", design);
      return EXIT_BAD_INPUT;
    }
    row = (long)rv;
    memcpy(dfile, design, (size_t)(colon - design));
    dfile[colon - design] = 0;
  }
  const char *assets = cli_assets_dir(assets_flag);
  char ppath[1024], err[4096];
  if (sim_path_resolve(problem, NULL, assets, "problems", ppath, sizeof ppath) < 0) {
    fprintf(stderr, "roverlab sensitivity: unknown problem \"%s\": expected a file in %s/problems "
            "or a path to a problem file\n", problem, assets);
    return EXIT_BAD_INPUT;
  }
  OptimProblem *p = optim_problem_load(ppath, err, sizeof err);
  if (!p) {
    fprintf(stderr, "roverlab sensitivity: %s\n", err);
    return EXIT_BAD_INPUT;
  }
  double *x0 = malloc(sizeof(double) * (size_t)p->nvar);
  if (!x0 || read_design(p, dfile, row, x0)) {
    free(x0);
    optim_problem_free(p);
    return EXIT_BAD_INPUT;
  }
  /* the problem's scenario parameters join the design's variables, at each case's value */
  if (p->nspar > 0 && !p->benchmark[0]) {
    double *base = NULL;
    int nvar0 = p->nvar;
    int added = optim_rover_scenario_variables(p, assets, cli_plugin_builtin(), &base, err,
                                               sizeof err);
    double *grown = added >= 0 ? realloc(x0, sizeof(double) * (size_t)p->nvar) : NULL;
    if (!grown) {
      fprintf(stderr, "roverlab sensitivity: %s\n", added < 0 ? err : "out of memory");
      free(base);
      free(x0);
      optim_problem_free(p);
      return EXIT_BAD_INPUT;
    }
    x0 = grown;
    memcpy(x0 + nvar0, base, sizeof(double) * (size_t)added);
    free(base);
  }
  if (samples > 0 && samples < p->nvar + 1) {
    fprintf(stderr, "roverlab sensitivity: --samples %.0f: expected at least the number of "
            "variables + 1 (%d%s)\n", samples, p->nvar + 1,
            p->nspar ? ", the scenario parameters counted" : "");
    free(x0);
    optim_problem_free(p);
    return EXIT_BAD_INPUT;
  }
  OptimEvaluator ev;
  int rover_ev = 0, rc;
  if (p->benchmark[0]) {
    rc = optim_benchmark_evaluator(p, &ev);
    if (rc) snprintf(err, sizeof err, "%s: unknown benchmark \"%s\"", p->file, p->benchmark);
  } else {
    rc = optim_rover_evaluator(p, assets, cli_plugin_builtin(), &ev, err, sizeof err);
    rover_ev = rc == 0;
  }
  if (rc) {
    fprintf(stderr, "roverlab sensitivity: %s\n", err);
    free(x0);
    optim_problem_free(p);
    return EXIT_BAD_INPUT;
  }
  if (jobs < 0) {
    long nc = sysconf(_SC_NPROCESSORS_ONLN);
    jobs = nc > 0 ? (double)nc : 1;
  }
  int n = samples > 0 ? (int)samples : 2 * p->nvar + 1;
  CliProgress prog;
  cli_progress_init(&prog, "sensitivity", n, quiet);
  OptimSensitivityOptions opt = {n, step, seed >= 0 ? (uint64_t)seed : p->alg.seed, (int)jobs,
                                 on_progress, &prog};
  OptimSensitivity s;
  struct timespec t0, t1;
  clock_gettime(CLOCK_MONOTONIC, &t0);
  rc = optim_sensitivity(p, &ev, x0, &opt, &s, err, sizeof err);
  clock_gettime(CLOCK_MONOTONIC, &t1);
  cli_progress_end(&prog);
  if (rc) {
    fprintf(stderr, "roverlab sensitivity: %s\n", err);
  } else {
    if (s.failed > 0)
      fprintf(stderr, "roverlab sensitivity: %d of %d sample evaluations failed and are left out "
              "of the fit (the first: %s)\n", s.failed, s.samples, s.failure);
    if (optim_sensitivity_write_csv(p, &s, out, err, sizeof err)) {
      fprintf(stderr, "roverlab sensitivity: %s\n", err);
      rc = EXIT_OUTPUT;
    } else if (!quiet) {
      double el = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
      printf("%s: sensitivity at row %ld of %s: %d samples in %.1f s, %d in the fit, %d failed\n",
             p->name, row, dfile, s.samples, el, s.used, s.failed);
      for (int j = 0; j < p->nobj; j++) {
        int best = -1;
        for (int v = 0; v < p->nvar; v++) {
          double e = s.range_effect[(size_t)j * p->nvar + v];
          if (isfinite(e) &&
              (best < 0 || fabs(e) > fabs(s.range_effect[(size_t)j * p->nvar + best])))
            best = v;
        }
        printf("  %s: R2 %.4g", p->objs[j].name, s.r2[j]);
        if (best >= 0)
          printf(", most sensitive to %s (range effect %.3g)", p->vars[best].name,
                 s.range_effect[(size_t)j * p->nvar + best]);
        putchar('\n');
      }
      printf("  %s\n", out);
    }
    optim_sensitivity_free(&s);
  }
  if (rover_ev) optim_rover_evaluator_free(&ev);
  free(x0);
  optim_problem_free(p);
  return rc;
}
