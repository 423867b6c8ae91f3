// Platform-independent random numbers. std::mt19937_64's raw output is fully specified by the C++
// standard; the std::*_distribution classes are not, so every mapping to a distribution is ours.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace elaston {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : gen_(seed) {}
  std::uint64_t raw() { return gen_(); }
  /// Uniform on [0, 1): the top 53 bits of one draw.
  double uniform() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }
  /// Uniform integer in [0, n), n > 0, unbiased (rejection on the top of the 64-bit range).
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    std::uint64_t r;
    do {
      r = gen_();
    } while (r >= limit);
    return r % n;
  }
  /// Standard normal by the Box-Muller transform (both draws used in turn).
  double normal() {
    if (haveSpare_) {
      haveSpare_ = false;
      return spare_;
    }
    double u1;
    do {
      u1 = uniform();
    } while (u1 <= 0.0);
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * M_PI * u2);
    haveSpare_ = true;
    return r * std::cos(2.0 * M_PI * u2);
  }

 private:
  std::mt19937_64 gen_;
  double spare_ = 0;
  bool haveSpare_ = false;
};

}  // namespace elaston
