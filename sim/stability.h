/* stability.h - tip-over stability metrics of a rover standing on a set of contact points:
 * support hull, static tip-over angle margin and the Papadopoulos-Rey force-angle measure
 * (REFERENCES Part B §2). pure math: no ode, no allocation. units: m, N, N m, rad. */
#ifndef ROVERLAB_SIM_STABILITY_H
#define ROVERLAB_SIM_STABILITY_H

/* contact points beyond this many are ignored by every function below */
#define SIM_STABILITY_MAX_POINTS 96

/* convex hull of contact points projected on the plane normal to `down` (unit vector along gravity).
   writes hull vertex indices into hull_idx (capacity n), ordered counter-clockwise seen from above
   (i.e. looking along `down`); returns the number of hull vertices (0..n). Collinear/duplicate
   points (within 1e-9 m) are dropped from the hull. pts [m], down need not be exactly unit;
   non-finite points are skipped; a zero `down` gives 0. */
int sim_support_hull(const double (*pts)[3], int n, const double down[3], int *hull_idx);

/* static tip-over angle margin [rad]: min over hull edges of the angle by which gravity must
   rotate about that edge before the centre of mass is above it (Part B §2.1/2.2 with f = m g).
   On flat ground with a centred CoM this is min(atan(b/h), atan(a/h)). Negative when the CoM
   projection is outside the polygon. Returns 0 when the hull has fewer than 3 vertices.
   pts, com [m]; gravity [m/s^2] (only its direction matters). the hull is taken along gravity;
   "stable" means gravity pushes the CoM towards the contacts, so gravity pointing from the
   contacts towards the CoM side (lift-off) is negative too. */
double sim_tipover_margin(const double (*pts)[3], int n, const double com[3], const double gravity[3]);

/* Papadopoulos-Rey force-angle measure beta = min_i theta_i * |d_i| * |f_i*| [N m] (Part B §2.2),
   f_r = net force on the CoM excluding support reactions (gravity + external - m a) [N],
   n_r = net moment about the CoM excluding support reactions [N m] (may be zero vector).
   Negative when tipping; 0 when the hull has fewer than 3 vertices. Optionally writes the
   minimising angle theta [rad] to *theta_min when theta_min != NULL.
   the hull is taken along f_r (0 when f_r is zero); n_r may also be NULL (= zero). theta_min is
   the angle of the same edge that attains the minimum beta (0 in the degenerate cases). */
double sim_force_angle(const double (*pts)[3], int n, const double com[3], const double f_r[3],
                       const double n_r[3], double *theta_min);

#endif
