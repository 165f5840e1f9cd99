/* heightfield.c - the deformable grid and its bilinear queries. */
#include "heightfield.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

TerraHeightfield *terra_hf_create(const TerraGround *base, double cx, double cy, double length_m,
                                  double width_m, double cell_m, uint8_t soil_id, char *err,
                                  size_t err_size) {
  if (!(cell_m >= 0.002 && cell_m <= 1.0)) {
    snprintf(err, err_size, "cell size %g m: expected 0.002 to 1 m", cell_m);
    return NULL;
  }
  if (!(length_m > 2 * cell_m && width_m > 2 * cell_m && length_m < 1e4 && width_m < 1e4)) {
    snprintf(err, err_size, "terrain %g x %g m: expected more than two cells and under 10 km",
             length_m, width_m);
    return NULL;
  }
  double nxd = floor(length_m / cell_m) + 1, nyd = floor(width_m / cell_m) + 1;
  if (nxd * nyd > (double)(1L << 27)) {
    snprintf(err, err_size, "terrain %g x %g m at %g m cells is %.0f nodes: expected at most %ld",
             length_m, width_m, cell_m, nxd * nyd, 1L << 27);
    return NULL;
  }
  TerraHeightfield *hf = calloc(1, sizeof *hf);
  if (!hf) goto oom;
  hf->nx = (int)nxd;
  hf->ny = (int)nyd;
  hf->cell_m = cell_m;
  hf->x0 = cx - 0.5 * (hf->nx - 1) * cell_m;
  hf->y0 = cy - 0.5 * (hf->ny - 1) * cell_m;
  hf->base = *base;
  size_t n = (size_t)hf->nx * (size_t)hf->ny;
  hf->h = malloc(n * sizeof *hf->h);
  hf->sink = calloc(n, sizeof *hf->sink);
  hf->dep = calloc(n, sizeof *hf->dep);
  hf->zu = calloc(n, sizeof *hf->zu);
  hf->pu = calloc(n, sizeof *hf->pu);
  hf->soil = malloc(n);
  if (!hf->h || !hf->sink || !hf->dep || !hf->zu || !hf->pu || !hf->soil) {
    terra_hf_free(hf);
    goto oom;
  }
  memset(hf->soil, soil_id, n);
  for (int j = 0; j < hf->ny; j++)
    for (int i = 0; i < hf->nx; i++)
      hf->h[(size_t)j * hf->nx + i] =
          (float)terra_ground_height(base, hf->x0 + i * cell_m, hf->y0 + j * cell_m);
  return hf;
oom:
  snprintf(err, err_size, "out of memory for a %g x %g m terrain at %g m cells", length_m,
           width_m, cell_m);
  return NULL;
}

void terra_hf_free(TerraHeightfield *hf) {
  if (!hf) return;
  free(hf->h);
  free(hf->sink);
  free(hf->dep);
  free(hf->zu);
  free(hf->pu);
  free(hf->soil);
  free(hf->tile_top);
  free(hf);
}

void terra_hf_set_soil_rect(TerraHeightfield *hf, double x0, double x1, double y0, double y1,
                            uint8_t soil_id) {
  for (int j = 0; j < hf->ny; j++) {
    double y = hf->y0 + j * hf->cell_m;
    if (y < y0 || y > y1) continue;
    for (int i = 0; i < hf->nx; i++) {
      double x = hf->x0 + i * hf->cell_m;
      if (x >= x0 && x <= x1) hf->soil[(size_t)j * hf->nx + i] = soil_id;
    }
  }
}

double terra_hf_height(const TerraHeightfield *hf, double x, double y) {
  double u = (x - hf->x0) / hf->cell_m, v = (y - hf->y0) / hf->cell_m;
  if (!(u >= 0 && v >= 0 && u <= hf->nx - 1 && v <= hf->ny - 1))
    return terra_ground_height(&hf->base, x, y);
  int i = (int)u, j = (int)v;
  if (i > hf->nx - 2) i = hf->nx - 2;
  if (j > hf->ny - 2) j = hf->ny - 2;
  double fu = u - i, fv = v - j;
  const float *r0 = hf->h + (size_t)j * hf->nx + i, *r1 = r0 + hf->nx;
  return (1 - fv) * ((1 - fu) * r0[0] + fu * r0[1]) + fv * ((1 - fu) * r1[0] + fu * r1[1]);
}

double terra_hf_height_undeposited(const TerraHeightfield *hf, double x, double y) {
  double u = (x - hf->x0) / hf->cell_m, v = (y - hf->y0) / hf->cell_m;
  if (!(u >= 0 && v >= 0 && u <= hf->nx - 1 && v <= hf->ny - 1))
    return terra_ground_height(&hf->base, x, y);
  int i = (int)u, j = (int)v;
  if (i > hf->nx - 2) i = hf->nx - 2;
  if (j > hf->ny - 2) j = hf->ny - 2;
  double fu = u - i, fv = v - j, z[4];
  size_t k[4] = {(size_t)j * hf->nx + i, (size_t)j * hf->nx + i + 1,
                 (size_t)(j + 1) * hf->nx + i, (size_t)(j + 1) * hf->nx + i + 1};
  for (int q = 0; q < 4; q++) z[q] = hf->h[k[q]] - hf->dep[k[q]];
  return (1 - fv) * ((1 - fu) * z[0] + fu * z[1]) + fv * ((1 - fu) * z[2] + fu * z[3]);
}

void terra_hf_normal(const TerraHeightfield *hf, double x, double y, double n[3]) {
  double e = 0.5 * hf->cell_m;
  double dzdx = (terra_hf_height(hf, x + e, y) - terra_hf_height(hf, x - e, y)) / (2 * e);
  double dzdy = (terra_hf_height(hf, x, y + e) - terra_hf_height(hf, x, y - e)) / (2 * e);
  double l = sqrt(dzdx * dzdx + dzdy * dzdy + 1);
  n[0] = -dzdx / l;
  n[1] = -dzdy / l;
  n[2] = 1 / l;
}

long terra_hf_node(const TerraHeightfield *hf, double x, double y) {
  double u = (x - hf->x0) / hf->cell_m + 0.5, v = (y - hf->y0) / hf->cell_m + 0.5;
  if (!(u >= 0 && v >= 0 && u < hf->nx && v < hf->ny)) return -1;
  return (long)(int)v * hf->nx + (int)u;
}

int terra_hf_soil_at(const TerraHeightfield *hf, double x, double y, int outside) {
  long k = terra_hf_node(hf, x, y);
  return k < 0 ? outside : hf->soil[k];
}

double terra_hf_volume(const TerraHeightfield *hf) {
  double s = 0;
  size_t n = (size_t)hf->nx * (size_t)hf->ny;
  for (size_t k = 0; k < n; k++) s += hf->h[k];
  return s * hf->cell_m * hf->cell_m + hf->lost_m3;
}

size_t terra_hf_bytes(const TerraHeightfield *hf) {
  size_t n = (size_t)hf->nx * (size_t)hf->ny;
  return sizeof *hf + n * (5 * sizeof(float) + 1) + (hf->tile_top ? (size_t)hf->tnx * hf->tny * sizeof(float) : 0);
}

/* the node box clamped to the grid; 0 when it holds no node */
static int clamp_box(const TerraHeightfield *hf, int *i0, int *i1, int *j0, int *j1) {
  if (*i0 < 0) *i0 = 0;
  if (*j0 < 0) *j0 = 0;
  if (*i1 > hf->nx - 1) *i1 = hf->nx - 1;
  if (*j1 > hf->ny - 1) *j1 = hf->ny - 1;
  return *i0 <= *i1 && *j0 <= *j1;
}

double terra_hf_top(const TerraHeightfield *hf, int i0, int i1, int j0, int j1) {
  double top = -1e30;
  if (!clamp_box(hf, &i0, &i1, &j0, &j1)) return top;
  for (int j = j0; j <= j1; j++)
    for (int i = i0; i <= i1; i++) {
      double h = hf->h[(size_t)j * hf->nx + i];
      if (h > top) top = h; /* heights are finite: fmax's NaN rules are a call per node */
    }
  return top;
}

double terra_hf_top_bound(const TerraHeightfield *hf, int i0, int i1, int j0, int j1) {
  if (!hf->tile_top) return terra_hf_top(hf, i0, i1, j0, j1);
  double top = -1e30;
  if (!clamp_box(hf, &i0, &i1, &j0, &j1)) return top;
  for (int tj = j0 / TERRA_HF_TILE; tj <= j1 / TERRA_HF_TILE; tj++)
    for (int ti = i0 / TERRA_HF_TILE; ti <= i1 / TERRA_HF_TILE; ti++) {
      double h = hf->tile_top[(size_t)tj * hf->tnx + ti];
      if (h > top) top = h;
    }
  return top;
}

/* the kept height of the tile holding node (i, j) */
static float *tile_top_at(float *tops, int tnx, int i, int j) {
  return &tops[(size_t)(j / TERRA_HF_TILE) * tnx + i / TERRA_HF_TILE];
}

void terra_hf_raised(TerraHeightfield *hf, long k) {
  if (!hf->tile_top) return;
  float *top = tile_top_at(hf->tile_top, hf->tnx, (int)(k % hf->nx), (int)(k / hf->nx));
  if (hf->h[k] > *top) *top = hf->h[k];
}

int terra_hf_track_tops(TerraHeightfield *hf) {
  int tnx = (hf->nx + TERRA_HF_TILE - 1) / TERRA_HF_TILE, tny = (hf->ny + TERRA_HF_TILE - 1) / TERRA_HF_TILE;
  float *t = malloc((size_t)tnx * tny * sizeof *t);
  if (!t) return -1;
  for (size_t k = 0; k < (size_t)tnx * tny; k++) t[k] = -FLT_MAX;
  for (int j = 0; j < hf->ny; j++)
    for (int i = 0; i < hf->nx; i++) {
      float *tk = tile_top_at(t, tnx, i, j);
      float h = hf->h[(size_t)j * hf->nx + i];
      if (h > *tk) *tk = h;
    }
  free(hf->tile_top);
  hf->tile_top = t;
  hf->tnx = tnx;
  hf->tny = tny;
  return 0;
}
