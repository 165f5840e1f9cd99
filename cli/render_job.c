/* render_job.c - one scenario drawn off-screen for one design or two side by side. */
#include "render_job.h"

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* removes DIR/frame_NNNNNN.png left by an earlier render */
static void remove_old_frames(const char *dir) {
  DIR *d = opendir(dir);
  if (!d) return;
  struct dirent *e;
  char path[2048];
  while ((e = readdir(d))) {
    unsigned n;
    char tail[8];
    if (strlen(e->d_name) == 16 && sscanf(e->d_name, "frame_%6u.%3s", &n, tail) == 2 &&
        strcmp(tail, "png") == 0) {
      snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
      remove(path);
    }
  }
  closedir(d);
}

/* the second case's overrides: the ones the first case's scenario and soils took, then the
 * second design's own (a name given twice keeps its first value) */
static int second_sets(const CliRenderJob *j, const SimCase *c0, SimOverride *out) {
  int nb = 0;
  for (int i = 0; i < j->a.nset; i++)
    if (c0->used[i]) out[nb++] = j->a.sets[i];
  for (int i = 0; i < j->ncset && nb < MAX_SETS; i++) {
    int dup = 0;
    for (int k = 0; k < nb; k++) dup |= strcmp(out[k].name, j->csets[i].name) == 0;
    if (!dup) out[nb++] = j->csets[i];
  }
  return nb;
}

int cli_render_job(const CliRenderJob *j, CliRenderResult *res) {
  const char *cmd = j->a.cmd;
  char err[2048];
  memset(res, 0, sizeof *res);
  res->unstable = -1;
  /* load both cases before anything runs */
  SimCase c[RENDER_MAX_RUNS];
  int ncase = j->compare ? 2 : 1;
  memset(c, 0, sizeof c);
  int rc = cli_case_load(&j->a, &c[0]);
  if (rc) return rc;
  if (j->compare) {
    SimOverride bsets[MAX_SETS];
    CliCaseArgs b = j->a;
    b.rover = j->compare, b.rover_flag = "--compare", b.sets = bsets;
    b.nset = second_sets(j, &c[0], bsets);
    if ((rc = cli_case_load(&b, &c[1]))) {
      sim_case_free(&c[0]);
      return rc;
    }
  }
  res->nrun = ncase;
  snprintf(res->scenario, sizeof res->scenario, "%s", sim_scenario_name(c[0].scenario));
  for (int k = 0; k < ncase; k++) snprintf(res->rover[k], sizeof res->rover[k], "%s", sim_rover_family(c[k].rover));
  /* the overlay's title: scenario and soil (a soil file by its name) */
  char title[160], soil[64] = "";
  if (sim_scenario_soil(c[0].scenario)[0]) {
    const char *base = strrchr(sim_scenario_soil(c[0].scenario), '/');
    base = base ? base + 1 : sim_scenario_soil(c[0].scenario);
    size_t n = strlen(base);
    if (n > 5 && strcmp(base + n - 5, ".json") == 0) n -= 5;
    snprintf(soil, sizeof soil, "  -  %.*s", (int)(n < 50 ? n : 50), base);
  }
  snprintf(title, sizeof title, "%.60s%s", sim_scenario_name(c[0].scenario), soil);
  RenderDef def = j->def;
  def.title = title;

  SimRun *run[RENDER_MAX_RUNS] = {NULL, NULL};
  for (int k = 0; k < ncase; k++) {
    SimRunOptions opt = {.telemetry = NULL, .soils = c[k].soils, .unchecked_step = j->unchecked};
    run[k] = sim_run_create(c[k].rover, c[k].scenario, &opt, err, sizeof err);
    if (!run[k]) {
      fprintf(stderr, "roverlab %s: %s\n", cmd, err);
      for (int q = 0; q < k; q++) sim_run_free(run[q]);
      for (int q = 0; q < ncase; q++) sim_case_free(&c[q]);
      return EXIT_BAD_INPUT;
    }
  }
  Render *r = NULL;
  RenderWriter *w = NULL;
  rc = 0;
  if (cli_mkdir_p(j->out)) {
    fprintf(stderr, "roverlab %s: %s: cannot create the folder (%s)\n", cmd, j->out, strerror(errno));
    rc = EXIT_OUTPUT;
    goto done;
  }
  remove_old_frames(j->out);
  r = render_create(&def, err, sizeof err);
  if (!r) {
    fprintf(stderr, "roverlab %s: %s\n", cmd, err);
    rc = EXIT_OUTPUT;
    goto done;
  }
  for (int k = 0; k < ncase; k++) {
    char label[128];
    const char *fam = sim_rover_family(c[k].rover);
    const char *name = j->label[k] ? j->label[k] : fam;
    if (ncase > 1) snprintf(label, sizeof label, "%c %.100s", 'A' + k, name);
    else snprintf(label, sizeof label, "%.100s", name);
    /* an unnamed second design: its values in its label */
    for (int i = 0; k == 1 && !j->label[1] && i < j->ncset; i++)
      snprintf(label + strlen(label), sizeof label - strlen(label), " %.30s=%g", j->csets[i].name, j->csets[i].value);
    if (render_add_run(r, run[k], label, err, sizeof err)) {
      fprintf(stderr, "roverlab %s: %s\n", cmd, err);
      rc = EXIT_OUTPUT;
      goto done;
    }
  }
  w = render_writer_create(r, err, sizeof err);
  if (!w) {
    fprintf(stderr, "roverlab %s: %s\n", cmd, err);
    rc = EXIT_OUTPUT;
    goto done;
  }

  /* step the runs in turn to each frame's time, draw, hand the frame to the writer */
  double duration = sim_scenario_get(c[0].scenario, SIM_SCENARIO_DURATION);
  for (int k = 1; k < ncase; k++)
    duration = fmax(duration, sim_scenario_get(c[k].scenario, SIM_SCENARIO_DURATION));
  long nframe = (long)floor(duration * j->fps + 1e-9) + 1;
  res->nframe = nframe;
  double t0 = now_s();
  if (j->start) j->start(j->user, sim_scenario_name(c[0].scenario), nframe);
  SimOutcome oc[RENDER_MAX_RUNS] = {SIM_RUNNING, SIM_RUNNING};
  int unstable = -1;
  long frame = 0;
  char path[1200];
  for (long f = 0; f < nframe; f++) {
    double tf = (double)f / j->fps;
    for (int k = 0; k < ncase; k++)
      while (oc[k] == SIM_RUNNING &&
             sim_run_time(run[k]) + 0.5 * sim_scenario_get(c[k].scenario, SIM_SCENARIO_DT) < tf)
        oc[k] = sim_run_step(run[k]);
    for (int k = 0; k < ncase; k++)
      if (oc[k] == SIM_UNSTABLE && unstable < 0) unstable = k;
    if (unstable >= 0) break;
    render_frame(r);
    snprintf(path, sizeof path, "%s/frame_%06ld.png", j->out, f + 1);
    if (render_writer_submit(w, path)) break;
    frame = f + 1;
    if (j->progress) j->progress(j->user, frame, nframe);
    int running = 0;
    for (int k = 0; k < ncase; k++) running |= oc[k] == SIM_RUNNING;
    if (!running) break;
  }
  int wrc = render_writer_finish(w, err, sizeof err);
  res->frames = frame;
  if (j->end) j->end(j->user, frame, nframe);
  res->elapsed_s = now_s() - t0;
  res->unstable = unstable;
  for (int k = 0; k < ncase; k++) res->metrics[k] = *sim_run_metrics(run[k]);
  if (wrc) {
    fprintf(stderr, "roverlab %s: %s\n", cmd, err);
    rc = EXIT_OUTPUT;
    goto done;
  }
  if (unstable >= 0) {
    const SimMetrics *m = &res->metrics[unstable];
    fprintf(stderr, "roverlab %s: %s on %s went unstable at t = %.3f s (%s): %ld frames kept in %s\n",
            cmd, res->rover[unstable], sim_scenario_name(c[unstable].scenario), m->sim_time_s,
            m->reason, frame, j->out);
    rc = 1;
  }
done:
  render_writer_free(w);
  render_free(r);
  for (int k = 0; k < ncase; k++) {
    sim_run_free(run[k]);
    sim_case_free(&c[k]);
  }
  return rc;
}

/* "WxH" with both sides within the renderer's bounds */
static int parse_size(const char *text, int *w, int *h) {
  char *end;
  errno = 0;
  long a = strtol(text, &end, 10);
  if (end == text || *end != 'x' || errno) return -1;
  const char *b0 = end + 1;
  long b = strtol(b0, &end, 10);
  if (end == b0 || *end || errno) return -1;
  if (a < RENDER_MIN_SIZE || b < RENDER_MIN_SIZE || a > RENDER_MAX_SIZE || b > RENDER_MAX_SIZE)
    return -1;
  *w = (int)a, *h = (int)b;
  return 0;
}

int cli_render_flag_size(const char *cmd, const char *text, int *w, int *h) {
  if (!parse_size(text, w, h)) return 0;
  fprintf(stderr, "roverlab %s: --size \"%s\": expected WxH in pixels, each from %d to %d (e.g. 1280x720)\n",
          cmd, text, RENDER_MIN_SIZE, RENDER_MAX_SIZE);
  return -1;
}

int cli_render_flag_fps(const char *cmd, const char *text, int *fps) {
  char *end;
  long n = strtol(text, &end, 10);
  if (end == text || *end || n < 1 || n > 240) {
    fprintf(stderr, "roverlab %s: --fps \"%s\": expected a whole number of frames per second from 1 to 240\n", cmd, text);
    return -1;
  }
  *fps = (int)n;
  return 0;
}
