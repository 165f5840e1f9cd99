/* stones.c - stone fields (stones.h): each stone the convex hull (qhull, reentrant library)
 * of random points around a flattened ellipsoid, with diameters from a truncated power law,
 * placed by random sequential addition without overlapping bounding circles, largest first,
 * and set into the ground by a share of its height. Everything random comes from one
 * TerraRng seeded with spec->seed, in a fixed order (all shapes, then all placements). */
#include "stones.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libqhull_r/qhull_ra.h>

#include "rng.h"
#include "terra.h"

#define TERRA_STONE_MIN_POINTS 20
#define TERRA_STONE_MAX_POINTS 40
#define TERRA_STONE_ATTEMPTS 200 /* placement tries per stone */
#define TERRA_STONE_MAX_CELLS (1L << 20)

/* a diameter from the power law N(>D) ~ D^-a truncated to [d0, d1], by inverting its CDF
 * F(D) = (d0^-a - D^-a) / (d0^-a - d1^-a) */
static double terra_stone_diameter(TerraRng *r, double d0, double d1, double a) {
  double u = terra_rng_uniform(r);
  if (d1 <= d0) return d0;
  double p0 = pow(d0, -a), p1 = pow(d1, -a);
  double d = pow(p0 - u * (p0 - p1), -1 / a);
  return d < d0 ? d0 : d > d1 ? d1 : d;
}

static void terra_stone_sub(const double a[3], const double b[3], double out[3]) {
  for (int k = 0; k < 3; k++) out[k] = a[k] - b[k];
}

static void terra_stone_cross(const double a[3], const double b[3], double out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

static double terra_stone_dot(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* the convex hull of pts[0..np) into s (v, plane, poly, nv, nf, volume_m3), vertices relative
 * to the hull's volume centroid. returns 0; 1 when the hull has more vertices or faces than s
 * holds; -1 when qhull fails or the hull is degenerate. qhull's messages go to `sink`. */
static int terra_stone_hull(TerraStone *s, double (*pts)[3], int np, FILE *sink) {
  qhT qh_qh;
  qhT *qh = &qh_qh;
  char cmd[] = "qhull Qt";
  int map[TERRA_STONE_MAX_POINTS];
  int rc = 0;
  qh_zero(qh, sink);
  int exitcode = qh_new_qhull(qh, 3, np, &pts[0][0], False, cmd, NULL, sink);
  if (exitcode) {
    rc = -1;
  } else if (qh->num_vertices > TERRA_STONE_MAX_VERTS || qh->num_facets > TERRA_STONE_MAX_FACES) {
    rc = 1;
  } else {
    vertexT *vertex;
    facetT *facet;
    for (int i = 0; i < np; i++) map[i] = -1;
    s->nv = 0;
    FORALLvertices {
      int id = qh_pointid(qh, vertex->point);
      if (id < 0 || id >= np || s->nv >= TERRA_STONE_MAX_VERTS) {
        rc = -1;
        break;
      }
      map[id] = s->nv;
      for (int k = 0; k < 3; k++) s->v[s->nv][k] = pts[id][k];
      s->nv++;
    }
    s->nf = 0;
    FORALLfacets {
      if (rc) break;
      if (s->nf >= TERRA_STONE_MAX_FACES) {
        rc = 1;
        break;
      }
      if (qh_setsize(qh, facet->vertices) != 3 || !facet->normal) {
        rc = -1;
        break;
      }
      int idx[3], i = 0;
      vertexT **vertexp;
      FOREACHvertex_(facet->vertices) {
        int id = qh_pointid(qh, vertex->point);
        idx[i++] = id >= 0 && id < np ? map[id] : -1;
      }
      if (idx[0] < 0 || idx[1] < 0 || idx[2] < 0) {
        rc = -1;
        break;
      }
      double *n = s->plane[s->nf];
      double len = sqrt(facet->normal[0] * facet->normal[0] +
                        facet->normal[1] * facet->normal[1] + facet->normal[2] * facet->normal[2]);
      if (!(len > 0)) {
        rc = -1;
        break;
      }
      for (int k = 0; k < 3; k++) n[k] = facet->normal[k] / len;
      /* counter-clockwise seen from outside: (b - a) x (c - a) along the outward normal */
      double e1[3], e2[3], c[3];
      terra_stone_sub(s->v[idx[1]], s->v[idx[0]], e1);
      terra_stone_sub(s->v[idx[2]], s->v[idx[0]], e2);
      terra_stone_cross(e1, e2, c);
      if (terra_stone_dot(c, n) < 0) {
        int t = idx[1];
        idx[1] = idx[2];
        idx[2] = t;
      }
      unsigned *p = &s->poly[4 * s->nf];
      p[0] = 3;
      for (int k = 0; k < 3; k++) p[1 + k] = (unsigned)idx[k];
      s->nf++;
    }
  }
  int curlong, totlong;
  qh_freeqhull(qh, !qh_ALL);
  qh_memfreeshort(qh, &curlong, &totlong);
  if (rc) return rc;
  if (s->nv < 4 || s->nf < 4) return -1;

  /* volume and centroid from tetrahedra on an inner point (the mean of the vertices) */
  double o[3] = {0, 0, 0}, cen[3] = {0, 0, 0}, vol = 0;
  for (int i = 0; i < s->nv; i++)
    for (int k = 0; k < 3; k++) o[k] += s->v[i][k] / s->nv;
  for (int f = 0; f < s->nf; f++) {
    const unsigned *p = &s->poly[4 * f];
    double a[3], b[3], c[3], bc[3];
    terra_stone_sub(s->v[p[1]], o, a);
    terra_stone_sub(s->v[p[2]], o, b);
    terra_stone_sub(s->v[p[3]], o, c);
    terra_stone_cross(b, c, bc);
    double v6 = terra_stone_dot(a, bc) / 6;
    vol += v6;
    for (int k = 0; k < 3; k++) cen[k] += v6 * (a[k] + b[k] + c[k]) / 4;
  }
  if (!(vol > 0)) return -1;
  for (int k = 0; k < 3; k++) cen[k] = o[k] + cen[k] / vol;
  for (int i = 0; i < s->nv; i++)
    for (int k = 0; k < 3; k++) s->v[i][k] -= cen[k];
  s->volume_m3 = vol;
  /* offsets as support values, so every vertex satisfies n . v <= d exactly as computed */
  for (int f = 0; f < s->nf; f++) {
    double *pl = s->plane[f], d = -INFINITY;
    for (int i = 0; i < s->nv; i++) {
      double t = terra_stone_dot(pl, s->v[i]);
      if (t > d) d = t;
    }
    if (!(d > 0)) return -1;
    pl[3] = d;
  }
  return 0;
}

/* one stone's shape: diameter, points, hull. returns 0, or -1 when no hull could be made */
static int terra_stone_shape(const TerraStoneSpec *spec, TerraRng *r, FILE *sink, TerraStone *s) {
  double pts[TERRA_STONE_MAX_POINTS][3];
  memset(s, 0, sizeof *s);
  double d = terra_stone_diameter(r, spec->d_min_m, spec->d_max_m, spec->exponent);
  int np = TERRA_STONE_MIN_POINTS +
           (int)(terra_rng_uniform(r) * (TERRA_STONE_MAX_POINTS - TERRA_STONE_MIN_POINTS + 1));
  if (np > TERRA_STONE_MAX_POINTS) np = TERRA_STONE_MAX_POINTS;
  double aspect = 1 + 0.3 * spec->irregularity * terra_rng_uniform(r);
  double ax = d / 2, ay = ax / aspect, az = spec->flatness * d / 2;
  double th = 2 * M_PI * terra_rng_uniform(r), ct = cos(th), st = sin(th);
  for (int i = 0; i < np; i++) {
    double u[3], len;
    do {
      for (int k = 0; k < 3; k++) u[k] = terra_rng_normal(r);
      len = sqrt(terra_stone_dot(u, u));
    } while (!(len > 1e-9));
    double f = (1 + spec->irregularity * 0.3 * (2 * terra_rng_uniform(r) - 1)) / len;
    double x = ax * u[0] * f, y = ay * u[1] * f;
    pts[i][0] = ct * x - st * y;
    pts[i][1] = st * x + ct * y;
    pts[i][2] = az * u[2] * f;
  }
  /* the hull of <= 40 points fits (<= 40 vertices, <= 76 triangles); should it not, fewer
   * points, the same draws */
  for (int m = np; m >= 4; m -= 4) {
    int rc = terra_stone_hull(s, pts, m, sink);
    if (rc == 0) {
      s->size_m = d;
      return 0;
    }
    if (rc < 0) return -1;
  }
  return -1;
}

static double terra_stone_radius(const TerraStone *s) {
  double r2 = 0;
  for (int i = 0; i < s->nv; i++) {
    double t = s->v[i][0] * s->v[i][0] + s->v[i][1] * s->v[i][1];
    if (t > r2) r2 = t;
  }
  return sqrt(r2);
}

/* the order of placement: largest bounding circle first (random sequential addition packs
 * far denser that way), ties by volume, then by size */
static int terra_stone_cmp(const void *pa, const void *pb) {
  const TerraStone *a = pa, *b = pb;
  double ra = terra_stone_radius(a), rb = terra_stone_radius(b);
  if (ra != rb) return ra > rb ? -1 : 1;
  if (a->volume_m3 != b->volume_m3) return a->volume_m3 > b->volume_m3 ? -1 : 1;
  if (a->size_m != b->size_m) return a->size_m > b->size_m ? -1 : 1;
  return 0;
}

static int terra_stones_check(const TerraStoneSpec *s, char *err, size_t err_size) {
#define TERRA_STONES_BAD(...)            \
  do {                                   \
    snprintf(err, err_size, __VA_ARGS__); \
    return -1;                           \
  } while (0)
  if (s->count < 0) TERRA_STONES_BAD("stones: count %d: expected 0 or more", s->count);
  if (!(s->density_per_m2 >= 0 && isfinite(s->density_per_m2)))
    TERRA_STONES_BAD("stones: density_per_m2 %g: expected 0 or more", s->density_per_m2);
  if (!(s->d_min_m > 0 && isfinite(s->d_min_m)))
    TERRA_STONES_BAD("stones: d_min_m %g m: expected more than 0", s->d_min_m);
  if (!(s->d_max_m >= s->d_min_m && isfinite(s->d_max_m)))
    TERRA_STONES_BAD("stones: d_max_m %g m: expected at least d_min_m (%g m)", s->d_max_m,
                     s->d_min_m);
  if (!(s->exponent > 0 && isfinite(s->exponent)))
    TERRA_STONES_BAD("stones: exponent %g: expected more than 0", s->exponent);
  if (!(s->irregularity >= 0 && s->irregularity <= 1))
    TERRA_STONES_BAD("stones: irregularity %g: expected 0 to 1", s->irregularity);
  if (!(s->flatness > 0 && s->flatness <= 1))
    TERRA_STONES_BAD("stones: flatness %g: expected more than 0, up to 1", s->flatness);
  if (!(s->burial >= 0 && s->burial <= 0.9))
    TERRA_STONES_BAD("stones: burial %g: expected 0 to 0.9", s->burial);
  if (!(s->gap_m >= 0 && isfinite(s->gap_m)))
    TERRA_STONES_BAD("stones: gap_m %g m: expected 0 or more", s->gap_m);
  if (!(s->x_m[1] > s->x_m[0] && s->y_m[1] > s->y_m[0] && isfinite(s->x_m[0]) &&
        isfinite(s->x_m[1]) && isfinite(s->y_m[0]) && isfinite(s->y_m[1])))
    TERRA_STONES_BAD("stones: region x %g to %g m, y %g to %g m is empty: expected x_m[0] < "
                     "x_m[1] and y_m[0] < y_m[1]",
                     s->x_m[0], s->x_m[1], s->y_m[0], s->y_m[1]);
  const double *k = s->keep_out;
  if (!(k[0] <= k[1] && k[2] <= k[3]))
    TERRA_STONES_BAD("stones: keep_out x %g to %g m, y %g to %g m: expected x0 <= x1 and "
                     "y0 <= y1 (all 0: none)",
                     k[0], k[1], k[2], k[3]);
  return 0;
#undef TERRA_STONES_BAD
}

/* the placement grid: cells of at least the largest bounding diameter plus the gap, so that
 * overlapping circles are in neighbouring cells */
typedef struct TerraStoneGrid {
  double x0, y0, cell;
  long nx, ny;
  int *head, *next;
  const double *cx, *cy, *cr;
} TerraStoneGrid;

static long terra_stone_cell(const TerraStoneGrid *g, double x, double y, long *ix, long *iy) {
  long i = (long)floor((x - g->x0) / g->cell), j = (long)floor((y - g->y0) / g->cell);
  *ix = i < 0 ? 0 : i >= g->nx ? g->nx - 1 : i;
  *iy = j < 0 ? 0 : j >= g->ny ? g->ny - 1 : j;
  return *iy * g->nx + *ix;
}

static int terra_stone_free_at(const TerraStoneGrid *g, double x, double y, double r, double gap) {
  long ix, iy;
  terra_stone_cell(g, x, y, &ix, &iy);
  for (long j = iy - 1; j <= iy + 1; j++) {
    if (j < 0 || j >= g->ny) continue;
    for (long i = ix - 1; i <= ix + 1; i++) {
      if (i < 0 || i >= g->nx) continue;
      for (int q = g->head[j * g->nx + i]; q >= 0; q = g->next[q]) {
        double dx = x - g->cx[q], dy = y - g->cy[q], m = r + g->cr[q] + gap;
        if (dx * dx + dy * dy < m * m) return 0;
      }
    }
  }
  return 1;
}

/* does the circle (x, y, r) reach into the rectangle k (x0, x1, y0, y1)? */
static int terra_stone_in_rect(const double k[4], double x, double y, double r) {
  double dx = x < k[0] ? k[0] - x : x > k[1] ? x - k[1] : 0;
  double dy = y < k[2] ? k[2] - y : y > k[3] ? y - k[3] : 0;
  return dx * dx + dy * dy < r * r;
}

int terra_stones_generate(const TerraStoneSpec *spec, const TerraHeightfield *hf,
                          const TerraGround *base, TerraStone *out, int max, int *n,
                          char *err, size_t err_size) {
  if (n) *n = 0;
  if (!spec || !n || (max > 0 && !out)) {
    snprintf(err, err_size, "stones: no spec, output or count given");
    return -1;
  }
  if (terra_stones_check(spec, err, err_size)) return -1;
  double w = spec->x_m[1] - spec->x_m[0], h = spec->y_m[1] - spec->y_m[0], area = w * h;
  double want = spec->count > 0 ? spec->count : floor(spec->density_per_m2 * area + 0.5);
  if (want > (max > 0 ? max : 0)) {
    snprintf(err, err_size, "stones: %.0f stones asked for (%s): more than the %d there is room "
             "for", want, spec->count > 0 ? "count" : "density_per_m2 x region area",
             max > 0 ? max : 0);
    return -1;
  }
  int count = (int)want;
  if (count == 0) return 0;
  TerraGround flat = terra_ground_default();
  if (!base) base = &flat;

  FILE *sink = fopen("/dev/null", "w");
  if (!sink) sink = tmpfile();
  if (!sink) {
    snprintf(err, err_size, "stones: cannot open /dev/null for qhull's messages");
    return -1;
  }
  TerraRng rng;
  terra_rng_seed(&rng, spec->seed);
  for (int i = 0; i < count; i++) {
    if (terra_stone_shape(spec, &rng, sink, &out[i])) {
      fclose(sink);
      snprintf(err, err_size, "stones: qhull could not make the hull of stone %d", i);
      return -1;
    }
  }
  fclose(sink);
  qsort(out, (size_t)count, sizeof *out, terra_stone_cmp);

  double *buf = malloc(3 * (size_t)count * sizeof *buf);
  int *next = malloc((size_t)count * sizeof *next);
  double rmax = terra_stone_radius(&out[0]);
  TerraStoneGrid g = {.x0 = spec->x_m[0], .y0 = spec->y_m[0]};
  g.cell = 2 * rmax + spec->gap_m;
  if (g.cell < 1e-9) g.cell = 1e-9;
  /* few enough cells: at most 2^20, and no more than four per stone */
  double cap = fmin((double)TERRA_STONE_MAX_CELLS, 4.0 * count + 16);
  while (ceil(w / g.cell) * ceil(h / g.cell) > cap) g.cell *= 1.5;
  g.nx = (long)ceil(w / g.cell);
  g.ny = (long)ceil(h / g.cell);
  if (g.nx < 1) g.nx = 1;
  if (g.ny < 1) g.ny = 1;
  g.head = malloc((size_t)(g.nx * g.ny) * sizeof *g.head);
  if (!buf || !next || !g.head) {
    free(buf);
    free(next);
    free(g.head);
    snprintf(err, err_size, "stones: out of memory for %d stones", count);
    return -1;
  }
  for (long c = 0; c < g.nx * g.ny; c++) g.head[c] = -1;
  double *cx = buf, *cy = buf + count, *cr = buf + 2 * count;
  g.cx = cx;
  g.cy = cy;
  g.cr = cr;
  g.next = next;
  const double *k = spec->keep_out;
  int keep = k[0] != 0 || k[1] != 0 || k[2] != 0 || k[3] != 0;
  double covered = 0;
  int placed = 0;
  for (; placed < count; placed++) {
    TerraStone *s = &out[placed];
    double r = terra_stone_radius(s), x = 0, y = 0;
    int ok = 0;
    for (int a = 0; a < TERRA_STONE_ATTEMPTS && !ok; a++) {
      x = spec->x_m[0] + w * terra_rng_uniform(&rng);
      y = spec->y_m[0] + h * terra_rng_uniform(&rng);
      ok = !(keep && terra_stone_in_rect(k, x, y, r)) &&
           terra_stone_free_at(&g, x, y, r, spec->gap_m);
    }
    if (!ok) break;
    long ix, iy, c = terra_stone_cell(&g, x, y, &ix, &iy);
    cx[placed] = x;
    cy[placed] = y;
    cr[placed] = r;
    next[placed] = g.head[c];
    g.head[c] = placed;
    covered += M_PI * r * r;
    /* seated: the lowest vertex burial x (hull height) below the ground under the centre */
    double zlo = INFINITY, zhi = -INFINITY;
    for (int i = 0; i < s->nv; i++) {
      if (s->v[i][2] < zlo) zlo = s->v[i][2];
      if (s->v[i][2] > zhi) zhi = s->v[i][2];
    }
    double ground = hf ? terra_hf_height(hf, x, y) : terra_ground_height(base, x, y);
    double hh = zhi - zlo;
    s->pos[0] = x;
    s->pos[1] = y;
    s->pos[2] = ground - spec->burial * hh - zlo;
    s->height_m = s->pos[2] + zhi - ground;
  }
  free(buf);
  free(next);
  free(g.head);
  *n = placed;
  if (placed < count) {
    snprintf(err, err_size, "stones: placed %d of %d: the region is too full (density %.3g per "
             "m^2, bounding circles covering %.0f%% of the %.3g m^2 region, %d attempts for "
             "stone %d)",
             placed, count, count / area, 100 * covered / area, area, TERRA_STONE_ATTEMPTS,
             placed + 1);
    return -1;
  }
  return 0;
}

double terra_stones_top(const TerraStone *s, int n, double x, double y) {
  double best = -INFINITY;
  for (int i = 0; i < n; i++) {
    const TerraStone *t = &s[i];
    double dx = x - t->pos[0], dy = y - t->pos[1];
    /* the vertical line through (x, y) inside every plane: n . (dx, dy, z) <= d */
    double lo = -INFINITY, hi = INFINITY, tol = 1e-12 * (1 + t->size_m);
    int in = 1;
    for (int f = 0; f < t->nf && in; f++) {
      const double *p = t->plane[f];
      double rest = p[3] - p[0] * dx - p[1] * dy; /* nz z <= rest */
      if (p[2] > 1e-9) {
        hi = fmin(hi, rest / p[2]);
      } else if (p[2] < -1e-9) {
        lo = fmax(lo, rest / p[2]);
      } else if (rest < -tol) {
        in = 0; /* beside a (near) vertical face */
      }
    }
    /* the line only touching the hull (at a vertex or an edge) counts, within rounding */
    if (!in || !isfinite(hi) || hi < lo - 1e-9 * (1 + t->size_m)) continue;
    best = fmax(best, t->pos[2] + hi);
  }
  return best;
}
