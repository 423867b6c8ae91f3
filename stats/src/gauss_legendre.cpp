#include "gauss_legendre.h"

#include <cmath>
#include <numbers>

namespace elaston::stats::detail {

const GaussLegendre20& gaussLegendre20() {
  static const GaussLegendre20 rule = [] {
    constexpr int n = 20;
    GaussLegendre20 r{};
    for (int i = 0; i < n; ++i) {
      // Root i of P_n by Newton from the classical asymptotic guess; converges to rounding in < 10 steps.
      double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
      double dp = 1.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0;
        double p1 = x;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (x * p1 - p0) / (x * x - 1.0);
        const double dx = p1 / dp;
        x -= dx;
        if (std::fabs(dx) < 1e-16) break;
      }
      r.nodes[static_cast<std::size_t>(n - 1 - i)] = x;
      r.weights[static_cast<std::size_t>(n - 1 - i)] = 2.0 / ((1.0 - x * x) * dp * dp);
    }
    return r;
  }();
  return rule;
}

}  // namespace elaston::stats::detail
