/* rng.c - the search's uniform integers, on terra's generator (internal.h). The state lives in
 * the caller's OptimRng. */
#include "internal.h"

int optim_rng_below(OptimRng *r, int n) {
  if (n <= 1) return 0;
  /* reject the top partial block so every value is equally likely */
  uint64_t un = (uint64_t)n;
  uint64_t limit = UINT64_MAX - UINT64_MAX % un;
  uint64_t v;
  do v = optim_rng_next(r);
  while (v >= limit);
  return (int)(v % un);
}
