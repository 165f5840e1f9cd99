/* stones.h - stone fields: each stone the convex hull of random points around an ellipsoid,
 * placed without overlaps, partly buried. Deterministic in the seed. */
#ifndef ROVERLAB_TERRA_STONES_H
#define ROVERLAB_TERRA_STONES_H
#include <stddef.h>
#include <stdint.h>

#include "heightfield.h"

#define TERRA_STONE_MAX_VERTS 48
#define TERRA_STONE_MAX_FACES 96

/* one stone, ready for a convex collision shape (ODE's dCreateConvex format) */
typedef struct TerraStone {
  double pos[3];         /* reference point (centroid of the hull), world [m] */
  int nv;
  double v[TERRA_STONE_MAX_VERTS][3];      /* hull vertices, relative to pos [m] */
  int nf;
  double plane[TERRA_STONE_MAX_FACES][4];  /* face planes, relative to pos: unit outward
                                              normal n and offset d with n . x = d, d > 0 */
  unsigned poly[TERRA_STONE_MAX_FACES * 4]; /* faces as (count, i0, i1, ...), triangles:
                                              3, a, b, c per face, counter-clockwise seen
                                              from outside */
  double size_m;         /* nominal diameter drawn for it */
  double height_m;       /* top of the hull above the ground under its centre */
  double volume_m3;
} TerraStone;

typedef struct TerraStoneSpec {
  int count;               /* stones wanted; 0: from density */
  double density_per_m2;   /* stones per square metre of the region, when count is 0 */
  double d_min_m, d_max_m; /* diameters: a truncated power law between these */
  double exponent;         /* cumulative number N(>D) ~ D^-exponent (> 0; 2.5 for Mars
                              rock fields, Golombek & Rapp 1997); larger: more small stones */
  double irregularity;     /* 0: near-ellipsoidal, 1: very angular (radius noise amplitude) */
  double flatness;         /* vertical axis / horizontal axes, (0, 1] */
  double burial;           /* share of the height below the ground, [0, 0.9] */
  double x_m[2], y_m[2];   /* region [m] */
  double keep_out[4];      /* x0, x1, y0, y1 of a rectangle kept free (the rover's start);
                              all 0: none */
  double gap_m;            /* least clearance between two stones' bounding circles */
  uint64_t seed;
} TerraStoneSpec;

/* fills out[0..*n) with the stones of spec, sitting on the ground heights of hf (or on the
 * analytic ground when hf is NULL, using base). returns 0, or -1 with err when the spec is
 * bad (negative or inverted sizes, burial out of range, region empty) or the stones do not
 * fit ("placed K of N stones: the region is too full"). max is the capacity of out. */
int terra_stones_generate(const TerraStoneSpec *spec, const TerraHeightfield *hf,
                          const TerraGround *base, TerraStone *out, int max, int *n,
                          char *err, size_t err_size);

/* the height of the highest stone surface at (x, y), or -INFINITY where no stone covers it
 * (for tests and for telling contact states apart) */
double terra_stones_top(const TerraStone *s, int n, double x, double y);

#endif
