/* terra.h - the ground: terrain descriptions and their analytic height and normal queries.
 * Units: SI; x forward, y left, z up. terra knows no rover. */
#ifndef ROVERLAB_TERRA_H
#define ROVERLAB_TERRA_H

typedef enum TerraGroundType {
  TERRA_GROUND_PLANE = 0, /* z = 0 */
  TERRA_GROUND_SLOPE,     /* z = x tan(slope), rising along +x */
  TERRA_GROUND_STEP,      /* z = 0 for x < step_x, z = step_height beyond (negative: down) */
  TERRA_GROUND_DOWNHILL   /* a slope descending along +x, z = -x tan(slope), ending at step_x
                             in a step down of -step_height (step_height < 0) onto a plane */
} TerraGroundType;

typedef struct TerraGround {
  TerraGroundType type;
  double slope_rad;     /* slope angle, (-pi/2, pi/2) */
  double step_x_m;      /* position of the step edge along x */
  double step_height_m; /* height of the step, positive up */
  double step_edge_m;   /* width over which the step rises (a smooth ramp); 0 = a sharp edge */
} TerraGround;

/* a flat plane at z = 0. */
TerraGround terra_ground_default(void);

/* surface height at (x, y) [m]. */
double terra_ground_height(const TerraGround *g, double x, double y);

/* outward unit normal at (x, y); at a step edge, that of the lower side. */
void terra_ground_normal(const TerraGround *g, double x, double y, double n[3]);

/* 1 when the ground is one plane (ODE can use a plane geom), 0 for steps and downhill */
int terra_ground_is_plane(const TerraGround *g);

/* name of a ground type ("plane", "slope", "step", "downhill"); NULL for an invalid value. */
const char *terra_ground_type_name(TerraGroundType t);

#endif
