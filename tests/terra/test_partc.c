/* test_partc.c - REFERENCES.md Part C (the independent checks a soil model can be held to), run
 * through the plugins' own code: bekker_wong and bekker_closed are loaded from the build's
 * plugin folder by the host (terra/plugin_host.c) and evaluated on whole wheels (one slice of
 * width b). The vertical balance fz(theta1) = W is solved here by bisection on theta1.
 *
 * Wheel r = 0.15 m, b = 0.10 m, W = 100 N (REFERENCES Part C); LETE sand (Wong TGV Tab. 2.3);
 * bekker_wong with the textbook settings: no rebound (exit angle 0), no slip-sinkage, no
 * bulldozing, no grousers, 16 Gauss-Legendre points on each side of the stress peak. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ensure.h"
#include "plugin_host.h"

#define R_M 0.15    /* wheel radius [m] */
#define B_M 0.10    /* wheel width [m] */
#define W_N 100.0   /* wheel load [N] */
#define DEG (M_PI / 180)

/* bekker_wong: quad_points, rebound, slip_sinkage, bulldozing, grousers, unload_ratio,
 * skid_sinkage, peak_slip (1: the straight-line peak law over all slips) */
static const double k_textbook[8] = {16, 0, 0, 0, 0, 25, 0, 1};

static TerraSoil lete_sand(void) {
  TerraSoil s;
  memset(&s, 0, sizeof s);
  s.struct_size = sizeof s;
  s.n = 0.79;
  s.kc = 102e3;     /* [N/m^(n+1)] */
  s.kphi = 5301e3;  /* [N/m^(n+2)] */
  s.c_Pa = 1300;
  s.phi_rad = 31.1 * DEG;
  s.K_m = 0.012;
  s.Ky_m = 0.012;
  s.a0 = 0.43;
  s.a1 = 0.32;
  s.k0_Pa_m = 0;
  s.Au_Pa_m2 = 503e6;
  s.rho_kg_m3 = 1600;
  s.mu = 0.6;
  s.slip_sinkage = TERRA_SLIP_SINKAGE_NONE;
  return s;
}

/* lunar nominal soil (REFERENCES 1b); it lists no a0/a1, so Wong-Reece's sand values */
static TerraSoil lunar_nominal(void) {
  TerraSoil s = lete_sand();
  s.n = 1.0;
  s.kc = 1.4e3;
  s.kphi = 820e3;
  s.c_Pa = 170;
  s.phi_rad = 35 * DEG;
  s.K_m = s.Ky_m = 0.0178;
  return s;
}

/* the Bekker limit: stress peak at the bottom, no shear at all (c = 0, phi = 0) */
static TerraSoil no_shear(TerraSoil s, double n) {
  s.n = n;
  s.a0 = s.a1 = 0;
  s.c_Pa = 0;
  s.phi_rad = 0;
  return s;
}

static TerraSliceIn wheel(double th1, double slip, double tan_beta) {
  TerraSliceIn in;
  memset(&in, 0, sizeof in);
  in.struct_size = sizeof in;
  in.r_m = R_M;
  in.b_m = B_M;
  in.ds_m = B_M;
  in.theta1_rad = th1;
  in.slip = slip;
  in.tan_beta = tan_beta;
  in.gravity_m_s2 = 9.81;
  return in;
}

static TerraSliceOut eval(const TerraPlugin *tm, const TerraSoil *soil, const double *param,
                          double th1, double slip, double tan_beta) {
  TerraSliceIn in = wheel(th1, slip, tan_beta);
  in.sidewall = tan_beta >= 0 ? 1 : -1; /* one slice: it carries the leading side face */
  in.grouser_count = 12;                /* used only where the grousers parameter is on */
  in.grouser_height_m = 0.01;
  TerraSliceOut out;
  tm->m->slice(soil, param, &in, &out);
  return out;
}

/* the entry angle where fz = W, by bisection on (0, pi/2]; fz rises with theta1 */
static double solve_theta1(const TerraPlugin *tm, const TerraSoil *soil, const double *param,
                           double W, double slip, TerraSliceOut *out) {
  double lo = 0, hi = 0.5 * M_PI;
  if (!(eval(tm, soil, param, hi, slip, 0).fz_N >= W)) {
    fprintf(stderr, "%s: %.1f N is more than the wheel carries buried to the axle\n",
            tm->m->name, W);
    ensure_failures++;
  }
  for (int it = 0; it < 200 && hi - lo > 1e-15; it++) {
    double mid = 0.5 * (lo + hi);
    if (eval(tm, soil, param, mid, slip, 0).fz_N < W) lo = mid;
    else hi = mid;
  }
  double th1 = 0.5 * (lo + hi);
  if (out) *out = eval(tm, soil, param, th1, slip, 0);
  return th1;
}

static double sinkage(double th1) { return R_M * (1 - cos(th1)); }

/* Bekker's z0 = [3W / ((3 - n)(kc + b kphi) sqrt D)]^(2/(2n+1)) */
static double bekker_z0(const TerraSoil *s, double W) {
  double kb = s->kc + B_M * s->kphi;
  return pow(3 * W / ((3 - s->n) * kb * sqrt(2 * R_M)), 2 / (2 * s->n + 1));
}

/* the exact small-sinkage load W = (b k sqrt(D)/2) B(n+1, 1/2) z^(n+1/2) and its inverse */
static double beta_fn(double a, double b) { return tgamma(a) * tgamma(b) / tgamma(a + b); }
static double exact_coef(const TerraSoil *s) {
  double k = s->kc / B_M + s->kphi;
  return B_M * k * sqrt(2 * R_M) / 2 * beta_fn(s->n + 1, 0.5);
}
static double exact_load(const TerraSoil *s, double z) {
  return exact_coef(s) * pow(z, s->n + 0.5);
}
static double exact_z(const TerraSoil *s, double W) {
  return pow(W / exact_coef(s), 1 / (s->n + 0.5));
}

static void open_model(TerraPlugin *tm, const char *name) {
  const char *dirs[] = {ROVERLAB_PLUGINS_BUILD, NULL};
  char err[1024];
  if (terra_plugin_open(tm, name, dirs, err, sizeof err)) {
    fprintf(stderr, "%s\n", err);
    exit(EXIT_FAILURE);
  }
  printf("loaded %s from %s\n", tm->m->name, tm->path);
}

/* ---- Bekker limit and compaction resistance ------------------------------------------------ */
static void check_bekker_limit(const TerraPlugin *bw) {
  printf("\n# Bekker limit (a0 = a1 = 0, no shear, exit angle 0)\n");
  const double ns[3] = {0.79, 1.0, 0.5};
  /* the closed forms' ratio z0 / z_exact at equal load: REFERENCES Part C says identical at
   * n = 1, 2.8 % lower at 0.79, 5.8 % lower at 0.5. 0.2 %: the REFERENCES figures are rounded
   * to 0.1 %, and the ratio is a pure function of n (no quadrature, no load) */
  const double want_ratio[3] = {0.972, 1.0, 0.942};
  for (int i = 0; i < 3; i++) {
    TerraSoil s = no_shear(lete_sand(), ns[i]);
    double zr = bekker_z0(&s, W_N) / exact_z(&s, W_N);
    printf("n %.2f: Bekker z0 / exact small-sinkage z = %.5f (REFERENCES: %.3f)\n", ns[i], zr,
           want_ratio[i]);
    if (ns[i] == 1.0) ENSURE_NEAR(zr, 1.0, 1e-12); /* exactly: (3 - 1)/3 = B(2, 1/2)/2 */
    else ENSURE_NEAR(zr, want_ratio[i], 0.002 * want_ratio[i]);

    for (int j = 0; j < 2; j++) {
      const double zD = j == 0 ? 0.005 : 0.015;
      double z_want = zD * 2 * R_M, W = exact_load(&s, z_want);
      TerraSliceOut out;
      double th1 = solve_theta1(bw, &s, k_textbook, W, 0, &out);
      double z = sinkage(th1);
      /* 1 %: REFERENCES says the small-sinkage form is within 1 % for z/D < 0.02 (its
       * approximations cos -> 1 - theta^2/2 err by O(theta1^2) = O(z/D)) */
      printf("n %.2f, W %8.3f N: bekker_wong z %.6f m, exact small-sinkage %.6f m "
             "(z/D %.4f, %+.3f %%)\n", ns[i], W, z, z_want, z / (2 * R_M),
             100 * (z / z_want - 1));
      ENSURE_NEAR(z / z_want, 1.0, 0.01);
      /* the compaction resistance: with no shear -fx = r b int sigma sin = b k z^(n+1)/(n+1)
       * exactly (substitute u = cos theta); 1 %: REFERENCES allows quadrature error, and 16
       * Gauss points on the (theta1 - theta)^n end singularity leave < 0.1 % at n = 0.5 */
      double k = s.kc / B_M + s.kphi;
      double Rc = B_M * k * pow(z, s.n + 1) / (s.n + 1);
      printf("          compaction resistance -fx %.5f N, b k z^(n+1)/(n+1) %.5f N "
             "(%+.4f %%); torque %.2g N m\n", -out.fx_N, Rc, 100 * (-out.fx_N / Rc - 1),
             out.torque_Nm);
      ENSURE_NEAR(-out.fx_N / Rc, 1.0, 0.01);
      ENSURE(out.torque_Nm == 0 && out.fy_N == 0); /* no shear strength: no shear at all */
    }
  }
}

/* ---- drawbar pull rises with slip, T/r >= DP ----------------------------------------------- */
static void check_monotone(const TerraPlugin *tm, const TerraSoil *s, const double *param) {
  printf("\n# %s: drawbar pull and torque vs slip at W = %.0f N (theta1 re-solved)\n",
         tm->m->name, W_N);
  printf("  slip   z [mm]   DP [N]   T/r [N]   DP/W\n");
  double dp_prev = -INFINITY;
  for (int i = 1; i <= 18; i++) {
    double slip = 0.05 * i;
    TerraSliceOut out;
    double th1 = solve_theta1(tm, s, param, W_N, slip, &out);
    double dp = out.fx_N, tr = out.torque_Nm / R_M;
    printf("  %.2f  %7.3f  %7.3f  %8.3f  %+.4f\n", slip, 1e3 * sinkage(th1), dp, tr, dp / W_N);
    ENSURE(dp > dp_prev);   /* strictly rising */
    ENSURE(tr >= dp);       /* REFERENCES Part C: T/r >= DP at every slip */
    dp_prev = dp;
  }
}

/* ---- full Wong-Reece at zero slip sinks 1.13-1.30 x z0 ------------------------------------- */
static double zero_slip_ratio(const TerraPlugin *bw, const char *name, const TerraSoil *s) {
  double z = sinkage(solve_theta1(bw, s, k_textbook, W_N, 0, NULL));
  double z0 = bekker_z0(s, W_N);
  printf("%s: Wong-Reece z %.3f mm at s = 0, Bekker z0 %.3f mm, ratio %.4f\n", name, 1e3 * z,
         1e3 * z0, z / z0);
  return z / z0;
}

/* ---- analytic derivatives vs central differences ------------------------------------------- */
static void check_derivs(const TerraPlugin *tm, const char *what, const TerraSoil *s,
                         const double *param, double slip, double tb, double tol) {
  double th1 = solve_theta1(tm, s, param, W_N, slip, NULL);
  const double h = 1e-5; /* central difference: truncation O(h^2), rounding ~1e-16/h */
  TerraSliceOut o = eval(tm, s, param, th1, slip, tb);
  double dT = (eval(tm, s, param, th1, slip + h, tb).torque_Nm -
               eval(tm, s, param, th1, slip - h, tb).torque_Nm) / (2 * h);
  double dFy = (eval(tm, s, param, th1, slip, tb + h).fy_N -
                eval(tm, s, param, th1, slip, tb - h).fy_N) / (2 * h);
  printf("%s (%s), s %+.2f, tan beta %+.2f, theta1 %.4f rad:\n  dT/ds %.5f N m (central "
         "%.5f, %+.3f %%), dFy/dtan_beta %.5f N (central %.5f, %+.3f %%)\n", tm->m->name, what,
         slip, tb, th1,
         o.dtorque_dslip, dT, 100 * (o.dtorque_dslip / dT - 1), o.dfy_dtanbeta, dFy,
         100 * (o.dfy_dtanbeta / dFy - 1));
  /* the contact is linearised with these slopes (terra/wheel_soil.c); a slope off by some
   * per cent changes the implicit shear's stiffness by as much, not its force */
  ENSURE_NEAR(o.dtorque_dslip / dT, 1.0, tol);
  ENSURE_NEAR(o.dfy_dtanbeta / dFy, 1.0, tol);
}

/* ---- bekker_closed is Bekker's z0 -------------------------------------------------------- */
static void check_closed(const TerraPlugin *bc, const TerraSoil *s) {
  printf("\n# bekker_closed: sinkage at W = %.0f N against Bekker's z0\n", W_N);
  double z0 = bekker_z0(s, W_N);
  const double slips[4] = {0, 0.2, 0.5, -0.3};
  for (int i = 0; i < 4; i++) {
    TerraSliceOut out;
    double th1 = solve_theta1(bc, s, NULL, W_N, slips[i], &out);
    double z = sinkage(th1);
    printf("s %+.1f: z %.6f mm, z0 %.6f mm (%+.2e relative), sinkage_m %.6f mm\n", slips[i],
           1e3 * z, 1e3 * z0, z / z0 - 1, 1e3 * out.sinkage_m);
    /* 1e-6: fz is the inverse of z0's formula and the bisection ends at 1e-15 rad */
    ENSURE_NEAR(z / z0, 1.0, 1e-6);
    ENSURE_NEAR(out.sinkage_m / z, 1.0, 1e-12);
  }
}

/* ---- finite everywhere, degenerate only when buried past the axle -------------------------- */
static void sweep(const TerraPlugin *tm, const TerraSoil *s, const double *param, int multipass,
                  const char *what) {
  long count = 0, bad = 0, degenerate = 0, wrong_rc = 0;
  for (int i = 0; i <= 64; i++) {
    double th1 = M_PI * i / 64;
    for (int j = 0; j <= 20; j++) {
      double slip = -1 + 0.1 * j;
      if (j == 10) slip = 0;
      for (int l = 0; l <= 12; l++) {
        double tb = -3 + 0.5 * l;
        if (l == 6) tb = 0;
        for (int side = -1; side <= 1; side++) {
          TerraSliceIn in = wheel(th1, slip, tb);
          in.sidewall = side;
          in.grouser_count = 12;
          in.grouser_height_m = 0.01;
          if (multipass) {
            in.pre_sink_m = 0.01;
            in.pre_zu_m = 0.03;
            in.pre_pu_Pa = 4e4;
            in.unload_m = 0.002 * (side + 1);
          }
          TerraSliceOut o;
          int rc = tm->m->slice(s, param, &in, &o);
          count++;
          degenerate += rc != 0;
          wrong_rc += (rc != 0) != (th1 > 0.5 * M_PI);
          const double v[12] = {o.fz_N, o.fx_N, o.fy_N, o.torque_Nm, o.shear_radius_m,
                                o.dtorque_dslip, o.dfy_dtanbeta, o.shear_cap_N, o.theta2_rad,
                                o.sigma_max_Pa, o.rebound_m, o.sinkage_m};
          int ok = 1;
          for (int f = 0; f < 12; f++) ok &= isfinite(v[f]) != 0;
          if (!ok && bad++ < 3)
            fprintf(stderr, "%s: non-finite output at theta1 %g, s %g, tan beta %g\n",
                    tm->m->name, th1, slip, tb);
        }
      }
    }
  }
  printf("%s (%s): %ld slices, %ld non-finite, %ld degenerate, %ld with a wrong return code\n",
         tm->m->name, what, count, bad, degenerate, wrong_rc);
  ENSURE(bad == 0);
  ENSURE(wrong_rc == 0);
}

int main(void) {
  TerraPlugin bw, bc;
  open_model(&bw, "bekker_wong");
  open_model(&bc, "bekker_closed");
  ENSURE(bw.m->nparam == 8 && terra_model_param_index(bw.m, "quad_points") == 0 &&
         terra_model_param_index(bw.m, "grousers") == 4);
  TerraSoil lete = lete_sand();

  check_bekker_limit(&bw);

  check_monotone(&bw, &lete, k_textbook);

  printf("\n# full Wong-Reece at s = 0 against Bekker's z0 (a0 0.43, a1 0.32, shear on)\n");
  double ratio = zero_slip_ratio(&bw, "LETE sand", &lete);
  /* the band of REFERENCES Part C; reproducing z0 here would mean the peak was ignored */
  ENSURE(ratio >= 1.13 && ratio <= 1.30);
  TerraSoil lunar = lunar_nominal();
  zero_slip_ratio(&bw, "lunar nominal (reported only)", &lunar);

  printf("\n# analytic derivatives against central differences (theta1 fixed at W = %.0f N)\n",
         W_N);
  check_derivs(&bw, "textbook", &lete, k_textbook, 0.3, 0.2, 0.02);
  check_derivs(&bw, "textbook", &lete, k_textbook, -0.3, -0.4, 0.02);
  /* the simulator's settings on assets/soils/lete_sand.json: 8 points, Lyasko slip-sinkage,
   * no unloading line (so no rebound), bulldozing, 12 grousers of 10 mm */
  double defaults[TERRA_MODEL_MAX_PARAM];
  terra_model_param_defaults(bw.m, defaults);
  TerraSoil lyasko = lete, ding = lete;
  lyasko.slip_sinkage = TERRA_SLIP_SINKAGE_LYASKO;
  lyasko.Au_Pa_m2 = 0;
  ding.slip_sinkage = TERRA_SLIP_SINKAGE_DING;
  ding.n1 = 0.3;
  ding.Au_Pa_m2 = 0;
  /* exact (2 %) with the exit angle held: rebound off */
  double norebound[TERRA_MODEL_MAX_PARAM];
  memcpy(norebound, defaults, sizeof norebound);
  norebound[terra_model_param_index(bw.m, "rebound")] = 0;
  check_derivs(&bw, "defaults, rebound off, Lyasko", &lyasko, norebound, 0.3, 0.2, 0.02);
  check_derivs(&bw, "defaults, rebound off, Ding n1 0.3", &ding, norebound, 0.6, -0.4, 0.02);
  /* with rebound the slope leaves out how the exit angle moves with slip: it still has to
   * be the right stiffness to within a factor that keeps the implicit step well scaled (50 %) */
  check_derivs(&bw, "defaults, Lyasko", &lyasko, defaults, 0.3, 0.2, 0.5);
  check_derivs(&bw, "defaults, Ding n1 0.3", &ding, defaults, 0.6, -0.4, 0.5);
  check_derivs(&bc, "-", &lete, NULL, 0.3, 0.2, 0.02);
  check_derivs(&bc, "-", &lete, NULL, -0.3, -0.4, 0.02);

  check_closed(&bc, &lete);
  check_monotone(&bc, &lete, NULL);

  printf("\n# no NaN or Inf: theta1 in [0, pi], slip in [-1, 1], tan beta in [-3, 3]\n");
  /* with an unloading line this time, so the rebound branch runs */
  lyasko.Au_Pa_m2 = ding.Au_Pa_m2 = 503e6;
  sweep(&bw, &lete, k_textbook, 0, "textbook settings");
  sweep(&bw, &lyasko, defaults, 1, "defaults, Lyasko slip-sinkage, multi-pass");
  sweep(&bw, &ding, defaults, 1, "defaults, Ding slip-sinkage, multi-pass");
  sweep(&bc, &lete, NULL, 0, "virgin soil");
  sweep(&bc, &lete, NULL, 1, "multi-pass");

  terra_plugin_close(&bw);
  terra_plugin_close(&bc);
  return ENSURE_DONE();
}
