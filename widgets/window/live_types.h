// Plain data the workbench's threads hand to each other: what defines a sample, what the simulation
// worker publishes a few times a second, and what the fit worker computes from it. Everything here is
// immutable once published (handed over as std::shared_ptr<const ...>), so the GUI thread only ever
// reads data that no other thread writes.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "elaston/simulation.h"
#include "elaston/stats/force_law_comparison.h"
#include "elaston/stats/histogram.h"
#include "elaston/stats/histogram_fit.h"
#include "elaston/stats/model_comparison.h"
#include "pipeline/experiment.h"
#include "pipeline/sample_run.h"

namespace elaston::window {

/// What a sample is built from: the experiment (material, relaxation, tolerances, lattice) and the task
/// (target pressure, lattice seed, id).
struct SessionSetup {
  pipeline::Experiment experiment;
  pipeline::SampleTask task;
};

/// The sample of the workbench at start-up: preset `presetName`, first task of its sweep.
SessionSetup presetSetup(const std::string& presetName);
/// The task for sample index 0 of `e` at `pressure` (id "live", lattice seed from e.sweep.seed).
pipeline::SampleTask liveTask(const pipeline::Experiment& e, double pressure);

/// The run state as the status line shows it.
struct LiveStatus {
  std::uint64_t generation = 0;  ///< increments whenever the sample is rebuilt or replaced
  RunStatus status = RunStatus::Running;
  bool running = false;  ///< the worker is advancing (not paused, not at rest)
  std::string message;   ///< blow-up cause, step limit, ...
  std::int64_t step = 0;
  double time = 0;
  double unbalancedForce = 0, kineticRatio = 0, wallStressError = 0;
  double stepsPerSecond = 0;
  /// Towards equilibrium, 0..1: the worst of log(measure) / log(tolerance) over the three stopping
  /// measures (each measure starts near 1 and must fall below its tolerance); 1 when converged.
  double progress = 0;
  double pressure = 0, kn = 0;  ///< current targets
  std::int64_t spheres = 0, contacts = 0;
  double meanStress = 0, packingFraction = 0, coordination = 0;
  double elasticEnergy = 0;
  std::uint64_t stateHash = 0;
};

/// Published by the simulation worker (at most ~5 per second, and whenever the run stops).
struct LiveFrame {
  std::shared_ptr<const Snapshot> snapshot;
  LiveStatus status;
  std::string sampleId;
};

/// The live statistics of one frame (computed off the GUI thread).
struct LiveFits {
  std::uint64_t generation = 0;
  std::int64_t step = 0;
  double kn = 0;
  std::size_t contacts = 0;  ///< sphere-sphere contacts with E > 0 (the statistics)
  bool ok = false;           ///< at least the energy comparison ran
  std::string message;       ///< why not, or what part failed
  double seconds = 0;        ///< time the fits took

  std::optional<stats::Histogram> energyLinear, energyLog, forceLinear, forceLog;
  stats::ModelComparison energyModels;             ///< BE, MB, gamma by ML on the energies
  stats::HistogramFit energyBeHist, energyMbHist;  ///< the letter's fits of the energy histogram (R²)
  stats::HistogramFit forceBeHist, forceMbHist;    ///< the letter's fits of the force histogram
  bool forceLawsOk = false;
  stats::ForceLawComparison forceLaws;
  std::string forceLawMessage;
};

/// Computes the live statistics of a snapshot's sphere-sphere contacts (kn for the force laws).
LiveFits computeLiveFits(const Snapshot& snapshot, double kn, std::uint64_t generation);

/// A copy of the simulation's state with its metadata, ready for writeStateFile.
struct SavedState {
  State state;
  std::string experimentJson;
  pipeline::SampleTask task;
  std::string status;
  std::uint64_t stateHash = 0;
  std::uint64_t generation = 0;
};

}  // namespace elaston::window
