/* json_read.c - validated reads from cJSON trees. */
#include "json_read.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim.h"

static int vfail(SimJsonCtx *c, int status, const char *path, const char *fmt, va_list ap) {
  if (c->failed) return -1;
  c->failed = status;
  int k = snprintf(c->err, c->err_size, "%s: %s: ", c->file, path);
  if (k < 0 || (size_t)k >= c->err_size) return -1;
  vsnprintf(c->err + k, c->err_size - (size_t)k, fmt, ap);
  return -1;
}

int sim_json_fail(SimJsonCtx *c, const char *path, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vfail(c, SIM_EBADINPUT, path, fmt, ap);
  va_end(ap);
  return -1;
}

int sim_json_fail_as(SimJsonCtx *c, int status, const char *path, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vfail(c, status, path, fmt, ap);
  va_end(ap);
  return -1;
}

/* line and column of a byte offset, for parse errors */
static void line_col(const char *text, size_t off, int *line, int *col) {
  *line = 1;
  *col = 1;
  for (size_t i = 0; i < off && text[i]; i++) {
    if (text[i] == '\n') {
      (*line)++;
      *col = 1;
    } else {
      (*col)++;
    }
  }
}

cJSON *sim_json_parse_text(SimJsonCtx *c, const char *text, size_t len) {
  const char *end = NULL;
  /* cJSON needs the length bound: texts from fuzzers are not NUL-terminated */
  cJSON *root = cJSON_ParseWithLengthOpts(text, len, &end, 0);
  if (!root) {
    size_t off = end ? (size_t)(end - text) : 0;
    if (off > len) off = len;
    int line, col;
    char near[24] = {0};
    line_col(text, off, &line, &col);
    size_t k = 0;
    for (size_t i = off; i < len && k < sizeof near - 1 && text[i] && text[i] != '\n'; i++)
      near[k++] = (text[i] >= 32 && text[i] < 127) ? text[i] : '?';
    sim_json_fail(c, "$", "malformed JSON at line %d, column %d near \"%s\": expected valid JSON",
                  line, col, near);
    return NULL;
  }
  if (!cJSON_IsObject(root)) {
    cJSON_Delete(root);
    sim_json_fail(c, "$", "the document is not an object: expected a JSON object at the top");
    return NULL;
  }
  return root;
}

cJSON *sim_json_load_file(SimJsonCtx *c, const char *path) {
  FILE *f = fopen(path, "rb");
  if (!f) {
    sim_json_fail_as(c, SIM_EIO, "$", "cannot open the file (%s): expected a readable JSON file",
                     strerror(errno));
    return NULL;
  }
  char *buf = NULL;
  size_t len = 0, cap = 0;
  for (;;) {
    if (len + 4096 + 1 > cap) {
      cap = cap ? 2 * cap : 16384;
      char *nb = realloc(buf, cap);
      if (!nb) {
        free(buf);
        fclose(f);
        sim_json_fail_as(c, SIM_ENOMEM, "$", "out of memory reading the file");
        return NULL;
      }
      buf = nb;
    }
    size_t got = fread(buf + len, 1, cap - len - 1, f);
    len += got;
    if (got == 0) break;
  }
  int bad = ferror(f), why = errno;
  fclose(f);
  if (bad) {
    free(buf);
    sim_json_fail_as(c, SIM_EIO, "$", "read error (%s): expected a readable JSON file",
                     why == EISDIR ? "it is a directory" : strerror(why));
    return NULL;
  }
  buf[len] = 0;
  cJSON *root = sim_json_parse_text(c, buf, len);
  free(buf);
  return root;
}

const char *sim_json_path_key(char *buf, size_t size, const char *path, const char *key) {
  snprintf(buf, size, "%s.%s", path, key);
  return buf;
}

const char *sim_json_path_index(char *buf, size_t size, const char *path, int i) {
  snprintf(buf, size, "%s[%d]", path, i);
  return buf;
}

void sim_json_printable(const char *s, char *buf, size_t size) {
  size_t k = 0;
  for (; s && *s && k + 1 < size; s++) buf[k++] = (*s >= 32 && *s < 127) ? *s : '?';
  buf[k] = 0;
}

/* short text of a JSON value for messages */
void sim_json_describe(const cJSON *v, char *buf, size_t size) {
  char text[64];
  if (!v) {
    snprintf(buf, size, "(missing)");
  } else if (cJSON_IsString(v)) {
    sim_json_printable(v->valuestring, text, sizeof text);
    snprintf(buf, size, "\"%s\"", text);
  } else if (cJSON_IsNumber(v)) {
    snprintf(buf, size, "%.17g", v->valuedouble);
  } else if (cJSON_IsBool(v)) {
    snprintf(buf, size, "%s", cJSON_IsTrue(v) ? "true" : "false");
  } else if (cJSON_IsNull(v)) {
    snprintf(buf, size, "null");
  } else if (cJSON_IsArray(v)) {
    snprintf(buf, size, "an array");
  } else if (cJSON_IsObject(v)) {
    snprintf(buf, size, "an object");
  } else {
    snprintf(buf, size, "an invalid value");
  }
}

int sim_json_check_keys(SimJsonCtx *c, const cJSON *obj, const char *path,
                        const char *const *allowed) {
  if (sim_json_expect_object(c, obj, path)) return -1;
  for (const cJSON *it = obj->child; it; it = it->next) {
    int ok = 0;
    for (const char *const *a = allowed; *a; a++)
      if (it->string && strcmp(it->string, *a) == 0) ok = 1;
    if (!ok) {
      /* a key may hold any character: keep the message on one printable line */
      char key[96];
      sim_json_printable(it->string ? it->string : "?", key, sizeof key);
      char list[512] = {0};
      size_t k = 0;
      for (const char *const *a = allowed; *a && k < sizeof list - 80; a++)
        k += (size_t)snprintf(list + k, sizeof list - k, "%s%s", a == allowed ? "" : ", ", *a);
      char p[256];
      return sim_json_fail(c, sim_json_path_key(p, sizeof p, path, key),
                           "unknown key \"%s\": expected one of %s", key, list);
    }
  }
  return 0;
}

int sim_json_expect_object(SimJsonCtx *c, const cJSON *obj, const char *path) {
  if (cJSON_IsObject(obj)) return 0;
  char d[96];
  sim_json_describe(obj, d, sizeof d);
  return sim_json_fail(c, path, "value %s: expected an object", d);
}

int sim_json_expect_array(SimJsonCtx *c, const cJSON *obj, const char *path) {
  if (cJSON_IsArray(obj)) return 0;
  char d[96];
  sim_json_describe(obj, d, sizeof d);
  return sim_json_fail(c, path, "value %s: expected an array", d);
}

const char *sim_json_range_text(SimJsonRange r) {
  switch (r) {
    case SIM_POSITIVE: return "a positive number";
    case SIM_NONNEG: return "a non-negative number";
    case SIM_UNIT: return "a number in [0, 1]";
    default: return "a finite number";
  }
}

int sim_json_in_range(double v, SimJsonRange r) {
  if (!isfinite(v)) return 0;
  switch (r) {
    case SIM_POSITIVE: return v > 0;
    case SIM_NONNEG: return v >= 0;
    case SIM_UNIT: return v >= 0 && v <= 1;
    default: return 1;
  }
}

/* one number-or-expression item at a full path */
static int read_item(SimJsonCtx *c, const SimParams *params, const cJSON *v, const char *path,
                     SimJsonRange range, const char *unit, double *out) {
  char d[96];
  double x;
  if (cJSON_IsNumber(v)) {
    x = v->valuedouble;
  } else if (cJSON_IsString(v) && params) {
    char where[320], perr[512];
    snprintf(where, sizeof where, "%s: %s", c->file, path);
    if (sim_params_eval(params, v->valuestring, where, &x, perr, sizeof perr)) {
      if (!c->failed) {
        c->failed = 1;
        snprintf(c->err, c->err_size, "%s", perr);
      }
      return -1;
    }
  } else {
    sim_json_describe(v, d, sizeof d);
    return sim_json_fail(c, path, "value %s: expected %s%s%s%s", d, sim_json_range_text(range),
                         params ? " or an expression" : "", unit ? " in " : "", unit ? unit : "");
  }
  if (!sim_json_in_range(x, range)) {
    sim_json_describe(v, d, sizeof d);
    if (cJSON_IsString(v))
      return sim_json_fail(c, path, "value %s = %.9g: expected %s%s%s", d, x, sim_json_range_text(range),
                           unit ? " in " : "", unit ? unit : "");
    return sim_json_fail(c, path, "value %.9g: expected %s%s%s", x, sim_json_range_text(range),
                         unit ? " in " : "", unit ? unit : "");
  }
  *out = x;
  return 0;
}

int sim_json_value(SimJsonCtx *c, const SimParams *params, const cJSON *obj, const char *key,
                   const char *path, int required, double dflt, SimJsonRange range,
                   const char *unit, double *out) {
  char p[256];
  sim_json_path_key(p, sizeof p, path, key);
  const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);
  if (!v) {
    if (required)
      return sim_json_fail(c, p, "missing required field: expected %s%s%s", sim_json_range_text(range),
                           unit ? " in " : "", unit ? unit : "");
    *out = dflt;
    return 0;
  }
  return read_item(c, params, v, p, range, unit, out);
}

int sim_json_vec(SimJsonCtx *c, const SimParams *params, const cJSON *obj, const char *key,
                 const char *path, int required, int n, const double *dflt, double *out) {
  char p[256];
  sim_json_path_key(p, sizeof p, path, key);
  const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);
  if (!v) {
    if (required)
      return sim_json_fail(c, p, "missing required field: expected an array of %d numbers", n);
    for (int i = 0; i < n; i++) out[i] = dflt ? dflt[i] : 0.0;
    return 0;
  }
  if (!cJSON_IsArray(v) || cJSON_GetArraySize(v) != n) {
    char d[96];
    sim_json_describe(v, d, sizeof d);
    if (cJSON_IsArray(v))
      snprintf(d, sizeof d, "an array of %d items", cJSON_GetArraySize(v));
    return sim_json_fail(c, p, "value %s: expected an array of %d numbers", d, n);
  }
  int i = 0;
  for (const cJSON *it = v->child; it; it = it->next, i++) {
    char pi[280];
    sim_json_path_index(pi, sizeof pi, p, i);
    if (read_item(c, params, it, pi, SIM_ANY, NULL, &out[i])) return -1;
  }
  return 0;
}

int sim_json_string(SimJsonCtx *c, const cJSON *obj, const char *key, const char *path,
                    int required, const char *dflt, char *out, size_t out_size) {
  char p[256];
  sim_json_path_key(p, sizeof p, path, key);
  const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);
  if (!v) {
    if (required) return sim_json_fail(c, p, "missing required field: expected a string");
    snprintf(out, out_size, "%s", dflt ? dflt : "");
    return 0;
  }
  if (!cJSON_IsString(v)) {
    char d[96];
    sim_json_describe(v, d, sizeof d);
    return sim_json_fail(c, p, "value %s: expected a string", d);
  }
  if (strlen(v->valuestring) >= out_size)
    return sim_json_fail(c, p, "value \"%.40s...\": expected a string shorter than %zu bytes",
                         v->valuestring, out_size);
  snprintf(out, out_size, "%s", v->valuestring);
  return 0;
}

int sim_json_bool(SimJsonCtx *c, const cJSON *obj, const char *key, const char *path,
                  int required, int dflt, int *out) {
  char p[256];
  sim_json_path_key(p, sizeof p, path, key);
  const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);
  if (!v) {
    if (required) return sim_json_fail(c, p, "missing required field: expected true or false");
    *out = dflt;
    return 0;
  }
  if (!cJSON_IsBool(v)) {
    char d[96];
    sim_json_describe(v, d, sizeof d);
    return sim_json_fail(c, p, "value %s: expected true or false", d);
  }
  *out = cJSON_IsTrue(v);
  return 0;
}

static const char *const k_param_keys[] = {"value", "min", "max", "integer", "unit",
                                           "description", NULL};

int sim_json_param(SimJsonCtx *c, SimParams *p, const cJSON *it, const char *path, int settable) {
  char where[600], perr[1024], d[96];
  snprintf(where, sizeof where, "%s: %s", c->file, path);
  const cJSON *v = it;
  if (cJSON_IsObject(it)) {
    if (sim_json_check_keys(c, it, path, k_param_keys)) return -1;
    v = cJSON_GetObjectItemCaseSensitive(it, "value");
    if (!v) {
      char pp[300];
      return sim_json_fail(c, sim_json_path_key(pp, sizeof pp, path, "value"), "missing required field: expected a number");
    }
  }
  if (!cJSON_IsNumber(v)) {
    char vp[300];
    sim_json_describe(v, d, sizeof d);
    return sim_json_fail(c, v == it ? path : sim_json_path_key(vp, sizeof vp, path, "value"), "value %s: expected a number or {\"value\": <number>, \"min\": ..., \"max\": ...}%s", d,
                         cJSON_IsString(v) ? " (put expressions under $.derived)" : "");
  }
  if (sim_params_add_value(p, it->string, v->valuedouble, settable, where, perr, sizeof perr)) {
    if (!c->failed) snprintf(c->err, c->err_size, "%s", perr);
    c->failed = 1;
    return -1;
  }
  if (v == it) return 0;
  double lo, hi;
  int integer;
  char unit[24];
  if (sim_json_value(c, NULL, it, "min", path, 0, -INFINITY, SIM_ANY, NULL, &lo) ||
      sim_json_value(c, NULL, it, "max", path, 0, INFINITY, SIM_ANY, NULL, &hi) ||
      sim_json_bool(c, it, "integer", path, 0, 0, &integer) ||
      sim_json_string(c, it, "unit", path, 0, "", unit, sizeof unit))
    return -1;
  /* sim_json_value refuses infinities given in the file; absent bounds are open */
  char pp[300];
  if (!(lo <= hi))
    return sim_json_fail(c, sim_json_path_key(pp, sizeof pp, path, "max"), "value %.9g: expected at least min (%.9g)", hi, lo);
  if (sim_params_set_bounds(p, it->string, lo, hi, integer, unit, perr, sizeof perr)) {
    char ex[160];
    return sim_json_fail(c, sim_json_path_key(pp, sizeof pp, path, "value"), "value %.9g: expected %s", v->valuedouble,
                         sim_params_expect_text(p, it->string, ex, sizeof ex));
  }
  return 0;
}

int sim_json_parameters(SimJsonCtx *c, SimParams *p, const cJSON *root, int required,
                        const char *reserved, const char *reserved_why) {
  const cJSON *pars = cJSON_GetObjectItemCaseSensitive(root, "parameters");
  if (!pars) {
    if (required)
      return sim_json_fail(c, "$.parameters", "missing required field: expected an object of numbers");
    return 0;
  }
  if (sim_json_expect_object(c, pars, "$.parameters")) return -1;
  for (const cJSON *it = pars->child; it; it = it->next) {
    char pp[128];
    sim_json_path_key(pp, sizeof pp, "$.parameters", it->string);
    if (reserved && strcmp(it->string, reserved) == 0)
      return sim_json_fail(c, pp, "\"%s\" is reserved: %s", reserved, reserved_why);
    if (sim_json_param(c, p, it, pp, 1)) return -1;
  }
  return 0;
}

int sim_json_derived(SimJsonCtx *c, SimParams *p, const cJSON *root, int numbers) {
  char where[600], perr[1024];
  const cJSON *der = cJSON_GetObjectItemCaseSensitive(root, "derived");
  if (!der) return 0;
  if (sim_json_expect_object(c, der, "$.derived")) return -1;
  for (const cJSON *it = der->child; it; it = it->next) {
    char pp[128];
    sim_json_path_key(pp, sizeof pp, "$.derived", it->string);
    snprintf(where, sizeof where, "%s: %s", c->file, pp);
    int rc;
    if (cJSON_IsString(it)) {
      rc = sim_params_add_expr(p, it->string, it->valuestring, where, perr, sizeof perr);
    } else if (numbers && cJSON_IsNumber(it)) {
      rc = sim_params_add_value(p, it->string, it->valuedouble, 0, where, perr, sizeof perr);
    } else {
      char d[96];
      sim_json_describe(it, d, sizeof d);
      return sim_json_fail(c, pp, "value %s: expected an expression string%s", d,
                           numbers ? " or a number" : "");
    }
    if (rc) {
      c->failed = 1;
      snprintf(c->err, c->err_size, "%s", perr);
      return -1;
    }
  }
  return 0;
}

/* how often `name` appears as a whole identifier in the string values under v (descriptions
 * aside) */
static int count_uses(const cJSON *v, const char *name) {
  int n = 0;
  size_t len = strlen(name);
  for (const cJSON *it = v->child; it; it = it->next) {
    if (it->string && strcmp(it->string, "description") == 0) continue;
    if (cJSON_IsString(it)) {
      const char *s = it->valuestring;
      for (const char *q = s; (q = strstr(q, name)) != NULL; q += len) {
        int before = q > s && (isalnum((unsigned char)q[-1]) || q[-1] == '_');
        int after = isalnum((unsigned char)q[len]) || q[len] == '_';
        if (!before && !after) n++;
      }
    } else if (cJSON_IsObject(it) || cJSON_IsArray(it)) {
      n += count_uses(it, name);
    }
  }
  return n;
}

int sim_json_misspelt_key(SimJsonCtx *c, const cJSON *root, const SimParams *p) {
  const char *x = sim_params_last_unknown(p);
  if (!x[0]) return 0;
  int y = sim_params_near(p, x);
  if (y < 0) return 0;
  const char *yn = sim_params_name(p, y);
  int ux = count_uses(root, x), uy = count_uses(root, yn);
  if (ux < 2 || uy > 0) return 0;
  snprintf(c->err, c->err_size,
           "%s: parameter \"%s\" is used nowhere, while %d fields use the unknown name \"%s\": "
           "expected \"%s\" (a misspelt key)",
           sim_params_where(p, yn), yn, ux, x, x);
  c->failed = 1;
  return 1;
}

int sim_json_check_unused(SimJsonCtx *c, const SimParams *p) {
  int i = sim_params_first_unused(p);
  if (i < 0) return 0;
  const char *name = sim_params_name(p, i);
  snprintf(c->err, c->err_size,
           "%s: parameter \"%s\" is used nowhere: expected a name that an expression or field "
           "reads (a misspelt or left-over key; --set %s would change nothing)",
           sim_params_where(p, name), name, name);
  c->failed = 1;
  return -1;
}
