/* treesolve_scalar.c - the tree solve built without two-lane vectors (vec2.h), under other
 * names, for test_treesolve to check that the vector code gives the scalar code's numbers. */
#define SIM_VEC2_OFF 1
#define sim_tree_create scalar_tree_create
#define sim_tree_free scalar_tree_free
#define sim_tree_solve scalar_tree_solve
#define sim_tree_row_hold scalar_tree_row_hold
#define sim_tree_last_guess scalar_tree_last_guess
#define sim_tree_last scalar_tree_last
#define sim_tree_forces scalar_tree_forces
#include "../../sim/treesolve.c"
