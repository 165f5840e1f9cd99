/* sim.h - roverlab's simulation library: load a rover and a scenario, run it headless,
 * read its metrics. Units are SI throughout (angles in radians unless a name says _deg).
 *
 *   char err[1024];
 *   SimScenario *sc = sim_scenario_load("assets/scenarios/flat_hard.json", NULL, 0, NULL, err, sizeof err);
 *   SimRover *rv = sim_rover_load("assets/rovers/exomars.json", NULL, 0, err, sizeof err);
 *   SimRun *run = sim_run_create(rv, sc, NULL, err, sizeof err);
 *   sim_run_to_end(run);
 *   printf("%s %.2f W\n", sim_outcome_name(sim_run_metrics(run)->outcome),
 *          sim_run_metrics(run)->avg_power_W);
 *   sim_run_free(run); sim_rover_free(rv); sim_scenario_free(sc);
 *
 * Loaders return NULL and fill err ("file: JSON path: value: expected ...") on bad input.
 * A run never aborts: a non-finite or exploding state ends it with outcome "unstable".
 *
 * Several runs in one process, and threads:
 * - Any number of runs may be live in one thread and stepped in any order: each gives exactly
 *   the numbers it gives alone. ODE's random state (QuickStep reorders its rows with it) is
 *   one per process; every run keeps its own copy and swaps it in around each step.
 * - Stepping or creating runs in two threads at once is not safe: that random state, and what
 *   dInitODE2 / dAllocateODEDataForThread set up, are shared by the process. Parallel runs
 *   belong in separate processes (or MPI ranks).
 * - Loading (rovers, templates, scenarios, soils) and building from a template are not
 *   reentrant: libmatheval parses with global state, and a template's expressions hold the
 *   values of the build under way. One thread at a time.
 * - A loaded rover, scenario or soil set is never written by the runs that read it: several
 *   threads may read it, and several runs may share it (a scenario's sim_scenario_set belongs
 *   before its runs are created). */
#ifndef ROVERLAB_SIM_H
#define ROVERLAB_SIM_H
#include <signal.h>
#include <stddef.h>
#include <stdio.h>

#include "soil_plugin.h"
#include "terra.h"
#include "relief.h"
#include "stones.h"

#define SIM_OVERRIDE_NAME_MAX 64
#define SIM_MAX_WHEELS 8        /* wheels of one rover */
#define SIM_MAX_PATCHES 7
#define SIM_MAX_DRAWBAR 16
#define SIM_MAX_VARIANT_AXES 6
#define SIM_MAX_VARIANT_VALUES 16

/* one --set name=value */
typedef struct SimOverride {
  char name[SIM_OVERRIDE_NAME_MAX];
  double value;
} SimOverride;

/* parses "name=value" into o; returns 0, or -1 with err filled. */
int sim_override_parse(const char *text, SimOverride *o, char *err, size_t err_size);

/* ---- status --------------------------------------------------------------------------- */
/* why a load failed, beside its message. The loaders keep their "NULL / -1 with err" form;
 * their *_status forms (and SimCase.status) also say which kind of failure it was. */
typedef enum SimStatus {
  SIM_OK = 0,
  SIM_EBADINPUT = 1,  /* a file or value is not valid: err names it and what was expected */
  SIM_ENOCONVERGE,    /* no solution was found (the rover's mass fixed point) */
  SIM_ENOMEM,         /* out of memory */
  SIM_EIO             /* a file could not be opened or read */
} SimStatus;
/* "ok", "bad input", "no convergence", "out of memory", "i/o error"; NULL otherwise */
const char *sim_status_name(SimStatus s);

/* ---- file names ----------------------------------------------------------------------- */
/* 1 when s names an asset (no '/', not ending in ".json"), 0 when it is a path */
int sim_path_is_name(const char *s);

/* where a file is, into out (size bytes): "a name or a path, relative to the file".
 * With kind given, a name is the asset <assets_dir>/<kind>/<name>.json (assets_dir NULL: the
 * current folder). Otherwise, and for a path, an absolute path is itself and a relative one is
 * taken from the folder of `file` (NULL, or a file without a folder: the current folder).
 * returns -1 when a name has no readable file (out still holds where it was looked for), else
 * the length of the whole path (size or more: out was cut). */
int sim_path_resolve(const char *name, const char *file, const char *assets_dir,
                     const char *kind, char *out, size_t size);

/* ---- rover ---------------------------------------------------------------------------- */
typedef struct SimRover SimRover;

/* loads and validates a rover file, applying the overrides (unknown names are errors). */
SimRover *sim_rover_load(const char *path, const SimOverride *ovr, int novr, char *err,
                         size_t err_size);
/* the same from text in memory; `name` stands for the file in messages. */
SimRover *sim_rover_load_text(const char *name, const char *text, size_t len,
                              const SimOverride *ovr, int novr, char *err, size_t err_size);
/* sim_rover_load that also says why it failed (status may be NULL; SIM_OK on success) */
SimRover *sim_rover_load_status(const char *path, const SimOverride *ovr, int novr,
                                SimStatus *status, char *err, size_t err_size);
void sim_rover_free(SimRover *r);

const char *sim_rover_family(const SimRover *r);
double sim_rover_mass(const SimRover *r);           /* [kg] */
void sim_rover_com(const SimRover *r, double com[3]); /* nominal pose [m] */
int sim_rover_wheel_count(const SimRover *r);
int sim_rover_part_count(const SimRover *r);
const char *sim_rover_part(const SimRover *r, int i, double *mass_kg);
/* value of a parameter or derived name; returns 0, or -1 if unknown */
int sim_rover_param(const SimRover *r, const char *name, double *value);
/* the names --set can change, comma-separated into buf; returns their number */
int sim_rover_param_names(const SimRover *r, char *buf, size_t size);
/* the fastest the rover can be driven [m/s]: the smallest no-load speed times wheel radius
 * over its driven wheels; *wheel (may be NULL) gets that wheel's index */
double sim_rover_top_speed(const SimRover *r, int *wheel);
/* a wheel's radius [m] and its motor's no-load speed [rad/s] */
void sim_rover_wheel_drive(const SimRover *r, int wheel, double *radius_m, double *no_load_rad_s);

/* ---- rover templates: a rover file compiled once, built into many designs --------------
 *
 *   SimRoverTemplate *tpl = sim_rover_template_load("assets/rovers/exomars.json", err, sizeof err);
 *   SimOverride o[] = {{"wheel_radius", 0.16}, {"track", 1.3}};
 *   SimRover *rv = sim_rover_template_build(tpl, o, 2, err, sizeof err);
 *
 * Loading parses the file, compiles every expression and checks all a value cannot change
 * (keys, names, types, topology, unknown or cyclic names). A build applies the values to a
 * copy of the parameters and solves the mass fixed point on the compiled expressions, without
 * the JSON; it gives the rover sim_rover_load gives with the same --set values, and fails with
 * the same message. sim_rover_load is a template load and one build.
 * A built rover does not refer to its template: either may be freed first. */
typedef struct SimRoverTemplate SimRoverTemplate;

/* NULL with err on a file no value can make valid. */
SimRoverTemplate *sim_rover_template_load(const char *path, char *err, size_t err_size);
SimRoverTemplate *sim_rover_template_load_text(const char *name, const char *text, size_t len,
                                               char *err, size_t err_size);
/* sim_rover_template_load that also says why it failed (status may be NULL) */
SimRoverTemplate *sim_rover_template_load_status(const char *path, SimStatus *status, char *err,
                                                 size_t err_size);
void sim_rover_template_free(SimRoverTemplate *t);
/* a design from named values (--set semantics: unknown names, derived names and values out of
 * bounds are errors); NULL with err on failure */
SimRover *sim_rover_template_build(const SimRoverTemplate *t, const SimOverride *ovr, int novr,
                                   char *err, size_t err_size);
/* the same, saying why it failed (status may be NULL): SIM_ENOCONVERGE when the mass fixed
 * point finds no total mass, SIM_EBADINPUT for values the file does not allow */
SimRover *sim_rover_template_build_status(const SimRoverTemplate *t, const SimOverride *ovr,
                                          int novr, SimStatus *status, char *err,
                                          size_t err_size);
/* the parameters by index 0..count-1, in the file's order: name, index of a name (-1 when
 * none), the file's value (NAN beyond the count) */
int sim_rover_template_param_count(const SimRoverTemplate *t);
const char *sim_rover_template_param_name(const SimRoverTemplate *t, int i);
int sim_rover_template_param_index(const SimRoverTemplate *t, const char *name);
double sim_rover_template_param_value(const SimRoverTemplate *t, int i);
const char *sim_rover_template_family(const SimRoverTemplate *t);
/* a design from a value for every parameter, values[i] for parameter i; the values that
 * differ from the file's are checked and reported as --set values would be */
SimRover *sim_rover_template_build_values(const SimRoverTemplate *t, const double *values,
                                          char *err, size_t err_size);
SimRover *sim_rover_template_build_values_status(const SimRoverTemplate *t, const double *values,
                                                 SimStatus *status, char *err,
                                                 size_t err_size);

/* ---- scenario ------------------------------------------------------------------------- */
/* a loaded scenario, opaque: read it through the functions below, change what a caller may
 * change through sim_scenario_set (checked as the file's values are) */
typedef struct SimScenario SimScenario;

/* loads a scenario. Overrides whose names are scenario parameters are applied and flagged in
 * used[i] (may be NULL); the others are left for the rover. */
SimScenario *sim_scenario_load(const char *path, const SimOverride *ovr, int novr, int *used,
                               char *err, size_t err_size);
SimScenario *sim_scenario_load_text(const char *name, const char *text, size_t len,
                                    const SimOverride *ovr, int novr, int *used, char *err,
                                    size_t err_size);
/* sim_scenario_load that also says why it failed (status may be NULL; SIM_OK on success) */
SimScenario *sim_scenario_load_status(const char *path, const SimOverride *ovr, int novr,
                                      int *used, SimStatus *status, char *err,
                                      size_t err_size);
void sim_scenario_free(SimScenario *s);
/* the scenario's own parameters (those --set can change), comma-separated into buf; returns
 * their number */
int sim_scenario_param_names(const SimScenario *s, char *buf, size_t size);

/* what the scenario says: its name, the rover it names (family or file), its soil ("" on
 * rigid ground), 1 when its terrain grid is rigid ground made only for relief or edges, 1 when
 * it has stones, the variant loaded (0: as written), its number of variation axes */
const char *sim_scenario_name(const SimScenario *s);
const char *sim_scenario_rover(const SimScenario *s);
const char *sim_scenario_soil(const SimScenario *s);
/* the soil model the scenario puts in place of its soils' own ("" for theirs) */
const char *sim_scenario_model(const SimScenario *s);
int sim_scenario_rigid_grid(const SimScenario *s);
int sim_scenario_has_stones(const SimScenario *s);
int sim_scenario_variant(const SimScenario *s);
int sim_scenario_variation_axes(const SimScenario *s);
/* the file the scenario was read from */
const char *sim_scenario_file(const SimScenario *s);
/* 1 when one of the scenario's variation axes varies `name` (a parameter, soil or gravity) */
int sim_scenario_varies(const SimScenario *s, const char *name);

/* the numbers a caller may read and change */
typedef enum SimScenarioKey {
  SIM_SCENARIO_DURATION = 0, /* duration_s: simulated time including settling, > settle_s and
                                at most SIM_MAX_DURATION_S [s] */
  SIM_SCENARIO_SETTLE,       /* settle_s: wheels held still at the start, >= 0 and less than
                                duration_s [s] */
  SIM_SCENARIO_DT,           /* dt_s: the time step, > 0 and at most 0.05 s */
  SIM_SCENARIO_SPEED,        /* speed_m_s: the commanded forward speed, >= 0 [m/s] */
  SIM_SCENARIO_GOAL,         /* goal_m: distance that completes the run, >= 0 (0: none) [m] */
  SIM_SCENARIO_TELEMETRY_HZ, /* telemetry rows per simulated second, > 0 */
  SIM_SCENARIO_MAX_WALL,     /* max_wall_s: the wall-clock limit, > 0 [s] */
  SIM_SCENARIO_RAMP          /* ramp_s: the speed ramp after settling, >= 0 [s] */
} SimScenarioKey;
/* the value of key; NAN for an unknown key */
double sim_scenario_get(const SimScenario *s, SimScenarioKey key);
/* sets key to value after the checks above; returns 0, or -1 with err ("duration_s 1: expected
 * more than settle_s (2 s)") and the scenario unchanged. A scenario a run was created from must
 * not be changed while the run lives. */
int sim_scenario_set(SimScenario *s, SimScenarioKey key, double value, char *err,
                     size_t err_size);

/* variations: the number of instances (1 without), a line describing instance k (1-based),
 * and loading instance k of a file (0: as written), the user's overrides on top */
int sim_scenario_variant_count(const SimScenario *s);
int sim_scenario_variant_text(const SimScenario *s, int k, char *buf, size_t size);
SimScenario *sim_scenario_load_variant(const char *path, int k, const SimOverride *ovr, int novr,
                                       int *used, SimStatus *status, char *err,
                                       size_t err_size);

/* ---- run ------------------------------------------------------------------------------ */
typedef enum SimOutcome {
  SIM_RUNNING = 0,
  SIM_COMPLETED,
  SIM_STUCK,
  SIM_TIPPED,
  SIM_UNSTABLE,
  SIM_TIMEOUT,
  SIM_LEFT_TERRAIN,   /* a wheel left the terrain grid */
  SIM_INTERRUPTED     /* stopped from outside (SimRunOptions.stop) */
} SimOutcome;
const char *sim_outcome_name(SimOutcome o);
/* a wheel's contact state (telemetry w{i}_contact, SimViewWheel.contact): in the air, on soft
 * soil, rolling or slipping on rigid ground (the tangential force on the friction cone), on a
 * stone */
typedef enum SimContactState {
  SIM_CONTACT_NONE = 0,
  SIM_CONTACT_SOIL,
  SIM_CONTACT_ROLLING,
  SIM_CONTACT_SLIPPING,
  SIM_CONTACT_ROCK,
  SIM_CONTACT_STATES
} SimContactState;
/* "none", "soil", "rolling", "slipping", "rock" for 0..4; NULL otherwise */
const char *sim_contact_state_name(int state);

/* ---- soils ---------------------------------------------------------------------------- */
/* the soils a scenario's terrain uses, each with its soil-contact model (a plugin) */
typedef struct SimSoilSet SimSoilSet;

/* what to load: soil files are "<assets>/soils/<name>.json" unless the name is a path */
typedef struct SimSoilSetRequest {
  const char *assets_dir;
  const char *const *plugin_dirs;  /* NULL-terminated folders searched for models, in order;
                                      NULL: $ROVERLAB_PLUGIN_PATH, then plugin_builtin */
  const char *soil;                /* replaces the scenario's base soil when not NULL/"" */
  const char *model;               /* replaces every soft soil's model when not NULL/"" */
  int textbook;                    /* the classic steady-state solution: no rebound, no
                                      slip-sinkage, no bulldozing, no grousers, no berm */
  const SimOverride *ovr;          /* soil and model parameters by name */
  int novr;
  int *used;                       /* flags the overrides applied (may be NULL) */
  const char *plugin_builtin;      /* the folder of the built-in models (may be NULL) */
} SimSoilSetRequest;

/* loads the soils the scenario names (NULL scenario: only req->soil). returns NULL with err on
 * a bad soil file, an unknown or refused model, a model parameter out of its bounds. */
SimSoilSet *sim_soil_set_load(const SimScenario *sc, const SimSoilSetRequest *req, char *err,
                              size_t err_size);
/* the same, saying why it failed (status may be NULL; SIM_OK on success) */
SimSoilSet *sim_soil_set_load_status(const SimScenario *sc, const SimSoilSetRequest *req,
                                     SimStatus *status, char *err, size_t err_size);
void sim_soil_set_free(SimSoilSet *set);
/* the soil set's soils: how many, soil i's name, the name of the soil-contact model it uses,
 * and whether that model is rigid ground (Coulomb contact in the multibody step). NULL / -1
 * for an index out of range; a NULL set has no soil */
int sim_soil_set_count(const SimSoilSet *set);
const char *sim_soil_set_name(const SimSoilSet *set, int i);
const char *sim_soil_set_model(const SimSoilSet *set, int i);
int sim_soil_set_rigid(const SimSoilSet *set, int i);
/* one slice of soil i by its model (soil_plugin.h), as the wheel contact asks for it; the
 * model's return code, -1 for an index out of range */
int sim_soil_set_slice(const SimSoilSet *set, int i, const TerraSliceIn *in, TerraSliceOut *out);

/* ---- case assembly -------------------------------------------------------------------- */
/* A case: a scenario (and variant), its soils with their models, and a rover, the overrides
 * split between them: scenario parameters first, then soil and model parameters, the rest go
 * to the rover. The CLI and the optimizer assemble their runs through it. */
#define SIM_CASE_MAX_OVERRIDES 64

typedef struct SimCaseDef {
  const char *scenario;       /* a name in <assets>/scenarios or a path */
  int variant;                /* 0: the scenario as written */
  const char *rover;          /* family name in <assets>/rovers or a path; NULL: the scenario's
                                 (a path there is relative to the scenario file) */
  const char *soil;           /* NULL: the scenario's; a relative path is taken from the current
                                 folder */
  const char *model;          /* NULL: the soils' own */
  const SimOverride *ovr;     /* named parameters (at most SIM_CASE_MAX_OVERRIDES) */
  int novr;
  double duration_s, dt_s;    /* 0: the scenario's */
  double speed_m_s;           /* < 0: the scenario's */
  double goal_m;              /* distance that completes the run; 0: the scenario's */
  const char *solver;         /* "direct" or "iterative"; NULL: the scenario's */
  const char *assets_dir;     /* where names are looked up */
  const char *const *plugin_dirs; /* NULL-terminated folders searched for soil models; NULL:
                                 $ROVERLAB_PLUGIN_PATH, then plugin_builtin */
  const char *plugin_builtin;
  int no_rover;               /* 1: scenario and soils only; the rover file is found and its
                                 overrides set aside (SimCase.rover_path, rover_ovr) */
  /* how messages name where each value came from; NULL: the roverlab sim flags ("--rover",
   * "--soil", "--duration", "--speed", "--dt", "--set") */
  const char *rover_label, *soil_label, *duration_label, *speed_label, *dt_label, *set_label;
  const char *solver_label;   /* NULL: "--solver" */
} SimCaseDef;

typedef struct SimCase {
  SimScenario *scenario;
  SimSoilSet *soils;          /* NULL on rigid ground */
  SimRover *rover;            /* NULL with no_rover */
  char rover_path[1024];      /* the rover file */
  int used[SIM_CASE_MAX_OVERRIDES]; /* 1: def->ovr[i] went to the scenario or the soils */
  SimOverride rover_ovr[SIM_CASE_MAX_OVERRIDES]; /* the others, for the rover */
  int nrover_ovr;
  SimStatus status;           /* SIM_OK, or why sim_case_load failed */
} SimCase;

/* loads and validates a case: every check of roverlab sim on its inputs (unknown scenario,
 * rover or parameter names with every name the case knows, a duration not beyond settling, a
 * step of at most 0.05 s, a speed beyond the motors' top speed). Returns 0, or -1 with err
 * filled and c cleared but for c->status, which says what kind of failure it was. */
int sim_case_load(const SimCaseDef *def, SimCase *c, char *err, size_t err_size);
void sim_case_free(SimCase *c);
/* the commanded speed against rover rv's motors: 0, or -1 with err naming where the speed
 * came from (def's speed or its "speed" override, else the scenario file) */
int sim_case_check_speed(const SimCaseDef *def, const SimScenario *sc, const SimRover *rv,
                         char *err, size_t err_size);
/* after a rover failed to load with overrides ovr: when one of them is no parameter of the
 * rover file, err says so with every parameter the scenario, its soils, their models and the
 * rover have (err unchanged otherwise) */
void sim_case_explain_override(const SimCaseDef *def, const SimScenario *sc,
                               const SimSoilSet *soils, const char *rover_path,
                               const SimOverride *ovr, int novr, char *err, size_t err_size);

typedef struct SimRunOptions {
  FILE *telemetry;        /* CSV stream, or NULL for none (metrics only) */
  int lock_passive;       /* passive joints held rigid (tests) */
  const SimSoilSet *soils; /* the scenario's soils (sim_soil_set_load); required when it has one */
  /* when not NULL and non-zero (a signal handler may set it), the run ends after the step
   * under way with outcome "interrupted", its last telemetry row complete */
  const volatile sig_atomic_t *stop;
  int unchecked_step;     /* accept a step beyond sim_rover_dt_max (tests of the checks) */
  int strict_step;        /* a scenario step beyond sim_rover_dt_max is an error; otherwise the
                             run divides it down to the bound (metrics dt_s says) */
  int ode_solve;          /* the direct solve by ODE's dWorldStep at every step instead of the
                             rover's tree (tests and benchmarks compare the two) */
} SimRunOptions;

/* the largest time step [s] the rover's explicit loops stay stable at (the wheel speed loops
 * on the wheels' inertia, the joints' springs and dampers on their bodies), with a safety
 * factor; why names the limiting loop. Runs refuse a larger step. */
double sim_rover_dt_max(const SimRover *r, char *why, size_t why_size);
/* bounds on a run's length: simulated time [s], and the default wall-clock limit [s] */
#define SIM_MAX_DURATION_S 7200.0
#define SIM_DEFAULT_MAX_WALL_S 1800.0

#define SIM_MAX_WHEEL_METRICS 8

typedef struct SimMetrics {
  SimOutcome outcome;
  char reason[256];          /* why the run ended, in words */
  int failed;                /* the run gave no result: unstable, interrupted, or stopped by
                                the wall-clock limit (exit code 1) */
  double mass_kg;
  double avg_power_W;        /* sum over wheels of (1/T) int |tau omega| dt, T after settling */
  double energy_J;           /* sum over wheels of int |tau omega| dt */
  /* stability over the supported driving phase: after settling, with at least three wheels
   * on the ground (NAN when there is none) */
  double static_stability_deg; /* min of the tip-over angle margin [deg] */
  double static_stability_p05_deg; /* its 5 % quantile over the steps [deg] */
  double force_angle_min;    /* min of Papadopoulos-Rey beta [N m] */
  double force_angle_p05;    /* its 5 % quantile [N m] */
  double unsupported_s;      /* driving time on fewer than three wheels [s] */
  double distance_m;         /* progress along the start heading (along the ground) */
  double drift_angle_deg;    /* the path's angle from the start heading after settling, about
                                the ground's normal, positive to the left [deg] */
  /* slip over the driving phase (speed commanded), in windows of 0.25 s: per wheel on the
   * ground for at least half a window that turned or moved at least a fifth of the commanded
   * speed, s = 1 - V/R driving, R/V - 1 skidding, from the travel of its rim R and its centre
   * V over the window; NAN when there is no such sample */
  double mean_slip;          /* mean of |s| */
  double mean_slip_signed;   /* mean of s: > 0 driving, < 0 skidding */
  double max_sinkage_m;      /* largest wheel sinkage below the virgin surface, each wheel's
                                mean over a window; 0 on rigid */
  double traction_sum_N;     /* time mean over the driving phase of the sum over wheels of the
                                ground's force along the start heading [N] */
  long soil_warnings;        /* degenerate soil-contact slices (buried wheel, walls) */
  /* contact-state transitions summed over wheels: [from][to], states none, soil, rolling,
   * slipping, rock (sim_contact_state_name) */
  long contact_transitions[5][5];
  int nstones;
  double soil_wall_s;        /* wall time in the soil contact and deformation */
  double ode_wall_s;         /* wall time in the step's solve (tree or ODE's) and ODE's integration */
  int ndrawbar;              /* drawbar pull stages: load, mean slip, traction, speed */
  double drawbar_load_N[SIM_MAX_DRAWBAR], drawbar_slip[SIM_MAX_DRAWBAR];
  double drawbar_traction_N[SIM_MAX_DRAWBAR], drawbar_speed_m_s[SIM_MAX_DRAWBAR];
  double sim_time_s, wall_time_s, real_time_factor;
  double dt_s;               /* the time step the run took [s] */
  long solver_fallbacks;     /* steps the direct solver failed and QuickStep took */
  double mean_speed_m_s;     /* distance / driving time */
  long steps;
  int nwheel;
  double wheel_energy_J[SIM_MAX_WHEEL_METRICS];
} SimMetrics;

typedef struct SimRun SimRun;

/* builds the ODE world of the rover in the scenario; NULL with err on failure. */
SimRun *sim_run_create(const SimRover *r, const SimScenario *s, const SimRunOptions *opt,
                       char *err, size_t err_size);
/* one time step; returns the outcome so far (SIM_RUNNING while it goes on). */
SimOutcome sim_run_step(SimRun *run);
/* steps until the run ends; returns its outcome. */
SimOutcome sim_run_to_end(SimRun *run);
const SimMetrics *sim_run_metrics(const SimRun *run);
double sim_run_time(const SimRun *run);
void sim_run_free(SimRun *run);

/* the run's terrain grid as DIR/terrain.png (shaded relief with soils, ruts, deposits),
 * DIR/terrain_height.png (16-bit heightmap) and DIR/terrain_height.json (the scenario
 * "relief" object that imports it back). returns 0, -1 with err (no grid, or I/O). */
int sim_run_write_terrain(const SimRun *run, const char *dir, char *err, size_t err_size);

/* metrics.json: the metrics plus the rover's parts. returns 0, -1 on I/O error. */
int sim_metrics_write_json(const SimMetrics *m, const SimRover *r, const SimScenario *s,
                           const char *path);

#endif
