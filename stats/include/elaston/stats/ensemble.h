#pragma once
/// \file ensemble.h
/// The letter's ensemble analysis: samples at several pressures (the letter: 8 pressures x 8 samples),
/// fitted per sample and pooled per pressure; spreads across samples; beta against the work
/// W = p (V(p_first) - V(p)); and the mean elaston energy against 1/beta with a straight-line fit.
///
/// Input is plain data (one EnsembleSample per relaxed packing) so the pipeline can feed it directly.
/// - p_first is the smallest pressure given; V(p) is the mean volume of the samples at pressure p.
/// - Contacts with E = 0 exactly (touching spheres, no overlap) carry no elastic energy and have zero
///   density under every law; they are dropped before the fits and counted (droppedZeroEnergies).
/// - Expectation under BE: <E> = (3 / (2 beta)) Li_{5/2}(z) / Li_{3/2}(z), so the slope of <E> vs 1/beta
///   is 0.770 (mu -> 0-) ... 1.5 (MB) and constant only if beta mu is.
/// Errors: structural bad input (no samples, pressure or volume not finite and > 0, an energy or force
/// negative or not finite) throws InvalidInput naming the sample and the value. A sample that cannot be
/// fitted (e.g. fewer than kMinMlSamples contacts) is kept with ok == false and its message, and is left
/// out of the spreads; the pooled fit still uses its energies.

#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "elaston/stats/histogram.h"
#include "elaston/stats/histogram_fit.h"
#include "elaston/stats/ml_fit.h"
#include "elaston/stats/model_comparison.h"
#include "elaston/stats/regression.h"

namespace elaston::stats {

struct EnsembleSample {
  double pressure = std::numeric_limits<double>::quiet_NaN();  ///< applied hydrostatic pressure (> 0)
  double volume = std::numeric_limits<double>::quiet_NaN();    ///< sample volume at equilibrium (> 0)
  std::vector<double> energies;                                ///< elastic energy per contact (>= 0)
  std::vector<double> forces;  ///< normal force per contact; empty: F = sqrt(2 Kn E) (frictionless)
  int sampleId = -1;           ///< optional label (e.g. the packing seed), copied to the results
};

struct EnsembleOptions {
  double kn = std::numeric_limits<double>::quiet_NaN();  ///< needed for the letter's force fits
  bool letterFits = true;            ///< also run the letter's histogram procedure (BE and MB); needs kn
  MlOptions ml;                      ///< for the unbinned fits
  HistogramOptions histogram;        ///< binning of each sample's energies and forces
  HistogramFitOptions histogramFit;  ///< least-squares options (variable and kn are set internally)
  double pressureTolerance = 1e-9;   ///< relative: pressures closer than this form one group
};

/// Mean, standard deviation and standard error across samples (values that are not finite excluded).
struct Spread {
  std::size_t n = 0;
  double mean = std::numeric_limits<double>::quiet_NaN();
  double std = std::numeric_limits<double>::quiet_NaN();
  double sem = std::numeric_limits<double>::quiet_NaN();
};
Spread spreadOf(std::span<const double> values);

struct SampleAnalysis {
  std::size_t index = 0;  ///< position in the input
  int sampleId = -1;
  double pressure = 0.0, volume = 0.0;
  std::size_t contacts = 0;                                      ///< energies used (E > 0)
  std::size_t droppedZeroEnergies = 0;                           ///< contacts with E = 0
  double meanEnergy = std::numeric_limits<double>::quiet_NaN();  ///< over the contacts used
  bool ok = false;                                               ///< the unbinned fits ran
  std::string message;
  ModelComparison ml;           ///< BE, MB, gamma by maximum likelihood
  LetterProcedureFit letterBe;  ///< the letter's histogram procedure, BE (if letterFits)
  LetterProcedureFit letterMb;  ///< the same with MB
  /// The same two laws fitted with every bin weighing the same (HistogramWeights::Unweighted): the fits
  /// that maximise R^2, to see whether the letter's R^2 = 0.999 is reachable with any weights.
  LetterProcedureFit letterBeUnweighted, letterMbUnweighted;
  std::string letterMessage;  ///< why the letter's fits were not run, if they were not
};

struct PressureAnalysis {
  double pressure = 0.0;
  std::size_t samples = 0;
  double meanVolume = 0.0;
  double work = 0.0;  ///< W = p (V(p_first) - V(p))
  std::vector<SampleAnalysis> perSample;
  SampleAnalysis pooled;  ///< all contacts of the pressure together (index and sampleId unused)
  Spread beta, mu, meanEnergy, betaMaxwellBoltzmann;  ///< across ok samples (BE ML beta, finite mu)
  /// <E> beta over the ok samples: the law's shape at this pressure, whatever its scale (BE: (3/2)
  /// Li_{5/2}(z)/Li_{3/2}(z), 0.770 at mu = 0-, 1.5 in the MB limit).
  Spread energyTimesBeta;
  double pooledEnergyTimesBeta = std::numeric_limits<double>::quiet_NaN();  ///< pooled <E> times pooled beta
  std::size_t samplesMuAtBoundary = 0;
  std::size_t samplesDegenerateToMB = 0;
};

struct EnsembleAnalysis {
  std::vector<PressureAnalysis> pressures;  ///< ascending pressure
  double firstPressure = std::numeric_limits<double>::quiet_NaN();
  /// beta (pooled BE ML) against W, one point per pressure: x = work, y = beta.
  std::vector<double> work, beta, betaError;
  /// <E> (pooled) against 1/beta (pooled BE ML), one point per pressure.
  LinearRegression meanEnergyVsInverseBeta;
  /// The same with one point per ok sample.
  LinearRegression meanEnergyVsInverseBetaSamples;
  /// ln <E> against ln(1/beta), one point per pressure: slope 1 when <E> is proportional to 1/beta over the
  /// decades the pressures span (the straight line above is ruled by the largest energies).
  LinearRegression logMeanEnergyVsLogInverseBeta;
  std::string message;
};

EnsembleAnalysis analyseEnsemble(std::span<const EnsembleSample> samples,
                                 const EnsembleOptions& options = {});

}  // namespace elaston::stats
