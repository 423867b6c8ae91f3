#pragma once
/// \file model_comparison.h
/// BE vs MB vs gamma on the same raw energies: information criteria, KS distances, and parametric
/// bootstraps for honest p-values.
///
/// Honesty rules (README "Boundary flags"):
///  - parameters are counted as fitted: BE k = 2 even when mu sits at its bound 0- or ran to -inf
///    (the bound was chosen by the data); MB k = 1; gamma k = 2. Each score's note says when a bound applies;
///  - the KS distance uses parameters fitted to the same data, so the classical Kolmogorov p-value does not
///    apply: bootstrapGoodnessOfFit() refits every replica;
///  - MB is the limit mu -> -inf of BE (z = e^{beta mu} = 0, a boundary), so 2 dlnL(BE, MB) is not chi2_1:
///    bootstrapBeVsMb() simulates it under the fitted MB law; the asymptotic value (a 50:50 mixture of
///    chi2_0 and chi2_1, Chernoff 1954) is reported for reference only.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "elaston/stats/ml_fit.h"
#include "elaston/stats/model.h"

namespace elaston::stats {

struct ModelScore {
  ModelKind model = ModelKind::BoseEinstein;
  bool ok = false;
  int parameters = 0;
  double logLikelihood = std::numeric_limits<double>::quiet_NaN();
  double aicc = std::numeric_limits<double>::quiet_NaN();
  double bic = std::numeric_limits<double>::quiet_NaN();
  double ks = std::numeric_limits<double>::quiet_NaN();
  double deltaAicc = std::numeric_limits<double>::quiet_NaN();  ///< AICc - min AICc
  double deltaBic = std::numeric_limits<double>::quiet_NaN();
  double akaikeWeight =
      std::numeric_limits<double>::quiet_NaN();  ///< exp(-dAICc/2), normalised over ok models
  std::string note;
};

struct ModelComparison {
  BoseEinsteinMlFit boseEinstein;
  MaxwellBoltzmannMlFit maxwellBoltzmann;
  GammaMlFit gamma;
  std::vector<ModelScore> scores;  ///< BE, MB, gamma, in that order
  ModelKind bestByAicc = ModelKind::BoseEinstein;
  ModelKind bestByBic = ModelKind::BoseEinstein;
  bool beAtBoundary = false;      ///< copy of boseEinstein.atBoundary
  bool beDegenerateToMB = false;  ///< copy of boseEinstein.degenerateToMB
  std::string summary;            ///< one paragraph in plain words
};

/// Fits BE, MB and gamma by maximum likelihood and scores them. Same input rules as ml_fit.h.
ModelComparison compareModels(std::span<const double> energies, const MlOptions& options = {});

struct BootstrapOptions {
  std::size_t replicas = 200;  ///< chosen by the caller; the p-value resolution is 1/(replicas+1)
  std::uint64_t seed = 1;      ///< replica b uses Rng(Rng::deriveSeed(seed, b)): reproducible
};

/// Parametric-bootstrap goodness of fit: KS distance of the data against the fitted law, compared with
/// the KS distances of `replicas` samples drawn from the fitted law and refitted the same way.
/// p = (1 + #{KS_b >= KS_obs}) / (1 + valid replicas).
struct GoodnessOfFitTest {
  ModelKind model = ModelKind::BoseEinstein;
  bool ok = false;
  std::string message;
  double ksObserved = std::numeric_limits<double>::quiet_NaN();
  double pValue = std::numeric_limits<double>::quiet_NaN();
  std::size_t replicas = 0;        ///< valid replicas used
  std::size_t failedReplicas = 0;  ///< replica fits that did not converge (excluded, counted here)
  std::vector<double> ksReplicas;
};
GoodnessOfFitTest bootstrapGoodnessOfFit(std::span<const double> energies, ModelKind model,
                                         const BootstrapOptions& options = {});

/// Likelihood ratio BE against its MB limit: T = 2 [ln L_BE - ln L_MB]; its null distribution simulated
/// under the fitted MB law. p = (1 + #{T_b >= T_obs}) / (1 + valid replicas).
struct LikelihoodRatioTest {
  bool ok = false;
  std::string message;
  double statistic = std::numeric_limits<double>::quiet_NaN();
  double pValue = std::numeric_limits<double>::quiet_NaN();
  double asymptoticPValue = std::numeric_limits<double>::quiet_NaN();  ///< 0.5 P(chi2_1 > T), reference only
  std::size_t replicas = 0;
  std::size_t failedReplicas = 0;
  std::vector<double> replicaStatistics;
};
LikelihoodRatioTest bootstrapBeVsMb(std::span<const double> energies, const BootstrapOptions& options = {});

}  // namespace elaston::stats
