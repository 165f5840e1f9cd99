/* ground.c - analytic ground shapes. */
#include <math.h>

#include "terra.h"

TerraGround terra_ground_default(void) {
  TerraGround g = {TERRA_GROUND_PLANE, 0.0, 0.0, 0.0};
  return g;
}

double terra_ground_height(const TerraGround *g, double x, double y) {
  (void)y;
  switch (g->type) {
    case TERRA_GROUND_SLOPE: return x * tan(g->slope_rad);
    case TERRA_GROUND_STEP: return x >= g->step_x_m ? g->step_height_m : 0.0;
    default: return 0.0;
  }
}

void terra_ground_normal(const TerraGround *g, double x, double y, double n[3]) {
  (void)x;
  (void)y;
  n[0] = n[1] = 0.0;
  n[2] = 1.0;
  if (g->type == TERRA_GROUND_SLOPE) {
    n[0] = -sin(g->slope_rad);
    n[2] = cos(g->slope_rad);
  }
}

const char *terra_ground_type_name(TerraGroundType t) {
  switch (t) {
    case TERRA_GROUND_PLANE: return "plane";
    case TERRA_GROUND_SLOPE: return "slope";
    case TERRA_GROUND_STEP: return "step";
  }
  return 0;
}
