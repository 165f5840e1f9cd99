/* archive.h - every evaluation of a search, keyed by the design's exact bit pattern: the
 * cache that keeps a search from evaluating a design twice, and its journal on disk, from
 * which a resumed search recovers the evaluations an interrupted one had finished. */
#ifndef ROVERLAB_OPTIM_ARCHIVE_H
#define ROVERLAB_OPTIM_ARCHIVE_H
#include <stdio.h>

#include "internal.h"

/* one design's result, compact: a search keeps one per evaluation (the objectives and
 * constraints are in the archive's arrays f and g, optim_archive_f and optim_archive_g) */
typedef struct OptimEntry {
  long index;         /* the evaluation number of the design's first evaluation */
  int done;           /* result present (0 while the evaluation is under way) */
  OptimStatus status;
  char outcome[OPTIM_OUTCOME_MAX];
  char *reason; /* why it failed (heap, at most OPTIM_REASON_MAX - 1 bytes), NULL for none */
  char *detail; /* the evaluator's detail (heap), NULL for none */
} OptimEntry;

/* the size of OptimEval's reason: the longest reason an entry keeps, with its NUL */
#define OPTIM_REASON_MAX sizeof(((OptimEval *)0)->reason)

typedef struct OptimArchive {
  int nvar, nobj, ncon;
  long n, cap;       /* entries */
  OptimEntry *entry;
  double *x, *f, *g; /* per entry: nvar, nobj, ncon values */
  long *slot;        /* open-addressing table of entry numbers, -1 empty */
  long nslot;
  FILE *journal;
  char *line; /* one journal line being built */
  size_t line_cap;
  char *journal_buf; /* the journal stream's buffer, OPTIM_JOURNAL_BUFFER bytes */
} OptimArchive;

/* the journal's stdio buffer [bytes]: a generation of 100 lines of 30-odd values fits, so
 * between flushes it is written in few system calls */
#define OPTIM_JOURNAL_BUFFER (1 << 17)

/* entry k's objectives and constraints */
static inline double *optim_archive_f(const OptimArchive *a, long k) { return a->f + (size_t)k * (size_t)a->nobj; }
static inline double *optim_archive_g(const OptimArchive *a, long k) { return a->g + (size_t)k * (size_t)a->ncon; }

/* an empty archive with room for `expect` entries (it grows beyond) */
int optim_archive_init(OptimArchive *a, int nvar, int nobj, int ncon, long expect);
void optim_archive_free(OptimArchive *a);
/* the hash of a design's n values, from their bits (the archive's table uses it) */
uint64_t optim_archive_hash(const double *x, int n);
/* the entry of design x, or -1 */
long optim_archive_find(const OptimArchive *a, const double *x);
/* a new entry for x (not yet evaluated), or -1 when out of memory; pointers into the
 * archive (entries, optim_archive_f, optim_archive_g) stay valid until the next add */
long optim_archive_add(OptimArchive *a, const double *x, long index);
/* the same with h = optim_archive_hash(x, nvar) known (a design looked up more than once) */
long optim_archive_find_hashed(const OptimArchive *a, const double *x, uint64_t h);
long optim_archive_add_hashed(OptimArchive *a, const double *x, long index, uint64_t h);
/* appends entry k to the journal and flushes it when `flush` (0, or -1 on a write error);
 * hex receives the 16 hex digits of each of its x, f and g (16 (nvar + nobj + ncon) bytes,
 * no NUL), the text the journal holds */
int optim_archive_journal(OptimArchive *a, long k, char *hex, int flush);
/* writes out what the journal's buffer holds (0, or -1 on a write error) */
int optim_archive_flush(OptimArchive *a);
/* opens the journal at path: loads its complete lines into the archive when `load` (and cuts a
 * torn last line), else starts it empty. 0, or -1 with err filled. */
int optim_archive_open(OptimArchive *a, const char *path, int load, char *err, size_t err_size);

/* exact text of a double: its 64 bits as 16 hex digits, and back (0, or -1 if malformed) */
void optim_hex_double(double v, char out[17]);
/* the same for n doubles, 16 digits each, one after the other (16 n bytes, no NUL) */
void optim_hex_doubles(const double *v, int n, char *out);
int optim_parse_hex_double(const char *s, double *v);

#endif
