#pragma once
/// \file force_laws.h
/// The rival force laws the letter cites, as normalised densities of the normalised force f = F / <F>.
///
/// Every class offers pdf, logPdf, cdf, sf (= 1 - cdf, accurate in the tail), mean and quantile, is a small
/// immutable value type, and validates its parameters in the constructor (InvalidInput naming the value and
/// the accepted range). f < 0 gives pdf 0 (logPdf -inf, cdf 0); NaN gives NaN.
///
/// The laws and where they come from:
///  - RadjaiLaw (Radjai et al. 1996): P(f) = C f^(-a) for f < 1, C exp(b (1 - f)) for f >= 1, continuous at
///    f = 1 (the mean force). C = 1 / (1/(1 - a) + 1/b). Integrable at f -> 0 only for a < 1; b > 0.
///  - QModelLaw (q-model, uniform q; Coppersmith et al. 1996): P(f) = N^N f^(N-1) exp(-N f) / Gamma(N), a
///    gamma law of shape N and rate N, mean 1 by construction; N > 0 real (the model's integer N is the
///    number of neighbours below a site).
///  - MuethLaw (Mueth, Jaeger and Nagel 1998): P(f) = a (1 - b exp(-f^2)) exp(-c f) with
///    1/a = 1/c - b I(c),  I(c) = int_0^inf exp(-f^2 - c f) df = (sqrt(pi)/2) erfcx(c/2).
///    c > 0; b <= 1 (b > 1 makes P(0) = a (1 - b) negative; b = 1 is the closure of the family, P(0) = 0,
///    still a valid density, and accepted so that a fit may converge there). b < 0 is allowed (a bump of
///    extra weight at small f). The published fit is b = 0.75, c = 1.5 (a = 3.03).
///  - The Bose-Einstein and Maxwell-Boltzmann force laws of distributions.h, written in f: see
///    boseEinsteinInF() and maxwellBoltzmannInF() below.
///
/// The mean of a law need not be 1. The data f = F / <F> have sample mean 1 exactly, but only the q-model
/// has mean 1 built in; Radjai's and Mueth's laws place their break (f = 1) or their dip (width 1) at the
/// mean force without forcing their own mean to 1. The fits (force_law_fit.h) treat f as given data and do
/// not impose mean 1 on any law (force_law_comparison.h explains why this is fair); mean() tells how
/// self-consistent a fitted law is. withUnitMean() builds the self-consistent member of a family (used by
/// tests to draw data whose normalised forces really follow the law).

#include <cmath>
#include <limits>

#include "elaston/stats/distributions.h"

namespace elaston::stats {

/// Radjai's power law below the mean force and exponential above it.
class RadjaiLaw {
 public:
  /// a: finite, < 1 (integrable at 0; a < 0 is a density rising from 0). b: finite, > 0.
  RadjaiLaw(double a, double b);
  /// The member with mean 1 for a given a (a < 1): 1/b = sqrt(1/(1 - a) - 1/(2 - a)).
  static RadjaiLaw withUnitMean(double a);

  double a() const { return a_; }
  double b() const { return b_; }
  /// The normalisation constant C = P(1) = 1 / (1/(1 - a) + 1/b).
  double constant() const { return c_; }

  double pdf(double f) const { return std::exp(logPdf(f)); }
  double logPdf(double f) const;
  double cdf(double f) const;
  double sf(double f) const;
  /// C (1/(2 - a) + 1/b + 1/b^2).
  double mean() const;
  /// Closed form: f = (p / (C A))^A below p = C A (A = 1/(1 - a)); f = 1 + ln(C / (b (1 - p))) / b above.
  double quantile(double p) const;

 private:
  double a_, b_, c_, logC_;
};

/// The q-model's mean-field force law for a uniform q distribution.
class QModelLaw {
 public:
  /// n: finite, > 0 (not necessarily an integer: Gamma(N) replaces (N-1)!).
  explicit QModelLaw(double n);
  double n() const { return gamma_.shape(); }
  double pdf(double f) const { return gamma_.pdf(f); }
  double logPdf(double f) const { return gamma_.logPdf(f); }
  double cdf(double f) const { return gamma_.cdf(f); }
  double sf(double f) const { return gamma_.sf(f); }
  double mean() const { return 1.0; }
  double quantile(double p) const { return gamma_.quantile(p); }
  /// The same law as a gamma law of shape N and rate N.
  const GammaEnergy& asGamma() const { return gamma_; }

 private:
  GammaEnergy gamma_;
};

/// Mueth, Jaeger and Nagel's fit to the forces at the boundary of a bead pack.
class MuethLaw {
 public:
  /// b: finite, <= 1. c: finite, in (0, 1e3] (a mean force of ~1e-3 <F> already; beyond, 1/a = 1/c - b I(c)
  /// loses digits to cancellation for b near 1).
  MuethLaw(double b, double c);
  /// The member with mean 1 for a given b (b <= 1), c found by bisection on the mean (decreasing in c).
  static MuethLaw withUnitMean(double b);

  double b() const { return b_; }
  double c() const { return c_; }
  /// The amplitude a = 1 / (1/c - b I(c)), which follows from b and c.
  double a() const { return a_; }

  double pdf(double f) const { return std::exp(logPdf(f)); }
  double logPdf(double f) const;
  double cdf(double f) const;
  /// a exp(-c f) [1/c - b (sqrt(pi)/2) exp(-f^2) erfcx(f + c/2)]: no cancellation in the tail.
  double sf(double f) const;
  /// a (1/c^2 - b J1(c)),  J1(c) = int_0^inf f exp(-f^2 - c f) df = 1/2 - c I(c) / 2.
  double mean() const;
  /// Inverse cdf by bracketing and safeguarded Newton (relative accuracy ~1e-13).
  double quantile(double p) const;

 private:
  double b_, c_, a_, logA_;
};

/// I(c) = int_0^inf exp(-f^2 - c f) df = (sqrt(pi)/2) exp(c^2/4) erfc(c/2) for c >= 0 (finite, no overflow),
/// and J1(c) = int_0^inf f exp(-f^2 - c f) df = (1 - c I(c)) / 2. Used by MuethLaw and its fit.
double muethGaussianIntegral(double c);

/// The Bose-Einstein force law of distributions.h expressed in f = F / <F>. With E = F^2 / (2 Kn) and the
/// sample mean <F> as the force unit, the energy in units of <F>^2 / (2 Kn) is eps = f^2, and
///   P(f) = 2 f P_BE(f^2; beta~, mu~) ~ f^2 / (exp(beta~ (f^2 - mu~)) - 1),
///   beta~ = beta <F>^2 / (2 Kn),  mu~ = 2 Kn mu / <F>^2  (dimensionless; beta~ mu~ = beta mu).
/// The factor 2 f is the Jacobian d eps / d f: it is what puts this law on the same variable f as the others.
/// It is ForceLaw with Kn = 1/2 (F = sqrt(2 Kn E) = sqrt(eps)). beta~ > 0, mu~ <= 0 (InvalidInput otherwise).
BoseEinsteinForce boseEinsteinInF(double betaTilde, double muTilde);
/// The Maxwell-Boltzmann force law in f: P(f) = 4 beta~^(3/2) f^2 exp(-beta~ f^2) / sqrt(pi).
MaxwellBoltzmannForce maxwellBoltzmannInF(double betaTilde);

/// Dimensionless (beta~, mu~) of the law in f from the physical (beta, mu) for a force unit meanForce (<F>)
/// and stiffness kn, and back. All arguments must be finite, beta and the unit > 0, kn > 0.
struct BoseEinsteinParameters {
  double beta = std::numeric_limits<double>::quiet_NaN();
  double mu = std::numeric_limits<double>::quiet_NaN();
};
BoseEinsteinParameters boseEinsteinToF(double beta, double mu, double meanForce, double kn);
BoseEinsteinParameters boseEinsteinFromF(double betaTilde, double muTilde, double meanForce, double kn);

}  // namespace elaston::stats
