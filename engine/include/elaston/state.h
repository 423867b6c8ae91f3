// The complete state of a simulation: copying it is a save, assigning it back is a restore, and a
// restored run continues bit for bit. File formats (HDF5) serialise exactly these fields.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "elaston/observables.h"
#include "elaston/params.h"
#include "elaston/types.h"

namespace elaston {

struct NeighborList {
  std::vector<std::int32_t> pi, pj;  ///< half list, flat: pair k is (pi[k], pj[k]), pi < pj by storage order
  std::vector<std::int32_t> start;   ///< CSR: pairs of sphere i are [start[i], start[i+1])
  std::array<std::vector<std::int32_t>, 6> wall;  ///< candidate spheres of each wall, increasing index
  std::vector<Vec3> xRef;                         ///< sphere positions at the last build
  std::array<double, 6> wallRef{};                ///< wall positions at the last build
  std::int64_t builds = 0;
};

struct WallState {
  std::array<double, 6> position{};  ///< plane coordinate along the wall's axis
  std::array<double, 6> velocity{};
  std::array<double, 6> force{};      ///< contact force on the wall along +axis (from the last evaluation)
  std::array<double, 6> dashForce{};  ///< the dashpots' share of force
  std::array<double, 6> mass{};
  std::array<double, 3> rampFrom{};  ///< applied stress at the start of the current ramp
  double rampStart = 0;              ///< time the current ramp began
};

struct FireState {
  double alpha = 0.1;
  int positiveSteps = 0;
  std::int64_t resets = 0;  ///< steps with P <= 0 (velocities zeroed)
};

struct State {
  SimulationConfig config;
  double dt0 = 0;  ///< base time step (auto or fixed); FIRE may run at a multiple of it
  double dt = 0;   ///< current time step
  double time = 0;
  std::int64_t step = 0;

  // Hot arrays, index order = internal (cell-sorted) order.
  std::vector<std::int64_t> id;  ///< sample id of each internal index
  std::vector<double> radius, invMass;
  std::vector<Vec3> x, v, f;
  /// The contact dashpots' share of f (and, with friction, the tangential forces' share): kept so that
  /// the energy they take is booked exactly by the kick identity dKE = h G . (v + v') / 2.
  std::vector<Vec3> fd, ft;
  // Rotation and contact history, only when friction is on (mu > 0).
  std::vector<double> invInertia;
  std::vector<Vec3> omega, torque;
  std::vector<Vec3> history;  ///< tangential spring per pair of the neighbour list

  WallState walls;
  NeighborList list;
  FireState fire;
  EnergyLedger ledger;  ///< running integrals (work and dissipation); kinetic/elastic filled on demand
  std::array<double, 6> wallLoadPrev{};  ///< applied load on each wall at the last step (trapezoid rule)
  std::uint64_t sampleSeed = 0;
  bool preloadDone = false;  ///< the preloading protocol (if any) has handed over to the target
  Box initialBox;
};

}  // namespace elaston
