/* test_stones.c - stone fields (terra/stones.c).
 *   test_stones geometry: every hull closed, convex, counter-clockwise from outside, planes
 *     holding all vertices, volume and centroid consistent; terra_stones_top against the
 *     triangles; the diameters' power law.
 *   test_stones field: counts from density, no overlaps, keep_out kept free, determinism in
 *     the seed, burial on analytic and grid ground, full regions and bad specs refused,
 *     the time to make 200 stones. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ensure.h"
#include "heightfield.h"
#include "stones.h"

static TerraStoneSpec base_spec(void) {
  TerraStoneSpec s;
  memset(&s, 0, sizeof s);
  s.density_per_m2 = 0.5;
  s.d_min_m = 0.05;
  s.d_max_m = 0.4;
  s.exponent = 2.5;
  s.irregularity = 0.5;
  s.flatness = 0.6;
  s.burial = 0.3;
  s.x_m[0] = -5;
  s.x_m[1] = 5;
  s.y_m[0] = -4;
  s.y_m[1] = 4;
  s.gap_m = 0.02;
  s.seed = 42;
  return s;
}

static double dot3(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3(const double a[3], const double b[3], double c[3]) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

static double radius_of(const TerraStone *s) {
  double r = 0;
  for (int i = 0; i < s->nv; i++) r = fmax(r, hypot(s->v[i][0], s->v[i][1]));
  return r;
}

static double zmin_of(const TerraStone *s) {
  double z = INFINITY;
  for (int i = 0; i < s->nv; i++) z = fmin(z, s->v[i][2]);
  return z;
}

static double zmax_of(const TerraStone *s) {
  double z = -INFINITY;
  for (int i = 0; i < s->nv; i++) z = fmax(z, s->v[i][2]);
  return z;
}

/* all the geometric invariants of one hull; returns the failures found */
static int check_hull(const TerraStone *s) {
  int bad = 0;
  double scale = s->size_m;
  if (!(s->nv >= 4 && s->nv <= TERRA_STONE_MAX_VERTS && s->nf >= 4 &&
        s->nf <= TERRA_STONE_MAX_FACES))
    return 1;
  /* a closed triangulated surface of genus 0: F = 2V - 4 */
  bad += s->nf != 2 * s->nv - 4;
  /* every directed edge once, and its reverse once: closed and consistently oriented */
  int edge[TERRA_STONE_MAX_VERTS][TERRA_STONE_MAX_VERTS];
  memset(edge, 0, sizeof edge);
  double vol_planes = 0, vol_tets = 0, cen[3] = {0, 0, 0};
  for (int f = 0; f < s->nf; f++) {
    const unsigned *p = &s->poly[4 * f];
    const double *pl = s->plane[f];
    if (p[0] != 3 || p[1] >= (unsigned)s->nv || p[2] >= (unsigned)s->nv ||
        p[3] >= (unsigned)s->nv)
      return bad + 1;
    for (int k = 0; k < 3; k++) edge[p[1 + k]][p[1 + (k + 1) % 3]]++;
    bad += fabs(dot3(pl, pl) - 1) > 1e-12;
    bad += !(pl[3] > 0);
    /* the face's vertices on its plane, every vertex inside it */
    for (int k = 0; k < 3; k++) bad += fabs(dot3(pl, s->v[p[1 + k]]) - pl[3]) > 1e-9 * scale;
    for (int i = 0; i < s->nv; i++) bad += dot3(pl, s->v[i]) > pl[3] + 1e-9;
    /* counter-clockwise from outside: (b - a) x (c - a) along n */
    double e1[3], e2[3], c[3];
    for (int k = 0; k < 3; k++) {
      e1[k] = s->v[p[2]][k] - s->v[p[1]][k];
      e2[k] = s->v[p[3]][k] - s->v[p[1]][k];
    }
    cross3(e1, e2, c);
    double area2 = sqrt(dot3(c, c));
    bad += dot3(c, pl) < -1e-15 * scale * scale;
    /* the face area times the normal equals the cross product (the plane is the face's) */
    if (area2 > 1e-6 * scale * scale) bad += dot3(c, pl) < area2 * (1 - 1e-6);
    /* divergence theorem: V = 1/3 sum d_f A_f */
    vol_planes += pl[3] * area2 / 6;
    double bc[3];
    cross3(s->v[p[2]], s->v[p[3]], bc);
    double v6 = dot3(s->v[p[1]], bc) / 6;
    vol_tets += v6;
    for (int k = 0; k < 3; k++) cen[k] += v6 * (s->v[p[1]][k] + s->v[p[2]][k] + s->v[p[3]][k]) / 4;
  }
  for (int i = 0; i < s->nv; i++)
    for (int j = 0; j < s->nv; j++)
      if (edge[i][j] > 1 || edge[i][j] != edge[j][i]) bad++;
  double tol = 1e-9 * s->volume_m3;
  bad += fabs(vol_planes - s->volume_m3) > tol;
  bad += fabs(vol_tets - s->volume_m3) > tol;
  /* pos is the volume centroid: the first moment about it vanishes */
  for (int k = 0; k < 3; k++) bad += fabs(cen[k] / s->volume_m3) > 1e-9 * scale;
  if (bad) fprintf(stderr, "hull: nv %d nf %d: %d failures\n", s->nv, s->nf, bad);
  return bad;
}

/* the top of stone s over (x, y) straight from its triangles (barycentric coordinates in
 * the horizontal projection of each triangle) */
static double top_by_triangles(const TerraStone *s, double x, double y) {
  double best = -INFINITY;
  for (int f = 0; f < s->nf; f++) {
    const unsigned *p = &s->poly[4 * f];
    double P[3][3];
    for (int k = 0; k < 3; k++)
      for (int j = 0; j < 3; j++) P[k][j] = s->v[p[1 + k]][j] + s->pos[j];
    /* barycentric coordinates of (x, y) in the triangle's projection */
    double d =
        (P[1][0] - P[0][0]) * (P[2][1] - P[0][1]) - (P[2][0] - P[0][0]) * (P[1][1] - P[0][1]);
    if (fabs(d) < 1e-18) continue;
    double l1 = ((x - P[0][0]) * (P[2][1] - P[0][1]) - (P[2][0] - P[0][0]) * (y - P[0][1])) / d;
    double l2 = ((P[1][0] - P[0][0]) * (y - P[0][1]) - (x - P[0][0]) * (P[1][1] - P[0][1])) / d;
    double l0 = 1 - l1 - l2;
    if (l0 < -1e-12 || l1 < -1e-12 || l2 < -1e-12) continue;
    best = fmax(best, l0 * P[0][2] + l1 * P[1][2] + l2 * P[2][2]);
  }
  return best;
}

/* the analytic CDF of the truncated power law */
static double powerlaw_cdf(double d, double d0, double d1, double a) {
  return (pow(d0, -a) - pow(d, -a)) / (pow(d0, -a) - pow(d1, -a));
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

static void test_geometry(void) {
  char err[256];
  int n = 0;
  /* shapes over the whole range of the parameters */
  const double irr[] = {0, 0.5, 1}, flat[] = {0.1, 0.6, 1};
  int checked = 0, faces_max = 0, verts_max = 0;
  double ratio_min = INFINITY, ratio_max = 0, ratio0_min = INFINITY;
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) {
      TerraStoneSpec sp = base_spec();
      sp.count = 60;
      sp.irregularity = irr[a];
      sp.flatness = flat[b];
      sp.x_m[0] = -20;
      sp.x_m[1] = 20;
      sp.seed = 100 + 3 * a + b;
      TerraStone *st = malloc(60 * sizeof *st);
      ENSURE(terra_stones_generate(&sp, NULL, NULL, st, 60, &n, err, sizeof err) == 0);
      ENSURE(n == 60);
      for (int i = 0; i < n; i++) {
        ENSURE(check_hull(&st[i]) == 0);
        checked++;
        faces_max = st[i].nf > faces_max ? st[i].nf : faces_max;
        verts_max = st[i].nv > verts_max ? st[i].nv : verts_max;
        const TerraStone *s = &st[i];
        ENSURE(s->size_m >= sp.d_min_m && s->size_m <= sp.d_max_m);
        /* within the noisy ellipsoid: |x| <= D/2 (1 + 0.3 irr) about the points' centre; the
         * centroid is inside, so the horizontal radius is under a diameter */
        double hmax = s->size_m / 2 * (1 + 0.3 * sp.irregularity);
        ENSURE(radius_of(s) <= 2 * hmax);
        ENSURE(zmax_of(s) - zmin_of(s) <= 2 * hmax * sp.flatness + 1e-12);
        /* the volume against the ellipsoid's (a / aspect, c) with the radius noise */
        double ell = 4.0 / 3 * M_PI * pow(s->size_m / 2, 3) * sp.flatness;
        double ratio = s->volume_m3 / ell;
        ratio_min = fmin(ratio_min, ratio);
        ratio_max = fmax(ratio_max, ratio);
        if (irr[a] == 0) {
          /* inscribed in the ellipsoid: at most its volume; 20 to 40 points on the surface
           * hold a good share of it */
          ENSURE(ratio <= 1 + 1e-12);
          ENSURE(ratio > 0.35);
          ratio0_min = fmin(ratio0_min, ratio);
        }
        double hh = zmax_of(s) - zmin_of(s);
        ENSURE_NEAR(s->height_m, (1 - sp.burial) * hh, 1e-12);

        /* terra_stones_top against the triangles: at the centre, at a vertex (upper
         * vertex), inside at random offsets, and beside the stone */
        double pts[5][2] = {{s->pos[0], s->pos[1]}};
        int top = 0;
        for (int v = 1; v < s->nv; v++)
          if (s->v[v][2] > s->v[top][2]) top = v;
        pts[1][0] = s->pos[0] + 0.999 * s->v[top][0];
        pts[1][1] = s->pos[1] + 0.999 * s->v[top][1];
        for (int k = 2; k < 5; k++) {
          const double *v = s->v[(i * 7 + k * 5) % s->nv];
          pts[k][0] = s->pos[0] + 0.5 * v[0];
          pts[k][1] = s->pos[1] + 0.5 * v[1];
        }
        for (int k = 0; k < 5; k++) {
          double t = terra_stones_top(s, 1, pts[k][0], pts[k][1]);
          double u = top_by_triangles(s, pts[k][0], pts[k][1]);
          ENSURE(isfinite(t));
          ENSURE_NEAR(t, u, 1e-9);
        }
        ENSURE_NEAR(terra_stones_top(s, 1, s->pos[0] + s->v[top][0], s->pos[1] + s->v[top][1]),
                    s->pos[2] + s->v[top][2], 1e-9);
        double r = radius_of(s);
        ENSURE(terra_stones_top(s, 1, s->pos[0] + 1.01 * r, s->pos[1]) == -INFINITY);
        ENSURE(terra_stones_top(s, 1, s->pos[0], s->pos[1] - 1.01 * r) == -INFINITY);
        /* over the whole field: the highest of the stones there */
        ENSURE(terra_stones_top(st, n, s->pos[0], s->pos[1]) >= s->pos[2]);
      }
      free(st);
    }
  printf("geometry: %d hulls checked, up to %d vertices and %d faces, volume / ellipsoid %.3f "
         "to %.3f (%.3f at irregularity 0)\n", checked, verts_max, faces_max, ratio_min, ratio_max,
         ratio0_min);
  ENSURE(terra_stones_top(NULL, 0, 0, 0) == -INFINITY);

  /* the diameters: N = 4000 draws from N(>D) ~ D^-2.5 on [0.05, 0.4]. The count above a
   * diameter D is binomial (N, p = 1 - F(D)), so its share has sd sqrt(p (1 - p) / N); it is
   * held within 4 sd of the analytic p (a false alarm once in 16000 seeds) at the middle of
   * the range, 0.225 m (p = 0.0179, sd 0.0021), and at its geometric middle, 0.141 m
   * (p = 0.069, sd 0.0040). The test tells a wrong law apart: exponents 2 and 3 put p at
   * 0.111 and 0.042 at 0.141 m, more than 6 sd away (checked below), a uniform draw at 0.74.
   * And the whole distribution: Kolmogorov-Smirnov D_N < 1.63 / sqrt(N) (the 1% level). */
  enum { NS = 4000 };
  TerraStoneSpec sp = base_spec();
  sp.count = NS;
  sp.x_m[0] = -60;
  sp.x_m[1] = 60;
  sp.y_m[0] = -60;
  sp.y_m[1] = 60;
  sp.seed = 7;
  TerraStone *st = malloc(NS * sizeof *st);
  ENSURE(terra_stones_generate(&sp, NULL, NULL, st, NS, &n, err, sizeof err) == 0);
  ENSURE(n == NS);
  double *d = malloc(NS * sizeof *d);
  const double at[2] = {0.5 * (sp.d_min_m + sp.d_max_m), sqrt(sp.d_min_m * sp.d_max_m)};
  for (int i = 0; i < NS; i++) d[i] = st[i].size_m;
  for (int k = 0; k < 2; k++) {
    int above = 0;
    for (int i = 0; i < NS; i++) above += d[i] > at[k];
    double p = 1 - powerlaw_cdf(at[k], sp.d_min_m, sp.d_max_m, sp.exponent);
    double sd = sqrt(p * (1 - p) / NS), share = (double)above / NS;
    double p2 = 1 - powerlaw_cdf(at[k], sp.d_min_m, sp.d_max_m, 2);
    double p3 = 1 - powerlaw_cdf(at[k], sp.d_min_m, sp.d_max_m, 3);
    printf("diameters: %d stones, share above %.3f m %.4f: power law 2.5 %.4f +- %.4f "
           "(%+.1f sd); exponent 2 %.4f (%+.1f sd), 3 %.4f (%+.1f sd)\n",
           NS, at[k], share, p, sd, (share - p) / sd, p2, (share - p2) / sd, p3,
           (share - p3) / sd);
    ENSURE(fabs(share - p) < 4 * sd);
    if (k == 1) ENSURE(fabs(share - p2) > 6 * sd && fabs(share - p3) > 6 * sd);
  }
  qsort(d, NS, sizeof *d, cmp_double);
  double ks = 0;
  for (int i = 0; i < NS; i++) {
    double F = powerlaw_cdf(d[i], sp.d_min_m, sp.d_max_m, sp.exponent);
    ks = fmax(ks, fmax(fabs(F - (double)i / NS), fabs(F - (double)(i + 1) / NS)));
  }
  double median_want = pow(0.5 * (pow(sp.d_min_m, -sp.exponent) + pow(sp.d_max_m, -sp.exponent)),
                           -1 / sp.exponent);
  printf("diameters: median %.4f m (law %.4f m), KS D = %.4f (1%% limit %.4f)\n", d[NS / 2],
         median_want, ks, 1.63 / sqrt(NS));
  ENSURE(ks < 1.63 / sqrt(NS));
  ENSURE(d[0] >= sp.d_min_m && d[NS - 1] <= sp.d_max_m);
  /* equal bounds: every stone that size */
  sp.count = 10;
  sp.d_max_m = sp.d_min_m;
  ENSURE(terra_stones_generate(&sp, NULL, NULL, st, NS, &n, err, sizeof err) == 0);
  for (int i = 0; i < n; i++) ENSURE(st[i].size_m == sp.d_min_m);
  free(d);
  free(st);
}

static int same_stones(const TerraStone *a, const TerraStone *b, int n) {
  for (int i = 0; i < n; i++) {
    if (a[i].nv != b[i].nv || a[i].nf != b[i].nf || a[i].size_m != b[i].size_m ||
        a[i].height_m != b[i].height_m || a[i].volume_m3 != b[i].volume_m3)
      return 0;
    if (memcmp(a[i].pos, b[i].pos, sizeof a[i].pos) ||
        memcmp(a[i].v, b[i].v, (size_t)a[i].nv * sizeof a[i].v[0]) ||
        memcmp(a[i].plane, b[i].plane, (size_t)a[i].nf * sizeof a[i].plane[0]) ||
        memcmp(a[i].poly, b[i].poly, (size_t)a[i].nf * 4 * sizeof a[i].poly[0]))
      return 0;
  }
  return 1;
}

static void expect_error(const TerraStoneSpec *sp, int max, const char *want) {
  char err[256] = "";
  int n = -1;
  TerraStone st[4];
  int rc = terra_stones_generate(sp, NULL, NULL, st, max < 4 ? max : 4, &n, err, sizeof err);
  int ok = rc == -1 && strstr(err, want) != NULL;
  printf("  refused (%s): %s\n", want, err);
  if (!ok) fprintf(stderr, "expected an error with \"%s\", got rc %d: \"%s\"\n", want, rc, err);
  ENSURE(ok);
}

static double now_ms(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

static void test_field(void) {
  char err[256];
  enum { MAXS = 1000 };
  TerraStone *a = malloc(MAXS * sizeof *a), *b = malloc(MAXS * sizeof *b);
  int na = 0, nb = 0;

  /* a field of 0.5 stones per m^2 over 10 x 8 m with the rover's start kept free */
  TerraStoneSpec sp = base_spec();
  sp.keep_out[0] = -1;
  sp.keep_out[1] = 1;
  sp.keep_out[2] = -0.8;
  sp.keep_out[3] = 0.8;
  TerraGround slope = {.type = TERRA_GROUND_SLOPE, .slope_rad = 0.2};
  ENSURE(terra_stones_generate(&sp, NULL, &slope, a, MAXS, &na, err, sizeof err) == 0);
  ENSURE(na == 40);
  double gap_min = INFINITY, cover = 0;
  for (int i = 0; i < na; i++) {
    const TerraStone *s = &a[i];
    double ri = radius_of(s);
    cover += M_PI * ri * ri;
    ENSURE(s->pos[0] >= sp.x_m[0] && s->pos[0] <= sp.x_m[1]);
    ENSURE(s->pos[1] >= sp.y_m[0] && s->pos[1] <= sp.y_m[1]);
    /* the circle clear of keep_out */
    double dx = fmax(0, fmax(sp.keep_out[0] - s->pos[0], s->pos[0] - sp.keep_out[1]));
    double dy = fmax(0, fmax(sp.keep_out[2] - s->pos[1], s->pos[1] - sp.keep_out[3]));
    ENSURE(hypot(dx, dy) >= ri);
    for (int j = 0; j < i; j++) {
      double c = hypot(s->pos[0] - a[j].pos[0], s->pos[1] - a[j].pos[1]) - ri - radius_of(&a[j]);
      gap_min = fmin(gap_min, c);
    }
    /* burial: the lowest vertex burial x (hull height) under the ground below the centre */
    double g = terra_ground_height(&slope, s->pos[0], s->pos[1]);
    double hh = zmax_of(s) - zmin_of(s);
    ENSURE_NEAR(s->pos[2] + zmin_of(s), g - sp.burial * hh, 1e-12);
    ENSURE_NEAR(s->height_m, s->pos[2] + zmax_of(s) - g, 1e-12);
  }
  printf("field: %d stones over %.0f m^2 (0.5 per m^2), bounding circles cover %.1f%%, "
         "least clearance %.4f m (gap %.3f m)\n", na, 80.0, 100 * cover / 80, gap_min, sp.gap_m);
  ENSURE(gap_min >= sp.gap_m - 1e-12);

  /* the same seed: the same stones; another seed: others */
  ENSURE(terra_stones_generate(&sp, NULL, &slope, b, MAXS, &nb, err, sizeof err) == 0);
  ENSURE(nb == na && same_stones(a, b, na));
  sp.seed = 43;
  ENSURE(terra_stones_generate(&sp, NULL, &slope, b, MAXS, &nb, err, sizeof err) == 0);
  ENSURE(nb == na && !same_stones(a, b, na));
  int moved = 0;
  for (int i = 0; i < na; i++) moved += a[i].pos[0] != b[i].pos[0] && a[i].size_m != b[i].size_m;
  ENSURE(moved == na);
  sp.seed = 42;

  /* on a grid ground with relief (a step inside it), hf NULL ignored base */
  TerraGround step = {.type = TERRA_GROUND_STEP, .step_x_m = 0.3, .step_height_m = 0.15};
  TerraHeightfield *hf = terra_hf_create(&step, 0, 0, 12, 10, 0.05, 0, err, sizeof err);
  ENSURE(hf != NULL);
  if (hf) {
    sp.burial = 0.7;
    ENSURE(terra_stones_generate(&sp, hf, NULL, b, MAXS, &nb, err, sizeof err) == 0);
    for (int i = 0; i < nb; i++) {
      const TerraStone *s = &b[i];
      double g = terra_hf_height(hf, s->pos[0], s->pos[1]);
      double hh = zmax_of(s) - zmin_of(s);
      ENSURE_NEAR(s->pos[2] + zmin_of(s), g - 0.7 * hh, 1e-12);
      ENSURE_NEAR(s->height_m, 0.3 * hh, 1e-12);
    }
    terra_hf_free(hf);
    sp.burial = 0.3;
  }

  /* count given: density ignored */
  sp.count = 7;
  sp.density_per_m2 = 100;
  ENSURE(terra_stones_generate(&sp, NULL, NULL, b, MAXS, &nb, err, sizeof err) == 0);
  ENSURE(nb == 7);
  /* none asked for */
  sp.count = 0;
  sp.density_per_m2 = 0;
  nb = -1;
  ENSURE(terra_stones_generate(&sp, NULL, NULL, b, MAXS, &nb, err, sizeof err) == 0);
  ENSURE(nb == 0);

  /* timing: 200 stones, shapes and placement */
  sp = base_spec();
  sp.count = 200;
  sp.x_m[0] = -10;
  sp.x_m[1] = 10;
  sp.y_m[0] = -10;
  sp.y_m[1] = 10;
  double best = INFINITY;
  for (int rep = 0; rep < 5; rep++) {
    double t0 = now_ms();
    ENSURE(terra_stones_generate(&sp, NULL, NULL, b, MAXS, &nb, err, sizeof err) == 0);
    best = fmin(best, now_ms() - t0);
  }
  ENSURE(nb == 200);
  printf("timing: 200 stones in %.2f ms (best of 5)\n", best);

  /* too full: 1000 stones of 0.2 to 0.4 m on 4 m^2 */
  sp = base_spec();
  sp.count = 1000;
  sp.d_min_m = 0.2;
  sp.x_m[0] = 0;
  sp.x_m[1] = 2;
  sp.y_m[0] = 0;
  sp.y_m[1] = 2;
  na = -1;
  ENSURE(terra_stones_generate(&sp, NULL, NULL, a, MAXS, &na, err, sizeof err) == -1);
  printf("  refused (too full): %s\n", err);
  ENSURE(strstr(err, "stones: placed ") && strstr(err, " of 1000: the region is too full"));
  ENSURE(na >= 0 && na < 1000);
  /* those it did place do not overlap */
  for (int i = 0; i < na; i++)
    for (int j = 0; j < i; j++)
      ENSURE(hypot(a[i].pos[0] - a[j].pos[0], a[i].pos[1] - a[j].pos[1]) >=
             radius_of(&a[i]) + radius_of(&a[j]) + sp.gap_m - 1e-12);

  /* bad specs */
  TerraStoneSpec bad = base_spec();
  bad.count = -3;
  expect_error(&bad, 4, "count -3");
  bad = base_spec();
  bad.density_per_m2 = -1;
  expect_error(&bad, 4, "density_per_m2 -1");
  bad = base_spec();
  bad.d_min_m = 0;
  expect_error(&bad, 4, "d_min_m 0");
  bad = base_spec();
  bad.d_max_m = 0.01;
  expect_error(&bad, 4, "d_max_m 0.01");
  bad = base_spec();
  bad.exponent = 0;
  expect_error(&bad, 4, "exponent 0");
  bad = base_spec();
  bad.irregularity = 1.5;
  expect_error(&bad, 4, "irregularity 1.5");
  bad = base_spec();
  bad.irregularity = -0.1;
  expect_error(&bad, 4, "irregularity -0.1");
  bad = base_spec();
  bad.flatness = 0;
  expect_error(&bad, 4, "flatness 0");
  bad = base_spec();
  bad.flatness = 1.2;
  expect_error(&bad, 4, "flatness 1.2");
  bad = base_spec();
  bad.burial = 0.95;
  expect_error(&bad, 4, "burial 0.95");
  bad = base_spec();
  bad.burial = -0.1;
  expect_error(&bad, 4, "burial -0.1");
  bad = base_spec();
  bad.x_m[1] = bad.x_m[0];
  expect_error(&bad, 4, "is empty");
  bad = base_spec();
  bad.y_m[0] = 5;
  expect_error(&bad, 4, "is empty");
  bad = base_spec();
  bad.gap_m = -0.1;
  expect_error(&bad, 4, "gap_m -0.1");
  bad = base_spec();
  bad.keep_out[0] = 1;
  expect_error(&bad, 4, "keep_out");
  bad = base_spec();
  bad.count = 5;
  expect_error(&bad, 4, "5 stones asked for (count): more than the 4");
  bad = base_spec();
  expect_error(&bad, 4, "40 stones asked for (density_per_m2 x region area): more than the 4");
  free(a);
  free(b);
}

int main(int argc, char **argv) {
  const char *which = argc > 1 ? argv[1] : "all";
  if (!strcmp(which, "geometry") || !strcmp(which, "all")) test_geometry();
  if (!strcmp(which, "field") || !strcmp(which, "all")) test_field();
  return ENSURE_DONE();
}
