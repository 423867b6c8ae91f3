#include "window/live_types.h"

#include <chrono>
#include <exception>

namespace elaston::window {

SessionSetup presetSetup(const std::string& presetName) {
  SessionSetup s;
  s.experiment = pipeline::preset(presetName);
  s.task = pipeline::planSweep(s.experiment).at(0);
  return s;
}

pipeline::SampleTask liveTask(const pipeline::Experiment& e, double pressure) {
  for (const auto& t : pipeline::planSweep(e))
    if (t.sampleIndex == 0 && t.pressure == pressure) return t;
  pipeline::SampleTask t;
  t.id = "live_s00";
  t.pressureIndex = -1;
  t.sampleIndex = 0;
  t.pressure = pressure;
  t.seed = pipeline::sampleSeed(e.sweep.seed, 0);
  return t;
}

LiveFits computeLiveFits(const Snapshot& snapshot, double kn, std::uint64_t generation) {
  const auto start = std::chrono::steady_clock::now();
  LiveFits f;
  f.generation = generation;
  f.step = snapshot.observables.step;
  f.kn = kn;
  std::vector<double> energies, forces, e, F;
  pipeline::contactStatistics(snapshot.elastons, energies, forces);
  e.reserve(energies.size());
  F.reserve(forces.size());
  for (std::size_t i = 0; i < energies.size(); ++i) {
    if (energies[i] > 0) e.push_back(energies[i]);
    if (forces[i] > 0) F.push_back(forces[i]);
  }
  f.contacts = e.size();
  auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  if (e.size() < stats::kMinMlSamples || F.size() < stats::kMinMlSamples) {
    f.message = std::to_string(e.size()) + " loaded sphere-sphere contacts: at least " +
                std::to_string(stats::kMinMlSamples) + " are needed for the fits";
    f.seconds = seconds();
    return f;
  }
  std::string problems;
  auto note = [&](const std::string& what, const std::exception& ex) {
    problems += (problems.empty() ? "" : "; ") + what + ": " + ex.what();
  };
  try {
    f.energyLinear = stats::Histogram::fromData(e);
    stats::HistogramOptions lg;
    lg.scale = stats::BinScale::Logarithmic;
    f.energyLog = stats::Histogram::fromData(e, lg);
    f.forceLinear = stats::Histogram::fromData(F);
    f.forceLog = stats::Histogram::fromData(F, lg);
  } catch (const std::exception& ex) {
    note("histograms", ex);
  }
  try {
    f.energyModels = stats::compareModels(e);
    f.ok = true;
  } catch (const std::exception& ex) {
    note("energy laws", ex);
  }
  if (f.energyLinear) {
    try {
      f.energyBeHist = stats::fitHistogram(*f.energyLinear, stats::ModelKind::BoseEinstein);
      f.energyMbHist = stats::fitHistogram(*f.energyLinear, stats::ModelKind::MaxwellBoltzmann);
    } catch (const std::exception& ex) {
      note("energy histogram fits", ex);
    }
  }
  if (f.forceLinear) {
    try {
      stats::HistogramFitOptions o;
      o.variable = stats::FitVariable::Force;
      o.kn = kn;
      f.forceBeHist = stats::fitHistogram(*f.forceLinear, stats::ModelKind::BoseEinstein, o);
      f.forceMbHist = stats::fitHistogram(*f.forceLinear, stats::ModelKind::MaxwellBoltzmann, o);
    } catch (const std::exception& ex) {
      note("force histogram fits", ex);
    }
  }
  try {
    stats::ForceLawOptions o;
    o.kn = kn;
    f.forceLaws = stats::compareForceLaws(forces, o);
    f.forceLawsOk = f.forceLaws.ok;
    if (!f.forceLawsOk) f.forceLawMessage = "no force law could be fitted";
  } catch (const std::exception& ex) {
    f.forceLawMessage = ex.what();
  }
  f.message = problems;
  f.seconds = seconds();
  return f;
}

}  // namespace elaston::window
