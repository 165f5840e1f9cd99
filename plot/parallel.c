/* parallel.c - parallel coordinates: one vertical axis per variable (spanning its bounds
 * from search.json, else its data; a choice of names has its names at evenly spaced ticks)
 * and per objective, one polyline per evaluation, the Pareto set drawn over the rest. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot_data.h"

#define MAX_AXES 64

typedef struct Axis {
  const char *name;
  int is_obj, k; /* objective or variable number k */
  PlotAxis a;    /* range, ticks (a choice's names) and label */
} Axis;

/* where a value sits on an axis, 0 at the bottom to 1 at the top */
static double frac(const PlotAxis *a, double v) { return (v * a->scale - a->min) / (a->max - a->min); }

static void draw_lines(PlotCanvas *c, const Axis *ax, int n, const double *xs, double top,
                       double bottom, const double *var, const double *obj, PlotRGB col,
                       double alpha, double width) {
  cairo_t *cr = c->cr;
  cairo_save(cr);
  plot_set_rgba(cr, col, alpha);
  cairo_set_line_width(cr, width);
  int open = 0;
  for (int i = 0; i < n; i++) {
    double v = ax[i].is_obj ? obj[ax[i].k] : var[ax[i].k];
    if (!isfinite(v)) {
      open = 0;
      continue;
    }
    double y = bottom - frac(&ax[i].a, v) * (bottom - top);
    if (open) cairo_line_to(cr, xs[i], y);
    else cairo_move_to(cr, xs[i], y);
    open = 1;
  }
  cairo_stroke(cr);
  cairo_restore(cr);
}

/* an axis's range and ticks: a variable spans its bounds (a choice of names its names, first
 * at the bottom), else the values of the evaluations and the Pareto set */
static void axis_range(Axis *x, const PlotOptimData *d) {
  const PlotSearch *s = &d->s;
  double lo = INFINITY, hi = -INFINITY;
  const double *ev = x->is_obj ? d->eval_obj : d->eval_var, *pv = x->is_obj ? d->par_obj : d->par_var;
  int stride = x->is_obj ? s->nobj : s->nvar;
  for (int r = 0; r < d->neval; r++) plot_range(&ev[(size_t)r * stride + x->k], 1, &lo, &hi);
  for (int r = 0; r < d->npar; r++) plot_range(&pv[(size_t)r * stride + x->k], 1, &lo, &hi);
  PlotAxis *pa = &x->a;
  memset(pa, 0, sizeof *pa);
  if (x->is_obj) {
    plot_objective_label(pa, s, x->k, fmax(fabs(lo), fabs(hi)));
    plot_axis_fit(pa, lo, hi, 5);
  } else if (s->nlevel[x->k] > 0) {
    int m = s->nlevel[x->k];
    plot_axis_label(pa, x->name, m);
    plot_search_axis(s, x->k, pa);
    pa->min = m > 1 ? 0 : -0.5;
    pa->max = m > 1 ? m - 1 : 0.5;
  } else if (s->has_bounds[x->k]) {
    /* a variable spans its bounds exactly; ticks at nice values inside */
    plot_axis_label(pa, x->name, fmax(fabs(s->vmin[x->k]), fabs(s->vmax[x->k])));
    plot_axis_fit(pa, s->vmin[x->k], s->vmax[x->k], 5);
    pa->min = s->vmin[x->k] * pa->scale;
    pa->max = s->vmax[x->k] * pa->scale;
  } else {
    plot_axis_label(pa, x->name, fmax(fabs(lo), fabs(hi)));
    plot_axis_fit(pa, lo, hi, 5);
  }
}

/* one vertical axis at x: the line, its ticks (a choice's names) and its name above */
static void draw_axis(PlotCanvas *cv, const Axis *x, double xpos, double top, double bottom,
                      double spacing) {
  const PlotAxis *a = &x->a;
  cairo_t *cr = cv->cr;
  double fs = plot_font(cv, 12), lab = plot_font(cv, 12.5);
  cairo_save(cr);
  plot_set_rgb(cr, PLOT_INK);
  cairo_set_line_width(cr, 1.4);
  cairo_move_to(cr, round(xpos) + 0.5, top);
  cairo_line_to(cr, round(xpos) + 0.5, bottom);
  cairo_stroke(cr);
  cairo_restore(cr);
  double k0;
  int nt = plot_axis_ticks(a, &k0);
  for (int k = 0; k < nt; k++) {
    double v = (k0 + k) * a->step, yy = bottom - (v - a->min) / (a->max - a->min) * (bottom - top);
    char t[64];
    plot_axis_tick_label(a, v, t, sizeof t);
    plot_set_rgb(cr, PLOT_MUTED);
    cairo_move_to(cr, xpos - 4, round(yy) + 0.5);
    cairo_line_to(cr, xpos, round(yy) + 0.5);
    cairo_stroke(cr);
    /* a halo keeps tick labels readable over the lines */
    double tw = plot_text_width(cv, t, fs * 0.92, 0);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.8);
    cairo_rectangle(cr, xpos - 6 - tw - 1, yy - fs * 0.55, tw + 2, fs * 1.1);
    cairo_fill(cr);
    plot_set_rgb(cr, PLOT_INK);
    plot_text(cv, xpos - 6, yy, t, fs * 0.92, 0, 1, 0.5, 0);
  }
  /* "wheel radius [m]  (min)": name on one line, unit and sense below */
  char name[160], unit[64] = "";
  snprintf(name, sizeof name, "%s", a->label);
  char *br = strstr(name, " [");
  if (br) {
    snprintf(unit, sizeof unit, "%s", br + 1);
    *br = 0;
  } else {
    char *sense = strstr(name, "  (");
    if (sense) {
      snprintf(unit, sizeof unit, "%s", sense + 2);
      *sense = 0;
    }
  }
  double size = lab;
  double wmax = fmax(plot_text_width(cv, name, size, 1), plot_text_width(cv, unit, size, 0));
  if (wmax > spacing * 0.94) size *= spacing * 0.94 / wmax;
  wmax = fmax(plot_text_width(cv, name, size, 1), plot_text_width(cv, unit, size * 0.95, 0));
  /* the outer names stay inside the figure */
  double xc = fmin(fmax(xpos, 4 + wmax / 2), cv->width - 4 - wmax / 2);
  plot_set_rgb(cr, x->is_obj ? plot_palette(3) : PLOT_INK);
  plot_text(cv, xc, top - lab * 2.6, name, size, 1, 0.5, 0, 0);
  plot_set_rgb(cr, PLOT_MUTED);
  plot_text(cv, xc, top - lab * 1.35, unit, size * 0.95, 0, 0.5, 0, 0);
}

int plot_parallel(const char *input, const char *out, const PlotOptions *opt, PlotInfo *info,
                  char *err, size_t err_size) {
  PlotOptimData d;
  int rc = plot_optim_load(input, opt->objectives, &d, err, err_size);
  if (rc) return rc;
  const PlotSearch *s = &d.s;
  Axis ax[MAX_AXES];
  int n = 0;
  /* the axes: --columns, else every variable then every objective */
  char buf[4096], *items[MAX_AXES];
  int nitems = opt->columns ? plot_split_list(opt->columns, buf, sizeof buf, items, MAX_AXES) : 0;
  if (opt->columns && nitems <= 0) {
    plot_optim_free(&d);
    return plot_fail(err, err_size, PLOT_ERR_INPUT, "--columns \"%s\": expected a comma list of at most %d variables and objectives",
                     opt->columns, MAX_AXES);
  }
  for (int i = 0; i < nitems; i++) {
    int found = 0;
    for (int k = 0; k < s->nvar && !found; k++)
      if (strcmp(s->var[k], items[i]) == 0) ax[n++] = (Axis){.name = s->var[k], .is_obj = 0, .k = k}, found = 1;
    for (int k = 0; k < s->nobj && !found; k++)
      if (strcmp(s->obj[k], items[i]) == 0) ax[n++] = (Axis){.name = s->obj[k], .is_obj = 1, .k = k}, found = 1;
    if (!found) {
      plot_optim_free(&d);
      return plot_fail(err, err_size, PLOT_ERR_INPUT, "--columns: \"%s\" is neither a variable nor an objective of %s",
                       items[i], d.eval_path[0] ? d.eval_path : d.par_path);
    }
  }
  if (!nitems) {
    for (int k = 0; k < s->nvar && n < MAX_AXES; k++) ax[n++] = (Axis){.name = s->var[k], .is_obj = 0, .k = k};
    for (int k = 0; k < s->nobj && n < MAX_AXES; k++) ax[n++] = (Axis){.name = s->obj[k], .is_obj = 1, .k = k};
  }
  if (n < 2) {
    plot_optim_free(&d);
    return plot_fail(err, err_size, PLOT_ERR_INPUT, "%d axis: expected at least two variables and objectives for parallel coordinates", n);
  }
  /* ranges */
  for (int i = 0; i < n; i++) axis_range(&ax[i], &d);

  PlotCanvas cv;
  int W, H;
  plot_size(PLOT_PARALLEL, opt, &W, &H);
  if ((rc = plot_canvas_open(&cv, out, W, H, err, err_size))) {
    plot_optim_free(&d);
    return rc;
  }
  int nfeas = 0;
  for (int i = 0; i < d.neval; i++) nfeas += d.eval_feasible[i];
  char sub[1300], l1[64], l2[64], l3[64];
  snprintf(sub, sizeof sub, "%s", d.eval_path[0] ? d.eval_path : d.par_path);
  double y = plot_title(&cv, opt->title ? opt->title : "Parallel coordinates: variables and objectives", sub);
  snprintf(l1, sizeof l1, "feasible (%d)", nfeas);
  snprintf(l2, sizeof l2, "infeasible or failed (%d)", d.neval - nfeas);
  snprintf(l3, sizeof l3, "Pareto set (%d)", d.npar);
  PlotLegendItem items3[3] = {{l1, plot_palette(0), PLOT_KEY_LINE, PLOT_DOT},
                              {l2, PLOT_BASELINE, PLOT_KEY_LINE, PLOT_DOT},
                              {l3, plot_palette(1), PLOT_KEY_LINE, PLOT_DOT}};
  /* axis positions: room for the first axis's tick labels (a choice's names may be long) and
   * the last label's half */
  double left = fmax(plot_font(&cv, 60), plot_ticks_width(&cv, &ax[0].a) + 14);
  double right = cv.width - plot_font(&cv, 60);
  y = d.neval ? plot_legend_row(&cv, items3, 3, left, right, y) : plot_legend_row(&cv, items3 + 2, 1, left, right, y);
  double spacing = (right - left) / (n - 1);
  double lab = plot_font(&cv, 12.5);
  /* the names: two lines (name, unit and sense) shrunk to fit between axes */
  double top = y + lab * 3.2, bottom = cv.height - plot_font(&cv, 30);
  double xs[MAX_AXES];
  for (int i = 0; i < n; i++) xs[i] = left + i * spacing;

  /* every evaluation, then the Pareto set */
  for (int r = 0; r < d.neval; r++)
    if (!d.eval_feasible[r])
      draw_lines(&cv, ax, n, xs, top, bottom, d.eval_var + (size_t)r * s->nvar, d.eval_obj + (size_t)r * s->nobj,
                 PLOT_BASELINE, 0.35, 1.0);
  for (int r = 0; r < d.neval; r++)
    if (d.eval_feasible[r])
      draw_lines(&cv, ax, n, xs, top, bottom, d.eval_var + (size_t)r * s->nvar, d.eval_obj + (size_t)r * s->nobj,
                 plot_palette(0), 0.35, 1.0);
  for (int r = 0; r < d.npar; r++)
    draw_lines(&cv, ax, n, xs, top, bottom, d.par_var + (size_t)r * s->nvar, d.par_obj + (size_t)r * s->nobj,
               plot_palette(1), 0.95, 2.2);

  /* the axes with their ticks and names */
  for (int i = 0; i < n; i++) {
    draw_axis(&cv, &ax[i], xs[i], top, bottom, spacing);
    if (info && info->npanel < PLOT_MAX_PANELS) {
      const PlotAxis *a = &ax[i].a;
      PlotPanelInfo *q = &info->panel[info->npanel++];
      *q = (PlotPanelInfo){xs[i], top, xs[i], bottom, i, i, a->min / a->scale, a->max / a->scale, "", "", "", ""};
      snprintf(q->yname, sizeof q->yname, "%s", ax[i].name);
      plot_info_ticks(a, q->yticks, sizeof q->yticks);
    }
  }
  int bounded = 0, choices = 0;
  for (int i = 0; i < n; i++) {
    bounded |= !ax[i].is_obj && s->has_bounds[ax[i].k];
    choices |= !ax[i].is_obj && s->nlevel[ax[i].k] > 0;
  }
  plot_note(&cv, bounded && choices ? "variables (black names) span their bounds from search.json, a choice its values; objectives (red names) their values"
                 : bounded         ? "variables (black names) span their bounds from search.json, objectives (red names) their values"
                 : choices         ? "variables (black names) span their values, a choice its names; objectives (red names) their values"
                                   : "variables (black names) and objectives (red names) span their values");
  if (info) {
    info->width = cv.width;
    info->height = cv.height;
  }
  plot_optim_free(&d);
  return plot_canvas_finish(&cv, err, err_size);
}
