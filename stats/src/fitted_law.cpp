#include "elaston/stats/fitted_law.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace elaston::stats {

std::optional<FittedEnergyLaw> FittedEnergyLaw::boseEinstein(double beta, double mu) {
  if (!(beta > 0.0) || !std::isfinite(beta) || std::isnan(mu)) return std::nullopt;
  if (std::isinf(mu) && mu < 0.0) return FittedEnergyLaw(MaxwellBoltzmannEnergy(beta));
  return FittedEnergyLaw(BoseEinsteinEnergy(beta, std::min(mu, 0.0)));
}

std::optional<FittedEnergyLaw> FittedEnergyLaw::maxwellBoltzmann(double beta) {
  if (!(beta > 0.0) || !std::isfinite(beta)) return std::nullopt;
  return FittedEnergyLaw(MaxwellBoltzmannEnergy(beta));
}

double FittedEnergyLaw::beta() const {
  return std::visit([](const auto& law) { return law.beta(); }, law_);
}

double FittedEnergyLaw::mu() const {
  if (const auto* be = std::get_if<BoseEinsteinEnergy>(&law_)) return be->mu();
  return -std::numeric_limits<double>::infinity();
}

double FittedEnergyLaw::pdf(double e) const {
  return std::visit([e](const auto& law) { return law.pdf(e); }, law_);
}

std::function<double(double)> FittedEnergyLaw::forcePdf(double kn) const {
  return std::visit(
      [kn](const auto& law) -> std::function<double(double)> {
        const ForceLaw force(law, kn);  // validates kn
        return [force](double f) { return force.pdf(f); };
      },
      law_);
}

}  // namespace elaston::stats
