// SPDX-License-Identifier: MIT
#pragma once

// Seeded randomness that is bit-identical on every platform: std::mt19937_64 is fully
// specified, the standard distributions are not, so the few we need are written here.
// One root seed per episode is split into named streams with SplitSeed.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace dgap::sim {

/// Named random streams of an episode.
enum class Stream : std::uint64_t {
  kPedestrians = 1,
  kLaserNoise = 2,
  kScenario = 3,
  kPlanner = 4
};

/// SplitMix64 finaliser: a well-mixed 64-bit hash.
constexpr std::uint64_t Mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// Derives the seed of `stream` (and an optional index within it) from the root seed.
constexpr std::uint64_t SplitSeed(std::uint64_t root, Stream stream, std::uint64_t index = 0) {
  return Mix64(Mix64(root ^ Mix64(static_cast<std::uint64_t>(stream))) + index);
}

/// A portable random generator with the distributions we need.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// Uniform integer in [0, n), n > 0 (modulo bias below 2^-40 for n < 2^24).
  std::uint64_t Index(std::uint64_t n) { return engine_() % n; }
  bool Bernoulli(double p) { return Uniform() < p; }
  /// Standard normal by Box–Muller (no cached second value, so the stream stays simple).
  double Normal() {
    const double u1 = 1.0 - Uniform();  // (0, 1]
    const double u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace dgap::sim
