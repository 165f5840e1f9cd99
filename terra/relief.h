/* relief.h - terrain relief added to a heightfield: a Gaussian random surface, and elevation
 * models imported from a 16-bit greyscale PNG or a CSV grid. */
#ifndef ROVERLAB_TERRA_RELIEF_H
#define ROVERLAB_TERRA_RELIEF_H
#include <stddef.h>
#include <stdint.h>

#include "heightfield.h"

/* a stationary Gaussian random surface with zero mean, height standard deviation sigma_m and
 * the Gaussian autocorrelation R(d) = sigma^2 exp(-d^2 / L^2), L = corr_length_m (the distance
 * at which the correlation falls to 1/e). Added to the node heights (and to nothing else:
 * soil state stays virgin). Deterministic in seed. returns 0, or -1 with err (sigma < 0,
 * L not > 0 or under one cell, out of memory). Method (relief.c): white noise on the grid
 * padded by 1.5 L all round, convolved with the separable kernel exp(-2 x^2 / L^2) truncated at
 * +-1.5 L, scaled to the theoretical sigma. Cost O(nodes x L / cell): 2001 x 501 nodes at
 * 0.01 m take about 0.13 s at L = 0.5 m, 0.25 s at 1 m, 0.55 s at 2 m (one core, -O2); the
 * padded grid may have at most 2^29 nodes. */
typedef struct TerraGaussianSpec {
  double sigma_m;
  double corr_length_m;
  uint64_t seed;
} TerraGaussianSpec;
int terra_relief_gaussian(TerraHeightfield *hf, const TerraGaussianSpec *g, char *err,
                          size_t err_size);

/* an elevation model: nx x ny heights [m] on a grid of cell_m, row 0 at the lowest y */
typedef struct TerraDem {
  int nx, ny;
  double cell_m;
  float *z;  /* nx * ny, row-major (index j * nx + i) */
} TerraDem;

/* a 16-bit greyscale PNG: grey value g in 0..65535 is the height z0_m + g / 65535 * range_m;
 * the image's top row is the highest y. returns 0, or -1 with err naming the file and what is
 * wrong (unreadable, not a PNG, not 16-bit greyscale, smaller than 2 x 2). */
int terra_dem_load_png(const char *path, double cell_m, double z0_m, double range_m,
                       TerraDem *out, char *err, size_t err_size);
/* a CSV grid of heights in metres: one row of the grid per line, comma-separated, the first
 * line the highest y; every line the same count. returns 0, or -1 with err (file, line and
 * column of a bad number or a ragged row). */
int terra_dem_load_csv(const char *path, double cell_m, TerraDem *out, char *err,
                       size_t err_size);
void terra_dem_free(TerraDem *d);

/* adds the model's heights (bilinear in the model) to every node of hf whose position falls
 * on it, with the model's cell (0, 0) at world (x0, y0). Nodes outside keep their height. */
void terra_relief_add_dem(TerraHeightfield *hf, const TerraDem *d, double x0, double y0);

#endif
