/* optim.h - the design search: problem files, the evaluator interface, and the run.
 *
 * The optimizer knows designs (vectors of variable values), objectives and constraints; it
 * knows nothing of rovers. A design is judged through an OptimEvaluator, which a benchmark
 * (optim/benchmarks.c) or a simulation of cases provides. */
#ifndef ROVERLAB_OPTIM_H
#define ROVERLAB_OPTIM_H
#include <cJSON.h>
#include <stddef.h>
#include <stdint.h>

#define OPTIM_NAME_MAX 64     /* variable, metric and case names */
#define OPTIM_COLUMN_MAX 128  /* objective and constraint column names */
#define OPTIM_OUTCOME_MAX 32  /* outcome text of one evaluation */
#define OPTIM_DETAIL_MAX 8192 /* detail text of one evaluation, including the NUL */
#define OPTIM_MAP_MAX 6       /* variables a map spans */

/* ---- the evaluator ---------------------------------------------------------------------- */

/* Evaluates design x (nvar values, integer and choice variables hold whole numbers, a choice
 * its index in `values`) into
 *   f[nobj]  the objective values in the metric's own units and sense (the search negates
 *            the ones to be maximised),
 *   g[ncon]  constraint violations, >= 0, 0 when the constraint holds,
 *   outcome  a short word ("completed", "tipped", ...; NUL-terminated, outcome_size bytes),
 *   detail   a free-form text (e.g. per-case metrics as a CSV fragment; detail_size bytes).
 * Returns 0, or non-zero for a failed evaluation: it is recorded with the outcome as its
 * reason and the design counts as infeasible; a failure is never fatal. A NaN in f or g also
 * marks a failed evaluation. Must be a pure function of x: the search repeats no evaluation
 * and its results must not depend on which worker ran them. */
typedef int (*OptimEvaluateFn)(void *ctx, const double *x, double *f, double *g, char *outcome,
                               size_t outcome_size, char *detail, size_t detail_size);

typedef struct OptimEvaluator {
  int nvar, nobj, ncon; /* sizes; must match the problem */
  void *ctx;            /* read-only state shared by every evaluation (copied into workers) */
  OptimEvaluateFn evaluate;
  /* optional: called once in each worker process after it starts (e.g. to reset a library's
   * process-wide state); non-zero makes the worker exit, and the search replaces it */
  int (*worker_init)(void *ctx);
} OptimEvaluator;

/* ---- the problem ------------------------------------------------------------------------ */

typedef enum OptimVarType { OPTIM_CONTINUOUS = 0, OPTIM_INTEGER, OPTIM_CHOICE } OptimVarType;

typedef struct OptimVariable {
  char name[OPTIM_NAME_MAX];
  OptimVarType type;
  double min, max; /* bounds; for a choice 0 and nvalues - 1 */
  int nvalues;     /* choice: the values as their text (a number or a name) */
  char (*values)[OPTIM_NAME_MAX];
  const char *values_key; /* choice: the member that listed them, "choice" or "values" */
  /* k + 1 for a scenario parameter of case k, varied by the sensitivity only
   * (optim_rover_scenario_variables; its name is "param@case"), 0 for a design variable */
  int scenario_case;
  char param[OPTIM_NAME_MAX]; /* that scenario parameter's name */
} OptimVariable;

/* a scenario parameter the sensitivity varies ("scenario_parameters" in the problem file) */
typedef struct OptimScenarioParam {
  char name[OPTIM_NAME_MAX];
  int has_bounds;   /* 0: the scenario file's bounds */
  double min, max;
} OptimScenarioParam;

typedef enum OptimSense { OPTIM_MINIMIZE = 0, OPTIM_MAXIMIZE } OptimSense;
typedef enum OptimAggregate {
  OPTIM_WORST = 0, /* the worst case (largest when minimised, smallest when maximised) */
  OPTIM_MEAN,
  OPTIM_PER_CASE,  /* one objective per case: expanded into one column per case on loading */
  OPTIM_QUANTILE   /* the q-quantile over the cases */
} OptimAggregate;

typedef struct OptimObjective {
  char name[OPTIM_COLUMN_MAX]; /* column name: `name` in the file, else derived from metric */
  char metric[OPTIM_NAME_MAX];
  OptimSense sense;
  OptimAggregate aggregate;
  double q;          /* quantile, in [0, 1] */
  int case_index;    /* per_case: the case this column belongs to, else -1 */
  int has_good_bad;  /* minmax: good and bad values given */
  double good, bad;  /* minmax: criterion (f - good) / (bad - good), 0 good, 1 bad */
} OptimObjective;

typedef enum OptimConstraintKind {
  OPTIM_GE = 0,  /* metric >= value */
  OPTIM_LE,      /* metric <= value */
  OPTIM_OUTCOME  /* the outcome of every case must be `outcome` */
} OptimConstraintKind;

typedef struct OptimConstraint {
  char name[OPTIM_COLUMN_MAX];
  char metric[OPTIM_NAME_MAX];
  OptimConstraintKind kind;
  double value;
  OptimAggregate aggregate; /* worst (every case) or mean */
  char outcome[OPTIM_OUTCOME_MAX];
} OptimConstraint;

typedef struct OptimCase {
  char name[OPTIM_NAME_MAX];
  char scenario[512]; /* a name in assets/scenarios or a path */
  int variant;        /* 0: the scenario as written */
  double duration_s;  /* 0: the scenario's */
  double dt_s;        /* time step [s]; 0: the scenario's */
  double speed_m_s;   /* 0: the scenario's */
  double goal_m;      /* distance that completes a run; 0: the scenario's */
  cJSON *json;        /* the whole case object as written (owned), for the case evaluator */
} OptimCase;

typedef enum OptimMethod { OPTIM_NSGA2 = 0, OPTIM_MINMAX } OptimMethod;
/* how NSGA-II thins the last front that fits only in part, with two objectives */
typedef enum OptimTruncation {
  OPTIM_TRUNCATE_HYPERVOLUME = 0, /* drop the smallest exclusive hypervolume, one at a time */
  OPTIM_TRUNCATE_CROWDING         /* keep the largest crowding distances (Deb 2002) */
} OptimTruncation;

typedef struct OptimAlgorithm {
  OptimMethod method;
  int population;        /* even, >= 4 */
  long evaluations;      /* budget, rounded down to whole generations */
  uint64_t seed;
  double crossover_prob; /* SBX probability per pair (0.9) */
  double eta_c;          /* SBX distribution index (20) */
  double mutation_prob;  /* polynomial mutation per variable (1/nvar) */
  double eta_m;          /* mutation distribution index (20) */
  double time_limit_s;   /* wall-time limit of one evaluation in a worker, 0 = none */
  OptimTruncation truncation; /* two objectives: hypervolume (default) or crowding */
  double alpha;          /* two objectives: the survival ranks by alpha-domination (0.05; 0 =
                          * Pareto dominance), see optim_alpha_values */
  int has_reference;     /* 1: the benchmark's reference point, 2: the file's reference_point */
  double *reference;     /* nobj values in the objectives' units, for the hypervolume */
} OptimAlgorithm;

typedef struct OptimProblem {
  char file[1024];
  char name[OPTIM_NAME_MAX];
  char benchmark[OPTIM_NAME_MAX]; /* "" for a rover problem */
  char rover[512];
  int nvar, nobj, ncon, ncase;
  OptimVariable *vars;
  OptimObjective *objs;
  OptimConstraint *cons;
  OptimCase *cases;
  OptimAlgorithm alg;
  cJSON *rover_json; /* the `rover` member as written (owned; may be NULL) */
  int nspar;         /* "scenario_parameters": for roverlab sensitivity */
  OptimScenarioParam *spar;
  /* the feasible-region map (roverlab map): a grid over nmap variables, map_points[i] values
   * of variable map_var[i] from its min to its max; the others at the middle of their range */
  int nmap;
  int map_var[OPTIM_MAP_MAX];
  int map_points[OPTIM_MAP_MAX];
  /* seeding the first population from a map (optim_seed_load): the problem's "seed" member,
   * its map resolved against the problem file's folder ("" when there is none) */
  char seed_map[1024];
  double seed_share; /* at most this share of the first population comes from the map (0.5) */
  int seed_loaded;   /* 1 once optim_seed_load has read the map */
  int nseed;         /* designs taken from the map, at most share x population */
  double *seed_x;    /* nseed x nvar: a mapped variable's value, NaN for the others */
} OptimProblem;

/* loads and validates a problem file. NULL with err filled: "<file>: <JSON path>: value ...:
 * expected ...". The result is owned by the caller (optim_problem_free). */
OptimProblem *optim_problem_load(const char *path, char *err, size_t err_size);
/* the same from text in memory (`name` stands for the file in messages) */
OptimProblem *optim_problem_parse(const char *name, const char *text, size_t len, char *err,
                                  size_t err_size);
void optim_problem_free(OptimProblem *p);

/* the text of a variable's value for files: the choice's value, else the number (%.17g) */
void optim_variable_text(const OptimVariable *v, double x, char *buf, size_t size);

/* ---- benchmarks ------------------------------------------------------------------------- */

/* the evaluator of a benchmark problem ("zdt1", "zdt2", "zdt3", "dtlz2", "tnk"), sized as the
 * problem says; 0, or -1 when the name is unknown */
int optim_benchmark_evaluator(const OptimProblem *p, OptimEvaluator *ev);
/* NULL-terminated list of the benchmark names */
const char *const *optim_benchmark_names(void);

/* ---- rover problems --------------------------------------------------------------------- */

/* the evaluator of a rover problem (a "rover" and "cases"): checks the problem against them
 * first (each variable a parameter of the rover with bounds within the parameter's, each
 * metric known, each case loading with the baseline rover as roverlab sim would), with
 * messages naming the problem file, the JSON path, the value and what was expected. A design
 * is the rover built with the variables' values as parameter overrides, run in every case
 * (metrics only); objectives and constraints aggregate the cases' metrics. Names in the
 * problem are looked up in assets_dir; soil models in $ROVERLAB_PLUGIN_PATH, then
 * plugin_builtin. The evaluator keeps pointers into p: p must outlive it. 0, or -1 with err. */
int optim_rover_evaluator(const OptimProblem *p, const char *assets_dir,
                          const char *plugin_builtin, OptimEvaluator *ev, char *err,
                          size_t err_size);
void optim_rover_evaluator_free(OptimEvaluator *ev);
/* appends to p's variables its "scenario_parameters" (p->spar), for the sensitivity: one
 * continuous variable "param@case" per case whose scenario has the parameter, its bounds the
 * problem file's or else the scenario file's, its value in the case (the case's "set", else
 * the scenario file's) into *base (malloc'd, one per added variable). The rover evaluator then
 * runs each case with its variables' values as scenario overrides (the case loaded again for
 * each evaluation). Returns the number added, or -1 with err (the problem file, the JSON path,
 * the value and what was expected). Call before optim_rover_evaluator. */
int optim_rover_scenario_variables(OptimProblem *p, const char *assets_dir,
                                   const char *plugin_builtin, double **base, char *err,
                                   size_t err_size);

/* ---- the feasible-region map ----------------------------------------------------------- */

typedef struct OptimMapOptions {
  const char *out_dir; /* folder for map.csv and search.json (created) */
  int jobs;            /* worker processes; 0 evaluates in this process */
  /* called as results arrive (may be NULL) */
  void (*progress)(void *user, long done, long total);
  void *user;
} OptimMapOptions;

typedef struct OptimMapSummary {
  long points, feasible, on_front, failed;
  double elapsed_s;
} OptimMapSummary;

/* evaluates the grid of p's map (p->nmap variables; the others at the middle of their range)
 * with ev through the worker pool and writes out_dir/map.csv: a column per mapped variable,
 * per objective and per constraint (violation, 0 when it holds), then feasible (0/1) and
 * on_front (0/1: the feasible designs no other feasible one dominates, the contour S); a
 * failed evaluation leaves its objective cells empty. Also out_dir/search.json (variables and
 * objectives, for the plots). Returns 0, 1 when the run failed (output, workers), 2 on bad
 * input (a problem without a map); err holds the message. */
int optim_map(const OptimProblem *p, const OptimEvaluator *ev, const OptimMapOptions *opt,
              OptimMapSummary *summary, char *err, size_t err_size);

/* reads the map that seeds p's first population: map_path (NULL: p->seed_map) is a map.csv
 * as roverlab map writes it, a column per mapped variable (each a variable of p) before the
 * objective columns (p's, by name), then feasible and, optionally, on_front. The designs
 * taken are its feasible points with on_front 1 (when none is marked, the feasible points
 * ranked by non-dominated sorting of p's objectives, front after front), at most
 * max(1, floor(share x population)), spread along the first objective when there are more.
 * Each value is checked against its variable's bounds. 0, or -1 with err naming the file,
 * the line and column, the value and what was expected. */
int optim_seed_load(OptimProblem *p, const char *map_path, char *err, size_t err_size);

/* ---- local sensitivity ------------------------------------------------------------------ */

typedef struct OptimSensitivityOptions {
  int samples;  /* designs in the local sample; 0: 2 nvar + 1 (at least nvar + 1 is needed) */
  double step;  /* half-width of the sample window, relative to each variable's range; 0: 0.05 */
  uint64_t seed;
  int jobs;     /* worker processes; 0 evaluates in this process */
  void (*progress)(void *user, long done, long total); /* may be NULL */
  void *user;
} OptimSensitivityOptions;

/* the result of optim_sensitivity (owned; optim_sensitivity_free). Row-major [j * nvar + i]
 * for objective j and variable i; NaN where a value does not exist: a choice variable (never
 * varied), a variable the sample did not vary, an elasticity where f0 is 0, an R² where the
 * objective did not vary. */
typedef struct OptimSensitivity {
  int nvar, nobj;
  int samples;          /* designs evaluated (the design itself first) */
  int used, failed;     /* in the fit; left out because their evaluation failed */
  double *x0;           /* nvar: the design */
  double *f0;           /* nobj: the fit's value at the design */
  double *gradient;     /* nobj * nvar: g_i, objective units per variable unit */
  double *elasticity;   /* g_i x0_i / f0 */
  double *range_effect; /* g_i (max_i - min_i) / |f0| */
  double *r2;           /* nobj: coefficient of determination of each objective's fit */
  int *varied;          /* nvar: 1 when the variable is in the fit */
  char failure[256];    /* the first failed sample's outcome and reason, "" when none failed */
} OptimSensitivity;

/* the sensitivity of each objective to each variable at design x0 (nvar values within the
 * bounds): opt->samples designs, x0 itself first, then offsets in the window x0 ± step·range
 * of every continuous and integer variable (cut at the bounds; integers rounded, their
 * half-width at least 1; choices held at x0): mirrored pairs x0 ± d of a Latin hypercube, as
 * many as leave nvar independent directions (all of them from 2 nvar + 1 samples), then a
 * Latin hypercube of the rest. They are evaluated with ev through the worker pool, and every
 * objective fitted over the successful evaluations by least squares (LAPACK dgels) as
 * f ≈ f0 + Σ g_i (x_i − x0_i); with all pairs and a window inside the bounds, g is exact for
 * any quadratic function. The sample depends only on x0, the options and the seed. Returns
 * 0; 1 when the run failed (workers, fewer usable samples than the unknowns, a singular
 * sample); 2 on bad input (x0 outside the bounds, too few samples asked for); err holds the
 * message. */
int optim_sensitivity(const OptimProblem *p, const OptimEvaluator *ev, const double *x0,
                      const OptimSensitivityOptions *opt, OptimSensitivity *out, char *err,
                      size_t err_size);
void optim_sensitivity_free(OptimSensitivity *s);
/* writes s as CSV: objective, variable, gradient, elasticity, range_effect, r2, samples,
 * failed; one row per objective and variable, non-existent values empty. 0, or -1 with err */
int optim_sensitivity_write_csv(const OptimProblem *p, const OptimSensitivity *s,
                                const char *path, char *err, size_t err_size);

/* ---- the run ---------------------------------------------------------------------------- */

typedef struct OptimProgress {
  int generation;           /* 0 = the initial population */
  long evaluations, budget; /* done so far (in this run and the ones it resumes), total */
  double feasible_fraction; /* of the current population */
  double hypervolume;       /* of its feasible first front; NaN before a reference exists */
  int front_size;
  double evals_per_s;       /* this generation */
  double eta_s;             /* estimated seconds to the end */
  int resumed;              /* 1 on the generation a resumed run started from */
} OptimProgress;

typedef struct OptimRunOptions {
  const char *out_dir; /* folder for the outputs (created) */
  int jobs;            /* worker processes; 0 evaluates in this process (no crash isolation) */
  int resume;          /* continue from out_dir/checkpoint.json */
  /* called after every generation (may be NULL) */
  void (*progress)(void *user, const OptimProgress *p);
  void *user;
  /* test hook: stop (as if killed) after this many generations of this call, 0 = never */
  int stop_after_generations;
  /* under mpirun (built with MPI): the number of ranks; ranks 1.. evaluate (optim_mpi_serve)
   * and jobs is not used. 0 or 1: no MPI */
  int mpi_size;
} OptimRunOptions;

typedef struct OptimRunSummary {
  int generations;
  long evaluations;     /* in total, resumed ones included */
  long evaluated;       /* evaluator calls made by this call */
  long failed;          /* failed evaluations in total */
  int front_size;
  double hypervolume;
  double elapsed_s;
  /* where the time of this call went [s]: evaluating (wall time, in workers or here, the
   * journal included); this process's CPU time in all; writing the journal (wall time),
   * evaluations.csv and history.csv, and checkpoint.json (CPU time, kernel included) */
  double eval_s, cpu_s, journal_s, tables_s, checkpoint_s;
} OptimRunSummary;

/* the defaults of a run: jobs 0, no resume, no progress */
OptimRunOptions optim_run_options_default(void);

/* runs the search on problem p with evaluator ev (a problem with a seed map must have it read
 * by optim_seed_load first: its designs replace, in their mapped variables, the first ones of
 * the initial Latin hypercube sample), writing pareto.csv, evaluations.csv,
 * history.csv, search.json and checkpoint.json in opt->out_dir. Returns 0 on success, 1 when
 * the run failed (output error, a worker that cannot start), 2 on bad input (a checkpoint
 * that does not belong to this problem); err holds the message. summary may be NULL. */
int optim_run(const OptimProblem *p, const OptimEvaluator *ev, const OptimRunOptions *opt,
              OptimRunSummary *summary, char *err, size_t err_size);

#ifdef ROVERLAB_HAVE_MPI
/* ---- MPI master/worker (built when Open MPI is found) ------------------------------------ */

/* initialises MPI when the process was started by mpirun: returns 1 with this rank and the
 * number of ranks, 0 when not under mpirun (rank 0, size 1; MPI untouched), -1 on failure */
int optim_mpi_init(int *argc, char ***argv, int *rank, int *size);
/* a worker rank's life: evaluates the master's designs with ev (NULL: answers each with a
 * failure) in a worker process of its own, until the master releases it */
int optim_mpi_serve(const OptimEvaluator *ev, double time_limit_s);
/* rank 0 releases the worker ranks; every rank then finalises MPI */
void optim_mpi_finish(int rank, int size);
#endif

#endif
