#pragma once
// Shared helpers for the stats tests: adaptive quadrature (GSL QAGS / QAGIU) and small statistics.

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <cmath>
#include <functional>
#include <initializer_list>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "elaston/stats/gsl_init.h"

namespace elaston::stats::testing {

struct Quadrature {
  double value = 0.0;
  double error = 0.0;
};

/// Integral of f over [a, b] (b may be +inf) by GSL's adaptive QAGS / QAGIU with epsrel 1e-12, summed
/// over the intervals between the given breakpoints (put them where f has structure). Throws on failure.
inline Quadrature integrate(const std::function<double(double)>& f, std::vector<double> points) {
  initGsl();
  gsl_integration_workspace* ws = gsl_integration_workspace_alloc(2000);
  auto trampoline = [](double x, void* p) {
    return (*static_cast<const std::function<double(double)>*>(p))(x);
  };
  gsl_function gf;
  gf.function = trampoline;
  gf.params = const_cast<std::function<double(double)>*>(&f);
  Quadrature q;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    double v = 0.0, err = 0.0;
    int status;
    if (std::isinf(points[i + 1]))
      status = gsl_integration_qagiu(&gf, points[i], 1e-300, 1e-12, 2000, ws, &v, &err);
    else
      status = gsl_integration_qags(&gf, points[i], points[i + 1], 1e-300, 1e-12, 2000, ws, &v, &err);
    if (status != GSL_SUCCESS && status != GSL_EROUND) {
      gsl_integration_workspace_free(ws);
      throw std::runtime_error(std::string("quadrature failed: ") + gsl_strerror(status));
    }
    q.value += v;
    q.error += err;
  }
  gsl_integration_workspace_free(ws);
  return q;
}

/// Breakpoints 0, s*1e-12, s*1e-9, ..., s*10, s*100, +inf for a law on [0, inf) with scale s.
inline std::vector<double> logBreakpoints(double scale) {
  std::vector<double> p{0.0};
  for (double d : {1e-12, 1e-9, 1e-6, 1e-4, 1e-2, 0.1, 1.0, 3.0, 10.0, 30.0, 100.0}) p.push_back(d * scale);
  p.push_back(INFINITY);
  return p;
}

inline double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

inline double stddev(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

}  // namespace elaston::stats::testing
