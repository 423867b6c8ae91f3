// The statistics of a finished (or resumed) sweep: the letter's ensemble analysis (stats::analyseEnsemble:
// per-sample and pooled fits, beta against W, <E> against 1/beta), plus per pressure the rival force laws
// (stats::compareForceLaws, with the stretched-exponential tail apart) and parametric-bootstrap p-values.
// Only samples that reached static equilibrium enter; the others are listed with their status.
#pragma once

#include <string>
#include <vector>

#include "elaston/stats/ensemble.h"
#include "elaston/stats/force_law_comparison.h"
#include "elaston/stats/model_comparison.h"
#include "pipeline/experiment.h"
#include "pipeline/sample_run.h"

namespace elaston::pipeline {

struct PressureExtras {
  double pressure = 0;
  /// The samples pooled (task ids, task order): a result computed during the sweep is used by
  /// analyseStudy only for the same set.
  std::vector<std::string> sampleIds;
  std::vector<double> energies, forces;  ///< pooled, E > 0
  stats::ForceLawComparison forceLaws;
  std::string forceLawMessage;  ///< why the comparison did not run, if it did not
  stats::GoodnessOfFitTest bootstrapBe, bootstrapMb;
};

struct StudyAnalysis {
  double kn = 0;
  std::vector<const SampleRecord*> used;      ///< converged samples, task order
  std::vector<const SampleRecord*> excluded;  ///< not converged (status says why)
  stats::EnsembleAnalysis ensemble;
  std::vector<PressureExtras> extras;  ///< aligned with ensemble.pressures
  /// W per sample: p (V_k(p_first) - V_k(p)) with the same lattice (sample index k); NaN when sample k
  /// has no converged run at the first pressure. Indexed like `used`.
  std::vector<double> sampleWork;
  std::string message;  ///< empty when the analysis ran
};

/// Throws PipelineError if no sample converged. `ready` holds extras already computed (by the sweep, as
/// each pressure finished: pressureExtras()); the others are computed here, in parallel.
StudyAnalysis analyseStudy(const Experiment& e, const std::vector<SampleRecord>& records,
                           std::vector<PressureExtras> ready = {});

/// The extras of one pressure: its converged samples (task order, all of one pressure) pooled. The
/// bootstrap seed depends only on the experiment's seed and the pressure's index in the sweep, so the
/// result is the same whichever thread computes it and whenever.
PressureExtras pressureExtras(const Experiment& e, const std::vector<const SampleRecord*>& samples);

/// The pooled extras of one set of contacts: force-law table (needs forces) and bootstrap p-values.
PressureExtras computeExtras(double pressure, std::vector<double> energies, std::vector<double> forces,
                             double kn, int bootstrapReplicas, std::uint64_t seed);

/// The statistics of one set of contacts from anywhere (elaston analyze): the same fits as one pressure of
/// a sweep. Forces may be empty (then F = sqrt(2 Kn E)); energies may be empty if forces and kn are given
/// (then E = F^2 / (2 Kn)). Throws PipelineError for unusable data.
struct ContactAnalysis {
  double kn = 0;
  stats::SampleAnalysis fits;  ///< BE/MB/gamma ML, the letter's histogram fits
  PressureExtras extras;
};
ContactAnalysis analyseContacts(std::vector<double> energies, std::vector<double> forces, double kn,
                                int bootstrapReplicas, std::uint64_t seed);

}  // namespace elaston::pipeline
