/* internal.h - the optimizer's parts: random numbers, hypervolume, the NSGA-II and NSGA-III
 * operators, the evaluation pool. Used by optim/ and its tests. */
#ifndef ROVERLAB_OPTIM_INTERNAL_H
#define ROVERLAB_OPTIM_INTERNAL_H
#include <stddef.h>
#include <stdint.h>

#include "optim.h"
#include "rng.h" /* terra's */

/* ---- random numbers: terra's generator (rng.h: xoshiro256**, Blackman and Vigna 2018,
 * seeded through splitmix64), the same bits as the terrain's and stones' ------------------ */
typedef TerraRng OptimRng;

static inline void optim_rng_seed(OptimRng *r, uint64_t seed) { terra_rng_seed(r, seed); }
/* the next 64 random bits (inline: the variation draws several per variable) */
static inline uint64_t optim_rng_next(OptimRng *r) { return terra_rng_next(r); }
/* uniform in [0, 1) with 53 random bits */
static inline double optim_rng_uniform(OptimRng *r) { return terra_rng_uniform(r); }
/* uniform integer in [0, n), n >= 1 (rejection, no modulo bias) */
int optim_rng_below(OptimRng *r, int n);

/* ---- hypervolume ------------------------------------------------------------------------ */

/* exact hypervolume of the region dominated by n points (m objectives, minimised, row-major
 * f[i*m + j]) and bounded by ref; points not strictly better than ref in every objective add
 * nothing. m = 1 to OPTIM_HV_MAX_OBJECTIVES; NaN for other m (the slicing's cost grows as
 * n^(m-1): 100 non-dominated points take 0.02 ms with three objectives, 0.5 ms with four,
 * 14 ms with five).
 * O(n log n) for m = 2, O(n^2 log n) for m = 3. */
#define OPTIM_HV_MAX_OBJECTIVES 5
double optim_hypervolume(int n, int m, const double *f, const double *ref);

/* ---- selection -------------------------------------------------------------------------- */

/* constrained domination (Deb, Pratap, Agarwal, Meyarivan 2002, "A fast and elitist
 * multiobjective genetic algorithm: NSGA-II", IEEE TEC 6(2), Definition 1): a feasible design
 * beats an infeasible one, of two infeasible the smaller total violation wins, of two
 * feasible Pareto dominance decides. Returns 1 when a dominates b, -1 when b dominates a,
 * 0 otherwise. */
int optim_dominates(int m, const double *fa, double va, const double *fb, double vb);

/* workspace of the sorts for up to n designs */
typedef struct OptimSortWork {
  int cap;
  int *count;     /* cap: how many dominate i */
  int *dominated; /* cap * cap: whom i dominates */
  int *ndom;      /* cap */
  int *order;     /* cap */
  int *front;     /* cap */
  double *dist;   /* cap */
  double *key;    /* 8 * cap: the two-objective sort's records, fronts and merge space */
} OptimSortWork;

int optim_sort_work_init(OptimSortWork *w, int cap);
void optim_sort_work_free(OptimSortWork *w);

/* fast non-dominated sort under constrained domination (Deb 2002, section III-A): rank[i] =
 * 0 for the first front, 1 for the next... Returns the number of fronts. With two objectives
 * (and no NaN) it sorts by f1 and places each design, in that order, in the first front none
 * of whose members dominates it, found by bisection on the fronts' smallest f2: O(n log n)
 * rather than O(n^2), the same ranks (Jensen 2003, "Reducing the run-time complexity of
 * multiobjective EAs: the NSGA-II and other algorithms", IEEE TEC 7(5)). */
int optim_nondominated_sort(OptimSortWork *w, int n, int m, const double *f, const double *viol,
                            int *rank);
/* the same by comparing every pair (the general case), for tests */
int optim_nondominated_sort_pairs(OptimSortWork *w, int n, int m, const double *f,
                                  const double *viol, int *rank);

/* the values under which alpha-domination (Ikeda, Kita and Kobayashi 2001, "Failure of
 * Pareto-based MOEAs: does non-dominated really mean near to optimal?", CEC) is Pareto
 * dominance: each objective normalised by the range of the feasible designs among the n, then
 * h_j = n_j + alpha * (the sum of the other normalised objectives). Under h, a design a
 * dominates b also when b is better in one objective but gains there less than alpha times
 * what it loses in another (in normalised units): such a trade-off counts for nothing. Pareto
 * dominance implies alpha-dominance, so a set that is non-dominated under h is non-dominated
 * under f. Infeasible designs (viol > 0) keep their values; alpha = 0 copies f. m >= 1, n * m
 * values in h. */
void optim_alpha_values(int n, int m, const double *f, const double *viol, double alpha,
                        double *h);

/* crowding distance (Deb 2002, section III-B) of the k designs idx[] (one front): the sum
 * over objectives of the normalised gap between a design's neighbours; the extremes get
 * infinity. dist[idx[i]] receives the value. */
void optim_crowding(int k, const int *idx, int m, const double *f, double *dist);

/* of the k mutually non-dominated designs idx[] (two objectives, f[2 i], f[2 i + 1]), keeps
 * `need` by removing, one at a time, the design whose exclusive share of the hypervolume is
 * smallest (the two extremes are never removed; ties go to the later index): the truncation
 * of SMS-EMOA (Beume, Naujoks and Emmerich 2007, EJOR 181) applied to NSGA-II's last front.
 * The kept designs go to out[] in idx order. Returns 0, or -1 when out of memory. */
int optim_hv_truncate(int k, const int *idx, const double *f, int need, int *out);

/* reference directions on the unit simplex (Das and Dennis 1998): every point with
 * coordinates i/p summing to 1; writes at most cap points of m values into w, returns their
 * number C(m + p - 1, p) */
int optim_das_dennis(int m, int p, double *w, int cap);

/* NSGA-III niche selection (Deb and Jain 2014, "An evolutionary many-objective optimization
 * algorithm using reference-point-based nondominated sorting approach, Part I", IEEE TEC
 * 18(4), Algorithms 2-4): of the nsel designs sel[] (the fronts kept so far followed by the
 * last front; the first `kept` are already in), choose `need` more from sel[kept..nsel-1]
 * by normalising, associating with the nref directions and niching; chosen ones go to out[].
 * Returns 0, or -1 when out of memory. */
int optim_nsga3_select(int nsel, const int *sel, int kept, int need, int m, const double *f,
                       int nref, const double *ref_dirs, OptimRng *rng, int *out);

/* simulated binary crossover (Deb and Agrawal 1995, "Simulated binary crossover for
 * continuous search space", Complex Systems 9; the bounded form of Deb's NSGA-II code) of
 * parents p1, p2 into children c1, c2, each variable in [lo, hi] */
void optim_sbx(OptimRng *rng, int n, const double *lo, const double *hi, double prob,
               double eta, const double *p1, const double *p2, double *c1, double *c2);

/* polynomial mutation (Deb and Goyal 1996, "A combined genetic adaptive search (GeneAS) for
 * engineering design", the bounded form of Deb's NSGA-II code), per variable with prob */
void optim_mutate(OptimRng *rng, int n, const double *lo, const double *hi, double prob,
                  double eta, double *x);

/* the variation of choice variables, categorical rather than ordinal: of variables i with
 * nvalues[i] > 0 (the others are left as they are), children c1, c2 of parents p1, p2 get, with
 * probability `cross` for the pair, each variable swapped between them with probability 1/2
 * (uniform crossover), else the parents' values; then each child's value, with probability
 * `mutate`, is replaced by one of the other nvalues[i] - 1 values, uniformly. Values are the
 * indices 0..nvalues[i] - 1; no value between two parents' is ever made up. */
void optim_vary_choices(OptimRng *rng, int n, const int *nvalues, double cross, double mutate,
                        const double *p1, const double *p2, double *c1, double *c2);

/* ---- evaluation ------------------------------------------------------------------------- */

typedef enum OptimStatus {
  OPTIM_OK = 0,
  OPTIM_FAILED,    /* the evaluator returned non-zero */
  OPTIM_NONFINITE, /* NaN or infinite objective or violation */
  OPTIM_CRASHED,   /* the worker died */
  OPTIM_TIMEOUT    /* the worker exceeded the wall-time limit and was killed */
} OptimStatus;

/* one evaluation's result */
typedef struct OptimEval {
  OptimStatus status;
  double *f;  /* nobj (owned by the caller's storage) */
  double *g;  /* ncon */
  char outcome[OPTIM_OUTCOME_MAX];
  char reason[192]; /* why it failed, "" when it did not */
  char *detail;     /* heap copy of the evaluator's detail (may be NULL) */
} OptimEval;

const char *optim_status_name(OptimStatus s);

typedef struct OptimPool OptimPool;

/* jobs worker processes running ev (0: evaluate in this process). time_limit_s > 0 kills a
 * worker whose evaluation takes longer. NULL with err filled when a worker cannot start. */
OptimPool *optim_pool_create(const OptimEvaluator *ev, int jobs, double time_limit_s, char *err,
                             size_t err_size);
/* evaluates the n designs x[i * nvar], results into out[i] (f and g must point to storage);
 * on_done(user, i) is called as each result arrives (any order). Returns 0, or -1 with err
 * filled when the pool cannot go on (no worker can be started). */
int optim_pool_evaluate(OptimPool *pool, int n, const double *x, OptimEval *out,
                        void (*on_done)(void *user, int i), void *user, char *err,
                        size_t err_size);
void optim_pool_free(OptimPool *pool);
/* how many workers were started to replace ones that died or were killed */
int optim_pool_replaced(const OptimPool *pool);

#ifdef ROVERLAB_HAVE_MPI
/* a pool whose workers are MPI ranks 1..size-1 (mpi.c) */
OptimPool *optim_pool_create_mpi(const OptimEvaluator *ev, int size, char *err, size_t err_size);
/* the master's side of one batch over MPI ranks 1..size-1 (mpi.c) */
int optim_mpi_evaluate(int size, int nvar, int nobj, int ncon, int n, const double *x,
                       OptimEval *out, void (*on_done)(void *user, int i), void *user,
                       char *err, size_t err_size);
#endif

/* writes v as printf's "%.12g" does (no NUL), without its multi-precision arithmetic;
 * returns the length. b must have room for 40 bytes: it may be written past the length. */
size_t optim_format_g12(char *b, double v);

/* writes v as printf's "%ld" does (at most 20 bytes, no NUL); returns the length */
size_t optim_format_long(char *b, long v);

/* writes root as indented JSON and a newline to path, then frees root; 0, or -1 when the text
 * cannot be made or the file written */
int optim_write_json(cJSON *root, const char *path);

/* checks f and g of a successful evaluation: a NaN or infinity turns it into OPTIM_NONFINITE */
void optim_eval_check(OptimEval *e, int nobj, int ncon);

#endif
