// One random generator per trial (the OMPL rule): seeded from the trial's identity, never
// global, never rand() (MuJoCo's compiler reseeds the C generator).
#pragma once

#include <cstdint>
#include <random>

namespace hrisim {

class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}

  // Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Unit(); }
  // Normal via Box-Muller on our own uniforms, so the stream does not depend on the
  // standard library's distribution implementation.
  double Normal(double mean, double sd);
  uint64_t Next() { return engine_(); }

 private:
  double Unit() { return static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0); }
  std::mt19937_64 engine_;
};

// Mixes several values into one seed (splitmix64 steps), for seeds derived from identities.
uint64_t MixSeed(uint64_t a, uint64_t b);

}  // namespace hrisim
