#pragma once
// Internal: fixed 20-point Gauss-Legendre rule on [-1, 1], computed once (Newton on P_20).

#include <array>

namespace elaston::stats::detail {

struct GaussLegendre20 {
  std::array<double, 20> nodes;
  std::array<double, 20> weights;
};

/// The rule; nodes ascending. Thread-safe (static initialisation).
const GaussLegendre20& gaussLegendre20();

/// Integral of f over [a, b] with the 20-point rule.
template <class F>
double integrateGL20(F&& f, double a, double b) {
  const GaussLegendre20& gl = gaussLegendre20();
  const double half = 0.5 * (b - a);
  const double mid = 0.5 * (a + b);
  double sum = 0.0;
  for (std::size_t i = 0; i < 20; ++i) sum += gl.weights[i] * f(mid + half * gl.nodes[i]);
  return half * sum;
}

}  // namespace elaston::stats::detail
