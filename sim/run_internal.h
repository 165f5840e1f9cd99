/* run_internal.h - the mutable state of one run (the ODE world and every accumulator) and the
 * steps its files (run.c, run_*.c, health.c) share. Visible to tests; users go through sim.h. */
#ifndef ROVERLAB_SIM_RUN_INTERNAL_H
#define ROVERLAB_SIM_RUN_INTERNAL_H
#include <ode/ode.h>

#include "quantile.h"
#include "rover.h"
#include "scenario.h"
#include "sim.h"
#include "soil_set.h"
#include "treesolve.h"
#include "wheel_soil.h"

#define SIM_MAX_CONTACTS 512
#define SIM_TREE_CONTACTS 96 /* contacts a step solved on the rover's tree holds (run_solve.c) */
#define SIM_MAX_BOUNDED 128 /* contacts remembered as beyond their bounds (run_contacts.c) */
/* rigid contact stiffness per contact point [N/m] (run_contacts.c; the step bound follows from it) */
#define SIM_CONTACT_STIFFNESS 1.0e5
#define SIM_RIM_SAMPLES 15 /* points on a rigid wheel's lower rim arc, every 10 deg over 140 deg */
#define SIM_PROGRESS_HISTORY 1024
/* degrees to radians */
#define SIM_DEG (M_PI / 180.0)
/* [m/s] slip on rigid ground is regularised below this speed (as terra does on soil) */
#define SIM_SLIP_V_EPS 5e-3
/* slip samples: wheels that turn or move at least this share of the commanded speed */
#define SIM_SLIP_SPEED_SHARE 0.2
/* slip and sinkage metrics are taken over windows of this length [s] */
#define SIM_METRIC_WINDOW_S 0.25

#define SIM_CONTACT_RIGID SIM_CONTACT_ROLLING

/* the instability checks' bounds and running sums (health.c) */
typedef struct SimHealth {
  double omega_limit[SIM_MAX_WHEELS]; /* [rad/s] relative to the carrier */
  double power_limit_W;
  double joint_error_m;
  double depth_limit_m;
  double energy_base_J;               /* allowance besides the share of gross work */
  double e0;                          /* mechanical energy after the first step [J] */
  double work_J, work_abs_J;          /* motors' and loads' work, net and gross */
  double max_excess_J, max_joint_error_m, max_depth_m; /* worst so far (tests) */
  double max_overspeed;               /* largest wheel rate / no-load speed so far */
} SimHealth;

typedef struct SimRun {
  const SimRover *rv;
  const SimScenario *sc;
  SimRunOptions opt;
  double dt;                         /* the time step [s]: the scenario's, or a fraction of it */
  dWorldID world;
  dJointGroupID contact_group; /* the soft-soil contacts of the coming step */
  dJointGroupID rigid_group;   /* the rigid contacts' joints of the coming solve */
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
  double rim_cs[SIM_RIM_SAMPLES][2]; /* a rigid wheel's sampled rim arc: cos, sin (run_contacts.c) */
  int grid_has_rigid;                /* some node of the grid is rigid ground */
  int grid_has_soft;                 /* some node of the grid is soft soil: terra's wheels */
  /* stones: convex geoms in their own space (broad phase) */
  TerraStone *stones;
  int nstone;
  dSpaceID stone_space;
  dGeomID *stone_geom;

  /* contacts of the last step */
  int ncontact;
  dContact contact_spec[SIM_MAX_CONTACTS]; /* each as ODE's contact joint would take it */
  /* a contact's rows go to the direct solver unbounded (3 joints of one row each: normal,
   * rolling, lateral) unless its body has had a contact beyond its bounds lately; 0 here for a
   * contact joint with its bounds */
  int contact_rows[SIM_MAX_CONTACTS];
  dJointFeedback contact_row_fb[SIM_MAX_CONTACTS][3];
  double contact_row_dir[SIM_MAX_CONTACTS][3][3];
  double contact_row_erp[SIM_MAX_CONTACTS][3], contact_row_cfm[SIM_MAX_CONTACTS][3];
  double contact_row_push[SIM_MAX_CONTACTS][3]; /* [m] */
  long long contact_key[SIM_MAX_CONTACTS]; /* which contact it is, from step to step */
  /* contacts that ended beyond their bounds lately: key, the step count until which they keep
   * their bounds, and how long that hold is */
  int nbounded;
  long long bounded_key[SIM_MAX_BOUNDED];
  long bounded_until[SIM_MAX_BOUNDED];
  long bounded_hold[SIM_MAX_BOUNDED]; /* its last hold [steps] */
  long contact_resolves; /* solves taken again for a contact beyond its bounds */
  long contact_unbounded_steps; /* steps solved with at least one contact's rows unbounded */
  int contacts_bounded;   /* 1: every rigid contact as a contact joint (tests compare both) */
  int contact_rock[SIM_MAX_CONTACTS];     /* with a stone */
  double contact_mu[SIM_MAX_CONTACTS];    /* its friction coefficient */
  int contact_body[SIM_MAX_CONTACTS];
  dJointFeedback contact_fb[SIM_MAX_CONTACTS];
  double contact_pos[SIM_MAX_CONTACTS][3];
  double contact_normal[SIM_MAX_CONTACTS][3];
  double contact_depth[SIM_MAX_CONTACTS]; /* penetration the collider found [m] */

  /* wheel state after the last step */
  double w_torque[SIM_MAX_WHEELS]; /* applied by the motor on the wheel about its axis [N m] */
  double w_omega[SIM_MAX_WHEELS];  /* relative to its carrier [rad/s] */
  double w_fz[SIM_MAX_WHEELS];     /* ground normal force [N] */
  double w_fx[SIM_MAX_WHEELS];     /* ground tangential force along the wheel heading [N] */
  double w_slip[SIM_MAX_WHEELS];
  double w_integral[SIM_MAX_WHEELS];   /* speed loop integral term [N m] */
  double w_cmd_rate[SIM_MAX_WHEELS];   /* speed the loop commands this step [rad/s] */
  int w_on_line[SIM_MAX_WHEELS]; /* the motor row is the torque-speed line this step: +-1 its sense, else 0 */
  double w_fmax[SIM_MAX_WHEELS]; /* the motor row's torque bound this step [N m] */
  int w_unbounded[SIM_MAX_WHEELS]; /* the row went to the solver without its bound */
  int w_contact[SIM_MAX_WHEELS];
  int w_contact_prev[SIM_MAX_WHEELS]; /* the state the previous step ended in */
  double w_sinkage[SIM_MAX_WHEELS]; /* below the virgin surface [m] */
  double w_fh[SIM_MAX_WHEELS];      /* ground force along the run's heading [N] */
  double w_rw[SIM_MAX_WHEELS];      /* rim speed r omega (absolute rate about the axle) [m/s] */
  double w_vx[SIM_MAX_WHEELS];      /* centre speed along the wheel's forward on the ground */

  /* soft soil: the deformable terrain and each wheel's contact with it */
  const SimSoilSet *soils;
  TerraHeightfield *hf;
  TerraWheelIn win[SIM_MAX_WHEELS];
  TerraWheelState wst[SIM_MAX_WHEELS];
  TerraWheelOut wout[SIM_MAX_WHEELS];
  dJointID wjoint[SIM_MAX_WHEELS];
  dJointFeedback wfb[SIM_MAX_WHEELS];
  dContact wspec[SIM_MAX_WHEELS]; /* each wheel's soil contact joint as created */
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
  double last_row_t;                /* time of the last telemetry row written */
  int wall_limited;                 /* ended by the wall-clock limit */
  /* driving-phase accumulators: slip (samples of wheels that turn or move), stability while
   * supported by at least three wheels, and their low quantiles */
  double slip_sum, slip_abs_sum;
  long slip_n;
  double win_t;                        /* the metric window so far [s] */
  double win_rim_m[SIM_MAX_WHEELS], win_centre_m[SIM_MAX_WHEELS]; /* travel in it [m] */
  double win_sink_ms[SIM_MAX_WHEELS], win_contact_s[SIM_MAX_WHEELS]; /* int sinkage dt, time */
  SimQuantile ssm_q, beta_q;
  double unsupported_s;
  SimHealth health;
  double wall_start;
  double ode_wall_s; /* wall time inside ODE's step [s] */
  double gmag;
  double grav[3]; /* gravity now (the scenario's unless a test changed it) */
  SimMetrics m;
  /* the direct solve on the rover's tree (run_solve.c) */
  int tree_on;
  SimTree *tree;
  SimTreeRow *tree_rows;
  double *tree_lambda;
  int (*tree_owner)[3]; /* each row's owner: kind, index, row */
  int tree_max_rows;
  double tree_axis2[SIM_MAX_JOINTS][3]; /* ODE's hinge axis in the parent's frame */
  double tree_inv_m[SIM_MAX_BODIES], tree_inv_Ib[SIM_MAX_BODIES][9]; /* per solid, body frame */
  /* where each bounded row's last solve left it (the pivoting's start): hinges' motor or stop
   * row, and the bounded contacts by key */
  int tree_hinge_hold[SIM_MAX_JOINTS];
  double tree_hinge_guess[SIM_MAX_JOINTS];
  int tree_prev_n;
  long long tree_prev_key[SIM_TREE_CONTACTS];
  int tree_prev_hold[SIM_TREE_CONTACTS][3];
  double tree_prev_guess[SIM_TREE_CONTACTS][3];
  long tree_guess[2]; /* tree solves whose guess (treesolve.h) held, and that it did not */
  long tree_steps, tree_declined, tree_frozen; /* and solves whose friction bounds froze */ /* steps solved on the tree; steps it left to ODE */
  unsigned long ode_seed; /* ODE's random state for this run (QuickStep reorders rows with it) */
} SimRun;

/* gravity can change during a run (tests raise a slope step by step). */
void sim_run_set_gravity(SimRun *run, const double g[3]);

/* health.c: the instability checks */
void sim_health_init(SimRun *run);
int sim_health_check(SimRun *run, char *why, size_t size);
/* the inertia of hinge j's relative rotation: its two bodies about the axis, in series [kg m^2] */
double sim_joint_inertia(const SimRover *rv, int j);
/* kinetic + potential energy of every solid, and the springs' [J] */
double sim_run_mech_energy(const SimRun *run);
/* the power motors and loads put in now (net) [W]; the motors' gross sum |tau omega| in gross */
double sim_run_input_power(const SimRun *run, double *gross);

/* run_world.c: the world, built in this order by sim_run_create */
void sim_run_start_transform(SimRun *run);
void sim_run_build_ground(SimRun *run);
void sim_run_build_bodies(SimRun *run);
void sim_run_build_joints(SimRun *run);
int sim_run_initial_state(SimRun *run, char *err, size_t err_size);
/* one step of the scenario's solver (direct or iterative) */
void sim_run_world_step(SimRun *run, double h);
void sim_run_warm_up(SimRun *run);
void sim_run_hinge_axis(const SimRun *run, int ji, double ax[3]);

/* run_solve.c: the direct solve on the rover's tree of hinges: 1 when the rover is one and the
 * tree solve is on (its hinges then stay disabled in ODE); a step, 0 when taken */
int sim_run_tree_init(SimRun *run);
void sim_run_tree_free(SimRun *run);
void sim_run_tree_hinges(SimRun *run, int enable);
int sim_run_tree_step(SimRun *run, double h);

/* run_terrain.c: the soil grid and the stones */
int sim_run_build_soil(SimRun *run, char *err, size_t err_size);
int sim_run_build_stones(SimRun *run, char *err, size_t err_size);

/* run_control.c: the speed command and the actuators */
double sim_run_speed_command(const SimRun *run);
void sim_run_apply_controls(SimRun *run);
void sim_run_motor_feedback(SimRun *run);
double sim_run_axle_torque(const SimRun *run, int w);
int sim_run_read_motors(SimRun *run);
int sim_run_motor_laws(SimRun *run);
void sim_run_bound_motors(SimRun *run);

/* run_contacts.c: the contacts of the coming step */
void sim_run_collide(SimRun *run);
void sim_run_rim_table(SimRun *run);
/* the rigid contacts' joints for the coming solve, and after it whether an unbounded one ended
 * beyond its bounds (the bodies concerned then keep bounds for a while); fills contact_fb */
void sim_run_contact_joints(SimRun *run);
void sim_run_contact_ode_joints(SimRun *run);
int sim_run_contacts_check(SimRun *run);

/* run_wheels.c: each wheel after the solver */
void sim_run_read_wheels(SimRun *run);
void sim_run_contact_states(SimRun *run);

/* run_stability.c: the stability measures of the last step */
void sim_run_accelerations(SimRun *run);
void sim_run_stability(SimRun *run);

/* run_telemetry.c: the telemetry CSV (nothing when the run has no telemetry file) */
void sim_run_write_header(SimRun *run);
void sim_run_write_row(SimRun *run);

/* run_metrics.c: metric windows, drawbar stages and the end of a run */
void sim_run_close_window(SimRun *run, double v_min, int commanded);
SimOutcome sim_run_finish(SimRun *run, SimOutcome o, const char *reason);
int sim_run_drawbar_stage(const SimRun *run);

/* run.c: the monotonic clock of the run's wall-time figures [s] */
double sim_run_now_s(void);

/* the largest eigenvalue of the wheels' centres' inverse effective mass in the rover's joints
 * [1/kg], and in *wheel the wheel that moves most in its mode (wheel_modes.c); NaN when a
 * body has no mass or LAPACK fails, 0 with no wheels */
double sim_rover_wheel_mode(const SimRover *rv, int *wheel);

#endif
