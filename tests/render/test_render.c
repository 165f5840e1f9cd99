/* test_render.c - the renderer on known scenes: the chassis where the camera projects it, in
 * its colour; frames that are not blank and identical run to run; PNGs that read back equal;
 * the terrain mesh rebuilt only where the wheels dig; the writer thread's files.
 *
 *   test_render CASE OUTDIR     CASE: chassis, deterministic, png, terrain, writer */
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "ensure.h"
#include "render.h"
#include "render_internal.h"
#include "sim.h"
#include "view.h"

#define W 320
#define H 240

typedef struct Case {
  SimScenario *sc;
  SimRover *rv;
  SimSoilSet *soils;
  SimRun *run;
} Case;

static Case load(const char *scenario, double duration) {
  char path[1024], err[2048];
  Case c = {0};
  snprintf(path, sizeof path, "%s/scenarios/%s.json", ROVERLAB_ASSETS_BUILD, scenario);
  c.sc = sim_scenario_load(path, NULL, 0, NULL, err, sizeof err);
  if (!c.sc) fprintf(stderr, "%s\n", err), exit(1);
  if (sim_scenario_set(c.sc, SIM_SCENARIO_DURATION, duration, err, sizeof err))
    fprintf(stderr, "%s\n", err), exit(1);
  snprintf(path, sizeof path, "%s/rovers/exomars.json", ROVERLAB_ASSETS_BUILD);
  c.rv = sim_rover_load(path, NULL, 0, err, sizeof err);
  if (!c.rv) fprintf(stderr, "%s\n", err), exit(1);
  if (sim_scenario_soil(c.sc)[0]) {
    const char *dirs[] = {ROVERLAB_PLUGINS_BUILD, NULL};
    SimSoilSetRequest req = {.assets_dir = ROVERLAB_ASSETS_BUILD, .plugin_dirs = dirs};
    c.soils = sim_soil_set_load(c.sc, &req, err, sizeof err);
    if (!c.soils) fprintf(stderr, "%s\n", err), exit(1);
  }
  SimRunOptions opt = {.soils = c.soils};
  c.run = sim_run_create(c.rv, c.sc, &opt, err, sizeof err);
  if (!c.run) fprintf(stderr, "%s\n", err), exit(1);
  return c;
}

static void unload(Case *c) {
  sim_run_free(c->run);
  sim_soil_set_free(c->soils);
  sim_rover_free(c->rv);
  sim_scenario_free(c->sc);
}

static Render *renderer(const SimRun *run, int overlay) {
  char err[1024];
  RenderDef def = render_def_default();
  def.width = W, def.height = H, def.overlay = overlay, def.title = "test";
  Render *r = render_create(&def, err, sizeof err);
  if (!r) fprintf(stderr, "%s\n", err), exit(1);
  if (render_add_run(r, run, "exomars", err, sizeof err)) fprintf(stderr, "%s\n", err), exit(1);
  return r;
}

static void steps(SimRun *run, int n) {
  for (int i = 0; i < n; i++) sim_run_step(run);
}

/* the chassis' shape centre lands on a pixel of the chassis colour (its chromaticity: lit,
 * the colour is scaled by the light, not changed in hue) */
static void test_chassis(void) {
  Case c = load("flat_hard", 5);
  steps(c.run, 200);
  Render *r = renderer(c.run, 0);
  render_frame(r);
  SimViewBody b;
  sim_view_body(c.run, 0, &b);
  double centre[3], px[2];
  for (int k = 0; k < 3; k++)
    centre[k] = b.pos[k] + b.R[3 * k] * b.offset[0] + b.R[3 * k + 1] * b.offset[1] + b.R[3 * k + 2] * b.offset[2];
  ENSURE(render_project(r, 0, centre, px) == 0);
  ENSURE(px[0] > 0 && px[0] < W && px[1] > 0 && px[1] < H);
  unsigned char *rgb = malloc(W * H * 3);
  render_frame_rgb(r, rgb);
  float want[3];
  render_chassis_colour(0, want);
  double ws = want[0] + want[1] + want[2];
  /* the pixel and its 8 neighbours: the box is larger than 3 px across at this distance */
  for (int dy = -1; dy <= 1; dy++)
    for (int dx = -1; dx <= 1; dx++) {
      const unsigned char *p = rgb + 3 * ((size_t)((int)px[1] + dy) * W + (int)px[0] + dx);
      double s = p[0] + p[1] + p[2];
      ENSURE(s > 40); /* lit, not black */
      /* chromaticity within 0.04: lighting scales the three channels alike */
      for (int q = 0; q < 3; q++) ENSURE_NEAR(p[q] / s, want[q] / ws, 0.04);
    }
  /* a point well beside the rover is not the chassis colour (the ground) */
  double beside[3] = {centre[0], centre[1] - 2.0, 0};
  ENSURE(render_project(r, 0, beside, px) == 0);
  if (px[0] >= 0 && px[0] < W && px[1] >= 0 && px[1] < H) {
    const unsigned char *p = rgb + 3 * ((size_t)px[1] * W + (int)px[0]);
    ENSURE(p[2] < p[0]); /* ground: more red than blue; the chassis is blue */
  } else {
    ENSURE(!"the point beside the rover is in the frame");
  }
  free(rgb);
  render_free(r);
  unload(&c);
}

/* distinct colours in a frame, and the share of pixels unlike its corner */
static void frame_stats(const unsigned char *rgb, int *ncolour, double *busy) {
  static unsigned char seen[1 << 15];
  memset(seen, 0, sizeof seen);
  int n = 0;
  long diff = 0;
  for (long i = 0; i < (long)W * H; i++) {
    const unsigned char *p = rgb + 3 * i;
    int key = (p[0] >> 3) << 10 | (p[1] >> 3) << 5 | (p[2] >> 3);
    if (!seen[key]) seen[key] = 1, n++;
    if (abs(p[0] - rgb[0]) + abs(p[1] - rgb[1]) + abs(p[2] - rgb[2]) > 24) diff++;
  }
  *ncolour = n;
  *busy = (double)diff / ((double)W * H);
}

/* two renders of the same run give the same bytes; frames are not blank; they change as the
 * rover moves */
static void test_deterministic(void) {
  unsigned char *a[3], *b = malloc(W * H * 3);
  for (int pass = 0; pass < 2; pass++) {
    Case c = load("flat_soft", 5);
    Render *r = renderer(c.run, 1);
    for (int f = 0; f < 3; f++) {
      steps(c.run, 400);
      render_frame(r);
      if (pass == 0) {
        a[f] = malloc(W * H * 3);
        render_frame_rgb(r, a[f]);
        int nc;
        double busy;
        frame_stats(a[f], &nc, &busy);
        ENSURE(nc > 100);  /* shading, not a flat fill */
        ENSURE(busy > 0.3); /* most of the frame is unlike its top-left corner */
      } else {
        render_frame_rgb(r, b);
        ENSURE(memcmp(a[f], b, W * H * 3) == 0);
      }
    }
    render_free(r);
    unload(&c);
  }
  ENSURE(memcmp(a[0], a[2], W * H * 3) != 0);
  for (int f = 0; f < 3; f++) free(a[f]);
  free(b);
}

/* reads a PNG back: 8-bit RGB of the frame's size, the same bytes */
static int png_read(const char *path, unsigned char *rgb, int *w, int *h) {
  FILE *f = fopen(path, "rb");
  if (!f) return -1;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, NULL);
    fclose(f);
    return -1;
  }
  png_init_io(png, f);
  png_read_info(png, info);
  *w = (int)png_get_image_width(png, info);
  *h = (int)png_get_image_height(png, info);
  int ok = png_get_color_type(png, info) == PNG_COLOR_TYPE_RGB && png_get_bit_depth(png, info) == 8 &&
           *w == W && *h == H;
  if (ok)
    for (int y = 0; y < H; y++) png_read_row(png, rgb + (size_t)y * W * 3, NULL);
  png_destroy_read_struct(&png, &info, NULL);
  fclose(f);
  return ok ? 0 : -1;
}

static void test_png(const char *dir) {
  Case c = load("flat_hard", 5);
  steps(c.run, 100);
  Render *r = renderer(c.run, 1);
  render_frame(r);
  unsigned char *rgb = malloc(W * H * 3), *back = malloc(W * H * 3);
  render_frame_rgb(r, rgb);
  char path[1200], err[1400];
  snprintf(path, sizeof path, "%s/frame.png", dir);
  ENSURE(render_png_write(path, rgb, W, H, err, sizeof err) == 0);
  int w = 0, h = 0;
  ENSURE(png_read(path, back, &w, &h) == 0);
  ENSURE(memcmp(rgb, back, W * H * 3) == 0);
  /* an unwritable path fails with the file named */
  snprintf(path, sizeof path, "%s/no_such_folder/frame.png", dir);
  ENSURE(render_png_write(path, rgb, W, H, err, sizeof err) == -1);
  ENSURE(strstr(err, "no_such_folder/frame.png") != NULL);
  free(rgb);
  free(back);
  render_free(r);
  unload(&c);
}

/* the terrain: every tile built for the first frame, then only those the wheels changed */
static void test_terrain(void) {
  Case c = load("flat_soft", 8);
  Render *r = renderer(c.run, 0);
  render_frame(r);
  const RenderTerrain *t = &r->scene[0].terrain;
  long all = (long)t->ntx * t->nty;
  ENSURE(t->tiles_built == all);
  render_frame(r); /* nothing moved: nothing rebuilt */
  ENSURE(t->tiles_built == all);
  steps(c.run, 2000); /* the wheels settle and dig */
  render_frame(r);
  long rebuilt = t->tiles_built - all;
  ENSURE(rebuilt > 0);
  ENSURE(rebuilt < all);
  /* the frame's mesh equals the grid now */
  const TerraHeightfield *hf = sim_view_heightfield(c.run);
  ENSURE(memcmp(t->drawn, hf->h, (size_t)hf->nx * hf->ny * sizeof(float)) == 0);
  render_free(r);
  unload(&c);
}

/* the writer thread: queued frames land in their files, equal to the frames drawn */
static void test_writer(const char *dir) {
  Case c = load("flat_hard", 5);
  Render *r = renderer(c.run, 1);
  char err[1400], path[1200];
  RenderWriter *w = render_writer_create(r, err, sizeof err);
  ENSURE(w != NULL);
  unsigned char *want[4], *back = malloc(W * H * 3);
  for (int f = 0; f < 4; f++) {
    steps(c.run, 150);
    render_frame(r);
    want[f] = malloc(W * H * 3);
    render_frame_rgb(r, want[f]);
    snprintf(path, sizeof path, "%s/frame_%06d.png", dir, f + 1);
    ENSURE(render_writer_submit(w, path) == 0);
  }
  ENSURE(render_writer_finish(w, err, sizeof err) == 0);
  for (int f = 0; f < 4; f++) {
    int ww, hh;
    snprintf(path, sizeof path, "%s/frame_%06d.png", dir, f + 1);
    ENSURE(png_read(path, back, &ww, &hh) == 0);
    ENSURE(memcmp(want[f], back, W * H * 3) == 0);
    free(want[f]);
  }
  /* a frame that cannot be written is reported */
  snprintf(path, sizeof path, "%s/no_such_folder/frame.png", dir);
  ENSURE(render_writer_submit(w, path) == 0);
  ENSURE(render_writer_finish(w, err, sizeof err) == -1);
  ENSURE(strstr(err, "no_such_folder") != NULL);
  render_writer_free(w);
  free(back);
  render_free(r);
  unload(&c);
}

int main(int argc, char **argv) {
  if (argc < 3) {
    fprintf(stderr, "usage: %s chassis|deterministic|png|terrain|writer OUTDIR\n", argv[0]);
    return 2;
  }
  const char *dir = argv[2];
  mkdir(dir, 0755);
  if (strcmp(argv[1], "chassis") == 0) test_chassis();
  else if (strcmp(argv[1], "deterministic") == 0) test_deterministic();
  else if (strcmp(argv[1], "png") == 0) test_png(dir);
  else if (strcmp(argv[1], "terrain") == 0) test_terrain();
  else if (strcmp(argv[1], "writer") == 0) test_writer(dir);
  else {
    fprintf(stderr, "unknown case %s\n", argv[1]);
    return 2;
  }
  return ENSURE_DONE();
}
