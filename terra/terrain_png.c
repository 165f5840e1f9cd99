/* terrain_png.c - the grid written as PNG pictures with libpng. */
#include "terrain_png.h"

#include <errno.h>
#include <math.h>
#include <png.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* writes rows (h rows of `row_bytes`) as a PNG; color: PNG_COLOR_TYPE_GRAY or _RGB */
static int write_png(const char *path, int w, int h, int depth, int color,
                     unsigned char *const *rows, char *err, size_t err_size) {
  FILE *f = fopen(path, "wb");
  if (!f) {
    snprintf(err, err_size, "%s: cannot write: %s", path, strerror(errno));
    return -1;
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
  png_infop info = png ? png_create_info_struct(png) : NULL;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    fclose(f);
    snprintf(err, err_size, "%s: out of memory", path);
    return -1;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    fclose(f);
    snprintf(err, err_size, "%s: write error", path);
    return -1;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, depth, color, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  /* level 1: 8x faster than the default for about 10 % more bytes (DESIGN.md, platform) */
  png_set_compression_level(png, 1);
  png_write_info(png, info);
  png_write_image(png, (png_bytepp)rows);
  png_write_end(png, NULL);
  png_destroy_write_struct(&png, &info);
  if (fclose(f)) {
    snprintf(err, err_size, "%s: write error: %s", path, strerror(errno));
    return -1;
  }
  return 0;
}

int terra_png_write_heights(const TerraHeightfield *hf, const char *path, double *z0_m,
                            double *range_m, char *err, size_t err_size) {
  size_t n = (size_t)hf->nx * hf->ny;
  double lo = INFINITY, hi = -INFINITY;
  for (size_t k = 0; k < n; k++) {
    lo = fmin(lo, hf->h[k]);
    hi = fmax(hi, hf->h[k]);
  }
  double range = hi > lo ? hi - lo : 1e-6;
  unsigned char *buf = malloc(n * 2);
  unsigned char **rows = malloc((size_t)hf->ny * sizeof *rows);
  if (!buf || !rows) {
    free(buf);
    free(rows);
    snprintf(err, err_size, "%s: out of memory", path);
    return -1;
  }
  for (int r = 0; r < hf->ny; r++) {
    int j = hf->ny - 1 - r; /* top row = highest y */
    rows[r] = buf + (size_t)r * hf->nx * 2;
    for (int i = 0; i < hf->nx; i++) {
      double g = (hf->h[(size_t)j * hf->nx + i] - lo) / range * 65535.0;
      unsigned v = (unsigned)lrint(g < 0 ? 0 : (g > 65535 ? 65535 : g));
      rows[r][2 * i] = (unsigned char)(v >> 8); /* PNG is big-endian */
      rows[r][2 * i + 1] = (unsigned char)(v & 0xff);
    }
  }
  int rc = write_png(path, hf->nx, hf->ny, 16, PNG_COLOR_TYPE_GRAY, rows, err, err_size);
  free(rows);
  free(buf);
  *z0_m = lo;
  *range_m = range;
  return rc;
}

int terra_png_write_relief(const TerraHeightfield *hf, const int *soil_is_rigid, int nsoil,
                           const char *path, int scale, double relief, char *err,
                           size_t err_size) {
  if (scale < 1) scale = 1;
  if (scale > 8) scale = 8;
  /* soft soils in sandy tones, rigid ones grey */
  static const double soft[4][3] = {
      {0.85, 0.72, 0.52}, {0.78, 0.60, 0.40}, {0.70, 0.66, 0.50}, {0.90, 0.80, 0.62}};
  int w = hf->nx * scale, h = hf->ny * scale;
  unsigned char *buf = malloc((size_t)w * h * 3);
  unsigned char **rows = malloc((size_t)h * sizeof *rows);
  if (!buf || !rows) {
    free(buf);
    free(rows);
    snprintf(err, err_size, "%s: out of memory", path);
    return -1;
  }
  double lx = -0.5, ly = 0.5, lz = 0.7071; /* light from the north-west, 45 deg up */
  for (int r = 0; r < h; r++) {
    rows[r] = buf + (size_t)r * w * 3;
    int j = hf->ny - 1 - r / scale;
    for (int c = 0; c < w; c++) {
      int i = c / scale;
      size_t k = (size_t)j * hf->nx + i;
      int i0 = i > 0 ? i - 1 : i, i1 = i < hf->nx - 1 ? i + 1 : i;
      int j0 = j > 0 ? j - 1 : j, j1 = j < hf->ny - 1 ? j + 1 : j;
      double dzdx = (hf->h[(size_t)j * hf->nx + i1] - hf->h[(size_t)j * hf->nx + i0]) /
                    ((i1 - i0) * hf->cell_m);
      double dzdy = (hf->h[(size_t)j1 * hf->nx + i] - hf->h[(size_t)j0 * hf->nx + i]) /
                    ((j1 - j0) * hf->cell_m);
      double nx = -relief * dzdx, ny = -relief * dzdy, nz = 1, l = sqrt(nx * nx + ny * ny + 1);
      double shade = 0.35 + 0.65 * fmax(0.0, (nx * lx + ny * ly + nz * lz) / l);
      int sid = hf->soil[k];
      const double *base = (sid < nsoil && soil_is_rigid && soil_is_rigid[sid])
                               ? (const double[3]){0.62, 0.62, 0.64}
                               : soft[sid % 4];
      /* ruts darker, deposits lighter: 1 cm is a 25 % change */
      double mark = 1 - 25.0 * fmax(0.0, (double)hf->sink[k] - hf->dep[k]) + 15.0 * hf->dep[k];
      mark = fmin(1.3, fmax(0.4, mark));
      for (int q = 0; q < 3; q++) {
        double v = base[q] * shade * mark * 255.0;
        rows[r][3 * c + q] = (unsigned char)(v < 0 ? 0 : (v > 255 ? 255 : v));
      }
    }
  }
  int rc = write_png(path, w, h, 8, PNG_COLOR_TYPE_RGB, rows, err, err_size);
  free(rows);
  free(buf);
  return rc;
}
