/* test_grid_tops.c - the kept highest heights of the grid's tiles (terra/heightfield.c), which
 * let the collision skip a chassis or a bogie far above the ground without reading every node
 * under it (sim/run_contacts.c).
 *  1. On a Gaussian relief: for random node boxes, the tiles' bound is the highest node of the
 *     box widened to whole tiles (so never below the box's own highest node), and a box off the
 *     grid holds nothing.
 *  2. A run on soft soil with a step (the grid is a collision geom there), which ruts the grid
 *     and piles the displaced soil beside the ruts:
 *     afterwards every tile's bound is still at or above each of its nodes. */
#include <math.h>
#include <stdio.h>

#include "ensure.h"
#include "heightfield.h"
#include "relief.h"
#include "run_internal.h"
#include "testutil.h"

static unsigned long long rng = 0x9e3779b97f4a7c15ULL;
static int irand(int n) {
  rng ^= rng << 13, rng ^= rng >> 7, rng ^= rng << 17;
  return (int)(rng % (unsigned long long)n);
}

/* the highest node over each tile against the tile's kept bound: the worst shortfall [m] (> 0:
 * a node above its bound) */
static double worst_shortfall(const TerraHeightfield *hf) {
  double worst = -1e30;
  for (int j = 0; j < hf->ny; j++)
    for (int i = 0; i < hf->nx; i++) {
      double top = hf->tile_top[(size_t)(j / TERRA_HF_TILE) * hf->tnx + i / TERRA_HF_TILE];
      double d = hf->h[(size_t)j * hf->nx + i] - top;
      if (d > worst) worst = d;
    }
  return worst;
}

int main(void) {
  /* 1. a relief */
  TerraGround flat = {0};
  char err[256];
  TerraHeightfield *hf = terra_hf_create(&flat, 0, 0, 4.0, 2.0, 0.02, 0, err, sizeof err);
  ENSURE(hf != NULL);
  TerraGaussianSpec g = {.sigma_m = 0.05, .corr_length_m = 0.3, .seed = 7};
  ENSURE(terra_relief_gaussian(hf, &g, err, sizeof err) == 0);
  ENSURE(terra_hf_top_bound(hf, 0, 10, 0, 10) == terra_hf_top(hf, 0, 10, 0, 10)); /* not kept */
  ENSURE(terra_hf_track_tops(hf) == 0);
  int above = 0;
  for (int k = 0; k < 2000; k++) {
    int i0 = irand(hf->nx + 40) - 20, j0 = irand(hf->ny + 40) - 20;
    int i1 = i0 + irand(80), j1 = j0 + irand(60);
    double bound = terra_hf_top_bound(hf, i0, i1, j0, j1), top = terra_hf_top(hf, i0, i1, j0, j1);
    ENSURE(bound >= top);
    above += bound > top;
    /* the box widened to whole tiles (within the grid) */
    int ci0 = i0 < 0 ? 0 : i0, cj0 = j0 < 0 ? 0 : j0;
    int ci1 = i1 > hf->nx - 1 ? hf->nx - 1 : i1, cj1 = j1 > hf->ny - 1 ? hf->ny - 1 : j1;
    if (ci0 > ci1 || cj0 > cj1) {
      ENSURE(bound == -1e30 && top == -1e30);
      continue;
    }
    double wide = terra_hf_top(hf, ci0 / TERRA_HF_TILE * TERRA_HF_TILE,
                               ci1 / TERRA_HF_TILE * TERRA_HF_TILE + TERRA_HF_TILE - 1,
                               cj0 / TERRA_HF_TILE * TERRA_HF_TILE,
                               cj1 / TERRA_HF_TILE * TERRA_HF_TILE + TERRA_HF_TILE - 1);
    ENSURE(bound == wide);
  }
  printf("1. 2000 boxes on a relief of 5 cm: the bound is the widened box's top, above the box's "
         "own in %d\n", above);
  ENSURE(above > 100); /* the bound is a bound, not the exact top everywhere */
  terra_hf_free(hf);

  /* 2. ruts and berms */
  SimScenario *sc = tu_scenario("plane_step_soft", NULL, 0);
  tu_set(sc, SIM_SCENARIO_DURATION, 12.0);
  SimRover *rv = tu_rover("exomars", NULL, 0);
  SimSoilSet *ss = tu_soils(sc, 0);
  SimRunOptions opt = {.soils = ss};
  SimRun *run = tu_run(rv, sc, &opt);
  ENSURE(run->hf != NULL && run->hf->tile_top != NULL);
  size_t nt = (size_t)run->hf->tnx * run->hf->tny;
  static float top0[1 << 16];
  ENSURE(nt <= sizeof top0 / sizeof top0[0]);
  for (size_t k = 0; k < nt; k++) top0[k] = run->hf->tile_top[k];
  long steps = 0;
  while (sim_run_step(run) == SIM_RUNNING) steps++;
  double dep = 0;
  for (size_t k = 0; k < (size_t)run->hf->nx * run->hf->ny; k++)
    if (run->hf->dep[k] > dep) dep = run->hf->dep[k];
  int risen = 0;
  for (size_t k = 0; k < nt; k++) risen += run->hf->tile_top[k] > top0[k];
  double worst = worst_shortfall(run->hf);
  printf("2. exomars on plane_step_soft, %ld steps: deposits up to %.2g m, %d tiles' bounds raised "
         "by them; worst node above its tile's bound %.2g m (<= 0 expected)\n",
         steps, dep, risen, worst);
  ENSURE(steps > 1000);
  ENSURE(dep > 1e-3 && risen > 10); /* berms rose above the tiles' first tops */
  ENSURE(worst <= 0);
  sim_run_free(run);
  sim_soil_set_free(ss);
  sim_scenario_free(sc);
  sim_rover_free(rv);
  return ENSURE_DONE();
}
