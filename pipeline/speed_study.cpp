#include "pipeline/speed_study.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <thread>

#include "elaston/stats/model_comparison.h"
#include "pipeline/parallel/thread_pool.h"
#include "pipeline/files.h"
#include "pipeline/sample_run.h"
#include "pipeline/statefile/state_file.h"

namespace elaston::pipeline {

std::vector<SpeedVariant> speedVariants(const Experiment& base) {
  std::vector<SpeedVariant> v;
  const std::string method = relaxationName(base.config.relaxation.method);
  {
    SpeedVariant r{"reference (" + method + ", dtFactor 0.05, tolerances / 100)", "", base, true};
    auto& t = r.experiment.config.tolerances;
    t.unbalancedForce /= 100;
    t.kineticRatio /= 100;
    t.wallStress /= 100;
    r.experiment.config.integration.dtFactor = 0.05;
    r.change = "integration.dtFactor=0.05, tolerances x 1/100";
    v.push_back(r);
  }
  v.push_back(SpeedVariant{"defaults (" + method + ")", "none", base, false});
  for (double f : {0.05, 0.1, 0.15, 0.2, 0.25}) {
    if (f == base.config.integration.dtFactor) continue;
    SpeedVariant s{method + " dtFactor " + brief(f), "integration.dtFactor=" + brief(f), base, false};
    s.experiment.config.integration.dtFactor = f;
    v.push_back(s);
  }
  for (double tol : {1e-2, 3e-3, 3e-4, 1e-4}) {
    if (tol == base.config.tolerances.unbalancedForce) continue;
    SpeedVariant s{method + " unbalanced force < " + brief(tol), "tolerances.unbalancedForce=" + brief(tol),
                   base, false};
    s.experiment.config.tolerances.unbalancedForce = tol;
    v.push_back(s);
  }
  for (Relaxation m :
       {Relaxation::Fire, Relaxation::Fire2, Relaxation::Dashpot, Relaxation::Viscous, Relaxation::Local}) {
    if (m == base.config.relaxation.method) continue;
    SpeedVariant s{std::string("method ") + relaxationName(m),
                   std::string("relaxation.method=") + relaxationName(m), base, false};
    s.experiment.config.relaxation.method = m;
    v.push_back(s);
  }
  return v;
}

std::vector<SpeedRow> runSpeedStudy(const Experiment& base, const SpeedStudyOptions& o) {
  base.validate();
  if (o.samples < 1 || o.samples > 1000)
    throw PipelineError("--samples " + std::to_string(o.samples) + " is out of range: accepted [1, 1000]");
  double p = o.pressure;
  if (p == 0) {
    const auto ps = base.pressures();
    p = std::sqrt(ps.front() * ps.back());
  }
  if (!(p > 0) || !std::isfinite(p))
    throw PipelineError("--pressure " + brief(p) + " is out of range: accepted (0, inf)");
  const auto variants = speedVariants(base);
  struct Job {
    std::size_t variant;
    int sample;
  };
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < variants.size(); ++i)
    for (int k = 0; k < o.samples; ++k) jobs.push_back({i, k});
  std::vector<SampleRecord> records(jobs.size());
  std::mutex m;
  std::size_t next = 0, done = 0;
  auto worker = [&] {
    while (true) {
      std::size_t j;
      {
        std::lock_guard<std::mutex> lock(m);
        if (next >= jobs.size() || (o.cancel && o.cancel->load())) return;
        j = next++;
      }
      const auto& var = variants[jobs[j].variant];
      SampleTask t;
      t.id = "speed_s" + std::to_string(jobs[j].sample);
      t.sampleIndex = jobs[j].sample;
      t.pressure = p;
      t.seed = sampleSeed(base.sweep.seed, jobs[j].sample);
      SampleSession s(var.experiment, t);
      s.relax({}, o.cancel);
      SampleRecord r = s.record();
      std::lock_guard<std::mutex> lock(m);
      records[j] = std::move(r);
      ++done;
      if (o.progress) o.progress(done, jobs.size());
    }
  };
  const int nj = o.jobs > 0 ? o.jobs : availableCores();
  std::vector<std::thread> threads;
  for (int i = 1; i < nj; ++i) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (o.cancel && o.cancel->load()) throw PipelineError("the speed study was interrupted");

  std::vector<SpeedRow> rows;
  for (std::size_t i = 0; i < variants.size(); ++i) {
    SpeedRow row;
    row.variant = variants[i];
    std::vector<double> en, fo, latticeBeta;
    double phi = 0, z = 0, steps = 0;
    for (std::size_t j = 0; j < jobs.size(); ++j) {
      if (jobs[j].variant != i) continue;
      const auto& r = records[j];
      ++row.samples;
      row.wallSeconds += r.wallSeconds;
      steps += static_cast<double>(r.steps);
      if (!r.converged) continue;
      ++row.converged;
      {
        std::vector<double> mine;
        for (double E : r.energies)
          if (E > 0) mine.push_back(E);
        if (mine.size() >= stats::kMinMlSamples) {
          stats::MlOptions lo;
          lo.computeKs = false;
          lo.computeLimits = false;
          const auto fit = stats::fitBoseEinsteinMl(mine, lo);
          if (fit.ok) latticeBeta.push_back(fit.beta);
        }
      }
      phi += r.packingFraction;
      z += r.coordination;
      for (std::size_t c = 0; c < r.energies.size(); ++c)
        if (r.energies[c] > 0) en.push_back(r.energies[c]), fo.push_back(r.forces[c]);
    }
    row.steps = steps / static_cast<double>(std::max<std::size_t>(1, row.samples));
    row.contacts = en.size();
    const double nan = std::nan("");
    row.beta = row.betaError = row.mu = row.muError = row.meanEnergy = nan;
    row.stdOverMeanForce = row.packingFraction = row.coordination = nan;
    row.betaLatticeSem = nan;
    if (latticeBeta.size() >= 2) {
      double mb = 0, v = 0;
      for (double b : latticeBeta) mb += b;
      mb /= static_cast<double>(latticeBeta.size());
      for (double b : latticeBeta) v += (b - mb) * (b - mb);
      v /= static_cast<double>(latticeBeta.size() - 1);
      row.betaLatticeSem = std::sqrt(v / static_cast<double>(latticeBeta.size()));
    }
    if (row.converged > 0) {
      row.packingFraction = phi / static_cast<double>(row.converged);
      row.coordination = z / static_cast<double>(row.converged);
    }
    if (en.size() >= stats::kMinMlSamples) {
      stats::MlOptions mo;
      mo.computeKs = false;
      const auto be = stats::fitBoseEinsteinMl(en, mo);
      row.beta = be.beta, row.betaError = be.betaError, row.mu = be.mu, row.muError = be.muError;
      row.muAtBoundary = be.atBoundary;
      double se = 0, sf = 0, sf2 = 0;
      for (std::size_t c = 0; c < en.size(); ++c) se += en[c], sf += fo[c], sf2 += fo[c] * fo[c];
      const double n = static_cast<double>(en.size());
      row.meanEnergy = se / n;
      const double mf = sf / n;
      row.stdOverMeanForce = std::sqrt(std::max(0.0, sf2 / n - mf * mf)) / mf;
    }
    rows.push_back(row);
  }
  const SpeedRow& ref = rows.front();
  if (ref.converged == 0)
    throw PipelineError("the reference runs did not reach static equilibrium (raise tolerances.maxSteps)");
  for (auto& r : rows) {
    r.dBeta = (r.beta - ref.beta) / ref.beta;
    r.dMeanEnergy = (r.meanEnergy - ref.meanEnergy) / ref.meanEnergy;
    r.dBetaSigma = (r.beta - ref.beta) / ref.betaError;
    r.dBetaLattice = (r.beta - ref.beta) /
                     std::sqrt(ref.betaLatticeSem * ref.betaLatticeSem + r.betaLatticeSem * r.betaLatticeSem);
  }
  return rows;
}

std::string speedErrorCsv(const std::vector<SpeedRow>& rows, double pressure) {
  std::string s =
      "# speed against error at p = " + exact(pressure) +
      "; d_* relative to the reference row; d_beta_sigma in units of the reference's standard error "
      "(pooled contacts), d_beta_lattice in units of the spread between lattices (sem of per-lattice fits of "
      "both rows: the scale that counts, since one lattice relaxed along two paths ends in two packings)\n"
      "variant,change,samples,converged,contacts,steps_per_sample,wall_seconds,beta,beta_err,mu,mu_err,"
      "mu_at_boundary,mean_energy,d_beta,d_beta_sigma,beta_lattice_sem,d_beta_lattice,d_mean_energy,std_over_"
      "mean_force,packing_fraction,"
      "coordination\n";
  for (const auto& r : rows)
    s += csvCell(r.variant.name) + "," + csvCell(r.variant.change) + "," + std::to_string(r.samples) + "," +
         std::to_string(r.converged) + "," + std::to_string(r.contacts) + "," + brief(r.steps) + "," +
         brief(r.wallSeconds) + "," + brief(r.beta) + "," + brief(r.betaError) + "," + brief(r.mu) + "," +
         brief(r.muError) + "," + (r.muAtBoundary ? "1" : "0") + "," + brief(r.meanEnergy) + "," +
         brief(r.dBeta) + "," + brief(r.dBetaSigma) + "," + brief(r.dMeanEnergy) + "," +
         brief(r.stdOverMeanForce) + "," + brief(r.packingFraction) + "," + brief(r.coordination) + "\n";
  return s;
}

}  // namespace elaston::pipeline
