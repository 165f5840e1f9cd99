/* treesolve.c - the constraint problem of a tree of bodies by a block Cholesky factorization
 * without fill, and its bounded rows by pivoting on their Schur complement (treesolve.h).
 *
 * Groups: body b's rows to the world W(b) and its rows to its parent E(b). With pos[b] the
 * body's place in a post-order walk, W(b) is group 2 pos[b] and E(b) group 2 pos[b] + 1. Two
 * groups share a block of A when they share a body; eliminating a group only updates blocks
 * between the later groups it shares a body with, and these share a body with each other
 * (the parent's groups and the later siblings' edges), so the factor's blocks are A's. */
#include "treesolve.h"
#include "vec2.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define LCP_MAX_PASSES 400
#define LCP_BLOCK_PASSES 8 /* passes that move every violating row at once, then one at a time */
#define LCP_FREEZE_PASSES 60 /* passes after which friction bounds stay at the pushes they have */

/* a row in the guessed solve (sim_tree_solve): pivoted as bounded, solved as unbounded (its
 * last solve ended within its bounds), or left out with no force (its last solve held it at a
 * bound of zero force: a contact that parted, with its friction) */
enum { GUESS_PIVOT, GUESS_FREE, GUESS_NONE_LO, GUESS_NONE_HI };
#define ROW_LEFT_OUT (-2) /* row_group of a row left out */

struct SimTree {
  int nb, max_rows, ng;
  int *parent, *pos;          /* per body */
  int *nnb, *nbr;             /* per group: the later groups sharing a body (ng x 3 + siblings) */
  int nbr_stride;
  /* per solve */
  int *gsize, *goff, *gfill;  /* group sizes, offsets in the unbounded order, rows placed */
  int *row_group, *row_at;    /* per row: group (-1: bounded), place in U or in B */
  int *u_row, *b_row;         /* unbounded rows in group order; bounded rows */
  int nu, nbnd;
  double **blk;               /* ng x ng: block (k, g), k >= g, m_k x m_g row-major */
  double *arena;
  size_t arena_cap, arena_used;
  double *jm;                 /* per row and slot: M^-1 J^T (6) */
  double *inv_it;             /* per body: the inverse inertia by columns (9) */
  double *rhs;                /* per row: b */
  int *inc_start, *inc;       /* per body: incident rows (row * 2 + slot) */
  int *uinc_start, *uinc;     /* per body: incident unbounded rows, in the unbounded order */
  double *gjt;                /* their J, term by term (6 x rows) */
  int *brun_start;            /* per body: its first run of one group among its unbounded rows */
  int *run_g, *run_x, *run_end; /* per run: group, first place; per body: its rows' end */
  unsigned long long *layout_key; /* per row: bodies, how it is solved, findex (solve_layout) */
  int layout_rows;            /* rows of the layout in place; -1: none */
  double *z, *aub, *x, *s, *rb, *lb, *work, *sff; /* the bounded rows' problem */
  int *state, *fset;
  int *lo_pos;                /* per body: the first place of its subtree in the walk */
  int *col0, *col1;           /* per group: the bounded columns that can be nonzero in it */
  int *bkey, *bsorted;        /* bounded rows: place of their deeper body; sorted order */
  unsigned char *guess;       /* per row, for the guessed solve: GUESS_* */
  double *force;              /* per body: the rows' force and torque (sim_tree_forces) */
  int last_passes, last_frozen, last_guess;
};

static void *zalloc(size_t n, size_t size) { return calloc(n ? n : 1, size); }

void sim_tree_free(SimTree *t) {
  if (!t) return;
  free(t->parent);
  free(t->pos);
  free(t->nnb);
  free(t->nbr);
  free(t->gsize);
  free(t->goff);
  free(t->gfill);
  free(t->row_group);
  free(t->row_at);
  free(t->u_row);
  free(t->b_row);
  free(t->blk);
  free(t->arena);
  free(t->jm);
  free(t->inv_it);
  free(t->rhs);
  free(t->inc_start);
  free(t->inc);
  free(t->uinc_start);
  free(t->uinc);
  free(t->gjt);
  free(t->run_g);
  free(t->run_x);
  free(t->run_end);
  free(t->brun_start);
  free(t->layout_key);
  free(t->z);
  free(t->aub);
  free(t->x);
  free(t->s);
  free(t->rb);
  free(t->lb);
  free(t->work);
  free(t->sff);
  free(t->state);
  free(t->lo_pos);
  free(t->col0);
  free(t->col1);
  free(t->bkey);
  free(t->bsorted);
  free(t->fset);
  free(t->guess);
  free(t->force);
  free(t);
}

/* bodies the walk's counting sort holds on the stack */
#define SIM_TREE_MAX_WALK 256
/* bounded rows the pivoting takes at most (more: the solve declines, the caller falls back) */
#define TREE_MAX_BOUNDED 192

SimTree *sim_tree_create(int nbody, const int *parent, int max_rows) {
  if (nbody <= 0 || max_rows <= 0) return NULL;
  SimTree *t = calloc(1, sizeof *t);
  if (!t) return NULL;
  t->nb = nbody;
  t->max_rows = max_rows;
  t->ng = 2 * nbody;
  t->nbr_stride = nbody + 3;
  t->parent = zalloc((size_t)nbody, sizeof(int));
  t->pos = zalloc((size_t)nbody, sizeof(int));
  t->nnb = zalloc((size_t)t->ng, sizeof(int));
  t->nbr = zalloc((size_t)t->ng * (size_t)t->nbr_stride, sizeof(int));
  int *order = zalloc((size_t)nbody, sizeof(int));
  int *done = zalloc((size_t)nbody, sizeof(int));
  if (!t->parent || !t->pos || !t->nnb || !t->nbr || !order || !done) goto fail;
  for (int b = 0; b < nbody; b++) {
    t->parent[b] = parent[b];
    if (parent[b] < -1 || parent[b] >= nbody || parent[b] == b) goto fail;
  }
  /* each body's ancestors must end at a root within nbody steps: no cycle */
  for (int b = 0; b < nbody; b++) {
    int a = b, n = 0;
    while (a >= 0 && n <= nbody) a = t->parent[a], n++;
    if (a >= 0) goto fail;
  }
  /* post-order: a body after all its children (repeatedly take a body whose children are
   * all placed, in index order) */
  int placed = 0;
  while (placed < nbody) {
    int progress = 0;
    for (int b = 0; b < nbody; b++) {
      if (done[b]) continue;
      int ready = 1;
      for (int c = 0; c < nbody && ready; c++)
        if (t->parent[c] == b && !done[c]) ready = 0;
      if (!ready) continue;
      done[b] = 1;
      t->pos[b] = placed;
      order[placed++] = b;
      progress = 1;
    }
    if (!progress) goto fail;
  }
  /* each subtree is a run of the walk ending at its root */
  t->lo_pos = zalloc((size_t)nbody, sizeof(int));
  if (!t->lo_pos) goto fail;
  for (int k = 0; k < nbody; k++) t->lo_pos[order[k]] = k;
  for (int k = 0; k < nbody; k++) {
    int b = order[k], p = t->parent[b];
    if (p >= 0 && t->lo_pos[b] < t->lo_pos[p]) t->lo_pos[p] = t->lo_pos[b];
  }
  /* later neighbours: W(b) -> E(b); E(b) -> W(p), E(p), E(later siblings) */
  for (int b = 0; b < nbody; b++) {
    int gw = 2 * t->pos[b], ge = gw + 1, *nw = t->nbr + (size_t)gw * t->nbr_stride;
    int *ne = t->nbr + (size_t)ge * t->nbr_stride;
    nw[t->nnb[gw]++] = ge;
    int p = t->parent[b];
    if (p < 0) continue;
    /* in increasing group order: later siblings' edges (placed before p), then p's groups */
    for (int k = t->pos[b] + 1; k < t->pos[p]; k++)
      if (t->parent[order[k]] == p) ne[t->nnb[ge]++] = 2 * k + 1;
    ne[t->nnb[ge]++] = 2 * t->pos[p];
    ne[t->nnb[ge]++] = 2 * t->pos[p] + 1;
  }
  free(order);
  free(done);
  order = done = NULL;
  size_t R = (size_t)max_rows, G = (size_t)t->ng, B = TREE_MAX_BOUNDED;
  t->gsize = zalloc(G, sizeof(int));
  t->goff = zalloc(G + 1, sizeof(int));
  t->gfill = zalloc(G, sizeof(int));
  t->row_group = zalloc(R, sizeof(int));
  t->row_at = zalloc(R, sizeof(int));
  t->u_row = zalloc(R, sizeof(int));
  t->b_row = zalloc(B, sizeof(int));
  t->blk = zalloc(G * G, sizeof(double *));
  t->arena_cap = 1u << 18; /* doubles: 2 MiB, for rovers of dozens of bodies and contacts */
  t->arena = zalloc(t->arena_cap, sizeof(double));
  t->jm = zalloc(R * 12, sizeof(double));
  t->inv_it = zalloc((size_t)nbody * 9, sizeof(double));
  t->rhs = zalloc(R, sizeof(double));
  t->inc_start = zalloc((size_t)nbody + 1, sizeof(int));
  t->inc = zalloc(2 * R, sizeof(int));
  t->uinc_start = zalloc((size_t)nbody + 1, sizeof(int));
  t->uinc = zalloc(2 * R, sizeof(int));
  t->gjt = zalloc(6 * R, sizeof *t->gjt);
  t->run_g = zalloc(2 * R, sizeof(int));
  t->run_x = zalloc(2 * R, sizeof(int));
  t->run_end = zalloc((size_t)nbody, sizeof(int));
  t->brun_start = zalloc((size_t)nbody + 1, sizeof(int));
  t->layout_key = zalloc(R, sizeof *t->layout_key);
  t->layout_rows = -1;
  t->z = zalloc(R, sizeof(double));
  t->aub = zalloc(R * B, sizeof(double));
  t->x = zalloc(R * B, sizeof(double));
  t->s = zalloc(B * B, sizeof(double));
  t->rb = zalloc(B, sizeof(double));
  t->lb = zalloc(B, sizeof(double));
  t->work = zalloc(4 * B, sizeof(double));
  t->sff = zalloc(B * B, sizeof(double));
  t->state = zalloc(B, sizeof(int));
  t->fset = zalloc(B, sizeof(int));
  t->col0 = zalloc(G, sizeof(int));
  t->col1 = zalloc(G, sizeof(int));
  t->bkey = zalloc(B, sizeof(int));
  t->bsorted = zalloc(B, sizeof(int));
  t->guess = zalloc(R, 1);
  t->force = zalloc((size_t)nbody * 6, sizeof(double));
  if (!t->gsize || !t->goff || !t->gfill || !t->row_group || !t->row_at || !t->u_row ||
      !t->b_row || !t->blk || !t->arena || !t->jm || !t->inv_it || !t->rhs || !t->inc_start || !t->inc || !t->uinc_start || !t->uinc ||
      !t->gjt || !t->run_g || !t->run_x || !t->run_end || !t->brun_start || !t->layout_key ||
      !t->z || !t->aub || !t->x || !t->s || !t->rb || !t->lb || !t->work || !t->sff ||
      !t->state || !t->fset || !t->col0 || !t->col1 || !t->bkey || !t->bsorted || !t->guess || !t->force)
    goto fail;
  return t;
fail:
  free(order);
  free(done);
  sim_tree_free(t);
  return NULL;
}

int sim_tree_row_hold(const SimTree *t, int i) {
  if (t->row_group[i] == ROW_LEFT_OUT) return t->guess[i] == GUESS_NONE_HI ? 2 : 1;
  return t->row_group[i] >= 0 ? 0 : t->state[t->row_at[i]];
}

int sim_tree_last_guess(const SimTree *t) { return t->last_guess; }

void sim_tree_last(const SimTree *t, int *bounded, int *passes, int *frozen) {
  if (bounded) *bounded = t->nbnd;
  if (passes) *passes = t->last_passes;
  if (frozen) *frozen = t->nbnd ? t->last_frozen : 0;
}

static double dot6(const double *a, const double *b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] + a[4] * b[4] + a[5] * b[5];
}

/* the short dot products, inlined where they are called (gcc and clang otherwise call them) */
#if defined(__GNUC__)
#define TREE_INLINE inline __attribute__((always_inline))
#else
#define TREE_INLINE inline
#endif

/* a . b over n terms, added from the first as a loop adds them; written out for the block
 * sizes of hinges and contacts (up to 6) */
static TREE_INLINE double dot_n(const double *a, const double *b, int n) {
  switch (n) {
  case 0: return 0;
  case 1: return a[0] * b[0];
  case 2: return a[0] * b[0] + a[1] * b[1];
  case 3: return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  case 4: return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  case 5: return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] + a[4] * b[4];
  case 6: return dot6(a, b);
  default: {
    double s = 0;
    for (int c = 0; c < n; c++) s += a[c] * b[c];
    return s;
  }
  }
}

/* s - a . b over n terms, taken off one by one from the first as a loop takes them (written
 * out up to 6) */
static TREE_INLINE double sub_dot_n(double s, const double *a, const double *b, int n) {
  switch (n) {
  case 0: return s;
  case 1: return s - a[0] * b[0];
  case 2: return s - a[0] * b[0] - a[1] * b[1];
  case 3: return s - a[0] * b[0] - a[1] * b[1] - a[2] * b[2];
  case 4: return s - a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
  case 5: return s - a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3] - a[4] * b[4];
  case 6: return s - a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3] - a[4] * b[4] - a[5] * b[5];
  default:
    for (int c = 0; c < n; c++) s -= a[c] * b[c];
    return s;
  }
}

/* d[y] += m . J_y for y in [y0, ye), J_y's six terms at jt[q * stride + y]: two y at once
 * where the compiler has vectors (the same numbers: each lane adds the terms in dot6's order,
 * and C11 keeps a * b + c two roundings) */
static TREE_INLINE void add_dots(double *d, const double *m, const double *jt, int stride, int y0,
                                 int ye) {
  int y = y0;
  const double *j0 = jt, *j1 = j0 + stride, *j2 = j1 + stride, *j3 = j2 + stride,
               *j4 = j3 + stride, *j5 = j4 + stride;
  double m0 = m[0], m1 = m[1], m2 = m[2], m3 = m[3], m4 = m[4], m5 = m[5];
#ifdef SIM_V2
  for (; y + 2 <= ye; y += 2) {
    SimV2 a0, a1, a2, a3, a4, a5, dv;
    memcpy(&a0, j0 + y, sizeof a0);
    memcpy(&a1, j1 + y, sizeof a1);
    memcpy(&a2, j2 + y, sizeof a2);
    memcpy(&a3, j3 + y, sizeof a3);
    memcpy(&a4, j4 + y, sizeof a4);
    memcpy(&a5, j5 + y, sizeof a5);
    memcpy(&dv, d + y, sizeof dv);
    dv += m0 * a0 + m1 * a1 + m2 * a2 + m3 * a3 + m4 * a4 + m5 * a5;
    memcpy(d + y, &dv, sizeof dv);
  }
#endif
  for (; y < ye; y++) d[y] += m0 * j0[y] + m1 * j1[y] + m2 * j2[y] + m3 * j3[y] + m4 * j4[y] + m5 * j5[y];
}

/* a[j] -= x . b_j for j in [0, n), b_j at b + j m, each in dot_n's order: two j at once where
 * the compiler has vectors */
static TREE_INLINE void sub_dots(double *a, const double *x, const double *b, int m, int n) {
  int j = 0;
#ifdef SIM_V2
  for (; j + 2 <= n; j += 2) {
    const double *b0 = b + (size_t)j * m, *b1 = b0 + m;
    SimV2 s = {0, 0};
    int c = 0;
    if (m <= 6) s = (SimV2){b0[0], b1[0]} * x[0], c = 1; /* written out: from the first term */
    for (; c < m; c++) s += (SimV2){b0[c], b1[c]} * x[c];
    SimV2 av;
    memcpy(&av, a + j, sizeof av);
    av -= s;
    memcpy(a + j, &av, sizeof av);
  }
#endif
  for (; j < n; j++) a[j] -= dot_n(x, b + (size_t)j * m, m);
}

/* L_kg = A_kg L_gg^-T in place (a: mk x m, d: L_gg), row by row: two rows at once where the
 * compiler has vectors, each in sub_dot_n's order */
static TREE_INLINE void solve_lt(double *a, const double *d, int mk, int m) {
  int i = 0;
#ifdef SIM_V2
  for (; i + 2 <= mk; i += 2) {
    double *r0 = a + (size_t)i * m, *r1 = r0 + m;
    for (int j = 0; j < m; j++) {
      const double *dj = d + (size_t)j * m;
      SimV2 s = {r0[j], r1[j]};
      for (int c = 0; c < j; c++) s -= (SimV2){r0[c], r1[c]} * dj[c];
      s /= dj[j];
      r0[j] = s[0];
      r1[j] = s[1];
    }
  }
#endif
  for (; i < mk; i++)
    for (int j = 0; j < m; j++)
      a[i * m + j] = sub_dot_n(a[i * m + j], a + i * m, d + j * m, j) / d[j * m + j];
}

/* jm = M^-1 J^T of one row on one body: inv_m J_lin and I^-1 J_ang (I^-1 row-major in I, by
 * columns in it: it[3 c + k] = I[3 k + c]), each term in the order of
 * I[3k] J3 + I[3k+1] J4 + I[3k+2] J5; two terms at once where the compiler has vectors */
static TREE_INLINE void m_jt(double *jm, double inv_m, const double *I, const double *it,
                             const double *J) {
#ifdef SIM_V2
  SimV2 j01, c0, c1, c2;
  memcpy(&j01, J, sizeof j01);
  j01 = inv_m * j01;
  memcpy(jm, &j01, sizeof j01);
  jm[2] = inv_m * J[2];
  memcpy(&c0, it, sizeof c0);
  memcpy(&c1, it + 3, sizeof c1);
  memcpy(&c2, it + 6, sizeof c2);
  SimV2 a = c0 * J[3] + c1 * J[4] + c2 * J[5];
  memcpy(jm + 3, &a, sizeof a);
  jm[5] = I[6] * J[3] + I[7] * J[4] + I[8] * J[5];
#else
  (void)it;
  for (int k = 0; k < 3; k++) jm[k] = inv_m * J[k];
  for (int k = 0; k < 3; k++) jm[3 + k] = I[3 * k] * J[3] + I[3 * k + 1] * J[4] + I[3 * k + 2] * J[5];
#endif
}

static int is_bounded(const SimTreeRow *r) {
  return r->findex >= 0 || r->lo > -INFINITY || r->hi < INFINITY;
}

/* in-place Cholesky of the n x n row-major matrix a (lower triangle used and written);
 * -1 when it is not positive definite */
static int chol(double *a, int n, int lda) {
  for (int j = 0; j < n; j++) {
    double d = sub_dot_n(a[j * lda + j], a + j * lda, a + j * lda, j);
    if (!(d > 0)) return -1;
    d = sqrt(d);
    a[j * lda + j] = d;
    for (int i = j + 1; i < n; i++) {
      a[i * lda + j] = sub_dot_n(a[i * lda + j], a + i * lda, a + j * lda, j) / d;
    }
  }
  return 0;
}

/* y <- L^-1 y for ncol columns (y: n x ncol row-major) */
static void lsolve(const double *l, int n, int lda, double *y, int ncol) {
  for (int i = 0; i < n; i++) {
    double *yi = y + (size_t)i * ncol;
    for (int k = 0; k < i; k++) {
      double lik = l[i * lda + k];
      const double *yk = y + (size_t)k * ncol;
      for (int c = 0; c < ncol; c++) yi[c] -= lik * yk[c];
    }
    double d = l[i * lda + i];
    for (int c = 0; c < ncol; c++) yi[c] /= d;
  }
}

/* y <- L^-T y */
static void ltsolve(const double *l, int n, int lda, double *y, int ncol) {
  for (int i = n - 1; i >= 0; i--) {
    double *yi = y + (size_t)i * ncol;
    for (int k = i + 1; k < n; k++) {
      double lki = l[k * lda + i];
      const double *yk = y + (size_t)k * ncol;
      for (int c = 0; c < ncol; c++) yi[c] -= lki * yk[c];
    }
    double d = l[i * lda + i];
    for (int c = 0; c < ncol; c++) yi[c] /= d;
  }
}

static double *block(SimTree *t, int k, int g) { return t->blk[(size_t)k * t->ng + g]; }

/* y <- L^-1 y (A_UU = L L^T) for the bounded rows' columns, y: nu x ncol row-major in the
 * unbounded order, only columns col0[g] .. col1[g] - 1 in group g (the others are zero there) */
static void tree_forward_ranged(SimTree *t, double *y, int ncol) {
  for (int g = 0; g < t->ng; g++) {
    int m = t->gsize[g];
    if (!m) continue;
    int c0 = t->col0[g], c1 = t->col1[g];
    if (c0 >= c1) continue;
    double *yg = y + (size_t)t->goff[g] * ncol;
    const double *d = block(t, g, g);
    for (int i = 0; i < m; i++) {
      double *yi = yg + (size_t)i * ncol;
      for (int k = 0; k < i; k++) {
        double lik = d[i * m + k];
        const double *yk = yg + (size_t)k * ncol;
        vec2_sub_scaled(yi, lik, yk, c0, c1);
      }
      double di = d[i * m + i];
      for (int c = c0; c < c1; c++) yi[c] /= di;
    }
    const int *nb = t->nbr + (size_t)g * t->nbr_stride;
    for (int q = 0; q < t->nnb[g]; q++) {
      int k = nb[q], mk = t->gsize[k];
      if (!mk) continue;
      const double *lkg = block(t, k, g);
      double *yk = y + (size_t)t->goff[k] * ncol;
      for (int i = 0; i < mk; i++)
        for (int j = 0; j < m; j++) {
          double l = lkg[i * m + j];
          vec2_sub_scaled(yk + (size_t)i * ncol, l, yg + (size_t)j * ncol, c0, c1);
        }
    }
  }
}

/* y <- L^-1 y for one column */
static void tree_forward1(SimTree *t, double *y) {
  for (int g = 0; g < t->ng; g++) {
    int m = t->gsize[g];
    if (!m) continue;
    double *yg = y + t->goff[g];
    const double *d = block(t, g, g);
    for (int i = 0; i < m; i++) yg[i] = sub_dot_n(yg[i], d + i * m, yg, i) / d[i * m + i];
    const int *nb = t->nbr + (size_t)g * t->nbr_stride;
    for (int q = 0; q < t->nnb[g]; q++) {
      int k = nb[q], mk = t->gsize[k];
      if (!mk) continue;
      const double *lkg = block(t, k, g);
      double *yk = y + t->goff[k];
      for (int i = 0; i < mk; i++) yk[i] = sub_dot_n(yk[i], lkg + i * m, yg, m);
    }
  }
}

/* y <- L^-T y for one column */
static void tree_backward(SimTree *t, double *y) {
  for (int g = t->ng - 1; g >= 0; g--) {
    int m = t->gsize[g];
    if (!m) continue;
    double *yg = y + t->goff[g];
    const int *nb = t->nbr + (size_t)g * t->nbr_stride;
    for (int q = 0; q < t->nnb[g]; q++) {
      int k = nb[q], mk = t->gsize[k];
      if (!mk) continue;
      const double *lkg = block(t, k, g);
      const double *yk = y + t->goff[k];
      for (int i = 0; i < mk; i++)
        vec2_sub_scaled(yg, yk[i], lkg + i * m, 0, m);
    }
    const double *d = block(t, g, g);
    for (int i = m - 1; i >= 0; i--) {
      double v = yg[i];
      for (int k = i + 1; k < m; k++) v -= d[k * m + i] * yg[k];
      yg[i] = v / d[i * m + i];
    }
  }
}

/* the bounded rows' problem S l = r + w with their bounds (treesolve.h), by pivoting on the
 * set of rows held at a bound: the free rows are solved exactly for the held ones, and rows
 * that end beyond a bound, or held with w of the wrong sign, change sides (all at once for the
 * first passes, then the worst one alone). Friction bounds follow the normal rows' current
 * values. 0, or -2 when the passes run out or a free set is singular. */
static int lcp(SimTree *t, const SimTreeRow *rows, int n, double *l) {
  const double *S = t->s, *r = t->rb;
  int *st = t->state, *fs = t->fset;
  double *lo = t->work, *hi = t->work + n, *w = t->work + 2 * n, *y = t->work + 3 * n;
  for (int q = 0; q < n; q++) {
    const SimTreeRow *rw = &rows[t->b_row[q]];
    st[q] = rw->hold >= 0 && rw->hold <= 2 ? rw->hold : 0;
    l[q] = rw->guess;
  }
  t->last_frozen = 0;
  for (int pass = 0; pass < LCP_MAX_PASSES; pass++) {
    t->last_passes = pass + 1;
    int frozen = pass >= LCP_FREEZE_PASSES;
    t->last_frozen = frozen;
    /* bounds now (friction: from its normal row's value of the last pass, until frozen) */
    for (int q = 0; q < n; q++) {
      const SimTreeRow *rw = &rows[t->b_row[q]];
      if (pass <= LCP_FREEZE_PASSES) {
        double sc = 1.0;
        if (rw->findex >= 0) sc = fabs(l[t->row_at[rw->findex]]);
        lo[q] = rw->lo * sc;
        hi[q] = rw->hi * sc;
      }
      if (st[q] == 1) l[q] = lo[q];
      if (st[q] == 2) l[q] = hi[q];
    }
    /* the free rows for the held ones */
    int nf = 0;
    for (int q = 0; q < n; q++)
      if (st[q] == 0) fs[nf++] = q;
    for (int a = 0; a < nf; a++) {
      int qa = fs[a];
      double v = r[qa];
      for (int q = 0; q < n; q++)
        if (st[q]) v -= S[qa * n + q] * l[q];
      y[a] = v;
      for (int b = 0; b <= a; b++) t->sff[a * nf + b] = S[qa * n + fs[b]];
    }
    if (nf) {
      if (chol(t->sff, nf, nf) != 0) return -2;
      lsolve(t->sff, nf, nf, y, 1);
      ltsolve(t->sff, nf, nf, y, 1);
      for (int a = 0; a < nf; a++) l[fs[a]] = y[a];
    }
    for (int q = 0; q < n; q++) {
      double v = -r[q];
      for (int p = 0; p < n; p++) v += S[q * n + p] * l[p];
      w[q] = v;
    }
    /* violations: a free row beyond a bound goes to it, a held row whose w pushes it back
     * inside is freed, a held friction row whose bound moved with its normal row is moved */
    int worst = -1, nviol = 0;
    double worst_v = 0;
    for (int q = 0; q < n; q++) {
      const SimTreeRow *rw = &rows[t->b_row[q]];
      double sc = rw->findex >= 0 ? fabs(l[t->row_at[rw->findex]]) : 1.0;
      double lq = frozen ? lo[q] : rw->lo * sc, hq = frozen ? hi[q] : rw->hi * sc;
      double tol_l = 1e-9 * (1.0 + fabs(l[q])), tol_w = 1e-9 * (1.0 + fabs(r[q]));
      double v = 0;
      int to = st[q];
      if (st[q] == 0) {
        if (l[q] < lq - tol_l) v = (lq - l[q]) / tol_l, to = 1;
        else if (l[q] > hq + tol_l) v = (l[q] - hq) / tol_l, to = 2;
      } else if (st[q] == 1) {
        if (w[q] < -tol_w) v = -w[q] / tol_w, to = 0;
        else if (fabs(lq - lo[q]) > tol_l) v = fabs(lq - lo[q]) / tol_l;
      } else {
        if (w[q] > tol_w) v = w[q] / tol_w, to = 0;
        else if (fabs(hq - hi[q]) > tol_l) v = fabs(hq - hi[q]) / tol_l;
      }
      fs[q] = to;
      if (v <= 0) continue;
      nviol++;
      /* the worst while bounds move; then the first (Murty's least index: it ends on a box
       * problem with a positive definite matrix) */
      if (frozen ? worst < 0 : v > worst_v) worst_v = v, worst = q;
    }
    if (!nviol) return 0;
    if (pass < LCP_BLOCK_PASSES) {
      for (int q = 0; q < n; q++) st[q] = fs[q];
    } else {
      st[worst] = fs[worst];
    }
  }
  return -2;
}

/* the solve's layout, from its rows' bodies and how each row is solved (guess: as t->guess
 * says, else every bounded row pivoted): groups and places of the rows, the bounded rows'
 * order and column runs, the blocks' places in the arena, each body's incident rows and their
 * runs of one group. 0, or -1 when a row couples bodies that are not parent and child or the
 * problem exceeds the capacity */
static int solve_layout(SimTree *t, const SimTreeRow *rows, int nrow, int guess) {
  int ng = t->ng, nb = t->nb;
  /* classify: a group for each unbounded row, the bounded ones apart */
  memset(t->gsize, 0, (size_t)ng * sizeof(int));
  t->nbnd = 0;
  for (int i = 0; i < nrow; i++) {
    const SimTreeRow *r = &rows[i];
    int a = r->body[0], b = r->body[1];
    if (a < 0 || a >= nb || b >= nb) return -1;
    int g;
    if (b < 0) g = 2 * t->pos[a];
    else if (t->parent[a] == b) g = 2 * t->pos[a] + 1;
    else if (t->parent[b] == a) g = 2 * t->pos[b] + 1;
    else return -1;
    int how = !is_bounded(r) ? GUESS_FREE : guess ? t->guess[i] : GUESS_PIVOT;
    if (how >= GUESS_NONE_LO) {
      t->row_group[i] = ROW_LEFT_OUT;
    } else if (how == GUESS_PIVOT) {
      if (t->nbnd >= TREE_MAX_BOUNDED) return -1;
      t->row_group[i] = -1;
      t->row_at[i] = t->nbnd;
      t->b_row[t->nbnd++] = i;
    } else {
      t->row_group[i] = g;
      t->gsize[g]++;
    }
  }
  /* bounded rows in the order of their deeper body's place in the walk: a column of A_UB, and
   * of L^-1 A_UB, is zero outside the groups of that body's ancestors and their children's
   * edges, so each group's nonzero columns are one run (col0, col1) */
  if (t->nbnd) {
    int cnt[SIM_TREE_MAX_WALK + 1], start[SIM_TREE_MAX_WALK + 1];
    if (nb > SIM_TREE_MAX_WALK) return -1;
    memset(cnt, 0, (size_t)(nb + 1) * sizeof(int));
    for (int q = 0; q < t->nbnd; q++) {
      const SimTreeRow *r = &rows[t->b_row[q]];
      int a = r->body[0], b = r->body[1];
      int deep = b >= 0 && t->parent[b] == a ? b : a;
      t->bkey[q] = t->pos[deep];
      cnt[t->bkey[q] + 1]++;
    }
    for (int k = 0; k < nb; k++) cnt[k + 1] += cnt[k];
    memcpy(start, cnt, (size_t)(nb + 1) * sizeof(int));
    for (int q = 0; q < t->nbnd; q++) t->bsorted[cnt[t->bkey[q]]++] = t->b_row[q];
    for (int q = 0; q < t->nbnd; q++) {
      t->b_row[q] = t->bsorted[q];
      t->row_at[t->b_row[q]] = q;
    }
    /* W(b): the columns of b's subtree (its own rows, and what its children's edges pass on);
     * E(b): those of its parent's subtree (the parent's own rows, and the fill its earlier
     * siblings' edges pass on) */
    for (int b = 0; b < nb; b++) {
      int gw = 2 * t->pos[b], p = t->parent[b], top = p >= 0 ? p : b;
      t->col0[gw] = start[t->lo_pos[b]];
      t->col1[gw] = start[t->pos[b] + 1];
      t->col0[gw + 1] = start[t->lo_pos[top]];
      t->col1[gw + 1] = start[t->pos[top] + 1];
    }
  }
  for (int q = 0; q < t->nbnd; q++) { /* friction rows follow bounded normal rows */
    int f = rows[t->b_row[q]].findex;
    if (f >= 0 && (f >= nrow || t->row_group[f] >= 0)) return -1;
  }
  t->goff[0] = 0;
  for (int g = 0; g < ng; g++) t->goff[g + 1] = t->goff[g] + t->gsize[g], t->gfill[g] = 0;
  t->nu = t->goff[ng];
  for (int i = 0; i < nrow; i++) {
    int g = t->row_group[i];
    if (g < 0) continue;
    t->row_at[i] = t->goff[g] + t->gfill[g]++;
    t->u_row[t->row_at[i]] = i;
  }
  /* blocks: (g, g) and (k, g) for the later groups k sharing a body */
  t->arena_used = 0;
  for (int g = 0; g < ng; g++) {
    int m = t->gsize[g];
    if (!m) continue;
    size_t need = (size_t)m * m;
    const int *nbr = t->nbr + (size_t)g * t->nbr_stride;
    for (int q = 0; q < t->nnb[g]; q++) need += (size_t)t->gsize[nbr[q]] * m;
    if (t->arena_used + need > t->arena_cap) return -1;
    double *p = t->arena + t->arena_used;
    t->arena_used += need;
    t->blk[(size_t)g * ng + g] = p;
    p += (size_t)m * m;
    for (int q = 0; q < t->nnb[g]; q++) {
      int k = nbr[q];
      t->blk[(size_t)k * ng + g] = t->gsize[k] ? p : NULL;
      p += (size_t)t->gsize[k] * m;
    }
  }
  /* incidence: the rows at each body (row * 2 + slot), all of them in row order for the bounded
   * rows' products, and the unbounded ones in the unbounded order */
  if (t->nbnd) {
    memset(t->inc_start, 0, (size_t)(nb + 1) * sizeof(int));
    for (int i = 0; i < nrow; i++)
      for (int s = 0; s < 2; s++)
        if (rows[i].body[s] >= 0 && t->row_group[i] != ROW_LEFT_OUT) t->inc_start[rows[i].body[s] + 1]++;
    for (int b = 0; b < nb; b++) t->inc_start[b + 1] += t->inc_start[b];
    int *fill = t->gfill; /* reused: per body fill count (nb <= ng) */
    memset(fill, 0, (size_t)nb * sizeof(int));
    for (int i = 0; i < nrow; i++)
      for (int s = 0; s < 2; s++) {
        int bd = rows[i].body[s];
        if (bd >= 0 && t->row_group[i] != ROW_LEFT_OUT) t->inc[t->inc_start[bd] + fill[bd]++] = 2 * i + s;
      }
  }
  memset(t->uinc_start, 0, (size_t)(nb + 1) * sizeof(int));
  for (int u = 0; u < t->nu; u++)
    for (int s = 0; s < 2; s++)
      if (rows[t->u_row[u]].body[s] >= 0) t->uinc_start[rows[t->u_row[u]].body[s] + 1]++;
  for (int b = 0; b < nb; b++) t->uinc_start[b + 1] += t->uinc_start[b];
  {
    int *fill = t->gfill;
    memset(fill, 0, (size_t)nb * sizeof(int));
    for (int u = 0; u < t->nu; u++)
      for (int s = 0; s < 2; s++) {
        int i = t->u_row[u], bd = rows[i].body[s];
        if (bd >= 0) t->uinc[t->uinc_start[bd] + fill[bd]++] = 2 * i + s;
      }
  }
  /* each body's unbounded rows come in runs of whole groups (a group's rows all meet the
   * bodies of its group: an edge's both, a body's world rows that body) */
  t->brun_start[0] = 0;
  for (int bd = 0, nrun = 0; bd < nb; bd++) {
    const int *ux = t->uinc + t->uinc_start[bd];
    int k = t->uinc_start[bd + 1] - t->uinc_start[bd], first = nrun;
    for (int x = 0; x < k; x++) {
      int g = t->row_group[ux[x] >> 1];
      if (nrun == first || t->run_g[nrun - 1] != g) t->run_g[nrun] = g, t->run_x[nrun++] = x;
    }
    t->run_end[bd] = k;
    t->brun_start[bd + 1] = nrun;
  }
  return 0;
}

/* the problem, with the bounded rows as t->guess says (guess) or all pivoted. The layout is
 * the last solve's when every row couples the same bodies and is solved the same way (the
 * rows of a step are most often those of the step before, in the same order) */
static int solve_split(SimTree *t, const SimTreeRow *rows, int nrow, const double *inv_m,
                       const double (*inv_I)[9], const double (*vh)[6], double h, double *lambda,
                       int guess) {
  int ng = t->ng, nb = t->nb;
  double rh = 1.0 / h;
  int same = t->layout_rows == nrow;
  for (int i = 0; i < nrow; i++) {
    const SimTreeRow *r = &rows[i];
    int how = !is_bounded(r) ? GUESS_FREE : guess ? t->guess[i] : GUESS_PIVOT;
    unsigned a1 = (unsigned)(r->body[0] + 1), b1 = (unsigned)(r->body[1] + 1);
    unsigned f1 = (unsigned)(r->findex + 1);
    if (a1 > (unsigned)nb || b1 > (unsigned)nb || f1 > (unsigned)nrow) same = 0; /* the layout refuses it */
    unsigned long long key = (unsigned long long)a1 | (unsigned long long)b1 << 20 |
                             (unsigned long long)how << 40 | (unsigned long long)f1 << 42;
    if (t->layout_key[i] != key) same = 0, t->layout_key[i] = key;
  }
  if (!same) {
    t->layout_rows = -1;
    int rc = solve_layout(t, rows, nrow, guess);
    if (rc) return rc;
    t->layout_rows = nrow;
  }
  memset(t->arena, 0, t->arena_used * sizeof(double));
  /* M^-1 J^T per row and slot, and the right-hand side b = c / h - J (v / h + M^-1 f) */
  for (int bd = 0; bd < nb; bd++) /* the inverse inertia by columns, for m_jt */
    for (int c = 0; c < 3; c++)
      for (int k = 0; k < 3; k++) t->inv_it[9 * bd + 3 * c + k] = inv_I[bd][3 * k + c];
  for (int i = 0; i < nrow; i++) {
    const SimTreeRow *r = &rows[i];
    double b = r->c * rh;
    for (int s = 0; s < 2; s++) {
      int bd = r->body[s];
      if (bd < 0) continue;
      const double *J = r->J[s];
      m_jt(t->jm + (size_t)i * 12 + 6 * s, inv_m[bd], inv_I[bd], t->inv_it + 9 * (size_t)bd, J);
      b -= dot6(J, vh[bd]);
    }
    t->rhs[i] = b;
  }
  /* A_UU: per body, every pair of its unbounded rows; each pair of its runs is one block */
  for (int bd = 0; bd < nb; bd++) {
    const int *ux = t->uinc + t->uinc_start[bd];
    int k = t->uinc_start[bd + 1] - t->uinc_start[bd];
    for (int x = 0; x < k; x++) { /* J term by term, the rows side by side; M^-1 J^T is in row order */
      const double *J = rows[ux[x] >> 1].J[ux[x] & 1];
      for (int q = 0; q < 6; q++) t->gjt[(size_t)q * k + x] = J[q];
    }
    const int *rg = t->run_g + t->brun_start[bd], *rx = t->run_x + t->brun_start[bd];
    int nrun = t->brun_start[bd + 1] - t->brun_start[bd];
    for (int a = 0; a < nrun; a++)
      for (int b = 0; b <= a; b++) {
        int x0 = rx[a], x1 = a + 1 < nrun ? rx[a + 1] : t->run_end[bd];
        int y0 = rx[b], y1 = b + 1 < nrun ? rx[b + 1] : t->run_end[bd];
        int mj = y1 - y0; /* the whole group: its size */
        double *dst = block(t, rg[a], rg[b]);
        for (int x = x0; x < x1; x++) {
          double *d = dst + (size_t)(x - x0) * mj - y0;
          const double *m = t->jm + 6 * (size_t)ux[x];
          add_dots(d, m, t->gjt, k, y0, a == b ? x + 1 : y1);
        }
      }
  }
  for (int i = 0; i < nrow; i++) {
    int g = t->row_group[i];
    if (g < 0) continue;
    int ri = t->row_at[i] - t->goff[g];
    block(t, g, g)[ri * t->gsize[g] + ri] += rows[i].cfm * rh;
  }
  /* factor, group by group */
  for (int g = 0; g < ng; g++) {
    int m = t->gsize[g];
    if (!m) continue;
    double *d = block(t, g, g);
    if (chol(d, m, m) != 0) return -2;
    const int *nbr = t->nbr + (size_t)g * t->nbr_stride;
    for (int q = 0; q < t->nnb[g]; q++) {
      int k = nbr[q], mk = t->gsize[k];
      if (!mk) continue;
      solve_lt(block(t, k, g), d, mk, m);
    }
    for (int q = 0; q < t->nnb[g]; q++) {
      int k = nbr[q], mk = t->gsize[k];
      if (!mk) continue;
      const double *lk = block(t, k, g);
      for (int p = 0; p <= q; p++) {
        int l = nbr[p], ml = t->gsize[l];
        if (!ml) continue;
        const double *ll = block(t, l, g);
        double *akl = block(t, k, l);
        for (int i = 0; i < mk; i++) sub_dots(akl + i * ml, lk + i * m, ll, m, k == l ? i + 1 : ml);
      }
    }
  }
  /* y = L^-1 b_U; with no bounded rows the unbounded ones are L^-T y */
  for (int u = 0; u < t->nu; u++) t->z[u] = t->rhs[t->u_row[u]];
  tree_forward1(t, t->z);
  int n = t->nbnd;
  t->last_passes = 0;
  if (n) {
    /* A_UB (nu x n) and A_BB into S; Y = L^-1 A_UB; S -= Y^T Y (the Schur complement
     * A_BB - A_BU A_UU^-1 A_UB) and r = b_B - Y^T y */
    memset(t->aub, 0, (size_t)t->nu * n * sizeof(double));
    memset(t->s, 0, (size_t)n * n * sizeof(double));
    for (int bd = 0; bd < nb; bd++)
      for (int x = t->inc_start[bd]; x < t->inc_start[bd + 1]; x++) {
        int j = t->inc[x] >> 1, sj = t->inc[x] & 1;
        if (t->row_group[j] >= 0) continue;
        int qj = t->row_at[j];
        const double *jmj = t->jm + (size_t)j * 12 + 6 * sj;
        for (int y = t->inc_start[bd]; y < t->inc_start[bd + 1]; y++) {
          int i = t->inc[y] >> 1, si = t->inc[y] & 1;
          double v = dot6(jmj, rows[i].J[si]);
          if (t->row_group[i] >= 0) t->aub[(size_t)t->row_at[i] * n + qj] += v;
          else t->s[(size_t)t->row_at[i] * n + qj] += v;
        }
      }
    for (int q = 0; q < n; q++) t->s[(size_t)q * n + q] += rows[t->b_row[q]].cfm * rh;
    memcpy(t->x, t->aub, (size_t)t->nu * n * sizeof(double));
    tree_forward_ranged(t, t->x, n);
    for (int q = 0; q < n; q++) t->rb[q] = t->rhs[t->b_row[q]];
    for (int u = 0; u < t->nu; u++) { /* row u of Y is zero outside its group's columns */
      const double *yu = t->x + (size_t)u * n;
      double zu = t->z[u];
      int g = t->row_group[t->u_row[u]], c0 = t->col0[g], c1 = t->col1[g];
      for (int q = c0; q < c1; q++) {
        double yq = yu[q];
        if (yq == 0) continue;
        t->rb[q] -= yq * zu;
        double *sq = t->s + (size_t)q * n;
        vec2_sub_scaled(sq, yq, yu, c0, q + 1);
      }
    }
    for (int q = 0; q < n; q++)
      for (int p = 0; p < q; p++) t->s[(size_t)p * n + q] = t->s[(size_t)q * n + p];
    int rc = lcp(t, rows, n, t->lb);
    if (rc) return rc;
    /* the unbounded rows for the bounded ones: A_UU l_U = b_U - A_UB l_B */
    for (int u = 0; u < t->nu; u++) {
      double v = t->rhs[t->u_row[u]];
      const double *au = t->aub + (size_t)u * n;
      for (int p = 0; p < n; p++) v -= au[p] * t->lb[p];
      t->z[u] = v;
    }
    tree_forward1(t, t->z);
  }
  tree_backward(t, t->z);
  for (int i = 0; i < nrow; i++)
    lambda[i] = t->row_group[i] >= 0 ? t->z[t->row_at[i]]
                : t->row_group[i] == ROW_LEFT_OUT ? 0.0 : t->lb[t->row_at[i]];
  return 0;
}

/* the rows' force and torque on each body, J^T lambda, in row order (rows of no force add
 * nothing: the sums are those of every row) */
static void body_forces(SimTree *t, const SimTreeRow *rows, int nrow, const double *lambda) {
  memset(t->force, 0, (size_t)t->nb * 6 * sizeof(double));
  for (int i = 0; i < nrow; i++)
    for (int s = 0; s < 2 && lambda[i] != 0; s++)
      if (rows[i].body[s] >= 0) vec2_add_scaled(t->force + rows[i].body[s] * 6, lambda[i], rows[i].J[s], 6);
}

const double *sim_tree_forces(const SimTree *t) { return t->force; }

/* 0 when the guessed solve is the problem's: its free rows end within their bounds, and the
 * rows left out would not pull (w of the sign of the bound they sit at) */
static int guess_holds(SimTree *t, const SimTreeRow *rows, int nrow, const double *lambda) {
  for (int i = 0; i < nrow; i++) {
    if (t->guess[i] != GUESS_FREE) continue;
    const SimTreeRow *r = &rows[i];
    double sc = r->findex >= 0 ? fabs(lambda[r->findex]) : 1.0, tol = 1e-9 * (1.0 + fabs(lambda[i]));
    if (lambda[i] < r->lo * sc - tol || lambda[i] > r->hi * sc + tol) return -1;
  }
  body_forces(t, rows, nrow, lambda);
  for (int i = 0; i < nrow; i++) {
    if (t->guess[i] < GUESS_NONE_LO || rows[i].findex >= 0) continue;
    double w = -t->rhs[i], tol = 1e-9 * (1.0 + fabs(t->rhs[i]));
    for (int s = 0; s < 2; s++)
      if (rows[i].body[s] >= 0) w += dot6(t->jm + (size_t)i * 12 + 6 * s, t->force + rows[i].body[s] * 6);
    if (t->guess[i] == GUESS_NONE_LO ? w < -tol : w > tol) return -1;
  }
  return 0;
}

int sim_tree_solve(SimTree *t, const SimTreeRow *rows, int nrow, const double *inv_m,
                   const double (*inv_I)[9], const double (*vh)[6], double h, double *lambda) {
  if (nrow > t->max_rows) return -1;
  /* the guess, from where the last solve left each bounded row: within its bounds, solved as
   * unbounded; held at a bound of no force, left out; otherwise pivoted. A friction row goes
   * with its normal row when that is left out (its bounds are then zero); a pivoted friction
   * row has its normal row pivoted too (the pivoting moves its bounds with that row's force),
   * while a free one may sit beside a pivoted normal row (a wheel sliding sideways and rolling:
   * the check takes its bounds from the normal row's end) */
  int nguess = 0;
  for (int i = 0; i < nrow; i++) {
    const SimTreeRow *r = &rows[i];
    int g = GUESS_PIVOT;
    if (!is_bounded(r)) g = GUESS_FREE;
    else if (r->hold == 0) g = GUESS_FREE;
    else if (r->findex < 0 && r->hold == 1 && r->lo == 0) g = GUESS_NONE_LO;
    else if (r->findex < 0 && r->hold == 2 && r->hi == 0) g = GUESS_NONE_HI;
    t->guess[i] = (unsigned char)g;
  }
  for (int i = 0; i < nrow; i++) {
    int f = rows[i].findex;
    if (f < 0 || f >= nrow) continue;
    if (t->guess[f] >= GUESS_NONE_LO) t->guess[i] = GUESS_NONE_LO;
    else if (t->guess[i] == GUESS_PIVOT) t->guess[f] = GUESS_PIVOT;
  }
  for (int i = 0; i < nrow; i++) nguess += is_bounded(&rows[i]) && t->guess[i] != GUESS_PIVOT;
  t->last_guess = -1;
  if (nguess) {
    int rc = solve_split(t, rows, nrow, inv_m, inv_I, vh, h, lambda, 1);
    t->last_guess = rc == 0 && guess_holds(t, rows, nrow, lambda) == 0;
    if (t->last_guess) return 0;
  }
  int rc = solve_split(t, rows, nrow, inv_m, inv_I, vh, h, lambda, 0);
  if (rc == 0) body_forces(t, rows, nrow, lambda);
  return rc;
}
