/* axes.c - panels: nice tick ranges (1, 2, 2.5, 5 times a power of ten), the frame with its
 * grid, tick labels and axis labels, the data-to-pixel mapping, titles and legends. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "plot_internal.h"

int plot_range(const double *v, int n, double *lo, double *hi) {
  int k = 0;
  double a = INFINITY, b = -INFINITY;
  for (int i = 0; i < n; i++)
    if (isfinite(v[i])) {
      if (v[i] < a) a = v[i];
      if (v[i] > b) b = v[i];
      k++;
    }
  if (k) {
    *lo = fmin(*lo, a);
    *hi = fmax(*hi, b);
  }
  return k;
}

/* the nice step nearest above raw */
static double nice_step(double raw) {
  double p = pow(10, floor(log10(raw)));
  double f = raw / p;
  double n = f <= 1.0 + 1e-9 ? 1 : f <= 2 + 1e-9 ? 2 : f <= 2.5 + 1e-9 ? 2.5 : f <= 5 + 1e-9 ? 5 : 10;
  return n * p;
}

void plot_axis_fit(PlotAxis *a, double lo, double hi, int nticks) {
  if (a->scale == 0) a->scale = 1;
  if (!isfinite(lo) || !isfinite(hi) || lo > hi) lo = 0, hi = 1;
  lo *= a->scale;
  hi *= a->scale;
  if (hi - lo <= 1e-12 * fmax(fabs(lo), fabs(hi))) {
    /* one value: a range around it */
    double d = lo != 0 ? fabs(lo) * 0.1 : 1;
    lo -= d;
    hi += d;
  }
  if (nticks < 2) nticks = 2;
  double step = nice_step((hi - lo) / (nticks - 1));
  double mn = floor(lo / step + 1e-9) * step;
  double mx = ceil(hi / step - 1e-9) * step;
  /* never more than about twice the ticks asked for */
  while ((mx - mn) / step > 2.0 * nticks) {
    step = nice_step(step * 1.5);
    mn = floor(lo / step + 1e-9) * step;
    mx = ceil(hi / step - 1e-9) * step;
  }
  a->min = mn;
  a->max = mx;
  a->step = step;
}

double plot_px(const PlotPanel *p, double x) {
  double v = x * p->x.scale;
  return p->left + (v - p->x.min) / (p->x.max - p->x.min) * (p->right - p->left);
}

double plot_py(const PlotPanel *p, double y) {
  double v = y * p->y.scale;
  return p->bottom - (v - p->y.min) / (p->y.max - p->y.min) * (p->bottom - p->top);
}

void plot_tick_text(double v, double step, char *buf, size_t size) {
  if (fabs(v) < step * 1e-6) v = 0;
  double mag = fmax(fabs(v), step);
  if (step >= 1e5 || (step < 1e-4 && mag < 1e-3)) {
    /* scientific, with the digits the step needs */
    int d = 0;
    double lead = v != 0 ? fabs(v) / pow(10, floor(log10(fabs(v)))) : 0;
    while (d < 4 && fabs(lead * pow(10, d) - round(lead * pow(10, d))) > 1e-6) d++;
    snprintf(buf, size, "%.*e", d, v);
    return;
  }
  int d = 0;
  while (d < 8) {
    double s = step * pow(10, d);
    if (fabs(s - round(s)) <= 1e-6 * s) break;
    d++;
  }
  snprintf(buf, size, "%.*f", d, v);
}

double plot_font(const PlotCanvas *c, double base) {
  double s = sqrt((double)c->width * c->height / (1000.0 * 700.0));
  if (s < 0.8) s = 0.8;
  if (s > 1.8) s = 1.8;
  return base * s;
}

void plot_axis_categories(PlotAxis *a, int n, const char *names) {
  a->ncat = n;
  a->cat = names;
  a->step = 1;
  a->scale = 1;
}

/* the multiples of the step inside the range; on a choice's axis those that are its names */
int plot_axis_ticks(const PlotAxis *a, double *k0) {
  *k0 = ceil(a->min / a->step - 1e-6);
  double k1 = floor(a->max / a->step + 1e-6);
  if (a->ncat > 0) {
    *k0 = fmax(*k0, 0);
    k1 = fmin(k1, a->ncat - 1);
  }
  return k1 >= *k0 ? (int)(k1 - *k0) + 1 : 0;
}

void plot_axis_tick_label(const PlotAxis *a, double v, char *buf, size_t size) {
  if (a->ncat <= 0) {
    plot_tick_text(v, a->step, buf, size);
    return;
  }
  long i = lround(v);
  const char *name = a->cat;
  for (long k = 0; k < i && k < a->ncat; k++) name += strlen(name) + 1;
  snprintf(buf, size, "%s", i >= 0 && i < a->ncat ? name : "");
}

double plot_ticks_width(PlotCanvas *c, const PlotAxis *a) {
  double w = 0;
  char t[64];
  double k0;
  int n = plot_axis_ticks(a, &k0);
  for (int i = 0; i < n; i++) {
    plot_axis_tick_label(a, (k0 + i) * a->step, t, sizeof t);
    w = fmax(w, plot_text_width(c, t, plot_font(c, 12), 0));
  }
  return w;
}

/* a label in two lines: before and after its unit, else at the space nearest the middle */
static int split_label(const char *s, char *a, char *b, size_t size) {
  const char *cut = strstr(s, " [");
  if (!cut) {
    size_t n = strlen(s), best = 0;
    for (size_t i = 1; i + 1 < n; i++)
      if (s[i] == ' ' && (best == 0 || fabs((double)i - n / 2.0) < fabs((double)best - n / 2.0))) best = i;
    if (!best) return 0;
    cut = s + best;
  }
  snprintf(a, size, "%.*s", (int)(cut - s), s);
  snprintf(b, size, "%s", cut + 1);
  return 1;
}

void plot_panel_axes(PlotCanvas *c, const PlotPanel *p, int flags) {
  cairo_t *cr = c->cr;
  double fs = plot_font(c, 12), fl = plot_font(c, 13.5), tick = 5;
  double kx, ky;
  int nx = plot_axis_ticks(&p->x, &kx), ny = plot_axis_ticks(&p->y, &ky);
  char t[64];
  cairo_save(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  /* grid */
  if (flags & PLOT_GRID_XY) {
    plot_set_rgb(cr, PLOT_GRID);
    cairo_set_line_width(cr, 1);
    for (int i = 0; i < nx; i++) {
      double x = p->left + ((kx + i) * p->x.step - p->x.min) / (p->x.max - p->x.min) * (p->right - p->left);
      cairo_move_to(cr, round(x) + 0.5, p->top);
      cairo_line_to(cr, round(x) + 0.5, p->bottom);
    }
    for (int i = 0; i < ny; i++) {
      double y = p->bottom - ((ky + i) * p->y.step - p->y.min) / (p->y.max - p->y.min) * (p->bottom - p->top);
      cairo_move_to(cr, p->left, round(y) + 0.5);
      cairo_line_to(cr, p->right, round(y) + 0.5);
    }
    cairo_stroke(cr);
  }
  /* frame */
  plot_set_rgb(cr, PLOT_MUTED);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, round(p->left) + 0.5, round(p->top) + 0.5, round(p->right) - round(p->left),
                  round(p->bottom) - round(p->top));
  cairo_stroke(cr);
  /* ticks and their labels */
  plot_set_rgb(cr, PLOT_INK);
  double xlab_bottom = p->bottom + tick;
  if (flags & PLOT_TICKS_X) {
    for (int i = 0; i < nx; i++) {
      double v = (kx + i) * p->x.step;
      double x = p->left + (v - p->x.min) / (p->x.max - p->x.min) * (p->right - p->left);
      plot_set_rgb(cr, PLOT_MUTED);
      cairo_move_to(cr, round(x) + 0.5, p->bottom);
      cairo_line_to(cr, round(x) + 0.5, p->bottom + tick);
      cairo_stroke(cr);
      plot_set_rgb(cr, PLOT_INK);
      plot_axis_tick_label(&p->x, v, t, sizeof t);
      plot_text(c, x, p->bottom + tick + 2, t, fs, 0, 0.5, 0, 0);
    }
    xlab_bottom = p->bottom + tick + 2 + fs * 1.25;
  }
  double ylab_left = p->left - tick;
  if (flags & PLOT_TICKS_Y) {
    for (int i = 0; i < ny; i++) {
      double v = (ky + i) * p->y.step;
      double y = p->bottom - (v - p->y.min) / (p->y.max - p->y.min) * (p->bottom - p->top);
      plot_set_rgb(cr, PLOT_MUTED);
      cairo_move_to(cr, p->left - tick, round(y) + 0.5);
      cairo_line_to(cr, p->left, round(y) + 0.5);
      cairo_stroke(cr);
      plot_set_rgb(cr, PLOT_INK);
      plot_axis_tick_label(&p->y, v, t, sizeof t);
      plot_text(c, p->left - tick - 3, y, t, fs, 0, 1, 0.5, 0);
    }
    ylab_left = p->left - tick - 3 - plot_ticks_width(c, &p->y);
  }
  /* axis labels */
  if ((flags & PLOT_LABEL_X) && p->x.label[0])
    plot_text(c, 0.5 * (p->left + p->right), xlab_bottom + 3, p->x.label, fl, 0, 0.5, 0, 0);
  if ((flags & PLOT_HEADING) && p->y.label[0]) {
    /* the quantity as a heading above the panel */
    char h[160];
    snprintf(h, sizeof h, "%s", p->y.label);
    if (h[0] >= 'a' && h[0] <= 'z') h[0] = (char)(h[0] - 'a' + 'A');
    plot_text(c, p->left, p->top - 4, h, plot_font(c, 13), 1, 0, 1, 0);
  }
  if ((flags & PLOT_LABEL_Y) && p->y.label[0]) {
    /* a label longer than the panel is high goes on two lines (the unit below), then shrinks */
    double avail = (p->bottom - p->top) * 0.96, size = fl, ym = 0.5 * (p->top + p->bottom);
    char a[160], b[160];
    int two = 0;
    if (plot_text_width(c, p->y.label, size, 0) > avail) two = split_label(p->y.label, a, b, sizeof a);
    if (two) {
      double w = fmax(plot_text_width(c, a, size, 0), plot_text_width(c, b, size, 0));
      if (w > avail) size *= avail / w;
      plot_text(c, ylab_left - 6, ym, b, size, 0, 0.5, 1, M_PI / 2);
      plot_text(c, ylab_left - 6 - size * 1.2, ym, a, size, 0, 0.5, 1, M_PI / 2);
    } else {
      double w = plot_text_width(c, p->y.label, size, 0);
      if (w > avail) size *= avail / w;
      plot_text(c, ylab_left - 6, ym, p->y.label, size, 0, 0.5, 1, M_PI / 2);
    }
  }
  cairo_restore(cr);
}

void plot_panel_clip(PlotCanvas *c, const PlotPanel *p) {
  cairo_save(c->cr);
  cairo_rectangle(c->cr, p->left, p->top, p->right - p->left, p->bottom - p->top);
  cairo_clip(c->cr);
}

void plot_panel_unclip(PlotCanvas *c) { cairo_restore(c->cr); }

void plot_info_add(PlotInfo *info, const PlotPanel *p, const char *xname, const char *yname) {
  if (!info || info->npanel >= PLOT_MAX_PANELS) return;
  PlotPanelInfo *q = &info->panel[info->npanel++];
  q->left = p->left;
  q->top = p->top;
  q->right = p->right;
  q->bottom = p->bottom;
  /* in the data's own units (the drawn axes may show them scaled) */
  q->xmin = p->x.min / p->x.scale;
  q->xmax = p->x.max / p->x.scale;
  q->ymin = p->y.min / p->y.scale;
  q->ymax = p->y.max / p->y.scale;
  snprintf(q->xname, sizeof q->xname, "%s", xname ? xname : "");
  snprintf(q->yname, sizeof q->yname, "%s", yname ? yname : "");
  plot_info_ticks(&p->x, q->xticks, sizeof q->xticks);
  plot_info_ticks(&p->y, q->yticks, sizeof q->yticks);
}

void plot_info_ticks(const PlotAxis *a, char *out, size_t size) {
  size_t n = 0;
  double k0;
  int nt = a->step > 0 ? plot_axis_ticks(a, &k0) : 0;
  out[0] = 0;
  for (int i = 0; i < nt && n < size; i++) {
    char t[64];
    plot_axis_tick_label(a, (k0 + i) * a->step, t, sizeof t);
    int m = snprintf(out + n, size - n, "%s%s", i ? "\n" : "", t);
    if (m < 0 || (size_t)m >= size - n) {
      out[n] = 0; /* only whole labels */
      break;
    }
    n += (size_t)m;
  }
}

double plot_title(PlotCanvas *c, const char *title, const char *subtitle) {
  double ft = plot_font(c, 19), fsub = plot_font(c, 13);
  double y = plot_font(c, 14);
  plot_set_rgb(c->cr, PLOT_INK);
  plot_text(c, c->width / 2.0, y, title, ft, 1, 0.5, 0, 0);
  y += ft * 1.3;
  if (subtitle && subtitle[0]) {
    plot_set_rgb(c->cr, PLOT_MUTED);
    plot_text(c, c->width / 2.0, y, subtitle, fsub, 0, 0.5, 0, 0);
    y += fsub * 1.35;
  }
  return y + plot_font(c, 4);
}

/* the legend's geometry: item widths and where rows break */
static double item_width(PlotCanvas *c, const PlotLegendItem *it, double fs) {
  return fs * 2.2 + fs * 0.4 + plot_text_width(c, it->label, fs, 0) + fs * 1.4;
}

static int legend_rows(PlotCanvas *c, const PlotLegendItem *items, int n, double width,
                       double fs, int *row_of) {
  int row = 0;
  double w = 0;
  for (int i = 0; i < n; i++) {
    double iw = item_width(c, &items[i], fs);
    if (w > 0 && w + iw > width) {
      row++;
      w = 0;
    }
    row_of[i] = row;
    w += iw;
  }
  return n ? row + 1 : 0;
}

double plot_legend_height(PlotCanvas *c, const PlotLegendItem *items, int n, double x0, double x1) {
  int row_of[64];
  if (n > 64) n = 64;
  double fs = plot_font(c, 12.5);
  return legend_rows(c, items, n, x1 - x0, fs, row_of) * fs * 1.6;
}

double plot_legend_row(PlotCanvas *c, const PlotLegendItem *items, int n, double x0, double x1,
                       double y) {
  cairo_t *cr = c->cr;
  int row_of[64];
  if (n > 64) n = 64;
  double fs = plot_font(c, 12.5), lh = fs * 1.6;
  int nrow = legend_rows(c, items, n, x1 - x0, fs, row_of);
  for (int r = 0; r < nrow; r++) {
    /* centre each row */
    double w = 0;
    for (int i = 0; i < n; i++)
      if (row_of[i] == r) w += item_width(c, &items[i], fs);
    w -= fs * 1.4;
    double x = 0.5 * (x0 + x1) - 0.5 * w, yc = y + r * lh + 0.5 * lh;
    for (int i = 0; i < n; i++) {
      if (row_of[i] != r) continue;
      const PlotLegendItem *it = &items[i];
      double kw = fs * 2.2;
      cairo_save(cr);
      switch (it->key) {
      case PLOT_KEY_LINE:
      case PLOT_KEY_DASH:
        plot_set_rgb(cr, it->colour);
        cairo_set_line_width(cr, 2.2);
        if (it->key == PLOT_KEY_DASH) {
          double d[2] = {5, 3.5};
          cairo_set_dash(cr, d, 2, 0);
        }
        cairo_move_to(cr, x, yc);
        cairo_line_to(cr, x + kw, yc);
        cairo_stroke(cr);
        break;
      case PLOT_KEY_MARKER:
        plot_marker(cr, it->marker, x + kw / 2, yc, fs * 0.34, it->colour, it->marker == PLOT_CROSS ? 0.9 : 0.6, 0);
        break;
      case PLOT_KEY_MARKER_OUTLINED:
        plot_marker(cr, it->marker, x + kw / 2, yc, fs * 0.4, it->colour, 1, 1);
        break;
      case PLOT_KEY_BOX:
        plot_set_rgb(cr, it->colour);
        cairo_rectangle(cr, x + kw * 0.15, yc - fs * 0.45, kw * 0.7, fs * 0.9);
        cairo_fill(cr);
        break;
      }
      cairo_restore(cr);
      plot_set_rgb(cr, PLOT_INK);
      plot_text(c, x + kw + fs * 0.4, yc, it->label, fs, 0, 0, 0.5, 0);
      x += item_width(c, it, fs);
    }
  }
  return y + nrow * lh;
}

void plot_polyline(PlotCanvas *c, const PlotPanel *p, const double *x, const double *y, int n,
                   PlotRGB colour, double width, int dashed) {
  cairo_t *cr = c->cr;
  cairo_save(cr);
  plot_set_rgb(cr, colour);
  cairo_set_line_width(cr, width);
  if (dashed) {
    double d[2] = {6, 4};
    cairo_set_dash(cr, d, 2, 0);
  }
  /* more points than pixel columns: per column only the first, lowest, highest and last
   * point, in their order, which draws the same envelope (not with dashes, whose pattern
   * follows the path) */
  int thin = !dashed && n > 2 * (p->right - p->left);
  int open = 0, col = 0, k[4] = {0}, nk = 0;
  for (int i = 0; i <= n; i++) {
    int ok = i < n && isfinite(x[i]) && isfinite(y[i]);
    double px = ok ? plot_px(p, x[i]) : 0;
    int ci = (int)floor(px);
    if (thin && nk && (!ok || ci != col)) {
      /* flush the column: its points in index order, duplicates once */
      int idx[4] = {k[0], k[1], k[2], k[3]};
      for (int a = 1; a < 4; a++)
        for (int b = a; b > 0 && idx[b] < idx[b - 1]; b--) {
          int t = idx[b];
          idx[b] = idx[b - 1];
          idx[b - 1] = t;
        }
      for (int a = 0; a < 4; a++) {
        if (a && idx[a] == idx[a - 1]) continue;
        double qx = plot_px(p, x[idx[a]]), qy = plot_py(p, y[idx[a]]);
        if (open) cairo_line_to(cr, qx, qy);
        else cairo_move_to(cr, qx, qy);
        open = 1;
      }
      nk = 0;
    }
    if (!ok) {
      open = 0;
      continue;
    }
    if (!thin) {
      double py = plot_py(p, y[i]);
      if (open) cairo_line_to(cr, px, py);
      else cairo_move_to(cr, px, py);
      open = 1;
      continue;
    }
    if (!nk) {
      col = ci;
      k[0] = k[1] = k[2] = k[3] = i;
      nk = 1;
    } else {
      if (y[i] < y[k[1]]) k[1] = i;
      if (y[i] > y[k[2]]) k[2] = i;
      k[3] = i;
    }
  }
  cairo_stroke(cr);
  cairo_restore(cr);
}

void plot_zero_line(PlotCanvas *c, const PlotPanel *p) {
  if (!(p->y.min < 0 && p->y.max > 0)) return;
  double y = p->bottom - (0 - p->y.min) / (p->y.max - p->y.min) * (p->bottom - p->top);
  cairo_save(c->cr);
  plot_set_rgb(c->cr, PLOT_BASELINE);
  cairo_set_line_width(c->cr, 1);
  cairo_move_to(c->cr, p->left, round(y) + 0.5);
  cairo_line_to(c->cr, p->right, round(y) + 0.5);
  cairo_stroke(c->cr);
  cairo_restore(c->cr);
}

double plot_left_margin(PlotCanvas *c, const PlotAxis *y, int with_label) {
  double w = plot_font(c, 10) + plot_ticks_width(c, y) + 8;
  if (with_label) w += plot_font(c, 13.5) * 2.7;
  return w;
}

double plot_bottom_margin(PlotCanvas *c, int with_label) {
  double h = 7 + plot_font(c, 12) * 1.3 + plot_font(c, 8);
  if (with_label) h += plot_font(c, 13.5) * 1.5;
  return h;
}

void plot_note(PlotCanvas *c, const char *text) {
  plot_set_rgb(c->cr, PLOT_MUTED);
  plot_text(c, plot_font(c, 10), c->height - plot_font(c, 6), text, plot_font(c, 11), 0, 0, 1, 0);
}
