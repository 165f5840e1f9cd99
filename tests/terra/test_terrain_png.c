/* test_terrain_png.c - the grid written as a 16-bit heightmap reads back through the elevation
 * model importer to within one grey level, and the relief picture is written. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ensure.h"
#include "relief.h"
#include "terrain_png.h"

int main(void) {
  char dir[] = "/tmp/roverlab-tpng-XXXXXX";
  ENSURE(mkdtemp(dir) != NULL);
  char hpath[256], rpath[256], err[512];
  snprintf(hpath, sizeof hpath, "%s/h.png", dir);
  snprintf(rpath, sizeof rpath, "%s/r.png", dir);
  TerraGround g = terra_ground_default();
  TerraHeightfield *hf = terra_hf_create(&g, 0, 0, 2, 1, 0.02, 0, err, sizeof err);
  ENSURE(hf != NULL);
  TerraGaussianSpec gs = {0.03, 0.3, 5};
  ENSURE(terra_relief_gaussian(hf, &gs, err, sizeof err) == 0);
  hf->sink[500] = 0.01f; /* a rut and a deposit, for the picture */
  hf->dep[900] = 0.005f;
  double z0, range;
  ENSURE(terra_png_write_heights(hf, hpath, &z0, &range, err, sizeof err) == 0);
  int rigid[2] = {0, 1};
  ENSURE(terra_png_write_relief(hf, rigid, 2, rpath, 2, 8.0, err, sizeof err) == 0);
  /* back through the importer onto a flat grid of the same geometry */
  TerraDem dem;
  ENSURE(terra_dem_load_png(hpath, hf->cell_m, z0, range, &dem, err, sizeof err) == 0);
  TerraHeightfield *back = terra_hf_create(&g, 0, 0, 2, 1, 0.02, 0, err, sizeof err);
  terra_relief_add_dem(back, &dem, hf->x0, hf->y0);
  double worst = 0;
  for (size_t k = 0; k < (size_t)hf->nx * hf->ny; k++)
    worst = fmax(worst, fabs((double)back->h[k] - hf->h[k]));
  printf("heightmap %d x %d, z0 %.4f m, range %.4f m: largest round-trip error %.2e m (one grey "
         "level is %.2e m)\n", hf->nx, hf->ny, z0, range, worst, range / 65535);
  /* one grey level of quantisation, plus float rounding of the heights */
  ENSURE(worst <= range / 65535 + 1e-6);
  ENSURE(dem.nx == hf->nx && dem.ny == hf->ny);
  FILE *f = fopen(rpath, "rb");
  unsigned char sig[8] = {0};
  ENSURE(f && fread(sig, 1, 8, f) == 8 && memcmp(sig, "\x89PNG\r\n\x1a\n", 8) == 0);
  if (f) fclose(f);
  /* an unwritable path is an error with the path in it */
  ENSURE(terra_png_write_heights(hf, "/nonexistent-dir/x.png", &z0, &range, err, sizeof err) ==
         -1 && strstr(err, "/nonexistent-dir/x.png"));
  terra_dem_free(&dem);
  terra_hf_free(back);
  terra_hf_free(hf);
  remove(hpath);
  remove(rpath);
  rmdir(dir);
  return ENSURE_DONE();
}
