// Internals shared by the simulation's source files (not part of the public API).
#pragma once

#include <array>
#include <chrono>
#include <cmath>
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

// What the stages of one step (step.cpp) share: the step's constants, fixed when it begins, and the
// sums one stage hands to the next.
struct StepContext {
  double dt = 0, h = 0;  // the step and its half
  Relaxation method = Relaxation::Dashpot;
  bool fric = false, books = false, walls = false, movingWalls = false, gravity = false;
  bool plain = false;  // the common scene's hot path: frictionless, no gravity, no viscous or local damping
  bool fire = false;   // FIRE or FIRE 2.0
  Vec3 g;
  double c = 0, lambda = 0;     // viscous coefficient, Cundall's lambda
  std::vector<ChunkSums> sums;  // one per lane
  KickBooks kb;                 // the energy books of the whole step
  double maxDisp2 = 0, maxWallDisp = 0;
  std::array<double, 6> wallPosBefore{};  // wall positions before the drift (the loads' work)
  // FIRE's sums after the second kick, spheres (translation and rotation) and walls.
  double power = 0, f2 = 0, v2 = 0, t2 = 0, w2 = 0, kinetic = 0;
  double wallPower = 0, wallF2 = 0, wallV2 = 0, wallKinetic = 0;
};

// Damping of one degree of freedom (force f, velocity v, mass m) by the relaxation method.
inline double dampingForce(Relaxation r, double f, double v, double m, double c, double lambda) {
  switch (r) {
    case Relaxation::Viscous:
      return -c * m * v;
    // Cundall: a_i *= 1 - lambda sign(F_i v_i), i.e. a force -lambda |F_i| sign(v_i) that always dissipates.
    case Relaxation::Local:
      return -lambda * std::abs(f) * (v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0));
    default:
      return 0.0;
  }
}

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

// Runs task(k) for every lane k: inline for one lane, else through the executor.
template <class F>
void Simulation::lanes_(F&& task) {
  Executor* ex = exec_ ? exec_ : &serial_;
  if (impl_->lanes == 1)
    task(0);
  else
    ex->run(impl_->lanes, task);
}

}  // namespace elaston
