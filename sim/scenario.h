/* scenario.h - the loaded scenario's fields, for sim's own files (sim.h holds it opaque). */
#ifndef ROVERLAB_SIM_SCENARIO_H
#define ROVERLAB_SIM_SCENARIO_H
#include "sim.h"

struct SimScenario {
  char name[64];
  char file[512];
  char rover[256];        /* rover family name or file */
  TerraGround ground;
  double mu;              /* Coulomb friction, rover-ground */
  double gravity[3];      /* [m/s^2], world */
  double duration_s;      /* simulated time including settling */
  double settle_s;        /* wheels held still at the start; metrics start after it */
  double dt_s;            /* time step */
  double speed_m_s;       /* commanded forward speed */
  double ramp_s;          /* speed ramp after settling */
  double start[3];        /* rover reference point (x, y, height above ground) [m] */
  double start_yaw_rad;
  double telemetry_hz;    /* telemetry rows per simulated second */
  double goal_m;          /* distance that completes the run; 0 = run for the duration */
  double stuck_window_s;  /* stuck: progress below stuck_fraction * speed over this window */
  double stuck_fraction;
  double tipped_deg;      /* tipped: chassis up axis this far from vertical */
  double max_wall_s;      /* timeout: wall-clock limit [s] (SIM_DEFAULT_MAX_WALL_S) */
  int solver_direct;      /* 1: ODE's direct LCP solver (dWorldStep), the default: the exact
                             solution of each step's contact and joint problem; 0: QuickStep's
                             iterations (solver "iterative", cheaper, not converged on rigid
                             climbs: see README) */
  int solver_iterations;  /* QuickStep iterations (solver "iterative") */
  int servo_held_joints;  /* 1: position-held joints are ODE hinges with servos;
                             0: welded (their bodies merged) while their target is fixed */
  /* soft ground: a deformable heightfield over the ground, of soil `soil` with patches of
   * others; soil[0] == 0 means rigid ground everywhere (Coulomb friction mu) */
  char soil[512];         /* soil name (assets/soils) or file */
  char model[64];         /* soil model overriding the soils' own, "" = theirs */
  int npatch;
  struct {
    double x_m[2], y_m[2]; /* axis-aligned rectangle, world */
    char soil[64];
  } patch[SIM_MAX_PATCHES];
  double terrain_length_m, terrain_width_m, terrain_cell_m;
  double terrain_centre[2];
  int slices;             /* lateral slices per wheel */
  double berm_fraction;   /* share of displaced soil pushed ahead of a wheel */
  /* relief added to the grid: none, a Gaussian random surface, or an elevation model */
  enum { SIM_RELIEF_NONE = 0, SIM_RELIEF_GAUSSIAN, SIM_RELIEF_DEM } relief;
  TerraGaussianSpec gaussian;
  char dem_file[512];
  double dem_cell_m, dem_z0_m, dem_range_m, dem_origin[2];
  /* stones: rigid convex hulls on the ground */
  int has_stones;
  TerraStoneSpec stones;
  double stone_mu;        /* Coulomb friction, wheel or chassis on stone */
  int soil_implicit;      /* the grid is rigid ground ("hard") made for relief or edges; its
                             contacts use mu */
  /* variations: axes expanded into numbered instances (their cartesian product) */
  int nvar_axis;
  struct {
    char name[SIM_OVERRIDE_NAME_MAX]; /* a scenario parameter, or "soil" / "gravity" */
    int nvalue;
    double value[SIM_MAX_VARIANT_VALUES];
    char text[SIM_MAX_VARIANT_VALUES][32]; /* for soil and gravity */
  } var_axis[SIM_MAX_VARIANT_AXES];
  int variant;            /* the instance loaded, 0 = the scenario as written */
  /* the initial state: the rover moving at init_speed (wheels rolling), and hinge joints
   * turned from their nominal angle (the suspension's initial pose) */
  double init_speed_m_s;
  int ninit_joint;
  struct {
    char name[64];
    double angle_rad;
  } init_joint[16];
  /* drawbar pull: a horizontal load on the chassis against the travel, in stages */
  int ndrawbar;
  double drawbar_N[SIM_MAX_DRAWBAR];
  double drawbar_stage_s;
  void *params;           /* the scenario's own parameters (SimParams) */
  char soil_origin[48];   /* where `soil` comes from, for messages: "$.soil",
                             "$.variations.soil[k]", or "" when set by the caller (--soil) */
};

#endif
