/* view.h - a read-only view of a live run for whoever draws it: the rover's bodies (pose and
 * shape), its wheels' states, the time and the chassis' motion, the terrain grid with its
 * soils, and the stones. No ODE type appears here; nothing in it changes the run.
 *
 *   SimRun *run = sim_run_create(rv, sc, &opt, err, sizeof err);
 *   for (int i = 0; i < sim_view_body_count(run); i++) {
 *     SimViewBody b;
 *     sim_view_body(run, i, &b);   // b.pos, b.R: where the body is now; b.shape: what it is
 *   }
 *
 * Every pointer returned stays valid and owned by the run until sim_run_free; what it points
 * to changes as the run steps (the heightfield as the wheels dig). Poses are in the world
 * frame (x forward at the start, z up); R is row-major and maps a vector in the body's frame
 * to the world: world = R local + pos. The body's frame is the rover file's nominal frame, so
 * a shape's axis and offset apply to it unchanged. */
#ifndef ROVERLAB_SIM_VIEW_H
#define ROVERLAB_SIM_VIEW_H
#include "sim.h"

/* a body's shape, as in the rover file */
typedef enum SimViewShape {
  SIM_VIEW_SHAPE_NONE = 0,
  SIM_VIEW_SHAPE_BOX,      /* size = lengths along the body's x, y, z [m] */
  SIM_VIEW_SHAPE_CYLINDER, /* size[0] = radius, size[1] = length along `axis` [m] */
  SIM_VIEW_SHAPE_SPHERE    /* size[0] = radius [m] */
} SimViewShape;

typedef struct SimViewBody {
  const char *name;       /* the rover file's body name (owned by the rover) */
  SimViewShape shape;
  double size[3];
  double axis[3];         /* cylinder axis, body frame (unit) */
  double offset[3];       /* shape centre from the reference point, body frame [m] */
  int wheel;              /* index of the wheel this body is, -1 for other bodies */
  double radius_m, width_m; /* the wheel's (0 for other bodies) */
  int grouser_count;
  double grouser_height_m;
  double pos[3];          /* the reference point now, world [m] */
  double R[9];            /* the body's orientation now */
} SimViewBody;

/* the rover's bodies: their number, and body i (0 is the chassis); returns 0, -1 when i is
 * out of range */
int sim_view_body_count(const SimRun *run);
int sim_view_body(const SimRun *run, int i, SimViewBody *out);

/* a joint between two bodies; a body without a shape (a leg, a bracket) can be drawn as
 * links from its reference point to the anchors of its joints */
typedef struct SimViewJoint {
  const char *name;
  int parent, child;      /* body indices */
  double anchor_parent[3]; /* the anchor from the parent's reference point, its frame [m] */
  double anchor_child[3];  /* the same from the child's */
  double axis[3];          /* hinge axis, parent frame (unit; 0 for other joints) */
} SimViewJoint;

int sim_view_joint_count(const SimRun *run);
int sim_view_joint(const SimRun *run, int j, SimViewJoint *out);

typedef struct SimViewWheel {
  const char *name;
  int body;               /* its body index */
  double radius_m, width_m;
  double sinkage_m;       /* below the virgin surface */
  double slip;            /* longitudinal slip ratio of the last step */
  double torque_Nm;       /* motor torque about the axle */
  double omega_rad_s;     /* relative to its carrier */
  double power_W;         /* |torque omega| */
  double fz_N, fx_N;      /* ground normal force; tangential along the wheel's heading */
  int contact;            /* sim_contact_state_name(contact): none, soil, rolling, ... */
} SimViewWheel;

int sim_view_wheel_count(const SimRun *run);
int sim_view_wheel(const SimRun *run, int i, SimViewWheel *out);

/* simulated time [s] */
double sim_view_time(const SimRun *run);
/* the chassis' reference point [m], velocity [m/s] and orientation (any may be NULL) */
void sim_view_chassis(const SimRun *run, double pos[3], double vel[3], double R[9]);
/* the chassis' speed over the ground (horizontal) [m/s] */
double sim_view_speed(const SimRun *run);
/* progress along the start heading [m] */
double sim_view_distance(const SimRun *run);
/* the motors' power now: sum over wheels of |torque omega| [W] */
double sim_view_power(const SimRun *run);
/* mean |slip| of the wheels on the ground now; NAN when none is */
double sim_view_slip(const SimRun *run);
/* the metrics so far (complete once the run has ended) */
const SimMetrics *sim_view_metrics(const SimRun *run);
/* the scenario's duration [s] */
double sim_view_duration(const SimRun *run);

/* the ground: the analytic surface, and the deformable grid over it (NULL on rigid ground
 * without a grid). Node (i, j) is at (x0 + i cell_m, y0 + j cell_m), index j * nx + i. */
const TerraGround *sim_view_ground(const SimRun *run);
const TerraHeightfield *sim_view_heightfield(const SimRun *run);
/* the soils the grid's node ids refer to: their number (0 without a grid), name, and whether
 * the soil is rigid ground (hard, no sinkage) */
int sim_view_soil_count(const SimRun *run);
const char *sim_view_soil_name(const SimRun *run, int id);
int sim_view_soil_rigid(const SimRun *run, int id);

/* the stones: their number, stone i (hull vertices and triangles relative to its position),
 * and its pose now */
int sim_view_stone_count(const SimRun *run);
const TerraStone *sim_view_stone(const SimRun *run, int i);
void sim_view_stone_pose(const SimRun *run, int i, double pos[3], double R[9]);

#endif
