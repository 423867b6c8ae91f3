// The DEM of the true triaxial test: spheres, six walls, contacts under a normal law chosen for the
// run (material.law; the linear spring-dashpot law today).
//
// A step is staged (engine/src/step.cpp, each stage a function): kickDrift (spheres: first half kick
// with f(t), drift), kickDriftWalls, the loads' work over the drift, rebuildNeighboursIfNeeded (when
// a sphere may have moved past half the skin), contactForces (the hot loop, split into fixed lanes),
// secondKick (lane buffers, wall contacts and the second half kick with the relaxation method's
// damping), kickWalls, books (the energy ledger), fireUpdate (FIRE). Profile times them in five groups.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "elaston/contact_law.h"
#include "elaston/executor.h"
#include "elaston/observables.h"
#include "elaston/params.h"
#include "elaston/sample.h"
#include "elaston/state.h"

namespace elaston {
namespace detail {
struct ChunkSums;
struct KickBooks;
struct StepContext;
}  // namespace detail

/// Immutable picture of the simulation for a viewer: cheap to take between steps, safe to hand to
/// another thread. Positions and radii are in sample-id order.
struct Snapshot {
  std::vector<Vec3> positions;
  std::vector<double> radii;
  std::vector<Elaston> elastons;
  Observables observables;
};

enum class RunStatus { Running, Converged, StepLimit, BlewUp, Cancelled };
const char* runStatusName(RunStatus s);

struct RunResult {
  RunStatus status = RunStatus::Running;
  std::int64_t steps = 0;  ///< steps taken by this call
  double wallSeconds = 0;
  std::string message;  ///< for BlewUp: the cause and the likely fix
  Observables final;
};

struct Profile {
  double integrate = 0, neighbors = 0, forces = 0, walls = 0, fire = 0, checks = 0;  ///< seconds
};

class Simulation {
 public:
  /// Validates the configuration and the sample (throws InvalidParameter) and sets up walls and lists.
  Simulation(const Sample& sample, const SimulationConfig& config, std::uint64_t sampleSeed = 0);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Parallelism is injected; nullptr means serial. The executor must outlive the simulation.
  void setExecutor(Executor* executor);
  /// Threads of the injected executor (1 when serial): what ran the lanes, for the record.
  int executorThreads() const { return exec_ ? exec_->threads() : 1; }

  /// Advances up to n steps; stops early (and rolls back to the last good state) on a blow-up.
  RunResult advance(std::int64_t n);
  /// Runs until static equilibrium, the step limit, a blow-up, or until `progress` returns false
  /// (called after every check with the current observables).
  RunResult relax(const std::function<bool(const Observables&)>& progress = {});

  /// Live parameter changes (the GUI does this). Stresses start a new ramp from the current applied
  /// value; a new Kn re-derives the automatic time step at once and books the change in stored energy.
  void setTargetStress(const std::array<double, 3>& sigma);
  void setKn(double kn);
  /// Sets every sphere's velocity (sample-id order; size must equal the sphere count). The applied
  /// energy is booked as injected, so the ledger stays closed.
  void setVelocities(const std::vector<Vec3>& bySampleId);

  Observables observables() const;
  bool atEquilibrium(const Observables& o) const;
  bool atEquilibrium(const Observables& o, const Tolerances& t) const;
  std::vector<Elaston> elastons() const;
  std::shared_ptr<const Snapshot> snapshot() const;

  const State& state() const { return s_; }
  State saveState() const { return s_; }
  /// Restores a state saved from a simulation of the same build; continues bit for bit.
  void restoreState(const State& state);

  const SimulationConfig& config() const { return s_.config; }
  std::int64_t sphereCount() const { return static_cast<std::int64_t>(s_.x.size()); }
  bool frictional() const { return s_.config.material.mu > 0; }
  const Profile& profile() const { return profile_; }
  /// The energy-force relation of the run's contact law (linear: stiffness = material.kn, as live
  /// changes by setKn leave it): what the statistics use to go between a contact's force and energy.
  EnergyForceRelation energyForceRelation() const;
  /// A 64-bit hash of positions, velocities, walls and time (determinism tests).
  std::uint64_t stateHash() const;

  /// dt = dtFactor sqrt(m_min / k_max) (sqrt(1 + zeta^2) - zeta), zeta the damping ratio of gn, and at
  /// most dampingStepLimit(m_min, gn + gt).
  static double automaticTimeStep(const SimulationConfig& c, double minMass, double gn);
  /// The largest step the contact dashpots allow: m_min / (8 g) for a dashpot g per contact (infinite
  /// for g = 0). It caps the automatic step and FIRE's growth of dt (a fixed integration.dt is the
  /// user's: FIRE then grows no further than the larger of that dt and this limit).
  static double dampingStepLimit(double minMass, double g);
  /// sqrt(m_min / k_max) (sqrt(1 + zeta^2) - zeta): the automatic step is dtFactor times it; FIRE grows
  /// dt to at most half of it (velocity Verlet is unstable at ~0.7 of it).
  static double springStepScale(const SimulationConfig& c, double minMass, double gn);
  /// The stiffest spring the step must resolve: max(kn, wallKn), or 3.5 kt (the tangential spring on
  /// the sliding of solid spheres) when friction is on and that is stiffer.
  static double stiffestSpring(const Material& m);

 private:
  struct Impl;
  // One step and its stages, in order (step.cpp; the walls' in walls.cpp, FIRE's in fire.cpp).
  void stepOnce();
  detail::StepContext beginStep_();
  void kickDrift_(detail::StepContext& sc);
  void kickDriftWalls_(detail::StepContext& sc);
  void bookLoadWork_(const detail::StepContext& sc);
  void rebuildNeighboursIfNeeded_(const detail::StepContext& sc);
  void contactForces_(const detail::StepContext& sc);
  void secondKick_(detail::StepContext& sc);
  void kickWalls_(detail::StepContext& sc);
  void fireUpdate_(const detail::StepContext& sc);
  std::optional<std::string> checkHealth(const Observables& o) const;
  double currentAppliedStress(int axis, double t) const;
  void restoreDerived_();
  void partition_();
  void computeForces_(bool book);
  void pairStage_(bool book);
  double wallLoad_(int w, double t) const;
  double faceArea_(int axis) const;
  double elasticEnergy_() const;
  template <class Law>
  double elasticEnergyOf_(Law) const;
  template <class Law>
  std::vector<Elaston> elastonsOf_(Law) const;
  RunResult relaxTo_(const Tolerances& tol, const std::function<bool(const Observables&)>& progress);
  double meanRadius_() const;
  void deriveFromState_();
  double automaticStep_() const;
  double wallStepScale_() const;
  template <class F>
  void lanes_(F&& task);
  void reduceChunk_(std::int32_t i0, std::int32_t i1, detail::ChunkSums& cs);
  void wallHalfKick_(double h, detail::KickBooks& kb);
  void book_(const detail::KickBooks& kb);
  void fire2StepBack_(double by);

  State s_;
  std::unique_ptr<Impl> impl_;  // scratch buffers (lane force buffers), not part of the state
  Executor* exec_ = nullptr;
  SerialExecutor serial_;
  Profile profile_;
  State checkpoint_;
  bool haveCheckpoint_ = false;
};

}  // namespace elaston
