/* wheelbed.h - the single-wheel test bed: a driven wheel on a carriage that is free to move
 * vertically and towed horizontally at the speed that imposes the slip, over a soil bin,
 * simulated with the same soil contact as the rover, averaged once settled. */
#ifndef ROVERLAB_SIM_WHEELBED_H
#define ROVERLAB_SIM_WHEELBED_H
#include <stddef.h>

#include "sim.h"

typedef struct SimWheelBedSpec {
  double radius_m, width_m;
  double load_N;           /* vertical load: the weight of wheel and carriage */
  int grouser_count;
  double grouser_height_m;
  int nslice;
  double rim_speed_m_s;    /* r omega, imposed */
  double duration_s;       /* per slip value */
  double settle_fraction;  /* the first part of the run that is not averaged */
  double dt_s, cell_m, gravity_m_s2;
  /* honesty limits (see SimWheelBedPoint.flags) */
  double deep_fraction;    /* a sinkage beyond this fraction of the radius is flagged */
  double gap_tolerance;    /* a dynamic result this far from the quasi-static one is flagged:
                              relative in sinkage and torque, a fraction of the load in
                              drawbar pull */
} SimWheelBedSpec;

/* defaults: r 0.15 m, b 0.10 m, W 100 N, 4 slices, 0.05 m/s, 20 s, half settled, dt 5 ms,
 * cell 0.01 m, Earth gravity (a laboratory soil bin); deep_fraction 0.3 (an entry angle of
 * 46 deg: far outside the shallow sinkage of the plate and wheel tests the Bekker and
 * Wong-Reece forms were fitted to, and 34 deg short of the angle the host takes for a
 * buried wheel), gap_tolerance 0.03 (the agreement the test suite holds the bed to on LETE
 * sand, where it agrees within 0.1 % in sinkage and 1.1 % in torque) */
SimWheelBedSpec sim_wheelbed_defaults(void);

typedef struct SimWheelBedPoint {
  double slip;             /* imposed */
  double slip_measured;    /* what the contact saw, averaged */
  double sinkage_m, drawbar_pull_N, torque_Nm, fz_N;
  double steady_sinkage_m, steady_drawbar_pull_N, steady_torque_Nm; /* quasi-static */
  int steady_ok;
  long warnings;           /* degenerate-slice episodes (a wheel buried past the model's arc) */
  unsigned flags;          /* SIM_WHEELBED_* */
  double wall_s, sim_s;
} SimWheelBedPoint;

/* what a point's numbers should not be trusted for */
enum {
  SIM_WHEELBED_DEEP = 1u,        /* sinkage (dynamic or quasi-static) beyond deep_fraction r */
  SIM_WHEELBED_GAP_SINKAGE = 2u, /* |z / z_steady - 1| > gap_tolerance */
  SIM_WHEELBED_GAP_TORQUE = 4u,  /* |T - T_steady| > gap_tolerance max(|T_steady|, 0.01 r W) */
  SIM_WHEELBED_GAP_PULL = 8u,    /* |DP - DP_steady| > gap_tolerance W */
  SIM_WHEELBED_NO_STEADY = 16u,  /* the soil carries W only buried past the axle */
  SIM_WHEELBED_DEGENERATE = 32u  /* degenerate slices (warnings > 0) */
};

/* the flags as ';'-separated names (deep_sinkage, gap_sinkage, gap_torque, gap_drawbar_pull,
 * no_steady_state, degenerate_slices=N); "" when there are none. returns buf */
const char *sim_wheelbed_flag_names(const SimWheelBedPoint *p, char *buf, size_t size);
/* one sentence per flag, with the numbers, separated by "; " (for a person) */
const char *sim_wheelbed_flag_text(const SimWheelBedSpec *spec, const SimWheelBedPoint *p,
                                   char *buf, size_t size);

/* one slip value; returns 0, or -1 with err (bad spec, the run went unstable) */
int sim_wheelbed_run(const SimWheelBedSpec *spec, const SimSoilSet *soils, double slip,
                     SimWheelBedPoint *out, char *err, size_t err_size);

#endif
