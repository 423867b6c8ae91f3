#pragma once
/// \file force_law_sampling.h
/// Exact samplers for the force laws of force_laws.h (tests, bootstraps, benchmarks). Each draws values of
/// the normalised force f directly from the law as given: the sample mean of the draws is the law's own
/// mean, not 1 (use the law's withUnitMean() to draw data that a normalisation by <F> leaves unchanged).

#include <cstddef>
#include <vector>

#include "elaston/stats/distributions.h"
#include "elaston/stats/force_laws.h"
#include "elaston/stats/rng.h"

namespace elaston::stats {

/// Radjai's law by its closed-form inverse cdf (one uniform per draw).
std::vector<double> sampleRadjai(const RadjaiLaw& law, std::size_t n, Rng& rng);

/// The q-model law: Gamma(N, 1) / N (Marsaglia-Tsang).
std::vector<double> sampleQModel(const QModelLaw& law, std::size_t n, Rng& rng);

/// Mueth's law by rejection from the exponential law of rate c, accepting f with probability
/// (1 - b e^{-f^2}) / max(1, 1 - b). Acceptance rate a^-1 c / max(1, 1 - b) (0.33 for b = 0.999, c = 1.5).
std::vector<double> sampleMueth(const MuethLaw& law, std::size_t n, Rng& rng);

/// Forces F = sqrt(2 Kn E) of a force law built on an energy law, E drawn exactly (sampling.h). With the
/// law in f of boseEinsteinInF() / maxwellBoltzmannInF() (Kn = 1/2) these are draws of f.
std::vector<double> sampleBoseEinsteinForce(const BoseEinsteinForce& law, std::size_t n, Rng& rng);
std::vector<double> sampleMaxwellBoltzmannForce(const MaxwellBoltzmannForce& law, std::size_t n, Rng& rng);

}  // namespace elaston::stats
