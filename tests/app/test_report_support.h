// What the report tests share: a study built from contacts drawn at a BE law's quantiles, the report of
// it, a section of the HTML, and the `elaston` binary run with arguments.
#pragma once

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "app_test_support.h"
#include "elaston/stats/distributions.h"
#include "elaston/text/numbers.h"
#include "pipeline/analysis.h"
#include "pipeline/report.h"

namespace elaston::testing::report {
using namespace elaston::pipeline;
using elaston::testing::TempDir;

inline constexpr double kKn = 1e4;

/// n energies at the quantiles of a BE law (an LCG's uniforms: reproducible everywhere).
inline std::vector<double> beEnergies(double beta, double mu, std::size_t n, std::uint64_t seed) {
  const stats::BoseEinsteinEnergy law(beta, mu);
  std::vector<double> e;
  for (std::size_t i = 0; i < n; ++i) {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    e.push_back(law.quantile((static_cast<double>(seed >> 11) + 0.5) / 9007199254740992.0));
  }
  return e;
}

/// A converged sample of the given contacts (frictionless: F = sqrt(2 Kn E)).
inline SampleRecord sample(int pressureIndex, int sampleIndex, double pressure,
                           std::vector<double> energies) {
  SampleRecord r;
  r.task.id = "p0" + std::to_string(pressureIndex) + "_s0" + std::to_string(sampleIndex);
  r.task.pressureIndex = pressureIndex;
  r.task.sampleIndex = sampleIndex;
  r.task.pressure = pressure;
  r.status = "converged";
  r.converged = true;
  r.volume = 200.0 - 5.0 * pressureIndex - 0.1 * sampleIndex;
  r.spheres = 100;
  r.contacts = static_cast<std::int64_t>(energies.size());
  for (double E : energies) r.forces.push_back(std::sqrt(2.0 * kKn * E));
  r.energies = std::move(energies);
  return r;
}

inline Experiment experiment(int bootstrapReplicas = 0) {
  Experiment e = preset("quick");
  e.config.material.kn = kKn;
  e.outputs.bootstrapReplicas = bootstrapReplicas;
  return e;
}

inline std::string report(const Experiment& e, const std::vector<SampleRecord>& records,
                          const StudyAnalysis& a) {
  SweepResult s;
  s.records = records;
  return reportHtml(e, s, a, {}, {}, {}, "");
}

/// The text between `from` and the next `to` (empty if `from` is not there).
inline std::string section(const std::string& html, const std::string& from, const std::string& to) {
  const auto a = html.find(from);
  if (a == std::string::npos) return "";
  const auto b = html.find(to, a + from.size());
  return html.substr(a, b == std::string::npos ? std::string::npos : b - a);
}

// Runs the binary. Under ThreadSanitizer, Qt (not instrumented) hands QPainter's buffers to its own pooled
// threads and TSan sees the new and the delete but not Qt's synchronisation: as in test_cli, reports whose
// frames are all in such libraries are dropped. No effect in other builds.
inline int runBinary(const std::string& args, std::string& output) {
  const std::string env = "TSAN_OPTIONS=ignore_noninstrumented_modules=1:halt_on_error=1 ";
  FILE* p = ::popen((env + std::string(ELASTON_BIN) + " " + args + " 2>&1").c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) output.append(buf, n);
  const int st = ::pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

/// A number that is the whole of `s` (C conventions), or a test failure naming it.
inline double number(const std::string& s) {
  if (const auto x = text::parseDouble(s)) return *x;
  throw std::invalid_argument("not a number: '" + s + "'");
}

}  // namespace elaston::testing::report
