/* run_internal.h - the mutable state of one run (the ODE world and every accumulator).
 * Visible to tests; users go through sim.h. */
#ifndef ROVERLAB_SIM_RUN_INTERNAL_H
#define ROVERLAB_SIM_RUN_INTERNAL_H
#include <ode/ode.h>

#include "rover.h"
#include "sim.h"
#include "soils.h"
#include "wheel_soil.h"

#define SIM_MAX_CONTACTS 512
#define SIM_PROGRESS_HISTORY 1024

/* a wheel's contact state (telemetry w{i}_contact): in the air, on soft soil, rolling or
 * slipping on rigid ground (the tangential force on the friction cone), on a stone */
typedef enum SimContactState {
  SIM_CONTACT_NONE = 0,
  SIM_CONTACT_SOIL,
  SIM_CONTACT_ROLLING,
  SIM_CONTACT_SLIPPING,
  SIM_CONTACT_ROCK,
  SIM_CONTACT_STATES
} SimContactState;
#define SIM_CONTACT_RIGID SIM_CONTACT_ROLLING

typedef struct SimRun {
  const SimRover *rv;
  const SimScenario *sc;
  SimRunOptions opt;
  dWorldID world;
  dJointGroupID contact_group;
  dBodyID body[SIM_MAX_BODIES];      /* ODE body of each model body (welded ones share) */
  int nsolid;                        /* ODE bodies after welding */
  dBodyID solid[SIM_MAX_BODIES];
  double solid_mass[SIM_MAX_BODIES]; /* [kg] */
  int group[SIM_MAX_BODIES];         /* model body -> solid index */
  int welded[SIM_MAX_JOINTS];        /* joint replaced by welding its bodies together */
  dGeomID geom[SIM_MAX_BODIES];
  int is_wheel[SIM_MAX_BODIES];      /* model body is a wheel */
  int wheel_of[SIM_MAX_BODIES];      /* its wheel index */
  dJointID joint[SIM_MAX_JOINTS];
  dJointFeedback joint_fb[SIM_MAX_JOINTS];
  dGeomID ground[2];
  int nground;
  double R0[9], t0[3]; /* start transform: world = R0 nominal + t0 */
  double up0[3];       /* ground normal at the start */

  dHeightfieldDataID hf_data;        /* ODE's heightfield over the grid, when relief needs it */
  double hf_top;                     /* its highest node at the start [m] */
  int grid_has_rigid;                /* some node of the grid is rigid ground */
  /* stones: convex geoms in their own space (broad phase) */
  TerraStone *stones;
  int nstone;
  dSpaceID stone_space;
  dGeomID *stone_geom;

  /* contacts of the last step */
  int ncontact;
  int contact_rock[SIM_MAX_CONTACTS];     /* with a stone */
  double contact_mu[SIM_MAX_CONTACTS];    /* its friction coefficient */
  int contact_body[SIM_MAX_CONTACTS];
  dJointFeedback contact_fb[SIM_MAX_CONTACTS];
  double contact_pos[SIM_MAX_CONTACTS][3];
  double contact_normal[SIM_MAX_CONTACTS][3];

  /* wheel state after the last step */
  double w_torque[SIM_MAX_WHEELS]; /* applied by the motor on the wheel about its axis [N m] */
  double w_omega[SIM_MAX_WHEELS];  /* relative to its carrier [rad/s] */
  double w_fz[SIM_MAX_WHEELS];     /* ground normal force [N] */
  double w_fx[SIM_MAX_WHEELS];     /* ground tangential force along the wheel heading [N] */
  double w_slip[SIM_MAX_WHEELS];
  double w_integral[SIM_MAX_WHEELS];   /* speed loop integral term [N m] */
  double w_cmd_torque[SIM_MAX_WHEELS]; /* torque the controller applies this step [N m] */
  int w_contact[SIM_MAX_WHEELS];
  int w_contact_prev[SIM_MAX_WHEELS]; /* the state the previous step ended in */
  double w_sinkage[SIM_MAX_WHEELS]; /* below the virgin surface [m] */

  /* soft soil: the deformable terrain and each wheel's contact with it */
  const SimSoilSet *soils;
  TerraHeightfield *hf;
  TerraWheelIn win[SIM_MAX_WHEELS];
  TerraWheelState wst[SIM_MAX_WHEELS];
  TerraWheelOut wout[SIM_MAX_WHEELS];
  dJointID wjoint[SIM_MAX_WHEELS];
  dJointFeedback wfb[SIM_MAX_WHEELS];
  double soil_wall_s;               /* wall time in the soil contact and deformation [s] */
  double traction_sum;              /* sum over driving steps of the wheels' net traction */
  long traction_n;
  /* drawbar pull stages: sums over the second half of each stage */
  double db_slip[SIM_MAX_DRAWBAR], db_dp[SIM_MAX_DRAWBAR], db_speed[SIM_MAX_DRAWBAR];
  long db_n[SIM_MAX_DRAWBAR];

  /* stability of the last step */
  double ssm_rad, beta;
  double acc_filt[SIM_MAX_BODIES][3]; /* low-passed body accelerations [m/s^2] */
  double vel_prev[SIM_MAX_BODIES][3];

  /* progress, stuck detection */
  double start_pos[3], heading[3];
  double progress_m;
  int drive_started;
  double hist[SIM_PROGRESS_HISTORY];
  int hist_n;
  double hist_dt;
  double next_hist_t;

  double t;
  double next_sample_t;
  double slip_sum;
  long slip_n;
  double wall_start;
  double ode_wall_s; /* wall time inside ODE's step [s] */
  double gmag;
  double grav[3]; /* gravity now (the scenario's unless a test changed it) */
  SimMetrics m;
} SimRun;

/* gravity can change during a run (tests raise a slope step by step). */
void sim_run_set_gravity(SimRun *run, const double g[3]);

#endif
