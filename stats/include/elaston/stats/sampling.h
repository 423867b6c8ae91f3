#pragma once
/// \file sampling.h
/// Exact samplers for the energy laws (used by tests, bootstraps and benchmarks) and energy <-> force maps.

#include <cstddef>
#include <span>
#include <vector>

#include "elaston/stats/distributions.h"
#include "elaston/stats/rng.h"

namespace elaston::stats {

/// n energies from the Bose-Einstein law, exactly, via its mixture form
///   1/(e^y - 1) = sum_k e^{-k y}  =>  P_BE = sum_k w_k Gamma(3/2, rate k beta),  w_k = z^k k^{-3/2} /
///   Li_{3/2}(z):
/// k is drawn by Devroye's rejection sampler for the zeta law k^{-3/2} thinned by z^{k-1}, then
/// E = G / (k beta) with G ~ Gamma(3/2) = Exp(1) + N(0,1)^2 / 2. About 0.1 us per draw; exact also at mu = 0.
std::vector<double> sampleBoseEinstein(const BoseEinsteinEnergy& law, std::size_t n, Rng& rng);

/// n energies from the Maxwell-Boltzmann law: (Exp(1) + N^2/2) / beta.
std::vector<double> sampleMaxwellBoltzmann(const MaxwellBoltzmannEnergy& law, std::size_t n, Rng& rng);

/// n energies from the gamma law (Marsaglia-Tsang).
std::vector<double> sampleGamma(const GammaEnergy& law, std::size_t n, Rng& rng);

/// n draws by inversion, law.quantile(U): slow (a root solve per draw) but independent of the fast
/// samplers above; the tests use it to cross-check them.
template <class Law>
std::vector<double> sampleByInverseCdf(const Law& law, std::size_t n, Rng& rng) {
  std::vector<double> out(n);
  for (double& v : out) v = law.quantile(rng.uniform());
  return out;
}

/// n values f > threshold from the density proportional to f^power exp(-c f^alpha) (the tail model of
/// tail_fit.h): t = c f^alpha is a Gamma((power + 1)/alpha) variate truncated to t > c threshold^alpha,
/// drawn by inverting GSL's regularised incomplete gamma. c, alpha > 0, threshold >= 0, power > -1.
std::vector<double> sampleStretchedExponentialTail(double c, double alpha, double threshold, double power,
                                                   std::size_t n, Rng& rng);

/// Contact forces F = sqrt(2 Kn E) of a frictionless linear spring. Throws InvalidInput for kn <= 0 or
/// any energy that is negative or not finite (naming its index).
std::vector<double> forcesFromEnergies(std::span<const double> energies, double kn);

/// Energies E = F^2 / (2 Kn). Throws InvalidInput for kn <= 0 or any force negative or not finite.
std::vector<double> energiesFromForces(std::span<const double> forces, double kn);

}  // namespace elaston::stats
