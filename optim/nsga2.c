/* nsga2.c - the NSGA-II parts (Deb, Pratap, Agarwal and Meyarivan 2002, IEEE TEC 6(2)):
 * constrained domination, the fast non-dominated sort, the crowding distance, and the
 * variation operators SBX and polynomial mutation. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

int optim_dominates(int m, const double *fa, double va, const double *fb, double vb) {
  /* Definition 1 of Deb 2002: feasibility first, then total violation */
  int fea = va <= 0, feb = vb <= 0;
  if (fea && !feb) return 1;
  if (!fea && feb) return -1;
  if (!fea && !feb) return (va < vb) ? 1 : (vb < va) ? -1 : 0;
  /* both feasible: Pareto dominance */
  int better = 0, worse = 0;
  for (int j = 0; j < m; j++) {
    if (fa[j] < fb[j]) better = 1;
    else if (fa[j] > fb[j]) worse = 1;
  }
  if (better && !worse) return 1;
  if (worse && !better) return -1;
  return 0;
}

void optim_alpha_values(int n, int m, const double *f, const double *viol, double alpha,
                        double *h) {
  memcpy(h, f, sizeof(double) * (size_t)n * (size_t)m);
  if (!(alpha > 0) || m < 2) return;
  double lo[16], span[16], sum;
  if (m > 16) return; /* the search applies it to two objectives */
  for (int j = 0; j < m; j++) {
    lo[j] = INFINITY;
    span[j] = -INFINITY;
  }
  for (int i = 0; i < n; i++) {
    if (viol[i] > 0) continue;
    for (int j = 0; j < m; j++) {
      double v = f[(size_t)i * (size_t)m + (size_t)j];
      if (!isfinite(v)) continue;
      if (v < lo[j]) lo[j] = v;
      if (v > span[j]) span[j] = v;
    }
  }
  for (int j = 0; j < m; j++) {
    span[j] -= lo[j];
    if (!(span[j] > 0) || !isfinite(span[j])) span[j] = 1; /* one value, or no feasible design */
    if (!isfinite(lo[j])) lo[j] = 0;
  }
  for (int i = 0; i < n; i++) {
    if (viol[i] > 0) continue;
    const double *fi = f + (size_t)i * (size_t)m;
    double nv[16];
    sum = 0;
    for (int j = 0; j < m; j++) {
      nv[j] = (fi[j] - lo[j]) / span[j];
      sum += nv[j];
    }
    if (!isfinite(sum)) continue; /* a feasible design always has finite values */
    for (int j = 0; j < m; j++) h[(size_t)i * (size_t)m + (size_t)j] = nv[j] + alpha * (sum - nv[j]);
  }
}

int optim_sort_work_init(OptimSortWork *w, int cap) {
  memset(w, 0, sizeof *w);
  w->cap = cap;
  w->count = malloc(sizeof(int) * (size_t)cap);
  w->dominated = malloc(sizeof(int) * (size_t)cap * (size_t)cap);
  w->ndom = malloc(sizeof(int) * (size_t)cap);
  w->order = malloc(sizeof(int) * (size_t)cap);
  w->front = malloc(sizeof(int) * (size_t)cap);
  w->dist = malloc(sizeof(double) * (size_t)cap);
  w->key = malloc(sizeof(double) * 8 * (size_t)cap);
  if (!w->count || !w->dominated || !w->ndom || !w->order || !w->front || !w->dist || !w->key) {
    optim_sort_work_free(w);
    return -1;
  }
  return 0;
}

void optim_sort_work_free(OptimSortWork *w) {
  free(w->count);
  free(w->dominated);
  free(w->ndom);
  free(w->order);
  free(w->front);
  free(w->dist);
  free(w->key);
  memset(w, 0, sizeof *w);
}

/* records of the two-objective sort: (f1, f2, index) or (violation, -, index); a before b.
 * No NaN and distinct indices: a total order, so any sort gives the one result */
static int key3_before(const double *a, const double *b) {
  if (a[0] != b[0]) return a[0] < b[0];
  if (a[1] != b[1]) return a[1] < b[1];
  return a[2] < b[2];
}

/* sorts n records of 3 doubles by key3_before: insertion sort of runs of 8, then merges
 * through tmp (3 n doubles), back and forth; the result ends in rec. Without qsort's call of
 * a comparison function per step (the sort runs several times a generation) */
static void sort_key3(double *rec, double *tmp, int n) {
  const int run = 8;
  for (int a = 0; a < n; a += run) {
    int b = a + run < n ? a + run : n;
    for (int i = a + 1; i < b; i++) {
      double r[3] = {rec[3 * i], rec[3 * i + 1], rec[3 * i + 2]};
      int j = i;
      for (; j > a && key3_before(r, rec + 3 * (j - 1)); j--) memcpy(rec + 3 * j, rec + 3 * (j - 1), sizeof r);
      memcpy(rec + 3 * j, r, sizeof r);
    }
  }
  double *src = rec, *dst = tmp;
  for (int width = run; width < n; width *= 2) {
    for (int a = 0; a < n; a += 2 * width) {
      int m = a + width < n ? a + width : n, b = a + 2 * width < n ? a + 2 * width : n;
      int i = a, j = m, k = a;
      while (i < m && j < b) {
        const double *from = key3_before(src + 3 * j, src + 3 * i) ? src + 3 * j++ : src + 3 * i++;
        memcpy(dst + 3 * k++, from, 3 * sizeof(double));
      }
      memcpy(dst + 3 * k, src + 3 * i, 3 * sizeof(double) * (size_t)(m - i));
      k += m - i;
      memcpy(dst + 3 * k, src + 3 * j, 3 * sizeof(double) * (size_t)(b - j));
    }
    double *t = src;
    src = dst;
    dst = t;
  }
  if (src != rec) memcpy(rec, src, 3 * sizeof(double) * (size_t)n);
}

/* two objectives: feasible designs by f1 (then f2); design p joins the first front K none of
 * whose members dominates it. A front's members sorted by f1 have falling f2, so front k
 * dominates p exactly when its smallest f2 so far, lo[k], is below p's f2, or equal to it
 * with a smaller f1 (equal designs dominate neither way). If front k dominates p, so does
 * front k - 1 (one of its members dominates the dominator), hence the bisection. Infeasible
 * designs follow, one front per violation value, smaller first. -1 when a value is NaN. */
static int sort_two(OptimSortWork *w, int n, const double *f, const double *viol, int *rank) {
  double *rec = w->key, *lo = w->key + 3 * (size_t)w->cap, *lo1 = lo + w->cap;
  double *tmp = lo1 + w->cap; /* 3 cap: the merges' other half */
  int nfeas = 0;
  for (int i = 0; i < n; i++) {
    if (isnan(viol[i])) return -1;
    if (viol[i] > 0) continue;
    if (isnan(f[2 * (size_t)i]) || isnan(f[2 * (size_t)i + 1])) return -1;
    double *r = rec + 3 * (size_t)nfeas++;
    r[0] = f[2 * (size_t)i];
    r[1] = f[2 * (size_t)i + 1];
    r[2] = i;
  }
  sort_key3(rec, tmp, nfeas);
  int nf = 0;
  for (int t = 0; t < nfeas; t++) {
    const double *r = rec + 3 * (size_t)t;
    int a = 0, b = nf; /* the first front that does not dominate r: in [a, b] */
    while (a < b) {
      int k = (a + b) / 2;
      if (lo[k] < r[1] || (lo[k] == r[1] && lo1[k] < r[0])) a = k + 1;
      else b = k;
    }
    if (a == nf) {
      lo[nf] = r[1];
      lo1[nf] = r[0];
      nf++;
    } else if (r[1] < lo[a]) {
      lo[a] = r[1];
      lo1[a] = r[0];
    }
    rank[(int)r[2]] = a;
  }
  int ninf = 0;
  for (int i = 0; i < n; i++) {
    if (!(viol[i] > 0)) continue;
    double *r = rec + 3 * (size_t)ninf++;
    r[0] = viol[i];
    r[1] = 0;
    r[2] = i;
  }
  sort_key3(rec, tmp, ninf);
  for (int t = 0; t < ninf; t++) {
    if (t == 0 || rec[3 * (size_t)t] != rec[3 * (size_t)(t - 1)]) nf++;
    rank[(int)rec[3 * (size_t)t + 2]] = nf - 1;
  }
  return nf;
}

int optim_nondominated_sort(OptimSortWork *w, int n, int m, const double *f, const double *viol,
                            int *rank) {
  if (m == 2) {
    int nf = sort_two(w, n, f, viol, rank);
    if (nf >= 0) return nf;
  }
  return optim_nondominated_sort_pairs(w, n, m, f, viol, rank);
}

int optim_nondominated_sort_pairs(OptimSortWork *w, int n, int m, const double *f,
                                  const double *viol, int *rank) {
  /* every pair once: who dominates whom (Deb 2002, Fig. of the fast non-dominated sort) */
  size_t cap = (size_t)w->cap;
  for (int i = 0; i < n; i++) {
    w->count[i] = 0;
    w->ndom[i] = 0;
  }
  for (int i = 0; i < n; i++) {
    const double *fi = f + (size_t)i * (size_t)m;
    for (int j = i + 1; j < n; j++) {
      int d = optim_dominates(m, fi, viol[i], f + (size_t)j * (size_t)m, viol[j]);
      if (d > 0) {
        w->dominated[(size_t)i * cap + (size_t)w->ndom[i]++] = j;
        w->count[j]++;
      } else if (d < 0) {
        w->dominated[(size_t)j * cap + (size_t)w->ndom[j]++] = i;
        w->count[i]++;
      }
    }
  }
  /* peel the fronts: the designs nobody dominates, then the ones only they dominated... */
  int nf = 0, head = 0, tail = 0;
  for (int i = 0; i < n; i++)
    if (w->count[i] == 0) {
      w->front[tail++] = i;
      rank[i] = 0;
    }
  while (head < tail) {
    int end = tail;
    for (int k = head; k < end; k++) {
      int i = w->front[k];
      for (int t = 0; t < w->ndom[i]; t++) {
        int j = w->dominated[(size_t)i * cap + (size_t)t];
        if (--w->count[j] == 0) {
          rank[j] = nf + 1;
          w->front[tail++] = j;
        }
      }
    }
    head = end;
    nf++;
  }
  return nf;
}

/* sort context for the crowding distance: qsort has no user pointer */
typedef struct CrowdKey {
  double v;
  int i;
} CrowdKey;

static int crowd_cmp(const void *a, const void *b) {
  const CrowdKey *x = a, *y = b;
  if (x->v < y->v) return -1;
  if (x->v > y->v) return 1;
  return (x->i > y->i) - (x->i < y->i); /* ties by index: the same order every run */
}

void optim_crowding(int k, const int *idx, int m, const double *f, double *dist) {
  for (int t = 0; t < k; t++) dist[idx[t]] = 0;
  if (k <= 2) {
    for (int t = 0; t < k; t++) dist[idx[t]] = INFINITY;
    return;
  }
  CrowdKey *key = malloc(sizeof *key * (size_t)k);
  if (!key) {
    for (int t = 0; t < k; t++) dist[idx[t]] = INFINITY;
    return;
  }
  for (int j = 0; j < m; j++) {
    for (int t = 0; t < k; t++) {
      key[t].v = f[(size_t)idx[t] * (size_t)m + (size_t)j];
      key[t].i = idx[t];
    }
    qsort(key, (size_t)k, sizeof *key, crowd_cmp);
    double span = key[k - 1].v - key[0].v;
    dist[key[0].i] = INFINITY;
    dist[key[k - 1].i] = INFINITY;
    if (!(span > 0)) continue;
    /* the cuboid around each design: the gap between its neighbours, normalised by the span */
    for (int t = 1; t < k - 1; t++)
      dist[key[t].i] += (key[t + 1].v - key[t - 1].v) / span;
  }
  free(key);
}

void optim_sbx(OptimRng *rng, int n, const double *lo, const double *hi, double prob,
               double eta, const double *p1, const double *p2, double *c1, double *c2) {
  memcpy(c1, p1, sizeof(double) * (size_t)n);
  memcpy(c2, p2, sizeof(double) * (size_t)n);
  if (optim_rng_uniform(rng) >= prob) return;
  for (int i = 0; i < n; i++) {
    /* each variable crosses with probability 1/2; equal parents give equal children */
    if (optim_rng_uniform(rng) >= 0.5) continue;
    if (fabs(p1[i] - p2[i]) <= 1e-14) continue;
    double y1 = fmin(p1[i], p2[i]), y2 = fmax(p1[i], p2[i]);
    double yl = lo[i], yu = hi[i], d = y2 - y1;
    double u = optim_rng_uniform(rng);
    double e1 = 1.0 / (eta + 1.0);
    /* spread factor beta_q from the polynomial distribution, truncated to the bounds:
     * beta = 1 + 2 (distance to the bound) / (y2 - y1), alpha = 2 - beta^-(eta+1) */
    double beta = 1.0 + 2.0 * (y1 - yl) / d;
    double alpha = 2.0 - pow(beta, -(eta + 1.0));
    double bq = (u <= 1.0 / alpha) ? pow(u * alpha, e1) : pow(1.0 / (2.0 - u * alpha), e1);
    double a = 0.5 * ((y1 + y2) - bq * d);
    beta = 1.0 + 2.0 * (yu - y2) / d;
    alpha = 2.0 - pow(beta, -(eta + 1.0));
    bq = (u <= 1.0 / alpha) ? pow(u * alpha, e1) : pow(1.0 / (2.0 - u * alpha), e1);
    double b = 0.5 * ((y1 + y2) + bq * d);
    a = fmin(fmax(a, yl), yu);
    b = fmin(fmax(b, yl), yu);
    /* which child gets which value: a fair coin */
    if (optim_rng_uniform(rng) < 0.5) {
      c1[i] = b;
      c2[i] = a;
    } else {
      c1[i] = a;
      c2[i] = b;
    }
  }
}

void optim_mutate(OptimRng *rng, int n, const double *lo, const double *hi, double prob,
                  double eta, double *x) {
  for (int i = 0; i < n; i++) {
    if (optim_rng_uniform(rng) >= prob) continue;
    double yl = lo[i], yu = hi[i], span = yu - yl;
    if (!(span > 0)) continue;
    double y = x[i];
    double d1 = (y - yl) / span, d2 = (yu - y) / span;
    double u = optim_rng_uniform(rng), e1 = 1.0 / (eta + 1.0), dq;
    /* the perturbation's polynomial distribution, scaled so it never leaves the bounds */
    if (u < 0.5) {
      double v = 2.0 * u + (1.0 - 2.0 * u) * pow(1.0 - d1, eta + 1.0);
      dq = pow(v, e1) - 1.0;
    } else {
      double v = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * pow(1.0 - d2, eta + 1.0);
      dq = 1.0 - pow(v, e1);
    }
    y += dq * span;
    x[i] = fmin(fmax(y, yl), yu);
  }
}

void optim_vary_choices(OptimRng *rng, int n, const int *nvalues, double cross, double mutate,
                        const double *p1, const double *p2, double *c1, double *c2) {
  int crossed = optim_rng_uniform(rng) < cross;
  for (int i = 0; i < n; i++) {
    if (nvalues[i] <= 0) continue;
    int swap = crossed && optim_rng_uniform(rng) < 0.5;
    c1[i] = swap ? p2[i] : p1[i];
    c2[i] = swap ? p1[i] : p2[i];
    double *c[2] = {c1, c2};
    for (int t = 0; t < 2; t++) {
      if (nvalues[i] < 2 || optim_rng_uniform(rng) >= mutate) continue;
      int k = optim_rng_below(rng, nvalues[i] - 1);
      c[t][i] = k >= (int)c[t][i] ? k + 1 : k; /* skips the value it had */
    }
  }
}

/* sort key of the HV truncation: by f1, then f2, then index */
typedef struct HvKey {
  double a, b;
  int i;
} HvKey;

static int hv_key_cmp(const void *x, const void *y) {
  const HvKey *p = x, *q = y;
  if (p->a != q->a) return p->a < q->a ? -1 : 1;
  if (p->b != q->b) return p->b < q->b ? -1 : 1;
  return (p->i > q->i) - (p->i < q->i);
}

int optim_hv_truncate(int k, const int *idx, const double *f, int need, int *out) {
  HvKey *key = malloc(sizeof *key * (size_t)k);
  int *prev = malloc(sizeof(int) * (size_t)k), *next = malloc(sizeof(int) * (size_t)k);
  double *c = malloc(sizeof(double) * (size_t)k);
  char *gone = calloc((size_t)k, 1);
  if (!key || !prev || !next || !c || !gone) {
    free(key);
    free(prev);
    free(next);
    free(c);
    free(gone);
    return -1;
  }
  for (int t = 0; t < k; t++) {
    key[t].a = f[2 * (size_t)idx[t]];
    key[t].b = f[2 * (size_t)idx[t] + 1];
    key[t].i = idx[t];
  }
  qsort(key, (size_t)k, sizeof *key, hv_key_cmp);
  for (int t = 0; t < k; t++) {
    prev[t] = t - 1;
    next[t] = t + 1 < k ? t + 1 : -1;
  }
  /* exclusive contribution of t: the rectangle between its neighbours (sorted by f1, the
   * front's f2 falls) */
#define HV_CONTRIB(t) ((prev[t] < 0 || next[t] < 0) ? INFINITY \
    : (key[next[t]].a - key[t].a) * (key[prev[t]].b - key[t].b))
  for (int t = 0; t < k; t++) c[t] = HV_CONTRIB(t);
  for (int left = k; left > need; left--) {
    int worst = -1;
    for (int t = 0; t < k; t++) {
      if (gone[t]) continue;
      if (worst < 0 || c[t] < c[worst] || (c[t] == c[worst] && key[t].i > key[worst].i)) worst = t;
    }
    gone[worst] = 1;
    int p = prev[worst], n = next[worst];
    if (p >= 0) next[p] = n;
    if (n >= 0) prev[n] = p;
    if (p >= 0) c[p] = HV_CONTRIB(p);
    if (n >= 0) c[n] = HV_CONTRIB(n);
  }
#undef HV_CONTRIB
  int m = 0;
  for (int t = 0; t < k; t++)
    if (!gone[t]) out[m++] = key[t].i;
  free(key);
  free(prev);
  free(next);
  free(c);
  free(gone);
  return 0;
}
