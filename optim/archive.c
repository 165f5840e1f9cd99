/* archive.c - the evaluation cache (a hash table on the bits of x) and its journal: one line
 * per finished evaluation, written as it arrives, so that a search killed mid-generation
 * repeats none of the evaluations it finished. Line format (fields separated by one space,
 * the texts by tabs): index status x[0..nvar) f[0..nobj) g[0..ncon) as 16 hex digits each,
 * then TAB outcome TAB reason TAB detail. */
#include "archive.h"

#include <errno.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* "00" to "ff": a byte's two hex digits */
static const char k_hex_pairs[513] =
    "000102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1f"
    "202122232425262728292a2b2c2d2e2f303132333435363738393a3b3c3d3e3f"
    "404142434445464748494a4b4c4d4e4f505152535455565758595a5b5c5d5e5f"
    "606162636465666768696a6b6c6d6e6f707172737475767778797a7b7c7d7e7f"
    "808182838485868788898a8b8c8d8e8f909192939495969798999a9b9c9d9e9f"
    "a0a1a2a3a4a5a6a7a8a9aaabacadaeafb0b1b2b3b4b5b6b7b8b9babbbcbdbebf"
    "c0c1c2c3c4c5c6c7c8c9cacbcccdcecfd0d1d2d3d4d5d6d7d8d9dadbdcdddedf"
    "e0e1e2e3e4e5e6e7e8e9eaebecedeeeff0f1f2f3f4f5f6f7f8f9fafbfcfdfeff";

void optim_hex_doubles(const double *v, int n, char *out) {
  for (int i = 0; i < n; i++, out += 16) {
    uint64_t u;
    memcpy(&u, &v[i], sizeof u);
    for (int b = 7; b >= 0; b--, u >>= 8) memcpy(out + 2 * b, k_hex_pairs + 2 * (u & 0xff), 2);
  }
}

void optim_hex_double(double v, char out[17]) {
  optim_hex_doubles(&v, 1, out);
  out[16] = 0;
}

int optim_parse_hex_double(const char *s, double *v) {
  uint64_t u = 0;
  for (int i = 0; i < 16; i++) {
    char c = s[i];
    int d = (c >= '0' && c <= '9') ? c - '0' : (c >= 'a' && c <= 'f') ? c - 'a' + 10 : -1;
    if (d < 0) return -1;
    u = (u << 4) | (uint64_t)d;
  }
  memcpy(v, &u, sizeof u);
  return 0;
}

/* the design's 64-bit words mixed into two lanes, the even words into one and the odd into
 * the other (a multiply and an xorshift a word: the lanes' chains of multiplications run side
 * by side), then the two mixed by splitmix64's finaliser (Steele et al. 2014) */
uint64_t optim_archive_hash(const double *x, int n) {
  uint64_t h0 = 0x9e3779b97f4a7c15ULL, h1 = 0xd1b54a32d192ed03ULL;
  int i = 0;
  for (; i + 1 < n; i += 2) {
    uint64_t u0, u1;
    memcpy(&u0, &x[i], sizeof u0);
    memcpy(&u1, &x[i + 1], sizeof u1);
    h0 = (h0 ^ u0) * 0xbf58476d1ce4e5b9ULL;
    h1 = (h1 ^ u1) * 0x94d049bb133111ebULL;
    h0 ^= h0 >> 29;
    h1 ^= h1 >> 32;
  }
  if (i < n) {
    uint64_t u;
    memcpy(&u, &x[i], sizeof u);
    h0 = (h0 ^ u) * 0xbf58476d1ce4e5b9ULL;
    h0 ^= h0 >> 29;
  }
  uint64_t h = h0 ^ ((h1 << 23) | (h1 >> 41)) ^ (uint64_t)n;
  h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ULL;
  h = (h ^ (h >> 27)) * 0x94d049bb133111ebULL;
  return h ^ (h >> 31);
}

static int grow(OptimArchive *a, long cap);

int optim_archive_init(OptimArchive *a, int nvar, int nobj, int ncon, long expect) {
  memset(a, 0, sizeof *a);
  a->nvar = nvar;
  a->nobj = nobj;
  a->ncon = ncon;
  a->nslot = 1024;
  while (a->nslot < 2 * expect) a->nslot *= 2;
  if (expect > 0 && grow(a, expect)) return -1;
  a->slot = malloc(sizeof(long) * (size_t)a->nslot);
  /* a journal line: two numbers, 17 bytes a value, outcome, reason, detail, tabs, newline */
  a->line_cap = 64 + 17 * (size_t)(nvar + nobj + ncon) + OPTIM_OUTCOME_MAX + OPTIM_REASON_MAX +
                OPTIM_DETAIL_MAX;
  a->line = malloc(a->line_cap);
  a->journal_buf = malloc(OPTIM_JOURNAL_BUFFER);
  if (!a->slot || !a->line || !a->journal_buf) return -1;
  for (long s = 0; s < a->nslot; s++) a->slot[s] = -1;
  return 0;
}

void optim_archive_free(OptimArchive *a) {
  for (long k = 0; k < a->n; k++) {
    free(a->entry[k].reason);
    free(a->entry[k].detail);
  }
  free(a->entry);
  free(a->x);
  free(a->f);
  free(a->g);
  free(a->slot);
  free(a->line);
  if (a->journal) fclose(a->journal);
  free(a->journal_buf); /* after the stream that used it */
  memset(a, 0, sizeof *a);
}

long optim_archive_find(const OptimArchive *a, const double *x) {
  return optim_archive_find_hashed(a, x, optim_archive_hash(x, a->nvar));
}

long optim_archive_find_hashed(const OptimArchive *a, const double *x, uint64_t h) {
  size_t bytes = sizeof(double) * (size_t)a->nvar;
  for (long s = (long)(h & (uint64_t)(a->nslot - 1));; s = (s + 1) & (a->nslot - 1)) {
    long k = a->slot[s];
    if (k < 0) return -1;
    if (memcmp(a->x + (size_t)k * (size_t)a->nvar, x, bytes) == 0) return k;
  }
}

/* room for cap entries */
static int grow(OptimArchive *a, long cap) {
  OptimEntry *ne = realloc(a->entry, sizeof *ne * (size_t)cap);
  if (!ne) return -1;
  a->entry = ne;
  double *nx = realloc(a->x, sizeof(double) * (size_t)cap * (size_t)a->nvar);
  if (!nx) return -1;
  a->x = nx;
  double *nf = realloc(a->f, sizeof(double) * (size_t)cap * (size_t)(a->nobj ? a->nobj : 1));
  if (!nf) return -1;
  a->f = nf;
  double *ng = realloc(a->g, sizeof(double) * (size_t)cap * (size_t)(a->ncon ? a->ncon : 1));
  if (!ng) return -1;
  a->g = ng;
  a->cap = cap;
  return 0;
}

long optim_archive_add(OptimArchive *a, const double *x, long index) {
  return optim_archive_add_hashed(a, x, index, optim_archive_hash(x, a->nvar));
}

long optim_archive_add_hashed(OptimArchive *a, const double *x, long index, uint64_t h) {
  if (a->n == a->cap && grow(a, a->cap ? 2 * a->cap : 256)) return -1;
  /* the table stays at most half full */
  if (2 * (a->n + 1) > a->nslot) {
    long ns = 2 * a->nslot;
    long *nsl = malloc(sizeof(long) * (size_t)ns);
    if (!nsl) return -1;
    for (long s = 0; s < ns; s++) nsl[s] = -1;
    for (long k = 0; k < a->n; k++) {
      long s = (long)(optim_archive_hash(a->x + (size_t)k * (size_t)a->nvar, a->nvar) & (uint64_t)(ns - 1));
      while (nsl[s] >= 0) s = (s + 1) & (ns - 1);
      nsl[s] = k;
    }
    free(a->slot);
    a->slot = nsl;
    a->nslot = ns;
  }
  long k = a->n++;
  memcpy(a->x + (size_t)k * (size_t)a->nvar, x, sizeof(double) * (size_t)a->nvar);
  OptimEntry *en = &a->entry[k];
  memset(en, 0, sizeof *en);
  en->index = index;
  long s = (long)(h & (uint64_t)(a->nslot - 1));
  while (a->slot[s] >= 0) s = (s + 1) & (a->nslot - 1);
  a->slot[s] = k;
  return k;
}

/* t and a tab at b; returns the length */
static size_t put_field(char *b, const char *t) {
  size_t l = strlen(t);
  memcpy(b, t, l);
  b[l] = '\t';
  return l + 1;
}

int optim_archive_journal(OptimArchive *a, long k, char *hex, int flush) {
  if (!a->journal) return 0;
  const OptimEntry *en = &a->entry[k];
  int nv = a->nvar + a->nobj + a->ncon;
  /* the numbers' digits once: hex holds them for the caller (the checkpoint) too */
  optim_hex_doubles(a->x + (size_t)k * (size_t)a->nvar, a->nvar, hex);
  optim_hex_doubles(optim_archive_f(a, k), a->nobj, hex + 16 * a->nvar);
  optim_hex_doubles(optim_archive_g(a, k), a->ncon, hex + 16 * (a->nvar + a->nobj));
  /* the line in one buffer, one fwrite: the detail in it too when it fits */
  char *b = a->line;
  size_t n = optim_format_long(b, en->index);
  b[n++] = ' ';
  n += optim_format_long(b + n, (long)en->status);
  for (int i = 0; i < nv; i++, n += 17) {
    b[n] = ' ';
    memcpy(b + n + 1, hex + 16 * i, 16);
  }
  b[n++] = '\t';
  n += put_field(b + n, en->outcome); /* bounded by their sizes: a->line has room */
  n += put_field(b + n, en->reason ? en->reason : "");
  const char *detail = en->detail ? en->detail : "";
  size_t dl = strlen(detail);
  if (n + dl + 1 <= a->line_cap) {
    memcpy(b + n, detail, dl);
    n += dl;
    b[n++] = '\n';
    fwrite(b, 1, n, a->journal);
  } else {
    fwrite(b, 1, n, a->journal);
    fwrite(detail, 1, dl, a->journal);
    fputc('\n', a->journal);
  }
  if (flush && fflush(a->journal)) return -1;
  return ferror(a->journal) ? -1 : 0;
}

int optim_archive_flush(OptimArchive *a) {
  if (!a->journal) return 0;
  return (fflush(a->journal) || ferror(a->journal)) ? -1 : 0;
}

/* one journal line into the archive; 0, or -1 when it is malformed */
static int parse_line(OptimArchive *a, char *line) {
  char *p = line, *end;
  long index = strtol(p, &end, 10);
  if (end == p || *end != ' ' || index < 0) return -1;
  p = end;
  long st = strtol(p, &end, 10);
  if (end == p || st < OPTIM_OK || st > OPTIM_TIMEOUT) return -1;
  p = end;
  int nv = a->nvar + a->nobj + a->ncon;
  double *v = malloc(sizeof(double) * (size_t)(nv ? nv : 1));
  if (!v) return -1;
  for (int i = 0; i < nv; i++) {
    if (*p != ' ' || optim_parse_hex_double(p + 1, &v[i])) {
      free(v);
      return -1;
    }
    p += 17;
  }
  if (*p != '\t') {
    free(v);
    return -1;
  }
  char *outcome = p + 1, *reason = strchr(outcome, '\t');
  char *detail = reason ? strchr(reason + 1, '\t') : NULL;
  if (!reason || !detail) {
    free(v);
    return -1;
  }
  *reason++ = 0;
  *detail++ = 0;
  long k = optim_archive_find(a, v);
  if (k < 0) k = optim_archive_add(a, v, index);
  if (k < 0) {
    free(v);
    return -1;
  }
  OptimEntry *en = &a->entry[k];
  if (!en->done || index < en->index) {
    en->index = index;
    en->done = 1;
    en->status = (OptimStatus)st;
    memcpy(optim_archive_f(a, k), v + a->nvar, sizeof(double) * (size_t)a->nobj);
    memcpy(optim_archive_g(a, k), v + a->nvar + a->nobj, sizeof(double) * (size_t)a->ncon);
    snprintf(en->outcome, sizeof en->outcome, "%s", outcome);
    free(en->reason);
    en->reason = *reason ? strndup(reason, OPTIM_REASON_MAX - 1) : NULL;
    free(en->detail);
    en->detail = *detail ? strdup(detail) : NULL;
  }
  free(v);
  return 0;
}

int optim_archive_open(OptimArchive *a, const char *path, int load, char *err, size_t err_size) {
  if (!load) {
    a->journal = fopen(path, "w");
    if (!a->journal) {
      snprintf(err, err_size, "%s: cannot write (%s)", path, strerror(errno));
      return -1;
    }
    setvbuf(a->journal, a->journal_buf, _IOFBF, OPTIM_JOURNAL_BUFFER);
    return 0;
  }
  FILE *f = fopen(path, "r+");
  if (!f) {
    snprintf(err, err_size, "%s: cannot open the evaluation journal (%s): expected the folder "
             "of an interrupted search", path, strerror(errno));
    return -1;
  }
  /* complete lines only: a line cut by a kill ends the journal */
  size_t cap = 1 << 16;
  char *line = malloc(cap);
  long good = 0;
  if (!line) {
    fclose(f);
    snprintf(err, err_size, "out of memory");
    return -1;
  }
  for (;;) {
    size_t len = 0;
    int c = 0;
    while ((c = fgetc(f)) != EOF && c != '\n') {
      if (len + 2 > cap) {
        char *nl = realloc(line, cap * 2);
        if (!nl) break;
        line = nl;
        cap *= 2;
      }
      line[len++] = (char)c;
    }
    if (c != '\n') break;
    line[len] = 0;
    if (parse_line(a, line)) break;
    good = ftell(f);
  }
  free(line);
  if (fflush(f) || ftruncate(fileno(f), good) || fseek(f, good, SEEK_SET)) {
    snprintf(err, err_size, "%s: cannot cut the journal after its last complete line (%s)", path,
             strerror(errno));
    fclose(f);
    return -1;
  }
  /* written from here on: reopened for the larger buffer, which must come before any I/O */
  fclose(f);
  a->journal = fopen(path, "r+");
  if (!a->journal || setvbuf(a->journal, a->journal_buf, _IOFBF, OPTIM_JOURNAL_BUFFER) ||
      fseek(a->journal, good, SEEK_SET)) {
    snprintf(err, err_size, "%s: cannot reopen the evaluation journal (%s)", path, strerror(errno));
    return -1;
  }
  return 0;
}
