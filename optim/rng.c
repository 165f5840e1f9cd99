/* rng.c - the search's random numbers: xoshiro256** (Blackman and Vigna 2018) seeded by
 * splitmix64 (Steele, Lea and Flood 2014). The state lives in the caller's OptimRng. */
#include "internal.h"

/* splitmix64: spreads a 64-bit seed over the generator's state */
static uint64_t splitmix64(uint64_t *x) {
  uint64_t z = (*x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

void optim_rng_seed(OptimRng *r, uint64_t seed) {
  uint64_t x = seed;
  for (int i = 0; i < 4; i++) r->s[i] = splitmix64(&x);
}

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
