/* test_optim_units.c - the optimizer's parts against hand-computed values: hypervolume in one,
 * two and three objectives, constrained domination, the non-dominated sort, the crowding
 * distance, the variation operators, the random generator, reference directions, and a
 * problem file read back. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ensure.h"
#include "internal.h"
#include "optim.h"

static void test_hypervolume(void) {
  /* 2-D staircase (1,3), (2,2), (3,1) below (4,4): 3*1 + 2*1 + 1*1 = 6; a dominated point and
   * one outside the box change nothing */
  double f2[] = {1, 3, 2, 2, 3, 1, 3, 3, 5, 0};
  double r2[] = {4, 4};
  ENSURE_NEAR(optim_hypervolume(3, 2, f2, r2), 6.0, 1e-12);
  ENSURE_NEAR(optim_hypervolume(5, 2, f2, r2), 6.0, 1e-12);
  /* the same points in any order */
  double f2b[] = {3, 1, 1, 3, 2, 2};
  ENSURE_NEAR(optim_hypervolume(3, 2, f2b, r2), 6.0, 1e-12);
  /* a point on the reference's edge adds nothing */
  double f2c[] = {4, 0};
  ENSURE_NEAR(optim_hypervolume(1, 2, f2c, r2), 0.0, 0);
  /* 3-D: the unit corners (0,0,1), (0,1,0), (1,0,0) below (2,2,2): three 2x2x1 boxes,
   * pairwise overlaps of 2x1x1, the triple overlap 1x1x1: 12 - 6 + 1 = 7 */
  double f3[] = {0, 0, 1, 0, 1, 0, 1, 0, 0};
  double r3[] = {2, 2, 2};
  ENSURE_NEAR(optim_hypervolume(3, 3, f3, r3), 7.0, 1e-12);
  /* (1,2,3), (2,3,1), (3,1,2) below (4,4,4): boxes 6 each, pairs 2 each, triple 1: 18-6+1 */
  double g3[] = {1, 2, 3, 2, 3, 1, 3, 1, 2, 3.5, 3.5, 3.5};
  double r4[] = {4, 4, 4};
  ENSURE_NEAR(optim_hypervolume(3, 3, g3, r4), 13.0, 1e-12);
  ENSURE_NEAR(optim_hypervolume(4, 3, g3, r4), 13.0, 1e-12); /* (3.5,3.5,3.5) is dominated */
  /* one point: its box */
  double h3[] = {0.5, 1, 1.5};
  ENSURE_NEAR(optim_hypervolume(1, 3, h3, r3), 1.5 * 1 * 0.5, 1e-12);
  /* 1-D: the reference minus the best */
  double f1[] = {3, 1.5, 2};
  double r1[] = {4};
  ENSURE_NEAR(optim_hypervolume(3, 1, f1, r1), 2.5, 1e-12);
  /* 4-D: the unit vectors below (2,2,2,2) dominate every point with a coordinate >= 1:
   * 2^4 - 1 */
  double e4[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  double r44[] = {2, 2, 2, 2};
  ENSURE_NEAR(optim_hypervolume(4, 4, e4, r44), 15.0, 1e-12);
  /* 5-D likewise: 2^5 - 1 */
  double e5[25] = {0}, r5[] = {2, 2, 2, 2, 2};
  for (int i = 0; i < 5; i++) e5[6 * i] = 1;
  ENSURE_NEAR(optim_hypervolume(5, 5, e5, r5), 31.0, 1e-12);
  double six[6] = {0}, r6[6] = {1, 1, 1, 1, 1, 1};
  ENSURE(isnan(optim_hypervolume(1, 6, six, r6)));
  ENSURE_NEAR(optim_hypervolume(0, 2, f2, r2), 0.0, 0);
}

/* the dominated volume by inclusion and exclusion over every subset of the points: each
 * subset's common box is bounded by the worst of its coordinates */
static double hv_inclusion_exclusion(int n, int m, const double *f, const double *ref) {
  double hv = 0;
  for (unsigned mask = 1; mask < (1u << n); mask++) {
    double vol = 1;
    int bits = 0;
    for (int j = 0; j < m; j++) {
      double worst = -INFINITY;
      for (int i = 0; i < n; i++)
        if (mask & (1u << i)) worst = fmax(worst, f[i * m + j]);
      vol *= fmax(ref[j] - worst, 0.0);
    }
    for (int i = 0; i < n; i++) bits += (mask >> i) & 1u;
    hv += (bits % 2 ? 1 : -1) * vol;
  }
  return hv;
}

/* 3 to 5 objectives on random sets (ties, dominated points and points beyond the reference
 * included) against inclusion-exclusion: the slicing is exact, so the two agree to rounding */
static void test_hypervolume_random(void) {
  unsigned long long z = 12345;
  for (int trial = 0; trial < 300; trial++) {
    int m = 3 + trial % 3, n = 1 + (trial / 3) % 10;
    double f[10 * 5], ref[5];
    for (int j = 0; j < m; j++) ref[j] = 1.0;
    for (int i = 0; i < n * m; i++) {
      z = z * 6364136223846793005ULL + 1442695040888963407ULL;
      /* values on a grid of tenths up to 1.1: ties and points on or past the reference */
      f[i] = (double)((z >> 33) % 12) / 10.0;
    }
    double want = hv_inclusion_exclusion(n, m, f, ref), got = optim_hypervolume(n, m, f, ref);
    ENSURE_NEAR(got, want, 1e-12);
  }
}

static void test_domination(void) {
  double a[] = {1, 2}, b[] = {2, 3}, c[] = {0, 5};
  /* both feasible: Pareto dominance */
  ENSURE(optim_dominates(2, a, 0, b, 0) == 1);
  ENSURE(optim_dominates(2, b, 0, a, 0) == -1);
  ENSURE(optim_dominates(2, a, 0, c, 0) == 0);
  ENSURE(optim_dominates(2, a, 0, a, 0) == 0); /* equal designs: neither */
  /* feasible beats infeasible whatever the objectives */
  ENSURE(optim_dominates(2, b, 0, a, 0.1) == 1);
  ENSURE(optim_dominates(2, a, 0.1, b, 0) == -1);
  /* two infeasible: the smaller violation */
  ENSURE(optim_dominates(2, b, 0.1, a, 0.2) == 1);
  ENSURE(optim_dominates(2, a, 0.3, b, 0.2) == -1);
  ENSURE(optim_dominates(2, a, 0.2, b, 0.2) == 0);
  /* a failed evaluation (infinite violation) loses to any finite one */
  ENSURE(optim_dominates(2, a, INFINITY, b, 1e300) == -1);
}

static void test_sort(void) {
  /* feasible: front 0 {(1,4), (2,2), (4,1)}, front 1 {(3,3), (2,5)}, front 2 {(4,4)};
   * infeasible after them by violation: 0.5 -> 3, 0.5 -> 3, 2 -> 4 */
  double f[] = {3, 3, 1, 4, 9, 9, 2, 2, 4, 4, 0, 0, 4, 1, 2, 5, 0, 0};
  double v[] = {0, 0, 0.5, 0, 0, 2, 0, 0, 0.5};
  int want[] = {1, 0, 3, 0, 2, 4, 0, 1, 3};
  int rank[9];
  OptimSortWork w;
  ENSURE(optim_sort_work_init(&w, 9) == 0);
  int nf = optim_nondominated_sort(&w, 9, 2, f, v, rank);
  ENSURE(nf == 5);
  for (int i = 0; i < 9; i++) {
    if (rank[i] != want[i]) fprintf(stderr, "design %d: rank %d, want %d\n", i, rank[i], want[i]);
    ENSURE(rank[i] == want[i]);
  }
  /* crowding of the front (0,4), (1,2), (2,1), (4,0): spans 4 and 4; (1,2): 2/4 + 3/4,
   * (2,1): 3/4 + 2/4; the ends: infinity */
  double g[] = {0, 4, 1, 2, 2, 1, 4, 0};
  int idx[] = {0, 1, 2, 3};
  double d[4];
  optim_crowding(4, idx, 2, g, d);
  ENSURE(isinf(d[0]) && isinf(d[3]));
  ENSURE_NEAR(d[1], 1.25, 1e-12);
  ENSURE_NEAR(d[2], 1.25, 1e-12);
  /* the same ranks by the pairwise sort (the two-objective path is the default one) */
  ENSURE(optim_nondominated_sort_pairs(&w, 9, 2, f, v, rank) == 5);
  for (int i = 0; i < 9; i++) ENSURE(rank[i] == want[i]);
  optim_sort_work_free(&w);
}

/* the two-objective sort against the pairwise one on random sets: values on a coarse grid, so
 * equal f1, equal f2 and equal designs are common; a third infeasible, their violations from a
 * few values (and infinity, a failed evaluation), so fronts of equal violation occur; sizes 1
 * to 200. Any difference in a rank fails */
static void test_sort_two(void) {
  OptimSortWork w;
  ENSURE(optim_sort_work_init(&w, 200) == 0);
  OptimRng rng;
  optim_rng_seed(&rng, 11);
  double f[400], v[200];
  int ra[200], rb[200], bad = 0;
  for (int trial = 0; trial < 2000; trial++) {
    int n = 1 + optim_rng_below(&rng, 200), grid = 2 + optim_rng_below(&rng, 30);
    for (int i = 0; i < n; i++) {
      f[2 * i] = optim_rng_below(&rng, grid) * 0.5;
      f[2 * i + 1] = optim_rng_below(&rng, grid) * 0.5 - 3;
      int c = optim_rng_below(&rng, 9);
      v[i] = c < 6 ? (c == 5 ? -0.0 : 0.0) : c == 6 ? 0.25 : c == 7 ? 1.5 : INFINITY;
    }
    int na = optim_nondominated_sort(&w, n, 2, f, v, ra);
    int nb = optim_nondominated_sort_pairs(&w, n, 2, f, v, rb);
    if (na != nb || memcmp(ra, rb, sizeof(int) * (size_t)n) != 0) bad++;
  }
  if (bad) fprintf(stderr, "two-objective sort: %d of 2000 sets differ from the pairwise sort\n", bad);
  ENSURE(bad == 0);
  optim_sort_work_free(&w);
}

static void test_operators(void) {
  OptimRng rng;
  optim_rng_seed(&rng, 42);
  enum { N = 8 };
  double lo[N], hi[N], p1[N], p2[N], c1[N], c2[N];
  for (int i = 0; i < N; i++) {
    lo[i] = -1000;
    hi[i] = 1000;
    p1[i] = i;
    p2[i] = 2 * i + 1;
  }
  /* far from the bounds SBX keeps the parents' mean in every variable (Deb and Agrawal 1995) */
  for (int t = 0; t < 1000; t++) {
    optim_sbx(&rng, N, lo, hi, 1.0, 20, p1, p2, c1, c2);
    for (int i = 0; i < N; i++) ENSURE_NEAR(c1[i] + c2[i], p1[i] + p2[i], 1e-9 * (1 + fabs(p2[i])));
  }
  /* near the bounds children and mutants stay inside */
  for (int i = 0; i < N; i++) {
    lo[i] = 0;
    hi[i] = 1;
    p1[i] = 1e-6 * i;
    p2[i] = 1 - 1e-6 * i;
  }
  int changed = 0;
  for (int t = 0; t < 2000; t++) {
    optim_sbx(&rng, N, lo, hi, 0.9, 20, p1, p2, c1, c2);
    optim_mutate(&rng, N, lo, hi, 0.5, 20, c1);
    for (int i = 0; i < N; i++) {
      ENSURE(c1[i] >= 0 && c1[i] <= 1 && c2[i] >= 0 && c2[i] <= 1);
      if (c1[i] != p1[i] && c1[i] != p2[i]) changed++;
    }
  }
  ENSURE(changed > 1000);
  /* mutation with probability 0 changes nothing */
  memcpy(c1, p1, sizeof c1);
  optim_mutate(&rng, N, lo, hi, 0.0, 20, c1);
  ENSURE(memcmp(c1, p1, sizeof c1) == 0);
}

static void test_rng(void) {
  OptimRng a, b;
  optim_rng_seed(&a, 7);
  optim_rng_seed(&b, 7);
  for (int i = 0; i < 100; i++) ENSURE(optim_rng_next(&a) == optim_rng_next(&b));
  optim_rng_seed(&b, 8);
  ENSURE(optim_rng_next(&a) != optim_rng_next(&b));
  /* mean of 1e5 uniforms: 0.5 within 5 standard errors (sigma 0.289 / sqrt(1e5) = 0.0009) */
  double s = 0;
  int counts[5] = {0};
  for (int i = 0; i < 100000; i++) {
    double u = optim_rng_uniform(&a);
    ENSURE(u >= 0 && u < 1);
    s += u;
    int k = optim_rng_below(&a, 5);
    ENSURE(k >= 0 && k < 5);
    counts[k]++;
  }
  ENSURE_NEAR(s / 100000, 0.5, 0.0046);
  /* each of 5 values 20000 +- 5 sigma (sigma = sqrt(1e5 * 0.2 * 0.8) = 126) */
  for (int k = 0; k < 5; k++) ENSURE_NEAR(counts[k], 20000, 632);
}

static void test_das_dennis(void) {
  double w[91 * 3];
  int n = optim_das_dennis(3, 12, w, 91);
  ENSURE(n == 91); /* C(14, 2) */
  for (int i = 0; i < n; i++) ENSURE_NEAR(w[3 * i] + w[3 * i + 1] + w[3 * i + 2], 1.0, 1e-12);
  ENSURE(optim_das_dennis(2, 99, NULL, 0) == 100);
}

static void test_problem(void) {
  const char *text =
      "{\"rover\": \"exomars\","
      " \"variables\": [{\"name\": \"wheel_radius\", \"min\": 0.1, \"max\": 0.2},"
      "   {\"name\": \"n_grousers\", \"type\": \"integer\", \"min\": 0, \"max\": 24},"
      "   {\"name\": \"soil\", \"type\": \"choice\", \"values\": [\"lete_sand\", \"dry_sand\"]}],"
      " \"objectives\": [{\"metric\": \"mass_kg\", \"sense\": \"min\"},"
      "   {\"metric\": \"avg_power_W\", \"sense\": \"min\", \"aggregate\": \"per_case\"},"
      "   {\"metric\": \"static_stability_deg\", \"sense\": \"max\", \"aggregate\": \"quantile\", \"q\": 0.1}],"
      " \"constraints\": [{\"outcome\": \"completed\"},"
      "   {\"metric\": \"static_stability_deg\", \"op\": \">=\", \"value\": 20}],"
      " \"cases\": [{\"scenario\": \"plane_step\"}, {\"scenario\": \"gaussian_stones\", \"variant\": 2,"
      "   \"duration_s\": 20, \"set\": {\"step_height\": 0.2}}],"
      " \"algorithm\": {\"population\": 20, \"evaluations\": 100, \"seed\": 5}}";
  char err[1024];
  OptimProblem *p = optim_problem_parse("inline.json", text, strlen(text), err, sizeof err);
  if (!p) fprintf(stderr, "%s\n", err);
  ENSURE(p != NULL);
  if (!p) return;
  ENSURE(p->nvar == 3 && p->ncase == 2 && p->ncon == 2);
  ENSURE(p->nobj == 4); /* per_case over two cases */
  ENSURE(strcmp(p->objs[1].name, "avg_power_W@plane_step") == 0);
  ENSURE(strcmp(p->objs[2].name, "avg_power_W@gaussian_stones_2") == 0);
  ENSURE(strcmp(p->objs[3].name, "static_stability_deg_q10") == 0);
  ENSURE(p->objs[3].sense == OPTIM_MAXIMIZE);
  ENSURE(strcmp(p->cons[0].name, "outcome=completed") == 0);
  ENSURE(strcmp(p->cons[1].name, "static_stability_deg>=20") == 0);
  ENSURE(p->vars[2].type == OPTIM_CHOICE && p->vars[2].nvalues == 2 && p->vars[2].max == 1);
  ENSURE(p->cases[1].variant == 2 && p->cases[1].duration_s == 20 && p->cases[1].json);
  ENSURE(p->alg.population == 20 && p->alg.seed == 5);
  ENSURE_NEAR(p->alg.mutation_prob, 1.0 / 3, 1e-15); /* Deb's default 1/n */
  ENSURE_NEAR(p->alg.crossover_prob, 0.9, 0);
  char b[64];
  optim_variable_text(&p->vars[2], 1, b, sizeof b);
  ENSURE(strcmp(b, "dry_sand") == 0);
  optim_problem_free(p);
}

/* the fast %.12g of evaluations.csv against printf over magnitudes, signs, ties and specials */
static void test_format(void) {
  OptimRng rng;
  optim_rng_seed(&rng, 3);
  char a[64], b[64];
  int bad = 0;
  double special[] = {0.0, -0.0, 1.0, -1.0, 0.1, 0.5, 1e-5, 1e-4, 9.99999999999e-5, 999999999999.5,
                      1e12, 123456789012.5, 0.005772160275845, 1.044253975545, 1e300, -2.5e-300,
                      NAN, INFINITY, -INFINITY};
  for (size_t i = 0; i < sizeof special / sizeof special[0] + 200000; i++) {
    double v;
    if (i < sizeof special / sizeof special[0]) {
      v = special[i];
    } else {
      /* a random mantissa at a random decimal exponent in [-300, 300], either sign; every
       * fourth one rounded to 13 digits, so exact halves of the 12th digit come up */
      double m = 1 + 9 * optim_rng_uniform(&rng);
      int e = optim_rng_below(&rng, 601) - 300;
      if (i % 4 == 0) m = round(m * 1e12) / 1e12;
      v = m * pow(10, e) * (optim_rng_uniform(&rng) < 0.5 ? -1 : 1);
    }
    size_t n = optim_format_g12(a, v);
    a[n] = 0;
    snprintf(b, sizeof b, "%.12g", v);
    if (isnan(v)) snprintf(b, sizeof b, "nan"); /* printf may write -nan */
    if (strcmp(a, b) != 0 && bad++ < 5) fprintf(stderr, "format %.17g: %s, printf %s\n", v, a, b);
  }
  ENSURE(bad == 0);
}

/* alpha-domination with alpha 0.25: (0, 1) and (1, 0) span both ranges, so the values are
 * normalised by 1. Against (0.5, 0.5), the Pareto-incomparable (0.4, 0.55) gains 0.1 in f1 for
 * a loss of 0.05 in f2, more than 0.25 x 0.1: still incomparable; (0.45, 0.501) gains 0.05 for
 * a loss of 0.001, less than 0.25 x 0.05: it dominates */
static void test_alpha(void) {
  double f[] = {0, 1, 1, 0, 0.5, 0.5, 0.4, 0.55, 0.45, 0.501, 0.2, 9};
  double v[] = {0, 0, 0, 0, 0, 1}; /* the last one infeasible: outside the normalisation */
  double h[12];
  optim_alpha_values(6, 2, f, v, 0.25, h);
  /* h = n + 0.25 x the other */
  ENSURE_NEAR(h[0], 0.25, 1e-12);
  ENSURE_NEAR(h[1], 1.0, 1e-12);
  ENSURE_NEAR(h[4], 0.625, 1e-12);
  ENSURE(h[10] == 0.2 && h[11] == 9); /* infeasible: as it was */
  ENSURE(optim_dominates(2, f + 4, 0, f + 6, 0) == 0);
  ENSURE(optim_dominates(2, h + 4, 0, h + 6, 0) == 0);
  ENSURE(optim_dominates(2, f + 8, 0, f + 4, 0) == 0);  /* Pareto: incomparable */
  ENSURE(optim_dominates(2, h + 8, 0, h + 4, 0) == 1);  /* alpha: the poor trade-off loses */
  /* a Pareto-dominated design stays dominated */
  double g[] = {0, 0, 1, 1, 0.5, 0.6};
  double hg[6], vg[3] = {0, 0, 0};
  optim_alpha_values(3, 2, g, vg, 0.25, hg);
  ENSURE(optim_dominates(2, hg, 0, hg + 4, 0) == 1);
  ENSURE(optim_dominates(2, hg + 4, 0, hg + 2, 0) == 1);
  /* alpha 0: the values as they are */
  optim_alpha_values(6, 2, f, v, 0, h);
  ENSURE(memcmp(h, f, sizeof h) == 0);
}

/* choices vary as categories: 0 and 3 of four values crossed with no mutation give children
 * holding 0 or 3 only (never 1 or 2, which blending and rounding would make), each child one
 * parent's value per variable, both swaps seen; with mutation 1 every child's value changes,
 * to each of the other three values about a third of the time (12,000 draws: 4,000 +- 300 is
 * over 5 standard deviations of the binomial's 52); non-choice variables are left alone */
static void test_choices(void) {
  OptimRng rng;
  optim_rng_seed(&rng, 5);
  int nv[3] = {4, 0, 4};
  double p1[3] = {0, 0.25, 3}, p2[3] = {3, 0.75, 0};
  int swapped = 0, kept = 0;
  for (int t = 0; t < 2000; t++) {
    double c1[3] = {9, 9, 9}, c2[3] = {9, 9, 9};
    optim_vary_choices(&rng, 3, nv, 1.0, 0.0, p1, p2, c1, c2);
    ENSURE(c1[1] == 9 && c2[1] == 9);
    for (int i = 0; i < 3; i += 2) {
      ENSURE((c1[i] == p1[i] && c2[i] == p2[i]) || (c1[i] == p2[i] && c2[i] == p1[i]));
      if (c1[i] == p2[i]) swapped++;
      else kept++;
    }
  }
  ENSURE(swapped > 1800 && kept > 1800);
  /* no crossover: the parents' values */
  double c1[3], c2[3];
  optim_vary_choices(&rng, 3, nv, 0.0, 0.0, p1, p2, c1, c2);
  ENSURE(c1[0] == 0 && c2[0] == 3 && c1[2] == 3 && c2[2] == 0);
  int count[4] = {0};
  for (int t = 0; t < 6000; t++) {
    double a[3], b[3];
    optim_vary_choices(&rng, 3, nv, 0.0, 1.0, p1, p1, a, b);
    ENSURE(a[0] != 0 && b[0] != 0 && a[0] == floor(a[0]) && a[0] >= 1 && a[0] <= 3);
    count[(int)a[0]]++;
    count[(int)b[0]]++;
  }
  for (int k = 1; k < 4; k++) {
    if (abs(count[k] - 4000) > 300) fprintf(stderr, "mutation to %d: %d of 12000\n", k, count[k]);
    ENSURE(abs(count[k] - 4000) <= 300);
  }
}

/* the "choice" form of a choice variable, and a problem whose variable chooses the rover */
static void test_choice_form(void) {
  const char *text =
      "{\"cases\": [{\"scenario\": \"flat_soft\"}],"
      " \"variables\": [{\"name\": \"rover\", \"choice\": [\"rocker_bogie\", \"exomars\"]},"
      "   {\"name\": \"soil\", \"choice\": [\"lete_sand\", \"mars_simulant\", \"dry_sand\"]},"
      "   {\"name\": \"wheel_radius\", \"min\": 0.1, \"max\": 0.2}],"
      " \"objectives\": [{\"metric\": \"mass_kg\", \"sense\": \"min\"}]}";
  char err[1024];
  OptimProblem *p = optim_problem_parse("c.json", text, strlen(text), err, sizeof err);
  if (!p) fprintf(stderr, "%s\n", err);
  ENSURE(p != NULL);
  if (!p) return;
  ENSURE(p->vars[0].type == OPTIM_CHOICE && p->vars[0].nvalues == 2 && p->vars[0].max == 1);
  ENSURE(strcmp(p->vars[0].values_key, "choice") == 0);
  ENSURE(p->vars[1].type == OPTIM_CHOICE && p->vars[1].nvalues == 3 && p->vars[1].max == 2);
  ENSURE(strcmp(p->rover, "rocker_bogie") == 0); /* the baseline: the first family */
  char b[64];
  optim_variable_text(&p->vars[1], 2, b, sizeof b);
  ENSURE(strcmp(b, "dry_sand") == 0);
  optim_problem_free(p);
}

int main(void) {
  test_format();
  test_alpha();
  test_hypervolume();
  test_hypervolume_random();
  test_domination();
  test_sort();
  test_sort_two();
  test_operators();
  test_rng();
  test_das_dennis();
  test_problem();
  test_choices();
  test_choice_form();
  return ENSURE_DONE();
}
