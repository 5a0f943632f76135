// One random generator per trial (the OMPL rule): seeded from the trial's identity, never
// global, never rand() (MuJoCo's compiler reseeds the C generator).
#pragma once

#include <cstdint>
#include <random>
#include <string_view>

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

// value · U[1 − jitter, 1 + jitter]: per-trial variation of a speed (§3.3.1 natural dithering;
// docs/models.md#dithering). No draw when jitter is 0, so adding variation to one agent does not shift another's
// stream.
inline double Jittered(double value, double jitter, Rng& rng) {
  return jitter > 0 ? value * rng.Uniform(1.0 - jitter, 1.0 + jitter) : value;
}

// FNV-1a 64 of a text: seeds and hashes derived from names (variants, sweep points, agents).
// Stable across platforms and library versions (std::hash is neither): seeds and hashes of
// configurations are written to files and compared across machines.
uint64_t Fnv1a64(std::string_view text);

// Mixes several values into one seed (splitmix64 steps), for seeds derived from identities.
uint64_t MixSeed(uint64_t a, uint64_t b);

}  // namespace hrisim
