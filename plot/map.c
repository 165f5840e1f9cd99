/* map.c - the feasible-region map (map.csv): two design variables on the axes (a choice of
 * names with its names as the ticks), each grid point a cell coloured by an objective (or by
 * feasibility), infeasible cells grey, and the boundary of the non-dominated set S
 * (on_front) drawn around its cells. Rows that share a cell (more variables mapped than
 * shown) fill it together: feasible when any is, on the front when any is, coloured by the
 * best feasible value. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot_internal.h"

#define MAX_GRID 4000

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* the distinct sorted values of v[n] into out; returns the count, or -1 beyond max */
static int distinct(const double *v, int n, double *out, int max, double *tmp) {
  memcpy(tmp, v, sizeof(double) * (size_t)n);
  qsort(tmp, (size_t)n, sizeof *tmp, cmp_double);
  int k = 0;
  for (int i = 0; i < n; i++) {
    double span = fabs(tmp[n - 1] - tmp[0]);
    if (k && tmp[i] - out[k - 1] <= 1e-9 * fmax(span, fabs(tmp[i]))) continue;
    if (k == max) return -1;
    out[k++] = tmp[i];
  }
  return k;
}

/* cell edges halfway between grid values, the outer ones half a spacing out */
static void edges(const double *g, int n, double *e) {
  if (n == 1) {
    double d = g[0] != 0 ? fabs(g[0]) * 0.05 : 0.5;
    e[0] = g[0] - d;
    e[1] = g[0] + d;
    return;
  }
  for (int i = 1; i < n; i++) e[i] = 0.5 * (g[i - 1] + g[i]);
  e[0] = g[0] - (e[1] - g[0]);
  e[n] = g[n - 1] + (g[n - 1] - e[n - 1]);
}

static int nearest(const double *g, int n, double v) {
  int lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    int mid = (lo + hi) / 2;
    if (g[mid] <= v) lo = mid;
    else hi = mid;
  }
  return fabs(g[hi] - v) < fabs(g[lo] - v) ? hi : lo;
}

/* is the name one of the map's bookkeeping columns */
static int special(const char *name) { return strcmp(name, "feasible") == 0 || strcmp(name, "on_front") == 0; }

int plot_map(const char *input, const char *out, const PlotOptions *opt, PlotInfo *info,
             char *err, size_t err_size) {
  PlotInput in;
  int rc = plot_input_resolve(input, &in, err, err_size);
  if (rc) return rc;
  char path[1100], sj[1100];
  if (!plot_input_file(&in, "map.csv", path, sizeof path)) {
    if (in.file[0]) snprintf(path, sizeof path, "%s", in.file);
    else
      return plot_fail(err, err_size, PLOT_ERR_INPUT, "%s/map.csv: no such file: expected the output of roverlab map (map.csv)", in.dir);
  }
  PlotTable t;
  if ((rc = plot_table_read(path, &t, err, err_size))) return rc;
  PlotSearch s;
  memset(&s, 0, sizeof s);
  if (!rc && (plot_input_file(&in, "search.json", sj, sizeof sj) || opt->objectives))
    rc = plot_search_load(&in, &t, opt->objectives, &s, err, err_size);
  int fc = rc ? -1 : plot_table_require(&t, "feasible", "a feasible column (0 or 1) in map.csv", err, err_size);
  if (!rc && fc < 0) rc = PLOT_ERR_INPUT;
  if (!rc) rc = plot_table_nonempty(&t, err, err_size);
  /* the axes: --x/--y, else the first variables of search.json in the file, else its first columns */
  const char *xn = opt->x, *yn = opt->y;
  for (int k = 0; k < s.nvar && (!xn || !yn); k++)
    if (plot_table_find(&t, s.var[k]) >= 0 && !(xn && strcmp(xn, s.var[k]) == 0)) {
      if (!xn) xn = s.var[k];
      else if (!yn) yn = s.var[k];
    }
  for (int c = 0; c < t.ncol && (!xn || !yn); c++)
    if (!special(t.names[c]) && !(xn && strcmp(xn, t.names[c]) == 0)) {
      if (!xn) xn = t.names[c];
      else if (!yn) yn = t.names[c];
    }
  int xc = -1, yc = -1, cc = -1;
  if (!rc && (!xn || !yn)) rc = plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: fewer than two variable columns: expected two to map", path);
  if (!rc && (xc = plot_table_require(&t, xn, "the --x variable", err, err_size)) < 0) rc = PLOT_ERR_INPUT;
  if (!rc && (yc = plot_table_require(&t, yn, "the --y variable", err, err_size)) < 0) rc = PLOT_ERR_INPUT;
  if (!rc && xc == yc) rc = plot_fail(err, err_size, PLOT_ERR_INPUT, "--x and --y both %s: expected two different variables", xn);
  /* the colour: --color, else the first objective in the file, else feasibility */
  const char *cn = opt->color;
  int maximize = 0;
  for (int k = 0; k < s.nobj && !cn; k++)
    if (plot_table_find(&t, s.obj[k]) >= 0) cn = s.obj[k];
  for (int k = 0; k < s.nobj && cn; k++)
    if (strcmp(s.obj[k], cn) == 0) maximize = s.maximize[k];
  if (!cn) cn = "feasible";
  int by_feas = strcmp(cn, "feasible") == 0;
  if (!rc && !by_feas && (cc = plot_table_require(&t, cn, "the --color column", err, err_size)) < 0) rc = PLOT_ERR_INPUT;
  int n = rc ? 0 : t.nrow;
  double *v = malloc(sizeof(double) * (size_t)(n + 1) * 6);
  double *gx = malloc(sizeof(double) * (MAX_GRID * 2 + 2) * 2), *gy = gx ? gx + MAX_GRID : NULL;
  if (!rc && (!v || !gx)) rc = plot_fail(err, err_size, PLOT_ERR_INPUT, "out of memory");
  double *xv = v, *yv = v + n, *cv_ = v + 2 * n, *feas = v + 3 * n, *front = v + 4 * n, *tmp = v + 5 * n;
  int oc = rc ? -1 : plot_table_find(&t, "on_front");
  /* the axes' variables: a choice of names is numbered in search.json's order (else in the
   * order its names first appear) */
  int xk = rc ? -1 : plot_search_variable(&s, xn), yk = rc ? -1 : plot_search_variable(&s, yn);
  const PlotTable *tables[1] = {&t};
  if (!rc && (xk < 0 || yk < 0)) rc = plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: more than %d variables: expected fewer", path, PLOT_MAX_NAMES);
  if (!rc) rc = plot_search_levels(&s, xk, tables, 1, err, err_size);
  if (!rc) rc = plot_search_levels(&s, yk, tables, 1, err, err_size);
  if (!rc) rc = plot_table_variable(&t, &s, xk, xv, err, err_size);
  if (!rc) rc = plot_table_variable(&t, &s, yk, yv, err, err_size);
  for (int r = 0; r < n && !rc; r++)
    if (isnan(xv[r]) || isnan(yv[r]))
      rc = plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: line %d: an empty grid coordinate: "
                     "expected a number or a choice's value", path, t.line[r]);
  if (!rc) rc = plot_table_numbers(&t, fc, 0, feas, err, err_size);
  if (!rc && cc >= 0) rc = plot_table_numbers(&t, cc, 1, cv_, err, err_size);
  if (!rc && oc >= 0) rc = plot_table_numbers(&t, oc, 0, front, err, err_size);
  for (int r = 0; r < n && !rc; r++) {
    if (feas[r] != 0 && feas[r] != 1)
      rc = plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: line %d, column \"feasible\": %g: expected 0 or 1", path, t.line[r], feas[r]);
    if (oc >= 0 && front[r] != 0 && front[r] != 1)
      rc = plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: line %d, column \"on_front\": %g: expected 0 or 1", path, t.line[r], front[r]);
    if (oc < 0) front[r] = 0;
  }
  int nx = 0, ny = 0;
  if (!rc) {
    nx = distinct(xv, n, gx, MAX_GRID - 1, tmp);
    ny = distinct(yv, n, gy, MAX_GRID - 1, tmp);
    if (nx < 0 || ny < 0)
      rc = plot_fail(err, err_size, PLOT_ERR_INPUT, "%s: more than %d distinct values of %s: expected a grid", path,
                     MAX_GRID - 1, nx < 0 ? xn : yn);
  }
  /* the cells: state 0 empty, 1 infeasible, 2 feasible; value; on the front */
  signed char *state = NULL, *onf = NULL;
  double *val = NULL;
  if (!rc) {
    state = calloc((size_t)nx * ny, 1);
    onf = calloc((size_t)nx * ny, 1);
    val = malloc(sizeof(double) * (size_t)nx * ny);
    if (!state || !onf || !val) rc = plot_fail(err, err_size, PLOT_ERR_INPUT, "out of memory");
  }
  double vlo = INFINITY, vhi = -INFINITY;
  int nfeas = 0, nfront = 0;
  for (int i = 0; !rc && i < nx * ny; i++) val[i] = NAN;
  for (int r = 0; r < n && !rc; r++) {
    int i = nearest(gx, nx, xv[r]), j = nearest(gy, ny, yv[r]);
    size_t q = (size_t)j * nx + i;
    if (feas[r] == 1) {
      state[q] = 2;
      nfeas++;
      if (!by_feas && isfinite(cv_[r]) && (!isfinite(val[q]) || (maximize ? cv_[r] > val[q] : cv_[r] < val[q]))) val[q] = cv_[r];
    } else if (state[q] == 0) {
      state[q] = 1;
    }
    if (front[r] == 1) onf[q] = 1, nfront++;
  }
  for (int i = 0; !rc && i < nx * ny; i++)
    if (state[i] == 2 && isfinite(val[i])) vlo = fmin(vlo, val[i]), vhi = fmax(vhi, val[i]);

  PlotCanvas cv;
  int W, H;
  plot_size(PLOT_MAP, opt, &W, &H);
  if (!rc) rc = plot_canvas_open(&cv, out, W, H, err, err_size);
  if (rc) {
    free(state);
    free(onf);
    free(val);
    free(v);
    free(gx);
    plot_table_free(&t);
    return rc;
  }
  double *ex = gx + 2 * MAX_GRID, *ey = ex + MAX_GRID + 1;
  edges(gx, nx, ex);
  edges(gy, ny, ey);
  PlotPanel p = {0};
  plot_axis_label(&p.x, xn, fmax(fabs(ex[0]), fabs(ex[nx])));
  plot_axis_label(&p.y, yn, fmax(fabs(ey[0]), fabs(ey[ny])));
  plot_axis_fit(&p.x, ex[0], ex[nx], 7);
  plot_axis_fit(&p.y, ey[0], ey[ny], 7);
  /* a choice of names: its names under its cells */
  plot_search_axis(&s, xk, &p.x);
  plot_search_axis(&s, yk, &p.y);
  /* the frame ends at the outer cells */
  p.x.min = ex[0] * p.x.scale;
  p.x.max = ex[nx] * p.x.scale;
  p.y.min = ey[0] * p.y.scale;
  p.y.max = ey[ny] * p.y.scale;
  PlotAxis ca = {0};
  if (!by_feas) {
    plot_axis_label(&ca, cn, fmax(fabs(vlo), fabs(vhi)));
    plot_axis_fit(&ca, vlo, vhi, 6);
    if (isfinite(vlo)) {
      /* the colour bar spans the values */
      ca.min = vlo * ca.scale;
      ca.max = vhi * ca.scale;
      if (ca.max <= ca.min) ca.max = ca.min + fmax(fabs(ca.min) * 0.1, 1e-9);
    }
  }
  char sub[1300];
  snprintf(sub, sizeof sub, "%s  \xc2\xb7  %d x %d grid, %d of %d points feasible, %d in S", path, nx, ny, nfeas, n, nfront);
  double y = plot_title(&cv, opt->title ? opt->title : "Feasible-region map", sub);
  const PlotRGB feas_col = {0.55, 0.80, 0.70}, infeas_col = {0.86, 0.86, 0.87}, s_col = {0.05, 0.05, 0.08};
  PlotLegendItem items[3];
  int ni = 0;
  if (by_feas) items[ni++] = (PlotLegendItem){"feasible", feas_col, PLOT_KEY_BOX, PLOT_DOT};
  items[ni++] = (PlotLegendItem){"infeasible", infeas_col, PLOT_KEY_BOX, PLOT_DOT};
  items[ni++] = (PlotLegendItem){"non-dominated set S (boundary)", s_col, PLOT_KEY_LINE, PLOT_DOT};
  double left = plot_left_margin(&cv, &p.y, 1);
  double barw = by_feas ? 0 : plot_font(&cv, 18) + plot_ticks_width(&cv, &ca) + plot_font(&cv, 46);
  double right = cv.width - plot_font(&cv, 24) - barw;
  y = plot_legend_row(&cv, items, ni, left, right, y);
  p.left = left;
  p.right = right;
  p.top = y + 4;
  p.bottom = cv.height - plot_bottom_margin(&cv, 1);
  cairo_t *cr = cv.cr;
  /* cells, edge to edge */
  for (int j = 0; j < ny; j++)
    for (int i = 0; i < nx; i++) {
      size_t q = (size_t)j * nx + i;
      if (!state[q]) continue;
      PlotRGB col = state[q] == 1 ? infeas_col : by_feas ? feas_col : isfinite(val[q]) ? plot_colormap((val[q] * ca.scale - ca.min) / (ca.max - ca.min)) : infeas_col;
      double x0 = floor(plot_px(&p, ex[i])), x1 = ceil(plot_px(&p, ex[i + 1]));
      double y0 = floor(plot_py(&p, ey[j + 1])), y1 = ceil(plot_py(&p, ey[j]));
      plot_set_rgb(cr, col);
      cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
      cairo_fill(cr);
    }
  plot_panel_axes(&cv, &p, PLOT_TICKS_X | PLOT_TICKS_Y | PLOT_LABEL_X | PLOT_LABEL_Y);
  /* S: every cell edge between a cell in S and one outside it, black on a white halo */
  cairo_save(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_SQUARE);
  cairo_new_path(cr);
  for (int j = 0; j < ny; j++)
    for (int i = 0; i < nx; i++) {
      if (!onf[(size_t)j * nx + i]) continue;
      double x0 = plot_px(&p, ex[i]), x1 = plot_px(&p, ex[i + 1]), y0 = plot_py(&p, ey[j]), y1 = plot_py(&p, ey[j + 1]);
      if (i == 0 || !onf[(size_t)j * nx + i - 1]) cairo_move_to(cr, x0, y0), cairo_line_to(cr, x0, y1);
      if (i == nx - 1 || !onf[(size_t)j * nx + i + 1]) cairo_move_to(cr, x1, y0), cairo_line_to(cr, x1, y1);
      if (j == 0 || !onf[(size_t)(j - 1) * nx + i]) cairo_move_to(cr, x0, y0), cairo_line_to(cr, x1, y0);
      if (j == ny - 1 || !onf[(size_t)(j + 1) * nx + i]) cairo_move_to(cr, x0, y1), cairo_line_to(cr, x1, y1);
    }
  cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
  cairo_set_line_width(cr, plot_font(&cv, 2.6) + 3);
  cairo_stroke_preserve(cr);
  plot_set_rgb(cr, s_col);
  cairo_set_line_width(cr, plot_font(&cv, 2.6));
  cairo_stroke(cr);
  cairo_restore(cr);
  plot_info_add(info, &p, xn, yn);

  if (!by_feas) {
    /* the colour bar */
    PlotPanel bar;
    memset(&bar, 0, sizeof bar);
    bar.left = right + plot_font(&cv, 18);
    bar.top = p.top;
    bar.right = right + plot_font(&cv, 36);
    bar.bottom = p.bottom;
    bar.y = ca;
    bar.x.min = 0;
    bar.x.max = 1;
    bar.x.step = 1;
    bar.x.scale = 1;
    int steps = 256;
    for (int k = 0; k < steps; k++) {
      double y0 = bar.bottom - (double)(k + 1) / steps * (bar.bottom - bar.top), y1 = bar.bottom - (double)k / steps * (bar.bottom - bar.top);
      plot_set_rgb(cr, plot_colormap((k + 0.5) / steps));
      cairo_rectangle(cr, bar.left, floor(y0), bar.right - bar.left, ceil(y1) - floor(y0));
      cairo_fill(cr);
    }
    /* ticks on the right of the bar */
    double kk = ceil(ca.min / ca.step - 1e-6);
    for (double v2 = kk * ca.step; v2 <= ca.max + 1e-9 * fabs(ca.step); v2 += ca.step) {
      double yy = bar.bottom - (v2 - ca.min) / (ca.max - ca.min) * (bar.bottom - bar.top);
      char tt[64];
      plot_tick_text(v2, ca.step, tt, sizeof tt);
      plot_set_rgb(cr, PLOT_INK);
      cairo_move_to(cr, bar.right, round(yy) + 0.5);
      cairo_line_to(cr, bar.right + 4, round(yy) + 0.5);
      cairo_set_line_width(cr, 1);
      cairo_stroke(cr);
      plot_text(&cv, bar.right + 7, yy, tt, plot_font(&cv, 12), 0, 0, 0.5, 0);
    }
    char lab[200];
    snprintf(lab, sizeof lab, "%s%s", ca.label, maximize ? "  (best: max)" : "  (best: min)");
    plot_text(&cv, bar.right + 12 + plot_ticks_width(&cv, &ca), 0.5 * (bar.top + bar.bottom), lab, plot_font(&cv, 13.5), 0, 0.5, 0, M_PI / 2);
    plot_info_add(info, &bar, "", cn);
  }
  if (info) {
    info->width = cv.width;
    info->height = cv.height;
  }
  free(state);
  free(onf);
  free(val);
  free(v);
  free(gx);
  plot_table_free(&t);
  return plot_canvas_finish(&cv, err, err_size);
}
