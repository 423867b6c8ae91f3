#include "pipeline/analysis.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <thread>

#include "elaston/stats/errors.h"
#include "elaston/text/numbers.h"
#include "pipeline/parallel/thread_pool.h"
#include "pipeline/statefile/state_file.h"

namespace elaston::pipeline {

namespace {

// The stiffness the statistics' force fits take. stats::ForceLaw, the letter's force-histogram fits
// (HistogramFitOptions::kn) and the force-law table's beta and mu (ForceLawOptions::kn) map a force to an
// energy as the linear law does, E = F^2 / (2 Kn). For another law they would need the relation itself
// (P_F(F) = P_E(E(F)) dE/dF): until they take it, the letter's fits are not run for such a law and the
// table gives the laws in f = F / <F> only (NaN: no stiffness).
double statsKn(const EnergyForceRelation& r) {
  return r.kind == ContactLawKind::Linear ? r.stiffness : std::nan("");
}

void checkRelation(const EnergyForceRelation& r) {
  if (!(r.stiffness > 0) || !std::isfinite(r.stiffness))
    throw PipelineError("the contact stiffness " + text::shortest(r.stiffness) +
                        " is out of range: accepted (0, inf)");
}

stats::EnsembleOptions ensembleOptions(const EnergyForceRelation& r) {
  stats::EnsembleOptions eo;
  eo.kn = statsKn(r);
  eo.letterFits = r.kind == ContactLawKind::Linear;
  return eo;
}

void binContacts(const StatisticsContacts& c, ContactHistograms& h) {
  auto note = [&](const std::string& what, const std::exception& ex) {
    h.message += (h.message.empty() ? "" : "; ") + what + ": " + ex.what();
  };
  try {
    stats::HistogramOptions lg;
    lg.scale = stats::BinScale::Logarithmic;
    h.energyLinear = stats::Histogram::fromData(c.energies);
    h.energyLog = stats::Histogram::fromData(c.energies, lg);
    h.forceLinear = stats::Histogram::fromData(c.forces);
    h.forceLog = stats::Histogram::fromData(c.forces, lg);
  } catch (const std::exception& ex) {
    note("histograms", ex);
  }
  if (!h.energyLinear) return;
  try {
    h.energyBe = stats::fitHistogram(*h.energyLinear, stats::ModelKind::BoseEinstein);
    h.energyMb = stats::fitHistogram(*h.energyLinear, stats::ModelKind::MaxwellBoltzmann);
  } catch (const std::exception& ex) {
    note("energy histogram fits", ex);
  }
}

}  // namespace

EnergyForceRelation experimentRelation(const Experiment& e) {
  // What Simulation::energyForceRelation() gives for a run of this material (the law's stiffness is Kn).
  return EnergyForceRelation{e.config.material.law, e.config.material.kn};
}

std::uint64_t pressureSeed(std::uint64_t sweepSeed, int pressureIndex) {
  return sweepSeed * 1000003ull + static_cast<std::uint64_t>(pressureIndex);
}

StatisticsContacts statisticsContacts(const std::vector<double>& energies, const std::vector<double>& forces,
                                      const EnergyForceRelation& relation) {
  if (!forces.empty() && forces.size() != energies.size())
    throw PipelineError("the contacts have " + std::to_string(energies.size()) + " energies but " +
                        std::to_string(forces.size()) + " forces: accepted one force per energy, or none");
  StatisticsContacts c;
  c.energies.reserve(energies.size());
  c.forces.reserve(energies.size());
  for (std::size_t i = 0; i < energies.size(); ++i) {
    if (energies[i] > 0) {
      c.energies.push_back(energies[i]);
      c.forces.push_back(forces.empty() ? relation.forceFromEnergy(energies[i]) : forces[i]);
    } else if (energies[i] == 0) {
      ++c.droppedZeroEnergies;
    } else {
      // A negative or NaN energy is kept for the statistics to refuse, naming it.
      c.energies.push_back(energies[i]);
      c.forces.push_back(forces.empty() ? 0.0 : forces[i]);
    }
  }
  return c;
}

StatisticsContacts snapshotContacts(const Snapshot& snapshot, double wallLayer,
                                    const EnergyForceRelation& relation) {
  std::vector<double> energies, forces;
  bulkContactStatistics(snapshot, wallLayer, energies, forces);
  return statisticsContacts(energies, forces, relation);
}

PressureExtras computeExtras(double pressure, const StatisticsContacts& contacts,
                             const ContactAnalysisOptions& options) {
  PressureExtras x;
  x.pressure = pressure;
  x.energies = contacts.energies;
  x.forces = contacts.forces;
  try {
    stats::ForceLawOptions fo;
    fo.kn = statsKn(options.relation);
    x.forceLaws = stats::compareForceLaws(x.forces, fo);
  } catch (const std::exception& e) {
    x.forceLawMessage = e.what();
  }
  if (options.bootstrapReplicas > 0 && x.energies.size() >= stats::kMinMlSamples) {
    stats::BootstrapOptions bo;
    bo.replicas = static_cast<std::size_t>(options.bootstrapReplicas);
    bo.seed = options.seed;
    try {
      x.bootstrapBe = stats::bootstrapGoodnessOfFit(x.energies, stats::ModelKind::BoseEinstein, bo);
      x.bootstrapMb = stats::bootstrapGoodnessOfFit(x.energies, stats::ModelKind::MaxwellBoltzmann, bo);
    } catch (const std::exception& e) {
      x.bootstrapBe.message = x.bootstrapMb.message = e.what();
    }
  }
  return x;
}

ContactAnalysis analyseContacts(const StatisticsContacts& contacts, const ContactAnalysisOptions& options) {
  checkRelation(options.relation);
  if (contacts.energies.empty() && contacts.droppedZeroEnergies == 0)
    throw PipelineError("no contacts to analyse");
  ContactAnalysis c;
  c.relation = options.relation;
  c.kn = options.relation.stiffness;
  stats::EnsembleSample s;
  s.pressure = 1;
  s.volume = 1;
  s.energies = contacts.energies;
  s.forces = contacts.forces;
  try {
    const std::vector<stats::EnsembleSample> one{std::move(s)};
    auto ens = stats::analyseEnsemble(one, ensembleOptions(options.relation));
    c.fits = std::move(ens.pressures.at(0).pooled);
  } catch (const stats::InvalidInput& e) {
    throw PipelineError(std::string("the contacts cannot be analysed: ") + e.what());
  }
  c.fits.droppedZeroEnergies = contacts.droppedZeroEnergies;
  c.extras = computeExtras(0, contacts, options);
  if (options.histograms) binContacts(contacts, c.histograms);
  return c;
}

ContactAnalysis analyseContacts(std::vector<double> energies, std::vector<double> forces, double kn,
                                int bootstrapReplicas, std::uint64_t seed) {
  if (!(kn > 0) || !std::isfinite(kn))
    throw PipelineError("--kn = " + text::shortest(kn) + " is out of range: accepted (0, inf)");
  if (energies.empty() && forces.empty()) throw PipelineError("no contacts to analyse");
  ContactAnalysisOptions o;
  o.relation = linearRelation(kn);
  o.bootstrapReplicas = bootstrapReplicas;
  o.seed = seed;
  if (energies.empty())
    for (double F : forces) energies.push_back(F > 0 ? o.relation.energyFromForce(F) : 0.0);
  return analyseContacts(statisticsContacts(energies, forces, o.relation), o);
}

StudyAnalysis analyseStudy(const Experiment& e, const std::vector<SampleRecord>& records,
                           std::vector<PressureExtras> ready) {
  StudyAnalysis a;
  a.relation = experimentRelation(e);
  a.kn = a.relation.stiffness;
  for (const SampleRecord& r : records) (r.converged ? a.used : a.excluded).push_back(&r);
  if (a.used.empty())
    throw PipelineError("no sample reached static equilibrium (" + std::to_string(records.size()) +
                        " run): nothing to analyse; see summary.csv for each sample's status");
  // Each sample's contacts as every other analysis takes them (statisticsContacts); the contacts at
  // E = 0 left out are counted back into the per-sample and pooled fits.
  std::vector<stats::EnsembleSample> samples;
  std::vector<std::size_t> dropped;
  for (const SampleRecord* r : a.used) {
    StatisticsContacts c = statisticsContacts(r->energies, r->forces, a.relation);
    stats::EnsembleSample s;
    s.pressure = r->task.pressure;
    s.volume = r->volume;
    s.energies = std::move(c.energies);
    s.forces = std::move(c.forces);
    s.sampleId = r->task.sampleIndex;
    samples.push_back(std::move(s));
    dropped.push_back(c.droppedZeroEnergies);
  }
  a.ensemble = stats::analyseEnsemble(samples, ensembleOptions(a.relation));
  for (auto& p : a.ensemble.pressures)
    for (auto& s : p.perSample) {
      s.droppedZeroEnergies += dropped.at(s.index);
      p.pooled.droppedZeroEnergies += dropped.at(s.index);
    }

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
  const SampleTask& t = samples.front()->task;
  ContactAnalysisOptions o;
  o.relation = experimentRelation(e);
  o.bootstrapReplicas = e.outputs.bootstrapReplicas;
  o.seed = pressureSeed(e.sweep.seed, t.pressureIndex);
  // Pooled in task order, each sample's contacts taken as analyseStudy's ensemble takes them.
  StatisticsContacts pool;
  std::vector<std::string> ids;
  for (const SampleRecord* r : samples) {
    const StatisticsContacts c = statisticsContacts(r->energies, r->forces, o.relation);
    pool.energies.insert(pool.energies.end(), c.energies.begin(), c.energies.end());
    pool.forces.insert(pool.forces.end(), c.forces.begin(), c.forces.end());
    pool.droppedZeroEnergies += c.droppedZeroEnergies;
    ids.push_back(r->task.id);
  }
  PressureExtras x = computeExtras(t.pressure, pool, o);
  x.sampleIds = std::move(ids);
  return x;
}

}  // namespace elaston::pipeline
