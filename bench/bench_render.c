/* bench_render.c - frames per second of roverlab render on flat_soft (exomars), at 640x480
 * and 1280x720: drawing (GL + overlay, the terrain mesh update apart), PNG writing apart, and
 * the whole pipeline as `roverlab render` runs it (simulation at 30 frames per simulated
 * second, drawing, the writer thread). Also counts heap allocations (malloc is interposed)
 * in the simulation steps between frames and in drawing a frame.
 *
 *   bench_render [FRAMES] [OUTDIR]       (default 150 frames, /tmp/roverlab_bench_render) */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "benchutil.h"
#include "render.h"

extern void *__libc_malloc(size_t);
extern void *__libc_calloc(size_t, size_t);
extern void *__libc_realloc(void *, size_t);
extern void __libc_free(void *);

static long g_allocs = 0;
/* counts in the thread that simulates and draws only (not the PNG writer's, not Mesa's) */
static _Thread_local int g_counting = 0;

void *malloc(size_t n) {
  if (g_counting) g_allocs++;
  return __libc_malloc(n);
}
void *calloc(size_t a, size_t b) {
  if (g_counting) g_allocs++;
  return __libc_calloc(a, b);
}
void *realloc(void *p, size_t n) {
  if (g_counting) g_allocs++;
  return __libc_realloc(p, n);
}
void free(void *p) { __libc_free(p); }

static long allocs(void) { return g_allocs; }

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static void bench(int w, int h, int nframe, const char *dir) {
  char err[2048], path[1200];
  SimScenario *sc = bu_scenario("flat_soft", NULL, 0);
  SimRover *rv = bu_rover("exomars");
  SimSoilSet *soils = bu_soils(sc, NULL, NULL);
  SimRunOptions opt = {.soils = soils};
  SimRun *run = sim_run_create(rv, sc, &opt, err, sizeof err);
  if (!run) fprintf(stderr, "%s\n", err), exit(1);
  RenderDef def = render_def_default();
  def.width = w, def.height = h, def.title = "flat_soft";
  Render *r = render_create(&def, err, sizeof err);
  if (!r || render_add_run(r, run, "exomars", err, sizeof err)) fprintf(stderr, "%s\n", err), exit(1);
  RenderWriter *wr = render_writer_create(r, err, sizeof err);
  if (!wr) fprintf(stderr, "%s\n", err), exit(1);
  unsigned char *rgb = malloc((size_t)w * h * 3);

  /* the pipeline: simulate to the frame's time, draw, queue the PNG */
  double sim_s = 0, t0 = now_s();
  long step_allocs = 0, frame_allocs = 0;
  for (int f = 0; f < nframe; f++) {
    double tf = f / 30.0, a = now_s();
    long n0 = allocs();
    while (sim_run_time(run) + 0.5 * sim_scenario_get(sc, SIM_SCENARIO_DT) < tf &&
           sim_run_step(run) == SIM_RUNNING) {
    }
    long n1 = allocs();
    sim_s += now_s() - a;
    render_frame(r);
    long n2 = allocs();
    if (f > 0) step_allocs += n1 - n0, frame_allocs += n2 - n1;
    snprintf(path, sizeof path, "%s/frame_%06d.png", dir, f + 1);
    render_writer_submit(wr, path);
  }
  if (render_writer_finish(wr, err, sizeof err)) fprintf(stderr, "%s\n", err), exit(1);
  double total = now_s() - t0, draw_s, terrain_s;
  long frames;
  render_timing(r, &draw_s, &terrain_s, &frames);
  double write_thread = render_writer_seconds(wr);

  /* PNG writing alone, in this thread, and the frame's conversion to RGB rows */
  double c0 = now_s();
  for (int f = 0; f < 20; f++) render_frame_rgb(r, rgb);
  double conv = (now_s() - c0) / 20;
  double p0 = now_s();
  for (int f = 0; f < 20; f++) {
    snprintf(path, sizeof path, "%s/png_%02d.png", dir, f);
    if (render_png_write(path, rgb, w, h, err, sizeof err)) fprintf(stderr, "%s\n", err), exit(1);
  }
  double png = (now_s() - p0) / 20;
  /* drawing alone, nothing moving; and its allocations without the overlay */
  double d0 = now_s();
  for (int f = 0; f < 30; f++) render_frame(r);
  double still = (now_s() - d0) / 30;
  Render *bare = NULL;
  def.overlay = 0;
  bare = render_create(&def, err, sizeof err);
  if (!bare || render_add_run(bare, run, "exomars", err, sizeof err)) fprintf(stderr, "%s\n", err), exit(1);
  render_frame(bare);
  long b0 = allocs();
  for (int f = 0; f < 10; f++) render_frame(bare);
  double bare_allocs = (allocs() - b0) / 10.0;
  render_free(bare);

  printf("%4dx%-4d  pipeline %5.1f frames/s (%d frames, sim %.1f ms/frame)  |  draw %5.1f ms "
         "(%5.1f frames/s; still scene %5.1f ms), terrain update %4.2f ms, RGB rows %4.2f ms  |  "
         "PNG %5.1f ms (%5.1f frames/s; writer thread %.1f ms/frame)\n",
         w, h, nframe / total, nframe, 1e3 * sim_s / nframe, 1e3 * draw_s / frames,
         frames / draw_s, 1e3 * still, 1e3 * terrain_s / frames, 1e3 * conv, 1e3 * png,
         1 / png, 1e3 * write_thread / nframe);
  printf("           allocations between frames: %.1f per frame in the simulation steps, %.1f in "
         "drawing a frame, %.1f when nothing moved and without the overlay (Mesa's own)\n",
         (double)step_allocs / (nframe - 1), (double)frame_allocs / (nframe - 1), bare_allocs);
  free(rgb);
  render_writer_free(wr);
  render_free(r);
  sim_run_free(run);
  sim_soil_set_free(soils);
  sim_rover_free(rv);
  sim_scenario_free(sc);
}

int main(int argc, char **argv) {
  int n = argc > 1 ? atoi(argv[1]) : 150;
  const char *dir = argc > 2 ? argv[2] : "/tmp/roverlab_bench_render";
  if (n < 2) n = 2;
  g_counting = 1;
  mkdir(dir, 0755);
  printf("bench_render: flat_soft, exomars, follow camera, overlay on\n");
  bench(640, 480, n, dir);
  bench(1280, 720, n, dir);
  return 0;
}
