/* test_treesolve.c - the tree solve (treesolve.c) on random problems against a dense solve.
 *  1. Rows without bounds: random trees and forests of 1 to 14 bodies, rows to the parent and
 *     to the world with random Jacobians, CFM from 1e-9 to 1e-2 and masses over four decades:
 *     the multipliers are those of a dense Cholesky solve of A lambda = b.
 *  2. Bounded rows (box bounds, one-sided pushes, friction bounds on a push): the answer meets
 *     the complementarity conditions of ODE's problem (treesolve.h), and for box bounds alone,
 *     whose answer is unique (A is positive definite), it is that of projected Gauss-Seidel
 *     run to convergence.
 *  3. Refusals: a cycle in the parents; a row between bodies that are not parent and child.
 *  4. Warm starts: each bounded problem again, its rows started where the first solve left
 *     them (as a run starts each step's): the guess is taken, and the answer is the first's;
 *     started from random holds instead, wrong guesses are refused and the answer still meets
 *     the complementarity conditions.
 *  5. One tree over a sequence of problems, as a run's steps use it: a problem whose rows
 *     couple the same bodies and are solved the same way as the last one's reuses the last
 *     layout, and its answer is bit for bit that of a fresh tree; a problem of another layout
 *     in between changes nothing.
 *  6. The solve's two-lane vectors (vec2.h) give the scalar code's numbers: every problem of
 *     parts 1, 2 and 4 solved by the solve built without them, bit for bit. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ensure.h"
#include "treesolve.h"

/* treesolve_scalar.c: the same solve built without vectors */
SimTree *scalar_tree_create(int nbody, const int *parent, int max_rows);
void scalar_tree_free(SimTree *t);
int scalar_tree_solve(SimTree *t, const SimTreeRow *rows, int nrow, const double *inv_m,
                      const double (*inv_I)[9], const double (*vh)[6], double h, double *lambda);
const double *scalar_tree_forces(const SimTree *t);

#define NB 14
#define NR 120

static unsigned long long rng = 88172645463325252ULL;
static double urand(void) {
  rng ^= rng << 13;
  rng ^= rng >> 7;
  rng ^= rng << 17;
  return (double)(rng >> 11) / 9007199254740992.0;
}
static double srand1(void) { return 2 * urand() - 1; }

typedef struct Prob {
  int nb, parent[NB], n;
  SimTreeRow r[NR];
  double inv_m[NB], inv_I[NB][9], vh[NB][6], h;
} Prob;

/* a random problem: nbr rows, share bounded of them bounded (kind: 0 none, 1 box, 2 contacts) */
static void make(Prob *p, int nb, int nrow, int kind) {
  memset(p, 0, sizeof *p);
  p->nb = nb;
  p->h = 0.005;
  for (int b = 0; b < nb; b++) {
    p->parent[b] = b == 0 || urand() < 0.15 ? -1 : (int)(urand() * b);
    p->inv_m[b] = pow(10.0, -3 + 4 * urand());
    /* an SPD inverse inertia: Q diag Q^T from a random rotation-ish basis */
    double a[9];
    for (int i = 0; i < 9; i++) a[i] = srand1();
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) {
        double s = i == j ? pow(10.0, -1 + 3 * urand()) : 0;
        for (int k = 0; k < 3; k++) s += 0.3 * a[3 * i + k] * a[3 * j + k] * p->inv_m[b];
        p->inv_I[b][3 * i + j] = s;
      }
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < i; j++) p->inv_I[b][3 * i + j] = p->inv_I[b][3 * j + i];
    for (int k = 0; k < 6; k++) p->vh[b][k] = 10 * srand1();
  }
  int n = 0;
  /* rows to the parent: five per edge, as a hinge */
  for (int b = 0; b < nb && n + 5 <= nrow; b++) {
    if (p->parent[b] < 0) continue;
    for (int k = 0; k < 5; k++, n++) {
      SimTreeRow *r = &p->r[n];
      r->body[0] = b;
      r->body[1] = p->parent[b];
      for (int q = 0; q < 6; q++) r->J[0][q] = srand1(), r->J[1][q] = srand1();
    }
  }
  while (n < nrow) {
    int b = (int)(urand() * nb);
    int m = kind == 2 ? 3 : 1;
    if (n + m > nrow) m = 1;
    for (int k = 0; k < m; k++, n++) {
      SimTreeRow *r = &p->r[n];
      r->body[0] = b;
      r->body[1] = -1;
      for (int q = 0; q < 6; q++) r->J[0][q] = srand1();
    }
  }
  p->n = n;
  for (int i = 0; i < n; i++) {
    SimTreeRow *r = &p->r[i];
    r->c = srand1();
    r->cfm = pow(10.0, -9 + 7 * urand());
    r->lo = -INFINITY;
    r->hi = INFINITY;
    r->findex = -1;
  }
  if (kind == 1) /* boxes on about a third of the world rows */
    for (int i = 0; i < n; i++)
      if (p->r[i].body[1] < 0 && urand() < 0.35) {
        double f = 0.2 + 2 * urand();
        p->r[i].lo = -f;
        p->r[i].hi = f;
        if (urand() < 0.3) p->r[i].lo = 0; /* one-sided */
      }
  if (kind == 2) /* contacts: a push and two friction rows bounded by mu times it */
    for (int i = 0; i + 2 < n; i++) {
      if (p->r[i].body[1] >= 0 || p->r[i + 1].body[0] != p->r[i].body[0] ||
          p->r[i + 2].body[0] != p->r[i].body[0] || p->r[i + 1].body[1] >= 0 || urand() > 0.5)
        continue;
      double mu = 0.2 + urand();
      p->r[i].lo = 0;
      p->r[i].c = 2 * fabs(p->r[i].c);
      for (int k = 1; k <= 2; k++) {
        p->r[i + k].lo = -mu;
        p->r[i + k].hi = mu;
        p->r[i + k].findex = i;
      }
      i += 2;
    }
}

/* dense A and b */
static void dense(const Prob *p, double *A, double *b) {
  int n = p->n;
  double jm[NR][2][6];
  for (int i = 0; i < n; i++)
    for (int s = 0; s < 2; s++) {
      int bd = p->r[i].body[s];
      if (bd < 0) continue;
      const double *J = p->r[i].J[s], *I = p->inv_I[bd];
      for (int k = 0; k < 3; k++) jm[i][s][k] = p->inv_m[bd] * J[k];
      for (int k = 0; k < 3; k++)
        jm[i][s][3 + k] = I[3 * k] * J[3] + I[3 * k + 1] * J[4] + I[3 * k + 2] * J[5];
    }
  for (int i = 0; i < n; i++) {
    double v = p->r[i].c / p->h;
    for (int s = 0; s < 2; s++) {
      int bd = p->r[i].body[s];
      if (bd < 0) continue;
      for (int k = 0; k < 6; k++) v -= p->r[i].J[s][k] * p->vh[bd][k];
    }
    b[i] = v;
    for (int j = 0; j < n; j++) {
      double a = i == j ? p->r[i].cfm / p->h : 0;
      for (int s = 0; s < 2; s++)
        for (int u = 0; u < 2; u++)
          if (p->r[i].body[s] >= 0 && p->r[i].body[s] == p->r[j].body[u])
            for (int k = 0; k < 6; k++) a += jm[i][s][k] * p->r[j].J[u][k];
      A[i * n + j] = a;
    }
  }
}

static double bound(const Prob *p, const double *l, int i, int hi) {
  double v = hi ? p->r[i].hi : p->r[i].lo;
  return p->r[i].findex >= 0 ? v * fabs(l[p->r[i].findex]) : v;
}

static int frozen_last, guess_last;
static int scalar_solves, scalar_same; /* part 6 */
/* solves p into l; hold (if not NULL) gets where the solve left each row. The scalar build
 * solves it too: the same return, multipliers and body forces, bit for bit */
static int solve_hold(const Prob *p, double *l, int *hold) {
  SimTree *t = sim_tree_create(p->nb, p->parent, NR);
  ENSURE(t != NULL);
  int rc = sim_tree_solve(t, p->r, p->n, p->inv_m, (const double(*)[9])p->inv_I,
                          (const double(*)[6])p->vh, p->h, l);
  sim_tree_last(t, NULL, NULL, &frozen_last);
  guess_last = sim_tree_last_guess(t);
  for (int i = 0; hold && i < p->n; i++) hold[i] = sim_tree_row_hold(t, i);
  static double ls[NR];
  SimTree *ts = scalar_tree_create(p->nb, p->parent, NR);
  ENSURE(ts != NULL);
  int rcs = scalar_tree_solve(ts, p->r, p->n, p->inv_m, (const double(*)[9])p->inv_I,
                              (const double(*)[6])p->vh, p->h, ls);
  scalar_solves++;
  scalar_same += rcs == rc && (rc != 0 || (memcmp(ls, l, sizeof(double) * (size_t)p->n) == 0 &&
                                           memcmp(scalar_tree_forces(ts), sim_tree_forces(t),
                                                  sizeof(double) * 6 * (size_t)p->nb) == 0));
  scalar_tree_free(ts);
  sim_tree_free(t);
  return rc;
}
static int solve(const Prob *p, double *l) { return solve_hold(p, l, NULL); }

/* the worst complementarity error of l (relative to the terms of A l), counting the bounded
 * rows and those at a bound */
static double compl_error(const Prob *p, const double *A, const double *b, const double *l,
                          int *bounded_rows, int *at_bound) {
  double worst = 0;
  int n = p->n;
  for (int i = 0; i < n; i++) {
    double w = -b[i], scale = fabs(b[i]);
    for (int j = 0; j < n; j++) w += A[i * n + j] * l[j], scale += fabs(A[i * n + j] * l[j]);
    double lo = bound(p, l, i, 0), hi = bound(p, l, i, 1), tol = 1e-7 * (1 + fabs(l[i]));
    int bd = p->r[i].lo > -INFINITY || p->r[i].hi < INFINITY;
    *bounded_rows += bd;
    double e = 0;
    if (l[i] < lo - tol || l[i] > hi + tol) e = 1; /* outside its bounds */
    else if (hi - lo <= tol) e = 0; /* held at a point (friction without a push): any w */
    else if (fabs(l[i] - lo) <= tol && lo > -INFINITY) e = w < 0 ? -w / scale : 0, *at_bound += bd;
    else if (fabs(l[i] - hi) <= tol && hi < INFINITY) e = w > 0 ? w / scale : 0, *at_bound += bd;
    else e = fabs(w) / scale;
    if (e > worst) worst = e;
  }
  return worst;
}

int main(void) {
  static double A[NR * NR], b[NR], l[NR], ref[NR], L[NR * NR];
  Prob p;
  /* 1. without bounds */
  double worst = 0;
  for (int trial = 0; trial < 300; trial++) {
    make(&p, 1 + trial % NB, 10 + (int)(urand() * 100), 0);
    dense(&p, A, b);
    ENSURE(solve(&p, l) == 0);
    int n = p.n;
    memcpy(L, A, sizeof(double) * n * n);
    for (int j = 0; j < n; j++) { /* dense Cholesky, then the two triangular solves */
      for (int k = 0; k < j; k++) L[j * n + j] -= L[j * n + k] * L[j * n + k];
      L[j * n + j] = sqrt(L[j * n + j]);
      for (int i = j + 1; i < n; i++) {
        for (int k = 0; k < j; k++) L[i * n + j] -= L[i * n + k] * L[j * n + k];
        L[i * n + j] /= L[j * n + j];
      }
    }
    for (int i = 0; i < n; i++) {
      double v = b[i];
      for (int k = 0; k < i; k++) v -= L[i * n + k] * ref[k];
      ref[i] = v / L[i * n + i];
    }
    for (int i = n - 1; i >= 0; i--) {
      double v = ref[i];
      for (int k = i + 1; k < n; k++) v -= L[k * n + i] * ref[k];
      ref[i] = v / L[i * n + i];
    }
    /* residual relative to the terms of A lambda: the two solves' rounding, amplified by A's
     * condition (CFM 1e-9 / h beside masses of 1e3 make it ~1e10) */
    for (int i = 0; i < n; i++) {
      double r = -b[i], scale = fabs(b[i]);
      for (int j = 0; j < n; j++) r += A[i * n + j] * l[j], scale += fabs(A[i * n + j] * l[j]);
      if (fabs(r) / scale > worst) worst = fabs(r) / scale;
    }
  }
  printf("1. 300 problems without bounds: worst relative residual of A lambda = b %.2g\n", worst);
  ENSURE(worst < 1e-8);

  /* 2. bounded: complementarity, and box bounds against projected Gauss-Seidel */
  double worst_c = 0, worst_pgs = 0;
  int bounded_rows = 0, at_bound = 0, pgs_n = 0, frozen = 0;
  for (int trial = 0; trial < 400; trial++) {
    int kind = 1 + trial % 2;
    make(&p, 1 + trial % NB, 6 + (int)(urand() * 60), kind);
    dense(&p, A, b);
    int rc = solve(&p, l);
    ENSURE(rc == 0);
    if (rc) continue;
    if (frozen_last) { /* friction bounds left at the pushes of a pass: counted, not checked */
      frozen++;
      continue;
    }
    int n = p.n;
    worst_c = fmax(worst_c, compl_error(&p, A, b, l, &bounded_rows, &at_bound));
    if (kind != 1) continue;
    /* projected Gauss-Seidel from zero, to convergence */
    for (int i = 0; i < n; i++) ref[i] = 0;
    int converged = 0;
    for (int it = 0; it < 20000 && !converged; it++) {
      double change = 0;
      for (int i = 0; i < n; i++) {
        double v = b[i];
        for (int j = 0; j < n; j++)
          if (j != i) v -= A[i * n + j] * ref[j];
        v /= A[i * n + i];
        if (v < p.r[i].lo) v = p.r[i].lo;
        if (v > p.r[i].hi) v = p.r[i].hi;
        change = fmax(change, fabs(v - ref[i]) / (1 + fabs(v)));
        ref[i] = v;
      }
      converged = change < 1e-14;
    }
    if (!converged) continue; /* ill-conditioned: Gauss-Seidel crawls; complementarity decides */
    pgs_n++;
    for (int i = 0; i < n; i++) {
      double d = fabs(l[i] - ref[i]) / (1 + fabs(ref[i]));
      if (d > worst_pgs) worst_pgs = d;
    }
  }
  printf("2. 400 bounded problems, %d with friction bounds frozen (%d bounded rows, %d at a "
         "bound): worst complementarity error %.2g; box bounds against projected Gauss-Seidel (%d converged): %.2g\n",
         frozen, bounded_rows, at_bound, worst_c, pgs_n, worst_pgs);
  /* friction bounds that follow the pushes make the problem lose the termination guarantee of
   * a box problem: on these random problems (masses over four decades, random Jacobians) the
   * pivoting settles in 186 of the 200 with friction; on the rover's runs in every solve
   * (test_tree_solve). A tenth is the bound beyond which the pivoting would be broken. */
  ENSURE(frozen <= 20);
  ENSURE(pgs_n >= 20);
  ENSURE(at_bound > bounded_rows / 10); /* the bounds were met, not just satisfied */
  ENSURE(worst_c < 1e-7);
  ENSURE(worst_pgs < 1e-6);

  /* 3. refusals */
  int cyc[3] = {2, 0, 1};
  ENSURE(sim_tree_create(3, cyc, 10) == NULL);
  make(&p, 4, 12, 0);
  int chain[4] = {-1, 0, 1, 2};
  memcpy(p.parent, chain, sizeof chain);
  p.r[0].body[0] = 0;
  p.r[0].body[1] = 2; /* grandparent: not an edge */
  ENSURE(solve(&p, l) == -1);
  printf("3. a cycle and a row across two edges are refused\n");

  /* 4. warm starts */
  static int hold[NR];
  static double l2[NR];
  int warm = 0, warm_guessed = 0, wrong = 0, wrong_refused = 0, ignored = 0;
  double worst_warm = 0, worst_same = 0, worst_wrong = 0;
  for (int trial = 0; trial < 400; trial++) {
    int kind = 1 + trial % 2;
    make(&p, 1 + trial % NB, 6 + (int)(urand() * 60), kind);
    dense(&p, A, b);
    ENSURE(solve_hold(&p, l, hold) == 0);
    if (frozen_last) continue;
    for (int i = 0; i < p.n; i++) p.r[i].hold = hold[i], p.r[i].guess = l[i];
    ENSURE(solve(&p, l2) == 0);
    warm += guess_last >= 0;
    warm_guessed += guess_last == 1;
    worst_warm = fmax(worst_warm, compl_error(&p, A, b, l2, &ignored, &ignored));
    if (kind == 1) /* unique: the same answer */
      for (int i = 0; i < p.n; i++) worst_same = fmax(worst_same, fabs(l2[i] - l[i]) / (1 + fabs(l[i])));
    /* random holds: mostly wrong */
    for (int i = 0; i < p.n; i++) p.r[i].hold = (int)(urand() * 3), p.r[i].guess = 0;
    ENSURE(solve(&p, l2) == 0);
    if (frozen_last) continue;
    wrong += guess_last >= 0;
    wrong_refused += guess_last == 0;
    worst_wrong = fmax(worst_wrong, compl_error(&p, A, b, l2, &ignored, &ignored));
  }
  printf("4. %d warm starts with a guess: %d took it, worst complementarity error %.2g, box bounds %.2g "
         "from the first solve; %d random starts with a guess: %d refused, worst complementarity "
         "error %.2g\n",
         warm, warm_guessed, worst_warm, worst_same, wrong, wrong_refused, worst_wrong);
  /* the problems whose bounded rows all end at nonzero bounds have nothing to guess */
  ENSURE(warm >= 100);
  /* a free row that ended within the tolerance of its bound may land just beyond it in the
   * second solve's rounding; beyond a tenth the guess would be broken */
  ENSURE(warm_guessed >= warm * 9 / 10);
  ENSURE(worst_warm < 1e-7);
  ENSURE(worst_same < 1e-6);
  ENSURE(wrong_refused > wrong / 2);
  ENSURE(worst_wrong < 1e-7);

  /* 5. a tree solving one problem after another: the rows in their order, again (the step
   * after: new numbers, each bounded row started where the last solve left it), then in
   * another order twice, then in the first order again */
  static Prob q;
  static double l3[NR];
  static int order_hold[2][NR];
  int seq = 0, seq_same = 0;
  const int pattern[5] = {0, 0, 1, 1, 0};
  for (int trial = 0; trial < 200; trial++) {
    int kind = trial % 3;
    make(&p, 1 + trial % NB, 6 + (int)(urand() * 60), kind);
    SimTree *t = sim_tree_create(p.nb, p.parent, NR);
    ENSURE(t != NULL);
    if (!t) continue;
    memset(order_hold, 0, sizeof order_hold);
    for (int round = 0; round < 5; round++) {
      int swap = pattern[round] && p.n > 1 && p.r[0].findex < 0 && p.r[p.n - 1].findex < 0;
      q = p;
      for (int i = 0; i < q.n; i++) {
        q.r[i].c = srand1();
        if (q.r[i].lo == 0) q.r[i].c = 2 * fabs(q.r[i].c);
        for (int k = 0; k < 6; k++) q.r[i].J[0][k] += 0.1 * srand1();
      }
      for (int bd = 0; bd < q.nb; bd++)
        for (int k = 0; k < 6; k++) q.vh[bd][k] = 10 * srand1();
      if (swap) { /* the last row first: the groups' rows in another order */
        SimTreeRow r0 = q.r[0];
        q.r[0] = q.r[q.n - 1];
        q.r[q.n - 1] = r0;
        for (int i = 0; i < q.n; i++) /* friction rows follow their push */
          if (q.r[i].findex == 0) q.r[i].findex = q.n - 1;
          else if (q.r[i].findex == q.n - 1) q.r[i].findex = 0;
      }
      for (int i = 0; i < q.n; i++) q.r[i].hold = order_hold[swap][i];
      int rc = sim_tree_solve(t, q.r, q.n, q.inv_m, (const double(*)[9])q.inv_I,
                              (const double(*)[6])q.vh, q.h, l3);
      for (int i = 0; i < q.n; i++) order_hold[swap][i] = sim_tree_row_hold(t, i);
      int rc_fresh = solve(&q, l2);
      ENSURE(rc == rc_fresh);
      seq++;
      seq_same += rc == rc_fresh && memcmp(l3, l2, sizeof(double) * (size_t)q.n) == 0;
    }
    sim_tree_free(t);
  }
  printf("5. %d solves by one tree after another problem: %d bit for bit a fresh tree's\n", seq,
         seq_same);
  ENSURE(seq_same == seq);

  printf("6. %d solves by the build without vectors: %d bit for bit the same\n", scalar_solves,
         scalar_same);
  ENSURE(scalar_solves >= 1000);
  ENSURE(scalar_same == scalar_solves);
  return ENSURE_DONE();
}
