// Internals shared by the simulation's source files (not part of the public API).
#pragma once

#include <array>
#include <chrono>
#include <vector>

#include "elaston/simulation.h"
#include "forces.h"

namespace elaston {

namespace detail {
using Clock = std::chrono::steady_clock;
inline double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Energy taken during a half kick by each mechanism: for a kick v' = v + h G / m the kinetic energy
// changes by exactly h G . (v + v') / 2, so each share of G is booked with that same average velocity.
struct KickBooks {
  double dashpot = 0, friction = 0, viscous = 0, local = 0, gravity = 0;
  void add(const KickBooks& o) {
    dashpot += o.dashpot, friction += o.friction, viscous += o.viscous, local += o.local,
        gravity += o.gravity;
  }
};

struct ChunkSums {
  double maxDisp2 = 0;
  KickBooks books;
  double power = 0, f2 = 0, v2 = 0, t2 = 0, w2 = 0;  // FIRE: F.v, |F|^2, |v|^2, |T|^2, |omega|^2
  double kinetic = 0;
  detail::WallAccum wall;
};

}  // namespace detail

struct Simulation::Impl {
  int lanes = 1;
  // Force buffers of lanes 1..L-1 (lane 0 writes the state's arrays). All zero between steps.
  struct LaneBuffers {
    std::vector<Vec3> f, t, fd, ft;
  };
  std::vector<LaneBuffers> lane;
  std::vector<std::int32_t> pairBegin;   // size lanes + 1
  std::vector<std::int32_t> laneMin;     // smallest sphere index a lane writes
  std::vector<std::int32_t> chunkBegin;  // sphere chunks for the per-sphere passes
  // Derived contact parameters (functions of the configuration and the radii).
  detail::ContactParams cp;
  std::vector<Vec3> vp;  // predicted full-step velocities for the dashpots (per step)
  std::array<double, 6> wallVp{};
  double meanMass = 0, minMass = 0, viscousC = 0, skinAbs = 0;
  // Largest step FIRE may grow dt to: half the spring scale (Simulation::springStepScale) and at most
  // the dashpots' limit (Simulation::dampingStepLimit). A larger fixed or automatic dt0 is kept as is.
  double dtGrowthLimit = 0;
};

}  // namespace elaston
