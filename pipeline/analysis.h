// The statistics of contacts, one recipe for every front end: `elaston analyze` (a contacts CSV), the
// window's live fits (a snapshot) and a study's per-pressure analysis (its converged samples) all take
// the same contacts (sphere-sphere, E > 0, the wall layer left out as the experiment says) through the
// same functions here, so the same contacts give the same numbers wherever they are fitted.
//
// A study: the letter's ensemble analysis (stats::analyseEnsemble: per-sample and pooled fits, beta
// against W, <E> against 1/beta), plus per pressure the rival force laws (stats::compareForceLaws, with
// the stretched-exponential tail apart) and parametric-bootstrap p-values. Only samples that reached
// static equilibrium enter; the others are listed with their status.
//
// Energies and forces are related by the run's contact law (EnergyForceRelation): a force missing from
// the data comes from the energy through it. The statistics' force-histogram fits and force-law table
// still assume the linear law (HistogramFitOptions::kn, ForceLawOptions::kn, EnsembleOptions::kn take
// the linear stiffness): for another law they are not run (see statsKn in analysis.cpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "elaston/contact_law.h"
#include "elaston/simulation.h"
#include "elaston/stats/ensemble.h"
#include "elaston/stats/force_law_comparison.h"
#include "elaston/stats/histogram.h"
#include "elaston/stats/histogram_fit.h"
#include "elaston/stats/model_comparison.h"
#include "pipeline/experiment.h"
#include "pipeline/sample_run.h"

namespace elaston::pipeline {

/// The linear law's relation E = F^2 / (2 Kn): what `elaston analyze --kn` assumes of a file.
inline EnergyForceRelation linearRelation(double kn) {
  return EnergyForceRelation{ContactLawKind::Linear, kn};
}
/// The relation of an experiment's contact law (its material's stiffness).
EnergyForceRelation experimentRelation(const Experiment& e);

/// The contacts the statistics take, whichever front end they come from: every contact with E > 0 (E = 0
/// exactly, touching without load, has zero density under every law), each with its normal force.
struct StatisticsContacts {
  std::vector<double> energies;  ///< E > 0
  std::vector<double> forces;    ///< aligned with energies
  std::size_t droppedZeroEnergies = 0;
};

/// Keeps the contacts with E > 0 and their forces. `forces` is aligned with `energies` or empty (then
/// F = relation.forceFromEnergy(E)).
StatisticsContacts statisticsContacts(const std::vector<double>& energies, const std::vector<double>& forces,
                                      const EnergyForceRelation& relation);

/// The statistics' contacts of a snapshot: sphere-sphere (walls left out), without those within
/// `wallLayer` (a length, statistics.wallLayer diameters) of a wall, E > 0.
StatisticsContacts snapshotContacts(const Snapshot& snapshot, double wallLayer,
                                    const EnergyForceRelation& relation);

/// How one set of contacts is analysed.
struct ContactAnalysisOptions {
  EnergyForceRelation relation;  ///< the run's contact law (or --kn: linear)
  int bootstrapReplicas = 0;     ///< parametric-bootstrap replicas for the KS p-values (0: none)
  std::uint64_t seed = 1;        ///< of the bootstrap
  /// Also the binned views the window draws (linear and logarithmic histograms of E and F) and the
  /// energy histogram's own BE and MB fits; the command line and the study bin in their outputs.
  bool histograms = false;
};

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

/// The window's binned views of one set of contacts (ContactAnalysisOptions::histograms).
struct ContactHistograms {
  std::optional<stats::Histogram> energyLinear, energyLog, forceLinear, forceLog;
  stats::HistogramFit energyBe, energyMb;  ///< the energy histogram fitted (A, beta, mu) by least squares
  std::string message;                     ///< what could not be binned or fitted
};

/// The statistics of one set of contacts: the same fits as one pressure of a study.
struct ContactAnalysis {
  EnergyForceRelation relation;
  double kn = 0;                 ///< relation.stiffness
  stats::SampleAnalysis fits;    ///< BE/MB/gamma ML, the letter's histogram fits
  PressureExtras extras;         ///< force-law table, bootstrap p-values, the contacts used
  ContactHistograms histograms;  ///< when asked for
};

/// THE analysis of a set of contacts: `elaston analyze`, the window and (through pressureExtras and
/// analyseStudy, which pool the same way) the study. `forces` aligned with `energies`, or empty (then
/// from the relation). Throws PipelineError for unusable data (no contacts, a bad stiffness, a negative
/// or non-finite value).
ContactAnalysis analyseContacts(const StatisticsContacts& contacts, const ContactAnalysisOptions& options);

/// The same from raw lists (energies may be empty if forces are given: E from the relation), for the
/// linear law of stiffness kn.
ContactAnalysis analyseContacts(std::vector<double> energies, std::vector<double> forces, double kn,
                                int bootstrapReplicas, std::uint64_t seed);

/// The pooled extras of one set of contacts: force-law table and bootstrap p-values.
PressureExtras computeExtras(double pressure, const StatisticsContacts& contacts,
                             const ContactAnalysisOptions& options);

struct StudyAnalysis {
  EnergyForceRelation relation;
  double kn = 0;                              ///< relation.stiffness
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

/// The bootstrap seed of pressure index `pressureIndex` of a sweep with base seed `sweepSeed`.
std::uint64_t pressureSeed(std::uint64_t sweepSeed, int pressureIndex);

}  // namespace elaston::pipeline
