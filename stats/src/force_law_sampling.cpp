// Samplers of the force laws in f (force_law_sampling.h).
#include "elaston/stats/force_law_sampling.h"

#include <algorithm>
#include <cmath>

#include "elaston/stats/sampling.h"

namespace elaston::stats {

std::vector<double> sampleRadjai(const RadjaiLaw& law, std::size_t n, Rng& rng) {
  std::vector<double> out(n);
  for (double& f : out) f = law.quantile(rng.uniform());
  return out;
}

std::vector<double> sampleQModel(const QModelLaw& law, std::size_t n, Rng& rng) {
  std::vector<double> out(n);
  const double shape = law.n();
  for (double& f : out) f = rng.gamma(shape) / shape;
  return out;
}

std::vector<double> sampleMueth(const MuethLaw& law, std::size_t n, Rng& rng) {
  std::vector<double> out(n);
  const double b = law.b(), c = law.c();
  const double bound = std::max(1.0, 1.0 - b);  // sup over f >= 0 of 1 - b e^{-f^2}
  for (double& f : out) {
    for (;;) {
      const double x = rng.exponential() / c;
      const double w = (1.0 - b) + b * (-std::expm1(-x * x));
      if (rng.uniform() * bound <= w) {
        f = x;
        break;
      }
    }
  }
  return out;
}

std::vector<double> sampleBoseEinsteinForce(const BoseEinsteinForce& law, std::size_t n, Rng& rng) {
  return forcesFromEnergies(sampleBoseEinstein(law.energyLaw(), n, rng), law.kn());
}

std::vector<double> sampleMaxwellBoltzmannForce(const MaxwellBoltzmannForce& law, std::size_t n, Rng& rng) {
  return forcesFromEnergies(sampleMaxwellBoltzmann(law.energyLaw(), n, rng), law.kn());
}

}  // namespace elaston::stats
