/* test_relief.c - terra/relief.c: the Gaussian random surface (its statistics, its seed, its
 * cost) and the elevation models read from PNG and CSV files.
 *
 *   test_relief statistics   standard deviation and correlation length of a large patch
 *   test_relief seed         same seed bit-identical, another seed uncorrelated; timings; errors
 *   test_relief dem          16-bit PNG and CSV import, bilinear addition, refusals
 *
 * Sampling error of the statistics (patch area A, correlation R(d) = sigma^2 exp(-d^2 / L^2),
 * so the integral of rho^2 over the plane is pi L^2 / 2):
 *   sample variance:  var(s^2) / sigma^4 = 2 int rho^2 dA / A = pi L^2 / A, so s has a relative
 *                     standard error sqrt(pi L^2 / A) / 2. 40 m x 40 m, L = 0.5 m: 1.1 %.
 *   correlation at lag h = L (Bartlett's formula in 2-D, the integrals in closed form):
 *                     var(rho(L)) = (pi L^2 / 2A) (1 + 3 e^-2 - 4 e^-1.5) = 0.51 pi L^2 / 2A,
 *                     0.011 here; the slope of rho at L is -2 / (e L), so the 1/e lag has a
 *                     relative standard error 0.011 e / 2 = 0.8 %.
 *   correlation of two independent surfaces: standard error sqrt(pi L^2 / 2A) = 1.6 %.
 * The 10 % tolerances are thus 9 (sigma) and 13 (L) standard errors of one seed: a correct
 * generator never fails them, while a wrong kernel factor (a correlation length off by sqrt 2,
 * 41 %) or a variance off by the kernel's discretisation always does. */
#include <errno.h>
#include <math.h>
#include <png.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "ensure.h"
#include "heightfield.h"
#include "relief.h"
#include "rng.h"

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* a flat grid of length x width [m] with node (0, 0) at the world origin */
static TerraHeightfield *flat_grid(double length_m, double width_m, double cell_m) {
  char err[256];
  TerraGround plane = terra_ground_default();
  TerraHeightfield *hf =
      terra_hf_create(&plane, 0.5 * length_m, 0.5 * width_m, length_m, width_m, cell_m, 0, err,
                      sizeof err);
  if (!hf) {
    fprintf(stderr, "terra_hf_create: %s\n", err);
    exit(EXIT_FAILURE);
  }
  return hf;
}

static TerraHeightfield *gaussian_grid(double length_m, double width_m, double cell_m,
                                       double sigma_m, double corr_m, uint64_t seed,
                                       double *seconds) {
  TerraHeightfield *hf = flat_grid(length_m, width_m, cell_m);
  TerraGaussianSpec g = {sigma_m, corr_m, seed};
  char err[256];
  double t0 = now_s();
  int rc = terra_relief_gaussian(hf, &g, err, sizeof err);
  if (seconds) *seconds = now_s() - t0;
  if (rc != 0) {
    fprintf(stderr, "terra_relief_gaussian: %s\n", err);
    exit(EXIT_FAILURE);
  }
  return hf;
}

static double mean_of(const float *h, size_t n) {
  double s = 0;
  for (size_t k = 0; k < n; k++) s += h[k];
  return s / n;
}

/* sample autocorrelation (about the sample mean, over all pairs) at a lag of m cells along x
 * (dx = 1) or y (dx = 0) */
static double autocorr(const TerraHeightfield *hf, double mean, double var, int m, int dx) {
  int nx = hf->nx, ny = hf->ny;
  double s = 0;
  long count = 0;
  for (int j = 0; j + (dx ? 0 : m) < ny; j++) {
    const float *a = hf->h + (size_t)j * nx, *b = a + (dx ? (size_t)m : (size_t)m * nx);
    for (int i = 0; i + (dx ? m : 0) < nx; i++) s += (a[i] - mean) * (b[i] - mean);
    count += nx - (dx ? m : 0);
  }
  return s / count / var;
}

/* the lag [m] at which the sample autocorrelation first falls to 1/e, interpolated between the
 * bracketing lags linearly in (d^2, ln rho), which is exact for a Gaussian correlation */
static double corr_length(const TerraHeightfield *hf, double mean, double var, int dx) {
  double prev = 1, c = hf->cell_m;
  for (int m = 1; m < 400; m++) {
    double r = autocorr(hf, mean, var, m, dx);
    if (r < exp(-1)) {
      double d0 = (m - 1) * c, d1 = m * c, l0 = log(prev), l1 = log(r > 1e-12 ? r : 1e-12);
      double f = (-1 - l0) / (l1 - l0);
      return sqrt(d0 * d0 + f * (d1 * d1 - d0 * d0));
    }
    prev = r;
  }
  return NAN;
}

/* standard deviation of the nodes within `band` nodes of the grid's edge */
static double edge_std(const TerraHeightfield *hf, double mean, int band) {
  double s = 0;
  long count = 0;
  for (int j = 0; j < hf->ny; j++)
    for (int i = 0; i < hf->nx; i++) {
      if (j >= band && j < hf->ny - band && i >= band && i < hf->nx - band) continue;
      double d = hf->h[(size_t)j * hf->nx + i] - mean;
      s += d * d;
      count++;
    }
  return sqrt(s / count);
}

/* (a) 40 m x 40 m at 0.05 m (801 x 801 nodes), L = 0.5 m, sigma = 0.05 m, three seeds */
static void test_statistics(void) {
  const double sigma = 0.05, L = 0.5, side = 40, cell = 0.05;
  const uint64_t seeds[3] = {1, 2, 3};
  double sum_s = 0, sum_lx = 0, sum_ly = 0;
  for (int k = 0; k < 3; k++) {
    double secs;
    TerraHeightfield *hf = gaussian_grid(side, side, cell, sigma, L, seeds[k], &secs);
    size_t n = (size_t)hf->nx * hf->ny;
    double mean = mean_of(hf->h, n), var = 0;
    for (size_t q = 0; q < n; q++) var += (hf->h[q] - mean) * (hf->h[q] - mean);
    var /= n - 1;
    double s = sqrt(var);
    double lx = corr_length(hf, mean, var, 1), ly = corr_length(hf, mean, var, 0);
    int lag2 = (int)lround(2 * L / cell);
    double r2x = autocorr(hf, mean, var, lag2, 1), r2y = autocorr(hf, mean, var, lag2, 0);
    /* the outer 10 nodes (0.5 m) all round: 4 x 40 m of edge, about 4 x 40 / 0.5 x 10 / 10
     * = 320 kernel-sized patches: relative standard error of its s about 4 % */
    double se = edge_std(hf, mean, 10);
    printf("seed %llu: %d x %d nodes in %.3f s: mean %.5f m, std %.5f m (%+.2f %%), "
           "1/e length x %.4f m (%+.2f %%), y %.4f m (%+.2f %%), rho(2L) x %.4f y %.4f "
           "(exp(-4) = %.4f), edge std %.5f m\n",
           (unsigned long long)seeds[k], hf->nx, hf->ny, secs, mean, s, 100 * (s / sigma - 1),
           lx, 100 * (lx / L - 1), ly, 100 * (ly / L - 1), r2x, r2y, exp(-4), se);
    /* the mean of the patch has the standard error sigma sqrt(pi L^2 / A) = 0.022 sigma */
    ENSURE_NEAR(mean, 0, 0.1 * sigma);
    ENSURE_NEAR(s, sigma, 0.1 * sigma);
    ENSURE_NEAR(lx, L, 0.1 * L);
    ENSURE_NEAR(ly, L, 0.1 * L);
    /* at lag 2L Bartlett's factor is 1 + O(e^-4): standard error 0.016; 0.065 is 4 of them */
    ENSURE_NEAR(r2x, exp(-4), 0.065);
    ENSURE_NEAR(r2y, exp(-4), 0.065);
    /* no edge effect: a zero-padded or truncated kernel would drop it by 30 % or more */
    ENSURE_NEAR(se, sigma, 0.15 * sigma);
    sum_s += s;
    sum_lx += lx;
    sum_ly += ly;
    terra_hf_free(hf);
  }
  printf("mean of 3 seeds: std %.5f m (want %.5f), 1/e length x %.4f m, y %.4f m (want %.4f)\n",
         sum_s / 3, sigma, sum_lx / 3, sum_ly / 3, L);
  ENSURE_NEAR(sum_s / 3, sigma, 0.05 * sigma);
  ENSURE_NEAR(sum_lx / 3, L, 0.05 * L);
  ENSURE_NEAR(sum_ly / 3, L, 0.05 * L);
}

static double correlation(const float *a, const float *b, size_t n) {
  double ma = mean_of(a, n), mb = mean_of(b, n), sab = 0, saa = 0, sbb = 0;
  for (size_t k = 0; k < n; k++) {
    sab += (a[k] - ma) * (b[k] - mb);
    saa += (a[k] - ma) * (a[k] - ma);
    sbb += (b[k] - mb) * (b[k] - mb);
  }
  return sab / sqrt(saa * sbb);
}

/* errors: the message, and the heights left alone */
static void expect_gaussian_error(double sigma, double L, const char *want1, const char *want2) {
  TerraHeightfield *hf = flat_grid(2, 1, 0.01);
  TerraGaussianSpec g = {sigma, L, 5};
  char err[256] = "";
  int rc = terra_relief_gaussian(hf, &g, err, sizeof err);
  printf("sigma %g, L %g: %s\n", sigma, L, err);
  ENSURE(rc == -1);
  ENSURE(strstr(err, want1) != NULL);
  ENSURE(strstr(err, want2) != NULL);
  size_t n = (size_t)hf->nx * hf->ny, nonzero = 0;
  for (size_t k = 0; k < n; k++) nonzero += hf->h[k] != 0;
  ENSURE(nonzero == 0);
  terra_hf_free(hf);
}

/* (b) the same seed bit-identical, another seed not and uncorrelated; the cost; the refusals */
static void test_seed(void) {
  /* 20 m x 5 m at 0.01 m: 2001 x 501 nodes, L = 0.5 m (151 taps) */
  double t1, t2, t3;
  TerraHeightfield *a = gaussian_grid(20, 5, 0.01, 0.05, 0.5, 42, &t1);
  TerraHeightfield *b = gaussian_grid(20, 5, 0.01, 0.05, 0.5, 42, &t2);
  TerraHeightfield *c = gaussian_grid(20, 5, 0.01, 0.05, 0.5, 43, &t3);
  size_t n = (size_t)a->nx * a->ny;
  printf("%d x %d nodes, L 0.5 m (151 taps): %.3f s, %.3f s, %.3f s\n", a->nx, a->ny, t1, t2,
         t3);
  ENSURE(a->nx == 2001 && a->ny == 501);
  ENSURE(memcmp(a->h, b->h, n * sizeof *a->h) == 0);
  ENSURE(memcmp(a->h, c->h, n * sizeof *a->h) != 0);
  size_t same = 0;
  for (size_t k = 0; k < n; k++) same += a->h[k] == c->h[k];
  ENSURE(same < n / 100);
  /* 100 m^2: the correlation of two independent surfaces has the standard error
   * sqrt(pi L^2 / 2A) = 0.063; 0.3 is nearly 5 of them */
  double rac = correlation(a->h, c->h, n);
  printf("seeds 42 and 43 on 20 m x 5 m: correlation %.4f\n", rac);
  ENSURE_NEAR(rac, 0, 0.3);
  /* "well under a second" with optimisation; generous for unoptimised or sanitizer builds */
#if defined(__SANITIZE_ADDRESS__) || !defined(__OPTIMIZE__)
  const double limit_s = 20;
#else
  const double limit_s = 1.0;
#endif
  ENSURE(t1 < limit_s && t2 < limit_s && t3 < limit_s);
  /* soil state untouched */
  size_t soiled = 0;
  for (size_t k = 0; k < n; k++) soiled += a->sink[k] != 0 || a->dep[k] != 0 || a->zu[k] != 0;
  ENSURE(soiled == 0);
  terra_hf_free(b);
  terra_hf_free(c);

  /* added to the heights: the same surface on a slope is the slope plus the flat one */
  {
    char err[256];
    TerraGround slope = terra_ground_default();
    slope.type = TERRA_GROUND_SLOPE;
    slope.slope_rad = 0.1;
    TerraHeightfield *s = terra_hf_create(&slope, 10, 2.5, 20, 5, 0.01, 0, err, sizeof err);
    ENSURE(s != NULL);
    TerraGaussianSpec g = {0.05, 0.5, 42};
    ENSURE(terra_relief_gaussian(s, &g, err, sizeof err) == 0);
    double worst = 0;
    for (int j = 0; j < s->ny; j++)
      for (int i = 0; i < s->nx; i++) {
        double base = (float)terra_ground_height(&slope, s->x0 + i * s->cell_m,
                                                 s->y0 + j * s->cell_m);
        double d = fabs(s->h[(size_t)j * s->nx + i] - base - a->h[(size_t)j * a->nx + i]);
        if (d > worst) worst = d;
      }
    printf("on a slope: largest difference from slope + flat surface %.3g m\n", worst);
    ENSURE(worst < 1e-6);  /* float rounding of heights up to 2 m */
    terra_hf_free(s);
  }
  terra_hf_free(a);

  /* 40 m x 40 m at 0.05 m: standard error of the correlation 0.016; 0.08 is 5 of them */
  TerraHeightfield *p = gaussian_grid(40, 40, 0.05, 0.05, 0.5, 1, NULL);
  TerraHeightfield *q = gaussian_grid(40, 40, 0.05, 0.05, 0.5, 2, NULL);
  double rpq = correlation(p->h, q->h, (size_t)p->nx * p->ny);
  printf("seeds 1 and 2 on 40 m x 40 m: correlation %.4f\n", rpq);
  ENSURE_NEAR(rpq, 0, 0.08);
  terra_hf_free(p);
  terra_hf_free(q);

  /* longer kernels: the cost grows with the kernel length */
  const double longer[2] = {1.0, 2.0};
  for (int k = 0; k < 2; k++) {
    double t;
    TerraHeightfield *h = gaussian_grid(20, 5, 0.01, 0.05, longer[k], 42, &t);
    printf("%d x %d nodes, L %.1f m (%d taps): %.3f s\n", h->nx, h->ny, longer[k],
           2 * (int)ceil(1.5 * longer[k] / 0.01 - 1e-9) + 1, t);
    terra_hf_free(h);
  }

  /* sigma 0 adds nothing */
  {
    TerraHeightfield *z = flat_grid(2, 1, 0.01);
    TerraGaussianSpec g = {0, 0.5, 1};
    char err[256];
    ENSURE(terra_relief_gaussian(z, &g, err, sizeof err) == 0);
    size_t nonzero = 0;
    for (size_t k = 0; k < (size_t)z->nx * z->ny; k++) nonzero += z->h[k] != 0;
    ENSURE(nonzero == 0);
    terra_hf_free(z);
  }
  expect_gaussian_error(-0.1, 0.5, "gaussian terrain: sigma_m -0.1", ">= 0 m");
  expect_gaussian_error(NAN, 0.5, "sigma_m nan", "finite");
  expect_gaussian_error(INFINITY, 0.5, "sigma_m inf", "finite");
  expect_gaussian_error(0.05, 0, "corr_length_m 0", "> 0 m");
  expect_gaussian_error(0.05, -1, "corr_length_m -1", "> 0 m");
  expect_gaussian_error(0.05, INFINITY, "corr_length_m inf", "finite");
  expect_gaussian_error(0.05, 0.005, "corr_length_m 0.005", "at least one cell (0.01 m)");
  expect_gaussian_error(0.05, 500, "corr_length_m 500", "expected at most");
}

/* ------------------------------------------------------------------------------------------ */

/* writes a w x h PNG of the given depth and colour type; values row-major, top row first, one
 * per sample (grey: 1, RGB: 3, palette: 1 index). returns 0, or -1 */
static int write_png(const char *path, int w, int h, int depth, int color, int interlace,
                     const uint16_t *values) {
  int samples = color == PNG_COLOR_TYPE_RGB ? 3 : 1, bytes = depth / 8;
  FILE *fp = fopen(path, "wb");
  if (!fp) return -1;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
  png_infop info = png ? png_create_info_struct(png) : NULL;
  png_bytep row = malloc((size_t)w * samples * bytes);
  if (!png || !info || !row) {
    png_destroy_write_struct(&png, &info);
    free(row);
    fclose(fp);
    return -1;
  }
  /* nothing above is changed below, so it is all valid after libpng's longjmp */
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    free(row);
    fclose(fp);
    return -1;
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, depth, color, interlace,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (color == PNG_COLOR_TYPE_PALETTE) {
    png_color pal[4] = {{0, 0, 0}, {80, 80, 80}, {160, 160, 160}, {255, 255, 255}};
    png_set_PLTE(png, info, pal, 4);
  }
  png_write_info(png, info);
  int passes = interlace == PNG_INTERLACE_NONE ? 1 : png_set_interlace_handling(png);
  for (int pass = 0; pass < passes; pass++)
    for (int r = 0; r < h; r++) {
      for (int k = 0; k < w * samples; k++) {
        uint16_t v = values[(size_t)r * w * samples + k];
        if (bytes == 2) {
          row[2 * k] = (png_byte)(v >> 8);
          row[2 * k + 1] = (png_byte)(v & 0xff);
        } else {
          row[k] = (png_byte)v;
        }
      }
      png_write_row(png, row);
    }
  png_write_end(png, NULL);
  png_destroy_write_struct(&png, &info);
  free(row);
  return fclose(fp) == 0 ? 0 : -1;
}

static int write_text(const char *path, const char *text) {
  FILE *fp = fopen(path, "w");
  if (!fp) return -1;
  fputs(text, fp);
  return fclose(fp) == 0 ? 0 : -1;
}

/* a load expected to fail: the message names the file and holds `want` */
static void expect_dem_error(int rc, const TerraDem *d, const char *err, const char *path,
                             const char *want) {
  printf("refused: %s\n", err);
  ENSURE(rc == -1);
  ENSURE(d->z == NULL && d->nx == 0 && d->ny == 0);
  ENSURE(strstr(err, path) == err);
  if (!strstr(err, want)) fprintf(stderr, "  wanted \"%s\" in it\n", want);
  ENSURE(strstr(err, want) != NULL);
}

/* (c) the PNG and CSV readers, and the bilinear addition to a grid */
static void test_dem(void) {
  char dir[] = "/tmp/roverlab-relief-XXXXXX";
  if (!mkdtemp(dir)) {
    fprintf(stderr, "mkdtemp: %s\n", strerror(errno));
    exit(EXIT_FAILURE);
  }
  char png16[256], png8[256], pngrgb[256], pngpal[256], pngthin[256], pngtrunc[256], pngint[256];
  char csv[256], csvbad[256], csvrag[256], csvempty[256], csvone[256], csvgap[256], csvnan[256];
  char missing[256];
  snprintf(png16, sizeof png16, "%s/dem16.png", dir);
  snprintf(png8, sizeof png8, "%s/dem8.png", dir);
  snprintf(pngrgb, sizeof pngrgb, "%s/rgb16.png", dir);
  snprintf(pngpal, sizeof pngpal, "%s/palette.png", dir);
  snprintf(pngthin, sizeof pngthin, "%s/thin.png", dir);
  snprintf(pngtrunc, sizeof pngtrunc, "%s/truncated.png", dir);
  snprintf(pngint, sizeof pngint, "%s/interlaced.png", dir);
  snprintf(csv, sizeof csv, "%s/dem.csv", dir);
  snprintf(csvbad, sizeof csvbad, "%s/bad.csv", dir);
  snprintf(csvrag, sizeof csvrag, "%s/ragged.csv", dir);
  snprintf(csvempty, sizeof csvempty, "%s/empty.csv", dir);
  snprintf(csvone, sizeof csvone, "%s/one_row.csv", dir);
  snprintf(csvgap, sizeof csvgap, "%s/gap.csv", dir);
  snprintf(csvnan, sizeof csvnan, "%s/nan.csv", dir);
  snprintf(missing, sizeof missing, "%s/no_such.png", dir);

  /* 4 x 3 pixels, top row first: grey = 1000 (1 + c) + 10000 r */
  uint16_t g[12];
  for (int r = 0; r < 3; r++)
    for (int c = 0; c < 4; c++) g[r * 4 + c] = (uint16_t)(1000 * (1 + c) + 10000 * r);
  ENSURE(write_png(png16, 4, 3, 16, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, g) == 0);
  ENSURE(write_png(pngint, 4, 3, 16, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_ADAM7, g) == 0);

  /* z = z0 + grey / 65535 range = -1 + grey / 1000 [m]; grid row j is image row 2 - j */
  char err[1024];
  TerraDem d;
  ENSURE(terra_dem_load_png(png16, 0.5, -1, 65.535, &d, err, sizeof err) == 0);
  ENSURE(d.nx == 4 && d.ny == 3 && d.cell_m == 0.5 && d.z != NULL);
  if (d.z && d.nx == 4 && d.ny == 3) {
    for (int j = 0; j < 3; j++)
      for (int i = 0; i < 4; i++) ENSURE_NEAR(d.z[j * 4 + i], -1 + g[(2 - j) * 4 + i] / 1e3, 1e-5);
    /* corners: lowest y, lowest x is the image's bottom-left pixel */
    ENSURE_NEAR(d.z[0], -1 + 21.0, 1e-5);
    ENSURE_NEAR(d.z[11], -1 + 4.0, 1e-5);
  }
  TerraDem di;
  ENSURE(terra_dem_load_png(pngint, 0.5, -1, 65.535, &di, err, sizeof err) == 0);
  ENSURE(di.nx == 4 && di.ny == 3 && di.z && d.z && memcmp(di.z, d.z, 12 * sizeof *d.z) == 0);
  terra_dem_free(&di);

  /* on a grid of 0.25 m cells (13 x 9 nodes, node (0, 0) at the origin) holding 0.125 m, with
   * the model's cell (0, 0) at (0.5, 0.25): it covers nodes i 2..8, j 1..5 */
  TerraHeightfield *hf = flat_grid(3, 2, 0.25);
  ENSURE(hf->nx == 13 && hf->ny == 9 && fabs(hf->x0) < 1e-12 && fabs(hf->y0) < 1e-12);
  size_t n = (size_t)hf->nx * hf->ny;
  for (size_t k = 0; k < n; k++) hf->h[k] = 0.125f;
  if (d.z) terra_relief_add_dem(hf, &d, 0.5, 0.25);
#define H(i, j) hf->h[(size_t)(j) * hf->nx + (i)]
#define Z(i, j) d.z[(j) * 4 + (i)]
  if (d.z) {
    ENSURE_NEAR(H(2, 1), 0.125 + Z(0, 0), 1e-5);  /* on model nodes */
    ENSURE_NEAR(H(8, 5), 0.125 + Z(3, 2), 1e-5);
    ENSURE_NEAR(H(4, 3), 0.125 + Z(1, 1), 1e-5);
    ENSURE_NEAR(H(3, 1), 0.125 + 0.5 * (Z(0, 0) + Z(1, 0)), 1e-5);  /* between two */
    ENSURE_NEAR(H(2, 2), 0.125 + 0.5 * (Z(0, 0) + Z(0, 1)), 1e-5);
    ENSURE_NEAR(H(7, 4), 0.125 + 0.25 * (Z(2, 1) + Z(3, 1) + Z(2, 2) + Z(3, 2)), 1e-5);
    int outside = 0, changed = 0;
    for (int j = 0; j < hf->ny; j++)
      for (int i = 0; i < hf->nx; i++)
        if (i < 2 || i > 8 || j < 1 || j > 5) {
          outside++;
          changed += H(i, j) != 0.125f;
        }
    printf("PNG model on the grid: node (3, 1) %.4f m, (7, 4) %.4f m; %d nodes outside, %d "
           "changed\n", H(3, 1), H(7, 4), outside, changed);
    ENSURE(outside == 117 - 35 && changed == 0);
  }
  terra_dem_free(&d);
  ENSURE(d.z == NULL && d.nx == 0);
  terra_dem_free(&d);  /* twice is harmless */

  /* CSV: comments, blank lines, CRLF, spaces; the first data line is the highest y */
  ENSURE(write_text(csv, "# a 3 x 3 model\n\n1, 2, 3\n  # again\n4,5,6\r\n \t\n7,8,9e-1\n") == 0);
  ENSURE(terra_dem_load_csv(csv, 0.25, &d, err, sizeof err) == 0);
  ENSURE(d.nx == 3 && d.ny == 3 && d.cell_m == 0.25);
  if (d.z && d.nx == 3 && d.ny == 3) {
    const float want[9] = {7, 8, 0.9f, 4, 5, 6, 1, 2, 3};
    for (int k = 0; k < 9; k++) ENSURE(d.z[k] == want[k]);
    for (size_t k = 0; k < n; k++) hf->h[k] = 0;
    terra_relief_add_dem(hf, &d, 0, 0);  /* on the grid's nodes 0..2 x 0..2 */
    ENSURE(H(0, 0) == 7.0f && H(2, 0) == 0.9f && H(1, 1) == 5.0f && H(0, 2) == 1.0f);
    ENSURE(H(3, 0) == 0 && H(0, 3) == 0 && H(3, 3) == 0);
    printf("CSV model on the grid: node (0, 0) %.3f m, (2, 0) %.3f m, (0, 2) %.3f m\n", H(0, 0),
           H(2, 0), H(0, 2));
  }
#undef H
#undef Z
  terra_dem_free(&d);
  terra_hf_free(hf);

  /* PNG refusals */
  uint16_t vals[64 * 64 * 3];
  TerraRng rng;  /* noise, which deflate cannot shrink: a file of some 8 kB to cut in half */
  terra_rng_seed(&rng, 9);
  for (size_t k = 0; k < sizeof vals / sizeof *vals; k++)
    vals[k] = (uint16_t)(terra_rng_next(&rng) >> 48);
  uint16_t idx[12];
  for (int k = 0; k < 12; k++) idx[k] = (uint16_t)(k % 4);
  ENSURE(write_png(png8, 4, 3, 8, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, idx) == 0);
  ENSURE(write_png(pngrgb, 4, 3, 16, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, vals) == 0);
  ENSURE(write_png(pngpal, 4, 3, 8, PNG_COLOR_TYPE_PALETTE, PNG_INTERLACE_NONE, idx) == 0);
  ENSURE(write_png(pngthin, 1, 5, 16, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, vals) == 0);
  ENSURE(write_png(pngtrunc, 64, 64, 16, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, vals) == 0);
  FILE *fp = fopen(pngtrunc, "rb");
  long size = -1;
  if (fp && fseek(fp, 0, SEEK_END) == 0) size = ftell(fp);
  if (fp) fclose(fp);
  ENSURE(size > 4000 && truncate(pngtrunc, size / 2) == 0);
  /* the full file loads: the failure below is the truncation's */
  char full[256];
  snprintf(full, sizeof full, "%s/full.png", dir);
  ENSURE(write_png(full, 64, 64, 16, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, vals) == 0);
  ENSURE(terra_dem_load_png(full, 0.1, 0, 1, &d, err, sizeof err) == 0 && d.nx == 64);
  terra_dem_free(&d);
  char want[1024];
  int rc = terra_dem_load_png(png8, 0.1, 0, 1, &d, err, sizeof err);
  snprintf(want, sizeof want, "%s: 8-bit greyscale: expected a 16-bit greyscale PNG", png8);
  expect_dem_error(rc, &d, err, png8, want);
  rc = terra_dem_load_png(pngrgb, 0.1, 0, 1, &d, err, sizeof err);
  expect_dem_error(rc, &d, err, pngrgb, "16-bit RGB colour: expected a 16-bit greyscale PNG");
  rc = terra_dem_load_png(pngpal, 0.1, 0, 1, &d, err, sizeof err);
  expect_dem_error(rc, &d, err, pngpal, "8-bit palette: expected a 16-bit greyscale PNG");
  rc = terra_dem_load_png(pngthin, 0.1, 0, 1, &d, err, sizeof err);
  expect_dem_error(rc, &d, err, pngthin, "1 x 5 pixels: expected at least 2 x 2");
  rc = terra_dem_load_png(pngtrunc, 0.1, 0, 1, &d, err, sizeof err);
  expect_dem_error(rc, &d, err, pngtrunc, "truncated");
  rc = terra_dem_load_png(missing, 0.1, 0, 1, &d, err, sizeof err);
  expect_dem_error(rc, &d, err, missing, "cannot open: No such file");
  ENSURE(write_text(csvbad, "1,2,3\n4,5,x6\n") == 0);
  rc = terra_dem_load_png(csvbad, 0.1, 0, 1, &d, err, sizeof err);
  expect_dem_error(rc, &d, err, csvbad, "not a PNG");
  rc = terra_dem_load_png(png16, 0, 0, 1, &d, err, sizeof err);
  expect_dem_error(rc, &d, err, png16, "cell_m 0: expected");
  rc = terra_dem_load_png(png16, 0.1, 0, -1, &d, err, sizeof err);
  expect_dem_error(rc, &d, err, png16, "range_m -1: expected");

  /* CSV refusals */
  rc = terra_dem_load_csv(csvbad, 0.1, &d, err, sizeof err);
  expect_dem_error(rc, &d, err, csvbad, "line 2: column 3: \"x6\": expected a number");
  ENSURE(write_text(csvrag, "# heights [m]\n" "0,1,2,3,4,5,6,7,8,9,10,11,12\n"
                            "0,1,2,3,4,5,6,7,8,9,10,11,12\n\n# more\n"
                            "0,1,2,3,4,5,6,7,8,9,10,11,12\n0,1,2,3,4,5,6,7,8,9,10,11\n") == 0);
  rc = terra_dem_load_csv(csvrag, 0.1, &d, err, sizeof err);
  snprintf(want, sizeof want, "%s: line 7: 12 values: expected 13 like line 2", csvrag);
  expect_dem_error(rc, &d, err, csvrag, want);
  ENSURE(write_text(csvgap, "1,2,3\n4,,6\n") == 0);
  rc = terra_dem_load_csv(csvgap, 0.1, &d, err, sizeof err);
  expect_dem_error(rc, &d, err, csvgap, "line 2: column 2: empty value");
  ENSURE(write_text(csvnan, "1,2\n3,nan\n") == 0);
  rc = terra_dem_load_csv(csvnan, 0.1, &d, err, sizeof err);
  expect_dem_error(rc, &d, err, csvnan, "line 2: column 2: nan: expected a finite");
  ENSURE(write_text(csvone, "# one row\n1,2,3\n") == 0);
  rc = terra_dem_load_csv(csvone, 0.1, &d, err, sizeof err);
  expect_dem_error(rc, &d, err, csvone, "3 values x 1 lines: expected at least 2 x 2");
  ENSURE(write_text(csvempty, "# nothing\n\n") == 0);
  rc = terra_dem_load_csv(csvempty, 0.1, &d, err, sizeof err);
  expect_dem_error(rc, &d, err, csvempty, "no values");
  rc = terra_dem_load_csv(missing, 0.1, &d, err, sizeof err);
  expect_dem_error(rc, &d, err, missing, "cannot open: No such file");
  rc = terra_dem_load_csv(csv, -0.5, &d, err, sizeof err);
  expect_dem_error(rc, &d, err, csv, "cell_m -0.5: expected");

  const char *files[] = {png16, png8, pngrgb, pngpal, pngthin, pngtrunc, pngint, full,
                         csv, csvbad, csvrag, csvempty, csvone, csvgap, csvnan};
  for (size_t k = 0; k < sizeof files / sizeof *files; k++) remove(files[k]);
  if (rmdir(dir) != 0) fprintf(stderr, "rmdir %s: %s\n", dir, strerror(errno));
}

int main(int argc, char **argv) {
  const char *which = argc > 1 ? argv[1] : "";
  if (strcmp(which, "statistics") == 0)
    test_statistics();
  else if (strcmp(which, "seed") == 0)
    test_seed();
  else if (strcmp(which, "dem") == 0)
    test_dem();
  else {
    fprintf(stderr, "usage: %s statistics|seed|dem\n", argv[0]);
    return 2;
  }
  return ENSURE_DONE();
}
