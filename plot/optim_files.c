/* optim_files.c - the optimizer's output folder: which file an input names, and which
 * columns are variables and which objectives (search.json, else the --objectives list). */
#include <cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "plot_internal.h"

int plot_input_resolve(const char *input, PlotInput *in, char *err, size_t err_size) {
  memset(in, 0, sizeof *in);
  struct stat st;
  if (strlen(input) >= sizeof in->dir)
    return plot_fail(err, err_size, PLOT_ERR_INPUT, "input path too long (%zu characters)", strlen(input));
  if (stat(input, &st) != 0)
    return plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: no such file or folder (%s): expected the optimizer's output folder or one of its files",
                     input, strerror(errno));
  if (S_ISDIR(st.st_mode)) {
    snprintf(in->dir, sizeof in->dir, "%s", input);
    return PLOT_OK;
  }
  snprintf(in->file, sizeof in->file, "%s", input);
  const char *slash = strrchr(input, '/');
  if (!slash) snprintf(in->dir, sizeof in->dir, ".");
  else if (slash == input) snprintf(in->dir, sizeof in->dir, "/");
  else snprintf(in->dir, sizeof in->dir, "%.*s", (int)(slash - input), input);
  return PLOT_OK;
}

int plot_input_file(const PlotInput *in, const char *name, char *out, size_t size) {
  if (in->file[0]) {
    const char *slash = strrchr(in->file, '/');
    const char *base = slash ? slash + 1 : in->file;
    if (strcmp(base, name) == 0) {
      snprintf(out, size, "%s", in->file);
      return 1;
    }
  }
  snprintf(out, size, "%s/%s", in->dir, name);
  struct stat st;
  if (stat(out, &st) == 0 && S_ISREG(st.st_mode)) return 1;
  out[0] = 0;
  return 0;
}

/* ---- search.json ---------------------------------------------------------------------- */

static int json_name(const cJSON *item, const char *file, const char *path, int i, char *dst,
                     char *err, size_t err_size) {
  const cJSON *n = cJSON_GetObjectItemCaseSensitive(item, "name");
  if (!cJSON_IsString(n) || !n->valuestring[0])
    return plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: $.%s[%d].name: %s: expected a non-empty string", file, path,
                     i, n ? "not a string" : "missing");
  if (strlen(n->valuestring) >= 64)
    return plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: $.%s[%d].name: %zu characters: expected at most 63", file,
                     path, i, strlen(n->valuestring));
  strcpy(dst, n->valuestring);
  return PLOT_OK;
}

/* a cell or value that is not a number: a choice's name */
static int is_name(const char *text) {
  char *end = NULL;
  strtod(text, &end);
  return text[0] && (end == text || *end);
}

/* appends a name to variable k's values (the values of one variable are added together) */
static int level_add(PlotSearch *s, int k, const char *name, const char *where, char *err,
                     size_t err_size) {
  size_t n = strlen(name) + 1;
  if ((size_t)s->level_used + n > sizeof s->level_text)
    return plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: the names of the choice variables' values "
                     "take more than %zu bytes: expected fewer or shorter names", where,
                     sizeof s->level_text);
  if (s->nlevel[k] == 0) s->level_at[k] = s->level_used;
  memcpy(s->level_text + s->level_used, name, n);
  s->level_used += (int)n;
  s->nlevel[k]++;
  return PLOT_OK;
}

/* the index of `name` among variable k's values, or -1 */
static int level_find(const PlotSearch *s, int k, const char *name) {
  const char *v = s->level_text + s->level_at[k];
  for (int i = 0; i < s->nlevel[k]; i++, v += strlen(v) + 1)
    if (strcmp(v, name) == 0) return i;
  return -1;
}

/* a choice's "values" in search.json: kept as its names when one of them is a name (a choice
 * of numbers is a variable of numbers) */
static int json_values(const cJSON *vals, const char *file, int i, PlotSearch *s, char *err,
                       size_t err_size) {
  if (!cJSON_IsArray(vals))
    return plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: $.variables[%d].values: not an array: "
                     "expected an array of the choice's values", file, i);
  int names = 0, j = 0;
  const cJSON *e;
  cJSON_ArrayForEach(e, vals) {
    if (!cJSON_IsString(e) && !cJSON_IsNumber(e))
      return plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: $.variables[%d].values[%d]: not a string "
                       "or a number: expected a choice's value", file, i, j);
    names |= cJSON_IsString(e) && is_name(e->valuestring);
    j++;
  }
  if (!names) return PLOT_OK;
  char where[1200];
  snprintf(where, sizeof where, "%s: $.variables[%d].values", file, i);
  cJSON_ArrayForEach(e, vals) {
    char num[32];
    if (cJSON_IsNumber(e)) snprintf(num, sizeof num, "%.17g", e->valuedouble);
    int rc = level_add(s, i, cJSON_IsString(e) ? e->valuestring : num, where, err, err_size);
    if (rc) return rc;
  }
  s->level_listed[i] = 1;
  return PLOT_OK;
}

static int read_search_json(const char *file, PlotSearch *s, char *err, size_t err_size) {
  FILE *f = fopen(file, "rb");
  if (!f)
    return plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: cannot open the file (%s): expected a readable JSON file", file,
                     strerror(errno));
  char *text = NULL;
  size_t n = 0, cap = 0;
  for (;;) {
    if (n + 4096 + 1 > cap) {
      cap = cap ? cap * 2 : 16384;
      char *t = realloc(text, cap);
      if (!t) {
        free(text);
        fclose(f);
        return plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: out of memory", file);
      }
      text = t;
    }
    size_t got = fread(text + n, 1, 4096, f);
    n += got;
    if (got < 4096) break;
  }
  fclose(f);
  text[n] = 0;
  cJSON *root = cJSON_ParseWithLength(text, n);
  if (!root) {
    const char *at = cJSON_GetErrorPtr();
    long off = at && at >= text && at <= text + n ? (long)(at - text) : 0;
    int line = 1;
    for (long i = 0; i < off; i++) line += text[i] == '\n';
    free(text);
    return plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: $: malformed JSON near line %d: expected valid JSON", file,
                     line);
  }
  free(text);
  int rc = PLOT_OK;
  const cJSON *vars = cJSON_GetObjectItemCaseSensitive(root, "variables");
  const cJSON *objs = cJSON_GetObjectItemCaseSensitive(root, "objectives");
  if (!cJSON_IsObject(root)) rc = plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: $: expected an object", file);
  else if (!cJSON_IsArray(vars))
    rc = plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: $.variables: %s: expected an array of {name, min, max}", file,
                   vars ? "not an array" : "missing");
  else if (!cJSON_IsArray(objs))
    rc = plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: $.objectives: %s: expected an array of {name, sense}", file,
                   objs ? "not an array" : "missing");
  int i = 0;
  const cJSON *it;
  if (rc == PLOT_OK) cJSON_ArrayForEach(it, vars) {
      if (i == PLOT_MAX_NAMES) {
        rc = plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: $.variables: more than %d: expected fewer", file, PLOT_MAX_NAMES);
        break;
      }
      if ((rc = json_name(it, file, "variables", i, s->var[i], err, err_size))) break;
      const cJSON *mn = cJSON_GetObjectItemCaseSensitive(it, "min"), *mx = cJSON_GetObjectItemCaseSensitive(it, "max");
      if (cJSON_IsNumber(mn) && cJSON_IsNumber(mx)) {
        if (!(mn->valuedouble < mx->valuedouble)) {
          rc = plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: $.variables[%d]: min %g, max %g: expected min < max", file, i,
                         mn->valuedouble, mx->valuedouble);
          break;
        }
        s->vmin[i] = mn->valuedouble;
        s->vmax[i] = mx->valuedouble;
        s->has_bounds[i] = 1;
      }
      const cJSON *vals = cJSON_GetObjectItemCaseSensitive(it, "values");
      if (vals && (rc = json_values(vals, file, i, s, err, err_size))) break;
      i++;
    }
  s->nvar = i;
  i = 0;
  if (rc == PLOT_OK) cJSON_ArrayForEach(it, objs) {
      if (i == PLOT_MAX_NAMES) {
        rc = plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: $.objectives: more than %d: expected fewer", file, PLOT_MAX_NAMES);
        break;
      }
      if ((rc = json_name(it, file, "objectives", i, s->obj[i], err, err_size))) break;
      const cJSON *sense = cJSON_GetObjectItemCaseSensitive(it, "sense");
      const char *sv = cJSON_IsString(sense) ? sense->valuestring : NULL;
      if (sense && (!sv || (strncmp(sv, "min", 3) != 0 && strncmp(sv, "max", 3) != 0))) {
        rc = plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: $.objectives[%d].sense: expected \"min\" or \"max\"", file, i);
        break;
      }
      s->maximize[i] = sv && strncmp(sv, "max", 3) == 0;
      i++;
    }
  s->nobj = i;
  if (rc == PLOT_OK && s->nobj == 0)
    rc = plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: $.objectives: empty: expected at least one objective", file);
  cJSON_Delete(root);
  s->from_json = 1;
  return rc;
}

/* columns that are neither variables nor objectives */
static int bookkeeping(const char *name) {
  static const char *const skip[] = {"index", "generation", "evaluation", "id", "rank", "crowding", NULL};
  for (int i = 0; skip[i]; i++)
    if (strcmp(name, skip[i]) == 0) return 1;
  return 0;
}

int plot_search_load(const PlotInput *in, const PlotTable *t, const char *objectives,
                     PlotSearch *s, char *err, size_t err_size) {
  memset(s, 0, sizeof *s);
  char path[1100];
  int have_json = plot_input_file(in, "search.json", path, sizeof path);
  if (have_json) {
    int rc = read_search_json(path, s, err, err_size);
    if (rc) return rc;
  }
  if (objectives) {
    /* the list names the objectives (and their senses), overriding search.json's */
    char buf[2048], *items[PLOT_MAX_NAMES];
    int n = plot_split_list(objectives, buf, sizeof buf, items, PLOT_MAX_NAMES);
    if (n <= 0)
      return plot_fail(err, err_size, PLOT_ERR_INPUT, "--objectives \"%s\": expected a comma list of column names, each optionally :min or :max",
                       objectives);
    PlotSearch o = *s;
    o.nobj = n;
    for (int i = 0; i < n; i++) {
      char *colon = strchr(items[i], ':');
      int max = 0;
      if (colon) {
        *colon = 0;
        if (strcmp(colon + 1, "max") == 0) max = 1;
        else if (strcmp(colon + 1, "min") != 0)
          return plot_fail(err, err_size, PLOT_ERR_INPUT, "--objectives: \"%s:%s\": expected NAME, NAME:min or NAME:max",
                           items[i], colon + 1);
      } else {
        for (int k = 0; k < s->nobj; k++)
          if (strcmp(s->obj[k], items[i]) == 0) max = s->maximize[k];
      }
      if (strlen(items[i]) >= 64)
        return plot_fail(err, err_size, PLOT_ERR_INPUT, "--objectives: \"%s\": expected names of at most 63 characters", items[i]);
      strcpy(o.obj[i], items[i]);
      o.maximize[i] = max;
    }
    *s = o;
  }
  if (s->nobj == 0) {
    char cols[600] = "";
    size_t k = 0;
    for (int c = 0; c < t->ncol && strcmp(t->names[c], "violation") != 0; c++) {
      if (bookkeeping(t->names[c])) continue;
      int m = snprintf(cols + k, sizeof cols - k, "%s%s", k ? ", " : "", t->names[c]);
      if (m < 0 || (size_t)m >= sizeof cols - k) break;
      k += (size_t)m;
    }
    return plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: no search.json beside it: expected --objectives a,b naming the objective columns among: %s",
                     t->path, cols);
  }
  if (!have_json) {
    /* the variables: every other column before "violation" */
    s->nvar = 0;
    for (int c = 0; c < t->ncol && strcmp(t->names[c], "violation") != 0; c++) {
      if (bookkeeping(t->names[c])) continue;
      int is_obj = 0;
      for (int k = 0; k < s->nobj; k++) is_obj |= strcmp(s->obj[k], t->names[c]) == 0;
      if (is_obj || s->nvar == PLOT_MAX_NAMES || strlen(t->names[c]) >= 64) continue;
      strcpy(s->var[s->nvar++], t->names[c]);
    }
  }
  return PLOT_OK;
}

int plot_search_check(const PlotSearch *s, const PlotTable *t, char *err, size_t err_size) {
  for (int k = 0; k < s->nobj; k++)
    if (plot_table_require(t, s->obj[k], s->from_json ? "a column per objective of search.json" : "a column per objective",
                           err, err_size) < 0)
      return PLOT_ERR_INPUT;
  for (int k = 0; k < s->nvar; k++)
    if (plot_table_require(t, s->var[k], "a column per variable of search.json", err, err_size) < 0)
      return PLOT_ERR_INPUT;
  return PLOT_OK;
}

int plot_search_variable(PlotSearch *s, const char *name) {
  for (int k = 0; k < s->nvar; k++)
    if (strcmp(s->var[k], name) == 0) return k;
  if (s->nvar == PLOT_MAX_NAMES || strlen(name) >= sizeof s->var[0]) return -1;
  snprintf(s->var[s->nvar], sizeof s->var[0], "%s", name);
  return s->nvar++;
}

int plot_search_levels(PlotSearch *s, int k, const PlotTable *const *t, int nt, char *err,
                       size_t err_size) {
  if (s->nlevel[k] > 0) return PLOT_OK;
  int names = 0;
  for (int i = 0; i < nt && !names; i++) {
    int col = plot_table_find(t[i], s->var[k]);
    for (int r = 0; col >= 0 && r < t[i]->nrow && !names; r++) names = is_name(plot_table_cell(t[i], r, col));
  }
  for (int i = 0; i < nt && names; i++) {
    int col = plot_table_find(t[i], s->var[k]);
    char where[1200];
    snprintf(where, sizeof where, "%s: column \"%s\"", t[i]->path, s->var[k]);
    for (int r = 0; col >= 0 && r < t[i]->nrow; r++) {
      const char *c = plot_table_cell(t[i], r, col);
      int rc = c[0] && level_find(s, k, c) < 0 ? level_add(s, k, c, where, err, err_size) : PLOT_OK;
      if (rc) return rc;
    }
  }
  return PLOT_OK;
}

/* variable k's values as a list for messages: "a, b, c" (cut at the buffer's end) */
static void level_list(const PlotSearch *s, int k, char *out, size_t size) {
  size_t n = 0;
  const char *v = s->level_text + s->level_at[k];
  out[0] = 0;
  for (int i = 0; i < s->nlevel[k] && n < size; i++, v += strlen(v) + 1) {
    int m = snprintf(out + n, size - n, "%s%s", i ? ", " : "", v);
    if (m < 0) break;
    n += (size_t)m;
  }
}

int plot_table_variable(const PlotTable *t, const PlotSearch *s, int k, double *out, char *err,
                        size_t err_size) {
  int col = plot_table_find(t, s->var[k]);
  if (col < 0)
    return plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: no column \"%s\": expected a column per "
                     "variable", t->path, s->var[k]);
  if (s->nlevel[k] == 0) return plot_table_numbers(t, col, 1, out, err, err_size);
  for (int r = 0; r < t->nrow; r++) {
    const char *c = plot_table_cell(t, r, col);
    int i = c[0] ? level_find(s, k, c) : -1;
    out[r] = i >= 0 ? i : NAN;
    if (c[0] && i < 0) {
      char list[512];
      level_list(s, k, list, sizeof list);
      return plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: line %d, column \"%s\": value \"%s\": "
                       "expected one of the values search.json lists (%s)", t->path, t->line[r],
                       s->var[k], c, list);
    }
  }
  return PLOT_OK;
}

void plot_search_axis(const PlotSearch *s, int k, PlotAxis *a) {
  if (s->nlevel[k] > 0) plot_axis_categories(a, s->nlevel[k], s->level_text + s->level_at[k]);
}
