/* stone_contact.h - a wheel (a cylinder) against a stone (a convex hull given by its face
 * planes and vertices): the contact points, exact for the sampled rim and the hull's
 * vertices. */
#ifndef ROVERLAB_SIM_STONE_CONTACT_H
#define ROVERLAB_SIM_STONE_CONTACT_H

#include "stones.h"

#define SIM_STONE_RIM_SAMPLES 36 /* points on each of the wheel's three circles, every 10 deg */
#define SIM_STONE_CONTACTS 3     /* at most: two circles and one of the hull's vertices */

/* one contact: the point on or in the wheel, the unit normal that pushes the wheel out of the
 * stone, and the depth along it [m] */
typedef struct SimStoneContact {
  double pos[3], normal[3], depth_m;
  int tag; /* 0, 1, 2: the circle (edge, middle, edge); 3: a hull vertex */
} SimStoneContact;

/* the contacts of a wheel of radius r and width w [m], centre c and unit axis a (world), with
 * stone st: for each of the wheel's two rim edges (and its middle circle where neither edge
 * meets the stone), sampled every 10 deg from the lowest point, the point deepest inside the
 * hull (depth: its distance to the nearest face, normal that face's); and the hull vertex deepest inside the cylinder (depth: its
 * distance to the nearest of the tread and the side faces, normal away from it). Returns how
 * many were written to out (at most SIM_STONE_CONTACTS). */
int sim_stone_wheel_contacts(const double c[3], const double a[3], double r, double w,
                             const TerraStone *st, SimStoneContact out[SIM_STONE_CONTACTS]);

#endif
