#include "pipeline/sample_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "pipeline/files.h"
#include "pipeline/statefile/state_file.h"

namespace elaston::pipeline {
namespace {
// splitmix64: a well-mixed, platform-independent hash of (seed, k).
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

}  // namespace

const char* statusToken(RunStatus s) {
  switch (s) {
    case RunStatus::Running:
      return "running";
    case RunStatus::Converged:
      return "converged";
    case RunStatus::StepLimit:
      return "step_limit";
    case RunStatus::BlewUp:
      return "blew_up";
    case RunStatus::Cancelled:
      return "cancelled";
  }
  return "unknown";
}

std::uint64_t sampleSeed(std::uint64_t baseSeed, int sampleIndex) {
  return mix(mix(baseSeed) ^ static_cast<std::uint64_t>(sampleIndex + 1));
}

std::vector<SampleTask> planSweep(const Experiment& e) {
  std::vector<SampleTask> tasks;
  const auto ps = e.pressures();
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (int k = 0; k < e.sweep.samples; ++k) {
      char id[64];
      std::snprintf(id, sizeof id, "p%02zu_s%02d", i, k);
      tasks.push_back(SampleTask{id, static_cast<int>(i), k, ps[i], sampleSeed(e.sweep.seed, k)});
    }
  return tasks;
}

SimulationConfig taskConfig(const Experiment& e, double pressure) {
  SimulationConfig c = e.config;
  for (std::size_t a = 0; a < 3; ++a) c.walls.stress[a] = pressure * e.stressRatio[a];
  return c;
}

void contactStatistics(const std::vector<Elaston>& elastons, std::vector<double>& energies,
                       std::vector<double>& forces) {
  energies.clear();
  forces.clear();
  for (const Elaston& c : elastons) {
    if (c.a < 0 || c.b < 0) continue;
    energies.push_back(c.energy);
    forces.push_back(c.normalForce > 0 ? c.normalForce : 0.0);
  }
}

double wallDistance(const Snapshot& snapshot, const Elaston& c) {
  if (c.a < 0 || c.b < 0) return 0.0;
  const auto a = static_cast<std::size_t>(c.a);
  const Vec3 at = snapshot.positions[a] - c.normal * (snapshot.radii[a] - 0.5 * c.overlap);
  const Box& box = snapshot.observables.box;
  double d = INFINITY;
  for (int k = 0; k < 3; ++k) d = std::min({d, at[k] - box.lo[k], box.hi[k] - at[k]});
  return d;
}

std::int64_t bulkContactStatistics(const Snapshot& snapshot, double layer, std::vector<double>& energies,
                                   std::vector<double>& forces) {
  energies.clear();
  forces.clear();
  std::int64_t left = 0;
  for (const Elaston& c : snapshot.elastons) {
    if (c.a < 0 || c.b < 0) continue;
    if (layer > 0 && wallDistance(snapshot, c) < layer) {
      ++left;
      continue;
    }
    energies.push_back(c.energy);
    forces.push_back(c.normalForce > 0 ? c.normalForce : 0.0);
  }
  return left;
}

std::string elastonsCsv(const Snapshot& snapshot, const std::string& when) {
  std::string s;
  s.reserve(snapshot.elastons.size() * 220 + 512);
  s += "# Elaston Workbench " ELASTON_VERSION ": every contact " + when +
       ". id < 0 is a wall (-1..-6 = x-,x+,y-,y+,z-,z+).\n"
       "# force = normal force (repulsive > 0), energy = 1/2 kn overlap^2 (+ 1/2 kt |xi|^2), normal from id2 "
       "to id1, branch from id2's centre (or the wall contact point) to id1's centre, wall_distance from the "
       "contact point to the nearest wall (0 for a wall contact).\n";
  s += "id1,id2,overlap,force,tangential_force,energy,normal_x,normal_y,normal_z,branch_x,branch_y,branch_z,"
       "wall_distance\n";
  for (const Elaston& c : snapshot.elastons) {
    s += std::to_string(c.a) + "," + std::to_string(c.b) + "," + exact(c.overlap) + "," +
         exact(c.normalForce) + "," + exact(c.tangentialForce) + "," + exact(c.energy) + "," +
         exact(c.normal.x) + "," + exact(c.normal.y) + "," + exact(c.normal.z) + "," + exact(c.branch.x) +
         "," + exact(c.branch.y) + "," + exact(c.branch.z) + "," + exact(wallDistance(snapshot, c)) + "\n";
  }
  return s;
}

SampleSession::SampleSession(const Experiment& e, const SampleTask& task) : exp_(e), task_(task) {
  SampleSpec spec = e.sample;
  spec.seed = task.seed;
  const Sample sample = buildHcpSample(spec);
  sim_ = std::make_unique<Simulation>(sample, taskConfig(e, task.pressure), task.seed);
  initialVolume_ = sample.box.volume();
}

SampleSession::SampleSession(const Experiment& e, const SampleTask& task, std::unique_ptr<Simulation> sim)
    : exp_(e), task_(task), sim_(std::move(sim)) {
  initialVolume_ = sim_->state().initialBox.volume();
}

RunResult SampleSession::relax(const std::function<bool(const Observables&)>& progress,
                               const std::atomic<bool>* cancel) {
  auto keepGoing = [&](const Observables& o) {
    if (cancel && cancel->load(std::memory_order_relaxed)) return false;
    return progress ? progress(o) : true;
  };
  // A continued state that already meets the criteria is at static equilibrium: stepping it on would
  // only let a marginal packing creep (and change its statistics) for nothing.
  if (sim_->state().step > 0) {
    const Observables o = sim_->observables();
    if (sim_->atEquilibrium(o)) {
      last_ = RunResult{};
      last_.status = RunStatus::Converged;
      last_.final = o;
      return last_;
    }
  }
  last_ = sim_->relax(keepGoing);
  seconds_ += last_.wallSeconds;
  return last_;
}

SampleRecord SampleSession::record() const {
  SampleRecord r;
  r.task = task_;
  r.status = statusToken(last_.status);
  r.converged = last_.status == RunStatus::Converged;
  r.message = last_.message;
  const Observables o = sim_->observables();
  r.spheres = o.spheres;
  r.contacts = o.contacts;
  r.wallContacts = o.wallContacts;
  r.rattlers = o.rattlers;
  r.steps = sim_->state().step;  // from the lattice: a continued sample counts the steps before too
  r.wallSeconds = seconds_;
  r.threads = sim_->executorThreads();
  r.unbalancedForce = o.unbalancedForce;
  r.stressError = o.wallStressError;
  r.kineticRatio = o.kineticRatio;
  r.volume = o.volume;
  r.initialVolume = initialVolume_;
  r.packingFraction = o.packingFraction;
  r.coordination = o.coordination;
  r.coordinationNonRattler = o.coordinationNonRattler;
  r.excessCoordination = o.excessCoordination;
  r.wallWork = o.energy.wallWork;
  r.elasticEnergy = o.energy.elastic();
  r.stateHash = sim_->stateHash();
  r.wallLayerContacts = bulkContactStatistics(
      *sim_->snapshot(), exp_.statistics.wallLayer * exp_.sample.diameter, r.energies, r.forces);
  double se = 0, sf = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < r.energies.size(); ++i)
    if (r.energies[i] > 0) se += r.energies[i], sf += r.forces[i], ++n;
  r.meanEnergy = n ? se / static_cast<double>(n) : 0.0;
  r.meanForce = n ? sf / static_cast<double>(n) : 0.0;
  return r;
}

}  // namespace elaston::pipeline
