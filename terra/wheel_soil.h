/* wheel_soil.h - the wheel-soil contact core: a wheel cut into lateral slices over the
 * heightfield. Per slice it finds the entry angle from the terrain profile ahead of the wheel,
 * the slip and slip angle from the wheel's motion in the local terrain frame and the soil's
 * state from earlier passes, and asks the slice's soil model for stresses and resultants. The
 * sum comes back split for a semi-implicit multibody step: the shear (stiff in the slip
 * velocity) as a force at the rim with its derivative, the rest as a force at the centre.
 * After the step, terra_wheel_deform presses the rut and moves the displaced soil.
 * terra knows no rover: wheel states in, forces out. */
#ifndef ROVERLAB_TERRA_WHEEL_SOIL_H
#define ROVERLAB_TERRA_WHEEL_SOIL_H
#include "heightfield.h"
#include "plugin_host.h"

#define TERRA_MAX_SLICES 32

/* the soils a terrain's ids refer to, with their models and model parameters */
typedef struct TerraSoilTableEntry {
  char name[64];
  TerraSoil soil;
  const TerraSoilModel *model;
  double param[TERRA_MODEL_MAX_PARAM];
} TerraSoilTableEntry;

typedef struct TerraSoilTable {
  int n;
  TerraSoilTableEntry e[TERRA_MAX_SOILS];
  double berm_fraction;   /* share of the displaced soil pushed ahead of the wheel; the rest
                             goes to the rims of the rut */
  int own_unloading;      /* a wheel that rises in its own imprint unloads elastically */
} TerraSoilTable;

typedef struct TerraWheelIn {
  double c[3];            /* wheel centre, world [m] */
  double axle[3];         /* unit axle: positive omega about it rolls the wheel forward */
  double v[3];            /* centre velocity [m/s] */
  double omega;           /* absolute angular rate about the axle [rad/s] */
  double r_m, b_m;        /* radius, width */
  int nslice;             /* lateral slices, 1..TERRA_MAX_SLICES */
  int grouser_count;
  double grouser_height_m;
  double gravity_m_s2;
  double dt_s;            /* time step (the slip-sinkage state relaxes over rim travel) */
} TerraWheelIn;

/* what a wheel carries from step to step */
typedef struct TerraWheelState {
  int dir;                              /* travel sense along the heading: +1 / -1 */
  double back_m;                        /* distance moved against dir since the last turn */
  double shear_j[2];                    /* shear displacement under the patch, along the
                                           heading and along the axle [m] */
  double v_slow;                        /* the wheel's speed, low-passed [m/s] */
  double dig_slip;                      /* slip the slip-sinkage law sees: it follows the slip
                                           as the rim travels about one contact length */
  int has_last;
  double last_c[3];
  double z_peak[TERRA_MAX_SLICES];      /* deepest local sinkage in this contact [m] */
  double theta1[TERRA_MAX_SLICES];
  double surf[TERRA_MAX_SLICES];        /* reference surface the slice is pressed into [m] */
  int surf_valid[TERRA_MAX_SLICES];
  int active[TERRA_MAX_SLICES];         /* slice in soil contact this step */
  double rebound[TERRA_MAX_SLICES];     /* [m] */
  double sigma[TERRA_MAX_SLICES];       /* peak stress [Pa] */
  int degenerate[TERRA_MAX_SLICES];     /* slice degenerate in the last step */
  long warnings;                        /* degenerate episodes so far (a slice turning
                                           degenerate counts once) */
  /* the soil models' own state (soil_plugin.h version 2), one block per soil of the table,
   * initialised before the wheel's first slice on that soil. Last in the struct: a state
   * zero-filled as a whole is a fresh wheel */
  unsigned char model_ready[TERRA_MAX_SOILS];
  double model_state[TERRA_MAX_SOILS][TERRA_MODEL_STATE_MAX / sizeof(double)];
} TerraWheelState;

/* starts a wheel over: the host's part zero-filled, each model state initialised so far reset
 * by its model (soil_plugin.h) */
void terra_wheel_state_reset(TerraWheelState *st, const TerraSoilTable *soils);

typedef struct TerraWheelOut {
  int soil_slices;        /* slices touching soft soil */
  int rigid_slices;       /* slices over rigid soil (the multibody contact's job) */
  double n[3];            /* terrain normal under the wheel */
  double d[3];            /* travel direction in the terrain plane */
  double a[3];            /* lateral, n x d */
  double point[3];        /* where the shear acts: the rim below the centre */
  double patch[2][3];     /* lowest rim points of the outermost slices in contact */
  double f_centre[3];     /* force at the centre, world, besides support and shear [N] */
  /* the shear along d at `point`, linearised in the slip velocity u = r_s w - v.d:
   * F(u) = shear_N + shear_c (u - shear_u0), |F| <= shear_cap_N */
  double shear_N, shear_c, shear_u0, shear_cap_N;
  /* the lateral force along a, linearised in v.a: F = lat_N - lat_c (v.a - lat_v0) */
  double lat_N, lat_c, lat_v0, lat_cap_N;
  /* the support along n, linearised in the sinkage: F(z) = fz_N + normal_k (z - z_now) */
  double normal_k;          /* [N/m] */
  double shear_radius_m;
  double fz_N, fx_N, fy_N;  /* totals in the terrain frame (x = d, y = a, z = n) */
  double torque_Nm;         /* soil torque resisting the rotation */
  double sinkage_m;         /* largest slice sinkage below the virgin surface */
  double slip, tan_beta;
  int degenerate;           /* slices flagged degenerate this step */
} TerraWheelOut;

/* the contact of one wheel this step; updates st. Never produces NaN: a non-finite slice
 * result is dropped and counted in degenerate. */
void terra_wheel_soil(const TerraHeightfield *hf, const TerraSoilTable *soils,
                      const TerraWheelIn *in, TerraWheelState *st, TerraWheelOut *out);

/* after the step: lower the nodes behind each slice's lowest point to the rim plus the
 * elastic rebound, record their loading, move the displaced volume to the rims and berm. */
void terra_wheel_deform(TerraHeightfield *hf, const TerraSoilTable *soils,
                        const TerraWheelIn *in, const TerraWheelState *st,
                        const TerraWheelOut *out);

/* the quasi-static steady state of a wheel on flat virgin soil under vertical load W at slip
 * s (no slip angle, no unloading), rolling (resting 0) or at rest (resting 1): the entry
 * angle that carries W, found by bisection, and the resultants there. Every slice sees the
 * same soil `e`. returns 0, -1 when the soil cannot carry W before the wheel is buried to its
 * axle. */
typedef struct TerraSteady {
  double theta1_rad, sinkage_m, fz_N, drawbar_pull_N, torque_Nm;
} TerraSteady;
int terra_wheel_steady(const TerraSoilTableEntry *e, const TerraWheelIn *in, double load_N,
                       double slip, double resting, TerraSteady *out);

#endif
