/* cmd_report.c - roverlab report: an optimizer folder as one HTML page, with the best
 * compromise driven beside the baseline on every case of a rover problem. */
#include <cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "common.h"
#include "optim.h"
#include "plot.h"
#include "render_job.h"
#include "sim.h"

void usage_report(FILE *f) {
  fputs("usage: roverlab report OPTDIR [options]\n\n"
        "Gathers the output folder of roverlab optimize into one page, OPTDIR/report/index.html,\n"
        "with every file it shows beside it: the Pareto front, parallel coordinates and the\n"
        "hypervolume against evaluations; a table of the Pareto designs; the best compromise\n"
        "(the min-max of the objectives, each normalised between the front's best and worst\n"
        "value); and, for a rover problem, bars of the best compromise against the baseline (the\n"
        "rover file's own values) per case and animations of the two side by side on every case\n"
        "(OPTDIR/report/CASE/animation.mp4, H.264, when ffmpeg is on the PATH).\n\n"
        "options:\n"
        "  --size WxH         animation frame size in pixels (default 960x540)\n"
        "  --fps N            animation frames per simulated second (default 30; 1 to 240)\n"
        "  --no-video         no MP4: each case's first and last frame as pictures instead\n"
        "  --assets DIR       assets folder (default: $ROVERLAB_ASSETS or the built-in one)\n"
        "  --quiet            print only errors (no progress)\n\n"
        "progress on stderr: a bar with the time left on a terminal, plain lines otherwise.\n"
        "exit codes: 0 the page written, 1 an output error, 2 bad usage or bad input (not an\n"
        "optimizer folder: the missing file is named).\n",
        f);
}

#define MAX_CASES 64

typedef struct ReportCase {
  char name[OPTIM_NAME_MAX], scenario[512], soil[512], model[128];
  int variant;
  double duration, speed, dt;
  SimOverride sets[MAX_SETS];
  int nset;
  /* the page's view of it */
  char video[600], first[600], last[600], note[512];
} ReportCase;

typedef struct Report {
  const char *dir, *assets;
  char rover[1100];      /* "" for a benchmark problem */
  char rover_name[128];  /* as the page names it */
  char benchmark[64];
  ReportCase cases[MAX_CASES];
  int ncase;
  int quiet;
  CliProgress pg;
  int icase;             /* the case being drawn, for the progress */
} Report;

static cJSON *read_json(const char *path) {
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  char *text = NULL;
  size_t n = 0, cap = 0, got;
  do {
    if (n + 4097 > cap) {
      char *t = realloc(text, cap = cap ? 2 * cap : 16384);
      if (!t) break;
      text = t;
    }
    got = fread(text + n, 1, 4096, f);
    n += got;
  } while (got == 4096);
  fclose(f);
  cJSON *root = text ? cJSON_ParseWithLength(text, n) : NULL;
  free(text);
  return root;
}

/* a path written in a file: absolute, relative to the current folder, or to `base`'s folder */
static int locate(const char *name, const char *base, char *out, size_t size) {
  if (name[0] == '/' || access(name, F_OK) == 0) snprintf(out, size, "%s", name);
  else sim_path_resolve(name, base, NULL, NULL, out, size);
  return access(out, F_OK) == 0 ? 0 : -1;
}

/* one case from its JSON object (the problem file's form) */
static int case_from_json(const cJSON *o, const char *file, int i, ReportCase *c) {
  memset(c, 0, sizeof *c);
  c->speed = -1;
  const cJSON *v;
  if (!cJSON_IsObject(o) || !cJSON_IsString(v = cJSON_GetObjectItemCaseSensitive(o, "scenario"))) {
    fprintf(stderr, "roverlab report: %s: $.cases[%d]: expected an object with a \"scenario\"\n", file, i);
    return -1;
  }
  snprintf(c->scenario, sizeof c->scenario, "%s", v->valuestring);
  v = cJSON_GetObjectItemCaseSensitive(o, "name");
  if (cJSON_IsString(v)) snprintf(c->name, sizeof c->name, "%s", v->valuestring);
  if (cJSON_IsNumber(v = cJSON_GetObjectItemCaseSensitive(o, "variant"))) c->variant = (int)v->valuedouble;
  if (cJSON_IsNumber(v = cJSON_GetObjectItemCaseSensitive(o, "duration_s"))) c->duration = v->valuedouble;
  if (cJSON_IsNumber(v = cJSON_GetObjectItemCaseSensitive(o, "dt_s"))) c->dt = v->valuedouble;
  if (cJSON_IsNumber(v = cJSON_GetObjectItemCaseSensitive(o, "speed")) && v->valuedouble > 0) c->speed = v->valuedouble;
  if (cJSON_IsString(v = cJSON_GetObjectItemCaseSensitive(o, "soil")))
    snprintf(c->soil, sizeof c->soil, "%s", v->valuestring);
  if (cJSON_IsString(v = cJSON_GetObjectItemCaseSensitive(o, "model")))
    snprintf(c->model, sizeof c->model, "%s", v->valuestring);
  const cJSON *set = cJSON_GetObjectItemCaseSensitive(o, "set"), *e;
  cJSON_ArrayForEach(e, set) {
    char text[256], err[512];
    if (c->nset == MAX_SETS / 2 || !cJSON_IsNumber(e)) {
      fprintf(stderr, "roverlab report: %s: $.cases[%d].set: expected at most %d numbers\n", file, i, MAX_SETS / 2);
      return -1;
    }
    snprintf(text, sizeof text, "%.100s=%.17g", e->string, e->valuedouble);
    if (sim_override_parse(text, &c->sets[c->nset], err, sizeof err)) {
      fprintf(stderr, "roverlab report: %s: $.cases[%d].set: %s\n", file, i, err);
      return -1;
    }
    c->nset++;
  }
  if (!c->name[0]) {
    const char *base = strrchr(c->scenario, '/');
    base = base ? base + 1 : c->scenario;
    size_t len = strcspn(base, ".");
    if (c->variant) snprintf(c->name, sizeof c->name, "%.*s_%d", (int)(len < 50 ? len : 50), base, c->variant);
    else snprintf(c->name, sizeof c->name, "%.*s", (int)(len < 60 ? len : 60), base);
  }
  /* the case's folder name: letters, digits, '_', '-' */
  for (char *p = c->name; *p; p++)
    if (!(*p == '_' || *p == '-' || (*p >= '0' && *p <= '9') || (*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z')))
      *p = '_';
  return 0;
}

/* the rover of a problem: a name, a path (relative to the file that gives it) or an inline
 * rover object, written beside the page */
static int take_rover(Report *R, const cJSON *rover, const char *file) {
  if (cJSON_IsString(rover)) {
    const char *name = rover->valuestring;
    snprintf(R->rover_name, sizeof R->rover_name, "%.120s", name);
    if ((strchr(name, '/') || strstr(name, ".json")) && locate(name, file, R->rover, sizeof R->rover) == 0) return 0;
    snprintf(R->rover, sizeof R->rover, "%s", name);
    return 0;
  }
  if (cJSON_IsObject(rover)) {
    char dir[1100];
    snprintf(dir, sizeof dir, "%s/report", R->dir);
    snprintf(R->rover, sizeof R->rover, "%.1000s/rover.json", dir);
    snprintf(R->rover_name, sizeof R->rover_name, "the problem's own rover (rover.json)");
    char *text = cJSON_Print(rover);
    FILE *f = cli_mkdir_p(dir) == 0 && text ? fopen(R->rover, "w") : NULL;
    int ok = f && fputs(text, f) >= 0;
    if (f && fclose(f)) ok = 0;
    free(text);
    if (!ok) {
      fprintf(stderr, "roverlab report: %s: cannot write (%s)\n", R->rover, strerror(errno));
      return EXIT_OUTPUT;
    }
    return 0;
  }
  fprintf(stderr, "roverlab report: %s: $.rover: expected a rover name, a path or an object\n", file);
  return EXIT_BAD_INPUT;
}

/* what kind of problem the folder holds: a benchmark, or a rover and its cases (from the
 * problem file search.json names, else from search.json itself) */
static int read_problem(Report *R) {
  char spath[1100], ppath[1100];
  snprintf(spath, sizeof spath, "%s/search.json", R->dir);
  cJSON *s = read_json(spath);
  if (!cJSON_IsObject(s)) {
    fprintf(stderr, "roverlab report: %s: %s: expected the optimizer's search.json (a JSON object)\n", spath,
            access(spath, F_OK) ? "no such file" : "not a JSON object");
    cJSON_Delete(s);
    return EXIT_BAD_INPUT;
  }
  const cJSON *b = cJSON_GetObjectItemCaseSensitive(s, "benchmark");
  if (cJSON_IsString(b)) {
    snprintf(R->benchmark, sizeof R->benchmark, "%s", b->valuestring);
    cJSON_Delete(s);
    return 0;
  }
  int rc = 0;
  const cJSON *prob = cJSON_GetObjectItemCaseSensitive(s, "problem");
  OptimProblem *p = NULL;
  if (cJSON_IsString(prob) && locate(prob->valuestring, spath, ppath, sizeof ppath) == 0) {
    char err[2048];
    p = optim_problem_load(ppath, err, sizeof err);
    if (!p) {
      fprintf(stderr, "roverlab report: %s\n", err);
      cJSON_Delete(s);
      return EXIT_BAD_INPUT;
    }
  }
  const cJSON *rover = p ? p->rover_json : cJSON_GetObjectItemCaseSensitive(s, "rover");
  const char *from = p ? ppath : spath;
  if (p && p->benchmark[0]) {
    snprintf(R->benchmark, sizeof R->benchmark, "%s", p->benchmark);
  } else if (!rover) {
    fprintf(stderr, "roverlab report: %s: $.rover: missing: expected a rover problem's rover, or \"benchmark\"%s\n",
            spath, p ? "" : " (and no problem file found from its \"problem\")");
    rc = EXIT_BAD_INPUT;
  } else {
    rc = take_rover(R, rover, from);
    int n = p ? p->ncase : cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(s, "cases"));
    if (!rc && n < 1) {
      fprintf(stderr, "roverlab report: %s: $.cases: none: expected the cases of the rover problem\n", from);
      rc = EXIT_BAD_INPUT;
    }
    if (!rc && n > MAX_CASES) {
      fprintf(stderr, "roverlab report: %s: $.cases: %d: expected at most %d\n", from, n, MAX_CASES);
      rc = EXIT_BAD_INPUT;
    }
    for (int i = 0; !rc && i < n; i++) {
      const cJSON *o = p ? p->cases[i].json : cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(s, "cases"), i);
      if (case_from_json(o, from, i, &R->cases[i])) rc = EXIT_BAD_INPUT;
      if (!rc && p) snprintf(R->cases[i].name, sizeof R->cases[i].name, "%s", p->cases[i].name);
    }
    R->ncase = rc ? 0 : n;
  }
  optim_problem_free(p);
  cJSON_Delete(s);
  return rc;
}

/* ---- animations ---------------------------------------------------------------------------- */

static void on_start(void *user, const char *scenario, long nframe) {
  Report *R = user;
  if (R->quiet) return;
  if (!R->pg.tty)
    fprintf(stderr, "roverlab report: case %s (%d of %d): %s, %ld frames\n", R->cases[R->icase].name,
            R->icase + 1, R->ncase, scenario, nframe);
  snprintf(R->pg.what, sizeof R->pg.what, "report: case %d/%d %.30s", R->icase + 1, R->ncase,
           R->cases[R->icase].name);
}

static void on_frame(void *user, long frame, long nframe) {
  Report *R = user;
  cli_progress_update(&R->pg, R->icase + (nframe > 0 ? (double)frame / nframe : 1));
}

/* keeps DIR/frame_000001.png and the last frame as first.png and last.png, removes the rest */
static int keep_ends(const char *dir, long frames) {
  char a[1200], b[1200];
  int rc = 0;
  for (long f = 1; f <= frames; f++) {
    snprintf(a, sizeof a, "%.1100s/frame_%06ld.png", dir, f);
    if (f == 1 || f == frames) {
      snprintf(b, sizeof b, "%.1100s/%s", dir, f == frames ? "last.png" : "first.png");
      if (f == 1 && f == frames) {
        FILE *in = fopen(a, "rb"), *out = fopen(b, "wb");
        char buf[65536];
        size_t n;
        while (in && out && (n = fread(buf, 1, sizeof buf, in)) > 0)
          if (fwrite(buf, 1, n, out) != n) rc = -1;
        if (!in || !out) rc = -1;
        if (in) fclose(in);
        if (out && fclose(out)) rc = -1;
        snprintf(b, sizeof b, "%.1100s/first.png", dir);
      }
      if (rename(a, b)) rc = -1;
    } else {
      remove(a);
    }
  }
  return rc;
}

static void fmt_metric(char *buf, size_t size, const char *who, const SimMetrics *m) {
  snprintf(buf, size, "%s: %s, distance %.3f m, avg power %.3g W", who, sim_outcome_name(m->outcome), m->distance_m,
           m->avg_power_W);
}

static void bars_row(FILE *f, const char *design, const char *cas, const SimMetrics *m) {
  const double v[] = {m->mass_kg, m->avg_power_W, m->distance_m, m->mean_slip, m->max_sinkage_m,
                      m->static_stability_deg, m->force_angle_min};
  fprintf(f, "%s,%s", design, cas);
  for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
    if (isfinite(v[i])) fprintf(f, ",%.9g", v[i]);
    else fputs(",nan", f);
  }
  fputc('\n', f);
}

/* every case: the best compromise (A) beside the baseline (B), frames, video, bars' rows */
static int animate(Report *R, const PlotReport *pr, int w, int h, int fps, int video, const char **frames_only) {
  int best = plot_report_best(pr), nvar = plot_report_nvar(pr);
  SimOverride design[MAX_SETS];
  int nd = 0;
  for (int k = 0; k < nvar; k++) {
    const char *t = plot_report_var_text(pr, best, k);
    char text[256], err[512];
    char *end;
    double v = strtod(t, &end);
    if (end == t || *end || !isfinite(v)) {
      fprintf(stderr, "roverlab report: %s/pareto.csv: design %d, %s = \"%s\": expected a number to set on the rover\n",
              R->dir, best + 1, plot_report_var_name(pr, k), t);
      return EXIT_BAD_INPUT;
    }
    if (nd == MAX_SETS / 2) {
      fprintf(stderr, "roverlab report: more than %d variables: expected fewer\n", MAX_SETS / 2);
      return EXIT_BAD_INPUT;
    }
    snprintf(text, sizeof text, "%.100s=%.17g", plot_report_var_name(pr, k), v);
    if (sim_override_parse(text, &design[nd], err, sizeof err)) {
      fprintf(stderr, "roverlab report: %s/pareto.csv: %s\n", R->dir, err);
      return EXIT_BAD_INPUT;
    }
    nd++;
  }
  const char *rdir = plot_report_dir(pr);
  char bars[1200];
  snprintf(bars, sizeof bars, "%s/bars.csv", rdir);
  if (cli_mkdir_p(rdir)) {
    fprintf(stderr, "roverlab report: %s: cannot create the folder (%s)\n", rdir, strerror(errno));
    return EXIT_OUTPUT;
  }
  FILE *bf = fopen(bars, "w");
  if (!bf) return cli_output_failed("report", bars, errno), EXIT_OUTPUT;
  fputs("design,case,mass_kg,avg_power_W,distance_m,mean_slip,max_sinkage_m,static_stability_deg,force_angle_min\n", bf);
  int have_ffmpeg = video && render_ffmpeg_available();
  if (!video) *frames_only = "--no-video: each case is shown by its first and last frame.";
  else if (!have_ffmpeg) *frames_only = "ffmpeg is not on the PATH: each case is shown by its first and last frame.";
  int rc = 0;
  cli_progress_init(&R->pg, "report", R->ncase, R->quiet);
  for (int i = 0; i < R->ncase && rc != EXIT_BAD_INPUT && rc != EXIT_OUTPUT; i++) {
    ReportCase *c = &R->cases[i];
    R->icase = i;
    /* A: the design's values, then the case's; B: the case's (the scenario's ones A took
     * reach B as well) */
    SimOverride sets[MAX_SETS];
    int ns = 0;
    for (int k = 0; k < nd; k++) sets[ns++] = design[k];
    for (int k = 0; k < c->nset; k++) {
      int dup = 0;
      for (int q = 0; q < nd; q++) dup |= strcmp(design[q].name, c->sets[k].name) == 0;
      if (!dup) sets[ns++] = c->sets[k];
    }
    char out[1200];
    snprintf(out, sizeof out, "%s/%s", rdir, c->name);
    CliRenderJob job = {
        .a = {.cmd = "report", .scenario = c->scenario, .rover = R->rover, .rover_flag = "$.rover",
              .soil = c->soil[0] ? c->soil : NULL, .model = c->model[0] ? c->model : NULL,
              .assets = R->assets, .variant = c->variant, .duration = c->duration, .speed = c->speed, .dt = c->dt,
              .sets = sets, .nset = ns},
        .compare = R->rover, .csets = c->sets, .ncset = c->nset,
        .label = {"best compromise", "baseline"}, .out = out, .def = render_def_default(), .fps = fps,
        .start = on_start, .progress = on_frame, .user = R};
    job.def.width = w, job.def.height = h;
    CliRenderResult res;
    int jr = cli_render_job(&job, &res);
    if (jr == EXIT_BAD_INPUT || jr == EXIT_OUTPUT) {
      rc = jr;
      break;
    }
    char na[200], nb[200];
    fmt_metric(na, sizeof na, "A best compromise", &res.metrics[0]);
    fmt_metric(nb, sizeof nb, "B baseline", &res.metrics[1]);
    snprintf(c->note, sizeof c->note, "%s; %s%s", na, nb,
             jr == 1 ? (res.unstable ? " (the baseline's run went unstable: the frames up to it)"
                                     : " (the best compromise's run went unstable: the frames up to it)")
                     : "");
    bars_row(bf, "baseline", c->name, &res.metrics[1]);
    bars_row(bf, "best_compromise", c->name, &res.metrics[0]);
    if (have_ffmpeg && res.frames > 0) {
      char err[2048];
      if (render_video_encode(out, fps, err, sizeof err)) {
        fprintf(stderr, "roverlab report: %s\n", err);
        rc = EXIT_OUTPUT;
      } else {
        snprintf(c->video, sizeof c->video, "%s/animation.mp4", c->name);
      }
    }
    if (res.frames > 0 && keep_ends(out, res.frames)) {
      fprintf(stderr, "roverlab report: %s: cannot keep the first and last frames (%s)\n", out, strerror(errno));
      rc = EXIT_OUTPUT;
    }
    snprintf(c->first, sizeof c->first, "%s/first.png", c->name);
    snprintf(c->last, sizeof c->last, "%s/last.png", c->name);
  }
  cli_progress_update(&R->pg, R->ncase);
  cli_progress_end(&R->pg);
  if (!cli_close_output("report", bf, bars) && !rc) rc = EXIT_OUTPUT;
  return rc;
}

int cmd_report(int argc, char **argv) {
  const char *dir = NULL, *assets_flag = NULL;
  int w = 960, h = 540, fps = 30, video = 1, quiet = 0;
  for (int i = 0; i < argc; i++) {
    const char *a = argv[i];
    const char *val = i + 1 < argc ? argv[i + 1] : NULL;
    int takes = strcmp(a, "--size") == 0 || strcmp(a, "--fps") == 0 || strcmp(a, "--assets") == 0;
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      usage_report(stdout);
      return 0;
    }
    if (takes && !val) {
      fprintf(stderr, "roverlab report: %s needs a value\n", a);
      return EXIT_BAD_INPUT;
    }
    if (takes) i++;
    if (strcmp(a, "--size") == 0) {
      if (cli_render_flag_size("report", val, &w, &h)) return EXIT_BAD_INPUT;
    } else if (strcmp(a, "--fps") == 0) {
      if (cli_render_flag_fps("report", val, &fps)) return EXIT_BAD_INPUT;
    } else if (strcmp(a, "--assets") == 0) assets_flag = val;
    else if (strcmp(a, "--no-video") == 0) video = 0;
    else if (strcmp(a, "--quiet") == 0) quiet = 1;
    else if (a[0] == '-') {
      fprintf(stderr, "roverlab report: unknown option \"%s\" (see roverlab report --help)\n", a);
      return EXIT_BAD_INPUT;
    } else if (!dir) dir = a;
    else {
      fprintf(stderr, "roverlab report: a second folder \"%s\": expected one OPTDIR\n", a);
      return EXIT_BAD_INPUT;
    }
  }
  if (!dir) {
    fprintf(stderr, "roverlab report: no OPTDIR: expected the output folder of roverlab optimize (see roverlab report --help)\n");
    return EXIT_BAD_INPUT;
  }
  struct stat st;
  if (stat(dir, &st) || !S_ISDIR(st.st_mode)) {
    fprintf(stderr, "roverlab report: %s: %s: expected the output folder of roverlab optimize\n", dir,
            stat(dir, &st) ? "no such folder" : "not a folder");
    return EXIT_BAD_INPUT;
  }
  static Report R; /* large (the cases' overrides); one report per process */
  memset(&R, 0, sizeof R);
  R.dir = dir, R.assets = cli_assets_dir(assets_flag), R.quiet = quiet;
  char err[2048];
  PlotReport *pr = plot_report_open(dir, err, sizeof err);
  if (!pr) {
    fprintf(stderr, "roverlab report: %s\n", err);
    return EXIT_BAD_INPUT;
  }
  int rc = read_problem(&R);
  PlotReportPage page = {0};
  PlotReportCase pc[MAX_CASES];
  char why[300], bars_why[300];
  if (!rc && !R.rover[0]) {
    snprintf(why, sizeof why, "No animations: the problem is the benchmark %s, which has no rover, so there is no "
             "baseline design and no case to drive.", R.benchmark[0] ? R.benchmark : "(unnamed)");
    snprintf(bars_why, sizeof bars_why, "No bars: the benchmark %s has no rover, so no baseline design and no cases.",
             R.benchmark[0] ? R.benchmark : "(unnamed)");
    page.no_animation = why, page.no_bars = bars_why;
  } else if (!rc && plot_report_best(pr) < 0) {
    snprintf(why, sizeof why, "No animations: the front has no design with every objective known, so no best compromise.");
    page.no_animation = why, page.no_bars = why;
    page.rover = R.rover_name;
  } else if (!rc) {
    page.rover = R.rover_name;
    const char *frames_only = NULL;
    rc = animate(&R, pr, w, h, fps, video, &frames_only);
    page.frames_only = frames_only;
    for (int i = 0; i < R.ncase; i++) {
      ReportCase *c = &R.cases[i];
      pc[i] = (PlotReportCase){c->name, c->scenario, c->video[0] ? c->video : NULL, c->first, c->last,
                               c->note[0] ? c->note : NULL};
    }
    page.cases = pc, page.ncase = R.ncase;
    page.bars_csv = "bars.csv";
  }
  if (rc == EXIT_BAD_INPUT || rc == EXIT_OUTPUT) {
    plot_report_free(pr);
    return rc;
  }
  int wr = plot_report_write(pr, &page, err, sizeof err);
  if (wr) {
    fprintf(stderr, "roverlab report: %s\n", err);
    rc = wr;
  }
  if (!wr && !quiet) {
    int b = plot_report_best(pr);
    printf("%s/index.html: %d Pareto designs, best compromise #%d%s\n", plot_report_dir(pr), plot_report_rows(pr),
           b + 1, R.rover[0] ? "" : " (a benchmark: no animations)");
  }
  plot_report_free(pr);
  return rc;
}
