/* json_read.h - reading validated values out of cJSON trees, with messages that name the
 * file, the JSON path, the value found and what was expected. */
#ifndef ROVERLAB_SIM_JSON_READ_H
#define ROVERLAB_SIM_JSON_READ_H
#include <cJSON.h>
#include <stddef.h>

#include "params.h"

typedef struct SimJsonCtx {
  const char *file;  /* file name used in messages */
  char *err;         /* message buffer (first error wins) */
  size_t err_size;
  int failed;        /* the first error's SimStatus (SIM_EBADINPUT unless said otherwise) */
} SimJsonCtx;

/* what a number must satisfy */
typedef enum SimJsonRange {
  SIM_ANY = 0,   /* any finite number */
  SIM_POSITIVE,  /* > 0 */
  SIM_NONNEG,    /* >= 0 */
  SIM_UNIT       /* 0..1 inclusive */
} SimJsonRange;

/* what a range asks for in messages ("a positive number"), and whether v keeps it (finite) */
const char *sim_json_range_text(SimJsonRange r);
int sim_json_in_range(double v, SimJsonRange r);

/* reads and parses a whole file; NULL with the error filled (missing, unreadable, malformed). */
cJSON *sim_json_load_file(SimJsonCtx *c, const char *path);
/* parses text held in memory (fuzzing, tests); `name` is used in messages. */
cJSON *sim_json_parse_text(SimJsonCtx *c, const char *text, size_t len);

/* formats an error once: "<file>: <path>: <message>". returns -1. */
int sim_json_fail(SimJsonCtx *c, const char *path, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* the same for a failure of another kind (SimStatus): out of memory, a file not read */
int sim_json_fail_as(SimJsonCtx *c, int status, const char *path, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* rejects keys of obj not in the NULL-terminated list `allowed`. obj must be an object. */
int sim_json_check_keys(SimJsonCtx *c, const cJSON *obj, const char *path,
                        const char *const *allowed);
/* obj must be an object (or array) or the call fails. */
int sim_json_expect_object(SimJsonCtx *c, const cJSON *obj, const char *path);
int sim_json_expect_array(SimJsonCtx *c, const cJSON *obj, const char *path);

/* a member that is a number or an expression string evaluated against params (may be NULL for
 * plain numbers only). missing: error when required, else *out = dflt. */
int sim_json_value(SimJsonCtx *c, const SimParams *params, const cJSON *obj, const char *key,
                   const char *path, int required, double dflt, SimJsonRange range,
                   const char *unit, double *out);
/* a fixed-length vector of values (numbers or expressions). */
int sim_json_vec(SimJsonCtx *c, const SimParams *params, const cJSON *obj, const char *key,
                 const char *path, int required, int n, const double *dflt, double *out);
/* a string member copied into out (size out_size). */
int sim_json_string(SimJsonCtx *c, const cJSON *obj, const char *key, const char *path,
                    int required, const char *dflt, char *out, size_t out_size);
/* a boolean member. */
int sim_json_bool(SimJsonCtx *c, const cJSON *obj, const char *key, const char *path,
                  int required, int dflt, int *out);

/* one entry of a file's "parameters" at `path`: a number, or {"value": v, "min": a, "max": b,
 * "integer": true, "unit": "m", "description": "..."} (all but value optional) whose bounds
 * every value, the file's and each --set, must keep. adds it to p. */
int sim_json_param(SimJsonCtx *c, SimParams *p, const cJSON *it, const char *path, int settable);
/* a file's "parameters" block: an object of entries (sim_json_param), each settable; missing,
 * an error when required. A name equal to `reserved` (NULL: none) is refused, the message
 * ending in reserved_why. */
int sim_json_parameters(SimJsonCtx *c, SimParams *p, const cJSON *root, int required,
                        const char *reserved, const char *reserved_why);
/* a file's "derived" block, if any: an object of expression strings, and of plain numbers
 * when `numbers` */
int sim_json_derived(SimJsonCtx *c, SimParams *p, const cJSON *root, int numbers);
/* after a load failed on an unknown name X (sim_params_last_unknown): when the file declares a
 * parameter Y a misspelling away that nothing uses while two or more fields use X, the error
 * is put at Y's key instead. returns 1 when it did. */
int sim_json_misspelt_key(SimJsonCtx *c, const cJSON *root, const SimParams *p);
/* a settable parameter nothing reads is an error at its key (0, or -1 with the error) */
int sim_json_check_unused(SimJsonCtx *c, const SimParams *p);

/* s as at most size - 1 printable characters (others become '?'), for one-line messages */
void sim_json_printable(const char *s, char *buf, size_t size);
/* a short description of a JSON value for messages: 12.5, "text", true, an object, ... */
void sim_json_describe(const cJSON *v, char *buf, size_t size);

/* "<path>.<key>" and "<path>[i]" into buf. */
const char *sim_json_path_key(char *buf, size_t size, const char *path, const char *key);
const char *sim_json_path_index(char *buf, size_t size, const char *path, int i);

#endif
