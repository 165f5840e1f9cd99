/* test_patch_soil.c - the near-rest shear of a wheel (terra_wheel_soil) takes the shear moduli
 * K, Ky of the soil under its patch: a wheel parked on either soil of a two-soil grid gives
 * bit for bit what it gives on a grid of that soil alone. The two soils differ only in K and
 * Ky, and a wheel parked on the second soil differs from one on the first, so the comparison
 * sees which moduli were used. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ensure.h"
#include "heightfield.h"
#include "wheel_soil.h"

#define STEPS 400

static TerraSoil sand(double K) {
  TerraSoil s;
  memset(&s, 0, sizeof s);
  s.struct_size = sizeof s;
  s.n = 0.79;
  s.kc = 102e3;
  s.kphi = 5301e3;
  s.c_Pa = 1300;
  s.phi_rad = 31.1 * M_PI / 180;
  s.K_m = s.Ky_m = K;
  s.a0 = 0.43;
  s.a1 = 0.32;
  s.rho_kg_m3 = 1600;
  s.mu = 0.6;
  return s;
}

typedef struct Trace {
  double v[STEPS][7];
} Trace;

/* a wheel parked at (0, y), pressed 1 cm into the soil, creeping: a rim speed and a lateral
 * speed far below the blend's threshold, so the shear follows the shear displacement */
static void park(const TerraHeightfield *hf0, const TerraSoilTable *soils, double y, Trace *tr) {
  char err[256];
  TerraGround g = terra_ground_default();
  TerraHeightfield *hf = terra_hf_create(&g, 0, 0, 2.0, 2.0, 0.02, 0, err, sizeof err);
  ENSURE(hf != NULL);
  if (!hf) return;
  memcpy(hf->soil, hf0->soil, (size_t)hf->nx * (size_t)hf->ny);
  TerraWheelIn in;
  memset(&in, 0, sizeof in);
  in.r_m = 0.15;
  in.b_m = 0.10;
  in.c[0] = 0;
  in.c[1] = y;
  in.c[2] = in.r_m - 0.01;
  in.axle[1] = 1;
  in.omega = 2e-4;
  in.v[1] = 1e-4;
  in.nslice = 3;
  in.gravity_m_s2 = 3.711;
  in.dt_s = 0.005;
  TerraWheelState st;
  memset(&st, 0, sizeof st);
  for (int i = 0; i < STEPS; i++) {
    TerraWheelOut out;
    terra_wheel_soil(hf, soils, &in, &st, &out);
    terra_wheel_deform(hf, soils, &in, &st, &out);
    double v[7] = {out.shear_N, out.shear_c, out.lat_N, out.lat_c, out.fz_N, out.shear_cap_N,
                   out.sinkage_m};
    memcpy(tr->v[i], v, sizeof v);
  }
  terra_hf_free(hf);
}

static int same(const Trace *a, const Trace *b) { return memcmp(a, b, sizeof *a) == 0; }

int main(void) {
  const char *dirs[] = {ROVERLAB_PLUGINS_BUILD, NULL};
  char err[1024];
  TerraPlugin bw;
  ENSURE(terra_plugin_open(&bw, "bekker_wong", dirs, err, sizeof err) == 0);
  if (!bw.m) {
    fprintf(stderr, "%s\n", err);
    return ENSURE_DONE();
  }
  /* soil 0 stiff in shear (K 5 mm), soil 1 soft (K 40 mm) */
  TerraSoilTable two, only0, only1;
  memset(&two, 0, sizeof two);
  two.n = 2;
  two.berm_fraction = 0.2;
  two.own_unloading = 1;
  TerraSoil s0 = sand(0.005), s1 = sand(0.040);
  for (int k = 0; k < 2; k++) {
    snprintf(two.e[k].name, sizeof two.e[k].name, "sand%d", k);
    two.e[k].soil = k ? s1 : s0;
    two.e[k].model = bw.m;
    terra_model_param_defaults(bw.m, two.e[k].param);
  }
  only0 = two;
  only0.n = 1;
  only1 = two;
  only1.n = 1;
  only1.e[0] = two.e[1];

  /* the two-soil grid: soil 1 where y > 0; the one-soil grids: all soil 0 */
  TerraGround g = terra_ground_default();
  TerraHeightfield *hf2 = terra_hf_create(&g, 0, 0, 2.0, 2.0, 0.02, 0, err, sizeof err);
  TerraHeightfield *hf1 = terra_hf_create(&g, 0, 0, 2.0, 2.0, 0.02, 0, err, sizeof err);
  ENSURE(hf2 && hf1);
  if (!hf2 || !hf1) return ENSURE_DONE();
  terra_hf_set_soil_rect(hf2, -1.0, 1.0, 0.0, 1.0, 1);

  static Trace on0_two, on1_two, on0_alone, on1_alone;
  park(hf2, &two, -0.5, &on0_two);
  park(hf2, &two, +0.5, &on1_two);
  park(hf1, &only0, -0.5, &on0_alone);
  park(hf1, &only1, +0.5, &on1_alone);
  const double *a = on1_two.v[STEPS - 1], *b = on0_two.v[STEPS - 1];
  printf("after %d steps parked: on soil 1 shear %.6g N (slope %.6g N s/m), on soil 0 %.6g N "
         "(%.6g); lateral %.6g N and %.6g N\n",
         STEPS, a[0], a[1], b[0], b[1], a[2], b[2]);
  ENSURE(same(&on0_two, &on0_alone));
  ENSURE(same(&on1_two, &on1_alone));
  /* the moduli matter: the soft soil holds the creeping wheel with less force */
  ENSURE(!same(&on1_two, &on0_two));
  ENSURE(fabs(a[0]) < fabs(b[0]) && fabs(a[2]) < fabs(b[2]));
  ENSURE(fabs(b[0]) > 0 && fabs(b[2]) > 0);
  terra_hf_free(hf1);
  terra_hf_free(hf2);
  terra_plugin_close(&bw);
  return ENSURE_DONE();
}
