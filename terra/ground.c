/* ground.c - analytic ground shapes. */
#include <math.h>

#include "terra.h"

TerraGround terra_ground_default(void) {
  TerraGround g = {TERRA_GROUND_PLANE, 0.0, 0.0, 0.0, 0.0};
  return g;
}

/* 0 before the edge, 1 after it: a step, or a smooth (C1) ramp over `width` centred on it */
static double edge(double x, double x0, double width) {
  if (!(width > 0)) return x >= x0 ? 1.0 : 0.0;
  double u = (x - x0) / width + 0.5;
  if (u <= 0) return 0.0;
  if (u >= 1) return 1.0;
  return u * u * (3 - 2 * u);
}

double terra_ground_height(const TerraGround *g, double x, double y) {
  (void)y;
  switch (g->type) {
    case TERRA_GROUND_SLOPE: return x * tan(g->slope_rad);
    case TERRA_GROUND_STEP: return g->step_height_m * edge(x, g->step_x_m, g->step_edge_m);
    case TERRA_GROUND_DOWNHILL: {
      double xs = x < g->step_x_m ? x : g->step_x_m; /* the slope ends at the edge */
      return -xs * tan(g->slope_rad) + g->step_height_m * edge(x, g->step_x_m, g->step_edge_m);
    }
    default: return 0.0;
  }
}

void terra_ground_normal(const TerraGround *g, double x, double y, double n[3]) {
  n[0] = n[1] = 0.0;
  n[2] = 1.0;
  if (g->type == TERRA_GROUND_SLOPE) {
    n[0] = -sin(g->slope_rad);
    n[2] = cos(g->slope_rad);
  } else if (g->type == TERRA_GROUND_STEP || g->type == TERRA_GROUND_DOWNHILL) {
    /* from the height's slope (the lower side's at a sharp edge) */
    double e = 1e-4;
    double dz = (terra_ground_height(g, x + e, y) - terra_ground_height(g, x - e, y)) / (2 * e);
    if (g->step_edge_m <= 0 && fabs(x - g->step_x_m) < e)
      dz = g->type == TERRA_GROUND_DOWNHILL ? -tan(g->slope_rad) : 0.0;
    double l = sqrt(1 + dz * dz);
    n[0] = -dz / l;
    n[2] = 1 / l;
  }
}

int terra_ground_is_plane(const TerraGround *g) {
  return g->type == TERRA_GROUND_PLANE || g->type == TERRA_GROUND_SLOPE;
}

const char *terra_ground_type_name(TerraGroundType t) {
  switch (t) {
    case TERRA_GROUND_PLANE: return "plane";
    case TERRA_GROUND_SLOPE: return "slope";
    case TERRA_GROUND_STEP: return "step";
    case TERRA_GROUND_DOWNHILL: return "downhill";
  }
  return 0;
}
