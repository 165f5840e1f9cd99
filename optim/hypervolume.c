/* hypervolume.c - the exact volume dominated by a set of points, bounded by a reference
 * point (Zitzler and Thiele 1998, "S metric"). Two objectives: one sweep over the points
 * sorted by f1. Three objectives: the slicing of While, Hingston, Barone and Huband 2006 (HSO)
 * along f3, each slab's area by the two-objective sweep. Four and five: the same slicing along
 * the last objective, each slab's volume one dimension down. */
#include <math.h>
#include <stdlib.h>

#include "internal.h"

/* a point as its two or three coordinates, for sorting */
typedef struct HvPoint {
  double a, b, c;
} HvPoint;

static int by_a(const void *x, const void *y) {
  const HvPoint *p = x, *q = y;
  if (p->a < q->a) return -1;
  if (p->a > q->a) return 1;
  return (p->b > q->b) - (p->b < q->b);
}

static int by_c(const void *x, const void *y) {
  const HvPoint *p = x, *q = y;
  return (p->c > q->c) - (p->c < q->c);
}

/* area dominated by pts[0..n) (sorted by a ascending) below (ra, rb) */
static double area2(const HvPoint *pts, int n, double ra, double rb) {
  double area = 0, bbest = rb;
  for (int i = 0; i < n; i++) {
    if (pts[i].b < bbest) {
      area += (ra - pts[i].a) * (bbest - pts[i].b);
      bbest = pts[i].b;
    }
  }
  return area;
}

/* the volume of pts[0..k) (row-major, m = 1..3, each strictly inside ref) */
static double hv_low(int k, int m, const double *pts, const double *ref) {
  if (k <= 0) return 0.0;
  HvPoint *p = malloc(sizeof *p * (size_t)k * (m == 3 ? 2 : 1));
  if (!p) return NAN;
  for (int i = 0; i < k; i++) {
    const double *fi = pts + (size_t)i * (size_t)m;
    p[i].a = fi[0];
    p[i].b = m > 1 ? fi[1] : 0;
    p[i].c = m > 2 ? fi[2] : 0;
  }
  double hv = 0;
  if (m == 1) {
    double best = p[0].a;
    for (int i = 1; i < k; i++)
      if (p[i].a < best) best = p[i].a;
    hv = ref[0] - best;
  } else if (m == 2) {
    qsort(p, (size_t)k, sizeof *p, by_a);
    hv = area2(p, k, ref[0], ref[1]);
  } else {
    /* slabs between consecutive f3 values: the area of the points below each slab */
    qsort(p, (size_t)k, sizeof *p, by_c);
    HvPoint *s = p + k; /* the points met so far, kept sorted by a */
    for (int i = 0; i < k; i++) {
      /* insert point i into the sorted prefix */
      int j = i;
      while (j > 0 && by_a(&s[j - 1], &p[i]) > 0) {
        s[j] = s[j - 1];
        j--;
      }
      s[j] = p[i];
      double top = (i + 1 < k) ? p[i + 1].c : ref[2];
      if (top > p[i].c) hv += area2(s, i + 1, ref[0], ref[1]) * (top - p[i].c);
    }
  }
  free(p);
  return hv;
}

/* a point's last coordinate and its row, for the slicing */
typedef struct HvSlice {
  double key;
  int row;
} HvSlice;

static int by_key(const void *x, const void *y) {
  const HvSlice *p = x, *q = y;
  if (p->key != q->key) return (p->key > q->key) - (p->key < q->key);
  return (p->row > q->row) - (p->row < q->row);
}

static double hv_rec(int k, int m, const double *pts, const double *ref);

/* m >= 4: slabs between consecutive values of the last objective, each the (m-1)-dimensional
 * volume of the points met so far times its thickness */
static double hv_slices(int k, int m, const double *pts, const double *ref) {
  HvSlice *o = malloc(sizeof *o * (size_t)k);
  double *low = malloc(sizeof(double) * (size_t)k * (size_t)(m - 1));
  double hv = 0;
  if (!o || !low) {
    hv = NAN;
    goto out;
  }
  for (int i = 0; i < k; i++) {
    o[i].key = pts[(size_t)i * (size_t)m + (size_t)(m - 1)];
    o[i].row = i;
  }
  qsort(o, (size_t)k, sizeof *o, by_key);
  for (int i = 0; i < k; i++) {
    const double *x = pts + (size_t)o[i].row * (size_t)m;
    for (int j = 0; j < m - 1; j++) low[(size_t)i * (size_t)(m - 1) + (size_t)j] = x[j];
    double top = (i + 1 < k) ? o[i + 1].key : ref[m - 1];
    if (top > o[i].key) hv += hv_rec(i + 1, m - 1, low, ref) * (top - o[i].key);
  }
out:
  free(o);
  free(low);
  return hv;
}

static double hv_rec(int k, int m, const double *pts, const double *ref) {
  return m <= 3 ? hv_low(k, m, pts, ref) : hv_slices(k, m, pts, ref);
}

double optim_hypervolume(int n, int m, const double *f, const double *ref) {
  if (m < 1 || m > OPTIM_HV_MAX_OBJECTIVES) return NAN;
  if (n <= 0) return 0.0;
  double *p = malloc(sizeof(double) * (size_t)n * (size_t)m);
  if (!p) return NAN;
  /* keep the points strictly inside the reference box */
  int k = 0;
  for (int i = 0; i < n; i++) {
    const double *fi = f + (size_t)i * (size_t)m;
    int in = 1;
    for (int j = 0; j < m; j++)
      if (!(fi[j] < ref[j])) in = 0;
    if (!in) continue;
    for (int j = 0; j < m; j++) p[(size_t)k * (size_t)m + (size_t)j] = fi[j];
    k++;
  }
  double hv = hv_rec(k, m, p, ref);
  free(p);
  return hv;
}
