/* relief.c - terrain relief: a Gaussian random surface (white noise convolved with a separable
 * Gaussian kernel) and elevation models read from 16-bit greyscale PNG or CSV files, added to a
 * heightfield's node heights. */
#include "relief.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>

#include "rng.h"

/* the largest elevation model read, like the heightfield's own limit [nodes] */
#define TERRA_DEM_MAX_NODES ((size_t)1 << 27)

/* ---------------------------------------------------------------------------------------------
 * Gaussian random surface
 *
 * White noise w (unit variance, one value per node) convolved with the 2-D kernel
 * G(x, y) = g(x) g(y), g(x) = exp(-2 x^2 / L^2), i.e. a Gaussian of standard deviation s = L / 2.
 * The autocorrelation of the result is the kernel convolved with itself:
 *   int g(u) g(u + d) du = int exp(-(2 / L^2) (u^2 + (u + d)^2)) du
 *                        = int exp(-(2 / L^2) (2 (u + d/2)^2 + d^2 / 2)) du
 *                        = sqrt(pi / 4) L exp(-d^2 / L^2)   (the same in y),
 * so R(d) = sigma^2 exp(-d^2 / L^2) as asked: the correlation is 1/e at d = L. (A kernel
 * exp(-x^2 / L^2) would have given exp(-d^2 / (2 L^2)), a correlation length sqrt(2) L.)
 *
 * The kernel is sampled at the node spacing and truncated at +-3 s = +-1.5 L (its value there is
 * exp(-4.5) = 1.1 % of the peak; the part of sum g^2 cut off is 2e-5 of it). The weights are
 * normalised so that sum w_t^2 = 1: the variance of the 2-D sum is then (sum w_t^2)^2 = 1 for
 * unit white noise, and multiplying by sigma gives exactly the theoretical standard deviation
 * sigma, whatever the discretisation. The correlation shape is that of the continuous kernel up
 * to sampling (aliasing) terms ~ exp(-pi^2 s^2 / cell^2): 8 % at L = one cell (the smallest
 * accepted), 1e-4 at L = 2 cells, nothing measurable beyond.
 *
 * The noise lives on the grid padded by K = ceil(1.5 L / cell) nodes on every side, so every
 * node sees a full kernel (no edge effects: the surface is stationary up to the grid's edge).
 * It is drawn row by row over the padded grid (row-major, lowest y first), so the surface
 * depends only on the seed and the grid's node counts and cell.
 *
 * Cost: two 1-D passes of 2K + 1 taps (symmetric: K + 1 multiplies per output):
 *   pass x: (ny + 2K) rows of nx outputs, pass y: ny rows of nx outputs,
 * about (2 ny + 2K) nx (K + 1) multiply-adds. Memory: one float per node of the x-filtered,
 * y-padded grid, nx (ny + 2K) * 4 bytes, plus a few rows. */

/* the most nodes the padded grid may have: 2^29 normal deviates take some 10 s to draw */
#define TERRA_GAUSS_MAX_PADDED ((double)(1 << 29))

/* half-length of the kernel [cells] */
static double terra_gauss_half_cells(double corr_length_m, double cell_m) {
  return ceil(1.5 * corr_length_m / cell_m - 1e-9);
}

int terra_relief_gaussian(TerraHeightfield *hf, const TerraGaussianSpec *g, char *err,
                          size_t err_size) {
  double sigma = g->sigma_m, L = g->corr_length_m, cell = hf->cell_m;
  if (!(sigma >= 0) || !isfinite(sigma)) {
    snprintf(err, err_size, "gaussian terrain: sigma_m %g: expected a finite value >= 0 m",
             sigma);
    return -1;
  }
  if (!(L > 0) || !isfinite(L)) {
    snprintf(err, err_size, "gaussian terrain: corr_length_m %g: expected a finite value > 0 m",
             L);
    return -1;
  }
  if (L < cell) {
    snprintf(err, err_size,
             "gaussian terrain: corr_length_m %g: expected at least one cell (%g m)", L, cell);
    return -1;
  }
  if (sigma == 0 || hf->nx <= 0 || hf->ny <= 0) return 0;

  double kd = terra_gauss_half_cells(L, cell);
  double nx = hf->nx, ny = hf->ny, padded = (nx + 2 * kd) * (ny + 2 * kd);
  if (!(padded <= TERRA_GAUSS_MAX_PADDED)) {
    snprintf(err, err_size,
             "gaussian terrain: corr_length_m %g at %g m cells pads the %d x %d grid to %.0f "
             "nodes: expected at most %.0f (a shorter length or larger cells)",
             L, cell, hf->nx, hf->ny, padded, TERRA_GAUSS_MAX_PADDED);
    return -1;
  }
  int K = (int)kd, taps = 2 * K + 1;
  size_t nxs = (size_t)hf->nx, ny_pad = (size_t)hf->ny + 2 * (size_t)K;
  size_t nx_pad = nxs + 2 * (size_t)K;

  double *w = malloc((size_t)taps * sizeof *w);
  double *row = malloc(nx_pad * sizeof *row);  /* one padded noise row */
  double *acc = malloc(nxs * sizeof *acc);     /* one output row */
  float *tmp = malloc(nxs * ny_pad * sizeof *tmp);  /* x-filtered, y-padded grid */
  if (!w || !row || !acc || !tmp) {
    free(w);
    free(row);
    free(acc);
    free(tmp);
    snprintf(err, err_size,
             "gaussian terrain: out of memory: corr_length_m %g at %g m cells over %d x %d nodes "
             "needs %.0f MB",
             L, cell, hf->nx, hf->ny, (nx * (ny + 2 * kd) * 4 + (nx + 2 * kd) * 8) / 1e6);
    return -1;
  }

  /* the 1-D kernel g(t cell) = exp(-2 (t cell)^2 / L^2), normalised to sum w^2 = 1 */
  double s2 = 0;
  for (int t = -K; t <= K; t++) {
    double x = t * cell / L;
    w[t + K] = exp(-2 * x * x);
    s2 += w[t + K] * w[t + K];
  }
  double norm = 1 / sqrt(s2);
  for (int t = 0; t < taps; t++) w[t] *= norm;

  TerraRng rng;
  terra_rng_seed(&rng, g->seed);

  /* pass x: each padded noise row filtered along x into tmp (nx outputs, no x padding left).
   * Output i is centred on padded column i + K; the symmetric taps t and 2K - t go together. */
  for (size_t r = 0; r < ny_pad; r++) {
    for (size_t c = 0; c < nx_pad; c++) row[c] = terra_rng_normal(&rng);
    const double wc = w[K];
    for (size_t i = 0; i < nxs; i++) acc[i] = wc * row[i + K];
    for (int t = 0; t < K; t++) {
      const double wt = w[t];
      const double *a = row + t, *b = row + (taps - 1 - t);
      for (size_t i = 0; i < nxs; i++) acc[i] += wt * (a[i] + b[i]);
    }
    float *dst = tmp + r * nxs;
    for (size_t i = 0; i < nxs; i++) dst[i] = (float)acc[i];
  }

  /* pass y: output row j is centred on padded row j + K; added to the heights, times sigma */
  for (size_t j = 0; j < (size_t)hf->ny; j++) {
    const float *mid = tmp + (j + (size_t)K) * nxs;
    const double wc = w[K];
    for (size_t i = 0; i < nxs; i++) acc[i] = wc * mid[i];
    for (int t = 0; t < K; t++) {
      const double wt = w[t];
      const float *a = tmp + (j + (size_t)t) * nxs;
      const float *b = tmp + (j + (size_t)(taps - 1 - t)) * nxs;
      for (size_t i = 0; i < nxs; i++) acc[i] += wt * ((double)a[i] + (double)b[i]);
    }
    float *h = hf->h + j * nxs;
    for (size_t i = 0; i < nxs; i++) h[i] = (float)((double)h[i] + sigma * acc[i]);
  }

  free(w);
  free(row);
  free(acc);
  free(tmp);
  return 0;
}

/* ---------------------------------------------------------------------------------------------
 * elevation models */

static void terra_dem_clear(TerraDem *d) {
  d->nx = d->ny = 0;
  d->cell_m = 0;
  d->z = NULL;
}

void terra_dem_free(TerraDem *d) {
  if (!d) return;
  free(d->z);
  terra_dem_clear(d);
}

/* the state of one PNG read, kept in the caller's frame so that nothing the libpng error
 * longjmp skips over is lost: the reading function below only fills these fields */
typedef struct TerraPngRead {
  const char *path;
  FILE *fp;
  png_structp png;
  png_infop info;
  png_bytep *rows;    /* row pointers into pix */
  png_bytep pix;      /* the image, 2 bytes (big-endian) per pixel */
  float *z;           /* the heights, row-major, row 0 at the lowest y */
  int nx, ny;
  double z0_m, range_m;
  char *err;
  size_t err_size;
} TerraPngRead;

static void terra_png_error(png_structp png, png_const_charp msg) {
  TerraPngRead *c = png_get_error_ptr(png);
  snprintf(c->err, c->err_size, "%s: bad PNG data: %s", c->path, msg);
  png_longjmp(png, 1);
}

static void terra_png_warning(png_structp png, png_const_charp msg) {
  (void)png;  /* warnings (unknown chunks, gamma...) do not concern the heights */
  (void)msg;
}

/* fread for libpng, telling a truncated file from a read error */
static void terra_png_read_data(png_structp png, png_bytep data, size_t length) {
  TerraPngRead *c = png_get_io_ptr(png);
  if (fread(data, 1, length, c->fp) != length)
    png_error(png, ferror(c->fp) ? "read error" : "truncated file (it ends early)");
}

static const char *terra_png_color_name(int color_type) {
  switch (color_type) {
    case PNG_COLOR_TYPE_GRAY: return "greyscale";
    case PNG_COLOR_TYPE_GRAY_ALPHA: return "greyscale+alpha";
    case PNG_COLOR_TYPE_RGB: return "RGB colour";
    case PNG_COLOR_TYPE_RGB_ALPHA: return "RGBA colour";
    case PNG_COLOR_TYPE_PALETTE: return "palette";
    default: return "unknown colour type";
  }
}

/* the part of the read under libpng's error handling. Everything it allocates goes into c,
 * which the caller frees whatever happens; its own locals are not used after a longjmp. */
static int terra_png_read(TerraPngRead *c) {
  if (setjmp(png_jmpbuf(c->png))) return -1;  /* c->err was set by terra_png_error */
  png_set_read_fn(c->png, c, terra_png_read_data);
  png_set_sig_bytes(c->png, 8);
  png_read_info(c->png, c->info);
  png_uint_32 w, h;
  int depth, color, interlace;
  png_get_IHDR(c->png, c->info, &w, &h, &depth, &color, &interlace, NULL, NULL);
  if (depth != 16 || color != PNG_COLOR_TYPE_GRAY) {
    snprintf(c->err, c->err_size, "%s: %d-bit %s: expected a 16-bit greyscale PNG", c->path,
             depth, terra_png_color_name(color));
    return -1;
  }
  if (w < 2 || h < 2) {
    snprintf(c->err, c->err_size, "%s: %lu x %lu pixels: expected at least 2 x 2", c->path,
             (unsigned long)w, (unsigned long)h);
    return -1;
  }
  if ((double)w * (double)h > (double)TERRA_DEM_MAX_NODES) {
    snprintf(c->err, c->err_size, "%s: %lu x %lu pixels: expected at most %lu pixels", c->path,
             (unsigned long)w, (unsigned long)h, (unsigned long)TERRA_DEM_MAX_NODES);
    return -1;
  }
  if (interlace != PNG_INTERLACE_NONE) png_set_interlace_handling(c->png);
  png_read_update_info(c->png, c->info);
  size_t rowbytes = png_get_rowbytes(c->png, c->info);
  if (rowbytes != 2 * (size_t)w) {
    snprintf(c->err, c->err_size, "%s: %lu bytes a row: expected %lu", c->path,
             (unsigned long)rowbytes, 2 * (unsigned long)w);
    return -1;
  }
  size_t n = (size_t)w * (size_t)h;
  c->pix = malloc(2 * n);
  c->rows = malloc((size_t)h * sizeof *c->rows);
  c->z = malloc(n * sizeof *c->z);
  if (!c->pix || !c->rows || !c->z) {
    snprintf(c->err, c->err_size, "%s: out of memory for %lu x %lu pixels", c->path,
             (unsigned long)w, (unsigned long)h);
    return -1;
  }
  for (size_t r = 0; r < h; r++) c->rows[r] = c->pix + r * rowbytes;
  png_read_image(c->png, c->rows);
  png_read_end(c->png, NULL);
  c->nx = (int)w;
  c->ny = (int)h;
  /* image row r (top first) is grid row ny - 1 - r (lowest y first) */
  double scale = c->range_m / 65535.0;
  for (size_t r = 0; r < h; r++) {
    const png_byte *src = c->rows[r];
    float *dst = c->z + ((size_t)h - 1 - r) * (size_t)w;
    for (size_t i = 0; i < w; i++) {
      unsigned grey = ((unsigned)src[2 * i] << 8) | src[2 * i + 1];
      dst[i] = (float)(c->z0_m + grey * scale);
    }
  }
  return 0;
}

int terra_dem_load_png(const char *path, double cell_m, double z0_m, double range_m,
                       TerraDem *out, char *err, size_t err_size) {
  terra_dem_clear(out);
  if (!(cell_m > 0) || !isfinite(cell_m)) {
    snprintf(err, err_size, "%s: cell_m %g: expected a finite value > 0 m", path, cell_m);
    return -1;
  }
  if (!(range_m >= 0) || !isfinite(range_m)) {
    snprintf(err, err_size, "%s: range_m %g: expected a finite value >= 0 m", path, range_m);
    return -1;
  }
  if (!isfinite(z0_m)) {
    snprintf(err, err_size, "%s: z0_m %g: expected a finite height [m]", path, z0_m);
    return -1;
  }
  TerraPngRead c;
  memset(&c, 0, sizeof c);
  c.path = path;
  c.z0_m = z0_m;
  c.range_m = range_m;
  c.err = err;
  c.err_size = err_size;
  int rc = -1;
  c.fp = fopen(path, "rb");
  if (!c.fp) {
    snprintf(err, err_size, "%s: cannot open: %s: expected a readable 16-bit greyscale PNG",
             path, strerror(errno));
    return -1;
  }
  png_byte sig[8];
  size_t got = fread(sig, 1, sizeof sig, c.fp);
  if (got != sizeof sig && ferror(c.fp)) {
    snprintf(err, err_size, "%s: cannot read: %s", path, strerror(errno));
    goto done;
  }
  if (got != sizeof sig || png_sig_cmp(sig, 0, sizeof sig) != 0) {
    snprintf(err, err_size, "%s: not a PNG file (no PNG signature): expected a 16-bit "
             "greyscale PNG", path);
    goto done;
  }
  c.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &c, terra_png_error, terra_png_warning);
  if (c.png) c.info = png_create_info_struct(c.png);
  if (!c.png || !c.info) {
    snprintf(err, err_size, "%s: out of memory for the PNG reader", path);
    goto done;
  }
  rc = terra_png_read(&c);
done:
  if (c.png) png_destroy_read_struct(&c.png, c.info ? &c.info : NULL, NULL);
  fclose(c.fp);
  free(c.rows);
  free(c.pix);
  if (rc == 0) {
    out->nx = c.nx;
    out->ny = c.ny;
    out->cell_m = cell_m;
    out->z = c.z;
  } else {
    free(c.z);
  }
  return rc;
}

/* the CSV reader: grows one float array row by row */
typedef struct TerraCsvGrid {
  float *z;
  size_t n, cap;
} TerraCsvGrid;

static int terra_csv_push(TerraCsvGrid *g, float v) {
  if (g->n == g->cap) {
    size_t cap = g->cap ? 2 * g->cap : 1024;
    float *z = realloc(g->z, cap * sizeof *z);
    if (!z) return -1;
    g->z = z;
    g->cap = cap;
  }
  g->z[g->n++] = v;
  return 0;
}

static int terra_csv_space(char ch) {
  return ch == ' ' || ch == '\t' || ch == '\r' || ch == '\n' || ch == '\v' || ch == '\f';
}

/* parses one line (len bytes, may hold NULs) of comma-separated numbers onto g; returns the
 * count of values, or -1 with err */
static long terra_csv_line(TerraCsvGrid *g, const char *path, long lineno, const char *line,
                           size_t len, char *err, size_t err_size) {
  long col = 0;
  size_t pos = 0;
  for (;;) {
    size_t end = pos;
    while (end < len && line[end] != ',') end++;
    col++;
    /* the field is [a, b) without surrounding blanks */
    size_t a = pos, b = end;
    while (a < b && terra_csv_space(line[a])) a++;
    while (b > a && terra_csv_space(line[b - 1])) b--;
    if (a == b) {
      snprintf(err, err_size, "%s: line %ld: column %ld: empty value: expected a number [m]",
               path, lineno, col);
      return -1;
    }
    char field[64];
    size_t flen = b - a;
    int fits = flen < sizeof field;
    if (fits) {
      memcpy(field, line + a, flen);
      field[flen] = '\0';
    }
    char *stop = NULL;
    errno = 0;
    double v = fits ? strtod(field, &stop) : 0;
    if (!fits || stop != field + flen || memchr(line + a, '\0', flen)) {
      snprintf(err, err_size, "%s: line %ld: column %ld: \"%.*s%s\": expected a number [m]",
               path, lineno, col, (int)(flen < 24 ? flen : 24), line + a, flen < 24 ? "" : "...");
      return -1;
    }
    if (!isfinite(v) || fabs(v) > FLT_MAX) {
      snprintf(err, err_size, "%s: line %ld: column %ld: %s: expected a finite height [m]", path,
               lineno, col, field);
      return -1;
    }
    if (g->n >= TERRA_DEM_MAX_NODES) {
      snprintf(err, err_size, "%s: line %ld: more than %lu values: expected at most that many",
               path, lineno, (unsigned long)TERRA_DEM_MAX_NODES);
      return -1;
    }
    if (terra_csv_push(g, (float)v) != 0) {
      snprintf(err, err_size, "%s: line %ld: out of memory after %lu values", path, lineno,
               (unsigned long)g->n);
      return -1;
    }
    if (end >= len) return col;
    pos = end + 1;
  }
}

int terra_dem_load_csv(const char *path, double cell_m, TerraDem *out, char *err,
                       size_t err_size) {
  terra_dem_clear(out);
  if (!(cell_m > 0) || !isfinite(cell_m)) {
    snprintf(err, err_size, "%s: cell_m %g: expected a finite value > 0 m", path, cell_m);
    return -1;
  }
  FILE *fp = fopen(path, "r");
  if (!fp) {
    snprintf(err, err_size, "%s: cannot open: %s: expected a readable CSV grid of heights",
             path, strerror(errno));
    return -1;
  }
  TerraCsvGrid g = {NULL, 0, 0};
  char *line = NULL;
  size_t line_cap = 0;
  long lineno = 0, first_line = 0, nx = 0, ny = 0;
  int rc = -1;
  ssize_t got;
  while ((got = getline(&line, &line_cap, fp)) >= 0) {
    lineno++;
    size_t len = (size_t)got, a = 0;
    while (a < len && terra_csv_space(line[a])) a++;
    if (a == len || line[a] == '#') continue;  /* blank line or comment */
    long count = terra_csv_line(&g, path, lineno, line, len, err, err_size);
    if (count < 0) goto done;
    if (ny == 0) {
      nx = count;
      first_line = lineno;
    } else if (count != nx) {
      snprintf(err, err_size, "%s: line %ld: %ld values: expected %ld like line %ld", path,
               lineno, count, nx, first_line);
      goto done;
    }
    ny++;
  }
  if (ferror(fp)) {
    snprintf(err, err_size, "%s: cannot read: %s", path, strerror(errno));
    goto done;
  }
  if (ny == 0) {
    snprintf(err, err_size, "%s: no values: expected lines of comma-separated heights [m]",
             path);
    goto done;
  }
  if (nx < 2 || ny < 2) {
    snprintf(err, err_size, "%s: %ld values x %ld lines: expected at least 2 x 2", path, nx, ny);
    goto done;
  }
  /* the first line is the highest y: reverse the rows, so row 0 is the lowest */
  for (long j = 0; j < ny / 2; j++) {
    float *p = g.z + (size_t)j * (size_t)nx, *q = g.z + (size_t)(ny - 1 - j) * (size_t)nx;
    for (long i = 0; i < nx; i++) {
      float t = p[i];
      p[i] = q[i];
      q[i] = t;
    }
  }
  out->nx = (int)nx;
  out->ny = (int)ny;
  out->cell_m = cell_m;
  out->z = g.z;
  g.z = NULL;
  rc = 0;
done:
  free(line);
  free(g.z);
  fclose(fp);
  return rc;
}

void terra_relief_add_dem(TerraHeightfield *hf, const TerraDem *d, double x0, double y0) {
  if (!d || !d->z || d->nx < 2 || d->ny < 2 || !(d->cell_m > 0)) return;
  /* positions within 1e-9 cells of the model's edge count as on it (rounding of x0 + i cell) */
  const double eps = 1e-9, umax = d->nx - 1, vmax = d->ny - 1;
  size_t dnx = (size_t)d->nx;
  for (int j = 0; j < hf->ny; j++) {
    double v = (hf->y0 + j * hf->cell_m - y0) / d->cell_m;
    if (!(v >= -eps && v <= vmax + eps)) continue;
    v = v < 0 ? 0 : v > vmax ? vmax : v;
    int j0 = (int)v;
    if (j0 > d->ny - 2) j0 = d->ny - 2;
    double fv = v - j0;
    const float *r0 = d->z + (size_t)j0 * dnx, *r1 = r0 + dnx;
    float *h = hf->h + (size_t)j * (size_t)hf->nx;
    for (int i = 0; i < hf->nx; i++) {
      double u = (hf->x0 + i * hf->cell_m - x0) / d->cell_m;
      if (!(u >= -eps && u <= umax + eps)) continue;
      u = u < 0 ? 0 : u > umax ? umax : u;
      int i0 = (int)u;
      if (i0 > d->nx - 2) i0 = d->nx - 2;
      double fu = u - i0;
      double z = (1 - fv) * ((1 - fu) * r0[i0] + fu * r0[i0 + 1]) +
                 fv * ((1 - fu) * r1[i0] + fu * r1[i0 + 1]);
      h[i] = (float)((double)h[i] + z);
    }
  }
}
