/* treesolve.h - one step's constraint problem of a tree of rigid bodies, solved in time linear
 * in the number of bodies: the problem ODE's direct solver (dWorldStep) solves densely.
 *
 * The rows are ODE's: row i couples one or two bodies through its Jacobian J_i (linear then
 * angular part per body), asks J_i v' = c_i - cfm_i lambda_i of the velocities v' at the end
 * of the step, and applies the force J_i^T lambda_i, with lo_i <= lambda_i <= hi_i (bounds times
 * |lambda_findex| for a friction row). With M the bodies' mass matrix and f their forces, the
 * multipliers solve ODE's mixed complementarity problem
 *     A lambda = b + w,  A = J M^-1 J^T + diag(cfm) / h,  b = c / h - J (v / h + M^-1 f),
 * w_i >= 0 where lambda_i = lo_i, w_i <= 0 where lambda_i = hi_i, w_i = 0 in between.
 *   The bodies form a tree (each body's parent given); a row couples a body to the world or a
 * body to its parent. Rows without bounds are grouped per tree edge and per body's world rows;
 * in the order of a post-order walk (a body's world rows, then the rows to its parent) the
 * groups' block Cholesky factorization of A has no fill. Bounded rows are then a small dense
 * problem on the Schur complement, solved by pivoting on its active set. A solve first tries
 * the guess that every bounded row ends where its last solve left it (sim_tree_last_guessed):
 * most rows then join the groups, and the pivoting is left with the sliding contacts. */
#ifndef ROVERLAB_SIM_TREESOLVE_H
#define ROVERLAB_SIM_TREESOLVE_H

typedef struct SimTreeRow {
  int body[2];    /* bodies; body[1] = -1: the world */
  double J[2][6]; /* per body: linear [1], angular [m] */
  double c;       /* the row's target velocity [m/s or rad/s] (ODE's right-hand side) */
  double cfm;     /* constraint force mixing [velocity per force] */
  double lo, hi;  /* force bounds [N or N m]; +-INFINITY: none */
  int findex;     /* >= 0: lo, hi are multiples of |lambda[findex]| (friction) */
  /* a bounded row's start for the pivoting (its last solve's, from step to step): held at
   * nothing (0), lo (1) or hi (2), and its force */
  int hold;
  double guess;
} SimTreeRow;

typedef struct SimTree SimTree;

/* a tree over nbody bodies (parent[b] = -1 for a root) for problems of up to max_rows rows;
 * NULL when the parent list has a cycle or memory runs out */
SimTree *sim_tree_create(int nbody, const int *parent, int max_rows);
void sim_tree_free(SimTree *t);

/* solves the problem of rows[0..nrow) for the bodies' inverse masses inv_m [1/kg], inverse
 * inertia in the world frame inv_I (row-major 3x3) [1/(kg m^2)] and v / h + M^-1 f per body
 * (linear, angular) in vh; lambda gets each row's force. 0: solved; -1: a row couples bodies
 * that are not parent and child, or the problem exceeds the capacity; -2: the bounded rows'
 * pivoting did not settle, or A is not positive definite. */
int sim_tree_solve(SimTree *t, const SimTreeRow *rows, int nrow, const double *inv_m,
                   const double (*inv_I)[9], const double (*vh)[6], double h, double *lambda);

/* the last solve's rows' force [N] and torque [N m] on each body, J^T lambda (6 per body, in
 * the world frame, as the rows' order sums them); valid after a solve that returned 0 */
const double *sim_tree_forces(const SimTree *t);

/* where the last solve left row i: 0 within its bounds (or unbounded), 1 at lo, 2 at hi */
int sim_tree_row_hold(const SimTree *t, int i);

/* the last solve's count of bounded rows and pivoting passes (benchmarks, tests), and 1 when
 * its friction bounds stopped following the pushes (after LCP_FREEZE_PASSES passes without
 * settling: the friction bounds are then those of the pushes of that pass, as ODE's are those
 * of the pushes its solve has when it reaches the friction rows) */
void sim_tree_last(const SimTree *t, int *bounded, int *passes, int *frozen);

/* the last solve's guess, from where the rows' hold fields say their last solve left them:
 * bounded rows left within their bounds solved as unbounded, rows held at a bound of no force
 * (a contact that parted) left out, the others pivoted from their holds. 1: it held (its free
 * rows ended within their bounds, and the rows left out would not pull); 0: it did not, and
 * the solve pivoted every bounded row; -1: there was nothing to guess */
int sim_tree_last_guess(const SimTree *t);

#endif
