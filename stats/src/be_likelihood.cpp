#include "be_likelihood.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_zeta.h>

#include <array>
#include <cmath>
#include <limits>

#include "elaston/stats/errors.h"
#include "elaston/stats/gsl_init.h"
#include "special.h"

namespace elaston::stats::detail {
namespace {

constexpr int kSeriesTerms = 30;

// Coefficients of Li_{3/2}(e^{-w^2}) = sum_j c_j w^j: c_0 = zeta(3/2), c_1 = Gamma(-1/2) = -2 sqrt(pi),
// c_{2k} = zeta(3/2 - k) (-1)^k / k!, odd j >= 3 vanish (the expansion of polylog.h with x = w^2).
const std::array<double, 2 * kSeriesTerms + 1>& wSeries() {
  static const std::array<double, 2 * kSeriesTerms + 1> c = [] {
    initGsl();
    std::array<double, 2 * kSeriesTerms + 1> r{};
    r[0] = kZeta32;
    r[1] = -2.0 * kSqrtPi;
    double factorial = 1.0;
    for (int k = 1; k <= kSeriesTerms; ++k) {
      factorial *= k;
      gsl_sf_result z;
      if (gsl_sf_zeta_e(1.5 - k, &z) != GSL_SUCCESS) throw NumericalError("beNormTerm: gsl_sf_zeta failed");
      r[static_cast<std::size_t>(2 * k)] = z.val * ((k % 2) ? -1.0 : 1.0) / factorial;
    }
    return r;
  }();
  return c;
}

}  // namespace

double xOfS(double s) {
  return -std::log1p(-s * s);
}

double dxdsOfS(double s) {
  return 2.0 * s / ((1.0 - s) * (1.0 + s));
}

double sOfX(double x) {
  return std::sqrt(-std::expm1(-x));
}

NormTerm beNormTerm(double s) {
  const double z = (1.0 - s) * (1.0 + s);
  if (z <= 0.5) {
    // M(z) = sum_k z^{k-1} k^{-3/2} and its z-derivatives; m = ln M; dz/ds = -2s, d2z/ds2 = -2.
    // M = sum_j z^j (j+1)^{-3/2}, M' = sum_j (j+1) z^j (j+2)^{-3/2}, M'' = sum_j (j+1)(j+2) z^j (j+3)^{-3/2}.
    double m0 = 0.0, m1 = 0.0, m2 = 0.0;
    double zj = 1.0;
    for (int j = 0; j < 400; ++j) {
      const double jj = static_cast<double>(j);
      m0 += zj * std::pow(jj + 1.0, -1.5);
      m1 += zj * (jj + 1.0) * std::pow(jj + 2.0, -1.5);
      m2 += zj * (jj + 1.0) * (jj + 2.0) * std::pow(jj + 3.0, -1.5);
      zj *= z;
      if (zj * (jj + 3.0) * (jj + 3.0) < 1e-18) break;
    }
    const double mz = m1 / m0;
    const double mzz = m2 / m0 - mz * mz;
    return {std::log(m0), -2.0 * s * mz, 4.0 * s * s * mzz - 2.0 * mz};
  }
  // Near z = 1: P(w) = Li_{3/2}(e^{-w^2}) with w = sqrt(x); m = ln P + w^2; then chain through w(s).
  const auto& c = wSeries();
  double w, w1, w2;
  if (s < 1e-3) {
    const double s2 = s * s;
    w = s * (1.0 + s2 / 4.0 + 13.0 / 96.0 * s2 * s2);
    w1 = 1.0 + 0.75 * s2 + 65.0 / 96.0 * s2 * s2;
    w2 = s * (1.5 + 65.0 / 24.0 * s2);
  } else {
    w = std::sqrt(xOfS(s));
    w1 = s / (z * w);
    w2 = (1.0 + 2.0 * s * s / z - s * s / (z * w * w)) / (z * w);
  }
  double p = 0.0, p1 = 0.0, p2 = 0.0;
  for (int j = 2 * kSeriesTerms; j >= 0; --j) {  // Horner for P, P', P''
    p2 = p2 * w + 2.0 * p1;
    p1 = p1 * w + p;
    p = p * w + c[static_cast<std::size_t>(j)];
  }
  const double lw = p1 / p;
  const double lww = p2 / p - lw * lw;
  const double mw = lw + 2.0 * w;
  const double mww = lww + 2.0;
  return {std::log(p) + w * w, mw * w1, mww * w1 * w1 + mw * w2};
}

BeData makeBeData(std::span<const double> e) {
  BeData d;
  d.e = e;
  d.n = static_cast<double>(e.size());
  for (double v : e) {
    d.sumE += v;
    d.sumHalfLogE += 0.5 * std::log(v);
  }
  return d;
}

BeEval evaluateBe(const BeData& data, double a, double s, bool derivatives) {
  const double beta = std::exp(a);
  const double x = xOfS(s);
  const double z = (1.0 - s) * (1.0 + s);
  // Per-element sums, accumulated in blocks to keep the rounding error of 1e6-term sums ~1e-15 relative.
  double sumLogD = 0.0, sumU1 = 0.0, sumRU2 = 0.0, sumRho = 0.0, sumRho2 = 0.0, sumURho = 0.0;
  constexpr std::size_t kBlock = 512;
  const std::size_t n = data.e.size();
  for (std::size_t b0 = 0; b0 < n; b0 += kBlock) {
    const std::size_t b1 = std::min(n, b0 + kBlock);
    double bLogD = 0.0, bU1 = 0.0, bRU2 = 0.0, bRho = 0.0, bRho2 = 0.0, bURho = 0.0;
    if (derivatives) {
      for (std::size_t i = b0; i < b1; ++i) {
        const double u = beta * data.e[i];
        const double d = -std::expm1(-(u + x));  // 1 - z e^{-u}, accurate for small u + x
        const double invD = 1.0 / d;
        const double rho = std::exp(-u) * invD;  // dD/dz, D = -ln d
        const double r = z * rho;                // 1/(e^{u+x} - 1); note 1 + r = 1/d
        bLogD += std::log(d);
        bU1 += u * invD;
        bRU2 += r * invD * u * u;
        bRho += rho;
        bRho2 += rho * rho;
        bURho += u * rho * invD;
      }
    } else {
      for (std::size_t i = b0; i < b1; ++i) bLogD += std::log(-std::expm1(-(beta * data.e[i] + x)));
    }
    sumLogD += bLogD;
    sumU1 += bU1;
    sumRU2 += bRU2;
    sumRho += bRho;
    sumRho2 += bRho2;
    sumURho += bURho;
  }
  const NormTerm nt = beNormTerm(s);
  BeEval ev;
  ev.logL = data.sumHalfLogE + data.n * (1.5 * a - kLnGamma32 - nt.m) - beta * data.sumE - sumLogD;
  if (derivatives) {
    ev.ga = 1.5 * data.n - sumU1;
    ev.gs = -data.n * nt.ms - 2.0 * s * sumRho;
    ev.haa = sumRU2 - sumU1;
    ev.has = 2.0 * s * sumURho;
    ev.hss = -data.n * nt.mss + 4.0 * s * s * sumRho2 - 2.0 * sumRho;
  }
  return ev;
}

}  // namespace elaston::stats::detail
