// The benchmarks' scene (a thinned HCP cube, keep 0.8, as in the letter) and the measures of a final state.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "elaston/sample.h"
#include "elaston/simulation.h"

namespace elaston::bench {

// A cube edge (diameters) whose thinned HCP lattice (keep 0.8) holds about n spheres.
inline double edgeFor(double n) {
  return std::round(std::cbrt(n / (0.8 * 1.32)));
}

inline Sample letterSample(double n, std::uint64_t seed) {
  SampleSpec spec;
  spec.lx = spec.ly = spec.lz = edgeFor(n);
  spec.keep = 0.8;
  spec.seed = seed;
  return buildHcpSample(spec);
}

// The static state a run ended in: packing fraction, sphere-sphere contacts per sphere, mean elaston
// energy in units of p^2 / Kn (walls included) and std(f) / <f> of the contact forces (walls included).
struct FinalState {
  double phi = 0, z = 0, energy = 0, cvForce = 0, meanE = 0;
};

inline FinalState finalState(const Simulation& sim, double p) {
  FinalState s;
  const auto snap = sim.snapshot();
  const Observables& o = snap->observables;
  double sf = 0, sf2 = 0, se = 0;
  for (const Elaston& e : snap->elastons) {
    sf += e.normalForce, sf2 += e.normalForce * e.normalForce, se += e.energy;
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, snap->elastons.size()));
  const double mf = sf / n;
  s.phi = o.packingFraction;
  s.z = o.coordination;
  s.meanE = se / n;
  s.energy = s.meanE * sim.config().material.kn / (p * p);
  s.cvForce = std::sqrt(std::max(sf2 / n - mf * mf, 0.0)) / mf;
  return s;
}

}  // namespace elaston::bench
