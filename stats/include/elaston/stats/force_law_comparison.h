#pragma once
/// \file force_law_comparison.h
/// The letter's BE force law against the laws it cites (Radjai, q-model, Mueth-Jaeger-Nagel) and its MB
/// limit, on the same normalised forces and judged by the same rule: one table per data set.
///
/// How the data enter. Raw contact forces F >= 0 are given; F = 0 exactly (touching, no overlap) carries no
/// load and has zero density under the BE, MB and q-model laws: such contacts are dropped and counted
/// (droppedZeroForces), as analyseEnsemble() drops zero energies. <F> is the mean of the forces used and
/// f = F / <F>; every law is fitted by maximum likelihood to these same f (force_law_fit.h), so every
/// ln L is on the same variable f and the table compares like with like. (ln L on F would differ from
/// ln L on f by -n ln <F> for every law alike: the choice of variable cannot change a verdict.)
///
/// The unit <F> and the laws' own means (fairness). f has sample mean 1, but no law is forced to mean 1:
/// each is fitted to f as given, and lawMean reports the fitted law's own mean (1 for the q-model by
/// construction). The unit is common preprocessing, not a parameter of any law, so k counts the law's own
/// parameters in f: BE 2 (beta~, mu~), MB 1, Radjai 2 (a, b), q-model 1 (N), Mueth 2 (b, c; a follows).
/// Caveat, stated in every verdict: BE and MB are closed under a change of unit (beta~ absorbs it), so for
/// them the count is the same on F; the q-model, Radjai and Mueth laws refer their shape to <F> (mean 1,
/// break at 1, dip of width 1), so on F each needs the unit as one more parameter (for the q-model the
/// sample mean is exactly its ML scale: on F it is the two-parameter gamma law). parametersWithUnit gives
/// that count, and `robustToUnitCount` says whether the AICc preference survives it.
///
/// Criteria: AICc = -2 ln L + 2k + 2k(k+1)/(n-k-1), BIC = -2 ln L + k ln n, Akaike weights
/// exp(-dAICc/2) normalised over the laws that fitted, KS distance against the fitted law (fitted
/// parameters: not a p-value). BE boundary rules (README "Boundary flags") carry over: BE keeps k = 2 when
/// mu sits at 0- or runs to the MB limit; MB is BE's boundary, so their likelihood ratio is not chi2_1.
/// Strength of the preference (Burnham and Anderson 2002): dAICc < 2 "not decisive", 2-10 "positive",
/// > 10 "decisive".
///
/// The stretched-exponential tail P ~ exp(-k f^alpha) on f > f0 is NOT in the table. It is a conditional
/// law for the n_tail values above f0: its ln L is a density of different data (fewer values, conditioned
/// on f > f0) and does not describe f < f0 at all, so its ln L, AICc or weight cannot be set against those
/// of whole-range laws. It is fitted apart (tail_fit.h, on the same f) and reported as alpha, k, their
/// errors, f0 and n_tail.

#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "elaston/stats/force_law_fit.h"
#include "elaston/stats/ml_fit.h"
#include "elaston/stats/tail_fit.h"

namespace elaston::stats {

/// The whole-range force laws of the table, in table order.
enum class ForceLawKind { BoseEinstein, MaxwellBoltzmann, Radjai, QModel, Mueth };

/// "BoseEinstein", "MaxwellBoltzmann", "Radjai", "QModel", "MuethJaegerNagel".
const char* toString(ForceLawKind law);
/// k of the law in f: 2, 1, 2, 1, 2.
int parameterCount(ForceLawKind law);
/// True for the laws whose shape refers to the unit <F> (q-model, Radjai, Mueth); false for BE and MB.
bool dependsOnForceUnit(ForceLawKind law);

struct ForceLawOptions {
  MlOptions ml;  ///< KS on/off, BE profile limits on/off, iteration cap (all laws)
  /// Contact stiffness: if finite (> 0), the BE and MB rows also give beta [1/energy] and mu [energy]
  /// through beta = beta~ 2 Kn / <F>^2, mu = mu~ <F>^2 / (2 Kn).
  double kn = std::numeric_limits<double>::quiet_NaN();
  bool fitTail = true;
  TailFitOptions tail;  ///< default f0 = 1 and prefactorPower 0: the published exp(-k f^alpha)
};

/// One row of the table (fits.csv, the report, the GUI's fit table).
struct ForceLawScore {
  ForceLawKind law = ForceLawKind::BoseEinstein;
  std::string name;  ///< toString(law)
  bool ok = false;
  std::string message;  ///< the fit's own message
  int parameters = 0;   ///< k in f (used for AICc, BIC and the weights)
  int parametersWithUnit = 0;
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double logLikelihood = nan;  ///< ln L on f
  double aicc = nan, bic = nan, ks = nan;
  double deltaAicc = nan, deltaBic = nan;  ///< to the best law that fitted
  double akaikeWeight = nan;
  double lawMean = nan;                      ///< the fitted law's own mean (1 = self-consistent)
  std::vector<ParameterEstimate> estimates;  ///< named parameters with errors (NaN at a bound)
  std::string note;                          ///< boundary flags, derived parameters, caveats
};

struct ForceLawComparison {
  bool ok = false;                                              ///< at least one law fitted
  std::size_t n = 0;                                            ///< forces used (F > 0)
  std::size_t droppedZeroForces = 0;                            ///< F = 0 exactly
  double meanForce = std::numeric_limits<double>::quiet_NaN();  ///< <F> over the forces used: the unit

  BoseEinsteinForceFit boseEinstein;
  MaxwellBoltzmannForceFit maxwellBoltzmann;
  RadjaiFit radjai;
  QModelFit qModel;
  MuethFit mueth;
  std::vector<ForceLawScore> scores;  ///< one per ForceLawKind, in enum order

  ForceLawKind bestByAicc = ForceLawKind::BoseEinstein;
  ForceLawKind bestByBic = ForceLawKind::BoseEinstein;
  ForceLawKind runnerUp = ForceLawKind::BoseEinstein;        ///< second by AICc
  double margin = std::numeric_limits<double>::quiet_NaN();  ///< runner-up's dAICc
  std::string strength;                                      ///< "decisive", "positive", "not decisive"
  bool robustToUnitCount = false;                            ///< same AICc winner with parametersWithUnit

  bool tailFitted = false;  ///< false: tail.message (or tailMessage) says why
  std::string tailMessage;
  TailFit tail;  ///< alpha, c (= k), errors, threshold f0, nTail; apart from the table (see above)

  std::string verdict;  ///< the preferred law, by how much, robustness, the tail; plain words
};

/// Builds the table for one data set. Throws InvalidInput for a force that is negative or not finite
/// (index named), fewer than kMinMlSamples forces > 0, all forces equal, or bad options (kn given but not
/// > 0, tail threshold not > 0, prefactorPower not > -1). A law whose fit fails is kept with ok == false and
/// its message and left out of the weights; a tail with too few values above f0 leaves tailFitted false.
ForceLawComparison compareForceLaws(std::span<const double> forces, const ForceLawOptions& options = {});

}  // namespace elaston::stats
