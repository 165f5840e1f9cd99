/* csv.c - the CSV files the other commands write, read as text cells: a header row, then
 * rows of as many comma-separated fields (double-quoted fields may hold commas and ""), and
 * numbers parsed per column with messages naming the file, the line and the column. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "plot_internal.h"

int plot_fail(char *err, size_t err_size, int code, const char *fmt, ...) {
  if (err && err_size) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, err_size, fmt, ap);
    va_end(ap);
  }
  return code;
}

/* a cell as it appears in a message: printable, quoted, shortened */
static void cell_shown(const char *s, char *buf, size_t size) {
  size_t k = 0;
  if (size < 8) {
    if (size) buf[0] = 0;
    return;
  }
  buf[k++] = '"';
  for (const char *p = s; *p && k + 5 < size; p++) buf[k++] = (*p >= 32 && *p < 127) ? *p : '?';
  if (strlen(s) > size - 6) {
    buf[k++] = '.';
    buf[k++] = '.';
  }
  buf[k++] = '"';
  buf[k] = 0;
}

static char *read_all(const char *path, size_t *len, char *err, size_t err_size, int *rc) {
  struct stat st;
  if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
    *rc = plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: is a folder: expected a CSV file", path);
    return NULL;
  }
  FILE *f = fopen(path, "rb");
  if (!f) {
    *rc = plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: cannot open the file (%s): expected a readable CSV file",
                    path, strerror(errno));
    return NULL;
  }
  size_t cap = 1 << 16, n = 0;
  char *buf = malloc(cap + 1);
  while (buf) {
    size_t got = fread(buf + n, 1, cap - n, f);
    n += got;
    if (n < cap) break;
    char *bigger = realloc(buf, 2 * cap + 1);
    if (!bigger) {
      free(buf);
      buf = NULL;
      break;
    }
    buf = bigger;
    cap *= 2;
  }
  int bad = ferror(f);
  fclose(f);
  if (!buf || bad) {
    free(buf);
    *rc = plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: %s: expected a readable CSV file", path,
                    buf ? "read error" : "out of memory");
    return NULL;
  }
  buf[n] = 0;
  *len = n;
  return buf;
}

/* the text being split; a first pass counts records (out == NULL, nothing written), a
 * second one cuts the fields in place */
typedef struct CsvScan {
  char *text;
  size_t len;
  int nline;
} CsvScan;

/* one record from *pos: returns the number of fields, or -1 at the end of the text; fields
 * are written (unquoted, NUL-terminated, trimmed) over the text when out != NULL */
static int scan_record(CsvScan *s, size_t *pos, char **out, int max, int *line_start,
                       int *bad_quote) {
  size_t i = *pos;
  char *t = s->text;
  /* skip blank lines */
  while (i < s->len && (t[i] == '\n' || t[i] == '\r' || t[i] == ' ' || t[i] == '\t')) {
    if (t[i] == '\n') s->nline++;
    i++;
  }
  if (i >= s->len) return -1;
  *line_start = s->nline;
  int nf = 0;
  for (;;) {
    /* one field: leading blanks, optional quotes */
    while (i < s->len && (t[i] == ' ' || t[i] == '\t')) i++;
    size_t w = i; /* write position */
    char *start = t + i;
    if (i < s->len && t[i] == '"') {
      i++;
      for (;;) {
        if (i >= s->len) {
          *bad_quote = 1;
          return nf;
        }
        if (t[i] == '"' && i + 1 < s->len && t[i + 1] == '"') {
          if (out) t[w] = '"';
          w++;
          i += 2;
          continue;
        }
        if (t[i] == '"') {
          i++;
          break;
        }
        if (t[i] == '\n') s->nline++;
        if (out) t[w] = t[i];
        w++;
        i++;
      }
      while (i < s->len && t[i] != ',' && t[i] != '\n') i++;
    } else {
      while (i < s->len && t[i] != ',' && t[i] != '\n') {
        if (out) t[w] = t[i];
        w++;
        i++;
      }
      /* trailing blanks and a CR */
      while (w > (size_t)(start - t) && (t[w - 1] == ' ' || t[w - 1] == '\t' || t[w - 1] == '\r')) w--;
    }
    char sep = i < s->len ? t[i] : '\n';
    if (out) {
      if (nf < max) out[nf] = start;
      t[w] = 0;
    }
    nf++;
    i++;
    if (sep == '\n') {
      s->nline++;
      break;
    }
  }
  *pos = i;
  return nf;
}

int plot_table_read(const char *path, PlotTable *t, char *err, size_t err_size) {
  memset(t, 0, sizeof *t);
  snprintf(t->path, sizeof t->path, "%s", path);
  size_t len = 0;
  int rc = PLOT_OK;
  char *text = read_all(path, &len, err, err_size, &rc);
  if (!text) return rc;
  if (memchr(text, 0, len))
    return free(text), plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: holds NUL bytes: expected a text CSV file", path);

  /* first pass: count records and check every row against the header */
  CsvScan s = {text, len, 1};
  size_t pos = 0;
  int line = 0, bad_quote = 0, nrec = 0, ncol = -1;
  for (;;) {
    int nf = scan_record(&s, &pos, NULL, 0, &line, &bad_quote);
    if (nf < 0) break;
    if (bad_quote) {
      free(text);
      return plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: line %d: a quoted field is not closed: expected a closing \"",
                       path, line);
    }
    if (ncol < 0) ncol = nf;
    else if (nf != ncol) {
      free(text);
      return plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: line %d: %d fields: expected %d, as in the header",
                       path, line, nf, ncol);
    }
    nrec++;
  }
  if (nrec == 0) {
    free(text);
    return plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: the file is empty: expected a header row and data rows", path);
  }

  /* second pass: the cells */
  t->ncol = ncol;
  t->nrow = nrec - 1;
  t->buf = text;
  t->names = calloc((size_t)ncol, sizeof *t->names);
  t->cells = calloc((size_t)ncol * (size_t)(nrec > 1 ? nrec - 1 : 1), sizeof *t->cells);
  t->line = calloc((size_t)(nrec > 1 ? nrec - 1 : 1), sizeof *t->line);
  if (!t->names || !t->cells || !t->line) {
    plot_table_free(t);
    return plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: out of memory", path);
  }
  pos = 0;
  s.nline = 1;
  scan_record(&s, &pos, t->names, ncol, &line, &bad_quote);
  for (int r = 0; r < t->nrow; r++) {
    scan_record(&s, &pos, t->cells + (size_t)r * (size_t)ncol, ncol, &line, &bad_quote);
    t->line[r] = line;
  }
  for (int c = 0; c < ncol; c++)
    if (!t->names[c][0]) {
      plot_table_free(t);
      return plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: line 1: column %d has no name: expected a header row of names",
                       path, c + 1);
    }
  return PLOT_OK;
}

void plot_table_free(PlotTable *t) {
  free(t->names);
  free(t->cells);
  free(t->line);
  free(t->buf);
  t->names = NULL;
  t->cells = NULL;
  t->line = NULL;
  t->buf = NULL;
  t->ncol = t->nrow = 0;
}

int plot_table_find(const PlotTable *t, const char *name) {
  for (int c = 0; c < t->ncol; c++)
    if (strcmp(t->names[c], name) == 0) return c;
  return -1;
}

int plot_table_require(const PlotTable *t, const char *name, const char *why, char *err,
                       size_t err_size) {
  int c = plot_table_find(t, name);
  if (c >= 0) return c;
  char have[600];
  size_t k = 0;
  have[0] = 0;
  for (int i = 0; i < t->ncol && k + 4 < sizeof have; i++) {
    int n = snprintf(have + k, sizeof have - k, "%s%s", i ? ", " : "", t->names[i]);
    if (n < 0 || (size_t)n >= sizeof have - k) {
      snprintf(have + (sizeof have - 5), 5, "...");
      break;
    }
    k += (size_t)n;
  }
  plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: no column \"%s\": expected %s (the file has: %s)",
            t->path, name, why, have);
  return -1;
}

const char *plot_table_cell(const PlotTable *t, int row, int col) {
  return t->cells[(size_t)row * (size_t)t->ncol + (size_t)col];
}

int plot_table_numbers(const PlotTable *t, int col, int allow_missing, double *out, char *err,
                       size_t err_size) {
  for (int r = 0; r < t->nrow; r++) {
    const char *s = plot_table_cell(t, r, col);
    char *end = NULL;
    errno = 0;
    double v = strtod(s, &end);
    int empty = s[0] == 0;
    int ok = !empty && end != s && *end == 0 && errno != ERANGE;
    if (ok && isnan(v) && !allow_missing) ok = 0;
    if (ok && isinf(v)) ok = 0;
    if (!ok && empty && allow_missing) {
      out[r] = NAN;
      continue;
    }
    if (!ok) {
      char shown[48];
      cell_shown(s, shown, sizeof shown);
      return plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: line %d, column \"%s\": %s: expected %s",
                       t->path, t->line[r], t->names[col], empty ? "empty cell" : shown,
                       allow_missing ? "a finite number (or an empty cell)" : "a finite number");
    }
    out[r] = v;
  }
  return PLOT_OK;
}

int plot_table_nonempty(const PlotTable *t, char *err, size_t err_size) {
  if (t->nrow > 0) return PLOT_OK;
  return plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: a header but no data rows: expected at least one row",
                   t->path);
}

int plot_split_list(const char *list, char *buf, size_t size, char **items, int max) {
  if (!list) return 0;
  if (strlen(list) >= size) return -1;
  strcpy(buf, list);
  int n = 0;
  char *p = buf;
  for (;;) {
    char *comma = strchr(p, ',');
    if (comma) *comma = 0;
    while (*p == ' ') p++;
    size_t l = strlen(p);
    while (l && p[l - 1] == ' ') p[--l] = 0;
    if (l) {
      if (n == max) return -1;
      items[n++] = p;
    }
    if (!comma) break;
    p = comma + 1;
  }
  return n;
}
