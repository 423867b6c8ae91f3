// Speed against error: how the fitted beta, mu and the mean elaston energy move as the time-step factor,
// the equilibrium tolerance and the relaxation method change, against the wall time and steps each costs,
// relative to a tightly converged reference run of the same samples. Written to DIR/speed_error.csv; the
// report shows it. The defaults of the program are chosen from this table (README "Defaults").
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "pipeline/experiment.h"

namespace elaston::pipeline {

struct SpeedVariant {
  std::string name;    ///< e.g. "fire dt=0.15 tol=1e-3"
  std::string change;  ///< what differs from the experiment: "integration.dtFactor=0.35"
  Experiment experiment;
  bool reference = false;
};

struct SpeedRow {
  SpeedVariant variant;
  std::size_t samples = 0, converged = 0, contacts = 0;
  double wallSeconds = 0;                                               ///< summed over the samples
  double steps = 0;                                                     ///< mean per sample
  double beta = 0, betaError = 0, mu = 0, muError = 0, meanEnergy = 0;  ///< pooled ML fit
  bool muAtBoundary = false;
  double dBeta = 0, dMeanEnergy = 0;  ///< relative to the reference
  double dBetaSigma = 0;              ///< dBeta in units of the reference's standard error
  /// Standard error of beta from the spread between lattices (each lattice fitted alone): the honest
  /// scale, since the same lattice relaxed along another path ends in another packing.
  double betaLatticeSem = 0;
  double dBetaLattice = 0;      ///< (beta - beta_ref) / sqrt(sem_ref^2 + sem^2) with the lattice spreads
  double stdOverMeanForce = 0;  ///< std(F)/<F> of the pooled forces
  double packingFraction = 0, coordination = 0;
};

struct SpeedStudyOptions {
  double pressure = 0;  ///< 0: the geometric middle of the experiment's pressures
  int samples = 3;      ///< lattices (the same for every variant)
  int jobs = 0;
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(std::size_t done, std::size_t total)> progress;
};

/// The variants: the reference (the experiment's method with dtFactor 0.05 and every tolerance 100x
/// tighter), the experiment's own settings, then one change at a time: dtFactor, the unbalanced-force
/// tolerance, the relaxation method.
std::vector<SpeedVariant> speedVariants(const Experiment& base);

/// Runs every variant on the same lattices at one pressure. Throws PipelineError if the reference does not
/// converge.
std::vector<SpeedRow> runSpeedStudy(const Experiment& base, const SpeedStudyOptions& options);

std::string speedErrorCsv(const std::vector<SpeedRow>& rows, double pressure);

}  // namespace elaston::pipeline
