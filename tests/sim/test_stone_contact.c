/* test_stone_contact.c - a wheel against a stone (stone_contact.c), against the geometry of a
 * box-shaped stone whose depths are known in closed form:
 *  1. resting on the top face, sunk by d: each edge's lowest point is d deep, normal +z (two
 *     contacts, as on the ground);
 *  2. the same wheel raised clear of it: no contact;
 *  3. the tread against a vertical face, d into it: each edge's point facing it is d deep,
 *     normal the face's;
 *  3b. a ridge across the tread's middle, clear of both edges: one contact at the middle;
 *  4. a corner poking d into the wheel's side face near the axis: one vertex contact, d deep,
 *     normal along the axis away from the corner (the case ODE's cylinder-convex collider
 *     reported 0.3 to 37 mm deep for under a millimetre);
 *  5. a cambered wheel (tilted 7 deg about the direction of travel) sunk d into the top face:
 *     its lower edge's lowest point is d deep (each circle's lowest point is a sample). */
#include <math.h>
#include <stdio.h>

#include "ensure.h"
#include "stone_contact.h"

/* a box stone: centre c, half sizes h [m] */
static TerraStone box(const double c[3], const double h[3]) {
  TerraStone s = {0};
  for (int i = 0; i < 3; i++) s.pos[i] = c[i];
  s.nf = 6;
  for (int i = 0; i < 3; i++)
    for (int sg = 0; sg < 2; sg++) {
      double *p = s.plane[2 * i + sg];
      p[0] = p[1] = p[2] = 0;
      p[i] = sg ? 1.0 : -1.0;
      p[3] = h[i];
    }
  s.nv = 8;
  for (int k = 0; k < 8; k++)
    for (int i = 0; i < 3; i++) s.v[k][i] = ((k >> i) & 1 ? 1.0 : -1.0) * h[i];
  return s;
}

static const SimStoneContact *find(const SimStoneContact *c, int n, int tag) {
  for (int k = 0; k < n; k++)
    if (c[k].tag == tag) return &c[k];
  return NULL;
}

int main(void) {
  const double r = 0.13, w = 0.12, d = 0.004, a[3] = {0, 1, 0}; /* axis along y */
  SimStoneContact sc[SIM_STONE_CONTACTS];
  /* a slab 0.1 m high, wide beyond the wheel */
  double bc[3] = {0, 0, 0.05}, bh[3] = {0.3, 0.3, 0.05};
  TerraStone slab = box(bc, bh);

  /* 1. on the top face, sunk by d */
  double c1[3] = {0.01, 0.02, 0.1 + r - d};
  int n = sim_stone_wheel_contacts(c1, a, r, w, &slab, sc);
  printf("on the top face, %.3f m sunk: %d contacts\n", d, n);
  ENSURE(n == 2 && find(sc, n, 0) && find(sc, n, 2));
  for (int k = 0; k < n; k++) {
    printf("  circle %d: depth %.6f m, normal (%.3f %.3f %.3f), at z %.6f m\n", sc[k].tag,
           sc[k].depth_m, sc[k].normal[0], sc[k].normal[1], sc[k].normal[2], sc[k].pos[2]);
    ENSURE_NEAR(sc[k].depth_m, d, 1e-12); /* the lowest point is a sample */
    ENSURE_NEAR(sc[k].normal[2], 1.0, 1e-12);
    ENSURE_NEAR(sc[k].pos[2], 0.1 - d, 1e-12);
  }

  /* 2. raised clear */
  double c2[3] = {0.01, 0.02, 0.1 + r + 1e-4};
  ENSURE(sim_stone_wheel_contacts(c2, a, r, w, &slab, sc) == 0);

  /* 3. the tread against the slab's face x = -0.3, from the -x side */
  double c3[3] = {-0.3 - r + d, 0.0, 0.2};
  double tall_c[3] = {0, 0, 0.3}, tall_h[3] = {0.3, 0.3, 0.3};
  TerraStone wall = box(tall_c, tall_h);
  n = sim_stone_wheel_contacts(c3, a, r, w, &wall, sc);
  printf("against a vertical face, %.3f m in: %d contacts\n", d, n);
  ENSURE(n == 2);
  for (int k = 0; k < n; k++) {
    ENSURE_NEAR(sc[k].depth_m, d, 1e-12); /* the point facing +x is a sample (270 deg) */
    ENSURE_NEAR(sc[k].normal[0], -1.0, 1e-12);
  }

  /* 3b. a bar 0.04 m wide along y (narrower than the wheel), across its middle, under it */
  double rc[3] = {0, 0, 0.05}, rh[3] = {0.3, 0.02, 0.05};
  TerraStone bar = box(rc, rh);
  double c3b[3] = {0.01, 0.0, 0.1 + r - d};
  n = sim_stone_wheel_contacts(c3b, a, r, w, &bar, sc);
  printf("a bar under the tread's middle, %.3f m sunk: %d contacts, tag %d, depth %.6f m\n", d,
         n, n ? sc[0].tag : -1, n ? sc[0].depth_m : NAN);
  ENSURE(n == 1 && sc[0].tag == 1);
  ENSURE_NEAR(sc[0].depth_m, d, 1e-12);
  ENSURE_NEAR(sc[0].normal[2], 1.0, 1e-12);

  /* 4. a small block's corners d inside the side face y = +w/2, near the axis */
  double kc[3] = {0, 0.5 * w - d + 0.02, 0}, kh[3] = {0.02, 0.02, 0.02};
  TerraStone block = box(kc, kh);
  double c4[3] = {0, 0, 0};
  n = sim_stone_wheel_contacts(c4, a, r, w, &block, sc);
  const SimStoneContact *v = find(sc, n, 3);
  printf("a corner %.3f m into the side face: %d contacts, vertex depth %.6f m, normal (%.3f "
         "%.3f %.3f)\n", d, n, v ? v->depth_m : NAN, v ? v->normal[0] : NAN,
         v ? v->normal[1] : NAN, v ? v->normal[2] : NAN);
  ENSURE(n == 1 && v);
  ENSURE_NEAR(v->depth_m, d, 1e-12);
  ENSURE_NEAR(v->normal[1], -1.0, 1e-12); /* the wheel pushed back along -y */

  /* 5. tilted 7 deg about x (a camber), resting on the top face: the exact depth is the lowest
   * edge point's, r cos 7 deg + (w/2) sin 7 deg below the centre */
  double tilt = 7.0 * M_PI / 180.0, at[3] = {0, cos(tilt), sin(tilt)};
  double low = r * cos(tilt) + 0.5 * w * sin(tilt);
  double c5[3] = {0, 0, 0.1 + low - d};
  n = sim_stone_wheel_contacts(c5, at, r, w, &slab, sc);
  double deepest = 0;
  for (int k = 0; k < n; k++) deepest = fmax(deepest, sc[k].depth_m);
  printf("tilted 7 deg: %d contacts, deepest %.6f m (exact %.6f m)\n", n, deepest, d);
  ENSURE(n >= 1);
  /* the lowest point of each circle is a sample: exact here too */
  ENSURE_NEAR(deepest, d, 1e-12);
  return ENSURE_DONE();
}
