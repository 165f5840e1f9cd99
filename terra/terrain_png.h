/* terrain_png.h - the grid as pictures: a 16-bit greyscale heightmap that terra_dem_load_png
 * reads back, and a shaded-relief colour view (soils, ruts, deposits). */
#ifndef ROVERLAB_TERRA_TERRAIN_PNG_H
#define ROVERLAB_TERRA_TERRAIN_PNG_H
#include <stddef.h>

#include "heightfield.h"

/* writes the node heights as a 16-bit greyscale PNG, one pixel per node, the top row the
 * highest y (the convention of terra_dem_load_png): grey g is z0 + g / 65535 * range, with
 * z0 the lowest node and range the spread, returned in *z0_m and *range_m. returns 0, or -1
 * with err (the file cannot be written). */
int terra_png_write_heights(const TerraHeightfield *hf, const char *path, double *z0_m,
                            double *range_m, char *err, size_t err_size);

/* writes a shaded-relief RGB PNG of the grid, `scale` pixels per node (1..8): each soil id in
 * its own colour (rigid soils grey), lit from the north-west with the slope of the surface
 * exaggerated `relief` times, ruts darker and deposits lighter by their depth. returns 0, or
 * -1 with err. */
int terra_png_write_relief(const TerraHeightfield *hf, const int *soil_is_rigid, int nsoil,
                           const char *path, int scale, double relief, char *err,
                           size_t err_size);

#endif
