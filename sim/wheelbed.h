/* wheelbed.h - the single-wheel test bed: a driven wheel on a carriage that is free to move
 * vertically and towed horizontally at the speed that imposes the slip, over a soil bin,
 * simulated with the same soil contact as the rover, averaged once settled. */
#ifndef ROVERLAB_SIM_WHEELBED_H
#define ROVERLAB_SIM_WHEELBED_H
#include <stddef.h>

#include "soils.h"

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
} SimWheelBedSpec;

/* defaults: r 0.15 m, b 0.10 m, W 100 N, 4 slices, 0.05 m/s, 20 s, half settled, dt 5 ms,
 * cell 0.01 m, Earth gravity (a laboratory soil bin) */
SimWheelBedSpec sim_wheelbed_defaults(void);

typedef struct SimWheelBedPoint {
  double slip;             /* imposed */
  double slip_measured;    /* what the contact saw, averaged */
  double sinkage_m, drawbar_pull_N, torque_Nm, fz_N;
  double steady_sinkage_m, steady_drawbar_pull_N, steady_torque_Nm; /* quasi-static */
  int steady_ok;
  long warnings;
  double wall_s, sim_s;
} SimWheelBedPoint;

/* one slip value; returns 0, or -1 with err (bad spec, the run went unstable) */
int sim_wheelbed_run(const SimWheelBedSpec *spec, const SimSoilSet *soils, double slip,
                     SimWheelBedPoint *out, char *err, size_t err_size);

#endif
