#pragma once
// The undamped gas of the energy tests: ~520 spheres (thinned HCP, L = 8) between six fixed walls, no
// dissipation of any kind, random initial velocities; E = E_kin + E_el is conserved by the dynamics.

#include <gtest/gtest.h>

#include <vector>

#include "elaston/rng.h"
#include "elaston/simulation.h"
#include "engine_test_support.h"

namespace elaston::test {

inline std::vector<Vec3> randomVelocities(std::size_t n, double sigma, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Vec3> v(n);
  for (auto& x : v) x = {sigma * rng.normal(), sigma * rng.normal(), sigma * rng.normal()};
  return v;
}

inline SimulationConfig undampedConfig(double dtFactor) {
  SimulationConfig cfg;
  cfg.material.gn = 0;
  cfg.walls.mode = WallMode::Fixed;
  cfg.relaxation.method = Relaxation::Dashpot;
  cfg.integration.dtFactor = dtFactor;
  return cfg;
}

struct EnergyTrace {
  double e0 = 0, maxRelErr = 0;
  std::vector<double> t, e;
  std::int64_t contactsSeen = 0;
};

// Runs `steps` steps sampling every `every`; E relative to its initial value (all kinetic).
inline EnergyTrace runUndamped(double dtFactor, std::int64_t steps, std::int64_t every) {
  const Sample s = hcpCube(8, 0.8, 5);
  Simulation sim(s, undampedConfig(dtFactor));
  sim.setVelocities(randomVelocities(s.positions.size(), 1.0, 77));
  EnergyTrace tr;
  const auto o0 = sim.observables();
  tr.e0 = o0.energy.kinetic() + o0.energy.elastic();
  for (std::int64_t k = 0; k < steps; k += every) {
    const auto r = sim.advance(every);
    EXPECT_EQ(r.status, RunStatus::Running) << r.message;
    const double e = r.final.energy.kinetic() + r.final.energy.elastic();
    tr.t.push_back(r.final.time);
    tr.e.push_back(e);
    tr.maxRelErr = std::max(tr.maxRelErr, std::abs(e - tr.e0) / tr.e0);
    tr.contactsSeen += r.final.contacts + r.final.wallContacts;
  }
  return tr;
}

}  // namespace elaston::test
