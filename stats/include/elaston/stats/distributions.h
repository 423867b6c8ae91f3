#pragma once
/// \file distributions.h
/// Normalised laws for the elastic energy E >= 0 of a contact ("elaston") and the force laws that follow.
///
/// Every class offers pdf, logPdf, cdf, sf (= 1 - cdf, accurate in the tail), mean and quantile, and is a
/// small immutable value type. Constructors validate their parameters and throw InvalidInput.
/// Evaluation at E < 0 gives pdf 0 (logPdf -inf, cdf 0); NaN arguments give NaN.
/// Formulas: stats/README.md, "Formulas used".

#include <cmath>
#include <limits>
#include <utility>

namespace elaston::stats {

/// Bose-Einstein energy law with a 3D density of states g(E) ~ sqrt(E):
///   P(E) = beta^(3/2) sqrt(E) / ( Gamma(3/2) Li_{3/2}(z) (exp(beta (E - mu)) - 1) ),  z = exp(beta mu).
/// beta > 0, mu <= 0. mu = 0 (z = 1) is the closure of the family and a valid law (P ~ E^(-1/2) at 0).
/// Mean (3 / (2 beta)) Li_{5/2}(z) / Li_{3/2}(z): from 0.770/beta (mu = 0) to 1.5/beta (mu -> -inf, MB).
/// All evaluation goes through x = -beta mu (no cancellation as mu -> 0-) and ln(e^y - 1) (no overflow).
class BoseEinsteinEnergy {
 public:
  /// beta: finite, > 0. mu: finite, <= 0.
  BoseEinsteinEnergy(double beta, double mu);
  /// Same law from beta and x = -beta mu >= 0 (x may be +inf only through MaxwellBoltzmannEnergy).
  static BoseEinsteinEnergy fromFugacityLog(double beta, double x);

  double beta() const { return beta_; }
  double mu() const { return mu_; }
  /// x = -beta mu >= 0 (z = exp(-x)).
  double fugacityLog() const { return x_; }

  double pdf(double e) const { return std::exp(logPdf(e)); }
  double logPdf(double e) const;
  double cdf(double e) const;
  double sf(double e) const;
  double mean() const;
  /// E[sqrt(E)] = Li_2(z) / (Gamma(3/2) sqrt(beta) Li_{3/2}(z)) (gives the mean force).
  double meanSqrt() const;
  /// Inverse cdf for p in [0, 1] (bracketing + safeguarded Newton, relative accuracy ~1e-13).
  double quantile(double p) const;
  /// log density of t = sqrt(E) (finite at t = 0 when mu = 0); used by ForceLaw.
  double logPdfSqrt(double t) const;

 private:
  BoseEinsteinEnergy(double beta, double mu, double x);
  double cdfImpl(double u, bool upper) const;
  double beta_, mu_, x_;
  double logNorm_;     // 1.5 ln beta - ln Gamma(3/2) - ln Li_{3/2}(e^-x)
  double scaledLi32_;  // Li_{3/2}(z) / z
};

/// Maxwell-Boltzmann energy law: P(E) = 2 beta^(3/2) sqrt(E) exp(-beta E) / sqrt(pi), a gamma law of
/// shape 3/2 and rate beta; the limit of BoseEinsteinEnergy as mu -> -inf. Mean 3/(2 beta).
class MaxwellBoltzmannEnergy {
 public:
  /// beta: finite, > 0.
  explicit MaxwellBoltzmannEnergy(double beta);
  double beta() const { return beta_; }
  double pdf(double e) const { return std::exp(logPdf(e)); }
  double logPdf(double e) const;
  double cdf(double e) const;
  double sf(double e) const;
  double mean() const { return 1.5 / beta_; }
  /// E[sqrt(E)] = 2 / (sqrt(pi) sqrt(beta)).
  double meanSqrt() const;
  double quantile(double p) const;
  double logPdfSqrt(double t) const;

 private:
  double beta_;
};

/// Free-shape gamma law: P(E) = rate^shape E^(shape-1) exp(-rate E) / Gamma(shape). Mean shape/rate.
class GammaEnergy {
 public:
  /// shape, rate: finite, > 0.
  GammaEnergy(double shape, double rate);
  double shape() const { return shape_; }
  double rate() const { return rate_; }
  double pdf(double e) const { return std::exp(logPdf(e)); }
  double logPdf(double e) const;
  double cdf(double e) const;
  double sf(double e) const;
  double mean() const { return shape_ / rate_; }
  /// E[sqrt(E)] = Gamma(shape + 1/2) / (Gamma(shape) sqrt(rate)).
  double meanSqrt() const;
  double quantile(double p) const;
  double logPdfSqrt(double t) const;

 private:
  double shape_, rate_, lnGammaShape_;
};

/// Contact-force law implied by an energy law for the linear spring F = Kn delta, E = F^2 / (2 Kn):
///   P_F(F) = P_E(F^2 / (2 Kn)) F / Kn,  cdf_F(F) = cdf_E(F^2 / (2 Kn)),  <F> = sqrt(2 Kn) E[sqrt(E)].
/// For Bose-Einstein: P(F) ~ F^2 / (exp(beta (F^2/(2 Kn) - mu)) - 1), Gaussian tail exp(-beta F^2/(2 Kn)).
template <class EnergyLaw>
class ForceLaw {
 public:
  /// kn: finite, > 0 (throws InvalidInput otherwise).
  ForceLaw(EnergyLaw energyLaw, double kn);
  const EnergyLaw& energyLaw() const { return energy_; }
  double kn() const { return kn_; }
  double logPdf(double f) const {
    if (std::isnan(f)) return f;
    if (f < 0.0) return -std::numeric_limits<double>::infinity();
    return energy_.logPdfSqrt(f / sqrt2kn_) - std::log(sqrt2kn_);
  }
  double pdf(double f) const { return std::exp(logPdf(f)); }
  double cdf(double f) const {
    return f <= 0.0 ? (std::isnan(f) ? f : 0.0) : energy_.cdf(f * f / (2.0 * kn_));
  }
  double sf(double f) const { return f <= 0.0 ? (std::isnan(f) ? f : 1.0) : energy_.sf(f * f / (2.0 * kn_)); }
  double mean() const { return sqrt2kn_ * energy_.meanSqrt(); }
  double quantile(double p) const { return std::sqrt(2.0 * kn_ * energy_.quantile(p)); }

 private:
  EnergyLaw energy_;
  double kn_, sqrt2kn_;
};

using BoseEinsteinForce = ForceLaw<BoseEinsteinEnergy>;
using MaxwellBoltzmannForce = ForceLaw<MaxwellBoltzmannEnergy>;
using GammaForce = ForceLaw<GammaEnergy>;

namespace detail {
/// Throws InvalidInput unless kn is finite and > 0 (out of line to keep <string> out of this header).
void checkKn(const char* where, double kn);
}  // namespace detail

template <class EnergyLaw>
ForceLaw<EnergyLaw>::ForceLaw(EnergyLaw energyLaw, double kn)
    : energy_(std::move(energyLaw)), kn_(kn), sqrt2kn_(std::sqrt(2.0 * kn)) {
  detail::checkKn("ForceLaw", kn);
}

}  // namespace elaston::stats
