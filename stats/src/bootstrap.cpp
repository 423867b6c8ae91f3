// Parametric bootstraps (model_comparison.h).
#include <cmath>
#include <string>
#include <vector>

#include "elaston/stats/distributions.h"
#include "elaston/stats/errors.h"
#include "elaston/stats/model_comparison.h"
#include "elaston/stats/rng.h"
#include "elaston/stats/sampling.h"
#include "validate.h"

namespace elaston::stats {
namespace {

void checkReplicas(const char* where, const BootstrapOptions& o) {
  if (o.replicas < 1 || o.replicas > 100000000)
    detail::fail(where, "replicas = " + std::to_string(o.replicas) + " is invalid; accepted: 1..1e8");
}

// Fits `model` to e; returns (ok, KS distance, fitted law as a sampler).
struct Fitted {
  bool ok = false;
  double ks = 0.0;
  ModelKind model = ModelKind::BoseEinstein;
  double p1 = 0.0, p2 = 0.0;  // BE (beta, x = -beta mu; inf = MB limit), MB (beta), gamma (shape, rate)
  std::string message;
};

Fitted fitFor(ModelKind model, std::span<const double> e) {
  MlOptions o;
  o.computeKs = true;
  o.computeLimits = false;
  Fitted f;
  f.model = model;
  if (model == ModelKind::BoseEinstein) {
    const BoseEinsteinMlFit r = fitBoseEinsteinMl(e, o);
    f = {r.ok, r.quality.ks, model, r.beta, r.fugacityLog, r.message};
  } else if (model == ModelKind::MaxwellBoltzmann) {
    const MaxwellBoltzmannMlFit r = fitMaxwellBoltzmannMl(e, o);
    f = {r.ok, r.quality.ks, model, r.beta, 0.0, r.message};
  } else {
    const GammaMlFit r = fitGammaMl(e, o);
    f = {r.ok, r.quality.ks, model, r.shape, r.rate, r.message};
  }
  return f;
}

std::vector<double> drawFrom(const Fitted& f, std::size_t n, Rng& rng) {
  switch (f.model) {
    case ModelKind::BoseEinstein:
      if (std::isinf(f.p2)) return sampleMaxwellBoltzmann(MaxwellBoltzmannEnergy(f.p1), n, rng);
      return sampleBoseEinstein(BoseEinsteinEnergy::fromFugacityLog(f.p1, f.p2), n, rng);
    case ModelKind::MaxwellBoltzmann:
      return sampleMaxwellBoltzmann(MaxwellBoltzmannEnergy(f.p1), n, rng);
    case ModelKind::Gamma:
      return sampleGamma(GammaEnergy(f.p1, f.p2), n, rng);
  }
  return {};
}

}  // namespace

GoodnessOfFitTest bootstrapGoodnessOfFit(std::span<const double> energies, ModelKind model,
                                         const BootstrapOptions& options) {
  checkReplicas("bootstrapGoodnessOfFit", options);
  GoodnessOfFitTest t;
  t.model = model;
  const Fitted obs = fitFor(model, energies);  // validates the input (throws InvalidInput)
  if (!obs.ok) {
    t.message = "the fit to the data failed: " + obs.message;
    return t;
  }
  t.ksObserved = obs.ks;
  std::size_t exceed = 0;
  for (std::size_t b = 0; b < options.replicas; ++b) {
    Rng rng(Rng::deriveSeed(options.seed, b));
    const std::vector<double> sample = drawFrom(obs, energies.size(), rng);
    Fitted rep;
    try {
      rep = fitFor(model, sample);
    } catch (const InvalidInput&) {
      rep.ok = false;  // e.g. a degenerate replica; counted as failed
    }
    if (!rep.ok) {
      ++t.failedReplicas;
      continue;
    }
    t.ksReplicas.push_back(rep.ks);
    if (rep.ks >= t.ksObserved) ++exceed;
  }
  t.replicas = t.ksReplicas.size();
  if (t.replicas == 0) {
    t.message = "every replica fit failed";
    return t;
  }
  t.pValue = static_cast<double>(1 + exceed) / static_cast<double>(1 + t.replicas);
  t.ok = true;
  t.message = std::string("parametric bootstrap of the KS distance under the fitted ") + toString(model) +
              " law, " + std::to_string(t.replicas) + " replicas (" + std::to_string(t.failedReplicas) +
              " failed)";
  return t;
}

LikelihoodRatioTest bootstrapBeVsMb(std::span<const double> energies, const BootstrapOptions& options) {
  checkReplicas("bootstrapBeVsMb", options);
  LikelihoodRatioTest t;
  MlOptions o;
  o.computeKs = false;
  o.computeLimits = false;
  const BoseEinsteinMlFit be = fitBoseEinsteinMl(energies, o);  // validates the input
  const MaxwellBoltzmannMlFit mb = fitMaxwellBoltzmannMl(energies, o);
  if (!be.ok) {
    t.message = "the BE fit to the data failed: " + be.message;
    return t;
  }
  t.statistic = be.lrAgainstMB;
  t.asymptoticPValue = t.statistic > 0.0 ? 0.5 * std::erfc(std::sqrt(0.5 * t.statistic)) : 1.0;
  const MaxwellBoltzmannEnergy null(mb.beta);
  std::size_t exceed = 0;
  for (std::size_t b = 0; b < options.replicas; ++b) {
    Rng rng(Rng::deriveSeed(options.seed, b));
    const std::vector<double> sample = sampleMaxwellBoltzmann(null, energies.size(), rng);
    BoseEinsteinMlFit rep;
    try {
      rep = fitBoseEinsteinMl(sample, o);
    } catch (const InvalidInput&) {
      rep.ok = false;
    }
    if (!rep.ok) {
      ++t.failedReplicas;
      continue;
    }
    t.replicaStatistics.push_back(rep.lrAgainstMB);
    if (rep.lrAgainstMB >= t.statistic) ++exceed;
  }
  t.replicas = t.replicaStatistics.size();
  if (t.replicas == 0) {
    t.message = "every replica fit failed";
    return t;
  }
  t.pValue = static_cast<double>(1 + exceed) / static_cast<double>(1 + t.replicas);
  t.ok = true;
  t.message = "2 dlnL(BE, MB) simulated under the fitted MB law, " + std::to_string(t.replicas) +
              " replicas (" + std::to_string(t.failedReplicas) + " failed)";
  return t;
}

}  // namespace elaston::stats
