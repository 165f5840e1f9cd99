/* rng.h - a small seeded random number generator (xoshiro256** seeded by splitmix64), so
 * that generated terrain and stones are the same for the same seed on every machine. State
 * is passed explicitly; nothing global. */
#ifndef ROVERLAB_TERRA_RNG_H
#define ROVERLAB_TERRA_RNG_H
#include <math.h>
#include <stdint.h>

typedef struct TerraRng {
  uint64_t s[4];
} TerraRng;

static inline uint64_t terra_rng_splitmix(uint64_t *x) {
  uint64_t z = (*x += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

static inline void terra_rng_seed(TerraRng *r, uint64_t seed) {
  for (int i = 0; i < 4; i++) r->s[i] = terra_rng_splitmix(&seed);
}

static inline uint64_t terra_rng_next(TerraRng *r) {
  uint64_t *s = r->s;
  uint64_t x = s[1] * 5, res = ((x << 7) | (x >> 57)) * 9, t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = (s[3] << 45) | (s[3] >> 19);
  return res;
}

/* uniform in [0, 1) with 53 random bits */
static inline double terra_rng_uniform(TerraRng *r) {
  return (double)(terra_rng_next(r) >> 11) * 0x1.0p-53;
}

/* standard normal (Box-Muller; one of the pair is dropped, for simplicity of state) */
static inline double terra_rng_normal(TerraRng *r) {
  double u = terra_rng_uniform(r), v = terra_rng_uniform(r);
  if (u < 1e-300) u = 1e-300;
  return sqrt(-2 * log(u)) * cos(2 * M_PI * v);
}

#endif
