/* search.c - the search: NSGA-II (Deb 2002) with constrained domination, NSGA-III niching
 * for three or more objectives (Deb and Jain 2014), or a single-objective min-max of
 * normalised criteria (the MOPS formulation: each criterion scaled from its good to its bad
 * value, the worst one minimised; Joos, Bals, Looye, Schnepper, Varga, "A multi-objective
 * optimisation-based software environment for control law design", CACSD 2002). A whole
 * generation is evaluated, then its results are taken in design order, so nothing depends on
 * which worker finished first. After each generation the state is checkpointed. */
#define _GNU_SOURCE /* renameat2 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "archive.h"
#include "internal.h"

/* the stdio buffer of evaluations.csv and of history.csv [bytes]: a generation's rows of
 * evaluations.csv (100 rows of 30-odd numbers) go out in one write */
#define OPTIM_TABLE_BUFFER (1 << 17)

/* a population: n designs with their results */
typedef struct Pop {
  int n;
  double *x;    /* n * nvar */
  double *f;    /* n * nobj, the objectives as reported */
  double *fs;   /* n * msel, minimised selection values */
  double *g;    /* n * ncon */
  double *viol; /* n, sum of g; infinity for a failed evaluation */
  int *status;  /* OptimStatus */
  char (*outcome)[OPTIM_OUTCOME_MAX];
  char *hex; /* n * nhex: x, f and g as the checkpoint writes them, 16 hex digits a value */
  int nhex;  /* bytes a design: 16 (nvar + nobj + ncon) */
} Pop;

typedef struct Search {
  const OptimProblem *p;
  const OptimEvaluator *ev;
  const OptimRunOptions *opt;
  int nvar, nobj, ncon, msel, npop;
  double *lo, *hi;
  int *nvalues; /* nvar: a choice's number of values, 0 for other variables */
  int nchoice;  /* choice variables */
  OptimRng rng;
  Pop pop, kids, all; /* all = pop followed by kids (2 npop) */
  int *rank;  /* 2 npop: ranks in parents + children */
  int *prank; /* npop: ranks of the population by its own sort (selection_sort_values) */
  char *pareto; /* npop: 1 for the designs of the population's Pareto front */
  double *hs;   /* 2 npop * msel: the values the sorts compare (selection_sort_values) */
  double alpha; /* alpha-domination in the sorts, 0 for Pareto dominance */
  double *crowd;
  int *order, *chosen;
  OptimSortWork sw;
  int nref;
  double *refdirs;
  int has_ref;
  double *ref;    /* in the objectives' own units */
  double *ref_fs; /* in selection space */
  const char *ref_source;
  OptimArchive arch;
  OptimPool *pool;
  FILE *evals, *hist;
  long evals_bytes, hist_bytes; /* their lengths [bytes], counted as rows are written */
  char *evals_buf, *hist_buf; /* their stdio buffers, OPTIM_TABLE_BUFFER bytes each */
  long nevals;      /* evaluations so far (all calls) */
  long evaluated;   /* evaluator calls of this call */
  long failed;
  int generation;
  double t0;
  long evals_at_start;
  /* the generation being evaluated: per design its archive entry */
  long *entry_of;
  long *todo;
  double *todo_x;
  OptimEval *todo_out;
  char *todo_hex; /* per design evaluated: its values' hex digits from the journal line */
  int *todo_of;   /* per design of the generation: its place in todo, -1 when not evaluated */
  char path[1200];
  int write_error;
  double eval_s, journal_s, tables_s, checkpoint_s; /* time spent [s] */
  double cpu0;
  char *rowbuf; /* one evaluations.csv row */
  size_t rowcap;
  char *ckbuf; /* checkpoint.json being built */
  size_t ckcap;
  char *ref_hex; /* 16 nobj: the reference point's hex digits */
  int *kid_slot;  /* kid_nslot: the children kept so far (kids_add) */
  uint64_t *kid_hash; /* npop: each child's optim_archive_hash (make_children) */
  int ck_fd[2];   /* checkpoint.json.tmp and checkpoint.json, open (write_checkpoint), -1 */
  long ck_len[2]; /* their lengths [bytes] as written here */
  char ck_path[2][1300]; /* their paths */
  int ck_dir;     /* the output folder, open for its fsync (write_checkpoint), -1 */
  int kid_nslot;  /* a power of two, at least twice the population */
  uint64_t signature; /* problem_signature, once */
} Search;

static double now_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double cpu_now_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int pop_alloc(Pop *q, int n, int nvar, int nobj, int msel, int ncon) {
  memset(q, 0, sizeof *q);
  q->n = n;
  q->nhex = 16 * (nvar + nobj + ncon);
  q->hex = malloc((size_t)n * (size_t)q->nhex + 1);
  q->x = calloc((size_t)n * (size_t)nvar, sizeof(double));
  q->f = calloc((size_t)n * (size_t)(nobj ? nobj : 1), sizeof(double));
  q->fs = calloc((size_t)n * (size_t)msel, sizeof(double));
  q->g = calloc((size_t)n * (size_t)(ncon ? ncon : 1), sizeof(double));
  q->viol = calloc((size_t)n, sizeof(double));
  q->status = calloc((size_t)n, sizeof(int));
  q->outcome = calloc((size_t)n, sizeof *q->outcome);
  return (q->x && q->f && q->fs && q->g && q->viol && q->status && q->outcome && q->hex) ? 0 : -1;
}

static void pop_free(Pop *q) {
  free(q->x);
  free(q->f);
  free(q->fs);
  free(q->g);
  free(q->viol);
  free(q->status);
  free(q->outcome);
  free(q->hex);
  memset(q, 0, sizeof *q);
}

/* copies member i of a into slot j of b */
static void pop_copy(const Search *s, const Pop *a, int i, Pop *b, int j) {
  memcpy(b->x + (size_t)j * (size_t)s->nvar, a->x + (size_t)i * (size_t)s->nvar, sizeof(double) * (size_t)s->nvar);
  memcpy(b->f + (size_t)j * (size_t)s->nobj, a->f + (size_t)i * (size_t)s->nobj, sizeof(double) * (size_t)s->nobj);
  memcpy(b->fs + (size_t)j * (size_t)s->msel, a->fs + (size_t)i * (size_t)s->msel, sizeof(double) * (size_t)s->msel);
  memcpy(b->g + (size_t)j * (size_t)s->ncon, a->g + (size_t)i * (size_t)s->ncon, sizeof(double) * (size_t)s->ncon);
  b->viol[j] = a->viol[i];
  b->status[j] = a->status[i];
  memcpy(b->outcome[j], a->outcome[i], OPTIM_OUTCOME_MAX);
  memcpy(b->hex + (size_t)j * (size_t)b->nhex, a->hex + (size_t)i * (size_t)a->nhex, (size_t)a->nhex);
}

/* the hex digits of member i's values, from the values (designs not evaluated in this call) */
static void pop_hex(const Search *s, Pop *q, int i) {
  char *h = q->hex + (size_t)i * (size_t)q->nhex;
  optim_hex_doubles(q->x + (size_t)i * (size_t)s->nvar, s->nvar, h);
  optim_hex_doubles(q->f + (size_t)i * (size_t)s->nobj, s->nobj, h + 16 * s->nvar);
  optim_hex_doubles(q->g + (size_t)i * (size_t)s->ncon, s->ncon, h + 16 * (s->nvar + s->nobj));
}

/* the selection values of a result: the objectives turned to minimisation, or the min-max
 * criterion max_j (f_j - good_j) / (bad_j - good_j) */
static void selection_values(const Search *s, const double *f, int ok, double *fs) {
  const OptimProblem *p = s->p;
  if (!ok) {
    for (int j = 0; j < s->msel; j++) fs[j] = INFINITY;
    return;
  }
  if (p->alg.method == OPTIM_MINMAX) {
    double worst = -INFINITY;
    for (int j = 0; j < s->nobj; j++) {
      double c = (f[j] - p->objs[j].good) / (p->objs[j].bad - p->objs[j].good);
      if (c > worst) worst = c;
    }
    fs[0] = worst;
    return;
  }
  for (int j = 0; j < s->nobj; j++) fs[j] = p->objs[j].sense == OPTIM_MAXIMIZE ? -f[j] : f[j];
}

/* ---- files ---------------------------------------------------------------------------- */

static const char *out_path(Search *s, const char *name) {
  snprintf(s->path, sizeof s->path, "%s/%s", s->opt->out_dir, name);
  return s->path;
}

/* a CSV field: quoted when it holds a comma, a quote or a space at an end */
static void csv_text(FILE *f, const char *t) {
  if (!t) t = "";
  if (!strpbrk(t, ",\"\n\r")) {
    fputs(t, f);
    return;
  }
  fputc('"', f);
  for (const char *c = t; *c; c++) {
    if (*c == '"') fputc('"', f);
    fputc(*c, f);
  }
  fputc('"', f);
}

/* exact: as many digits as it takes to read the same double back (pareto.csv, history.csv),
 * into b (40 bytes); returns the length */
static int num17_text(char *b, double v) {
  if (isnan(v)) return snprintf(b, 40, "nan");
  if (isinf(v)) return snprintf(b, 40, "%s", v > 0 ? "inf" : "-inf");
  return snprintf(b, 40, "%.17g", v);
}

static void csv_num(FILE *f, double v) {
  char b[40];
  fwrite(b, 1, (size_t)num17_text(b, v), f);
}

/* "00" to "99": two decimal digits at a time */
static const char k_digit_pairs[201] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/* the decimal digits of 0 <= v < 10^6, six of them with leading zeros, into d: v 2^32 / 10^4
 * in fixed point (the factor rounded up; exact for every such v), whose whole part is the
 * first two digits and whose fraction, times 100, gives the next two, and again */
static void digits6(char *d, uint32_t v) {
  uint64_t y = (uint64_t)v * 429497u;
  memcpy(d, k_digit_pairs + 2 * (y >> 32), 2);
  y = (uint64_t)(uint32_t)y * 100u;
  memcpy(d + 2, k_digit_pairs + 2 * (y >> 32), 2);
  y = (uint64_t)(uint32_t)y * 100u;
  memcpy(d + 4, k_digit_pairs + 2 * (y >> 32), 2);
}

/* evaluations.csv holds every evaluation: printf's %.17g alone would cost ~11 us per row;
 * this writes what %.12g does at a small fraction of the cost (exact values are in the
 * journal and the checkpoint) */
size_t optim_format_g12(char *b, double v) {
  static const double p10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                               1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                               1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  uint64_t bits;
  memcpy(&bits, &v, sizeof bits);
  int be = (int)((bits >> 52) & 0x7ff); /* the biased binary exponent */
  /* 2^-930 <= |v| < 2^931 (within 1e-280 to 1e280) needs none of these checks */
  if (be < 93 || be > 1953) {
    if (isnan(v)) {
      memcpy(b, "nan", 3);
      return 3;
    }
    if (isinf(v)) {
      memcpy(b, v > 0 ? "inf" : "-inf", v > 0 ? 3 : 4);
      return v > 0 ? 3 : 4;
    }
    if (v == 0) { /* %g writes a negative zero's sign */
      memcpy(b, signbit(v) ? "-0" : "0", signbit(v) ? 2 : 1);
      return signbit(v) ? 2 : 1;
    }
    if (fabs(v) < 1e-280 || fabs(v) > 1e280) return (size_t)snprintf(b, 40, "%.12g", v);
  }
  double v0 = v;
  int k = 0;
  if (v < 0) {
    b[k++] = '-';
    v = -v;
  }
  /* v = m 10^(e - 11) with m a 12-digit integer; the decimal exponent from the binary one,
   * floor((e2 - 1) log10 2) with log10 2 ~ 1262611 / 2^22 (exact over |e2| <= 1100, which
   * covers 1e-280 to 1e280), then the scaling by exact powers of ten */
  int e2 = be - 1022; /* frexp's exponent: normal numbers only here */
  int e = ((e2 - 1) * 1262611) >> 22;
  int s = 11 - e;
  double scaled = v;
  for (int t = s; t > 0; t -= 22) scaled *= p10[t > 22 ? 22 : t];
  for (int t = -s; t > 0; t -= 22) scaled /= p10[t > 22 ? 22 : t];
  if (scaled >= 999999999999.5) { /* the estimate was one too low */
    scaled /= 10;
    e++;
  }
  /* near a half the scaling's rounding could tip the last digit: printf decides those
   * (scaled is positive and below 2^63: the conversion is floor) */
  double frac = scaled - (double)(int64_t)scaled;
  if (fabs(frac - 0.5) < 1e-3) return (size_t)snprintf(b, 40, "%.12g", v0);
  int64_t m = (int64_t)(scaled + 0.5);
  if (m >= 1000000000000LL) {
    m = (m + 5) / 10;
    e++;
  } else if (m < 100000000000LL) {
    m *= 10;
    e--;
  }
  /* the 12 digits, then zeros: the copies below move fixed sizes (whole words) and step on
   * by the length that counts, so b is written up to 26 bytes */
  char d[24] = "000000000000000000000000";
  digits6(d, (uint32_t)(m / 1000000));
  digits6(d + 6, (uint32_t)(m % 1000000));
  int nd = 12;
  while (nd > 1 && d[nd - 1] == '0') nd--;
  if (e >= -4 && e < 12) { /* where %g writes fixed notation */
    if (e < 0) {
      memcpy(b + k, "0.000000", 8);
      k += 1 - e;
      memcpy(b + k, d, 12);
      k += nd;
    } else {
      memcpy(b + k, d, 12); /* the digits before the point, zeros where nd <= e */
      k += e + 1;
      if (nd > e + 1) {
        b[k++] = '.';
        memcpy(b + k, d + e + 1, 12);
        k += nd - e - 1;
      }
    }
  } else {
    b[k++] = d[0];
    if (nd > 1) {
      b[k++] = '.';
      memcpy(b + k, d + 1, 12);
      k += nd - 1;
    }
    int ae = e < 0 ? -e : e;
    b[k++] = 'e';
    b[k++] = e < 0 ? '-' : '+';
    if (ae >= 100) b[k++] = (char)('0' + ae / 100);
    memcpy(b + k, k_digit_pairs + 2 * (ae % 100), 2);
    k += 2;
  }
  return (size_t)k;
}

/* a row being built, written with one fwrite */
typedef struct Row {
  char *b;
  size_t n, cap;
} Row;

static void row_num12(Row *r, double v) {
  if (r->n + 48 <= r->cap) r->n += optim_format_g12(r->b + r->n, v);
}

static void row_char(Row *r, char c) {
  if (r->n + 1 <= r->cap) r->b[r->n++] = c;
}

/* text as it is */
static void row_put(Row *r, const char *t) {
  size_t l = strlen(t);
  if (r->n + l <= r->cap) {
    memcpy(r->b + r->n, t, l);
    r->n += l;
  }
}

/* 64 bits as 16 lowercase hex digits (%016llx) */
static void row_hex64(Row *r, uint64_t u) {
  double d;
  memcpy(&d, &u, sizeof d);
  if (r->n + 16 <= r->cap) {
    optim_hex_doubles(&d, 1, r->b + r->n);
    r->n += 16;
  }
}

size_t optim_format_long(char *b, long v) {
  char d[24];
  int k = (int)sizeof d;
  unsigned long u = v < 0 ? 0UL - (unsigned long)v : (unsigned long)v;
  do {
    d[--k] = (char)('0' + u % 10);
    u /= 10;
  } while (u);
  if (v < 0) d[--k] = '-';
  memcpy(b, d + k, sizeof d - (size_t)k);
  return sizeof d - (size_t)k;
}

/* a whole number as %ld writes it */
static void row_long(Row *r, long v) {
  if (r->n + 24 <= r->cap) r->n += optim_format_long(r->b + r->n, v);
}

/* a CSV field, quoted when it holds a comma, a quote or a line break (always when `quote`) */
static void row_text(Row *r, const char *t, int quote) {
  if (!t) t = "";
  if (!quote && !strpbrk(t, ",\"\n\r")) {
    row_put(r, t);
    return;
  }
  row_char(r, '"');
  for (const char *c = t; *c; c++) {
    if (*c == '"') row_char(r, '"');
    row_char(r, *c);
  }
  row_char(r, '"');
}

/* the design's columns, exact (pareto.csv) */
static void write_design(const Search *s, FILE *f, const double *x) {
  char b[OPTIM_NAME_MAX + 8];
  for (int i = 0; i < s->nvar; i++) {
    if (s->p->vars[i].type == OPTIM_CHOICE) {
      optim_variable_text(&s->p->vars[i], x[i], b, sizeof b);
      csv_text(f, b);
    } else {
      csv_num(f, x[i]);
    }
    fputc(',', f);
  }
}

static void write_header(const Search *s, FILE *f, int evaluations) {
  if (evaluations) fputs("index,generation,", f);
  for (int i = 0; i < s->nvar; i++) fprintf(f, "%s,", s->p->vars[i].name);
  for (int j = 0; j < s->nobj; j++) fprintf(f, "%s,", s->p->objs[j].name);
  if (s->p->alg.method == OPTIM_MINMAX) fputs("minmax,", f);
  if (evaluations)
    for (int k = 0; k < s->ncon; k++) {
      csv_text(f, s->p->cons[k].name);
      fputc(',', f);
    }
  fputs(evaluations ? "violation,outcome,reason,detail\n" : "violation,outcome\n", f);
}

/* one row of evaluations.csv */
static void write_eval_row(Search *s, long index, const double *x, const OptimEntry *e,
                           const double *f, const double *g, double viol, const char *reason) {
  Row r = {s->rowbuf, 0, s->rowcap};
  row_long(&r, index);
  row_char(&r, ',');
  row_long(&r, s->generation);
  row_char(&r, ',');
  char b[OPTIM_NAME_MAX + 8];
  for (int i = 0; i < s->nvar; i++) {
    if (s->p->vars[i].type == OPTIM_CHOICE) {
      optim_variable_text(&s->p->vars[i], x[i], b, sizeof b);
      row_text(&r, b, 0);
    } else {
      row_num12(&r, x[i]);
    }
    row_char(&r, ',');
  }
  for (int j = 0; j < s->nobj; j++) {
    row_num12(&r, f[j]);
    row_char(&r, ',');
  }
  if (s->p->alg.method == OPTIM_MINMAX) {
    double fs;
    selection_values(s, f, e->status == OPTIM_OK, &fs);
    row_num12(&r, fs);
    row_char(&r, ',');
  }
  for (int k = 0; k < s->ncon; k++) {
    row_num12(&r, g[k]);
    row_char(&r, ',');
  }
  row_num12(&r, viol);
  row_char(&r, ',');
  row_text(&r, e->outcome, 0);
  row_char(&r, ',');
  row_text(&r, reason, 0);
  row_char(&r, ',');
  row_text(&r, e->detail, 1);
  row_char(&r, '\n');
  fwrite(r.b, 1, r.n, s->evals);
  s->evals_bytes += (long)r.n;
}

/* ---- evaluation of a generation ------------------------------------------------------- */

/* t into dst of `size` bytes, cut to fit, as snprintf's "%s" does */
static void copy_text(char *dst, size_t size, const char *t) {
  size_t l = strlen(t);
  if (l >= size) l = size - 1;
  memcpy(dst, t, l);
  dst[l] = 0;
}

/* texts from the evaluator stay on one line */
static void one_line(char *t) {
  for (; t && *t; t++)
    if ((unsigned char)*t < 32) *t = ' ';
}

static void on_done(void *user, int i) {
  Search *s = user;
  long k = s->todo[i];
  OptimEntry *en = &s->arch.entry[k];
  OptimEval *r = &s->todo_out[i];
  en->status = r->status;
  memcpy(optim_archive_f(&s->arch, k), r->f, sizeof(double) * (size_t)s->nobj);
  memcpy(optim_archive_g(&s->arch, k), r->g, sizeof(double) * (size_t)s->ncon);
  copy_text(en->outcome, sizeof en->outcome, r->outcome);
  one_line(en->outcome);
  free(en->reason);
  en->reason = r->reason[0] ? strdup(r->reason) : NULL; /* (NULL also when out of memory) */
  one_line(en->reason);
  free(en->detail);
  en->detail = r->detail;
  r->detail = NULL;
  one_line(en->detail);
  en->done = 1;
  s->evaluated++;
  /* the journal: flushed after each result when evaluations are worth keeping one by one
   * (in worker processes), else at the end of the generation's evaluations */
  double t0 = now_s(); /* wall time: a CPU-time clock costs a system call per evaluation */
  if (optim_archive_journal(&s->arch, k, s->todo_hex + (size_t)i * (size_t)s->pop.nhex,
                            s->opt->jobs > 0 || s->opt->mpi_size > 1))
    s->write_error = 1;
  s->journal_s += now_s() - t0;
}

/* evaluates the designs of q (cached ones are not evaluated again), fills its results, and
 * writes their rows; 0, or -1 with err filled */
static int evaluate_pop(Search *s, Pop *q, char *err, size_t err_size) {
  int n = q->n, ntodo = 0;
  for (int i = 0; i < n; i++) {
    const double *x = q->x + (size_t)i * (size_t)s->nvar;
    long index = s->nevals + i;
    /* the children's hashes are known from make_children */
    uint64_t h = q == &s->kids ? s->kid_hash[i] : optim_archive_hash(x, s->nvar);
    long k = optim_archive_find_hashed(&s->arch, x, h);
    s->todo_of[i] = -1;
    if (k >= 0 && s->arch.entry[k].index >= index) {
      /* recovered from the journal of an interrupted run: it is this evaluation */
      s->arch.entry[k].index = index;
    } else if (k < 0) {
      k = optim_archive_add_hashed(&s->arch, x, index, h);
      if (k < 0) {
        snprintf(err, err_size, "out of memory");
        return -1;
      }
      /* archive arrays may have moved: the todo list keeps entry numbers only */
      s->todo_of[i] = ntodo;
      s->todo[ntodo] = k;
      memcpy(s->todo_x + (size_t)ntodo * (size_t)s->nvar, x, sizeof(double) * (size_t)s->nvar);
      ntodo++;
    }
    s->entry_of[i] = k;
  }
  if (ntodo) {
    for (int t = 0; t < ntodo; t++) s->todo_out[t].detail = NULL;
    double t0 = now_s();
    if (optim_pool_evaluate(s->pool, ntodo, s->todo_x, s->todo_out, on_done, s, err, err_size))
      return -1;
    s->eval_s += now_s() - t0;
    /* in this process the journal is written once a generation, before its checkpoint */
    t0 = now_s();
    if (optim_archive_flush(&s->arch)) s->write_error = 1;
    s->journal_s += now_s() - t0;
  }
  double t1 = cpu_now_s();
  /* results in design order */
  for (int i = 0; i < n; i++) {
    const OptimEntry *en = &s->arch.entry[s->entry_of[i]];
    long index = s->nevals + i;
    const double *ef = optim_archive_f(&s->arch, s->entry_of[i]);
    const double *eg = optim_archive_g(&s->arch, s->entry_of[i]);
    int ok = en->status == OPTIM_OK;
    double v = 0;
    if (ok)
      for (int k = 0; k < s->ncon; k++) v += eg[k];
    else
      v = INFINITY;
    memcpy(q->f + (size_t)i * (size_t)s->nobj, ef, sizeof(double) * (size_t)s->nobj);
    memcpy(q->g + (size_t)i * (size_t)s->ncon, eg, sizeof(double) * (size_t)s->ncon);
    selection_values(s, ef, ok, q->fs + (size_t)i * (size_t)s->msel);
    q->viol[i] = v;
    q->status[i] = (int)en->status;
    copy_text(q->outcome[i], OPTIM_OUTCOME_MAX, en->outcome);
    if (s->todo_of[i] >= 0)
      memcpy(q->hex + (size_t)i * (size_t)q->nhex, s->todo_hex + (size_t)s->todo_of[i] * (size_t)q->nhex,
             (size_t)q->nhex);
    else
      pop_hex(s, q, i);
    char dup[64] = "duplicate of evaluation ";
    const char *reason = en->reason ? en->reason : "";
    if (en->index < index) { /* "duplicate of evaluation %ld", without printf */
      dup[24 + optim_format_long(dup + 24, en->index)] = 0;
      reason = dup;
    }
    if (!ok && en->index == index) s->failed++;
    write_eval_row(s, index, q->x + (size_t)i * (size_t)s->nvar, en, ef, eg, v, reason);
  }
  s->nevals += n;
  if (fflush(s->evals) || ferror(s->evals)) s->write_error = 1;
  s->tables_s += cpu_now_s() - t1;
  return 0;
}

/* ---- variation and selection ---------------------------------------------------------- */

/* integer and choice variables take whole values */
static void round_design(const Search *s, double *x) {
  for (int i = 0; i < s->nvar; i++)
    if (s->p->vars[i].type != OPTIM_CONTINUOUS) x[i] = fmin(fmax(round(x[i]), s->lo[i]), s->hi[i]);
}

/* v = a random permutation of 0..n-1 (Fisher-Yates) */
static void shuffle(Search *s, int *v, int n) {
  for (int i = 0; i < n; i++) v[i] = i;
  for (int i = n - 1; i > 0; i--) {
    int j = optim_rng_below(&s->rng, i + 1);
    int t = v[i];
    v[i] = v[j];
    v[j] = t;
  }
}

/* the initial population as a Latin hypercube sample (McKay, Beckman and Conover 1979): each
 * variable's range cut into npop strata, each stratum holding one design, the strata paired
 * across variables at random. Integer and choice variables spread their levels the same way.
 * More even than independent draws: the first fronts of ZDT2 keep their spread in f1 */
static void latin_hypercube(Search *s) {
  int n = s->npop;
  int *perm = s->chosen; /* free until the first survival */
  for (int i = 0; i < s->nvar; i++) {
    const OptimVariable *v = &s->p->vars[i];
    shuffle(s, perm, n);
    for (int k = 0; k < n; k++) {
      double u = (perm[k] + optim_rng_uniform(&s->rng)) / n;
      double x = v->min + (v->max - v->min) * u;
      if (v->type != OPTIM_CONTINUOUS)
        x = fmin(fmax(floor(v->min + (v->max - v->min + 1) * u), v->min), v->max);
      s->pop.x[(size_t)k * (size_t)s->nvar + (size_t)i] = x;
    }
  }
}

/* the map's designs (optim_seed_load) in the first designs of the initial sample: their mapped
 * variables from the map, the others as the Latin hypercube drew them */
static void seed_from_map(Search *s) {
  int n = s->p->nseed < s->npop ? s->p->nseed : s->npop;
  for (int k = 0; k < n; k++) {
    const double *sx = s->p->seed_x + (size_t)k * (size_t)s->nvar;
    double *x = s->pop.x + (size_t)k * (size_t)s->nvar;
    for (int i = 0; i < s->nvar; i++)
      if (!isnan(sx[i])) x[i] = sx[i];
  }
}

/* crowding distance of the population (for the tournament), front by front */
static void crowd_pop(Search *s, Pop *q) {
  for (int i = 0; i < q->n; i++) s->crowd[i] = 0;
  if (s->msel >= 3) return; /* NSGA-III: no crowding, ties are broken at random */
  int nf = 0;
  for (int i = 0; i < q->n; i++)
    if (s->prank[i] + 1 > nf) nf = s->prank[i] + 1;
  for (int r = 0; r < nf; r++) {
    int k = 0;
    for (int i = 0; i < q->n; i++)
      if (s->prank[i] == r) s->order[k++] = i;
    if (k && q->viol[s->order[0]] <= 0) optim_crowding(k, s->order, s->msel, q->fs, s->crowd);
  }
}

/* the values the selection's sorts compare for the n designs of q: alpha-domination with two
 * objectives (optim_alpha_values; the normalisation is q's own), the selection values as they
 * are otherwise */
static const double *sort_values(Search *s, const Pop *q) {
  if (!(s->alpha > 0)) return q->fs;
  optim_alpha_values(q->n, s->msel, q->fs, q->viol, s->alpha, s->hs);
  return s->hs;
}

/* ranks of the population by its own sort, and its Pareto front. After each survival, on the
 * initial population and on a resumed one alike, so a resumed search ranks as the
 * uninterrupted one does */
static void rank_pop(Search *s) {
  int *pr = s->rank; /* free between survivals */
  optim_nondominated_sort(&s->sw, s->pop.n, s->msel, s->pop.fs, s->pop.viol, pr);
  for (int i = 0; i < s->pop.n; i++) s->pareto[i] = pr[i] == 0;
  if (s->alpha > 0)
    optim_nondominated_sort(&s->sw, s->pop.n, s->msel, sort_values(s, &s->pop), s->pop.viol,
                            s->prank);
  else
    memcpy(s->prank, pr, sizeof(int) * (size_t)s->pop.n);
}

/* binary tournament (Deb 2002, section III-C, as in Deb's NSGA-II code): constrained
 * domination between the two, then the larger crowding distance, then a coin. By domination
 * rather than rank, a design of a later front that no rival dominates still competes on its
 * crowding, which keeps the spread of a front that is collapsing (ZDT2). */
static int tournament(Search *s, const Pop *q, int a, int b) {
  int d = optim_dominates(s->msel, q->fs + (size_t)a * (size_t)s->msel, q->viol[a],
                          q->fs + (size_t)b * (size_t)s->msel, q->viol[b]);
  if (d > 0) return a;
  if (d < 0) return b;
  if (s->crowd[a] != s->crowd[b]) return s->crowd[a] > s->crowd[b] ? a : b;
  return optim_rng_uniform(&s->rng) < 0.5 ? a : b;
}


/* the children kept so far in this generation, by the bits of their designs: an
 * open-addressing table of child numbers (-1 empty), so that a new child is compared with the
 * few of the same hash rather than with every one before it */
static void kids_clear(Search *s) {
  for (int t = 0; t < s->kid_nslot; t++) s->kid_slot[t] = -1;
}

static void kids_add(Search *s, int k) {
  int t = (int)(s->kid_hash[k] & (uint64_t)(s->kid_nslot - 1));
  while (s->kid_slot[t] >= 0) t = (t + 1) & (s->kid_nslot - 1);
  s->kid_slot[t] = k;
}

/* a child met before: the same design in an earlier generation, among the children kept
 * (kids_add), or child `sibling` (>= 0) of its own pair. Sets the child's hash, kid_hash[k] */
static int is_duplicate(Search *s, int k, int sibling) {
  size_t bytes = sizeof(double) * (size_t)s->nvar;
  const double *c = s->kids.x + (size_t)k * (size_t)s->nvar;
  uint64_t h = s->kid_hash[k] = optim_archive_hash(c, s->nvar);
  long e = optim_archive_find_hashed(&s->arch, c, h);
  if (e >= 0 && s->arch.entry[e].index < s->nevals) return 1;
  if (sibling >= 0 && memcmp(s->kids.x + (size_t)sibling * (size_t)s->nvar, c, bytes) == 0) return 1;
  for (int t = (int)(h & (uint64_t)(s->kid_nslot - 1));
       s->kid_slot[t] >= 0; t = (t + 1) & (s->kid_nslot - 1))
    if (memcmp(s->kids.x + (size_t)s->kid_slot[t] * (size_t)s->nvar, c, bytes) == 0) return 1;
  return 0;
}

/* the children: tournaments over two shuffles of the population (each design enters two),
 * SBX, mutation; a pair with a child met before is made again (up to 10 times), so
 * evaluations are not spent on designs already known */
static void make_children(Search *s) {
  Pop *q = &s->pop;
  crowd_pop(s, q);
  const OptimAlgorithm *a = &s->p->alg;
  int *perm = s->chosen, used = 2 * s->npop; /* chosen is free until the survival */
  kids_clear(s);
  for (int k = 0; k < s->npop; k += 2) {
    for (int attempt = 0;; attempt++) {
      if (used + 4 > 2 * s->npop) {
        shuffle(s, perm, s->npop);
        shuffle(s, perm + s->npop, s->npop);
        used = 0;
      }
      int p1 = tournament(s, q, perm[used], perm[used + 1]);
      int p2 = tournament(s, q, perm[used + 2], perm[used + 3]);
      used += 4;
      double *c1 = s->kids.x + (size_t)k * (size_t)s->nvar, *c2 = c1 + s->nvar;
      optim_sbx(&s->rng, s->nvar, s->lo, s->hi, a->crossover_prob, a->eta_c,
                q->x + (size_t)p1 * (size_t)s->nvar, q->x + (size_t)p2 * (size_t)s->nvar, c1, c2);
      optim_mutate(&s->rng, s->nvar, s->lo, s->hi, a->mutation_prob, a->eta_m, c1);
      optim_mutate(&s->rng, s->nvar, s->lo, s->hi, a->mutation_prob, a->eta_m, c2);
      round_design(s, c1);
      round_design(s, c2);
      /* choices are categories: their values come from the parents or a mutation, whole */
      if (s->nchoice)
        optim_vary_choices(&s->rng, s->nvar, s->nvalues, a->crossover_prob, a->mutation_prob,
                           q->x + (size_t)p1 * (size_t)s->nvar, q->x + (size_t)p2 * (size_t)s->nvar,
                           c1, c2);
      /* (both tests run: each sets its child's hash) */
      int d1 = is_duplicate(s, k, -1), d2 = is_duplicate(s, k + 1, k);
      if (attempt >= 10 || (!d1 && !d2)) break;
    }
    kids_add(s, k);
    kids_add(s, k + 1);
  }
}

/* sort by decreasing crowding distance, ties by index */
typedef struct ByCrowd {
  double d;
  int i;
} ByCrowd;

static int by_crowd(const void *x, const void *y) {
  const ByCrowd *a = x, *b = y;
  if (a->d > b->d) return -1;
  if (a->d < b->d) return 1;
  return (a->i > b->i) - (a->i < b->i);
}

/* the next population from parents and children (Deb 2002, section III-C): whole fronts while
 * they fit, then the last front thinned: for two objectives by hypervolume contribution (the
 * default) or crowding distance, for one by crowding distance, for three or more by NSGA-III
 * niching */
static int survive(Search *s) {
  Pop *all = &s->all;
  int n2 = 2 * s->npop;
  for (int i = 0; i < s->npop; i++) {
    pop_copy(s, &s->pop, i, all, i);
    pop_copy(s, &s->kids, i, all, s->npop + i);
  }
  int nf = optim_nondominated_sort(&s->sw, n2, s->msel, sort_values(s, all), all->viol, s->rank);
  int kept = 0, r = 0;
  /* whole fronts while they fit */
  for (; r < nf; r++) {
    int k = 0;
    for (int i = 0; i < n2; i++)
      if (s->rank[i] == r) k++;
    if (kept + k > s->npop) break;
    for (int i = 0; i < n2; i++)
      if (s->rank[i] == r) s->chosen[kept++] = i;
  }
  if (kept < s->npop) {
    int need = s->npop - kept, k = 0;
    for (int i = 0; i < n2; i++)
      if (s->rank[i] == r) s->order[k++] = i;
    int feasible = all->viol[s->order[0]] <= 0;
    if (!feasible) {
      /* one violation value in an infeasible front: the first ones in design order */
      for (int t = 0; t < need; t++) s->chosen[kept + t] = s->order[t];
    } else if (s->msel == 2 && s->p->alg.truncation == OPTIM_TRUNCATE_HYPERVOLUME) {
      if (optim_hv_truncate(k, s->order, all->fs, need, s->chosen + kept)) return -1;
    } else if (s->msel < 3) {
      optim_crowding(k, s->order, s->msel, all->fs, s->crowd);
      ByCrowd *bc = malloc(sizeof *bc * (size_t)k);
      if (!bc) return -1;
      for (int t = 0; t < k; t++) {
        bc[t].d = s->crowd[s->order[t]];
        bc[t].i = s->order[t];
      }
      qsort(bc, (size_t)k, sizeof *bc, by_crowd);
      for (int t = 0; t < need; t++) s->chosen[kept + t] = bc[t].i;
      free(bc);
    } else {
      /* the kept fronts and the last one, as NSGA-III's S_t */
      int *sel = malloc(sizeof(int) * (size_t)(kept + k));
      if (!sel) return -1;
      memcpy(sel, s->chosen, sizeof(int) * (size_t)kept);
      memcpy(sel + kept, s->order, sizeof(int) * (size_t)k);
      int rc = optim_nsga3_select(kept + k, sel, kept, need, s->msel, all->fs, s->nref, s->refdirs,
                                  &s->rng, s->chosen + kept);
      free(sel);
      if (rc) return -1;
    }
  }
  for (int t = 0; t < s->npop; t++) pop_copy(s, all, s->chosen[t], &s->pop, t);
  rank_pop(s);
  return 0;
}

/* ---- figures of a generation ---------------------------------------------------------- */

/* the reference point from the initial population when the problem gives none: the worst
 * value of each objective over the feasible (else the finite) designs plus a tenth of the
 * range */
static void derive_reference(Search *s) {
  const Pop *q = &s->pop;
  for (int pass = 0; pass < 2 && !s->has_ref; pass++) {
    int any = 0;
    for (int j = 0; j < s->nobj; j++) {
      double lo = INFINITY, hi = -INFINITY;
      for (int i = 0; i < q->n; i++) {
        if (q->status[i] != OPTIM_OK || (pass == 0 && q->viol[i] > 0)) continue;
        double v = q->f[(size_t)i * (size_t)s->nobj + (size_t)j];
        if (s->p->objs[j].sense == OPTIM_MAXIMIZE) v = -v;
        lo = fmin(lo, v);
        hi = fmax(hi, v);
        any = 1;
      }
      if (!any) break;
      double span = hi - lo;
      if (!(span > 0)) span = fabs(hi) > 0 ? fabs(hi) : 1.0;
      double r = hi + 0.1 * span;
      s->ref[j] = s->p->objs[j].sense == OPTIM_MAXIMIZE ? -r : r;
    }
    if (any) {
      s->has_ref = 1;
      s->ref_source = "initial population";
    }
  }
}

static void reference_in_selection_space(Search *s) {
  if (s->p->alg.method == OPTIM_MINMAX) return;
  for (int j = 0; j < s->nobj; j++)
    s->ref_fs[j] = s->p->objs[j].sense == OPTIM_MAXIMIZE ? -s->ref[j] : s->ref[j];
}

/* hypervolume of the feasible designs of the population (dominated ones add nothing) */
static double pop_hypervolume(Search *s, int *front_size, double *feasible) {
  const Pop *q = &s->pop;
  int m = s->p->alg.method == OPTIM_MINMAX ? s->nobj : s->msel;
  double *pts = malloc(sizeof(double) * (size_t)q->n * (size_t)m);
  int k = 0, nfeas = 0;
  *front_size = 0;
  for (int i = 0; i < q->n; i++) {
    if (s->pareto[i]) (*front_size)++;
    if (q->viol[i] > 0) continue;
    nfeas++;
    if (!pts) continue;
    for (int j = 0; j < m; j++) {
      double v;
      if (s->p->alg.method == OPTIM_MINMAX)
        v = (q->f[(size_t)i * (size_t)s->nobj + (size_t)j] - s->p->objs[j].good) /
            (s->p->objs[j].bad - s->p->objs[j].good);
      else
        v = q->fs[(size_t)i * (size_t)m + (size_t)j];
      pts[(size_t)k * (size_t)m + (size_t)j] = v;
    }
    k++;
  }
  *feasible = (double)nfeas / q->n;
  double hv = NAN;
  if (pts && s->has_ref) hv = optim_hypervolume(k, m, pts, s->ref_fs);
  free(pts);
  return hv;
}

/* ---- checkpoint and search.json ------------------------------------------------------- */

/* FNV-1a over what makes two searches the same: the problem as resolved and the algorithm
 * settings that shape the trajectory (not the budget, which a resumed run may extend) */
static uint64_t fnv(uint64_t h, const void *data, size_t n) {
  const unsigned char *b = data;
  for (size_t i = 0; i < n; i++) {
    h ^= b[i];
    h *= 0x100000001b3ULL;
  }
  return h;
}

/* a string with its terminating NUL, so that consecutive strings cannot run together */
static uint64_t fnv_text(uint64_t h, const char *text) { return fnv(h, text, strlen(text) + 1); }

/* a JSON value as its unformatted text (the member order as written); a NULL value hashes as
 * the empty string */
static uint64_t fnv_json(uint64_t h, const cJSON *json) {
  char *text = json ? cJSON_PrintUnformatted(json) : NULL;
  h = fnv_text(h, text ? text : "");
  cJSON_free(text);
  return h;
}

/* a variable: name, type, bounds, and a choice's values in their order */
static uint64_t signature_variable(uint64_t h, const OptimVariable *v) {
  h = fnv(h, v->name, strlen(v->name));
  h = fnv(h, &v->type, sizeof v->type);
  h = fnv(h, &v->min, sizeof(double));
  h = fnv(h, &v->max, sizeof(double));
  if (v->type != OPTIM_CHOICE) return h;
  h = fnv(h, &v->nvalues, sizeof v->nvalues);
  for (int k = 0; k < v->nvalues; k++) h = fnv_text(h, v->values[k]);
  return h;
}

/* an objective: column, metric, sense, aggregation over the cases (with its quantile and, per
 * case, the case) and the min-max good and bad values */
static uint64_t signature_objective(uint64_t h, const OptimObjective *o) {
  h = fnv(h, o->name, strlen(o->name));
  h = fnv(h, &o->sense, sizeof o->sense);
  h = fnv(h, &o->good, sizeof(double));
  h = fnv(h, &o->bad, sizeof(double));
  h = fnv_text(h, o->metric);
  h = fnv(h, &o->aggregate, sizeof o->aggregate);
  h = fnv(h, &o->q, sizeof(double));
  return fnv(h, &o->case_index, sizeof o->case_index);
}

/* a constraint: column, metric, operator, value, aggregation, or the outcome it asks for */
static uint64_t signature_constraint(uint64_t h, const OptimConstraint *k) {
  h = fnv(h, k->name, strlen(k->name));
  h = fnv_text(h, k->metric);
  h = fnv(h, &k->kind, sizeof k->kind);
  h = fnv(h, &k->value, sizeof(double));
  h = fnv(h, &k->aggregate, sizeof k->aggregate);
  return fnv_text(h, k->outcome);
}

/* a case: its name and the case object as written (scenario, variant, duration, speed, goal,
 * soil, model and the scenario parameters it sets) */
static uint64_t signature_case(uint64_t h, const OptimCase *c) {
  h = fnv_text(h, c->name);
  return fnv_json(h, c->json);
}

static uint64_t problem_signature(const OptimProblem *p) {
  uint64_t h = 0xcbf29ce484222325ULL;
  h = fnv(h, p->benchmark, strlen(p->benchmark));
  for (int i = 0; i < p->nvar; i++) h = signature_variable(h, &p->vars[i]);
  for (int j = 0; j < p->nobj; j++) h = signature_objective(h, &p->objs[j]);
  for (int k = 0; k < p->ncon; k++) h = signature_constraint(h, &p->cons[k]);
  /* a rover problem: the rover and the cases */
  h = fnv_text(h, p->rover);
  h = fnv_json(h, p->rover_json);
  h = fnv(h, &p->ncase, sizeof p->ncase);
  for (int c = 0; c < p->ncase; c++) h = signature_case(h, &p->cases[c]);
  const OptimAlgorithm *a = &p->alg;
  h = fnv(h, &a->method, sizeof a->method);
  h = fnv(h, &a->population, sizeof a->population);
  h = fnv(h, &a->seed, sizeof a->seed);
  h = fnv(h, &a->crossover_prob, sizeof(double));
  h = fnv(h, &a->eta_c, sizeof(double));
  h = fnv(h, &a->mutation_prob, sizeof(double));
  h = fnv(h, &a->eta_m, sizeof(double));
  h = fnv(h, &a->truncation, sizeof a->truncation);
  h = fnv(h, &a->alpha, sizeof(double));
  /* a seeded search: the seeded designs (a search without seeding keeps its signature) */
  if (p->nseed > 0) h = fnv(h, p->seed_x, sizeof(double) * (size_t)p->nseed * (size_t)p->nvar);
  return h;
}

/* a JSON array of n values given as 16 hex digits each, ["...","..."], at b; returns the end.
 * The caller has made room (ckcap) */
static char *put_hex_array(char *b, const char *hex, int n) {
  *b++ = '[';
  for (int i = 0; i < n; i++) {
    if (i) *b++ = ',';
    *b++ = '"';
    memcpy(b, hex + 16 * i, 16);
    b[16] = '"';
    b += 17;
  }
  *b++ = ']';
  return b;
}

/* a literal string at b, moving b past it */
#define PUT_LITERAL(b, lit) (memcpy((b), (lit), sizeof(lit) - 1), (b) += sizeof(lit) - 1)

/* the checkpoint's text into s->ckbuf (ckcap bounds it); returns its length */
static size_t checkpoint_text(Search *s) {
  /* the head: the numbers as printf's %d, %ld and %016llx write them */
  Row r = {s->ckbuf, 0, s->ckcap};
  row_put(&r, "{\"format\":\"roverlab optimize checkpoint\",\"version\":1,\n\"signature\":\"");
  row_hex64(&r, s->signature);
  row_put(&r, "\",\"generation\":");
  row_long(&r, s->generation);
  row_put(&r, ",\"evaluations\":");
  row_long(&r, s->nevals);
  row_put(&r, ",\"failed\":");
  row_long(&r, s->failed);
  row_put(&r, ",\n\"evaluations_csv_bytes\":");
  row_long(&r, s->evals_bytes);
  row_put(&r, ",\"history_csv_bytes\":");
  row_long(&r, s->hist_bytes);
  row_put(&r, ",\n\"rng\":[");
  for (int k = 0; k < 4; k++) {
    row_put(&r, k ? ",\"" : "\"");
    row_hex64(&r, s->rng.s[k]);
    row_char(&r, '"');
  }
  row_put(&r, "],\n\"reference_point\":");
  char *b = s->ckbuf + r.n;
  if (s->has_ref) {
    optim_hex_doubles(s->ref, s->nobj, s->ref_hex);
    b = put_hex_array(b, s->ref_hex, s->nobj);
  } else {
    PUT_LITERAL(b, "null");
  }
  PUT_LITERAL(b, ",\"reference_source\":\"");
  size_t l = strlen(s->ref_source);
  memcpy(b, s->ref_source, l);
  b += l;
  PUT_LITERAL(b, "\",\n\"population\":[\n");
  const Pop *q = &s->pop;
  for (int i = 0; i < s->npop; i++) {
    const char *h = q->hex + (size_t)i * (size_t)q->nhex;
    PUT_LITERAL(b, "{\"x\":");
    b = put_hex_array(b, h, s->nvar);
    PUT_LITERAL(b, ",\"f\":");
    b = put_hex_array(b, h + 16 * s->nvar, s->nobj);
    PUT_LITERAL(b, ",\"g\":");
    b = put_hex_array(b, h + 16 * (s->nvar + s->nobj), s->ncon);
    PUT_LITERAL(b, ",\"status\":");
    b += optim_format_long(b, q->status[i]);
    PUT_LITERAL(b, ",\"outcome\":\"");
    for (const char *c = q->outcome[i]; *c; c++)
      if (*c != '"' && *c != '\\') *b++ = *c;
    if (i + 1 < s->npop) PUT_LITERAL(b, "\"},\n");
    else PUT_LITERAL(b, "\"}\n");
  }
  PUT_LITERAL(b, "]}\n");
  return (size_t)(b - s->ckbuf);
}

/* checkpoint.json: written whole to a temporary file, which then takes its name at once.
 * The temporary file is the checkpoint before last, rewritten in place and exchanged with
 * checkpoint.json (renameat2's RENAME_EXCHANGE) rather than created and renamed over it:
 * ext4 starts writing a file out to disk when it replaces another by rename or is truncated
 * to nothing (its auto_da_alloc), ~70 us of this process's CPU time a checkpoint of 100
 * designs of 30 variables, which was most of what a checkpoint cost. Both files stay open
 * (ck_fd[0] the temporary one, ck_fd[1] checkpoint.json; the exchange swaps them), which
 * saves an open a checkpoint. A kill leaves checkpoint.json whole, the old one or the new.
 * A power cut could leave it a name for data never written (the exchange, unlike a rename
 * over it, does not make ext4 write the file out first), so after a generation of at least
 * CHECKPOINT_SYNC_S the data of the files it counts (evaluations.csv, history.csv, the
 * journal) and its own go to disk before the exchange and the folder after it (fdatasync,
 * fsync): on this machine 0.33 ms in the median and 256 ms at worst over 20, at
 * most 2.6 % of such a generation. Shorter generations (the benchmarks') are cheaper to run
 * again than to force to disk. Where the exchange is not supported, a rename over
 * checkpoint.json. */
#define CHECKPOINT_SYNC_S 10.0
static int write_checkpoint(Search *s, double gen_wall_s) {
  const char *tmp = s->ck_path[0], *fin = s->ck_path[1];
  size_t len = checkpoint_text(s);
  if (s->ck_fd[0] < 0) {
    s->ck_fd[0] = open(tmp, O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (s->ck_fd[0] < 0) return -1;
    s->ck_len[0] = -1; /* unknown: cut to length */
  }
  int fd = s->ck_fd[0];
  size_t done = 0;
  while (done < len) {
    ssize_t w = pwrite(fd, s->ckbuf + done, len - done, (off_t)done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return -1;
    done += (size_t)w;
  }
  /* a shorter text than the file held: cut its end (a longer one has extended it) */
  if ((long)len < s->ck_len[0] || s->ck_len[0] < 0) {
    if (ftruncate(fd, (off_t)len)) return -1;
  }
  s->ck_len[0] = (long)len;
  int sync = gen_wall_s >= CHECKPOINT_SYNC_S;
  if (sync) { /* the files the checkpoint counts first (a resume refuses shorter ones), then it */
    FILE *counted[3] = {s->evals, s->hist, s->arch.journal};
    for (int k = 0; k < 3; k++)
      if (counted[k] && (fflush(counted[k]) || fdatasync(fileno(counted[k])))) return -1;
    if (s->ck_dir < 0) s->ck_dir = open(s->opt->out_dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fdatasync(fd)) return -1;
  }
  if (s->ck_fd[1] >= 0 && renameat2(AT_FDCWD, tmp, AT_FDCWD, fin, RENAME_EXCHANGE) == 0) {
    /* the names swapped: the file written is checkpoint.json, the other the temporary one */
    int t = s->ck_fd[0];
    long l = s->ck_len[0];
    s->ck_fd[0] = s->ck_fd[1];
    s->ck_len[0] = s->ck_len[1];
    s->ck_fd[1] = t;
    s->ck_len[1] = l;
    return sync && s->ck_dir >= 0 ? fsync(s->ck_dir) : 0;
  }
  /* the first checkpoint of this call, or no exchange on this file system: the file written
   * replaces checkpoint.json, the next temporary file is a new one */
  if (rename(tmp, fin)) return -1;
  if (s->ck_fd[1] >= 0) close(s->ck_fd[1]);
  s->ck_fd[1] = s->ck_fd[0];
  s->ck_len[1] = s->ck_len[0];
  s->ck_fd[0] = -1;
  return sync && s->ck_dir >= 0 ? fsync(s->ck_dir) : 0;
}

static int hex_array(const cJSON *a, double *out, int n) {
  if (!cJSON_IsArray(a) || cJSON_GetArraySize(a) != n) return -1;
  int i = 0;
  for (const cJSON *e = a->child; e; e = e->next, i++)
    if (!cJSON_IsString(e) || strlen(e->valuestring) != 16 ||
        optim_parse_hex_double(e->valuestring, &out[i]))
      return -1;
  return 0;
}

static int num_member(const cJSON *o, const char *key, double *v) {
  const cJSON *e = cJSON_GetObjectItemCaseSensitive(o, key);
  if (!cJSON_IsNumber(e)) return -1;
  *v = e->valuedouble;
  return 0;
}

/* reads checkpoint.json back; 0, -1 (unreadable or corrupt) or -2 (another problem) */
static int read_checkpoint(Search *s, long *eb, long *hb, char *err, size_t err_size) {
  const char *path = out_path(s, "checkpoint.json");
  FILE *f = fopen(path, "rb");
  if (!f) {
    snprintf(err, err_size, "%s: cannot open (%s): expected the folder of an interrupted search "
             "(--resume)", path, strerror(errno));
    return -2;
  }
  fseek(f, 0, SEEK_END);
  long len = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *text = len > 0 ? malloc((size_t)len + 1) : NULL;
  if (!text || fread(text, 1, (size_t)len, f) != (size_t)len) {
    free(text);
    fclose(f);
    snprintf(err, err_size, "%s: cannot read", path);
    return -1;
  }
  fclose(f);
  text[len] = 0;
  cJSON *root = cJSON_Parse(text);
  free(text);
  int rc = -1;
  double gen, ne, nfail, e1, h1;
  const cJSON *sig = cJSON_GetObjectItemCaseSensitive(root, "signature");
  const cJSON *rng = cJSON_GetObjectItemCaseSensitive(root, "rng");
  const cJSON *pop = cJSON_GetObjectItemCaseSensitive(root, "population");
  const cJSON *ref = cJSON_GetObjectItemCaseSensitive(root, "reference_point");
  const cJSON *src = cJSON_GetObjectItemCaseSensitive(root, "reference_source");
  char want[17];
  snprintf(want, sizeof want, "%016llx", (unsigned long long)s->signature);
  if (!root || !cJSON_IsString(sig) || num_member(root, "generation", &gen) ||
      num_member(root, "evaluations", &ne) || num_member(root, "failed", &nfail) ||
      num_member(root, "evaluations_csv_bytes", &e1) || num_member(root, "history_csv_bytes", &h1) ||
      !cJSON_IsArray(rng) || cJSON_GetArraySize(rng) != 4 || !cJSON_IsArray(pop)) {
    snprintf(err, err_size, "%s: not a checkpoint of roverlab optimize (corrupt or truncated)", path);
    goto done;
  }
  if (strcmp(sig->valuestring, want) != 0 || cJSON_GetArraySize(pop) != s->npop) {
    snprintf(err, err_size, "%s: written by a search with another problem, seed, seed map or algorithm "
             "setting: expected a checkpoint of %s with seed %llu", path, s->p->file,
             (unsigned long long)s->p->alg.seed);
    rc = -2;
    goto done;
  }
  int i = 0;
  for (const cJSON *e = rng->child; e; e = e->next, i++) {
    if (!cJSON_IsString(e)) goto corrupt;
    s->rng.s[i] = strtoull(e->valuestring, NULL, 16);
  }
  if (cJSON_IsArray(ref)) {
    if (hex_array(ref, s->ref, s->nobj)) goto corrupt;
    s->has_ref = 1;
    if (cJSON_IsString(src) && strcmp(src->valuestring, "initial population") == 0)
      s->ref_source = "initial population";
  }
  i = 0;
  for (const cJSON *m = pop->child; m; m = m->next, i++) {
    Pop *q = &s->pop;
    double st;
    const cJSON *oc = cJSON_GetObjectItemCaseSensitive(m, "outcome");
    if (hex_array(cJSON_GetObjectItemCaseSensitive(m, "x"), q->x + (size_t)i * (size_t)s->nvar, s->nvar) ||
        hex_array(cJSON_GetObjectItemCaseSensitive(m, "f"), q->f + (size_t)i * (size_t)s->nobj, s->nobj) ||
        hex_array(cJSON_GetObjectItemCaseSensitive(m, "g"), q->g + (size_t)i * (size_t)s->ncon, s->ncon) ||
        num_member(m, "status", &st) || !cJSON_IsString(oc))
      goto corrupt;
    q->status[i] = (int)st;
    snprintf(q->outcome[i], OPTIM_OUTCOME_MAX, "%s", oc->valuestring);
    int ok = q->status[i] == OPTIM_OK;
    double v = 0;
    for (int k = 0; k < s->ncon; k++) v += q->g[(size_t)i * (size_t)s->ncon + (size_t)k];
    q->viol[i] = ok ? v : INFINITY;
    selection_values(s, q->f + (size_t)i * (size_t)s->nobj, ok, q->fs + (size_t)i * (size_t)s->msel);
    pop_hex(s, q, i);
  }
  s->generation = (int)gen;
  s->nevals = (long)ne;
  s->failed = (long)nfail;
  *eb = (long)e1;
  *hb = (long)h1;
  rc = 0;
  goto done;
corrupt:
  snprintf(err, err_size, "%s: not a checkpoint of roverlab optimize (corrupt or truncated)", path);
  rc = -1;
done:
  cJSON_Delete(root);
  return rc;
}

static const char *const k_type_names[] = {"continuous", "integer", "choice"};
static const char *const k_agg_names[] = {"worst", "mean", "per_case", "quantile"};

/* search.json: the problem as the search resolved it */
static int write_search_json(Search *s) {
  const OptimProblem *p = s->p;
  cJSON *root = cJSON_CreateObject();
  cJSON_AddStringToObject(root, "problem", p->file);
  cJSON_AddStringToObject(root, "name", p->name);
  if (p->benchmark[0]) cJSON_AddStringToObject(root, "benchmark", p->benchmark);
  cJSON_AddStringToObject(root, "method", p->alg.method == OPTIM_MINMAX ? "minmax" : "nsga2");
  cJSON *vars = cJSON_AddArrayToObject(root, "variables");
  for (int i = 0; i < p->nvar; i++) {
    const OptimVariable *v = &p->vars[i];
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "name", v->name);
    cJSON_AddStringToObject(o, "type", k_type_names[v->type]);
    if (v->type == OPTIM_CHOICE) {
      cJSON *vals = cJSON_AddArrayToObject(o, "values");
      for (int k = 0; k < v->nvalues; k++) cJSON_AddItemToArray(vals, cJSON_CreateString(v->values[k]));
    } else {
      cJSON_AddNumberToObject(o, "min", v->min);
      cJSON_AddNumberToObject(o, "max", v->max);
    }
    cJSON_AddItemToArray(vars, o);
  }
  cJSON *objs = cJSON_AddArrayToObject(root, "objectives");
  for (int j = 0; j < p->nobj; j++) {
    const OptimObjective *o = &p->objs[j];
    cJSON *e = cJSON_CreateObject();
    cJSON_AddStringToObject(e, "name", o->name);
    cJSON_AddStringToObject(e, "metric", o->metric);
    cJSON_AddStringToObject(e, "sense", o->sense == OPTIM_MAXIMIZE ? "max" : "min");
    if (!p->benchmark[0]) cJSON_AddStringToObject(e, "aggregate", k_agg_names[o->aggregate]);
    if (o->aggregate == OPTIM_QUANTILE) cJSON_AddNumberToObject(e, "q", o->q);
    if (o->case_index >= 0) cJSON_AddStringToObject(e, "case", p->cases[o->case_index].name);
    if (o->has_good_bad) {
      cJSON_AddNumberToObject(e, "good", o->good);
      cJSON_AddNumberToObject(e, "bad", o->bad);
    }
    cJSON_AddItemToArray(objs, e);
  }
  cJSON *cons = cJSON_AddArrayToObject(root, "constraints");
  for (int k = 0; k < p->ncon; k++) {
    const OptimConstraint *c = &p->cons[k];
    cJSON *e = cJSON_CreateObject();
    cJSON_AddStringToObject(e, "name", c->name);
    if (c->kind == OPTIM_OUTCOME) {
      cJSON_AddStringToObject(e, "outcome", c->outcome);
    } else {
      cJSON_AddStringToObject(e, "metric", c->metric);
      cJSON_AddStringToObject(e, "op", c->kind == OPTIM_GE ? ">=" : "<=");
      if (!p->benchmark[0]) {
        cJSON_AddNumberToObject(e, "value", c->value);
        cJSON_AddStringToObject(e, "aggregate", k_agg_names[c->aggregate]);
      }
    }
    cJSON_AddItemToArray(cons, e);
  }
  cJSON *cases = cJSON_AddArrayToObject(root, "cases");
  for (int k = 0; k < p->ncase; k++) cJSON_AddItemToArray(cases, cJSON_CreateString(p->cases[k].name));
  cJSON *alg = cJSON_AddObjectToObject(root, "algorithm");
  cJSON_AddNumberToObject(alg, "population", p->alg.population);
  cJSON_AddNumberToObject(alg, "evaluations", (double)p->alg.evaluations);
  cJSON_AddNumberToObject(alg, "generations", (double)(p->alg.evaluations / p->alg.population));
  cJSON_AddNumberToObject(alg, "seed", (double)p->alg.seed);
  cJSON_AddNumberToObject(alg, "crossover_prob", p->alg.crossover_prob);
  cJSON_AddNumberToObject(alg, "eta_c", p->alg.eta_c);
  cJSON_AddNumberToObject(alg, "mutation_prob", p->alg.mutation_prob);
  cJSON_AddNumberToObject(alg, "eta_m", p->alg.eta_m);
  cJSON_AddNumberToObject(alg, "time_limit_s", p->alg.time_limit_s);
  cJSON_AddStringToObject(alg, "truncation", p->alg.method == OPTIM_MINMAX ? "min-max criterion"
                          : s->msel >= 3 ? "NSGA-III reference directions"
                          : p->alg.truncation == OPTIM_TRUNCATE_HYPERVOLUME ? "hypervolume" : "crowding");
  if (s->nref) cJSON_AddNumberToObject(alg, "reference_directions", s->nref);
  /* the hypervolume's space and reference point */
  cJSON *hv = cJSON_AddObjectToObject(root, "hypervolume");
  if (p->alg.method == OPTIM_MINMAX) {
    cJSON_AddStringToObject(hv, "space", "criteria (f - good) / (bad - good)");
    cJSON *r = cJSON_AddArrayToObject(hv, "reference_point");
    for (int j = 0; j < s->nobj; j++) cJSON_AddItemToArray(r, cJSON_CreateNumber(1.0));
    cJSON_AddStringToObject(hv, "source", "the bad values");
  } else {
    cJSON_AddStringToObject(hv, "space", "objectives");
    if (s->has_ref) {
      cJSON *r = cJSON_AddArrayToObject(hv, "reference_point");
      for (int j = 0; j < s->nobj; j++) cJSON_AddItemToArray(r, cJSON_CreateNumber(s->ref[j]));
    } else {
      cJSON_AddNullToObject(hv, "reference_point");
    }
    cJSON_AddStringToObject(hv, "source", s->ref_source);
  }
  return optim_write_json(root, out_path(s, "search.json"));
}

int optim_write_json(cJSON *root, const char *path) {
  char *text = cJSON_Print(root);
  cJSON_Delete(root);
  if (!text) return -1;
  FILE *f = fopen(path, "w");
  int rc = -1;
  if (f) {
    fputs(text, f);
    fputc('\n', f);
    int bad = ferror(f);
    rc = (fclose(f) || bad) ? -1 : 0;
  }
  free(text);
  return rc;
}

/* ---- pareto.csv ----------------------------------------------------------------------- */

/* qsort has no context pointer: each row carries its search */
typedef struct ParetoRow {
  const Search *s;
  int i;
} ParetoRow;

static int pareto_cmp(const void *a, const void *b) {
  const ParetoRow *x = a, *y = b;
  const Search *s = x->s;
  const Pop *q = &s->pop;
  for (int j = 0; j < s->msel; j++) {
    double u = q->fs[(size_t)x->i * (size_t)s->msel + (size_t)j];
    double v = q->fs[(size_t)y->i * (size_t)s->msel + (size_t)j];
    if (u < v) return -1;
    if (u > v) return 1;
  }
  int c = memcmp(q->x + (size_t)x->i * (size_t)s->nvar, q->x + (size_t)y->i * (size_t)s->nvar,
                 sizeof(double) * (size_t)s->nvar);
  if (c) return c;
  return (x->i > y->i) - (x->i < y->i);
}

/* the first front of the final population, each design once, by the first objective */
static int write_pareto(Search *s, int *front_size) {
  Pop *q = &s->pop;
  ParetoRow *rows = malloc(sizeof *rows * (size_t)q->n);
  if (!rows) return -1;
  int k = 0;
  for (int i = 0; i < q->n; i++)
    if (s->pareto[i]) rows[k++] = (ParetoRow){s, i};
  qsort(rows, (size_t)k, sizeof *rows, pareto_cmp);
  FILE *f = fopen(out_path(s, "pareto.csv"), "w");
  if (!f) {
    free(rows);
    return -1;
  }
  write_header(s, f, 0);
  int written = 0;
  for (int t = 0; t < k; t++) {
    int i = rows[t].i;
    if (t > 0 && memcmp(q->x + (size_t)i * (size_t)s->nvar, q->x + (size_t)rows[t - 1].i * (size_t)s->nvar,
                        sizeof(double) * (size_t)s->nvar) == 0)
      continue;
    write_design(s, f, q->x + (size_t)i * (size_t)s->nvar);
    for (int j = 0; j < s->nobj; j++) {
      csv_num(f, q->f[(size_t)i * (size_t)s->nobj + (size_t)j]);
      fputc(',', f);
    }
    if (s->p->alg.method == OPTIM_MINMAX) {
      csv_num(f, q->fs[i]);
      fputc(',', f);
    }
    csv_num(f, q->viol[i]);
    fputc(',', f);
    csv_text(f, q->outcome[i]);
    fputc('\n', f);
    written++;
  }
  free(rows);
  *front_size = written;
  int bad = ferror(f);
  return (fclose(f) || bad) ? -1 : 0;
}

/* ---- the run -------------------------------------------------------------------------- */

OptimRunOptions optim_run_options_default(void) {
  OptimRunOptions o;
  memset(&o, 0, sizeof o);
  return o;
}

static void search_free(Search *s) {
  pop_free(&s->pop);
  pop_free(&s->kids);
  pop_free(&s->all);
  free(s->lo);
  free(s->hi);
  free(s->nvalues);
  free(s->rank);
  free(s->prank);
  free(s->pareto);
  free(s->hs);
  free(s->crowd);
  free(s->order);
  free(s->chosen);
  free(s->refdirs);
  free(s->ref);
  free(s->ref_fs);
  free(s->entry_of);
  free(s->rowbuf);
  free(s->ckbuf);
  free(s->ref_hex);
  free(s->kid_slot);
  free(s->kid_hash);
  for (int t = 0; t < 2; t++)
    if (s->ck_fd[t] >= 0) close(s->ck_fd[t]);
  if (s->ck_dir >= 0) close(s->ck_dir);
  free(s->todo_hex);
  free(s->todo_of);
  free(s->todo);
  free(s->todo_x);
  if (s->todo_out) {
    for (int i = 0; i < s->npop; i++) free(s->todo_out[i].detail);
    free(s->todo_out[0].f);
  }
  free(s->todo_out);
  optim_sort_work_free(&s->sw);
  optim_archive_free(&s->arch);
  optim_pool_free(s->pool);
  if (s->evals) fclose(s->evals);
  if (s->hist) fclose(s->hist);
  free(s->evals_buf); /* after the streams that used them */
  free(s->hist_buf);
}

static int search_alloc(Search *s) {
  int n = s->npop, n2 = 2 * n;
  s->lo = malloc(sizeof(double) * (size_t)s->nvar);
  s->hi = malloc(sizeof(double) * (size_t)s->nvar);
  s->nvalues = calloc((size_t)s->nvar, sizeof(int));
  s->rank = malloc(sizeof(int) * (size_t)n2);
  s->prank = malloc(sizeof(int) * (size_t)n);
  s->pareto = malloc((size_t)n);
  s->hs = malloc(sizeof(double) * (size_t)n2 * (size_t)s->msel);
  s->crowd = malloc(sizeof(double) * (size_t)n2);
  s->order = malloc(sizeof(int) * (size_t)n2);
  s->chosen = malloc(sizeof(int) * (size_t)n2);
  s->ref = calloc((size_t)s->nobj, sizeof(double));
  s->ref_fs = calloc((size_t)s->nobj, sizeof(double));
  s->entry_of = malloc(sizeof(long) * (size_t)n);
  s->todo = malloc(sizeof(long) * (size_t)n);
  s->todo_x = malloc(sizeof(double) * (size_t)n * (size_t)s->nvar);
  s->todo_out = calloc((size_t)n, sizeof *s->todo_out);
  /* numbers take at most 48 bytes each, texts up to twice their length when quoted */
  s->rowcap = 48 * (size_t)(s->nvar + s->nobj + s->ncon + 4) + (size_t)s->nvar * OPTIM_NAME_MAX +
              2 * (OPTIM_DETAIL_MAX + OPTIM_OUTCOME_MAX + 240) + 64;
  s->rowbuf = malloc(s->rowcap);
  /* the checkpoint: its head (under 500 bytes and the reference point), then per design at
   * most 19 bytes a value and 90 for the rest of its line (outcome included) */
  s->ckcap = 2048 + 19 * (size_t)s->nobj +
             (size_t)n * (19 * (size_t)(s->nvar + s->nobj + s->ncon) + OPTIM_OUTCOME_MAX + 128);
  s->ckbuf = malloc(s->ckcap);
  s->evals_buf = malloc(OPTIM_TABLE_BUFFER);
  s->hist_buf = malloc(OPTIM_TABLE_BUFFER);
  s->ref_hex = malloc(16 * (size_t)s->nobj + 1);
  for (s->kid_nslot = 16; s->kid_nslot < 2 * n; s->kid_nslot *= 2) {}
  s->kid_slot = malloc(sizeof(int) * (size_t)s->kid_nslot);
  s->kid_hash = malloc(sizeof(uint64_t) * (size_t)n);
  s->todo_hex = malloc((size_t)n * 16 * (size_t)(s->nvar + s->nobj + s->ncon) + 1);
  s->todo_of = malloc(sizeof(int) * (size_t)n);
  if (!s->lo || !s->hi || !s->nvalues || !s->rank || !s->prank || !s->pareto || !s->hs || !s->crowd || !s->order || !s->chosen || !s->ref ||
      !s->ref_fs || !s->entry_of || !s->rowbuf || !s->todo || !s->todo_x || !s->todo_out ||
      !s->ckbuf || !s->ref_hex || !s->kid_slot || !s->kid_hash || !s->todo_hex || !s->todo_of || !s->evals_buf || !s->hist_buf)
    return -1;
  double *fg = malloc(sizeof(double) * (size_t)n * (size_t)(s->nobj + s->ncon));
  if (!fg) return -1;
  for (int i = 0; i < n; i++) {
    s->todo_out[i].f = fg + (size_t)i * (size_t)(s->nobj + s->ncon);
    s->todo_out[i].g = s->todo_out[i].f + s->nobj;
  }
  if (pop_alloc(&s->pop, n, s->nvar, s->nobj, s->msel, s->ncon) ||
      pop_alloc(&s->kids, n, s->nvar, s->nobj, s->msel, s->ncon) ||
      pop_alloc(&s->all, n2, s->nvar, s->nobj, s->msel, s->ncon) ||
      optim_sort_work_init(&s->sw, n2) ||
      optim_archive_init(&s->arch, s->nvar, s->nobj, s->ncon,
                         s->p->alg.evaluations < (1L << 20) ? s->p->alg.evaluations : (1L << 20)))
    return -1;
  for (int i = 0; i < s->nvar; i++) {
    s->lo[i] = s->p->vars[i].min;
    s->hi[i] = s->p->vars[i].max;
    if (s->p->vars[i].type == OPTIM_CHOICE) {
      s->nvalues[i] = s->p->vars[i].nvalues;
      s->nchoice++;
    }
  }
  /* NSGA-III's directions: the most divisions whose count fits the population */
  if (s->msel >= 3) {
    int p = 1;
    while (optim_das_dennis(s->msel, p + 1, NULL, 0) <= n) p++;
    s->nref = optim_das_dennis(s->msel, p, NULL, 0);
    s->refdirs = malloc(sizeof(double) * (size_t)s->nref * (size_t)s->msel);
    if (!s->refdirs) return -1;
    optim_das_dennis(s->msel, p, s->refdirs, s->nref);
  }
  return 0;
}

/* the end of a generation: figures, history row, progress, checkpoint */
static int end_generation(Search *s, int resumed, double t_gen, long evals_gen, OptimRunSummary *sum) {
  int front;
  double feas;
  double hv = pop_hypervolume(s, &front, &feas);
  double t = now_s();
  double rate = (t - t_gen) > 0 ? evals_gen / (t - t_gen) : 0;
  long budget = (s->p->alg.evaluations / s->npop) * s->npop;
  double overall = (t - s->t0) > 0 ? (s->nevals - s->evals_at_start) / (t - s->t0) : 0;
  double eta = overall > 0 ? (budget - s->nevals) / overall : 0;
  if (!resumed) {
    char row[160];
    int n = snprintf(row, sizeof row, "%d,%ld,%.6g,", s->generation, s->nevals, feas);
    n += num17_text(row + n, hv);
    n += snprintf(row + n, sizeof row - (size_t)n, ",%d,%.6g\n", front, rate);
    fwrite(row, 1, (size_t)n, s->hist);
    s->hist_bytes += n;
    if (fflush(s->hist) || ferror(s->hist)) s->write_error = 1;
    double t1 = cpu_now_s();
    if (write_checkpoint(s, t - t_gen)) s->write_error = 1;
    s->checkpoint_s += cpu_now_s() - t1;
  }
  sum->generations = s->generation + 1;
  sum->eval_s = s->eval_s;
  sum->cpu_s = cpu_now_s() - s->cpu0;
  sum->journal_s = s->journal_s;
  sum->tables_s = s->tables_s;
  sum->checkpoint_s = s->checkpoint_s;
  sum->front_size = front;
  sum->hypervolume = hv;
  if (s->opt->progress) {
    OptimProgress pr = {s->generation, s->nevals, budget, feas, hv, front,
                        resumed ? 0 : rate, eta, resumed};
    s->opt->progress(s->opt->user, &pr);
  }
  return s->write_error ? -1 : 0;
}

/* opens evaluations.csv and history.csv fresh (with headers) or cut back to the checkpoint */
static int open_tables(Search *s, int resume, long eb, long hb, char *err, size_t err_size) {
  const char *names[2] = {"evaluations.csv", "history.csv"};
  long cut[2] = {eb, hb};
  FILE **fp[2] = {&s->evals, &s->hist};
  for (int t = 0; t < 2; t++) {
    const char *path = out_path(s, names[t]);
    FILE *f = fopen(path, resume ? "r+" : "w");
    /* (before any I/O; setvbuf without a buffer of ours keeps stdio's default size, a page) */
    if (f) setvbuf(f, t ? s->hist_buf : s->evals_buf, _IOFBF, OPTIM_TABLE_BUFFER);
    struct stat st;
    if (f && resume && fstat(fileno(f), &st) == 0 && st.st_size < cut[t]) {
      /* never written out whole (a crash of the machine, not of the search): cutting "back"
       * would pad it with zeros */
      snprintf(err, err_size, "%s: %lld bytes, shorter than the %ld its checkpoint counts: "
               "cannot resume (start the search again)", path, (long long)st.st_size, cut[t]);
      fclose(f);
      return -1;
    }
    if (!f || (resume && (ftruncate(fileno(f), cut[t]) || fseek(f, cut[t], SEEK_SET)))) {
      snprintf(err, err_size, "%s: cannot %s (%s)", path, resume ? "resume" : "write", strerror(errno));
      if (f) fclose(f);
      return -1;
    }
    *fp[t] = f;
  }
  s->evals_bytes = eb;
  s->hist_bytes = hb;
  if (!resume) {
    write_header(s, s->evals, 1);
    fputs("generation,evaluations,feasible_fraction,hypervolume,front_size,evals_per_s\n", s->hist);
    s->evals_bytes = ftell(s->evals);
    s->hist_bytes = ftell(s->hist);
  }
  return 0;
}

static int mkdir_p(const char *dir) {
  char buf[1024];
  snprintf(buf, sizeof buf, "%s", dir);
  for (char *c = buf + 1; *c; c++) {
    if (*c != '/') continue;
    *c = 0;
    if (mkdir(buf, 0777) && errno != EEXIST) return -1;
    *c = '/';
  }
  if (mkdir(buf, 0777) && errno != EEXIST) return -1;
  return 0;
}

int optim_run(const OptimProblem *p, const OptimEvaluator *ev, const OptimRunOptions *opt,
              OptimRunSummary *summary, char *err, size_t err_size) {
  OptimRunSummary sum_local;
  OptimRunSummary *sum = summary ? summary : &sum_local;
  memset(sum, 0, sizeof *sum);
  if (ev->nvar != p->nvar || ev->nobj != p->nobj || ev->ncon != p->ncon) {
    snprintf(err, err_size, "%s: the evaluator has %d variables, %d objectives and %d constraints, "
             "the problem %d, %d and %d", p->file, ev->nvar, ev->nobj, ev->ncon, p->nvar, p->nobj, p->ncon);
    return 2;
  }
  if (p->seed_map[0] && !p->seed_loaded) {
    snprintf(err, err_size, "%s: $.seed.map: %s not read: expected optim_seed_load before the run",
             p->file, p->seed_map);
    return 2;
  }
  Search s;
  memset(&s, 0, sizeof s);
  s.p = p;
  s.ev = ev;
  s.opt = opt;
  s.nvar = p->nvar;
  s.nobj = p->nobj;
  s.ncon = p->ncon;
  s.msel = p->alg.method == OPTIM_MINMAX ? 1 : p->nobj;
  s.npop = p->alg.population;
  /* with two objectives; NSGA-III normalises by its own extreme points */
  s.alpha = (s.msel == 2) ? p->alg.alpha : 0;
  s.ref_source = "initial population";
  s.signature = problem_signature(p);
  s.ck_fd[0] = s.ck_fd[1] = s.ck_dir = -1;
  snprintf(s.ck_path[0], sizeof s.ck_path[0], "%s/checkpoint.json.tmp", opt->out_dir);
  snprintf(s.ck_path[1], sizeof s.ck_path[1], "%s/checkpoint.json", opt->out_dir);
  s.t0 = now_s();
  s.cpu0 = cpu_now_s();
  int rc = 1;
  if (search_alloc(&s)) {
    snprintf(err, err_size, "out of memory");
    goto done;
  }
  if (mkdir_p(opt->out_dir)) {
    snprintf(err, err_size, "%s: cannot create the folder (%s)", opt->out_dir, strerror(errno));
    goto done;
  }
  optim_rng_seed(&s.rng, p->alg.seed);
  if (p->alg.method == OPTIM_MINMAX) {
    s.has_ref = 1;
    s.ref_source = "the bad values";
    for (int j = 0; j < s.nobj; j++) s.ref[j] = s.ref_fs[j] = 1.0;
  } else if (p->alg.has_reference) {
    s.has_ref = 1;
    s.ref_source = p->alg.has_reference == 2 ? "problem" : "benchmark";
    memcpy(s.ref, p->alg.reference, sizeof(double) * (size_t)s.nobj);
  }
  int generations = (int)(p->alg.evaluations / s.npop);
  int resumed = 0, recover = 0;
  long eb = 0, hb = 0;
  if (opt->resume) {
    /* killed before the first checkpoint: start again, with the journal's evaluations */
    struct stat st;
    if (stat(out_path(&s, "checkpoint.json"), &st) && stat(out_path(&s, "evaluations.journal"), &st) == 0) {
      recover = 1;
    } else {
      int r = read_checkpoint(&s, &eb, &hb, err, err_size);
      if (r) {
        rc = r == -2 ? 2 : 1;
        goto done;
      }
      resumed = 1;
    }
  }
  reference_in_selection_space(&s);
  if (open_tables(&s, resumed, eb, hb, err, err_size) ||
      optim_archive_open(&s.arch, out_path(&s, "evaluations.journal"), resumed || recover, err, err_size))
    goto done;
  /* a pareto.csv left by an earlier search would pass for this one's until it ends */
  remove(out_path(&s, "pareto.csv"));
  s.evals_at_start = s.nevals;
#ifdef ROVERLAB_HAVE_MPI
  if (opt->mpi_size > 1) s.pool = optim_pool_create_mpi(ev, opt->mpi_size, err, err_size);
  else
#endif
  s.pool = optim_pool_create(ev, opt->jobs, p->alg.time_limit_s, err, err_size);
  if (!s.pool) goto done;
  if (write_search_json(&s)) {
    snprintf(err, err_size, "%s: cannot write", out_path(&s, "search.json"));
    goto done;
  }
  int stop_at = opt->stop_after_generations;
  int done_here = 0;
  if (!resumed) {
    /* generation 0: a Latin hypercube sample, its first designs seeded from a map */
    double tg = now_s();
    latin_hypercube(&s);
    seed_from_map(&s);
    if (evaluate_pop(&s, &s.pop, err, err_size)) goto done;
    rank_pop(&s);
    if (!s.has_ref) {
      derive_reference(&s);
      reference_in_selection_space(&s);
      if (s.has_ref && write_search_json(&s)) s.write_error = 1;
    }
    if (end_generation(&s, 0, tg, s.npop, sum)) goto write_failed;
    done_here++;
  } else {
    rank_pop(&s);
    if (end_generation(&s, 1, s.t0, 0, sum)) goto write_failed;
  }
  while (s.generation + 1 < generations) {
    if (stop_at && done_here >= stop_at) {
      rc = 0;
      sum->evaluations = s.nevals;
      sum->evaluated = s.evaluated;
      sum->failed = s.failed;
      sum->elapsed_s = now_s() - s.t0;
      goto done; /* as if killed here: no pareto.csv */
    }
    double tg = now_s();
    s.generation++;
    make_children(&s);
    if (evaluate_pop(&s, &s.kids, err, err_size)) goto done;
    if (survive(&s)) {
      snprintf(err, err_size, "out of memory");
      goto done;
    }
    if (!s.has_ref) {
      derive_reference(&s);
      reference_in_selection_space(&s);
      if (s.has_ref && write_search_json(&s)) s.write_error = 1;
    }
    if (end_generation(&s, 0, tg, s.npop, sum)) goto write_failed;
    done_here++;
  }
  int front = 0;
  if (write_pareto(&s, &front)) goto write_failed;
  /* the checkpoint before last, kept for the exchange: not one of the search's files */
  remove(out_path(&s, "checkpoint.json.tmp"));
  sum->front_size = front;
  sum->evaluations = s.nevals;
  sum->evaluated = s.evaluated;
  sum->failed = s.failed;
  sum->elapsed_s = now_s() - s.t0;
  rc = 0;
  goto done;
write_failed:
  snprintf(err, err_size, "%s: write error (%s)", opt->out_dir, strerror(errno));
  rc = 1;
done:
  search_free(&s);
  return rc;
}
