#include "pipeline/analysis.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <thread>

#include "elaston/stats/errors.h"
#include "pipeline/parallel/thread_pool.h"
#include "pipeline/statefile/state_file.h"
#include "elaston/text/numbers.h"

namespace elaston::pipeline {

PressureExtras computeExtras(double pressure, std::vector<double> energies, std::vector<double> forces,
                             double kn, int bootstrapReplicas, std::uint64_t seed) {
  PressureExtras x;
  x.pressure = pressure;
  // E = 0 exactly (touching, no load) has zero density under every law: dropped, as the ensemble does.
  for (std::size_t i = 0; i < energies.size(); ++i)
    if (energies[i] > 0) {
      x.energies.push_back(energies[i]);
      if (i < forces.size()) x.forces.push_back(forces[i]);
    }
  if (x.forces.size() != x.energies.size()) {
    x.forces.clear();
    for (double E : x.energies) x.forces.push_back(std::sqrt(2.0 * kn * E));
  }
  try {
    stats::ForceLawOptions fo;
    fo.kn = kn;
    x.forceLaws = stats::compareForceLaws(x.forces, fo);
  } catch (const std::exception& e) {
    x.forceLawMessage = e.what();
  }
  if (bootstrapReplicas > 0 && x.energies.size() >= stats::kMinMlSamples) {
    stats::BootstrapOptions bo;
    bo.replicas = static_cast<std::size_t>(bootstrapReplicas);
    bo.seed = seed;
    try {
      x.bootstrapBe = stats::bootstrapGoodnessOfFit(x.energies, stats::ModelKind::BoseEinstein, bo);
      x.bootstrapMb = stats::bootstrapGoodnessOfFit(x.energies, stats::ModelKind::MaxwellBoltzmann, bo);
    } catch (const std::exception& e) {
      x.bootstrapBe.message = x.bootstrapMb.message = e.what();
    }
  }
  return x;
}

StudyAnalysis analyseStudy(const Experiment& e, const std::vector<SampleRecord>& records,
                           std::vector<PressureExtras> ready) {
  StudyAnalysis a;
  a.kn = e.config.material.kn;
  for (const SampleRecord& r : records) (r.converged ? a.used : a.excluded).push_back(&r);
  if (a.used.empty())
    throw PipelineError("no sample reached static equilibrium (" + std::to_string(records.size()) +
                        " run): nothing to analyse; see summary.csv for each sample's status");
  std::vector<stats::EnsembleSample> samples;
  for (const SampleRecord* r : a.used) {
    stats::EnsembleSample s;
    s.pressure = r->task.pressure;
    s.volume = r->volume;
    s.energies = r->energies;
    s.forces = r->forces;
    s.sampleId = r->task.sampleIndex;
    samples.push_back(std::move(s));
  }
  stats::EnsembleOptions eo;
  eo.kn = a.kn;
  a.ensemble = stats::analyseEnsemble(samples, eo);

  // Per-sample W with the same lattice at the first pressure.
  std::map<int, double> firstVolume;
  const double pFirst = a.ensemble.firstPressure;
  for (const SampleRecord* r : a.used)
    if (std::fabs(r->task.pressure - pFirst) <= 1e-9 * pFirst) firstVolume[r->task.sampleIndex] = r->volume;
  for (const SampleRecord* r : a.used) {
    auto it = firstVolume.find(r->task.sampleIndex);
    a.sampleWork.push_back(it == firstVolume.end() ? std::nan("")
                                                   : r->task.pressure * (it->second - r->volume));
  }

  // The force-law tables and the bootstraps of each pressure are independent: one thread per core, for
  // the pressures the sweep has not done already.
  const std::size_t np = a.ensemble.pressures.size();
  a.extras.resize(np);
  std::vector<std::vector<const SampleRecord*>> groups(np);
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < np; ++i) {
    const double p = a.ensemble.pressures[i].pressure;
    for (const SampleRecord* r : a.used)
      if (std::fabs(r->task.pressure - p) <= 1e-9 * p) groups[i].push_back(r);
    std::vector<std::string> ids;
    for (const SampleRecord* r : groups[i]) ids.push_back(r->task.id);
    auto it =
        std::find_if(ready.begin(), ready.end(), [&](const PressureExtras& x) { return x.sampleIds == ids; });
    if (it != ready.end()) {
      a.extras[i] = std::move(*it);
    } else {
      todo.push_back(i);
    }
  }
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t k = next++; k < todo.size(); k = next++)
      a.extras[todo[k]] = pressureExtras(e, groups[todo[k]]);
  };
  const std::size_t threads = std::min<std::size_t>(todo.size(), static_cast<std::size_t>(availableCores()));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  return a;
}

PressureExtras pressureExtras(const Experiment& e, const std::vector<const SampleRecord*>& samples) {
  if (samples.empty()) throw PipelineError("pressureExtras: no samples");
  std::vector<double> en, fo;
  std::vector<std::string> ids;
  for (const SampleRecord* r : samples) {
    en.insert(en.end(), r->energies.begin(), r->energies.end());
    fo.insert(fo.end(), r->forces.begin(), r->forces.end());
    ids.push_back(r->task.id);
  }
  const SampleTask& t = samples.front()->task;
  PressureExtras x = computeExtras(t.pressure, std::move(en), std::move(fo), e.config.material.kn,
                                   e.outputs.bootstrapReplicas,
                                   e.sweep.seed * 1000003ull + static_cast<std::uint64_t>(t.pressureIndex));
  x.sampleIds = std::move(ids);
  return x;
}

ContactAnalysis analyseContacts(std::vector<double> energies, std::vector<double> forces, double kn,
                                int bootstrapReplicas, std::uint64_t seed) {
  if (!(kn > 0) || !std::isfinite(kn))
    throw PipelineError("--kn = " + text::shortest(kn) + " is out of range: accepted (0, inf)");
  if (energies.empty() && forces.empty()) throw PipelineError("no contacts to analyse");
  if (energies.empty())
    for (double F : forces) energies.push_back(F > 0 ? F * F / (2.0 * kn) : 0.0);
  ContactAnalysis c;
  c.kn = kn;
  stats::EnsembleSample s;
  s.pressure = 1;
  s.volume = 1;
  s.energies = energies;
  s.forces = forces;
  stats::EnsembleOptions eo;
  eo.kn = kn;
  try {
    const std::vector<stats::EnsembleSample> one{s};
    auto ens = stats::analyseEnsemble(one, eo);
    c.fits = ens.pressures.at(0).pooled;
  } catch (const stats::InvalidInput& e) {
    throw PipelineError(std::string("the contacts cannot be analysed: ") + e.what());
  }
  c.extras = computeExtras(0, std::move(energies), std::move(forces), kn, bootstrapReplicas, seed);
  return c;
}

}  // namespace elaston::pipeline
