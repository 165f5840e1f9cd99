/* cmd_render.c - roverlab render: frames (and a video) of a run, or of two designs side by
 * side on the same scenario. */
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "common.h"
#include "render_job.h"
#include "sim.h"

void usage_render(FILE *f) {
  fputs("usage: roverlab render [SCENARIO] --out DIR [options]\n\n"
        "Runs a scenario (default: flat_soft) and draws it off-screen: DIR/frame_000001.png...,\n"
        "and DIR/animation.mp4 with --video. The terrain shows its ruts and rims as the wheels\n"
        "dig; the overlay gives time, speed, slip, power, sinkage and distance.\n\n"
        "options:\n"
        "  --rover F          rover family (exomars, rocker_bogie, four_wheel) or rover file\n"
        "  --soil S           soil for the whole terrain (assets/soils name or file)\n"
        "  --model M          soil-contact model for the soft soils (see roverlab plugins)\n"
        "  --variant K        instance K of the scenario's variations (roverlab scenarios F)\n"
        "  --set name=value   override a parameter of the rover, scenario, soil or model\n"
        "  --duration s       simulated time [s]\n"
        "  --speed m/s        commanded speed [m/s]\n"
        "  --dt s             time step [s]\n"
        "  --solver S         direct (default) or iterative, as for roverlab sim\n"
        "  --out DIR          output folder (required); earlier frames in it are removed\n"
        "  --size WxH         frame size in pixels (default 1280x720; 16 to 4096 a side)\n"
        "  --fps N            frames per simulated second (default 30; 1 to 240)\n"
        "  --camera C         follow (default: behind and beside the rover), fixed (the whole\n"
        "                     track from the side) or orbit (circling the rover)\n"
        "  --video            also DIR/animation.mp4 (H.264), when ffmpeg is on the PATH\n"
        "  --compare F        a second rover (family or file) through the same scenario, drawn\n"
        "                     beside the first (to its left, in orange) on its own terrain\n"
        "  --compare-set k=v  a design value of the second rover; repeatable\n"
        "  --unchecked-step   accept a time step beyond the rover's stable bound (to see how a\n"
        "                     run fails; such a run may end unstable)\n"
        "  --assets DIR       assets folder (default: $ROVERLAB_ASSETS or the built-in one)\n"
        "  --quiet            print only errors (no progress)\n\n"
        "progress: a bar with the time left on a terminal, a line per tenth of the run otherwise.\n"
        "exit codes: 0 the frames (and video) written, 1 a run that went unstable (the frames so\n"
        "far are kept) or an output error, 2 bad usage or bad input (nothing runs).\n",
        f);
}

typedef struct Progress {
  int quiet, tty, last_tenth;
  double t0;
  const char *out;
  int width, height, fps;
} Progress;

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static void progress_start(void *user, const char *scenario, long nframe) {
  Progress *p = user;
  p->t0 = now_s();
  if (!p->quiet)
    printf("rendering %s: %ld frames of %dx%d at %d fps into %s\n", scenario, nframe, p->width,
           p->height, p->fps, p->out);
}

static void progress_show(void *user, long frame, long nframe) {
  Progress *p = user;
  if (p->quiet) return;
  double f = nframe > 0 ? (double)frame / nframe : 1, el = now_s() - p->t0;
  double eta = f > 0 ? el * (1 - f) / f : 0;
  if (p->tty) {
    char bar[41];
    int fill = (int)(40 * f + 0.5);
    for (int i = 0; i < 40; i++) bar[i] = i < fill ? '#' : '.';
    bar[40] = 0;
    printf("\r  [%s] %3.0f%%  frame %ld/%ld  %.0f s left ", bar, 100 * f, frame, nframe, eta);
    if (frame == nframe) printf("\n");
    fflush(stdout);
  } else {
    int tenth = (int)(10 * f);
    if (tenth > p->last_tenth) {
      p->last_tenth = tenth;
      printf("  frame %ld/%ld (%d %%), %.1f s elapsed, %.0f s left\n", frame, nframe, 10 * tenth, el, eta);
      fflush(stdout);
    }
  }
}

/* a bar left short of its end gets its line finished before any message */
static void progress_end(void *user, long frames, long nframe) {
  Progress *p = user;
  if (p->tty && !p->quiet && frames > 0 && frames < nframe) printf("\n");
  fflush(stdout);
}

int cmd_render(int argc, char **argv) {
  const char *out = NULL, *compare = NULL, *camera = "follow";
  int width = 1280, height = 720, fps = 30, video = 0, quiet = 0, unchecked = 0;
  CliCaseArgs a = {.cmd = "render", .scenario = "flat_soft", .speed = -1};
  SimOverride sets[MAX_SETS], csets[MAX_SETS];
  int nset = 0, ncset = 0, have_scenario = 0;
  char err[2048];
  for (int i = 0; i < argc; i++) {
    const char *f = argv[i];
    const char *val = (i + 1 < argc) ? argv[i + 1] : NULL;
    static const char *const takes[] = {"--rover", "--soil", "--model", "--variant", "--set",
                                        "--duration", "--speed", "--dt", "--out", "--size",
                                        "--fps", "--camera", "--compare", "--compare-set",
                                        "--assets", "--solver", NULL};
    int needs = 0;
    for (int k = 0; takes[k]; k++) needs |= strcmp(f, takes[k]) == 0;
    if (strcmp(f, "--help") == 0 || strcmp(f, "-h") == 0) {
      usage_render(stdout);
      return 0;
    }
    if (needs && !val) {
      fprintf(stderr, "roverlab render: %s needs a value\n", f);
      return EXIT_BAD_INPUT;
    }
    if (needs) i++;
    if (strcmp(f, "--rover") == 0) a.rover = val;
    else if (strcmp(f, "--soil") == 0) a.soil = val;
    else if (strcmp(f, "--model") == 0) a.model = val;
    else if (strcmp(f, "--out") == 0) out = val;
    else if (strcmp(f, "--assets") == 0) a.assets = val;
    else if (strcmp(f, "--solver") == 0) a.solver = val;
    else if (strcmp(f, "--compare") == 0) compare = val;
    else if (strcmp(f, "--camera") == 0) camera = val;
    else if (strcmp(f, "--variant") == 0) {
      double k;
      if (cli_flag_number(f, val, &k)) return EXIT_BAD_INPUT;
      if (!(k <= 1e9) || k != floor(k)) {
        fprintf(stderr, "roverlab render: --variant \"%s\": expected a whole number from 1\n", val);
        return EXIT_BAD_INPUT;
      }
      a.variant = (int)k;
    } else if (strcmp(f, "--set") == 0 || strcmp(f, "--compare-set") == 0) {
      int second = f[2] == 'c';
      SimOverride *list = second ? csets : sets;
      int *n = second ? &ncset : &nset;
      if (*n == MAX_SETS) {
        fprintf(stderr, "roverlab render: more than %d %s options\n", MAX_SETS, f);
        return EXIT_BAD_INPUT;
      }
      if (sim_override_parse(val, &list[*n], err, sizeof err)) {
        fprintf(stderr, "roverlab render: %s %s\n", f, err);
        return EXIT_BAD_INPUT;
      }
      (*n)++;
    } else if (strcmp(f, "--duration") == 0) {
      if (cli_flag_number(f, val, &a.duration)) return EXIT_BAD_INPUT;
    } else if (strcmp(f, "--speed") == 0) {
      if (cli_flag_speed(val, &a.speed)) return EXIT_BAD_INPUT;
    } else if (strcmp(f, "--dt") == 0) {
      if (cli_flag_number(f, val, &a.dt)) return EXIT_BAD_INPUT;
    } else if (strcmp(f, "--size") == 0) {
      if (cli_render_flag_size("render", val, &width, &height)) return EXIT_BAD_INPUT;
    } else if (strcmp(f, "--fps") == 0) {
      if (cli_render_flag_fps("render", val, &fps)) return EXIT_BAD_INPUT;
    } else if (strcmp(f, "--video") == 0) video = 1;
    else if (strcmp(f, "--quiet") == 0) quiet = 1;
    else if (strcmp(f, "--unchecked-step") == 0) unchecked = 1;
    else if (f[0] == '-') {
      fprintf(stderr, "roverlab render: unknown option \"%s\" (see roverlab render --help)\n", f);
      return EXIT_BAD_INPUT;
    } else if (!have_scenario) {
      a.scenario = f;
      have_scenario = 1;
    } else {
      fprintf(stderr, "roverlab render: a second scenario \"%s\": expected one\n", f);
      return EXIT_BAD_INPUT;
    }
  }
  RenderDef def = render_def_default();
  def.width = width, def.height = height;
  if (render_camera_parse(camera, &def.camera)) {
    fprintf(stderr, "roverlab render: --camera \"%s\": expected follow, fixed or orbit\n", camera);
    return EXIT_BAD_INPUT;
  }
  if (!out) {
    fprintf(stderr, "roverlab render: --out DIR is required: the folder the frames go to\n");
    return EXIT_BAD_INPUT;
  }
  if (ncset && !compare) {
    fprintf(stderr, "roverlab render: --compare-set without --compare: expected a second rover to apply it to\n");
    return EXIT_BAD_INPUT;
  }
  a.assets = cli_assets_dir(a.assets);
  a.sets = sets, a.nset = nset;

  Progress pg = {quiet, isatty(STDOUT_FILENO), 0, 0, out, width, height, fps};
  CliRenderJob job = {.a = a, .compare = compare, .csets = csets, .ncset = ncset, .out = out,
                      .def = def, .fps = fps, .unchecked = unchecked, .start = progress_start,
                      .progress = progress_show, .end = progress_end, .user = &pg};
  CliRenderResult res;
  int rc = cli_render_job(&job, &res);
  if (rc) return rc;
  if (!quiet) {
    for (int k = 0; k < res.nrun; k++) {
      const SimMetrics *m = &res.metrics[k];
      printf("%s%s on %s: %s (%s), distance %.3f m, avg power %.3f W\n", res.nrun > 1 ? (k ? "B " : "A ") : "",
             res.rover[k], res.scenario, sim_outcome_name(m->outcome), m->reason, m->distance_m,
             m->avg_power_W);
    }
    double el = res.elapsed_s;
    printf("  %ld frames in %.1f s (%.1f frames/s): %s/frame_000001.png ... frame_%06ld.png\n", res.frames,
           el, el > 0 ? res.frames / el : 0.0, out, res.frames);
  }
  if (video) {
    if (!render_ffmpeg_available()) {
      fprintf(stderr, "roverlab render: --video: ffmpeg not found on the PATH: no animation.mp4 made (install ffmpeg; the %ld frames are in %s)\n", res.frames, out);
      rc = EXIT_OUTPUT;
    } else if (render_video_encode(out, fps, err, sizeof err)) {
      fprintf(stderr, "roverlab render: --video: %s\n", err);
      rc = EXIT_OUTPUT;
    } else if (!quiet) {
      printf("  video: %s/animation.mp4\n", out);
    }
  }
  return rc;
}
