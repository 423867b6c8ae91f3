#pragma once
// Internal: inverse cdf of a continuous law on [0, inf) by bracketing and safeguarded Newton.

#include <cmath>
#include <limits>

#include "validate.h"

namespace elaston::stats::detail {

/// Solves cdf(E) = p (p <= 1/2) or sf(E) = 1 - p (p > 1/2, keeps tail accuracy) for E >= 0.
/// `scale` is a typical size of E (the mean). Relative accuracy ~1e-13 in E.
template <class Law>
double invertCdf(const char* where, const Law& law, double p, double scale) {
  if (!(p >= 0.0 && p <= 1.0)) fail(where, "p = " + fmt(p) + " is invalid; accepted: 0 <= p <= 1");
  if (p == 0.0) return 0.0;
  if (p == 1.0) return std::numeric_limits<double>::infinity();
  const bool upper = p > 0.5;
  const double target = upper ? 1.0 - p : p;
  // g(E) = F(E) - p, increasing in E, evaluated through the accurate side.
  auto g = [&](double e) { return upper ? target - law.sf(e) : law.cdf(e) - target; };
  double lo = 0.0;
  double hi = scale;
  while (g(hi) < 0.0) {
    lo = hi;
    hi *= 2.0;
    if (!std::isfinite(hi)) return std::numeric_limits<double>::infinity();
  }
  if (lo == 0.0) {
    // Shrink from above to a positive lower bracket (cdf may behave like E^(1/2) near 0).
    double cand = hi;
    for (int i = 0; i < 2100 && g(cand) > 0.0; ++i) {
      hi = cand;
      cand *= 0.5;
      if (cand == 0.0) return 0.0;
    }
    lo = cand;
  }
  double e = 0.5 * (lo + hi);
  for (int it = 0; it < 300; ++it) {
    const double ge = g(e);
    if (ge == 0.0) return e;
    if (ge < 0.0)
      lo = e;
    else
      hi = e;
    const double dens = law.pdf(e);
    double next = (dens > 0.0 && std::isfinite(dens)) ? e - ge / dens : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::fabs(next - e) <= 1e-14 * e || hi - lo <= 1e-15 * hi) return next;
    e = next;
  }
  return e;
}

}  // namespace elaston::stats::detail
