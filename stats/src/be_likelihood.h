#pragma once
// Internal: the Bose-Einstein log-likelihood and its exact first and second derivatives in the fit
// coordinates (a, s):
//   a = ln beta,   s = sqrt(1 - z),  z = exp(beta mu) = 1 - s^2,  x = -beta mu = -ln(1 - s^2).
// s = 0 is mu = 0 (z = 1) and s = 1 is mu = -inf (the Maxwell-Boltzmann limit). In s the likelihood is
// smooth on the closed interval [0, 1]: near s = 0, Li_{3/2}(e^-x) is a power series in sqrt(x) ~ s (not
// in x, where its derivative diverges like x^-1/2), and near s = 1 everything is a power series in z.
// Hence both ends are ordinary box bounds for a projected Newton method.
//
// ln L = sum_i 1/2 ln E_i + N [3/2 a - ln Gamma(3/2) - m(s)] - beta sum_i E_i - sum_i ln d_i,
//   m(s) = ln(Li_{3/2}(z) / z),  d_i = 1 - z exp(-beta E_i) = -expm1(-(beta E_i + x)),
// which is sum_i ln P(E_i) of the BE density (distributions.h) with ln Li_{3/2}(z) = m - x and
// ln(exp(y) - 1) = y + ln d.

#include <cstddef>
#include <span>

namespace elaston::stats::detail {

/// m(s) = ln(Li_{3/2}(1 - s^2) / (1 - s^2)) and its first two derivatives in s, for s in [0, 1].
struct NormTerm {
  double m, ms, mss;
};
NormTerm beNormTerm(double s);

/// x = -ln(1 - s^2) (+inf at s = 1) and dx/ds.
double xOfS(double s);
double dxdsOfS(double s);
/// s = sqrt(-expm1(-x)) for x in [0, inf].
double sOfX(double x);

/// Data summaries that do not depend on the parameters.
struct BeData {
  std::span<const double> e;
  double n = 0.0;
  double sumE = 0.0;
  double sumHalfLogE = 0.0;
};
BeData makeBeData(std::span<const double> e);

/// ln L and (if derivatives) gradient (ga, gs) and Hessian (haa, has, hss) at (a, s).
struct BeEval {
  double logL = 0.0;
  double ga = 0.0, gs = 0.0;
  double haa = 0.0, has = 0.0, hss = 0.0;
};
BeEval evaluateBe(const BeData& data, double a, double s, bool derivatives);

}  // namespace elaston::stats::detail
