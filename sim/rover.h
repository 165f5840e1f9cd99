/* rover.h - the immutable rover model: bodies with mass parts, joints, wheels, all in SI and
 * in the nominal pose (world frame, x forward, y left, z up, ground at z = 0). */
#ifndef ROVERLAB_SIM_ROVER_H
#define ROVERLAB_SIM_ROVER_H
#include "params.h"
#include "sim.h"

#define SIM_MAX_BODIES 48
#define SIM_MAX_JOINTS 64
#define SIM_MAX_PARTS 160

typedef enum SimShapeType {
  SIM_SHAPE_NONE = 0,
  SIM_SHAPE_BOX,      /* size = lengths along x, y, z [m] */
  SIM_SHAPE_CYLINDER, /* size[0] = radius, size[1] = length along `axis` [m] */
  SIM_SHAPE_SPHERE    /* size[0] = radius [m] */
} SimShapeType;

typedef struct SimShape {
  SimShapeType type;
  double size[3];
  double axis[3];   /* cylinder axis (unit) */
  double offset[3]; /* shape centre relative to the body's reference point [m] */
  int collide;      /* takes part in contacts with the ground */
} SimShape;

typedef enum SimPartType {
  SIM_PART_FIXED = 0, /* mass given */
  SIM_PART_WHEEL,     /* thin shell rim + side discs + hub + grousers (REFERENCES B 5.5.1) */
  SIM_PART_LINK,      /* hollow square tube sized by bending (B 5.5.2) */
  SIM_PART_ACTUATOR   /* m0 + torque / k_tau (B 5.5.3) */
} SimPartType;

typedef struct SimPart {
  char name[SIM_NAME_MAX];
  SimPartType type;
  int body;             /* body index it belongs to */
  double mass_kg;
  double pos[3];        /* centre of mass, world, nominal pose [m] */
  double inertia[6];    /* about its own CoM, world axes: xx yy zz xy xz yz [kg m^2] */
} SimPart;

typedef struct SimBody {
  char name[SIM_NAME_MAX];
  double ref[3];        /* reference point, world, nominal pose [m] */
  SimShape shape;
  double mass_kg;       /* sum of its parts */
  double com[3];        /* world, nominal pose [m] */
  double inertia[6];    /* about com, world axes [kg m^2] */
  int grouser_count;    /* from its wheel part, if any */
  double grouser_height_m;
} SimBody;

typedef enum SimJointType { SIM_JOINT_HINGE = 0, SIM_JOINT_BALL, SIM_JOINT_FIXED } SimJointType;

typedef enum SimActuatorType {
  SIM_ACT_NONE = 0,
  SIM_ACT_SPEED,    /* wheel motor: follows a commanded speed within torque/speed limits */
  SIM_ACT_POSITION  /* held at a target angle (legs, steering) */
} SimActuatorType;

typedef struct SimJoint {
  char name[SIM_NAME_MAX];
  SimJointType type;
  int parent, child;      /* body indices */
  double anchor[3];       /* world, nominal pose [m] */
  double axis[3];         /* unit, world (hinge) */
  int has_limits;
  double lo_rad, hi_rad;  /* hinge limits relative to the nominal pose */
  double stop_stiffness;  /* bump stop [N m/rad]; 0 = ODE's hard stop */
  double stop_damping;    /* [N m s/rad] */
  double spring_k;        /* torsional spring [N m/rad] about rest angle */
  double spring_rest_rad;
  double damping;         /* viscous [N m s/rad] */
  int passive;            /* a suspension joint (lockable for tests) */
  SimActuatorType act;
  double act_torque_Nm;   /* stall torque (speed) or holding torque (position) */
  double act_speed_rad_s; /* no-load speed (speed) or slew-rate limit (position) */
  double act_target_rad;  /* position target */
  double act_gain;        /* position loop gain [1/s] */
  double act_kp;          /* speed loop proportional gain [N m s/rad] */
  double act_ki;          /* speed loop integral gain [N m/rad] */
} SimJoint;

typedef struct SimWheel {
  char name[SIM_NAME_MAX];
  int body;     /* the wheel body */
  int joint;    /* its drive joint (a hinge with a speed actuator) */
  double radius_m, width_m;
  int grouser_count;
  double grouser_height_m;
} SimWheel;

typedef struct SimRover {
  char family[SIM_NAME_MAX];
  char file[512];
  SimParams *params;      /* design parameters and derived quantities, resolved */
  int nbody, njoint, nwheel, npart;
  SimBody body[SIM_MAX_BODIES];
  SimJoint joint[SIM_MAX_JOINTS];
  SimWheel wheel[SIM_MAX_WHEELS];
  SimPart part[SIM_MAX_PARTS];
  double mass_kg;         /* sum of all parts */
  double com[3];          /* nominal pose [m] */
  int mass_iterations;    /* fixed-point passes on total_mass */
} SimRover;

int sim_rover_body_index(const SimRover *r, const char *name);

#endif
