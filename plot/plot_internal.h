/* plot_internal.h - what the figure files share: a CSV table, the drawing canvas, panels
 * with nice axes, legends, labels from column names, and the optimizer folder's layout. */
#ifndef ROVERLAB_PLOT_INTERNAL_H
#define ROVERLAB_PLOT_INTERNAL_H
#include <cairo.h>
#include <stddef.h>

#include "plot.h"

/* ---- CSV (csv.c) ------------------------------------------------------------------------- */

/* a CSV file held as text cells: a header row and nrow rows of ncol cells */
typedef struct PlotTable {
  char path[1024];
  int ncol, nrow;
  char **names; /* ncol header names */
  char **cells; /* nrow * ncol, row-major */
  int *line;    /* nrow: the file line each row starts on (the header is line 1) */
  char *buf;    /* storage of every string */
} PlotTable;

/* reads a whole file; an empty file, a missing header or rows with a different number of
 * fields than the header are errors. Returns PLOT_OK or PLOT_ERR_INPUT. */
int plot_table_read(const char *path, PlotTable *t, char *err, size_t err_size);
void plot_table_free(PlotTable *t);
/* the column named `name`, or -1 */
int plot_table_find(const PlotTable *t, const char *name);
/* the column named `name`; fails with a message listing what the file holds */
int plot_table_require(const PlotTable *t, const char *name, const char *why, char *err,
                       size_t err_size);
const char *plot_table_cell(const PlotTable *t, int row, int col);
/* a column as numbers into out[nrow]; with allow_missing an empty cell or "nan" reads as NAN,
 * otherwise it is an error like any non-numeric cell. */
int plot_table_numbers(const PlotTable *t, int col, int allow_missing, double *out, char *err,
                       size_t err_size);
/* the violation column: numbers, "inf" for a failed evaluation, NAN for an empty cell */
int plot_table_violations(const PlotTable *t, int vc, double *col, char *err, size_t err_size);
/* the table must have rows */
int plot_table_nonempty(const PlotTable *t, char *err, size_t err_size);

/* ---- canvas and text (canvas.c) ----------------------------------------------------------- */

typedef struct PlotRGB {
  double r, g, b;
} PlotRGB;

typedef struct PlotCanvas {
  cairo_surface_t *surface;
  cairo_t *cr;
  cairo_font_face_t *face[2]; /* regular, bold */
  int width, height;
  int svg;
  const char *path;
  unsigned char *data; /* the encoded file, written out by plot_canvas_finish */
  size_t size, cap;
  int oom;
} PlotCanvas;

/* .png or .svg (any case); -1 for anything else */
int plot_format_of(const char *path);
/* a blank white figure of w x h; PLOT_ERR_INPUT for a bad extension */
int plot_canvas_open(PlotCanvas *c, const char *path, int w, int h, char *err, size_t err_size);
/* encodes and writes the file; PLOT_ERR_OUTPUT when it cannot. Frees the canvas either way. */
int plot_canvas_finish(PlotCanvas *c, char *err, size_t err_size);
void plot_canvas_discard(PlotCanvas *c);

void plot_set_rgb(cairo_t *cr, PlotRGB c);
void plot_set_rgba(cairo_t *cr, PlotRGB c, double alpha);
/* text at (x, y): halign 0 left .. 1 right, valign 0 top .. 1 bottom of the font's box;
 * angle in radians, counter-clockwise on the page */
void plot_text(PlotCanvas *c, double x, double y, const char *s, double size, int bold,
               double halign, double valign, double angle);
double plot_text_width(PlotCanvas *c, const char *s, double size, int bold);

/* the qualitative palette (colour-blind safe), cycling */
PlotRGB plot_palette(int i);
/* a sequential colour map for t in 0..1 (dark blue to yellow) */
PlotRGB plot_colormap(double t);
extern const PlotRGB PLOT_INK, PLOT_GRID, PLOT_MUTED, PLOT_BASELINE;

/* marker shapes */
typedef enum PlotMarker { PLOT_DOT, PLOT_CROSS, PLOT_SQUARE, PLOT_DIAMOND } PlotMarker;
void plot_marker(cairo_t *cr, PlotMarker m, double x, double y, double r, PlotRGB fill,
                 double alpha, int outline);

/* ---- axes and panels (axes.c) ------------------------------------------------------------- */

typedef struct PlotAxis {
  double min, max, step; /* the frame's range and the tick spacing */
  double scale;          /* values are drawn multiplied by it (m shown in mm: 1000) */
  char label[160];
  /* a choice's axis: ncat names, NUL-separated from cat (held by the PlotSearch they come
   * from), value i standing for name i; its ticks are the names at 0 .. ncat - 1 */
  int ncat;
  const char *cat;
} PlotAxis;

typedef struct PlotPanel {
  double left, top, right, bottom; /* pixels */
  PlotAxis x, y;
} PlotPanel;

/* a frame from tick to tick covering the data range [lo, hi] (shown times a->scale, 0 taken
 * as 1), about `nticks` ticks; a single value gets a range around it, no value 0..1 */
void plot_axis_fit(PlotAxis *a, double lo, double hi, int nticks);
/* the widest tick label of an axis */
double plot_ticks_width(PlotCanvas *c, const PlotAxis *a);
/* the finite min and max of v[n] (times scale); returns the count of finite values */
int plot_range(const double *v, int n, double *lo, double *hi);
double plot_px(const PlotPanel *p, double x);
double plot_py(const PlotPanel *p, double y);
/* a tick value as text, with the decimals the step needs */
void plot_tick_text(double v, double step, char *buf, size_t size);
/* makes a a choice's axis of n names (NUL-separated from names): ticks a step of 1 apart,
 * drawn unscaled; the caller sets the range */
void plot_axis_categories(PlotAxis *a, int n, const char *names);
/* the ticks of an axis: count, the first at *k0 * a->step (on a choice's axis only its names'
 * positions) */
int plot_axis_ticks(const PlotAxis *a, double *k0);
/* the label of the tick at v (shown units): the name on a choice's axis, else the number */
void plot_axis_tick_label(const PlotAxis *a, double v, char *buf, size_t size);

enum {
  PLOT_TICKS_X = 1,
  PLOT_TICKS_Y = 2,
  PLOT_LABEL_X = 4,
  PLOT_LABEL_Y = 8, /* the y label rotated, left of the ticks */
  PLOT_GRID_XY = 16,
  PLOT_HEADING = 32 /* the y label as a heading above the panel instead */
};
/* background grid, frame, ticks with labels and axis labels as `flags` ask */
void plot_panel_axes(PlotCanvas *c, const PlotPanel *p, int flags);
void plot_panel_clip(PlotCanvas *c, const PlotPanel *p);
void plot_panel_unclip(PlotCanvas *c);
/* records the panel for the caller */
void plot_info_add(PlotInfo *info, const PlotPanel *p, const char *xname, const char *yname);
/* an axis's tick labels, "\n"-separated, as PlotPanelInfo holds them (whole labels only) */
void plot_info_ticks(const PlotAxis *a, char *out, size_t size);

/* a line through the points, broken where a value is not finite */
void plot_polyline(PlotCanvas *c, const PlotPanel *p, const double *x, const double *y, int n,
                   PlotRGB colour, double width, int dashed);
/* a grey line at y = 0 when the range spans it */
void plot_zero_line(PlotCanvas *c, const PlotPanel *p);
/* room left of a panel for its tick labels (and its axis label) */
double plot_left_margin(PlotCanvas *c, const PlotAxis *y, int with_label);
/* room below a panel for the x tick labels (and the axis label) */
double plot_bottom_margin(PlotCanvas *c, int with_label);
/* a small grey line of text at the figure's bottom left */
void plot_note(PlotCanvas *c, const char *text);

/* font sizes scale with the figure */
double plot_font(const PlotCanvas *c, double base);
/* the title, centred at the top; returns the y below it */
double plot_title(PlotCanvas *c, const char *title, const char *subtitle);

/* how a legend item is keyed: a line, a dashed line, a marker (as scattered: lighter, no
 * outline), an outlined marker, a filled box */
typedef enum PlotKey {
  PLOT_KEY_LINE,
  PLOT_KEY_DASH,
  PLOT_KEY_MARKER,
  PLOT_KEY_MARKER_OUTLINED,
  PLOT_KEY_BOX
} PlotKey;
typedef struct PlotLegendItem {
  const char *label;
  PlotRGB colour;
  PlotKey key;
  PlotMarker marker;
} PlotLegendItem;
/* one centred row (wrapping into more rows when needed) between x0 and x1 starting at y;
 * returns the y below it */
double plot_legend_row(PlotCanvas *c, const PlotLegendItem *items, int n, double x0, double x1,
                       double y);
/* the height plot_legend_row would take */
double plot_legend_height(PlotCanvas *c, const PlotLegendItem *items, int n, double x0, double x1);

/* ---- labels from column names (labels.c) ------------------------------------------------- */

/* "w3_torque_Nm" -> label "torque", unit "N m", wheel 3; unknown names keep their words */
typedef struct PlotQuantity {
  char label[96];
  char unit[24];
  int wheel; /* 0 when the column is not per-wheel */
} PlotQuantity;
void plot_quantity(const char *column, PlotQuantity *q);
/* "label [unit]" for a column whose values span max |v| = `extent`; sets the scale (m shown
 * in mm when the values are below 0.1 m) */
void plot_axis_label(PlotAxis *a, const char *column, double extent);
/* the part of a per-wheel column after "w<i>_", or the whole name */
const char *plot_wheel_quantity(const char *column, int *wheel);

/* ---- the optimizer's folder (optim_files.c) ------------------------------------------------ */

#define PLOT_MAX_NAMES 64
#define PLOT_LEVEL_TEXT 16384 /* the names of every choice variable's values, NULs included */
typedef struct PlotSearch {
  int nvar, nobj;
  char var[PLOT_MAX_NAMES][64];
  double vmin[PLOT_MAX_NAMES], vmax[PLOT_MAX_NAMES];
  int has_bounds[PLOT_MAX_NAMES];
  char obj[PLOT_MAX_NAMES][64];
  int maximize[PLOT_MAX_NAMES];
  int from_json; /* read from search.json */
  /* a choice variable whose values are names: nlevel[k] of them, NUL-separated from
   * level_text + level_at[k] (0 for a variable of numbers); level_listed[k] when search.json
   * listed them, else they are the names the files hold */
  int nlevel[PLOT_MAX_NAMES], level_at[PLOT_MAX_NAMES], level_listed[PLOT_MAX_NAMES];
  int level_used;
  char level_text[PLOT_LEVEL_TEXT];
} PlotSearch;

/* an input path split into the folder and, when it names a file, that file */
typedef struct PlotInput {
  char dir[1024];
  char file[1024]; /* "" when the input is the folder */
} PlotInput;
int plot_input_resolve(const char *input, PlotInput *in, char *err, size_t err_size);
/* DIR/name when the file exists (into out), else "" */
int plot_input_file(const PlotInput *in, const char *name, char *out, size_t size);

/* the variables and objectives: DIR/search.json when present, else the columns of `t`
 * before "violation" split by `objectives` ("a,b:max") into objectives and variables */
int plot_search_load(const PlotInput *in, const PlotTable *t, const char *objectives,
                     PlotSearch *s, char *err, size_t err_size);
/* each variable and objective of s must be a column of t */
int plot_search_check(const PlotSearch *s, const PlotTable *t, char *err, size_t err_size);
/* the index of variable `name` in s, added (without bounds) when s does not have it; -1 when
 * s is full */
int plot_search_variable(PlotSearch *s, const char *name);
/* variable k's values when they are names: search.json's list, else, when a cell of its
 * column in one of the nt tables holds a name, every distinct non-empty cell in the order it
 * first appears, table after table (s->nlevel[k] stays 0 for a variable of numbers) */
int plot_search_levels(PlotSearch *s, int k, const PlotTable *const *t, int nt, char *err,
                       size_t err_size);
/* variable k's column of t as numbers into out[t->nrow]: a name as the index of its value
 * (one search.json does not list is an error), a number as plot_table_numbers reads it
 * (empty or nan: NAN) */
int plot_table_variable(const PlotTable *t, const PlotSearch *s, int k, double *out, char *err,
                        size_t err_size);
/* variable k as an axis of names (no change when its values are numbers) */
void plot_search_axis(const PlotSearch *s, int k, PlotAxis *a);

/* the options' size, else the kind's default */
void plot_size(PlotKind kind, const PlotOptions *opt, int *w, int *h);

/* ---- figures ---------------------------------------------------------------------------- */

typedef int (*PlotFigureFn)(const char *input, const char *out, const PlotOptions *opt,
                            PlotInfo *info, char *err, size_t err_size);
int plot_telemetry(const char *input, const char *out, const PlotOptions *opt, PlotInfo *info,
                   char *err, size_t err_size);
int plot_wheel(const char *input, const char *out, const PlotOptions *opt, PlotInfo *info,
               char *err, size_t err_size);
int plot_front(const char *input, const char *out, const PlotOptions *opt, PlotInfo *info,
               char *err, size_t err_size);
int plot_parallel(const char *input, const char *out, const PlotOptions *opt, PlotInfo *info,
                  char *err, size_t err_size);
int plot_bars(const char *input, const char *out, const PlotOptions *opt, PlotInfo *info,
              char *err, size_t err_size);
int plot_map(const char *input, const char *out, const PlotOptions *opt, PlotInfo *info,
             char *err, size_t err_size);
int plot_hypervolume(const char *input, const char *out, const PlotOptions *opt,
                     PlotInfo *info, char *err, size_t err_size);

/* splits a comma list into at most max trimmed items held in buf; returns the count or -1 */
int plot_split_list(const char *list, char *buf, size_t size, char **items, int max);
/* formats into err; returns code */
int plot_fail(char *err, size_t err_size, int code, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

#endif
