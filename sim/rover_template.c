/* rover_template.c - a rover file compiled once, then built into designs.
 *
 * Compiling walks the JSON once: parameters and derived quantities go into a table, every
 * expression is parsed and bound to it, and the derived quantities are put in the order they
 * resolve. Bodies, parts, joints and wheels become a skeleton (names, types, topology) and a
 * list of numbers in reading order, each a number, a default or a compiled expression.
 *
 * Building applies the overrides to a copy of the table and runs the fixed point on total_mass
 * over the compiled form: each pass re-evaluates only what depends on total_mass. The checks
 * run in the order of the file, so a build fails with the message a reading of the file with
 * the same --set values gives. A mistake no value can mend (a missing key, an unknown name) is
 * kept by the compiled form and reported by a build where the reading would meet it. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "json_read.h"
#include "massmodel.h"
#include "rover.h"
#include "sim.h"

#define DEG (M_PI / 180.0)

/* ---- the compiled form -------------------------------------------------------------------- */

enum { SLOT_DEFAULT = 0, SLOT_NUMBER, SLOT_EXPR };

/* one number of the file, in reading order */
typedef struct TplSlot {
  SimExpr ex;           /* SLOT_EXPR */
  double number;        /* SLOT_NUMBER, SLOT_DEFAULT (an absent optional field: unchecked) */
  unsigned char kind;
  unsigned char range;  /* SimJsonRange */
  unsigned char mass;   /* depends on total_mass: evaluated on every pass */
  const char *unit;
  char *path;           /* JSON path, for messages */
  char *text;           /* the expression as written */
  char *desc;           /* and as messages quote it */
} TplSlot;

enum { EL_BODY = 0, EL_PART, EL_JOINT, EL_WHEEL };

/* flags of an element: optional blocks the file has */
enum {
  F_BOX = 1,      /* a fixed part with a box */
  F_LIMITS = 2,   /* joint limits_deg */
  F_STOP = 4,     /* bump_stop */
  F_SPRING = 8,   /* spring */
};

typedef struct TplElem {
  unsigned char kind;
  int index;        /* body, part, joint or wheel index */
  int flags;
  char *path;       /* its JSON path */
} TplElem;

/* where a mistake no value mends is met by a build */
enum { FAIL_NONE = 0, FAIL_PLAN, FAIL_STRUCT, FAIL_POST };

struct SimRoverTemplate {
  char file[512];
  SimParams *params;    /* parameters and derived quantities, with their expressions */
  SimParamsPlan plan;   /* the derived quantities in resolve order */
  int total_mass;       /* its table index */
  SimRover *skel;       /* names, types and topology; numbers zero */
  TplSlot *slot;
  int nslot, slot_cap;
  TplElem *el;
  int nel, el_cap;
  int fail_stage;       /* FAIL_* */
  int fail_explained;   /* the message names a misspelt key: no --set list after it */
  char fail[4096];
  int fail_status;      /* its SimStatus */
  int nsettable;
  int *settable;        /* table indices of the parameters, in file order */
};

/* ---- compiling: JSON to the compiled form -------------------------------------------------- */

typedef struct Compile {
  SimRoverTemplate *t;
  SimJsonCtx c;
} Compile;

static char *dup_str(const char *s) {
  size_t n = strlen(s) + 1;
  char *d = malloc(n);
  if (d) memcpy(d, s, n);
  return d;
}

static TplSlot *new_slot(Compile *cc, const char *path) {
  SimRoverTemplate *t = cc->t;
  if (t->nslot == t->slot_cap) {
    int cap = t->slot_cap ? 2 * t->slot_cap : 256;
    TplSlot *s = realloc(t->slot, (size_t)cap * sizeof *s);
    if (!s) return NULL;
    t->slot = s;
    t->slot_cap = cap;
  }
  TplSlot *s = &t->slot[t->nslot];
  memset(s, 0, sizeof *s);
  s->path = dup_str(path);
  if (!s->path) return NULL;
  t->nslot++;
  return s;
}

static void free_slot(TplSlot *s) {
  sim_expr_free(&s->ex);
  free(s->path);
  free(s->text);
  free(s->desc);
}

static int oom(Compile *cc) { return sim_json_fail_as(&cc->c, SIM_ENOMEM, "$", "out of memory"); }

/* one number-or-expression item at a full path (as json_read's read_item reads it) */
static int slot_item(Compile *cc, const cJSON *v, const char *path, SimJsonRange range,
                     const char *unit) {
  SimRoverTemplate *t = cc->t;
  if (cJSON_IsNumber(v)) {
    TplSlot *s = new_slot(cc, path);
    if (!s) return oom(cc);
    s->kind = SLOT_NUMBER;
    s->number = v->valuedouble;
    s->range = (unsigned char)range;
    s->unit = unit;
    return 0;
  }
  char d[96];
  if (cJSON_IsString(v)) {
    char where[320], perr[512];
    snprintf(where, sizeof where, "%s: %s", cc->c.file, path);
    SimExpr ex;
    if (sim_params_compile(t->params, v->valuestring, where, &ex, perr, sizeof perr)) {
      if (!cc->c.failed) {
        cc->c.failed = 1;
        snprintf(cc->c.err, cc->c.err_size, "%s", perr);
      }
      return -1;
    }
    TplSlot *s = new_slot(cc, path);
    if (!s) {
      sim_expr_free(&ex);
      return oom(cc);
    }
    s->kind = SLOT_EXPR;
    s->ex = ex;
    s->range = (unsigned char)range;
    s->unit = unit;
    for (int k = 0; k < ex.nvar; k++) s->mass |= t->plan.depends[ex.var[k]];
    sim_json_describe(v, d, sizeof d);
    s->text = dup_str(v->valuestring);
    s->desc = dup_str(d);
    if (!s->text || !s->desc) return oom(cc);
    return 0;
  }
  sim_json_describe(v, d, sizeof d);
  return sim_json_fail(&cc->c, path, "value %s: expected %s or an expression%s%s", d,
                       sim_json_range_text(range), unit ? " in " : "", unit ? unit : "");
}

static int slot_default(Compile *cc, const char *path, double dflt) {
  TplSlot *s = new_slot(cc, path);
  if (!s) return oom(cc);
  s->kind = SLOT_DEFAULT;
  s->number = dflt;
  return 0;
}

/* a member that is a number or an expression (sim_json_value) */
static int slot_value(Compile *cc, const cJSON *obj, const char *key, const char *path,
                      int required, double dflt, SimJsonRange range, const char *unit) {
  char p[256];
  sim_json_path_key(p, sizeof p, path, key);
  const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);
  if (!v) {
    if (required)
      return sim_json_fail(&cc->c, p, "missing required field: expected %s%s%s",
                           sim_json_range_text(range), unit ? " in " : "", unit ? unit : "");
    return slot_default(cc, p, dflt);
  }
  return slot_item(cc, v, p, range, unit);
}

/* a fixed-length vector (sim_json_vec) */
static int slot_vec(Compile *cc, const cJSON *obj, const char *key, const char *path,
                    int required, int n, const double *dflt) {
  char p[256];
  sim_json_path_key(p, sizeof p, path, key);
  const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);
  if (!v) {
    if (required)
      return sim_json_fail(&cc->c, p, "missing required field: expected an array of %d numbers", n);
    for (int i = 0; i < n; i++)
      if (slot_default(cc, p, dflt ? dflt[i] : 0.0)) return -1;
    return 0;
  }
  if (!cJSON_IsArray(v) || cJSON_GetArraySize(v) != n) {
    char d[96];
    sim_json_describe(v, d, sizeof d);
    if (cJSON_IsArray(v)) snprintf(d, sizeof d, "an array of %d items", cJSON_GetArraySize(v));
    return sim_json_fail(&cc->c, p, "value %s: expected an array of %d numbers", d, n);
  }
  int i = 0;
  for (const cJSON *it = v->child; it; it = it->next, i++) {
    char pi[280];
    sim_json_path_index(pi, sizeof pi, p, i);
    if (slot_item(cc, it, pi, SIM_ANY, NULL)) return -1;
  }
  return 0;
}

static TplElem *new_elem(Compile *cc, int kind, int index, const char *path) {
  SimRoverTemplate *t = cc->t;
  if (t->nel == t->el_cap) {
    int cap = t->el_cap ? 2 * t->el_cap : 64;
    TplElem *e = realloc(t->el, (size_t)cap * sizeof *e);
    if (!e) return NULL;
    t->el = e;
    t->el_cap = cap;
  }
  TplElem *e = &t->el[t->nel];
  memset(e, 0, sizeof *e);
  e->kind = (unsigned char)kind;
  e->index = index;
  e->path = dup_str(path);
  if (!e->path) return NULL;
  t->nel++;
  return e;
}

static int joint_index(const SimRover *r, const char *name) {
  for (int i = 0; i < r->njoint; i++)
    if (strcmp(r->joint[i].name, name) == 0) return i;
  return -1;
}

static const char *const k_part_keys[] = {
    "name", "type", "mass", "offset", "box", "radius", "width", "skin", "density",
    "disc_solidity", "hub", "grousers", "grouser_height", "grouser_thickness", "axis", "length",
    "arm", "load", "section", "sigma_allow", "t_min", "torque", "m0", "k_tau", NULL};

static const double k_y_axis[3] = {0, 1, 0};

/* one mass part of a body */
static int compile_part(Compile *cc, int bi, const cJSON *o, const char *path) {
  SimJsonCtx *c = &cc->c;
  SimRover *r = cc->t->skel;
  if (sim_json_check_keys(c, o, path, k_part_keys)) return -1;
  if (r->npart >= SIM_MAX_PARTS) return sim_json_fail(c, path, "too many parts: at most %d", SIM_MAX_PARTS);
  SimPart *pt = &r->part[r->npart];
  memset(pt, 0, sizeof *pt);
  pt->body = bi;
  char type[32];
  if (sim_json_string(c, o, "name", path, 1, NULL, pt->name, sizeof pt->name)) return -1;
  if (sim_json_string(c, o, "type", path, 1, NULL, type, sizeof type)) return -1;
  TplElem *e = new_elem(cc, EL_PART, r->npart, path);
  if (!e) return oom(cc);
  if (slot_vec(cc, o, "offset", path, 0, 3, NULL)) return -1;
  char pp[256];
  if (strcmp(type, "fixed") == 0) {
    pt->type = SIM_PART_FIXED;
    if (slot_value(cc, o, "mass", path, 1, 0, SIM_POSITIVE, "kg")) return -1;
    if (cJSON_GetObjectItemCaseSensitive(o, "box")) {
      e->flags |= F_BOX;
      if (slot_vec(cc, o, "box", path, 1, 3, NULL)) return -1;
    }
  } else if (strcmp(type, "wheel") == 0) {
    pt->type = SIM_PART_WHEEL;
    if (slot_value(cc, o, "radius", path, 1, 0, SIM_POSITIVE, "m") ||
        slot_value(cc, o, "width", path, 1, 0, SIM_POSITIVE, "m") ||
        slot_value(cc, o, "skin", path, 1, 0, SIM_POSITIVE, "m") ||
        slot_value(cc, o, "density", path, 1, 0, SIM_POSITIVE, "kg/m^3") ||
        slot_value(cc, o, "disc_solidity", path, 1, 0, SIM_UNIT, NULL) ||
        slot_value(cc, o, "hub", path, 0, 0, SIM_NONNEG, "kg") ||
        slot_value(cc, o, "grousers", path, 0, 0, SIM_NONNEG, NULL) ||
        slot_value(cc, o, "grouser_height", path, 0, 0, SIM_NONNEG, "m") ||
        slot_value(cc, o, "grouser_thickness", path, 0, 0, SIM_NONNEG, "m") ||
        slot_vec(cc, o, "axis", path, 0, 3, k_y_axis))
      return -1;
  } else if (strcmp(type, "link") == 0) {
    pt->type = SIM_PART_LINK;
    if (slot_value(cc, o, "length", path, 1, 0, SIM_POSITIVE, "m") ||
        slot_value(cc, o, "arm", path, 1, 0, SIM_NONNEG, "m") ||
        slot_value(cc, o, "load", path, 1, 0, SIM_NONNEG, "N") ||
        slot_value(cc, o, "section", path, 1, 0, SIM_POSITIVE, "m") ||
        slot_value(cc, o, "density", path, 1, 0, SIM_POSITIVE, "kg/m^3") ||
        slot_value(cc, o, "sigma_allow", path, 1, 0, SIM_POSITIVE, "Pa") ||
        slot_value(cc, o, "t_min", path, 1, 0, SIM_POSITIVE, "m") ||
        slot_vec(cc, o, "axis", path, 1, 3, NULL))
      return -1;
  } else if (strcmp(type, "actuator") == 0) {
    pt->type = SIM_PART_ACTUATOR;
    if (slot_value(cc, o, "torque", path, 1, 0, SIM_POSITIVE, "N m") ||
        slot_value(cc, o, "m0", path, 1, 0, SIM_NONNEG, "kg") ||
        slot_value(cc, o, "k_tau", path, 1, 0, SIM_POSITIVE, "N m/kg"))
      return -1;
  } else {
    return sim_json_fail(c, sim_json_path_key(pp, sizeof pp, path, "type"),
                         "value \"%s\": expected one of fixed, wheel, link, actuator", type);
  }
  r->npart++;
  return 0;
}

static const char *const k_shape_keys[] = {"type", "size", "radius", "length", "axis", "offset",
                                           "collide", NULL};

static int compile_shape(Compile *cc, const cJSON *o, const char *path, SimShape *s) {
  SimJsonCtx *c = &cc->c;
  memset(s, 0, sizeof *s);
  if (sim_json_check_keys(c, o, path, k_shape_keys)) return -1;
  char type[32];
  if (sim_json_string(c, o, "type", path, 1, NULL, type, sizeof type)) return -1;
  if (slot_vec(cc, o, "offset", path, 0, 3, NULL)) return -1;
  if (sim_json_bool(c, o, "collide", path, 0, 1, &s->collide)) return -1;
  char pp[256];
  if (strcmp(type, "box") == 0) {
    s->type = SIM_SHAPE_BOX;
    if (slot_vec(cc, o, "size", path, 1, 3, NULL)) return -1;
  } else if (strcmp(type, "cylinder") == 0) {
    s->type = SIM_SHAPE_CYLINDER;
    if (slot_value(cc, o, "radius", path, 1, 0, SIM_POSITIVE, "m") ||
        slot_value(cc, o, "length", path, 1, 0, SIM_POSITIVE, "m") ||
        slot_vec(cc, o, "axis", path, 0, 3, k_y_axis))
      return -1;
  } else if (strcmp(type, "sphere") == 0) {
    s->type = SIM_SHAPE_SPHERE;
    if (slot_value(cc, o, "radius", path, 1, 0, SIM_POSITIVE, "m")) return -1;
  } else if (strcmp(type, "none") == 0) {
    s->type = SIM_SHAPE_NONE;
    s->collide = 0;
  } else {
    return sim_json_fail(c, sim_json_path_key(pp, sizeof pp, path, "type"),
                         "value \"%s\": expected one of box, cylinder, sphere, none", type);
  }
  return 0;
}

static const char *const k_body_keys[] = {"name", "ref", "shape", "parts", NULL};

static int compile_bodies(Compile *cc, const cJSON *arr) {
  SimJsonCtx *c = &cc->c;
  SimRover *r = cc->t->skel;
  if (sim_json_expect_array(c, arr, "$.bodies")) return -1;
  r->nbody = 0;
  r->npart = 0;
  int i = 0;
  for (const cJSON *o = arr->child; o; o = o->next, i++) {
    char path[64], pp[128];
    sim_json_path_index(path, sizeof path, "$.bodies", i);
    if (sim_json_check_keys(c, o, path, k_body_keys)) return -1;
    if (r->nbody >= SIM_MAX_BODIES) return sim_json_fail(c, path, "too many bodies: at most %d", SIM_MAX_BODIES);
    SimBody *b = &r->body[r->nbody];
    memset(b, 0, sizeof *b);
    if (sim_json_string(c, o, "name", path, 1, NULL, b->name, sizeof b->name)) return -1;
    if (sim_json_path_key(pp, sizeof pp, path, "name") && sim_rover_body_index(r, b->name) >= 0)
      return sim_json_fail(c, pp, "value \"%s\": expected a unique body name", b->name);
    if (!new_elem(cc, EL_BODY, r->nbody, path)) return oom(cc);
    if (slot_vec(cc, o, "ref", path, 1, 3, NULL)) return -1;
    const cJSON *sh = cJSON_GetObjectItemCaseSensitive(o, "shape");
    if (!sh) return sim_json_fail(c, sim_json_path_key(pp, sizeof pp, path, "shape"), "missing required field: expected a shape object");
    if (compile_shape(cc, sh, sim_json_path_key(pp, sizeof pp, path, "shape"), &b->shape)) return -1;
    r->nbody++;
    const cJSON *parts = cJSON_GetObjectItemCaseSensitive(o, "parts");
    sim_json_path_key(pp, sizeof pp, path, "parts");
    if (!parts) return sim_json_fail(c, pp, "missing required field: expected an array of mass parts");
    if (sim_json_expect_array(c, parts, pp)) return -1;
    if (cJSON_GetArraySize(parts) == 0) return sim_json_fail(c, pp, "empty: expected at least one mass part");
    int k = 0;
    for (const cJSON *po = parts->child; po; po = po->next, k++) {
      char ppp[160];
      if (compile_part(cc, r->nbody - 1, po, sim_json_path_index(ppp, sizeof ppp, pp, k))) return -1;
    }
  }
  if (r->nbody == 0) return sim_json_fail(c, "$.bodies", "empty: expected at least one body");
  return 0;
}

static const char *const k_joint_keys[] = {"name", "type", "parent", "child", "anchor", "axis",
                                           "limits_deg", "bump_stop", "spring", "damping",
                                           "passive", "actuator", NULL};
static const char *const k_stop_keys[] = {"stiffness", "damping", NULL};
static const char *const k_spring_keys[] = {"stiffness", "rest_deg", NULL};
static const char *const k_act_keys[] = {"type", "stall_torque", "no_load_speed", "torque",
                                         "target_deg", "gain", "max_speed", "kp", "ki", NULL};

static int compile_joint(Compile *cc, const cJSON *o, const char *path) {
  SimJsonCtx *c = &cc->c;
  SimRover *r = cc->t->skel;
  if (sim_json_check_keys(c, o, path, k_joint_keys)) return -1;
  if (r->njoint >= SIM_MAX_JOINTS) return sim_json_fail(c, path, "too many joints: at most %d", SIM_MAX_JOINTS);
  SimJoint *j = &r->joint[r->njoint];
  memset(j, 0, sizeof *j);
  char pp[256], type[32], parent[SIM_NAME_MAX], child[SIM_NAME_MAX];
  if (sim_json_string(c, o, "name", path, 1, NULL, j->name, sizeof j->name)) return -1;
  if (joint_index(r, j->name) >= 0)
    return sim_json_fail(c, sim_json_path_key(pp, sizeof pp, path, "name"), "value \"%s\": expected a unique joint name", j->name);
  if (sim_json_string(c, o, "type", path, 1, NULL, type, sizeof type)) return -1;
  if (strcmp(type, "hinge") == 0) j->type = SIM_JOINT_HINGE;
  else if (strcmp(type, "ball") == 0) j->type = SIM_JOINT_BALL;
  else if (strcmp(type, "fixed") == 0) j->type = SIM_JOINT_FIXED;
  else return sim_json_fail(c, sim_json_path_key(pp, sizeof pp, path, "type"), "value \"%s\": expected one of hinge, ball, fixed", type);
  if (sim_json_string(c, o, "parent", path, 1, NULL, parent, sizeof parent) ||
      sim_json_string(c, o, "child", path, 1, NULL, child, sizeof child))
    return -1;
  j->parent = sim_rover_body_index(r, parent);
  j->child = sim_rover_body_index(r, child);
  if (j->parent < 0) return sim_json_fail(c, sim_json_path_key(pp, sizeof pp, path, "parent"), "value \"%s\": expected the name of a body", parent);
  if (j->child < 0) return sim_json_fail(c, sim_json_path_key(pp, sizeof pp, path, "child"), "value \"%s\": expected the name of a body", child);
  if (j->child == j->parent) return sim_json_fail(c, sim_json_path_key(pp, sizeof pp, path, "child"), "value \"%s\": expected a body other than the parent", child);
  TplElem *e = new_elem(cc, EL_JOINT, r->njoint, path);
  if (!e) return oom(cc);
  if (j->type != SIM_JOINT_FIXED && slot_vec(cc, o, "anchor", path, 1, 3, NULL)) return -1;
  if (j->type == SIM_JOINT_HINGE && slot_vec(cc, o, "axis", path, 1, 3, NULL)) return -1;
  if (sim_json_bool(c, o, "passive", path, 0, 0, &j->passive)) return -1;
  const cJSON *lim = cJSON_GetObjectItemCaseSensitive(o, "limits_deg");
  if (lim) {
    e->flags |= F_LIMITS;
    if (slot_vec(cc, o, "limits_deg", path, 1, 2, NULL)) return -1;
  }
  const cJSON *bs = cJSON_GetObjectItemCaseSensitive(o, "bump_stop");
  if (bs) {
    sim_json_path_key(pp, sizeof pp, path, "bump_stop");
    if (!lim) return sim_json_fail(c, pp, "a bump stop without limits_deg: expected limits_deg beside it");
    e->flags |= F_STOP;
    if (sim_json_check_keys(c, bs, pp, k_stop_keys) ||
        slot_value(cc, bs, "stiffness", pp, 1, 0, SIM_POSITIVE, "N m/rad") ||
        slot_value(cc, bs, "damping", pp, 0, 0, SIM_NONNEG, "N m s/rad"))
      return -1;
  }
  const cJSON *sp = cJSON_GetObjectItemCaseSensitive(o, "spring");
  if (sp) {
    sim_json_path_key(pp, sizeof pp, path, "spring");
    e->flags |= F_SPRING;
    if (sim_json_check_keys(c, sp, pp, k_spring_keys) ||
        slot_value(cc, sp, "stiffness", pp, 1, 0, SIM_NONNEG, "N m/rad") ||
        slot_value(cc, sp, "rest_deg", pp, 0, 0, SIM_ANY, "deg"))
      return -1;
  }
  if (slot_value(cc, o, "damping", path, 0, 0, SIM_NONNEG, "N m s/rad")) return -1;
  const cJSON *act = cJSON_GetObjectItemCaseSensitive(o, "actuator");
  if (act) {
    char at[32];
    sim_json_path_key(pp, sizeof pp, path, "actuator");
    if (sim_json_check_keys(c, act, pp, k_act_keys) ||
        sim_json_string(c, act, "type", pp, 1, NULL, at, sizeof at))
      return -1;
    if (j->type != SIM_JOINT_HINGE) return sim_json_fail(c, pp, "an actuator on a %s joint: expected a hinge", type);
    if (strcmp(at, "speed") == 0) {
      j->act = SIM_ACT_SPEED;
      if (slot_value(cc, act, "stall_torque", pp, 1, 0, SIM_POSITIVE, "N m") ||
          slot_value(cc, act, "no_load_speed", pp, 1, 0, SIM_POSITIVE, "rad/s") ||
          slot_value(cc, act, "kp", pp, 0, 4.0, SIM_POSITIVE, "N m s/rad") ||
          slot_value(cc, act, "ki", pp, 0, 20.0, SIM_NONNEG, "N m/rad"))
        return -1;
    } else if (strcmp(at, "position") == 0) {
      j->act = SIM_ACT_POSITION;
      if (slot_value(cc, act, "torque", pp, 1, 0, SIM_POSITIVE, "N m") ||
          slot_value(cc, act, "target_deg", pp, 0, 0, SIM_ANY, "deg") ||
          slot_value(cc, act, "gain", pp, 0, 20.0, SIM_POSITIVE, "1/s") ||
          slot_value(cc, act, "max_speed", pp, 0, 1.0, SIM_POSITIVE, "rad/s"))
        return -1;
    } else {
      return sim_json_fail(c, sim_json_path_key(pp, sizeof pp, pp, "type"), "value \"%s\": expected speed or position", at);
    }
  }
  r->njoint++;
  return 0;
}

static int compile_joints(Compile *cc, const cJSON *arr) {
  if (sim_json_expect_array(&cc->c, arr, "$.joints")) return -1;
  cc->t->skel->njoint = 0;
  int i = 0;
  for (const cJSON *o = arr->child; o; o = o->next, i++) {
    char path[64];
    if (compile_joint(cc, o, sim_json_path_index(path, sizeof path, "$.joints", i))) return -1;
  }
  return 0;
}

static const char *const k_wheel_keys[] = {"name", "body", "joint", NULL};

static int compile_wheels(Compile *cc, const cJSON *arr) {
  SimJsonCtx *c = &cc->c;
  SimRover *r = cc->t->skel;
  if (sim_json_expect_array(c, arr, "$.wheels")) return -1;
  r->nwheel = 0;
  int i = 0;
  for (const cJSON *o = arr->child; o; o = o->next, i++) {
    char path[64], pp[128], body[SIM_NAME_MAX], joint[SIM_NAME_MAX];
    sim_json_path_index(path, sizeof path, "$.wheels", i);
    if (sim_json_check_keys(c, o, path, k_wheel_keys)) return -1;
    if (r->nwheel >= SIM_MAX_WHEELS) return sim_json_fail(c, path, "too many wheels: at most %d", SIM_MAX_WHEELS);
    SimWheel *w = &r->wheel[r->nwheel];
    if (sim_json_string(c, o, "name", path, 1, NULL, w->name, sizeof w->name) ||
        sim_json_string(c, o, "body", path, 1, NULL, body, sizeof body) ||
        sim_json_string(c, o, "joint", path, 1, NULL, joint, sizeof joint))
      return -1;
    w->body = sim_rover_body_index(r, body);
    w->joint = joint_index(r, joint);
    if (w->body < 0) return sim_json_fail(c, sim_json_path_key(pp, sizeof pp, path, "body"), "value \"%s\": expected the name of a body", body);
    if (w->joint < 0) return sim_json_fail(c, sim_json_path_key(pp, sizeof pp, path, "joint"), "value \"%s\": expected the name of a joint", joint);
    const SimShape *s = &r->body[w->body].shape;
    if (s->type != SIM_SHAPE_CYLINDER)
      return sim_json_fail(c, sim_json_path_key(pp, sizeof pp, path, "body"), "value \"%s\": expected a body with a cylinder shape", body);
    const SimJoint *j = &r->joint[w->joint];
    if (j->act != SIM_ACT_SPEED || j->child != w->body)
      return sim_json_fail(c, sim_json_path_key(pp, sizeof pp, path, "joint"), "value \"%s\": expected the hinge with a speed actuator whose child is the wheel body", joint);
    if (!new_elem(cc, EL_WHEEL, r->nwheel, path)) return oom(cc);
    r->nwheel++;
  }
  if (r->nwheel < 3) return sim_json_fail(c, "$.wheels", "%d wheels: expected at least 3", r->nwheel);
  return 0;
}

/* every body must hang from the first (the chassis) through joints */
static int check_connected(SimJsonCtx *c, const SimRover *r) {
  int reached[SIM_MAX_BODIES] = {0};
  reached[0] = 1;
  for (int pass = 0; pass < r->nbody; pass++)
    for (int i = 0; i < r->njoint; i++) {
      const SimJoint *j = &r->joint[i];
      if (reached[j->parent] || reached[j->child]) reached[j->parent] = reached[j->child] = 1;
    }
  for (int i = 0; i < r->nbody; i++)
    if (!reached[i]) {
      char p[64];
      snprintf(p, sizeof p, "$.bodies[%d]", i);
      return sim_json_fail(c, p, "body \"%s\" is not connected to \"%s\": expected a joint chain to the first body", r->body[i].name, r->body[0].name);
    }
  return 0;
}

static const char *const k_rover_keys[] = {"family", "description", "parameters", "derived",
                                           "bodies", "joints", "wheels", NULL};

/* the table: parameters (settable numbers), total_mass, derived quantities. A failure here is
 * met before any override: it fails the compile. */
static int compile_table(Compile *cc, const cJSON *root) {
  SimJsonCtx *c = &cc->c;
  SimRoverTemplate *t = cc->t;
  SimRover *r = t->skel;
  if (sim_json_check_keys(c, root, "$", k_rover_keys)) return -1;
  if (sim_json_string(c, root, "family", "$", 1, NULL, r->family, sizeof r->family)) return -1;
  t->params = sim_params_create();
  if (!t->params) return sim_json_fail_as(c, SIM_ENOMEM, "$", "out of memory");
  if (sim_json_parameters(c, t->params, root, 1, "total_mass", "it is the sum of the parts"))
    return -1;
  char where[600], perr[1024];
  snprintf(where, sizeof where, "%s: (built-in)", c->file);
  if (sim_params_add_value(t->params, "total_mass", 0.0, 0, where, perr, sizeof perr))
    return sim_json_fail(c, "$", "%s", perr);
  if (sim_json_derived(c, t->params, root, 1)) return -1;
  t->total_mass = sim_params_index(t->params, "total_mass");
  int n = sim_params_count(t->params);
  t->settable = malloc((size_t)(n > 0 ? n : 1) * sizeof *t->settable);
  if (!t->settable) return sim_json_fail_as(c, SIM_ENOMEM, "$", "out of memory");
  for (int i = 0; i < n; i++)
    if (sim_params_is_settable(t->params, i)) t->settable[t->nsettable++] = i;
  return 0;
}

/* the rest: what a build checks after the overrides. A failure is kept at its place. */
static void compile_model(Compile *cc, const cJSON *root) {
  SimRoverTemplate *t = cc->t;
  SimJsonCtx *c = &cc->c;
  if (sim_params_plan(t->params, t->total_mass, &t->plan)) {
    sim_json_fail_as(c, SIM_ENOMEM, "$", "out of memory");
    t->fail_stage = FAIL_PLAN;
    t->plan.fail_at = 0;
    return;
  }
  if (t->plan.fail_at >= 0) {
    c->failed = 1;
    snprintf(c->err, c->err_size, "%s", t->plan.fail);
    t->fail_stage = FAIL_PLAN;
  } else {
    const cJSON *bodies = cJSON_GetObjectItemCaseSensitive(root, "bodies");
    const cJSON *joints = cJSON_GetObjectItemCaseSensitive(root, "joints");
    const cJSON *wheels = cJSON_GetObjectItemCaseSensitive(root, "wheels");
    int rc = 0;
    if (!bodies) rc = sim_json_fail(c, "$.bodies", "missing required field: expected an array of bodies");
    else if (!joints) rc = sim_json_fail(c, "$.joints", "missing required field: expected an array of joints");
    else if (!wheels) rc = sim_json_fail(c, "$.wheels", "missing required field: expected an array of wheels");
    else rc = compile_bodies(cc, bodies) || compile_joints(cc, joints) || compile_wheels(cc, wheels);
    if (rc) {
      /* the compiled form ends where the mistake is: a build reads the numbers before it and
       * then meets it */
      t->fail_stage = FAIL_STRUCT;
    } else if (check_connected(c, t->skel) || sim_json_check_unused(c, t->params)) {
      t->fail_stage = FAIL_POST;
    }
  }
  if (t->fail_stage && sim_json_misspelt_key(c, root, t->params)) t->fail_explained = 1;
  if (t->fail_stage) t->fail_status = c->failed;
}

/* ---- building: the compiled form and a vector of values to a rover ----------------------- */

typedef struct Build {
  const SimRoverTemplate *t;
  SimRover *r;
  SimJsonCtx c;
  double *v;       /* the table's values */
  double *sv;      /* each slot's value in the last pass */
  int cur;         /* next slot */
  int pass;
  int kept;        /* the build failed on the template's kept mistake */
} Build;

/* the kept mistake, when the build has reached it */
static int deferred(Build *b) {
  if (!b->c.failed) {
    b->kept = 1;
    b->c.failed = b->t->fail_status ? b->t->fail_status : SIM_EBADINPUT;
    snprintf(b->c.err, b->c.err_size, "%s", b->t->fail);
  }
  return -1;
}

/* the next number, checked as the reading of the file checks it */
static int val(Build *b, double *out) {
  const SimRoverTemplate *t = b->t;
  if (b->cur >= t->nslot) return deferred(b);
  int k = b->cur++;
  const TplSlot *s = &t->slot[k];
  if (b->pass > 0 && !s->mass) {
    *out = b->sv[k];
    return 0;
  }
  double x = s->number;
  SimJsonRange range = (SimJsonRange)s->range;
  const char *u = s->unit;
  if (s->kind == SLOT_EXPR) {
    x = sim_expr_eval(&s->ex, b->v);
    if (!isfinite(x)) {
      b->c.failed = 1;
      snprintf(b->c.err, b->c.err_size,
               "%s: %s: expression = \"%s\" evaluates to %g: expected a finite number",
               b->c.file, s->path, s->text, x);
      return -1;
    }
    if (!sim_json_in_range(x, range))
      return sim_json_fail(&b->c, s->path, "value %s = %.9g: expected %s%s%s", s->desc, x,
                           sim_json_range_text(range), u ? " in " : "", u ? u : "");
  } else if (s->kind == SLOT_NUMBER && !sim_json_in_range(x, range)) {
    return sim_json_fail(&b->c, s->path, "value %.9g: expected %s%s%s", x,
                         sim_json_range_text(range), u ? " in " : "", u ? u : "");
  }
  b->sv[k] = x;
  *out = x;
  return 0;
}

static int vec(Build *b, int n, double *out) {
  for (int i = 0; i < n; i++)
    if (val(b, &out[i])) return -1;
  return 0;
}

/* a unit axis: a zero vector is an error at path.key */
static int axis(Build *b, const char *path, const char *key, double out[3]) {
  if (vec(b, 3, out)) return -1;
  double n = sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
  if (!(n > 1e-12)) {
    char pp[256];
    return sim_json_fail(&b->c, sim_json_path_key(pp, sizeof pp, path, key),
                         "value [%g, %g, %g]: expected a non-zero direction vector", out[0],
                         out[1], out[2]);
  }
  for (int k = 0; k < 3; k++) out[k] /= n;
  return 0;
}

/* inertia about a symmetry axis a, 6-vector xx yy zz xy xz yz in world axes:
 * I = i_trans (1 - a a^T) + i_axis a a^T */
static void inertia_axisym(double i_axis, double i_trans, const double a[3], double I[6]) {
  double d = i_axis - i_trans;
  I[0] = i_trans + d * a[0] * a[0];
  I[1] = i_trans + d * a[1] * a[1];
  I[2] = i_trans + d * a[2] * a[2];
  I[3] = d * a[0] * a[1];
  I[4] = d * a[0] * a[2];
  I[5] = d * a[1] * a[2];
}

static int build_body(Build *b, const TplElem *e) {
  SimBody *bd = &b->r->body[e->index];
  SimShape *s = &bd->shape;
  char sp[128];
  sim_json_path_key(sp, sizeof sp, e->path, "shape");
  if (vec(b, 3, bd->ref) || vec(b, 3, s->offset)) return -1;
  if (s->type == SIM_SHAPE_BOX) {
    if (vec(b, 3, s->size)) return -1;
    for (int k = 0; k < 3; k++)
      if (!(s->size[k] > 0)) {
        char pp[256];
        return sim_json_fail(&b->c, sim_json_path_key(pp, sizeof pp, sp, "size"),
                             "value %g: expected positive lengths in m", s->size[k]);
      }
  } else if (s->type == SIM_SHAPE_CYLINDER) {
    if (val(b, &s->size[0]) || val(b, &s->size[1]) || axis(b, sp, "axis", s->axis)) return -1;
  } else if (s->type == SIM_SHAPE_SPHERE) {
    if (val(b, &s->size[0])) return -1;
  }
  return 0;
}

static int build_part(Build *b, const TplElem *e) {
  SimRover *r = b->r;
  SimPart *pt = &r->part[e->index];
  const char *path = e->path;
  double off[3];
  if (vec(b, 3, off)) return -1;
  for (int k = 0; k < 3; k++) pt->pos[k] = r->body[pt->body].ref[k] + off[k];
  if (pt->type == SIM_PART_FIXED) {
    /* a given mass, as a uniform box when a size is given, else a point */
    if (val(b, &pt->mass_kg)) return -1;
    if (e->flags & F_BOX) {
      double bx[3];
      if (vec(b, 3, bx)) return -1;
      for (int k = 0; k < 3; k++)
        if (!(bx[k] > 0)) {
          char pp[256];
          return sim_json_fail(&b->c, sim_json_path_key(pp, sizeof pp, path, "box"),
                               "value %g: expected positive box lengths in m", bx[k]);
        }
      double m = pt->mass_kg;
      pt->inertia[0] = m * (bx[1] * bx[1] + bx[2] * bx[2]) / 12.0;
      pt->inertia[1] = m * (bx[0] * bx[0] + bx[2] * bx[2]) / 12.0;
      pt->inertia[2] = m * (bx[0] * bx[0] + bx[1] * bx[1]) / 12.0;
    }
  } else if (pt->type == SIM_PART_WHEEL) {
    double rad, w, t, rho, phi, hub, ng, hg, tg, ax[3];
    if (val(b, &rad) || val(b, &w) || val(b, &t) || val(b, &rho) || val(b, &phi) ||
        val(b, &hub) || val(b, &ng) || val(b, &hg) || val(b, &tg) || axis(b, path, "axis", ax))
      return -1;
    double ia, itr;
    sim_mass_wheel(rad, w, t, rho, phi, hub, ng, hg, tg, &pt->mass_kg, &ia, &itr);
    if (ng > 1000 || ng != floor(ng))
      return sim_json_fail(&b->c, path, "grousers %g: expected a whole number up to 1000", ng);
    r->body[pt->body].grouser_count = (int)ng;
    r->body[pt->body].grouser_height_m = hg;
    inertia_axisym(ia, itr, ax, pt->inertia);
  } else if (pt->type == SIM_PART_LINK) {
    double L, arm, F, s, rho, sig, tmin, ax[3];
    if (val(b, &L) || val(b, &arm) || val(b, &F) || val(b, &s) || val(b, &rho) ||
        val(b, &sig) || val(b, &tmin) || axis(b, path, "axis", ax))
      return -1;
    double wall, itr;
    sim_mass_link(L, arm, F, s, rho, sig, tmin, &pt->mass_kg, &wall, &itr);
    /* a slender rod: no inertia about its own axis beyond the tube's, m s^2/6 */
    inertia_axisym(pt->mass_kg * s * s / 6.0, itr + pt->mass_kg * s * s / 12.0, ax, pt->inertia);
  } else {
    double tau, m0, kt;
    if (val(b, &tau) || val(b, &m0) || val(b, &kt)) return -1;
    pt->mass_kg = sim_mass_actuator(tau, m0, kt);
    /* a compact motor-gearbox: a solid sphere of radius 0.05 m, I = 2/5 m r^2 */
    pt->inertia[0] = pt->inertia[1] = pt->inertia[2] = 0.4 * pt->mass_kg * 0.05 * 0.05;
  }
  return 0;
}

static int build_joint(Build *b, const TplElem *e) {
  SimJoint *j = &b->r->joint[e->index];
  const char *path = e->path;
  char pp[256];
  if (j->type != SIM_JOINT_FIXED && vec(b, 3, j->anchor)) return -1;
  if (j->type == SIM_JOINT_HINGE && axis(b, path, "axis", j->axis)) return -1;
  if (e->flags & F_LIMITS) {
    double l[2] = {0, 0};
    if (vec(b, 2, l)) return -1;
    if (!(l[0] < l[1]))
      return sim_json_fail(&b->c, sim_json_path_key(pp, sizeof pp, path, "limits_deg"),
                           "value [%g, %g]: expected lower < upper (inverted or empty limits)", l[0], l[1]);
    if (l[0] < -180 || l[1] > 180)
      return sim_json_fail(&b->c, sim_json_path_key(pp, sizeof pp, path, "limits_deg"),
                           "value [%g, %g]: expected limits within [-180, 180] degrees", l[0], l[1]);
    j->has_limits = 1;
    j->lo_rad = l[0] * DEG;
    j->hi_rad = l[1] * DEG;
  }
  if ((e->flags & F_STOP) && (val(b, &j->stop_stiffness) || val(b, &j->stop_damping))) return -1;
  if (e->flags & F_SPRING) {
    double rest;
    if (val(b, &j->spring_k) || val(b, &rest)) return -1;
    j->spring_rest_rad = rest * DEG;
  }
  if (val(b, &j->damping)) return -1;
  if (j->act == SIM_ACT_SPEED) {
    if (val(b, &j->act_torque_Nm) || val(b, &j->act_speed_rad_s) || val(b, &j->act_kp) ||
        val(b, &j->act_ki))
      return -1;
  } else if (j->act == SIM_ACT_POSITION) {
    double tdeg;
    if (val(b, &j->act_torque_Nm) || val(b, &tdeg) || val(b, &j->act_gain) ||
        val(b, &j->act_speed_rad_s))
      return -1;
    j->act_target_rad = tdeg * DEG;
    if (j->has_limits && (j->act_target_rad < j->lo_rad || j->act_target_rad > j->hi_rad)) {
      char ap[200], tp[300];
      sim_json_path_key(ap, sizeof ap, path, "actuator");
      return sim_json_fail(&b->c, sim_json_path_key(tp, sizeof tp, ap, "target_deg"),
                           "value %g: expected a target within the joint limits", tdeg);
    }
  }
  return 0;
}

static void build_wheel(Build *b, const TplElem *e) {
  SimRover *r = b->r;
  SimWheel *w = &r->wheel[e->index];
  const SimShape *s = &r->body[w->body].shape;
  w->radius_m = s->size[0];
  w->width_m = s->size[1];
  w->grouser_count = r->body[w->body].grouser_count;
  w->grouser_height_m = r->body[w->body].grouser_height_m;
}

/* mass properties per body and for the whole rover from the parts */
static void sum_masses(SimRover *r) {
  r->mass_kg = 0;
  double mc[3] = {0, 0, 0};
  for (int b = 0; b < r->nbody; b++) {
    SimBody *bd = &r->body[b];
    bd->mass_kg = 0;
    double c[3] = {0, 0, 0};
    for (int i = 0; i < r->npart; i++)
      if (r->part[i].body == b) {
        bd->mass_kg += r->part[i].mass_kg;
        for (int k = 0; k < 3; k++) c[k] += r->part[i].mass_kg * r->part[i].pos[k];
      }
    for (int k = 0; k < 3; k++) bd->com[k] = c[k] / bd->mass_kg;
    /* parallel axis theorem into the body's CoM */
    memset(bd->inertia, 0, sizeof bd->inertia);
    for (int i = 0; i < r->npart; i++) {
      const SimPart *pt = &r->part[i];
      if (pt->body != b) continue;
      double d[3] = {pt->pos[0] - bd->com[0], pt->pos[1] - bd->com[1], pt->pos[2] - bd->com[2]};
      double m = pt->mass_kg, d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      bd->inertia[0] += pt->inertia[0] + m * (d2 - d[0] * d[0]);
      bd->inertia[1] += pt->inertia[1] + m * (d2 - d[1] * d[1]);
      bd->inertia[2] += pt->inertia[2] + m * (d2 - d[2] * d[2]);
      bd->inertia[3] += pt->inertia[3] - m * d[0] * d[1];
      bd->inertia[4] += pt->inertia[4] - m * d[0] * d[2];
      bd->inertia[5] += pt->inertia[5] - m * d[1] * d[2];
    }
    /* point masses alone give a singular tensor: floor each principal term */
    double floor_i = 1e-6 * bd->mass_kg;
    for (int k = 0; k < 3; k++)
      if (bd->inertia[k] < floor_i) bd->inertia[k] = floor_i;
    r->mass_kg += bd->mass_kg;
    for (int k = 0; k < 3; k++) mc[k] += bd->mass_kg * bd->com[k];
  }
  for (int k = 0; k < 3; k++) r->com[k] = mc[k] / r->mass_kg;
}

/* the --set values on the rover's table, with the messages of a --set */
static int apply_overrides(Build *b, const SimOverride *ovr, int novr) {
  SimRover *r = b->r;
  SimJsonCtx *c = &b->c;
  for (int i = 0; i < novr; i++) {
    int rc = sim_params_set(r->params, ovr[i].name, ovr[i].value);
    if (rc == -1) {
      char list[700] = {0};
      size_t k = 0;
      for (int j = 0; j < sim_params_count(r->params) && k < sizeof list - 70; j++)
        if (sim_params_is_settable(r->params, j))
          k += (size_t)snprintf(list + k, sizeof list - k, "%s%s", k ? ", " : "", sim_params_name(r->params, j));
      c->failed = 1;
      snprintf(c->err, c->err_size, "--set %s=%g: unknown parameter \"%s\" of rover family \"%s\" (%s): expected one of %s",
               ovr[i].name, ovr[i].value, ovr[i].name, r->family, c->file, list);
      return -1;
    }
    if (rc == -3) {
      char ex[160];
      c->failed = 1;
      snprintf(c->err, c->err_size, "--set %s=%g: expected %s (the bounds of parameter %s of rover family \"%s\", %s)",
               ovr[i].name, ovr[i].value,
               sim_params_expect_text(r->params, ovr[i].name, ex, sizeof ex), ovr[i].name,
               r->family, sim_params_where(r->params, ovr[i].name));
      return -1;
    }
    if (rc == -2) {
      c->failed = 1;
      snprintf(c->err, c->err_size, "--set %s=%g: \"%s\" of rover family \"%s\" (%s) is derived, not a parameter: expected a name from $.parameters",
               ovr[i].name, ovr[i].value, ovr[i].name, r->family, c->file);
      return -1;
    }
  }
  return 0;
}

/* one pass of the fixed point at total_mass = m_guess */
static int build_pass(Build *b, double m_guess) {
  const SimRoverTemplate *t = b->t;
  const SimParamsPlan *pl = &t->plan;
  b->v[t->total_mass] = m_guess;
  for (int k = 0; k < pl->n; k++) {
    if (b->pass > 0 && !pl->depends[pl->entry[k]]) continue;
    if (!isfinite(sim_params_plan_eval(t->params, pl, k, b->v, b->c.err, b->c.err_size))) {
      b->c.failed = 1;
      return -1;
    }
  }
  if (t->fail_stage == FAIL_PLAN) return deferred(b);
  b->cur = 0;
  for (int i = 0; i < t->nel; i++) {
    const TplElem *e = &t->el[i];
    int rc = 0;
    switch (e->kind) {
      case EL_BODY: rc = build_body(b, e); break;
      case EL_PART: rc = build_part(b, e); break;
      case EL_JOINT: rc = build_joint(b, e); break;
      default: build_wheel(b, e); break;
    }
    if (rc) return -1;
  }
  if (t->fail_stage == FAIL_STRUCT) return deferred(b);
  sum_masses(b->r);
  return 0;
}

static int build_rover(Build *b, const SimOverride *ovr, int novr) {
  const SimRoverTemplate *t = b->t;
  SimRover *r = b->r;
  if (apply_overrides(b, ovr, novr)) return -1;
  int n = sim_params_count(r->params);
  for (int i = 0; i < n; i++) b->v[i] = sim_params_value_at(r->params, i);
  /* fixed point: part masses depend on total_mass through link loads and motor sizing */
  double m_guess = 100.0; /* kg, any positive start: the iteration converges from it */
  double gap = 0;          /* the last pass's change of the total [kg] */
  for (int it = 0; it < 50; it++) {
    b->pass = it;
    if (build_pass(b, m_guess)) return -1;
    r->mass_iterations = it + 1;
    gap = fabs(r->mass_kg - m_guess);
    if (gap <= 1e-9 * r->mass_kg) break;
    m_guess = r->mass_kg;
  }
  for (int i = 0; i < n; i++) sim_params_set_value_at(r->params, i, b->v[i]);
  /* the last pass's change, not the guess it ends on (that equals the total after the last
   * pass whatever happened) */
  if (!(gap <= 1e-6 * r->mass_kg))
    return sim_json_fail_as(&b->c, SIM_ENOCONVERGE, "$", "the mass model does not converge (total_mass %g kg, changed by %g kg in the 50th pass): expected part masses that grow slower than the total", r->mass_kg, gap);
  if (t->fail_stage == FAIL_POST) return deferred(b);
  /* magnitudes a rigid-body solver can carry: finite, and within a planetary rover's range */
  if (!(r->mass_kg < 1e6))
    return sim_json_fail(&b->c, "$.bodies", "total mass %g kg: expected less than 1e6 kg", r->mass_kg);
  for (int i = 0; i < r->nbody; i++) {
    const SimBody *bd = &r->body[i];
    for (int k = 0; k < 3; k++)
      if (!(fabs(bd->ref[k]) < 1e3) || !(fabs(bd->shape.size[k]) < 1e3) || !isfinite(bd->inertia[k])) {
        char p[64];
        snprintf(p, sizeof p, "$.bodies[%d]", i);
        return sim_json_fail(&b->c, p, "body \"%s\": position or size beyond 1000 m: expected a rover-sized body", bd->name);
      }
  }
  return 0;
}

/* after a failed build: the overrides in force, unless the message is about one of them or
 * names a misspelt key */
static void add_overrides_note(int explained, char *err, size_t err_size,
                               const SimOverride *ovr, int novr) {
  if (explained || novr <= 0 || strncmp(err, "--set ", 6) == 0) return;
  size_t k = strlen(err);
  for (int i = 0; i < novr && k + 80 < err_size; i++)
    k += (size_t)snprintf(err + k, err_size - k, "%s%s=%g%s", i ? ", " : " (with --set ",
                          ovr[i].name, ovr[i].value, i == novr - 1 ? ")" : "");
}

SimRover *sim_rover_template_build_status(const SimRoverTemplate *t, const SimOverride *ovr,
                                          int novr, SimStatus *status, char *err,
                                          size_t err_size) {
  SimStatus st_none;
  if (!status) status = &st_none;
  *status = SIM_OK;
  SimRover *r = malloc(sizeof *r);
  int n = sim_params_count(t->params);
  double *v = malloc((size_t)(n > 0 ? n : 1) * sizeof *v);
  double *sv = malloc((size_t)(t->nslot > 0 ? t->nslot : 1) * sizeof *sv);
  if (!r || !v || !sv) {
    free(r);
    free(v);
    free(sv);
    snprintf(err, err_size, "%s: out of memory", t->file);
    *status = SIM_ENOMEM;
    return NULL;
  }
  memcpy(r, t->skel, sizeof *r);
  r->params = sim_params_clone_values(t->params);
  Build b = {t, r, {t->file, err, err_size, 0}, v, sv, 0, 0, 0};
  int rc = r->params ? build_rover(&b, ovr, novr)
                     : sim_json_fail_as(&b.c, SIM_ENOMEM, "$", "out of memory");
  free(v);
  free(sv);
  if (rc) {
    *status = b.c.failed ? (SimStatus)b.c.failed : SIM_EBADINPUT;
    add_overrides_note(b.kept && t->fail_explained, err, err_size, ovr, novr);
    sim_rover_free(r);
    return NULL;
  }
  return r;
}

SimRover *sim_rover_template_build(const SimRoverTemplate *t, const SimOverride *ovr, int novr,
                                   char *err, size_t err_size) {
  return sim_rover_template_build_status(t, ovr, novr, NULL, err, err_size);
}

SimRover *sim_rover_template_build_values_status(const SimRoverTemplate *t, const double *values,
                                                 SimStatus *status, char *err,
                                                 size_t err_size) {
  /* the values that differ from the file's, as overrides: the same checks and messages */
  SimOverride *ovr = malloc((size_t)(t->nsettable > 0 ? t->nsettable : 1) * sizeof *ovr);
  if (!ovr) {
    snprintf(err, err_size, "%s: out of memory", t->file);
    if (status) *status = SIM_ENOMEM;
    return NULL;
  }
  int novr = 0;
  for (int i = 0; i < t->nsettable; i++) {
    int e = t->settable[i];
    double file = sim_params_value_at(t->params, e);
    if (memcmp(&file, &values[i], sizeof file) == 0) continue;
    snprintf(ovr[novr].name, sizeof ovr[novr].name, "%s", sim_params_name(t->params, e));
    ovr[novr].value = values[i];
    novr++;
  }
  SimRover *r = sim_rover_template_build_status(t, ovr, novr, status, err, err_size);
  free(ovr);
  return r;
}

SimRover *sim_rover_template_build_values(const SimRoverTemplate *t, const double *values,
                                          char *err, size_t err_size) {
  return sim_rover_template_build_values_status(t, values, NULL, err, err_size);
}

int sim_rover_template_param_count(const SimRoverTemplate *t) { return t->nsettable; }

const char *sim_rover_template_param_name(const SimRoverTemplate *t, int i) {
  return i >= 0 && i < t->nsettable ? sim_params_name(t->params, t->settable[i]) : NULL;
}

int sim_rover_template_param_index(const SimRoverTemplate *t, const char *name) {
  for (int i = 0; i < t->nsettable; i++)
    if (strcmp(sim_params_name(t->params, t->settable[i]), name) == 0) return i;
  return -1;
}

double sim_rover_template_param_value(const SimRoverTemplate *t, int i) {
  return i >= 0 && i < t->nsettable ? sim_params_value_at(t->params, t->settable[i]) : NAN;
}

const char *sim_rover_template_family(const SimRoverTemplate *t) { return t->skel->family; }

void sim_rover_template_free(SimRoverTemplate *t) {
  if (!t) return;
  for (int i = 0; i < t->nslot; i++) free_slot(&t->slot[i]);
  free(t->slot);
  for (int i = 0; i < t->nel; i++) free(t->el[i].path);
  free(t->el);
  sim_params_plan_free(&t->plan);
  sim_params_free(t->params);
  free(t->skel);
  free(t->settable);
  free(t);
}

/* ---- loading ------------------------------------------------------------------------------ */

/* compiles a parsed file. NULL with err when the file fails before any override could matter
 * (*had_table says whether its parameter table was made: a --set list is then added to the
 * message, as for any later failure). Otherwise the template, which may hold a kept mistake. */
static SimRoverTemplate *compile_root(const char *name, const cJSON *root, SimStatus *status,
                                      char *err, size_t err_size, int *had_table) {
  *had_table = 0;
  SimRoverTemplate *t = calloc(1, sizeof *t);
  SimRover *skel = t ? calloc(1, sizeof *skel) : NULL;
  if (!skel) {
    free(t);
    snprintf(err, err_size, "%s: out of memory", name);
    *status = SIM_ENOMEM;
    return NULL;
  }
  t->skel = skel;
  snprintf(t->file, sizeof t->file, "%s", name);
  snprintf(skel->file, sizeof skel->file, "%s", name);
  Compile cc = {t, {t->file, t->fail, sizeof t->fail, 0}};
  if (compile_table(&cc, root)) {
    *had_table = t->params != NULL;
    snprintf(err, err_size, "%s", t->fail);
    *status = cc.c.failed ? (SimStatus)cc.c.failed : SIM_EBADINPUT;
    sim_rover_template_free(t);
    return NULL;
  }
  compile_model(&cc, root);
  return t;
}

static SimRoverTemplate *compile_text(const char *name, const char *text, size_t len, int file,
                                      SimStatus *status, char *err, size_t err_size,
                                      int *had_table) {
  SimJsonCtx c = {name, err, err_size, 0};
  *had_table = 0;
  *status = SIM_OK;
  cJSON *root = file ? sim_json_load_file(&c, name) : sim_json_parse_text(&c, text, len);
  if (!root) {
    *status = c.failed ? (SimStatus)c.failed : SIM_EBADINPUT;
    return NULL;
  }
  SimRoverTemplate *t = compile_root(name, root, status, err, err_size, had_table);
  cJSON_Delete(root);
  return t;
}

/* a template must build: a kept mistake fails it */
static SimRoverTemplate *checked(SimRoverTemplate *t, SimStatus *status, char *err,
                                 size_t err_size) {
  if (t && t->fail_stage) {
    snprintf(err, err_size, "%s", t->fail);
    *status = t->fail_status ? (SimStatus)t->fail_status : SIM_EBADINPUT;
    sim_rover_template_free(t);
    return NULL;
  }
  return t;
}

SimRoverTemplate *sim_rover_template_load_status(const char *path, SimStatus *status, char *err,
                                                 size_t err_size) {
  int had;
  SimStatus st_none;
  if (!status) status = &st_none;
  return checked(compile_text(path, NULL, 0, 1, status, err, err_size, &had), status, err,
                 err_size);
}

SimRoverTemplate *sim_rover_template_load(const char *path, char *err, size_t err_size) {
  return sim_rover_template_load_status(path, NULL, err, err_size);
}

SimRoverTemplate *sim_rover_template_load_text(const char *name, const char *text, size_t len,
                                               char *err, size_t err_size) {
  int had;
  SimStatus st;
  return checked(compile_text(name, text, len, 0, &st, err, err_size, &had), &st, err, err_size);
}

static SimRover *load_and_build(const char *name, const char *text, size_t len, int file,
                                const SimOverride *ovr, int novr, SimStatus *status, char *err,
                                size_t err_size) {
  int had_table;
  SimStatus st_none;
  if (!status) status = &st_none;
  SimRoverTemplate *t = compile_text(name, text, len, file, status, err, err_size, &had_table);
  if (!t) {
    if (had_table) add_overrides_note(0, err, err_size, ovr, novr);
    return NULL;
  }
  SimRover *r = sim_rover_template_build_status(t, ovr, novr, status, err, err_size);
  sim_rover_template_free(t);
  return r;
}

SimRover *sim_rover_load_status(const char *path, const SimOverride *ovr, int novr,
                                SimStatus *status, char *err, size_t err_size) {
  return load_and_build(path, NULL, 0, 1, ovr, novr, status, err, err_size);
}

SimRover *sim_rover_load(const char *path, const SimOverride *ovr, int novr, char *err,
                         size_t err_size) {
  return load_and_build(path, NULL, 0, 1, ovr, novr, NULL, err, err_size);
}

SimRover *sim_rover_load_text(const char *name, const char *text, size_t len,
                              const SimOverride *ovr, int novr, char *err, size_t err_size) {
  return load_and_build(name, text, len, 0, ovr, novr, NULL, err, err_size);
}
