// Maximum-likelihood fit of the Mueth-Jaeger-Nagel law in f (force_law_fit.h).
//
// ln L(b, c) = -n ln Z(b, c) + sum_i ln w_i(b) - c sum_i f_i,   Z = 1/a = 1/c - b I(c),
// w_i = 1 - b g_i = (1 - b) + b h_i,  g_i = e^{-f_i^2},  h_i = 1 - g_i = -expm1(-f_i^2).
// With I' = -J1, J1 = (1 - c I)/2, and J1' = -(I - c J1)/2 =: -J2:
//   Z_b = -I, Z_c = -1/c^2 + b J1, Z_bb = 0, Z_bc = J1, Z_cc = 2/c^3 - b J2.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "elaston/stats/force_law_fit.h"
#include "elaston/stats/force_laws.h"
#include "validate.h"

namespace elaston::stats {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMaxC = 1e3;

struct MuethData {
  std::vector<double> g, h;  // e^{-f^2}, 1 - e^{-f^2}
  double n = 0.0, sumF = 0.0;
};

MuethData makeData(std::span<const double> f) {
  MuethData d;
  d.n = static_cast<double>(f.size());
  d.g.resize(f.size());
  d.h.resize(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double q = f[i] * f[i];
    d.g[i] = std::exp(-q);
    d.h[i] = -std::expm1(-q);
    d.sumF += f[i];
  }
  return d;
}

struct Eval {
  double logL = -HUGE_VAL;
  Eigen::Vector2d grad = Eigen::Vector2d::Zero();  // d/d(b, c)
  Eigen::Matrix2d hess = Eigen::Matrix2d::Zero();
};

bool feasible(double b, double c) {
  return b <= 1.0 && std::isfinite(b) && c > 0.0 && c <= kMaxC;
}

Eval evaluate(const MuethData& d, double b, double c, bool derivatives) {
  Eval e;
  if (!feasible(b, c)) return e;
  const double i = muethGaussianIntegral(c);
  const double z = b >= 0.0 ? (1.0 - b) / c + b * (1.0 / c - i) : 1.0 / c - b * i;
  double sumLogW = 0.0, s1 = 0.0, s2 = 0.0;
  for (std::size_t k = 0; k < d.g.size(); ++k) {
    const double w = (1.0 - b) + b * d.h[k];
    if (!(w > 0.0)) return e;  // a value at f = 0 with b = 1: ln L = -inf
    sumLogW += std::log(w);
    if (derivatives) {
      const double r = d.g[k] / w;
      s1 += r;
      s2 += r * r;
    }
  }
  e.logL = -d.n * std::log(z) + sumLogW - c * d.sumF;
  if (!derivatives) return e;
  const double j1 = 0.5 * (1.0 - c * i);
  const double j2 = 0.5 * (i - c * j1);
  const double zb = -i, zc = -1.0 / (c * c) + b * j1;
  const double zbc = j1, zcc = 2.0 / (c * c * c) - b * j2;
  e.grad << -d.n * zb / z - s1, -d.n * zc / z - d.sumF;
  e.hess(0, 0) = d.n * zb * zb / (z * z) - s2;
  e.hess(0, 1) = e.hess(1, 0) = -d.n * (zbc / z - zb * zc / (z * z));
  e.hess(1, 1) = -d.n * (zcc / z - zc * zc / (z * z));
  return e;
}

struct Result {
  double b = 0.0, c = 1.0;
  Eval ev;
  int iterations = 0;
  bool converged = false;
};

// Projected Newton on b <= 1, c in (0, kMaxC], Levenberg-damped where -H is not positive definite,
// Armijo backtracking. At b = 1 with the gradient pushing outward, only c moves.
Result maximise(const MuethData& d, double b0, double c0, int maxIter) {
  Result r;
  r.b = b0;
  r.c = c0;
  r.ev = evaluate(d, b0, c0, true);
  const double noise = 1e-13 * (std::fabs(r.ev.logL) + d.n);
  for (int it = 1; it <= maxIter; ++it) {
    r.iterations = it;
    const Eval& e = r.ev;
    const bool bFixed = r.b >= 1.0 && e.grad(0) >= 0.0;
    Eigen::Vector2d step = Eigen::Vector2d::Zero();
    if (bFixed) {
      const double hcc = -e.hess(1, 1);
      step(1) = e.grad(1) / (hcc > 0.0 ? hcc : std::max(std::fabs(hcc), 1.0));
    } else {
      const Eigen::Matrix2d m = -e.hess;
      const Eigen::Vector2d diag(std::max(std::fabs(m(0, 0)), 1e-300), std::max(std::fabs(m(1, 1)), 1e-300));
      bool solved = false;
      for (double lambda = 0.0; lambda <= 1e30; lambda = (lambda == 0.0 ? 1e-8 : 10.0 * lambda)) {
        Eigen::Matrix2d a = m;
        a(0, 0) += lambda * diag(0);
        a(1, 1) += lambda * diag(1);
        if (a(0, 0) > 0.0 && a.determinant() > 0.0) {
          step = a.inverse() * e.grad;
          solved = true;
          break;
        }
      }
      if (!solved) return r;
    }
    const double decrement = e.grad.dot(step);
    if (decrement < 1e-10) {
      r.converged = true;
      return r;
    }
    bool accepted = false;
    for (double t = 1.0; t > 1e-12; t *= 0.5) {
      const double nb = std::min(1.0, r.b + t * step(0));
      const double nc = r.c + t * step(1);
      if (!feasible(nb, nc)) continue;
      const Eval q = evaluate(d, nb, nc, true);
      const double pred = e.grad(0) * (nb - r.b) + e.grad(1) * (nc - r.c);
      if (std::isfinite(q.logL) && q.logL - e.logL >= 1e-4 * pred) {
        const bool tiny =
            std::fabs(nb - r.b) < 1e-15 * (1.0 + std::fabs(r.b)) && std::fabs(nc - r.c) < 1e-15 * r.c;
        r.b = nb;
        r.c = nc;
        r.ev = q;
        accepted = true;
        if (tiny) {
          r.converged = true;
          return r;
        }
        break;
      }
    }
    if (!accepted) {
      r.converged = decrement < 1e3 * noise + 1e-6;
      return r;
    }
  }
  return r;
}

}  // namespace

MuethFit fitMuethMl(std::span<const double> f, const MlOptions& options) {
  constexpr const char* where = "fitMuethMl";
  detail::requirePositiveSample(where, "f", f, kMinMlSamples);
  const MuethData d = makeData(f);
  MuethFit fit;
  fit.quality.n = f.size();
  fit.quality.parameters = 2;
  // Start at the published shape b = 0.75 with c from the exponential approximation c = 1/<f>, kept
  // inside the box.
  const double c0 = std::clamp(d.n / d.sumF, 1e-3, 0.5 * kMaxC);
  Result res = maximise(d, 0.75, c0, options.maxIterations);
  fit.iterations = res.iterations;
  fit.b = res.b;
  fit.c = res.c;
  fit.quality.logLikelihood = res.ev.logL;
  completeQuality(fit.quality);
  if (!res.converged || !std::isfinite(res.ev.logL)) {
    fit.message = "fitMuethMl: Newton iteration did not converge in " + std::to_string(res.iterations) +
                  " iterations (last b " + detail::fmt(res.b) + ", c " + detail::fmt(res.c) +
                  (res.b < -1e3 ? "; b runs to -inf: the data look like exp(-f^2 - c f)" : "") + ")";
    return fit;
  }
  const MuethLaw law(fit.b, fit.c);
  fit.a = law.a();
  fit.lawMean = law.mean();
  fit.bAtBound = res.b >= 1.0 && res.ev.grad(0) >= 0.0;
  const Eigen::Matrix2d info = -res.ev.hess;
  // da/db = a^2 I, da/dc = a^2 (1/c^2 - b J1).
  const double i = muethGaussianIntegral(fit.c), j1 = 0.5 * (1.0 - fit.c * i);
  const Eigen::Vector2d da(fit.a * fit.a * i, fit.a * fit.a * (1.0 / (fit.c * fit.c) - fit.b * j1));
  std::string msg = "converged in " + std::to_string(res.iterations) + " Newton iterations";
  if (fit.bAtBound) {
    if (info(1, 1) > 0.0) {
      fit.cError = 1.0 / std::sqrt(info(1, 1));
      fit.covariance(1, 1) = fit.cError * fit.cError;
      fit.aError = std::fabs(da(1)) * fit.cError;
    }
    msg += "; b at its bound 1 (P(0) = 0, d lnL/db = " + detail::fmt(res.ev.grad(0)) +
           " >= 0 there): bError not given, c's error at fixed b";
  } else if (info(0, 0) > 0.0 && info.determinant() > 0.0) {
    fit.covariance = info.inverse();
    fit.bError = std::sqrt(fit.covariance(0, 0));
    fit.cError = std::sqrt(fit.covariance(1, 1));
    fit.aError = std::sqrt(da.dot(fit.covariance * da));
  } else {
    msg += "; observed information not positive definite: no errors";
  }
  if (options.computeKs) fit.quality.ks = ksDistance(f, [&](double v) { return law.cdf(v); });
  fit.ok = true;
  fit.message = msg;
  return fit;
}

double muethLogLikelihood(std::span<const double> f, double b, double c) {
  detail::requirePositiveSample("muethLogLikelihood", "f", f, 1, false);
  const MuethLaw law(b, c);  // validates b and c
  return evaluate(makeData(f), law.b(), law.c(), false).logL;
}

}  // namespace elaston::stats
