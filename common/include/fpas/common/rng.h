#pragma once
// Seeded random numbers. There is no global RNG: every component that needs randomness owns an
// Rng built from a seed in its options, so a run is reproducible from its seeds.

#include <cstdint>
#include <random>

namespace fpas {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine_); }
  /// Normal with the given mean and standard deviation.
  double Normal(double mean, double stddev) { return std::normal_distribution<double>(mean, stddev)(engine_); }
  /// Uniform integer in [lo, hi].
  std::int64_t UniformInt(std::int64_t lo, std::int64_t hi) {
    return std::uniform_int_distribution<std::int64_t>(lo, hi)(engine_);
  }
  /// True with probability p.
  bool Bernoulli(double p) { return Uniform(0.0, 1.0) < p; }

  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace fpas
