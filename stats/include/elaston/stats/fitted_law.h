// The energy law a fit stands for, ready to evaluate: the one place of the rule that a Bose-Einstein fit
// whose mu is -inf is its Maxwell-Boltzmann limit. The charts, the figures and the tables draw and read
// the fitted laws through it.
#pragma once

#include <functional>
#include <optional>
#include <variant>

#include "elaston/stats/distributions.h"

namespace elaston::stats {

class FittedEnergyLaw {
 public:
  /// The law of a Bose-Einstein fit (beta, mu): BoseEinsteinEnergy(beta, min(mu, 0)) (the family's
  /// closure mu = 0 for a mu that rounded above it), or, when mu is -inf (the likelihood grows without
  /// bound as mu -> -inf), that limit, MaxwellBoltzmannEnergy(beta). nullopt when the parameters give no
  /// law: beta not finite and > 0, or mu NaN.
  static std::optional<FittedEnergyLaw> boseEinstein(double beta, double mu);
  /// MaxwellBoltzmannEnergy(beta); nullopt unless beta is finite and > 0.
  static std::optional<FittedEnergyLaw> maxwellBoltzmann(double beta);

  /// True for the Maxwell-Boltzmann law (fitted as such, or the mu = -inf limit of a Bose-Einstein fit).
  bool isMaxwellBoltzmann() const { return std::holds_alternative<MaxwellBoltzmannEnergy>(law_); }
  double beta() const;
  /// mu of the law: <= 0 for Bose-Einstein, -inf for Maxwell-Boltzmann.
  double mu() const;
  /// P(E).
  double pdf(double e) const;
  /// P_F(F) of the law for the linear spring F = kn delta (ForceLaw). Throws InvalidInput unless kn is
  /// finite and > 0.
  std::function<double(double)> forcePdf(double kn) const;

 private:
  explicit FittedEnergyLaw(std::variant<BoseEinsteinEnergy, MaxwellBoltzmannEnergy> law) : law_(law) {}
  std::variant<BoseEinsteinEnergy, MaxwellBoltzmannEnergy> law_;
};

}  // namespace elaston::stats
