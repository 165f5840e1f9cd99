/* bench_plot.c - figures per second: the telemetry plot of a 30 s run of exomars on flat_soft
 * (at the scenario's 10 Hz and at 100 Hz), as PNG and as SVG, file writing included.
 *
 *   bench_plot [SECONDS_PER_MEASURE]   (default 2) */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "benchutil.h"
#include "plot.h"

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* a 30 s run's telemetry at hz rows per second into path */
static void make_telemetry(const char *path, double hz) {
  SimRover *rv = bu_rover("exomars");
  SimScenario *sc = bu_scenario("flat_soft", NULL, 0);
  bu_set(sc, SIM_SCENARIO_DURATION, 30);
  bu_set(sc, SIM_SCENARIO_TELEMETRY_HZ, hz);
  SimSoilSet *ss = bu_soils(sc, NULL, NULL);
  FILE *f = fopen(path, "w");
  if (!f) {
    perror(path);
    exit(1);
  }
  char err[2048];
  SimRunOptions opt = {.telemetry = f, .lock_passive = 0, .soils = ss};
  SimRun *run = sim_run_create(rv, sc, &opt, err, sizeof err);
  if (!run) {
    fprintf(stderr, "%s\n", err);
    exit(1);
  }
  sim_run_to_end(run);
  sim_run_free(run);
  fclose(f);
  sim_soil_set_free(ss);
  sim_scenario_free(sc);
  sim_rover_free(rv);
}

/* data rows of a CSV */
static int rows_of(const char *path) {
  FILE *f = fopen(path, "r");
  int n = -1, ch;
  if (!f) return 0;
  while ((ch = fgetc(f)) != EOF) n += ch == '\n';
  fclose(f);
  return n;
}

static void measure(const char *input, const char *out, double seconds) {
  int rows = rows_of(input);
  char err[2048];
  PlotOptions opt = plot_options_default();
  int n = 0;
  double t0 = now(), t;
  do {
    if (plot_draw(PLOT_TELEMETRY, input, out, &opt, NULL, err, sizeof err)) {
      fprintf(stderr, "%s\n", err);
      exit(1);
    }
    n++;
    t = now() - t0;
  } while (t < seconds);
  int w, h;
  plot_default_size(PLOT_TELEMETRY, &w, &h);
  const char *ext = strrchr(out, '.');
  struct stat st;
  long size = stat(out, &st) == 0 ? (long)st.st_size : -1;
  printf("  %5d rows, %dx%d %s: %6.1f figures/s (%.1f ms each, %ld kB)\n", rows, w, h, ext + 1, n / t, 1e3 * t / n,
         size / 1024);
}

int main(int argc, char **argv) {
  double seconds = argc > 1 ? atof(argv[1]) : 2;
  if (!(seconds > 0)) seconds = 2;
  char dir[] = "/tmp/bench_plot.XXXXXX";
  if (!mkdtemp(dir)) {
    perror("mkdtemp");
    return 1;
  }
  char tel10[64], tel100[64], png[64], svg[64];
  snprintf(tel10, sizeof tel10, "%s/t10.csv", dir);
  snprintf(tel100, sizeof tel100, "%s/t100.csv", dir);
  snprintf(png, sizeof png, "%s/f.png", dir);
  snprintf(svg, sizeof svg, "%s/f.svg", dir);
  make_telemetry(tel10, 10);
  make_telemetry(tel100, 100);
  printf("telemetry plot of a 30 s run (exomars, flat_soft; 6 panels, 6 wheels), one core:\n");
  measure(tel10, png, seconds);
  measure(tel10, svg, seconds);
  measure(tel100, png, seconds);
  measure(tel100, svg, seconds);
  unlink(tel10);
  unlink(tel100);
  unlink(png);
  unlink(svg);
  rmdir(dir);
  return 0;
}
