/* test_template.c - rover templates (sim/rover_template.c): designs built one after another
 * from one compiled rover file equal, field for field, the rover sim_rover_load gives for the
 * same --set values, and run to the same metrics bit for bit; by-index values equal named
 * ones; a refused value gives the message of the loader; a template refuses a file no value
 * mends; a rover outlives its template.
 *
 *   test_template fields    every family, designs in turn, against sim_rover_load
 *   test_template run       a short run of a built design against the loaded one
 *   test_template errors    the messages of refused values and files */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ensure.h"
#include "rover.h"
#include "sim.h"

static int same_d(const double *a, const double *b, int n) {
  return memcmp(a, b, (size_t)n * sizeof *a) == 0;
}

static void rover_path(const char *family, char *buf, size_t size) {
  snprintf(buf, size, "%s/rovers/%s.json", ROVERLAB_ASSETS_BUILD, family);
}

/* every field of the model that a run or a listing reads; reports the first that differs */
static int same_rover(const SimRover *a, const SimRover *b) {
#define DIFF(what)                                    \
  do {                                                \
    fprintf(stderr, "differs: %s\n", what);           \
    return 0;                                         \
  } while (0)
  if (strcmp(a->family, b->family) || strcmp(a->file, b->file)) DIFF("family or file");
  if (a->nbody != b->nbody || a->njoint != b->njoint || a->nwheel != b->nwheel ||
      a->npart != b->npart)
    DIFF("counts");
  if (!same_d(&a->mass_kg, &b->mass_kg, 1) || !same_d(a->com, b->com, 3)) DIFF("mass or com");
  if (a->mass_iterations != b->mass_iterations) DIFF("mass iterations");
  for (int i = 0; i < a->nbody; i++) {
    const SimBody *x = &a->body[i], *y = &b->body[i];
    if (strcmp(x->name, y->name) || x->shape.type != y->shape.type ||
        x->shape.collide != y->shape.collide || x->grouser_count != y->grouser_count)
      DIFF(x->name);
    if (!same_d(x->ref, y->ref, 3) || !same_d(x->shape.size, y->shape.size, 3) ||
        !same_d(x->shape.axis, y->shape.axis, 3) || !same_d(x->shape.offset, y->shape.offset, 3) ||
        !same_d(&x->mass_kg, &y->mass_kg, 1) || !same_d(x->com, y->com, 3) ||
        !same_d(x->inertia, y->inertia, 6) || !same_d(&x->grouser_height_m, &y->grouser_height_m, 1))
      DIFF(x->name);
  }
  for (int i = 0; i < a->njoint; i++) {
    const SimJoint *x = &a->joint[i], *y = &b->joint[i];
    if (strcmp(x->name, y->name) || x->type != y->type || x->parent != y->parent ||
        x->child != y->child || x->has_limits != y->has_limits || x->passive != y->passive ||
        x->act != y->act)
      DIFF(x->name);
    double u[] = {x->lo_rad, x->hi_rad, x->stop_stiffness, x->stop_damping, x->spring_k,
                  x->spring_rest_rad, x->damping, x->act_torque_Nm, x->act_speed_rad_s,
                  x->act_target_rad, x->act_gain, x->act_kp, x->act_ki};
    double w[] = {y->lo_rad, y->hi_rad, y->stop_stiffness, y->stop_damping, y->spring_k,
                  y->spring_rest_rad, y->damping, y->act_torque_Nm, y->act_speed_rad_s,
                  y->act_target_rad, y->act_gain, y->act_kp, y->act_ki};
    if (!same_d(x->anchor, y->anchor, 3) || !same_d(x->axis, y->axis, 3) || !same_d(u, w, 13))
      DIFF(x->name);
  }
  for (int i = 0; i < a->nwheel; i++) {
    const SimWheel *x = &a->wheel[i], *y = &b->wheel[i];
    if (strcmp(x->name, y->name) || x->body != y->body || x->joint != y->joint ||
        x->grouser_count != y->grouser_count || !same_d(&x->radius_m, &y->radius_m, 1) ||
        !same_d(&x->width_m, &y->width_m, 1) || !same_d(&x->grouser_height_m, &y->grouser_height_m, 1))
      DIFF(x->name);
  }
  for (int i = 0; i < a->npart; i++) {
    const SimPart *x = &a->part[i], *y = &b->part[i];
    if (strcmp(x->name, y->name) || x->type != y->type || x->body != y->body ||
        !same_d(&x->mass_kg, &y->mass_kg, 1) || !same_d(x->pos, y->pos, 3) ||
        !same_d(x->inertia, y->inertia, 6))
      DIFF(x->name);
  }
  int n = sim_params_count(a->params);
  if (n != sim_params_count(b->params)) DIFF("parameter count");
  for (int i = 0; i < n; i++) {
    double va = sim_params_value_at(a->params, i), vb = sim_params_value_at(b->params, i);
    if (strcmp(sim_params_name(a->params, i), sim_params_name(b->params, i)) ||
        sim_params_is_settable(a->params, i) != sim_params_is_settable(b->params, i) ||
        !same_d(&va, &vb, 1))
      DIFF(sim_params_name(a->params, i));
  }
  char la[4096], lb[4096];
  sim_rover_param_names(a, la, sizeof la);
  sim_rover_param_names(b, lb, sizeof lb);
  if (strcmp(la, lb)) DIFF("parameter names");
  return 1;
#undef DIFF
}

/* design k of a family: a few parameters moved from the file's values */
static int design(const SimRoverTemplate *t, int k, SimOverride *o) {
  static const char *const names[] = {"wheel_radius", "track", "wheel_width", "com_height"};
  static const double scale[4][3] = {
      {1.0, 1.1, 0.9}, {1.0, 0.95, 1.05}, {1.0, 1.2, 0.85}, {1.0, 0.9, 1.1}};
  int n = 0;
  for (int i = 0; i < 4; i++) {
    int ip = sim_rover_template_param_index(t, names[i]);
    if (ip < 0 || k % 3 == 0) continue;
    snprintf(o[n].name, sizeof o[n].name, "%s", names[i]);
    o[n].value = sim_rover_template_param_value(t, ip) * scale[i][k % 3];
    n++;
  }
  return n;
}

static void check_fields(void) {
  static const char *const families[] = {"exomars", "rocker_bogie", "four_wheel"};
  /* designs in an order that returns to earlier ones: nothing of one build leaks into the
   * next */
  static const int order[] = {1, 0, 2, 1, 0, 2, 2};
  char path[1024], err[2048];
  for (int f = 0; f < 3; f++) {
    rover_path(families[f], path, sizeof path);
    SimRoverTemplate *t = sim_rover_template_load(path, err, sizeof err);
    ENSURE(t != NULL);
    if (!t) {
      fprintf(stderr, "%s\n", err);
      continue;
    }
    ENSURE(strcmp(sim_rover_template_family(t), families[f]) == 0);
    int np = sim_rover_template_param_count(t);
    ENSURE(np > 5);
    double *v = malloc((size_t)np * sizeof *v);
    for (size_t q = 0; q < sizeof order / sizeof order[0]; q++) {
      SimOverride o[8];
      int no = design(t, order[q], o);
      SimRover *built = sim_rover_template_build(t, o, no, err, sizeof err);
      SimRover *loaded = sim_rover_load(path, o, no, err, sizeof err);
      ENSURE(built && loaded);
      if (built && loaded) {
        ENSURE(same_rover(built, loaded));
        /* the mass differs between the designs that move a parameter */
        printf("%s design %d: %.6f kg, %d mass passes\n", families[f], order[q],
               sim_rover_mass(built), built->mass_iterations);
      }
      /* the same values by index */
      for (int i = 0; i < np; i++) v[i] = sim_rover_template_param_value(t, i);
      for (int i = 0; i < no; i++) v[sim_rover_template_param_index(t, o[i].name)] = o[i].value;
      SimRover *by_index = sim_rover_template_build_values(t, v, err, sizeof err);
      ENSURE(by_index && loaded && same_rover(by_index, loaded));
      sim_rover_free(by_index);
      sim_rover_free(built);
      sim_rover_free(loaded);
    }
    /* a rover outlives its template */
    SimRover *keep = sim_rover_template_build(t, NULL, 0, err, sizeof err);
    sim_rover_template_free(t);
    SimRover *loaded = sim_rover_load(path, NULL, 0, err, sizeof err);
    ENSURE(keep && loaded && same_rover(keep, loaded));
    double r1 = 0, r2 = -1;
    ENSURE(keep && sim_rover_param(keep, "wheel_radius", &r1) == 0);
    ENSURE(loaded && sim_rover_param(loaded, "wheel_radius", &r2) == 0 && r1 == r2);
    sim_rover_free(keep);
    sim_rover_free(loaded);
    free(v);
  }
  /* designs differ from each other: the comparison above is not of one rover with itself */
  rover_path("exomars", path, sizeof path);
  SimOverride big = {"wheel_radius", 0.2};
  SimRover *a = sim_rover_load(path, NULL, 0, err, sizeof err);
  SimRover *b = sim_rover_load(path, &big, 1, err, sizeof err);
  ENSURE(a && b && !same_rover(a, b));
  ENSURE(a && b && sim_rover_mass(a) != sim_rover_mass(b));
  sim_rover_free(a);
  sim_rover_free(b);
}

/* metrics of a 2 s run of flat_hard, as raw bytes of the fields a run computes */
static void run_metrics(const SimRover *r, SimMetrics *m, double pose[7]) {
  char path[1024], err[2048];
  snprintf(path, sizeof path, "%s/scenarios/flat_hard.json", ROVERLAB_ASSETS_BUILD);
  SimOverride dur = {"speed", 0.05};
  SimScenario *sc = sim_scenario_load(path, &dur, 1, NULL, err, sizeof err);
  ENSURE(sc != NULL);
  if (!sc) return;
  ENSURE(sim_scenario_set(sc, SIM_SCENARIO_DURATION, 4.0, err, sizeof err) == 0);
  SimRun *run = sim_run_create(r, sc, NULL, err, sizeof err);
  ENSURE(run != NULL);
  if (!run) return;
  sim_run_to_end(run);
  *m = *sim_run_metrics(run);
  memset(pose, 0, 7 * sizeof *pose);
  pose[0] = m->distance_m;
  pose[1] = m->energy_J;
  pose[2] = m->avg_power_W;
  pose[3] = m->static_stability_deg;
  pose[4] = m->force_angle_min;
  pose[5] = m->mean_slip;
  pose[6] = m->traction_sum_N;
  sim_run_free(run);
  sim_scenario_free(sc);
}

static void check_run(void) {
  char path[1024], err[2048];
  rover_path("exomars", path, sizeof path);
  SimRoverTemplate *t = sim_rover_template_load(path, err, sizeof err);
  ENSURE(t != NULL);
  if (!t) return;
  SimOverride o[2] = {{"wheel_radius", 0.15}, {"track", 1.3}};
  /* build another design first: the one compared is not the template's first build */
  SimRover *other = sim_rover_template_build(t, o + 1, 1, err, sizeof err);
  SimRover *built = sim_rover_template_build(t, o, 2, err, sizeof err);
  SimRover *loaded = sim_rover_load(path, o, 2, err, sizeof err);
  ENSURE(other && built && loaded);
  if (!other || !built || !loaded) return;
  SimMetrics mb, ml;
  double pb[7], pl[7];
  run_metrics(built, &mb, pb);
  run_metrics(loaded, &ml, pl);
  printf("built: %.9f m, %.9f J; loaded: %.9f m, %.9f J; %ld and %ld steps\n", pb[0], pb[1],
         pl[0], pl[1], mb.steps, ml.steps);
  ENSURE(mb.steps == ml.steps && mb.steps > 100);
  ENSURE(mb.outcome == ml.outcome);
  ENSURE(same_d(pb, pl, 7));
  ENSURE(same_d(&mb.mass_kg, &ml.mass_kg, 1) && same_d(mb.wheel_energy_J, ml.wheel_energy_J, mb.nwheel));
  ENSURE(pb[0] > 0.01); /* it drove */
  sim_rover_free(other);
  sim_rover_free(built);
  sim_rover_free(loaded);
  sim_rover_template_free(t);
}

/* a build and a load with the same values fail with the same message */
static void same_failure(const SimRoverTemplate *t, const char *path, const SimOverride *o,
                         int n, const char *part) {
  char e1[2048] = "", e2[2048] = "";
  SimRover *a = sim_rover_template_build(t, o, n, e1, sizeof e1);
  SimRover *b = sim_rover_load(path, o, n, e2, sizeof e2);
  printf("refused: %s\n", e1);
  ENSURE(a == NULL && b == NULL);
  ENSURE(strcmp(e1, e2) == 0);
  ENSURE(strstr(e1, part) != NULL);
  sim_rover_free(a);
  sim_rover_free(b);
}

static void check_errors(void) {
  char path[1024], err[2048];
  rover_path("exomars", path, sizeof path);
  SimRoverTemplate *t = sim_rover_template_load(path, err, sizeof err);
  ENSURE(t != NULL);
  if (!t) return;
  SimOverride bounds = {"wheel_radius", 5};
  same_failure(t, path, &bounds, 1, "--set wheel_radius=5: expected a value from");
  SimOverride unknown = {"wheel_radis", 0.2};
  same_failure(t, path, &unknown, 1, "unknown parameter \"wheel_radis\"");
  SimOverride derived = {"total_mass", 3};
  same_failure(t, path, &derived, 1, "is derived, not a parameter");
  /* by index: a value out of bounds is named as its --set would be */
  int np = sim_rover_template_param_count(t);
  double *v = malloc((size_t)np * sizeof *v);
  for (int i = 0; i < np; i++) v[i] = sim_rover_template_param_value(t, i);
  v[sim_rover_template_param_index(t, "wheel_radius")] = 5;
  char e1[2048] = "", e2[2048] = "";
  SimRover *a = sim_rover_template_build_values(t, v, e1, sizeof e1);
  SimRover *b = sim_rover_load(path, &bounds, 1, e2, sizeof e2);
  ENSURE(a == NULL && b == NULL && strcmp(e1, e2) == 0);
  free(v);
  ENSURE(sim_rover_template_param_index(t, "nosuch") == -1);
  ENSURE(sim_rover_template_param_name(t, np) == NULL);
  ENSURE(isnan(sim_rover_template_param_value(t, -1)));
  sim_rover_template_free(t);

  /* a value that breaks a derived quantity: the message names the field the reading meets */
  static const char *const text =
      "{\"family\": \"t\", \"parameters\": {\"r\": {\"value\": 0.1, \"min\": -1, \"max\": 1}},"
      " \"derived\": {\"d\": \"r*2\"},"
      " \"bodies\": [{\"name\": \"c\", \"ref\": [0, 0, \"d\"], \"shape\": {\"type\": \"box\","
      " \"size\": [1, 1, \"d\"]}, \"parts\": [{\"name\": \"p\", \"type\": \"fixed\", \"mass\": 10}]},"
      " {\"name\": \"w1\", \"ref\": [0, 1, 0], \"shape\": {\"type\": \"cylinder\", \"radius\": \"r\","
      " \"length\": 0.1}, \"parts\": [{\"name\": \"w1\", \"type\": \"fixed\", \"mass\": 1}]},"
      " {\"name\": \"w2\", \"ref\": [1, 1, 0], \"shape\": {\"type\": \"cylinder\", \"radius\": 0.1,"
      " \"length\": 0.1}, \"parts\": [{\"name\": \"w2\", \"type\": \"fixed\", \"mass\": 1}]},"
      " {\"name\": \"w3\", \"ref\": [1, -1, 0], \"shape\": {\"type\": \"cylinder\", \"radius\": 0.1,"
      " \"length\": 0.1}, \"parts\": [{\"name\": \"w3\", \"type\": \"fixed\", \"mass\": 1}]}],"
      " \"joints\": [{\"name\": \"j1\", \"type\": \"hinge\", \"parent\": \"c\", \"child\": \"w1\","
      " \"anchor\": [0, 1, 0], \"axis\": [0, 1, 0], \"actuator\": {\"type\": \"speed\","
      " \"stall_torque\": 1, \"no_load_speed\": 1}},"
      " {\"name\": \"j2\", \"type\": \"hinge\", \"parent\": \"c\", \"child\": \"w2\","
      " \"anchor\": [1, 1, 0], \"axis\": [0, 1, 0], \"actuator\": {\"type\": \"speed\","
      " \"stall_torque\": 1, \"no_load_speed\": 1}},"
      " {\"name\": \"j3\", \"type\": \"hinge\", \"parent\": \"c\", \"child\": \"w3\","
      " \"anchor\": [1, -1, 0], \"axis\": [0, 1, 0], \"actuator\": {\"type\": \"speed\","
      " \"stall_torque\": 1, \"no_load_speed\": 1}}],"
      " \"wheels\": [{\"name\": \"a\", \"body\": \"w1\", \"joint\": \"j1\"},"
      " {\"name\": \"b\", \"body\": \"w2\", \"joint\": \"j2\"},"
      " {\"name\": \"c\", \"body\": \"w3\", \"joint\": \"j3\"}]}";
  t = sim_rover_template_load_text("t.json", text, strlen(text), err, sizeof err);
  ENSURE(t != NULL);
  if (!t) {
    fprintf(stderr, "%s\n", err);
    return;
  }
  SimRover *ok = sim_rover_template_build(t, NULL, 0, err, sizeof err);
  ENSURE(ok != NULL);
  sim_rover_free(ok);
  /* r = -0.5: the box height d = -1 is refused at $.bodies[0].shape.size, and the cylinder
   * radius r at $.bodies[1] is never reached */
  SimOverride neg = {"r", -0.5};
  char e3[2048] = "", e4[2048] = "";
  SimRover *x = sim_rover_template_build(t, &neg, 1, e3, sizeof e3);
  SimRover *y = sim_rover_load_text("t.json", text, strlen(text), &neg, 1, e4, sizeof e4);
  printf("refused: %s\n", e3);
  ENSURE(x == NULL && y == NULL && strcmp(e3, e4) == 0);
  ENSURE(strstr(e3, "t.json: $.bodies[0].shape.size: value -1: expected positive lengths") != NULL);
  ENSURE(strstr(e3, "(with --set r=-0.5)") != NULL);
  sim_rover_template_free(t);

  /* a file no value mends: refused by the template with the loader's message */
  static const char *const bad = "{\"family\": \"t\", \"parameters\": {\"a\": 1},"
                                 " \"derived\": {\"b\": \"c + a\"}, \"bodies\": []}";
  char e5[2048] = "", e6[2048] = "";
  t = sim_rover_template_load_text("bad.json", bad, strlen(bad), e5, sizeof e5);
  SimRover *z = sim_rover_load_text("bad.json", bad, strlen(bad), NULL, 0, e6, sizeof e6);
  printf("refused: %s\n", e5);
  ENSURE(t == NULL && z == NULL && strcmp(e5, e6) == 0);
  ENSURE(strstr(e5, "unknown name 'c'") != NULL);
}

int main(int argc, char **argv) {
  const char *what = argc > 1 ? argv[1] : "fields";
  if (strcmp(what, "fields") == 0) check_fields();
  else if (strcmp(what, "run") == 0) check_run();
  else if (strcmp(what, "errors") == 0) check_errors();
  else {
    fprintf(stderr, "usage: test_template fields|run|errors\n");
    return 2;
  }
  return ENSURE_DONE();
}
