/* heightfield.h - the deformable ground: a regular grid of node heights with per-node soil
 * state (plastic sinkage, deepest depth and largest pressure of earlier passes, soil id).
 * Outside the grid the analytic ground (TerraGround) continues, undeformed. */
#ifndef ROVERLAB_TERRA_HEIGHTFIELD_H
#define ROVERLAB_TERRA_HEIGHTFIELD_H
#include <stddef.h>
#include <stdint.h>

#include "terra.h"

#define TERRA_MAX_SOILS 8

typedef struct TerraHeightfield {
  int nx, ny;          /* nodes along x and y */
  double cell_m;       /* node spacing */
  double x0, y0;       /* world position of node (0, 0) */
  TerraGround base;    /* the surface the grid was sampled from, and continues outside it */
  float *h;            /* node height [m] */
  float *sink;         /* plastic sinkage of the soil below the virgin surface [m] */
  float *dep;          /* loose soil deposited on top (rims, berms) [m] */
  float *zu;           /* deepest depth below the virgin surface it was pressed to [m] */
  float *pu;           /* largest normal stress it carried [Pa] */
  uint8_t *soil;       /* soil id (index into the run's soil table) */
  double lost_m3;      /* soil moved off the grid by deformation */
  double moved_m3;     /* soil displaced by deformation so far (lowered volume) */
  float *tile_top;     /* per tile of TERRA_HF_TILE^2 nodes: the highest height its nodes have
                        * had since terra_hf_track_tops (NULL: not kept) [m] */
  int tnx, tny;        /* tiles along x and y */
} TerraHeightfield;

/* nodes along a side of a tile of the kept highest heights */
#define TERRA_HF_TILE 8

/* a grid of length_m x width_m centred on (cx, cy), sampled from `base`, every node of soil
 * `soil_id`. returns NULL with err on bad sizes (cell outside [0.002, 1] m, more than 2^27
 * nodes) or out of memory. */
TerraHeightfield *terra_hf_create(const TerraGround *base, double cx, double cy, double length_m,
                                  double width_m, double cell_m, uint8_t soil_id, char *err,
                                  size_t err_size);
void terra_hf_free(TerraHeightfield *hf);

/* soil id of every node inside the axis-aligned rectangle [x0, x1] x [y0, y1] */
void terra_hf_set_soil_rect(TerraHeightfield *hf, double x0, double x1, double y0, double y1,
                            uint8_t soil_id);

/* bilinear height at (x, y) [m] */
double terra_hf_height(const TerraHeightfield *hf, double x, double y);
/* bilinear height of the surface without the soil deposited on it (rims, berms) [m] */
double terra_hf_height_undeposited(const TerraHeightfield *hf, double x, double y);
/* unit upward normal of the bilinear surface at (x, y) */
void terra_hf_normal(const TerraHeightfield *hf, double x, double y, double n[3]);
/* index of the node nearest to (x, y), or -1 outside the grid */
long terra_hf_node(const TerraHeightfield *hf, double x, double y);
/* soil id at the node nearest (x, y); `outside` beyond the grid */
int terra_hf_soil_at(const TerraHeightfield *hf, double x, double y, int outside);
/* volume of soil above z = 0 over the grid, plus what was moved off it [m^3] */
double terra_hf_volume(const TerraHeightfield *hf);
/* the highest node height in the node box [i0, i1] x [j0, j1] (clamped to the grid; -1e30
 * when it holds no node) [m] */
double terra_hf_top(const TerraHeightfield *hf, int i0, int i1, int j0, int j1);
/* an upper bound of it, from the tiles the box meets when their highest heights are kept
 * (terra_hf_track_tops), otherwise terra_hf_top itself [m] */
double terra_hf_top_bound(const TerraHeightfield *hf, int i0, int i1, int j0, int j1);
/* keeps each tile's highest height from now on: deformation keeps it (a deposit raises it,
 * a rut leaves it as a bound). Heights set by other means afterwards need another call.
 * 0, or -1 out of memory (nothing kept) */
int terra_hf_track_tops(TerraHeightfield *hf);
/* node k's height rose: its tile's kept height follows (nothing when none are kept) */
void terra_hf_raised(TerraHeightfield *hf, long k);
/* bytes the grid holds */
size_t terra_hf_bytes(const TerraHeightfield *hf);

#endif
