/* test_plot.c - the plot module: every kind's figure has its size and drawn content, data
 * land where the axes say, and bad input fails with a message and no file.
 *
 *   test_plot CASE DATA_DIR OUT_DIR
 *
 * DATA_DIR is tests/plot/data (the sample files), OUT_DIR a scratch folder. */
#include <cairo.h>
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "ensure.h"
#include "plot.h"

static const char *data_dir, *out_dir;

static const char *path_in(const char *dir, const char *name) {
  static char buf[8][1200];
  static int k = 0;
  k = (k + 1) % 8;
  snprintf(buf[k], sizeof buf[k], "%s/%s", dir, name);
  return buf[k];
}

static void write_file(const char *path, const char *text) {
  FILE *f = fopen(path, "w");
  if (!f) {
    fprintf(stderr, "cannot write %s: %s\n", path, strerror(errno));
    exit(EXIT_FAILURE);
  }
  fputs(text, f);
  fclose(f);
}

typedef struct Image {
  cairo_surface_t *s;
  int w, h, stride;
  const unsigned char *px;
} Image;

static int image_load(const char *path, Image *im) {
  im->s = cairo_image_surface_create_from_png(path);
  if (cairo_surface_status(im->s) != CAIRO_STATUS_SUCCESS) {
    fprintf(stderr, "%s: not a readable PNG (%s)\n", path, cairo_status_to_string(cairo_surface_status(im->s)));
    cairo_surface_destroy(im->s);
    im->s = NULL;
    return -1;
  }
  cairo_surface_flush(im->s);
  im->w = cairo_image_surface_get_width(im->s);
  im->h = cairo_image_surface_get_height(im->s);
  im->stride = cairo_image_surface_get_stride(im->s);
  im->px = cairo_image_surface_get_data(im->s);
  return 0;
}

static void image_free(Image *im) {
  if (im->s) cairo_surface_destroy(im->s);
  im->s = NULL;
}

/* the colour at a pixel, 0..255 each */
static void pixel(const Image *im, int x, int y, int rgb[3]) {
  if (x < 0 || y < 0 || x >= im->w || y >= im->h) {
    rgb[0] = rgb[1] = rgb[2] = -1000;
    return;
  }
  uint32_t v = *(const uint32_t *)(im->px + (size_t)y * im->stride + (size_t)x * 4);
  rgb[0] = (int)((v >> 16) & 255);
  rgb[1] = (int)((v >> 8) & 255);
  rgb[2] = (int)(v & 255);
}

/* the smallest colour distance to want within r pixels of (x, y) */
static double nearest_colour(const Image *im, double x, double y, int r, const int want[3]) {
  double best = 1e9;
  int cx = (int)floor(x), cy = (int)floor(y);
  for (int j = cy - r; j <= cy + r; j++)
    for (int i = cx - r; i <= cx + r; i++) {
      int c[3];
      pixel(im, i, j, c);
      double d = sqrt(pow(c[0] - want[0], 2) + pow(c[1] - want[1], 2) + pow(c[2] - want[2], 2));
      if (d < best) best = d;
    }
  return best;
}

/* the share of pixels that are not the white background */
static double ink_share(const Image *im) {
  long n = 0;
  for (int y = 0; y < im->h; y++)
    for (int x = 0; x < im->w; x++) {
      int c[3];
      pixel(im, x, y, c);
      n += c[0] < 245 || c[1] < 245 || c[2] < 245;
    }
  return (double)n / ((double)im->w * im->h);
}

/* distinct coloured (saturated) pixels exist: the data, not only black text */
static long coloured_pixels(const Image *im) {
  long n = 0;
  for (int y = 0; y < im->h; y++)
    for (int x = 0; x < im->w; x++) {
      int c[3];
      pixel(im, x, y, c);
      int mx = c[0] > c[1] ? (c[0] > c[2] ? c[0] : c[2]) : (c[1] > c[2] ? c[1] : c[2]);
      int mn = c[0] < c[1] ? (c[0] < c[2] ? c[0] : c[2]) : (c[1] < c[2] ? c[1] : c[2]);
      n += mx - mn > 60;
    }
  return n;
}

static double px_of(const PlotPanelInfo *p, double x) {
  return p->left + (x - p->xmin) / (p->xmax - p->xmin) * (p->right - p->left);
}
static double py_of(const PlotPanelInfo *p, double y) {
  return p->bottom - (y - p->ymin) / (p->ymax - p->ymin) * (p->bottom - p->top);
}

static int file_exists(const char *p) {
  struct stat st;
  return stat(p, &st) == 0;
}

/* ---- every kind: size, content, default and requested sizes ------------------------------- */

static void check_kind(PlotKind kind, const char *input, int w, int h, int min_panels) {
  char out[1200], err[1024];
  snprintf(out, sizeof out, "%s/kind_%s_%dx%d.png", out_dir, plot_kind_name(kind), w, h);
  PlotOptions o = plot_options_default();
  o.width = w;
  o.height = h;
  PlotInfo info;
  int rc = plot_draw(kind, input, out, &o, &info, err, sizeof err);
  if (rc) fprintf(stderr, "%s: %s\n", plot_kind_name(kind), err);
  ENSURE(rc == PLOT_OK);
  int dw, dh;
  plot_default_size(kind, &dw, &dh);
  int ww = w ? w : dw, hh = h ? h : dh;
  if (kind == PLOT_FRONT && !w && !h && info.npanel > 1) ww = hh = 1000; /* the matrix is square */
  Image im = {0};
  ENSURE(image_load(out, &im) == 0);
  if (!im.s) return;
  ENSURE(im.w == ww && im.h == hh);
  ENSURE(info.width == ww && info.height == hh);
  ENSURE(info.npanel >= min_panels);
  /* drawn: text, axes and data cover a part of the page, coloured data among them */
  double share = ink_share(&im);
  if (!(share > 0.03 && share < 0.9)) fprintf(stderr, "%s: ink share %.3f\n", plot_kind_name(kind), share);
  ENSURE(share > 0.03 && share < 0.9);
  ENSURE(coloured_pixels(&im) > 500);
  /* every panel lies inside the figure */
  for (int i = 0; i < info.npanel; i++) {
    const PlotPanelInfo *p = &info.panel[i];
    ENSURE(p->left >= 0 && p->right <= ww && p->top >= 0 && p->bottom <= hh);
    ENSURE(p->left <= p->right && p->top < p->bottom);
  }
  image_free(&im);
}

static int case_kinds(void) {
  const char *tel = path_in(data_dir, "telemetry.csv"), *wheel = path_in(data_dir, "wheel.csv");
  const char *o2 = path_in(data_dir, "optim2"), *o3 = path_in(data_dir, "optim3");
  const char *map = path_in(data_dir, "map"), *bars = path_in(data_dir, "bars.csv");
  /* telemetry: 4 per-wheel panels and the two stability measures */
  check_kind(PLOT_TELEMETRY, tel, 0, 0, 6);
  check_kind(PLOT_TELEMETRY, tel, 640, 900, 6);
  check_kind(PLOT_WHEEL, wheel, 0, 0, 2);
  check_kind(PLOT_WHEEL, wheel, 800, 500, 2);
  check_kind(PLOT_FRONT, o2, 0, 0, 1);
  check_kind(PLOT_FRONT, o3, 0, 0, 3);
  check_kind(PLOT_FRONT, o3, 1400, 1000, 3);
  check_kind(PLOT_PARALLEL, o2, 0, 0, 5);
  check_kind(PLOT_PARALLEL, path_in(o3, "evaluations.csv"), 900, 500, 6);
  check_kind(PLOT_BARS, bars, 0, 0, 4);
  check_kind(PLOT_MAP, map, 0, 0, 2);
  check_kind(PLOT_MAP, path_in(map, "map.csv"), 700, 600, 2);
  check_kind(PLOT_HYPERVOLUME, o2, 0, 0, 3);
  check_kind(PLOT_HYPERVOLUME, path_in(o3, "history.csv"), 600, 400, 3);
  return ENSURE_DONE();
}

/* ---- data where the axes say -------------------------------------------------------------- */

/* the Okabe-Ito blue and orange as 8-bit values (plot/canvas.c) */
static const int BLUE[3] = {0, 114, 178}, ORANGE[3] = {230, 159, 0};

static int case_front_mapping(void) {
  /* feasible designs at (0, 0) and (10, 10), an infeasible one at (0, 10), one front design
   * at (2.5, 7.5): the frame spans 0..10 both ways */
  char dir[1200], out[1300], err[1024];
  snprintf(dir, sizeof dir, "%s/front_mapping", out_dir);
  mkdir(dir, 0777);
  write_file(path_in(dir, "search.json"),
             "{\"variables\": [{\"name\": \"r\", \"min\": 0, \"max\": 1}],"
             " \"objectives\": [{\"name\": \"f1\", \"sense\": \"min\"}, {\"name\": \"f2\", \"sense\": \"min\"}]}");
  write_file(path_in(dir, "evaluations.csv"), "index,generation,r,f1,f2,violation,outcome,reason\n"
                                              "0,0,0.1,0,0,0,completed,\n1,0,0.2,10,10,0,completed,\n"
                                              "2,0,0.3,0,10,0.5,completed,\"sinkage, too deep\"\n");
  write_file(path_in(dir, "pareto.csv"), "r,f1,f2,violation,outcome\n0.4,2.5,7.5,0,completed\n");
  snprintf(out, sizeof out, "%s/front.png", dir);
  PlotInfo info;
  int rc = plot_draw(PLOT_FRONT, dir, out, NULL, &info, err, sizeof err);
  if (rc) fprintf(stderr, "%s\n", err);
  ENSURE(rc == PLOT_OK);
  ENSURE(info.npanel == 1);
  const PlotPanelInfo *p = &info.panel[0];
  ENSURE_NEAR(p->xmin, 0, 1e-12);
  ENSURE_NEAR(p->xmax, 10, 1e-12);
  ENSURE_NEAR(p->ymin, 0, 1e-12);
  ENSURE_NEAR(p->ymax, 10, 1e-12);
  ENSURE(strcmp(p->xname, "f1") == 0 && strcmp(p->yname, "f2") == 0);
  Image im = {0};
  ENSURE(image_load(out, &im) == 0);
  if (!im.s) return ENSURE_DONE();
  /* the front's marker is orange at its centre (its outline is dark) */
  ENSURE(nearest_colour(&im, px_of(p, 2.5), py_of(p, 7.5), 0, ORANGE) < 12);
  /* a feasible design: blue at 55 % over the white page */
  int light_blue[3] = {(int)(0.45 * 255 + 0.55 * BLUE[0]), (int)(0.45 * 255 + 0.55 * BLUE[1]), (int)(0.45 * 255 + 0.55 * BLUE[2])};
  ENSURE(nearest_colour(&im, px_of(p, 0) + 2, py_of(p, 0) - 2, 0, light_blue) < 14);
  /* a point where nothing lies is background */
  int white[3] = {255, 255, 255};
  ENSURE(nearest_colour(&im, px_of(p, 7.1), py_of(p, 3.1), 0, white) < 1);
  /* the marker is where the data say, not elsewhere: no orange a quarter of the frame away */
  ENSURE(nearest_colour(&im, px_of(p, 5), py_of(p, 5), 3, ORANGE) > 60);
  image_free(&im);
  return ENSURE_DONE();
}

static int case_telemetry_mapping(void) {
  /* w1_slip rises from 0 to 1 over t 0..10, w2_slip falls from 1 to 0 */
  char csv[1200], out[1300], err[1024], text[8192];
  snprintf(csv, sizeof csv, "%s/ramp_telemetry.csv", out_dir);
  size_t k = (size_t)snprintf(text, sizeof text, "t,w1_slip,w2_slip,w1_contact\n");
  for (int i = 0; i <= 40; i++)
    k += (size_t)snprintf(text + k, sizeof text - k, "%.3f,%.4f,%.4f,soil\n", i * 0.25, i * 0.025, 1 - i * 0.025);
  write_file(csv, text);
  snprintf(out, sizeof out, "%s/ramp.png", out_dir);
  PlotOptions o = plot_options_default();
  o.columns = "slip";
  PlotInfo info;
  int rc = plot_draw(PLOT_TELEMETRY, csv, out, &o, &info, err, sizeof err);
  if (rc) fprintf(stderr, "%s\n", err);
  ENSURE(rc == PLOT_OK);
  ENSURE(info.npanel == 1);
  const PlotPanelInfo *p = &info.panel[0];
  ENSURE_NEAR(p->xmin, 0, 1e-12);
  ENSURE_NEAR(p->xmax, 10, 1e-12);
  ENSURE_NEAR(p->ymin, 0, 1e-12);
  ENSURE_NEAR(p->ymax, 1, 1e-12);
  Image im = {0};
  ENSURE(image_load(out, &im) == 0);
  if (!im.s) return ENSURE_DONE();
  /* wheel 1's line (blue) passes through (2.5, 0.25), wheel 2's (orange) through (2.5, 0.75);
   * within a pixel: the lines are antialiased */
  ENSURE(nearest_colour(&im, px_of(p, 2.5), py_of(p, 0.25), 1, BLUE) < 40);
  ENSURE(nearest_colour(&im, px_of(p, 2.5), py_of(p, 0.75), 1, ORANGE) < 40);
  /* and not through the other's place */
  ENSURE(nearest_colour(&im, px_of(p, 2.5), py_of(p, 0.75), 2, BLUE) > 80);
  ENSURE(nearest_colour(&im, px_of(p, 7.5), py_of(p, 0.75), 1, BLUE) < 40);
  image_free(&im);
  return ENSURE_DONE();
}

static int case_map_mapping(void) {
  /* a 3 x 3 grid, x 0, 1, 2 and y 0, 10, 20; the x = 0 column infeasible */
  char dir[1200], out[1300], err[1024];
  snprintf(dir, sizeof dir, "%s/map_mapping", out_dir);
  mkdir(dir, 0777);
  write_file(path_in(dir, "map.csv"), "a,b,cost,feasible,on_front\n"
                                      "0,0,5,0,0\n1,0,4,1,1\n2,0,3,1,0\n"
                                      "0,10,6,0,0\n1,10,5,1,0\n2,10,4,1,0\n"
                                      "0,20,7,0,0\n1,20,6,1,0\n2,20,9,1,0\n");
  snprintf(out, sizeof out, "%s/map.png", dir);
  PlotOptions o = plot_options_default();
  o.color = "feasible";
  PlotInfo info;
  int rc = plot_draw(PLOT_MAP, dir, out, &o, &info, err, sizeof err);
  if (rc) fprintf(stderr, "%s\n", err);
  ENSURE(rc == PLOT_OK);
  ENSURE(info.npanel == 1);
  const PlotPanelInfo *p = &info.panel[0];
  /* cells edge to edge: half a spacing beyond the outer grid values */
  ENSURE_NEAR(p->xmin, -0.5, 1e-9);
  ENSURE_NEAR(p->xmax, 2.5, 1e-9);
  ENSURE_NEAR(p->ymin, -5, 1e-9);
  ENSURE_NEAR(p->ymax, 25, 1e-9);
  Image im = {0};
  ENSURE(image_load(out, &im) == 0);
  if (im.s) {
    const int grey[3] = {219, 219, 222}, green[3] = {140, 204, 179}, ink[3] = {13, 13, 20};
    ENSURE(nearest_colour(&im, px_of(p, 0.1), py_of(p, 10.5), 0, grey) < 4);
    ENSURE(nearest_colour(&im, px_of(p, 2.1), py_of(p, 19), 0, green) < 4);
    ENSURE(nearest_colour(&im, px_of(p, 1.2), py_of(p, 11), 0, green) < 4);
    /* S is the cell (1, 0): its boundary runs along x = 0.5 between y -5 and 5 */
    ENSURE(nearest_colour(&im, px_of(p, 0.5), py_of(p, 0), 1, ink) < 30);
    ENSURE(nearest_colour(&im, px_of(p, 0.5), py_of(p, 15), 1, ink) > 100);
    image_free(&im);
  }
  /* coloured by an objective: the lowest feasible cost at the dark end, the highest at the
   * yellow end of the colour map */
  snprintf(out, sizeof out, "%s/map_cost.png", dir);
  o.color = "cost";
  rc = plot_draw(PLOT_MAP, dir, out, &o, &info, err, sizeof err);
  ENSURE(rc == PLOT_OK);
  if (!rc && image_load(out, &im) == 0) {
    p = &info.panel[0];
    const int dark[3] = {68, 1, 84}, yellow[3] = {253, 231, 37};
    ENSURE(nearest_colour(&im, px_of(p, 2.1), py_of(p, 1), 0, dark) < 6);
    ENSURE(nearest_colour(&im, px_of(p, 2.1), py_of(p, 21), 0, yellow) < 6);
    ENSURE(info.npanel == 2); /* the colour bar */
    ENSURE_NEAR(info.panel[1].ymin, 3, 1e-9);
    ENSURE_NEAR(info.panel[1].ymax, 9, 1e-9);
    image_free(&im);
  }
  return ENSURE_DONE();
}

static int case_other_mappings(void) {
  char dir[1200], out[1300], err[1024];
  PlotInfo info;
  /* hypervolume rising linearly: 0..10 over 0..100 evaluations */
  snprintf(dir, sizeof dir, "%s/hv_mapping", out_dir);
  mkdir(dir, 0777);
  write_file(path_in(dir, "history.csv"), "generation,evaluations,hypervolume\n0,0,0\n1,25,2.5\n2,50,5\n3,75,7.5\n4,100,10\n");
  snprintf(out, sizeof out, "%s/hv.png", dir);
  int rc = plot_draw(PLOT_HYPERVOLUME, dir, out, NULL, &info, err, sizeof err);
  if (rc) fprintf(stderr, "%s\n", err);
  ENSURE(rc == PLOT_OK);
  ENSURE(info.npanel == 1);
  Image im = {0};
  if (!rc && image_load(out, &im) == 0) {
    const PlotPanelInfo *p = &info.panel[0];
    ENSURE_NEAR(p->xmax, 100, 1e-9);
    ENSURE_NEAR(p->ymax, 10, 1e-9);
    ENSURE(nearest_colour(&im, px_of(p, 37.5), py_of(p, 3.75), 1, BLUE) < 40);
    image_free(&im);
  }
  /* parallel coordinates: one axis per variable and objective, variables over their bounds */
  const char *o3 = path_in(data_dir, "optim3");
  snprintf(out, sizeof out, "%s/parallel.png", out_dir);
  rc = plot_draw(PLOT_PARALLEL, o3, out, NULL, &info, err, sizeof err);
  ENSURE(rc == PLOT_OK);
  ENSURE(info.npanel == 6);
  ENSURE(strcmp(info.panel[0].yname, "wheel_radius") == 0);
  ENSURE_NEAR(info.panel[0].ymin, 0.10, 1e-12);
  ENSURE_NEAR(info.panel[0].ymax, 0.20, 1e-12);
  ENSURE(strcmp(info.panel[5].yname, "static_stability_deg") == 0);
  for (int i = 0; i < info.npanel; i++) ENSURE(info.panel[i].left == info.panel[i].right);
  /* --columns picks the axes */
  PlotOptions o = plot_options_default();
  o.columns = "avg_power_W,wheel_width";
  rc = plot_draw(PLOT_PARALLEL, o3, out, &o, &info, err, sizeof err);
  ENSURE(rc == PLOT_OK && info.npanel == 2);
  ENSURE(strcmp(info.panel[1].yname, "wheel_width") == 0);
  /* bars start at zero and reach the largest value */
  snprintf(out, sizeof out, "%s/bars.png", out_dir);
  o = plot_options_default();
  o.columns = "mass_kg";
  rc = plot_draw(PLOT_BARS, path_in(data_dir, "bars.csv"), out, &o, &info, err, sizeof err);
  ENSURE(rc == PLOT_OK && info.npanel == 1);
  ENSURE(info.panel[0].ymin == 0 && info.panel[0].ymax >= 270);
  ENSURE_NEAR(info.panel[0].xmax, 4, 0); /* four cases */
  return ENSURE_DONE();
}

/* ---- SVG ---------------------------------------------------------------------------------- */

static int case_svg(void) {
  char out[1200], err[1024];
  snprintf(out, sizeof out, "%s/front.svg", out_dir);
  PlotOptions o = plot_options_default();
  o.width = 640;
  o.height = 480;
  int rc = plot_draw(PLOT_FRONT, path_in(data_dir, "optim2"), out, &o, NULL, err, sizeof err);
  ENSURE(rc == PLOT_OK);
  FILE *f = fopen(out, "rb");
  ENSURE(f != NULL);
  if (!f) return ENSURE_DONE();
  static char text[1 << 20];
  size_t n = fread(text, 1, sizeof text - 1, f);
  fclose(f);
  text[n] = 0;
  ENSURE(strncmp(text, "<?xml", 5) == 0);
  ENSURE(strstr(text, "<svg") != NULL);
  ENSURE(strstr(text, "width=\"640pt\"") != NULL && strstr(text, "height=\"480pt\"") != NULL);
  ENSURE(strstr(text, "</svg>") != NULL);
  /* the data are paths, the text glyphs */
  ENSURE(strstr(text, "<path") != NULL);
  return ENSURE_DONE();
}

/* ---- bad input ---------------------------------------------------------------------------- */

static void expect_fail(PlotKind kind, const char *input, const char *out, const PlotOptions *o,
                        int want, const char *s1, const char *s2) {
  char err[2048] = "";
  unlink(out);
  int rc = plot_draw(kind, input, out, o, NULL, err, sizeof err);
  if (rc != want || !strstr(err, s1) || (s2 && !strstr(err, s2)))
    fprintf(stderr, "%s %s: rc %d (want %d): %s\n", plot_kind_name(kind), input, rc, want, err);
  ENSURE(rc == want);
  ENSURE(strstr(err, s1) != NULL);
  if (s2) ENSURE(strstr(err, s2) != NULL);
  ENSURE(strchr(err, '\n') == NULL);
  if (want == PLOT_ERR_INPUT) ENSURE(!file_exists(out));
}

static int case_bad_input(void) {
  char bad[1200], out[1300];
  snprintf(bad, sizeof bad, "%s/../bad", data_dir);
  snprintf(out, sizeof out, "%s/bad.png", out_dir);
  PlotOptions o = plot_options_default();
  expect_fail(PLOT_TELEMETRY, path_in(bad, "missing.csv"), out, &o, PLOT_ERR_INPUT, "missing.csv: cannot open", NULL);
  expect_fail(PLOT_TELEMETRY, path_in(bad, "empty.csv"), out, &o, PLOT_ERR_INPUT, "empty.csv: the file is empty", NULL);
  expect_fail(PLOT_TELEMETRY, path_in(bad, "header_only.csv"), out, &o, PLOT_ERR_INPUT, "header_only.csv", "no data rows");
  expect_fail(PLOT_TELEMETRY, path_in(bad, "text_cell.csv"), out, &o, PLOT_ERR_INPUT, "text_cell.csv: line 3, column \"w1_slip\": \"abc\"",
              "expected a finite number");
  expect_fail(PLOT_TELEMETRY, path_in(bad, "ragged.csv"), out, &o, PLOT_ERR_INPUT, "ragged.csv: line 3: 2 fields", "expected 3");
  expect_fail(PLOT_WHEEL, path_in(bad, "wheel_no_dpw.csv"), out, &o, PLOT_ERR_INPUT, "no column \"dp_over_w\"", "slip, sinkage_m, torque_Nm");
  expect_fail(PLOT_FRONT, path_in(bad, "no_search"), out, &o, PLOT_ERR_INPUT, "no search.json", "--objectives");
  expect_fail(PLOT_FRONT, path_in(bad, "bad_search"), out, &o, PLOT_ERR_INPUT, "search.json: $: malformed JSON", NULL);
  expect_fail(PLOT_MAP, path_in(data_dir, "optim2"), out, &o, PLOT_ERR_INPUT, "map.csv: no such file", NULL);
  expect_fail(PLOT_BARS, path_in(data_dir, "wheel.csv"), out, &o, PLOT_ERR_INPUT, "no column \"design\"", NULL);
  o.columns = "no_such_quantity";
  expect_fail(PLOT_TELEMETRY, path_in(data_dir, "telemetry.csv"), out, &o, PLOT_ERR_INPUT, "no column \"no_such_quantity\"", NULL);
  o.columns = "contact";
  expect_fail(PLOT_TELEMETRY, path_in(data_dir, "telemetry.csv"), out, &o, PLOT_ERR_INPUT, "column \"w1_contact\"", "expected a finite number");
  o = plot_options_default();
  o.objectives = "a,b";
  o.columns = "a,zz";
  expect_fail(PLOT_PARALLEL, path_in(bad, "no_search"), out, &o, PLOT_ERR_INPUT, "\"zz\" is neither a variable nor an objective", NULL);
  o = plot_options_default();
  o.objectives = "a:best";
  expect_fail(PLOT_FRONT, path_in(bad, "no_search"), out, &o, PLOT_ERR_INPUT, "a:best", "NAME:max");
  o.objectives = "a,b";
  /* with --objectives the same folder draws */
  char err[1024];
  ENSURE(plot_draw(PLOT_FRONT, path_in(bad, "no_search"), out, &o, NULL, err, sizeof err) == PLOT_OK);
  /* output: a bad extension is bad usage; an unwritable place fails the run */
  o = plot_options_default();
  char jpg[1300];
  snprintf(jpg, sizeof jpg, "%s/bad.jpg", out_dir);
  expect_fail(PLOT_WHEEL, path_in(data_dir, "wheel.csv"), jpg, &o, PLOT_ERR_INPUT, "bad.jpg: unknown figure format", ".png or .svg");
  char nowhere[1300];
  snprintf(nowhere, sizeof nowhere, "%s/no_such_folder/wheel.png", out_dir);
  expect_fail(PLOT_WHEEL, path_in(data_dir, "wheel.csv"), nowhere, &o, PLOT_ERR_OUTPUT, "wheel.png: cannot write the figure", NULL);
  /* the optimizer's set of figures */
  ENSURE(plot_optim_dir(path_in(bad, "no_such_dir"), err, sizeof err) == PLOT_ERR_INPUT);
  return ENSURE_DONE();
}

static int case_optim_dir(void) {
  /* a copy of a sample folder gets its plots/ */
  char dir[1200], cmd[4000], err[1024];
  snprintf(dir, sizeof dir, "%s/optim_dir", out_dir);
  snprintf(cmd, sizeof cmd, "rm -rf '%s' && mkdir -p '%s' && cp '%s'/optim3/* '%s'/map/map.csv '%s'/", dir, dir, data_dir,
           data_dir, dir);
  ENSURE(system(cmd) == 0);
  int rc = plot_optim_dir(dir, err, sizeof err);
  if (rc) fprintf(stderr, "%s\n", err);
  ENSURE(rc == PLOT_OK);
  const char *names[] = {"front.png", "parallel.png", "hypervolume.png", "map.png"};
  for (int i = 0; i < 4; i++) {
    char p[1300];
    snprintf(p, sizeof p, "%s/plots/%s", dir, names[i]);
    Image im = {0};
    ENSURE(image_load(p, &im) == 0);
    if (im.s) ENSURE(coloured_pixels(&im) > 500);
    image_free(&im);
  }
  return ENSURE_DONE();
}

/* ---- choice variables: their names at their ticks ------------------------------------------ */

/* an optimizer folder with a choice of soils whose names search.json lists in another order
 * than the files first hold them, and whose Pareto design is the last listed */
static void write_choice_search(const char *dir, const char *extra_row) {
  mkdir(dir, 0777);
  write_file(path_in(dir, "search.json"),
             "{\"variables\": [{\"name\": \"wheel_radius\", \"type\": \"continuous\", \"min\": 0.1, \"max\": 0.2},\n"
             " {\"name\": \"soil\", \"type\": \"choice\", \"values\": [\"mars_simulant\", \"lete_sand\", \"dry_sand\"]}],\n"
             " \"objectives\": [{\"name\": \"mass_kg\", \"sense\": \"min\"}, {\"name\": \"avg_power_W\", \"sense\": \"min\"}]}\n");
  char rows[1024];
  snprintf(rows, sizeof rows, "index,generation,wheel_radius,soil,mass_kg,avg_power_W,violation,outcome,reason\n"
                              "0,0,0.11,lete_sand,200,3,0,completed,\n"
                              "1,0,0.19,mars_simulant,260,2,0,completed,\n"
                              "2,0,0.15,dry_sand,180,1,0,completed,\n%s", extra_row);
  write_file(path_in(dir, "evaluations.csv"), rows);
  write_file(path_in(dir, "pareto.csv"), "wheel_radius,soil,mass_kg,avg_power_W,violation,outcome\n"
                                         "0.15,dry_sand,180,1,0,completed\n");
}

static int case_choices(void) {
  char dir[1200], out[1300], err[1024];
  PlotInfo info;
  snprintf(dir, sizeof dir, "%s/choices", out_dir);
  write_choice_search(dir, "");
  /* parallel coordinates: the soil axis has the names in search.json's order, bottom to top */
  snprintf(out, sizeof out, "%s/parallel.png", dir);
  int rc = plot_draw(PLOT_PARALLEL, dir, out, NULL, &info, err, sizeof err);
  if (rc) fprintf(stderr, "%s\n", err);
  ENSURE(rc == PLOT_OK && info.npanel == 4);
  const PlotPanelInfo *p = &info.panel[1];
  ENSURE(strcmp(p->yname, "soil") == 0);
  if (strcmp(p->yticks, "mars_simulant\nlete_sand\ndry_sand") != 0)
    fprintf(stderr, "soil axis ticks: \"%s\"\n", p->yticks);
  ENSURE(strcmp(p->yticks, "mars_simulant\nlete_sand\ndry_sand") == 0);
  ENSURE_NEAR(p->ymin, 0, 0);
  ENSURE_NEAR(p->ymax, 2, 0);
  /* the numbers' axes keep numbers */
  ENSURE(strcmp(info.panel[0].yticks, "0.100\n0.125\n0.150\n0.175\n0.200") == 0);
  Image im = {0};
  if (!rc && image_load(out, &im) == 0) {
    /* the Pareto design (orange) leaves the soil axis at dry_sand, at its top, not at the
     * bottom where pareto.csv's first name would number it */
    ENSURE(nearest_colour(&im, p->left + 2, py_of(p, 2), 3, ORANGE) < 40);
    ENSURE(nearest_colour(&im, p->left + 2, py_of(p, 0), 3, ORANGE) > 100);
    image_free(&im);
  }
  /* --columns with the choice */
  PlotOptions o = plot_options_default();
  o.columns = "soil,mass_kg";
  snprintf(out, sizeof out, "%s/parallel_columns.png", dir);
  rc = plot_draw(PLOT_PARALLEL, dir, out, &o, &info, err, sizeof err);
  ENSURE(rc == PLOT_OK && info.npanel == 2 && strcmp(info.panel[0].yticks, "mars_simulant\nlete_sand\ndry_sand") == 0);
  /* a name search.json does not list */
  char bad[1200];
  snprintf(bad, sizeof bad, "%s/choices_unlisted", out_dir);
  write_choice_search(bad, "3,1,0.12,clay,190,2,0,completed,\n");
  snprintf(out, sizeof out, "%s/parallel.png", bad);
  expect_fail(PLOT_PARALLEL, bad, out, NULL, PLOT_ERR_INPUT,
              "evaluations.csv: line 5, column \"soil\": value \"clay\"",
              "expected one of the values search.json lists (mars_simulant, lete_sand, dry_sand)");

  /* a map over a radius and the soil: the soil's names under its rows, lete_sand infeasible */
  char map[1200];
  snprintf(map, sizeof map, "%s/choices_map", out_dir);
  mkdir(map, 0777);
  const char *rows = "wheel_radius,soil,mass_kg,feasible,on_front\n"
                     "0.1,lete_sand,200,0,0\n0.2,lete_sand,210,0,0\n"
                     "0.1,mars_simulant,220,1,1\n0.2,mars_simulant,230,1,0\n";
  write_file(path_in(map, "map.csv"), rows);
  unlink(path_in(map, "search.json")); /* of an earlier run */
  snprintf(out, sizeof out, "%s/map.png", map);
  o = plot_options_default();
  o.color = "feasible";
  /* without search.json: in the order the names first appear */
  rc = plot_draw(PLOT_MAP, map, out, &o, &info, err, sizeof err);
  if (rc) fprintf(stderr, "%s\n", err);
  ENSURE(rc == PLOT_OK && info.npanel == 1);
  ENSURE(strcmp(info.panel[0].yticks, "lete_sand\nmars_simulant") == 0);
  /* with the map's search.json: in its order */
  write_file(path_in(map, "search.json"),
             "{\"kind\": \"map\", \"variables\": [{\"name\": \"wheel_radius\", \"min\": 0.1, \"max\": 0.2, \"points\": 2},\n"
             " {\"name\": \"soil\", \"type\": \"choice\", \"values\": [\"mars_simulant\", \"lete_sand\"], \"points\": 2}],\n"
             " \"objectives\": [{\"name\": \"mass_kg\", \"sense\": \"min\"}], \"constraints\": []}\n");
  rc = plot_draw(PLOT_MAP, map, out, &o, &info, err, sizeof err);
  if (rc) fprintf(stderr, "%s\n", err);
  ENSURE(rc == PLOT_OK && info.npanel == 1);
  p = &info.panel[0];
  if (strcmp(p->yticks, "mars_simulant\nlete_sand") != 0) fprintf(stderr, "map soil ticks: \"%s\"\n", p->yticks);
  ENSURE(strcmp(p->yticks, "mars_simulant\nlete_sand") == 0);
  ENSURE_NEAR(p->ymin, -0.5, 1e-12);
  ENSURE_NEAR(p->ymax, 1.5, 1e-12);
  if (!rc && image_load(out, &im) == 0) {
    const int grey[3] = {219, 219, 222}, green[3] = {140, 204, 179};
    ENSURE(nearest_colour(&im, px_of(p, 0.12), py_of(p, 0.2), 0, green) < 4); /* mars_simulant */
    ENSURE(nearest_colour(&im, px_of(p, 0.12), py_of(p, 1.2), 0, grey) < 4);  /* lete_sand */
    image_free(&im);
  }
  /* --x soil: the names along the bottom */
  o.x = "soil";
  o.y = "wheel_radius";
  rc = plot_draw(PLOT_MAP, map, out, &o, &info, err, sizeof err);
  ENSURE(rc == PLOT_OK && strcmp(info.panel[0].xticks, "mars_simulant\nlete_sand") == 0);
  return ENSURE_DONE();
}

int main(int argc, char **argv) {
  if (argc != 4) {
    fprintf(stderr, "usage: %s CASE DATA_DIR OUT_DIR\n", argv[0]);
    return EXIT_FAILURE;
  }
  data_dir = argv[2];
  out_dir = argv[3];
  /* the folder and its parents (cases run in parallel on a fresh build tree) */
  char part[1024];
  for (size_t i = 1; out_dir[i - 1] && i < sizeof part; i++) {
    if (out_dir[i] != '/' && out_dir[i] != '\0') continue;
    snprintf(part, sizeof part, "%.*s", (int)i, out_dir);
    if (mkdir(part, 0777) && errno != EEXIST) {
      fprintf(stderr, "cannot create %s\n", part);
      return EXIT_FAILURE;
    }
  }
  const char *c = argv[1];
  if (strcmp(c, "kinds") == 0) return case_kinds();
  if (strcmp(c, "front_mapping") == 0) return case_front_mapping();
  if (strcmp(c, "telemetry_mapping") == 0) return case_telemetry_mapping();
  if (strcmp(c, "map_mapping") == 0) return case_map_mapping();
  if (strcmp(c, "other_mappings") == 0) return case_other_mappings();
  if (strcmp(c, "svg") == 0) return case_svg();
  if (strcmp(c, "bad_input") == 0) return case_bad_input();
  if (strcmp(c, "optim_dir") == 0) return case_optim_dir();
  if (strcmp(c, "choices") == 0) return case_choices();
  fprintf(stderr, "unknown case %s\n", c);
  return EXIT_FAILURE;
}
