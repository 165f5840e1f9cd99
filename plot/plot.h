/* plot.h - figures (PNG or SVG, chosen by the output file's extension) from the files the
 * other roverlab commands write: telemetry time plots, the wheel test bed's curves, Pareto
 * fronts, parallel coordinates, bars of designs against a baseline, feasible-region maps and
 * hypervolume histories. The module reads files only; every call takes its state explicitly
 * and keeps none between calls. */
#ifndef ROVERLAB_PLOT_H
#define ROVERLAB_PLOT_H
#include <stddef.h>

/* return codes; they equal the executable's exit codes */
typedef enum PlotStatus {
  PLOT_OK = 0,
  PLOT_ERR_OUTPUT = 1, /* the figure could not be written (unwritable path, cairo failure) */
  PLOT_ERR_INPUT = 2   /* bad usage or bad input: missing file or column, empty CSV, bad cell */
} PlotStatus;

typedef enum PlotKind {
  PLOT_TELEMETRY = 0, /* roverlab sim telemetry.csv: panels over time */
  PLOT_WHEEL,         /* roverlab wheel CSV: DP/W and T/(rW) against slip, sinkage */
  PLOT_FRONT,         /* optimizer folder: Pareto front over all evaluations */
  PLOT_PARALLEL,      /* optimizer folder: parallel coordinates, Pareto set highlighted */
  PLOT_BARS,          /* CSV with design, case and metric columns: designs against a baseline */
  PLOT_MAP,           /* map.csv: feasible-region map with the non-dominated set S */
  PLOT_HYPERVOLUME,   /* history.csv: hypervolume against evaluations */
  PLOT_NKIND
} PlotKind;

/* what a figure shows; NULL strings and 0 sizes take the kind's defaults */
typedef struct PlotOptions {
  int width, height;      /* pixels (PNG) or points (SVG) */
  const char *title;      /* the figure's title */
  const char *columns;    /* comma list: telemetry columns or per-wheel quantities (slip,
                             sinkage_m...), parallel axes, bars metrics */
  const char *objectives; /* comma list of objective columns, each optionally :min or :max,
                             when the folder has no search.json */
  const char *x, *y;      /* map: the variables on the axes */
  const char *color;      /* map: the column that colours the cells, or "feasible" */
  const char *baseline;   /* bars: the baseline design (default "baseline", else the first) */
} PlotOptions;

/* where a panel was drawn and which data range its frame spans: pixel coordinates from the
 * top-left corner; a data point (x, y) lands at left + (x - xmin) / (xmax - xmin) * (right -
 * left), bottom - (y - ymin) / (ymax - ymin) * (bottom - top). A parallel-coordinates axis is
 * a panel with left == right. */
typedef struct PlotPanelInfo {
  double left, top, right, bottom;
  double xmin, xmax, ymin, ymax;
  char xname[64], yname[64]; /* the columns on the axes ("" when none) */
  /* the labels of each axis's ticks in order, "\n"-separated ("" when it has none): numbers,
   * or a choice variable's names */
  char xticks[256], yticks[256];
} PlotPanelInfo;

#define PLOT_MAX_PANELS 64
typedef struct PlotInfo {
  int width, height; /* of the figure */
  int npanel;
  PlotPanelInfo panel[PLOT_MAX_PANELS];
} PlotInfo;

/* the defaults: every field unset */
PlotOptions plot_options_default(void);
/* the kind of a name ("telemetry", "wheel", ...), or -1 */
int plot_kind_from_name(const char *name);
const char *plot_kind_name(PlotKind kind);
/* the figure size used when the options give none */
void plot_default_size(PlotKind kind, int *width, int *height);

/* draws one figure from `input` (a file, or for front, parallel, map and hypervolume also the
 * optimizer's output folder) into `out` (.png or .svg). `info` (may be NULL) receives the
 * panels' placement. Returns a PlotStatus; on error `err` holds one line naming the file, the
 * row or column and what was expected. Nothing is written on an input error. */
int plot_draw(PlotKind kind, const char *input, const char *out, const PlotOptions *opt,
              PlotInfo *info, char *err, size_t err_size);

/* the optimizer's figures: DIR/plots/front.png, parallel.png (from pareto.csv and
 * evaluations.csv), hypervolume.png (history.csv) and map.png (map.csv), each drawn when
 * its file is there; DIR/plots/ is created. Fails when none of the files exists. */
int plot_optim_dir(const char *dir, char *err, size_t err_size);

/* ---- the report page (report.c) ------------------------------------------------------------
 *
 *   PlotReport *r = plot_report_open(dir, err, sizeof err);   (search.json, pareto.csv, ...)
 *   int b = plot_report_best(r);          the best compromise among the Pareto designs
 *   ... the caller makes the animations and the bars' CSV in DIR/report/ ...
 *   plot_report_write(r, &page, err, sizeof err);            DIR/report/index.html + figures
 *   plot_report_free(r);
 *
 * The best compromise: each objective normalised over the front's designs, 0 at the best value
 * and 1 at the worst; the design whose largest normalised objective is smallest (min-max),
 * ties broken by the smaller sum, then by the earlier row. Only feasible designs (violation
 * <= 0) are considered, or, when the front holds none, those of the smallest violation. */
typedef struct PlotReport PlotReport;

/* reads DIR/search.json, DIR/pareto.csv and DIR/evaluations.csv (history.csv when there) and
 * chooses the best compromise. NULL with err (naming the file and what was expected) on bad
 * input. */
PlotReport *plot_report_open(const char *dir, char *err, size_t err_size);
void plot_report_free(PlotReport *r);
/* the Pareto designs (rows of pareto.csv) and the best compromise's row */
int plot_report_rows(const PlotReport *r);
int plot_report_best(const PlotReport *r);
/* the variables: their names and a row's value as pareto.csv writes it */
int plot_report_nvar(const PlotReport *r);
const char *plot_report_var_name(const PlotReport *r, int k);
const char *plot_report_var_text(const PlotReport *r, int row, int k);

/* one case's animation of the best compromise beside the baseline */
typedef struct PlotReportCase {
  const char *name;     /* the case's name */
  const char *scenario; /* its scenario */
  const char *video;    /* an MP4 relative to DIR/report/, or NULL */
  const char *first, *last; /* its first and last frames (PNG, relative), or NULL */
  const char *note;     /* a line on the runs (outcomes, distances), or NULL */
} PlotReportCase;

typedef struct PlotReportPage {
  const char *rover;          /* the problem's rover; NULL for a benchmark problem */
  const char *no_animation;   /* why there are no animations (NULL when there are) */
  const char *frames_only;    /* why the animations are frames, not videos (NULL: videos) */
  const PlotReportCase *cases;
  int ncase;
  const char *bars_csv;       /* the bars' CSV (design, case, metrics) relative to
                                 DIR/report/, drawn as bars.png; NULL for none */
  const char *no_bars;        /* why there are no bars (NULL when there are) */
} PlotReportPage;

/* draws the figures (front, parallel, hypervolume, bars) into DIR/report/ and writes
 * DIR/report/index.html: one page with no external reference. PLOT_ERR_OUTPUT when a file
 * cannot be written, PLOT_ERR_INPUT on bad data (the bars' CSV). */
int plot_report_write(PlotReport *r, const PlotReportPage *page, char *err, size_t err_size);
/* DIR/report/ (made by plot_report_open's caller with plot_report_dir) */
const char *plot_report_dir(const PlotReport *r);

#endif
