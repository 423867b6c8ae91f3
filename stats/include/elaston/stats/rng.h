#pragma once
/// \file rng.h
/// Deterministic random numbers for sampling, bootstraps and tests.
///
/// std::mt19937_64 is fully specified by the C++ standard, so its raw output is identical on every
/// platform; the mapping to doubles below is our own (std::uniform_real_distribution and
/// std::normal_distribution are implementation-defined and are never used).

#include <cstdint>
#include <random>

namespace elaston::stats {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// Raw 64-bit output of mt19937_64.
  std::uint64_t raw() { return engine_(); }
  /// Uniform on the open interval (0, 1): ((raw >> 11) + 0.5) * 2^-53; never exactly 0 or 1.
  double uniform() { return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53; }
  /// Standard normal (Marsaglia's polar method; the second variate is kept for the next call).
  double normal();
  /// Standard exponential, -ln U.
  double exponential();
  /// Gamma(shape, 1) for shape > 0 (Marsaglia-Tsang; shape < 1 via Gamma(shape + 1) U^(1/shape)).
  /// Throws InvalidInput for shape <= 0 or non-finite.
  double gamma(double shape);

  /// A well-mixed seed for stream `stream` derived from `seed` (splitmix64), e.g. one per bootstrap replica.
  static std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t stream);

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool hasSpare_ = false;
};

}  // namespace elaston::stats
