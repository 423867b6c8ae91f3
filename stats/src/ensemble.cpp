// Ensemble analysis across samples and pressures (ensemble.h).
#include "elaston/stats/ensemble.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "elaston/stats/errors.h"
#include "elaston/stats/sampling.h"
#include "validate.h"

namespace elaston::stats {
namespace {

void validate(std::span<const EnsembleSample> samples, const EnsembleOptions& o) {
  constexpr const char* where = "analyseEnsemble";
  if (samples.empty()) detail::fail(where, "no samples given");
  if (o.letterFits) detail::requirePositive(where, "options.kn (needed when letterFits is on)", o.kn);
  if (!(o.pressureTolerance >= 0.0 && o.pressureTolerance < 0.5))
    detail::fail(
        where, "pressureTolerance = " + detail::fmt(o.pressureTolerance) + " is invalid; accepted: [0, 0.5)");
  for (std::size_t s = 0; s < samples.size(); ++s) {
    const EnsembleSample& x = samples[s];
    const std::string tag = "samples[" + std::to_string(s) + "]";
    detail::requirePositive(where, tag + ".pressure", x.pressure);
    detail::requirePositive(where, tag + ".volume", x.volume);
    for (std::size_t i = 0; i < x.energies.size(); ++i)
      if (!(std::isfinite(x.energies[i]) && x.energies[i] >= 0.0))
        detail::fail(where, tag + ".energies[" + std::to_string(i) + "] = " + detail::fmt(x.energies[i]) +
                                " is invalid; accepted: finite and >= 0");
    for (std::size_t i = 0; i < x.forces.size(); ++i)
      if (!(std::isfinite(x.forces[i]) && x.forces[i] >= 0.0))
        detail::fail(where, tag + ".forces[" + std::to_string(i) + "] = " + detail::fmt(x.forces[i]) +
                                " is invalid; accepted: finite and >= 0");
  }
}

// Fits one set of contacts (a sample, or a pressure's pool).
SampleAnalysis analyse(std::vector<double> energies, std::vector<double> forces, const EnsembleOptions& o) {
  SampleAnalysis a;
  const std::size_t before = energies.size();
  energies.erase(std::remove(energies.begin(), energies.end(), 0.0), energies.end());
  a.droppedZeroEnergies = before - energies.size();
  a.contacts = energies.size();
  if (!energies.empty())
    a.meanEnergy =
        std::accumulate(energies.begin(), energies.end(), 0.0) / static_cast<double>(energies.size());
  try {
    a.ml = compareModels(energies, o.ml);
    a.ok = a.ml.boseEinstein.ok;
    a.message = a.ml.summary;
  } catch (const InvalidInput& e) {
    a.ok = false;
    a.message = std::string("not fitted: ") + e.what();
  }
  if (o.letterFits) {
    try {
      if (forces.empty()) forces = forcesFromEnergies(energies, o.kn);
      const Histogram hf = Histogram::fromData(forces, o.histogram);
      const Histogram he = Histogram::fromData(energies, o.histogram);
      a.letterBe = fitLetterProcedure(hf, he, ModelKind::BoseEinstein, o.kn, o.histogramFit);
      a.letterMb = fitLetterProcedure(hf, he, ModelKind::MaxwellBoltzmann, o.kn, o.histogramFit);
      HistogramFitOptions flat = o.histogramFit;
      flat.weights = HistogramWeights::Unweighted;
      a.letterBeUnweighted = fitLetterProcedure(hf, he, ModelKind::BoseEinstein, o.kn, flat);
      a.letterMbUnweighted = fitLetterProcedure(hf, he, ModelKind::MaxwellBoltzmann, o.kn, flat);
    } catch (const InvalidInput& e) {
      a.letterMessage = std::string("letter's fits not run: ") + e.what();
    }
  }
  return a;
}

}  // namespace

Spread spreadOf(std::span<const double> values) {
  Spread s;
  double sum = 0.0;
  for (double v : values)
    if (std::isfinite(v)) {
      sum += v;
      ++s.n;
    }
  if (s.n == 0) return s;
  s.mean = sum / static_cast<double>(s.n);
  if (s.n < 2) return s;
  double ss = 0.0;
  for (double v : values)
    if (std::isfinite(v)) ss += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(ss / static_cast<double>(s.n - 1));
  s.sem = s.std / std::sqrt(static_cast<double>(s.n));
  return s;
}

EnsembleAnalysis analyseEnsemble(std::span<const EnsembleSample> samples, const EnsembleOptions& options) {
  validate(samples, options);
  // Group by pressure (ascending), within the relative tolerance.
  std::vector<std::size_t> order(samples.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return samples[a].pressure < samples[b].pressure; });
  EnsembleAnalysis out;
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t idx : order) {
    const double p = samples[idx].pressure;
    if (groups.empty() ||
        std::fabs(p - samples[groups.back().front()].pressure) > options.pressureTolerance * p)
      groups.emplace_back();
    groups.back().push_back(idx);
  }
  std::vector<double> sampleX, sampleY;
  for (const auto& g : groups) {
    PressureAnalysis pa;
    pa.samples = g.size();
    double vsum = 0.0, psum = 0.0;
    std::vector<double> poolE, poolF;
    bool allForces = true;
    std::vector<double> betas, mus, means, betasMB, products;
    for (std::size_t idx : g) {
      const EnsembleSample& s = samples[idx];
      psum += s.pressure;
      vsum += s.volume;
      poolE.insert(poolE.end(), s.energies.begin(), s.energies.end());
      allForces = allForces && !s.forces.empty();
      poolF.insert(poolF.end(), s.forces.begin(), s.forces.end());
      SampleAnalysis a = analyse(s.energies, s.forces, options);
      a.index = idx;
      a.sampleId = s.sampleId;
      a.pressure = s.pressure;
      a.volume = s.volume;
      if (a.ok) {
        const BoseEinsteinMlFit& be = a.ml.boseEinstein;
        betas.push_back(be.beta);
        mus.push_back(be.mu);
        means.push_back(a.meanEnergy);
        betasMB.push_back(a.ml.maxwellBoltzmann.beta);
        products.push_back(a.meanEnergy * be.beta);
        pa.samplesMuAtBoundary += be.atBoundary ? 1 : 0;
        pa.samplesDegenerateToMB += be.degenerateToMB ? 1 : 0;
        sampleX.push_back(1.0 / be.beta);
        sampleY.push_back(a.meanEnergy);
      }
      pa.perSample.push_back(std::move(a));
    }
    pa.pressure = psum / static_cast<double>(g.size());
    pa.meanVolume = vsum / static_cast<double>(g.size());
    pa.beta = spreadOf(betas);
    pa.mu = spreadOf(mus);
    pa.meanEnergy = spreadOf(means);
    pa.betaMaxwellBoltzmann = spreadOf(betasMB);
    pa.energyTimesBeta = spreadOf(products);
    if (!allForces) poolF.clear();  // derive all pooled forces from energies rather than mixing sources
    pa.pooled = analyse(std::move(poolE), std::move(poolF), options);
    pa.pooled.pressure = pa.pressure;
    pa.pooled.volume = pa.meanVolume;
    if (pa.pooled.ok) pa.pooledEnergyTimesBeta = pa.pooled.meanEnergy * pa.pooled.ml.boseEinstein.beta;
    out.pressures.push_back(std::move(pa));
  }
  out.firstPressure = out.pressures.front().pressure;
  const double v0 = out.pressures.front().meanVolume;
  std::vector<double> px, py, lx, ly;
  for (PressureAnalysis& pa : out.pressures) {
    pa.work = pa.pressure * (v0 - pa.meanVolume);
    out.work.push_back(pa.work);
    const bool ok = pa.pooled.ok;
    out.beta.push_back(ok ? pa.pooled.ml.boseEinstein.beta : std::numeric_limits<double>::quiet_NaN());
    out.betaError.push_back(ok ? pa.pooled.ml.boseEinstein.betaError
                               : std::numeric_limits<double>::quiet_NaN());
    if (ok) {
      px.push_back(1.0 / pa.pooled.ml.boseEinstein.beta);
      py.push_back(pa.pooled.meanEnergy);
      if (pa.pooled.meanEnergy > 0.0) {
        lx.push_back(std::log(px.back()));
        ly.push_back(std::log(py.back()));
      }
    }
  }
  auto regress = [](const std::vector<double>& x, const std::vector<double>& y, const char* what) {
    LinearRegression r;
    bool distinct = false;
    for (double v : x) distinct = distinct || v != x.front();
    if (x.size() < 2 || !distinct) {
      r.message = std::string(what) + ": " + std::to_string(x.size()) +
                  " usable points with distinct 1/beta; a line needs at least 2";
      return r;
    }
    return fitLine(x, y);
  };
  out.meanEnergyVsInverseBeta = regress(px, py, "per pressure");
  out.meanEnergyVsInverseBetaSamples = regress(sampleX, sampleY, "per sample");
  out.logMeanEnergyVsLogInverseBeta = regress(lx, ly, "per pressure, logarithms");
  out.message = std::to_string(samples.size()) + " samples at " + std::to_string(out.pressures.size()) +
                " pressures; first pressure " + detail::fmt(out.firstPressure);
  return out;
}

}  // namespace elaston::stats
