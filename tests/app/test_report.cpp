// report.html and fits.csv say only what this run's numbers support: nothing when nothing could be fitted,
// counts over the fitted pressures only, the letter's R^2 as found for each law, a letter's histogram fit
// with undetermined parameters marked ok = 0, one <E>, distinct figure titles, bootstrap floors, and values
// with errors rounded like the figures (withError).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <regex>
#include <set>

#include "app_test_support.h"
#include "elaston/stats/distributions.h"
#include "elaston/stats/histogram.h"
#include "elaston/stats/histogram_fit.h"
#include "elaston/stats/rng.h"
#include "elaston/stats/sampling.h"
#include "pipeline/analysis.h"
#include "pipeline/files.h"
#include "pipeline/outputs.h"
#include "pipeline/report.h"

using namespace elaston;
using namespace elaston::pipeline;
using elaston::testing::TempDir;

namespace {
constexpr double kKn = 1e4;

/// n energies at the quantiles of a BE law (an LCG's uniforms: reproducible everywhere).
std::vector<double> beEnergies(double beta, double mu, std::size_t n, std::uint64_t seed) {
  const stats::BoseEinsteinEnergy law(beta, mu);
  std::vector<double> e;
  for (std::size_t i = 0; i < n; ++i) {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    e.push_back(law.quantile((static_cast<double>(seed >> 11) + 0.5) / 9007199254740992.0));
  }
  return e;
}

/// A converged sample of the given contacts (frictionless: F = sqrt(2 Kn E)).
SampleRecord sample(int pressureIndex, int sampleIndex, double pressure, std::vector<double> energies) {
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

Experiment experiment(int bootstrapReplicas = 0) {
  Experiment e = preset("quick");
  e.config.material.kn = kKn;
  e.outputs.bootstrapReplicas = bootstrapReplicas;
  return e;
}

std::string report(const Experiment& e, const std::vector<SampleRecord>& records, const StudyAnalysis& a) {
  SweepResult s;
  s.records = records;
  return reportHtml(e, s, a, {}, {}, {}, "");
}

/// The text between `from` and the next `to` (empty if `from` is not there).
std::string section(const std::string& html, const std::string& from, const std::string& to) {
  const auto a = html.find(from);
  if (a == std::string::npos) return "";
  const auto b = html.find(to, a + from.size());
  return html.substr(a, b == std::string::npos ? std::string::npos : b - a);
}

// Runs the binary. Under ThreadSanitizer, Qt (not instrumented) hands QPainter's buffers to its own pooled
// threads and TSan sees the new and the delete but not Qt's synchronisation: as in test_cli, reports whose
// frames are all in such libraries are dropped. No effect in other builds.
int runBinary(const std::string& args, std::string& output) {
  const std::string env = "TSAN_OPTIONS=ignore_noninstrumented_modules=1:halt_on_error=1 ";
  FILE* p = ::popen((env + std::string(ELASTON_BIN) + " " + args + " 2>&1").c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) output.append(buf, n);
  const int st = ::pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}
}  // namespace

// ---- 1. Nothing fitted, or only some pressures ------------------------------------------------------------

TEST(Report, NothingFittedSaysSoAndDrawsNoVerdict) {
  const Experiment e = experiment();
  const std::vector<SampleRecord> records{sample(0, 0, 10.0, beEnergies(5, -0.05, 7, 1))};
  const StudyAnalysis a = analyseStudy(e, records);
  ASSERT_FALSE(a.ensemble.pressures.at(0).pooled.ok);
  const std::string v = verdictHtml(a);
  EXPECT_NE(v.find("Nothing could be fitted"), std::string::npos) << v;
  EXPECT_NE(v.find("the one pressure has no usable fit"), std::string::npos) << v;
  EXPECT_NE(v.find("7 contacts"), std::string::npos) << v;
  EXPECT_NE(v.find("at least " + std::to_string(stats::kMinMlSamples)), std::string::npos) << v;
  for (const char* claim : {"borne out", "preferred", "ranges from", "0 of 0", "computed from the fits"})
    EXPECT_EQ(v.find(claim), std::string::npos) << claim << "\n" << v;
  const std::string html = report(e, records, a);
  for (const char* claim : {"borne out", "ranges from", "0 of 0", "BE at 0", "BE at none", "from 1 to 0"})
    EXPECT_EQ(html.find(claim), std::string::npos) << claim;
  // The model comparison of the pressure says why it has no fit instead of an empty line.
  EXPECT_NE(section(html, "<h2>Model comparison", "<h2>").find("not fitted"), std::string::npos);
}

TEST(Report, NothingFittedEndToEnd) {
  // The walkthrough's command: 7 contacts at one pressure.
  TempDir d("nofit");
  std::string out;
  const int status = runBinary(
      "run --preset quick --set sample.keep=0.05 --set 'sweep.pressures=[10]' --set "
      "sweep.samples=1 --set outputs.image3d=false --out " +
          d.path,
      out);
  ASSERT_EQ(status, 0) << out;
  const CsvTable fits = parseCsv(readFile(d / "fits.csv"), "fits.csv");
  // Each law not fitted has its row: ok = 0 and the reason (7 contacts, at least 10 needed).
  EXPECT_FALSE(fits.rows.empty());
  for (auto& row : fits.rows) {
    EXPECT_EQ(row.at(static_cast<std::size_t>(fits.column("ok"))), "0");
    EXPECT_NE(row.at(static_cast<std::size_t>(fits.column("note"))).find("at least"), std::string::npos);
  }
  const std::string v = section(readFile(d / "report.html"), "<h2>Verdict", "<h2>");
  EXPECT_NE(v.find("Nothing could be fitted"), std::string::npos) << v;
  for (const char* claim : {"borne out", "preferred", "ranges from", "0 of 0", "computed from the fits"})
    EXPECT_EQ(v.find(claim), std::string::npos) << claim << "\n" << v;
}

TEST(Report, PartlyFittedCountsOnlyTheFittedPressures) {
  const Experiment e = experiment();
  const std::vector<SampleRecord> records{sample(0, 0, 10.0, beEnergies(5, -0.05, 7, 1)),
                                          sample(1, 0, 31.6, beEnergies(5, -0.05, 1500, 2)),
                                          sample(1, 1, 31.6, beEnergies(5, -0.05, 1500, 3))};
  const StudyAnalysis a = analyseStudy(e, records);
  ASSERT_FALSE(a.ensemble.pressures.at(0).pooled.ok);
  ASSERT_TRUE(a.ensemble.pressures.at(1).pooled.ok);
  const std::string v = verdictHtml(a);
  EXPECT_NE(v.find("1 of 2 pressures has no usable fit"), std::string::npos) << v;
  EXPECT_NE(v.find("p = 10: 7 contacts"), std::string::npos) << v;
  EXPECT_NE(v.find("of 1 fitted pressure"), std::string::npos) << v;
  EXPECT_EQ(v.find("of 2 pressures the"), std::string::npos) << v;
  EXPECT_EQ(v.find("Nothing could be fitted"), std::string::npos) << v;
}

// ---- 2. The letter's R^2, as found for each law -----------------------------------------------------------

TEST(Report, LetterRSquaredIsStatedAsFoundForEachLaw) {
  const Experiment e = experiment();
  const std::vector<SampleRecord> records{sample(0, 0, 10.0, beEnergies(5, -0.05, 3000, 4)),
                                          sample(1, 0, 31.6, beEnergies(3, -0.05, 3000, 5)),
                                          sample(2, 0, 100.0, beEnergies(2, -0.05, 3000, 6))};
  StudyAnalysis a = analyseStudy(e, records);
  auto& P = a.ensemble.pressures;
  ASSERT_EQ(P.size(), 3u);
  // What the walkthrough found: BE 0.9369 .. 0.9722; MB converged once with R^2 = -0.455 but its
  // parameters undetermined, and failed twice.
  const double beR2[3] = {0.9369, 0.9433, 0.9722};
  for (std::size_t i = 0; i < 3; ++i) {
    P[i].pooled.letterBe.forceFit.ok = true;
    P[i].pooled.letterBe.forceFit.rSquared = beR2[i];
    P[i].pooled.letterMb.forceFit.ok = false;
    P[i].pooled.letterMb.forceFit.rSquared = i == 0 ? -0.455 : std::nan("");
  }
  for (auto& p : P) p.pooled.ml.boseEinstein.degenerateToMB = false;
  std::string v = verdictHtml(a);
  // A count of none reads as a word, not as a pressure ("at 0 it runs to ...").
  EXPECT_NE(v.find("at none it runs to the Maxwell-Boltzmann limit"), std::string::npos) << v;
  EXPECT_NE(v.find("BE: R<sup>2</sup> from 0.9369 to 0.9722 (3 of 3 pressures)"), std::string::npos) << v;
  EXPECT_NE(v.find("MB: no usable fit at any of the 3 pressures"), std::string::npos) << v;
  EXPECT_NE(v.find("-0.455"), std::string::npos) << v;
  // Each failure names its pressures (a count read as a pressure: "at 1 it converged ..., at 2 ...").
  EXPECT_NE(v.find("at p = 10 it converged but its parameters are not determined"), std::string::npos) << v;
  EXPECT_NE(v.find("at p = 31.6 and 100 it did not converge"), std::string::npos) << v;
  // The unweighted fits (the highest R^2 each law can reach) are stated beside them, with how often BE
  // reaches the letter's 0.999 and how far the weights move beta.
  const double beU[3] = {0.99, 0.9992, 0.995};
  for (std::size_t i = 0; i < 3; ++i) {
    auto& u = P[i].pooled.letterBeUnweighted.forceFit;
    auto& b = P[i].pooled.letterBe.forceFit;
    if (!(b.beta > 0)) b.beta = 1.0;
    u.ok = true;
    u.rSquared = beU[i];
    u.beta = 1.5 * b.beta;
  }
  v = verdictHtml(a);
  EXPECT_NE(v.find("BE reaches R<sup>2</sup> from 0.99 to 0.9992 (3 of 3 pressures)"), std::string::npos)
      << v;
  EXPECT_NE(v.find("0.999 is reached at 1 of them"), std::string::npos) << v;
  EXPECT_NE(v.find("differs from the weighted one by up to 50%"), std::string::npos) << v;
  EXPECT_EQ(v.find("close to 1 whatever the law"), std::string::npos) << v;
  // The table shows R^2 for both laws, as the text says.
  const std::string table = section(report(e, records, a), "<h2>Our numbers", "</table>");
  EXPECT_NE(table.find("R<sup>2</sup> (BE)"), std::string::npos) << table;
  EXPECT_NE(table.find("R<sup>2</sup> (MB)"), std::string::npos) << table;
  EXPECT_NE(table.find("-0.455"), std::string::npos) << table;

  // Both laws close to 1: then, and only then, the report says R^2 does not tell them apart.
  for (std::size_t i = 0; i < 3; ++i) {
    P[i].pooled.letterMb.forceFit.ok = true;
    P[i].pooled.letterMb.forceFit.rSquared = 0.995 + 0.001 * static_cast<double>(i);
    P[i].pooled.letterBe.forceFit.rSquared = 0.999;
  }
  v = verdictHtml(a);
  EXPECT_NE(v.find("MB: R<sup>2</sup> from 0.995 to 0.997 (3 of 3 pressures)"), std::string::npos) << v;
  EXPECT_NE(v.find("does not discriminate"), std::string::npos) << v;
}

// ---- 3. The letter's MB fit on real contacts, and fits whose parameters are not determined -------------

TEST(LetterFit, TheMbForceFitOnTheQuickPresetsContactsIsTheirBinnedLikelihoodMaximum) {
  // The walkthrough's p = 10 contacts. The MB force-histogram fit once ended at beta = 1.3e5 +- 1.8e15
  // (its reweighting diverged) and was turned down as undetermined, so the report had no MB R^2 to set
  // beside BE's. Its answer is the binned Poisson likelihood maximum: beta = 175.3 and R^2 = -0.359 by an
  // independent computation (numpy, the same Freedman-Diaconis bins merged to >= 5 counts, a grid of
  // 2001 log-spaced betas, 0.27% apart). MB does not describe these forces, and R^2 < 0 says so.
  const CsvTable t = parseCsv(readFile(ELASTON_TEST_DATA "/quick_p10_contacts.csv"), "quick_p10_contacts");
  std::vector<double> energies, forces;
  for (const auto& row : t.rows) {
    forces.push_back(std::stod(row[static_cast<std::size_t>(t.column("force"))]));
    energies.push_back(std::stod(row[static_cast<std::size_t>(t.column("energy"))]));
  }
  ASSERT_EQ(forces.size(), 1006u);
  const ContactAnalysis c = analyseContacts(energies, forces, kKn, 0, 1);
  const auto& mb = c.fits.letterMb.forceFit;
  ASSERT_TRUE(mb.ok) << mb.message;
  EXPECT_NEAR(mb.beta, 175.3, 0.003 * 175.3);
  EXPECT_NEAR(mb.rSquared, -0.359, 0.005);
  EXPECT_TRUE(std::isfinite(mb.betaError) && mb.betaError > 0.0 && mb.betaError <= 10 * mb.beta);
  EXPECT_TRUE(c.fits.letterMb.energyFit.ok) << c.fits.letterMb.energyFit.message;  // the second step runs
  // BE on the same bins: mu at its bound 0-, and beta the likelihood maximum at mu = 0 (numpy: 85.23 on
  // a grid 0.2% apart, bin masses by quadrature). The reweighting used to stop after 20 rounds at
  // beta = 132.8, 68 units of log-likelihood lower.
  const auto& be = c.fits.letterBe.forceFit;
  ASSERT_TRUE(be.ok) << be.message;
  EXPECT_TRUE(be.muAtBound) << be.message;
  EXPECT_NEAR(be.beta, 85.2, 0.003 * 85.2);
  EXPECT_GT(be.rSquared, mb.rSquared + 1.0);  // in the letter's own terms BE wins, far from 0.999
  // fits.csv: both letter rows are ok, with finite errors within 10x the value.
  const CsvTable fits =
      parseCsv(fitsCsvHeader() + fitsCsvRows(std::nan(""), std::nan(""), c.fits, c.extras), "fits");
  std::size_t letterRows = 0;
  for (const auto& row : fits.rows) {
    if (row[static_cast<std::size_t>(fits.column("method"))] != "letter_histogram") continue;
    ++letterRows;
    EXPECT_EQ(row[static_cast<std::size_t>(fits.column("ok"))], "1");
    const double v = std::stod(row[static_cast<std::size_t>(fits.column("value1"))]);
    const double err = std::stod(row[static_cast<std::size_t>(fits.column("error1"))]);
    EXPECT_TRUE(std::isfinite(err) && err <= 10 * std::fabs(v)) << v << " +- " << err;
  }
  EXPECT_EQ(letterRows, 2u);
}

TEST(LetterFit, OkOnlyWithFiniteErrorsWithinTenTimesTheValue) {
  // Forces of gamma-law energies (shape 0.35-0.5: a peak at zero that neither law has). Whatever the
  // fits give, ok means every error given is a positive finite number, for A and beta at most 10x the
  // value. On these 1000-ish contacts every fit converges and is determined.
  std::size_t converged = 0, total = 0;
  for (double shape : {0.35, 0.39, 0.45, 0.5})
    for (std::size_t n : {500u, 1000u, 2000u}) {
      const stats::GammaEnergy law(shape, 44.0);
      std::vector<double> e, f;
      for (std::size_t i = 0; i < n; ++i) {
        e.push_back(law.quantile((static_cast<double>(i) + 0.5) / static_cast<double>(n)));
        f.push_back(std::sqrt(2 * kKn * e.back()));
      }
      const auto hf = stats::Histogram::fromData(f), he = stats::Histogram::fromData(e);
      for (auto model : {stats::ModelKind::MaxwellBoltzmann, stats::ModelKind::BoseEinstein}) {
        const stats::HistogramFit fit = stats::fitLetterProcedure(hf, he, model, kKn).forceFit;
        ++total;
        auto good = [](double v, double err) {
          return std::isfinite(err) && err > 0 && err <= 10 * std::fabs(v);
        };
        // mu needs a finite error only (a mu near 0 with a larger error is consistent with 0).
        const bool determined = good(fit.amplitude, fit.amplitudeError) && good(fit.beta, fit.betaError) &&
                                (std::isnan(fit.muError) || (std::isfinite(fit.muError) && fit.muError > 0));
        converged += std::isfinite(fit.rSquared);
        EXPECT_TRUE(fit.ok) << "shape " << shape << " n " << n << ": " << fit.message;
        EXPECT_EQ(fit.ok, determined)
            << "shape " << shape << " n " << n << ": beta = " << fit.beta << " +- " << fit.betaError
            << ", A = " << fit.amplitude << " +- " << fit.amplitudeError;
      }
    }
  EXPECT_EQ(converged, total);
  // A fit that converges with its parameters undetermined is turned down, values kept: BE on 30 forces
  // of shape-2 energies (6 bins) runs to beta ~ 3e-5 with A ~ 1e3 +- 3e8.
  stats::Rng rng(4);
  const stats::GammaEnergy law(2.0, 44.0);
  std::vector<double> e;
  for (int i = 0; i < 30; ++i) e.push_back(law.quantile(rng.uniform()));
  stats::HistogramFitOptions o;
  o.variable = stats::FitVariable::Force;
  o.kn = kKn;
  const auto fit = stats::fitHistogram(stats::Histogram::fromData(stats::forcesFromEnergies(e, kKn)),
                                       stats::ModelKind::BoseEinstein, o);
  ASSERT_TRUE(std::isfinite(fit.rSquared)) << fit.message;  // it converged
  EXPECT_FALSE(fit.ok);
  EXPECT_NE(fit.message.find("not determined"), std::string::npos) << fit.message;
  EXPECT_GT(fit.amplitudeError, 10 * fit.amplitude);
}

// ---- 5. One <E>, titles that say what differs, plurals, bootstrap floors, rounding ------------------------

TEST(Report, EnsembleTableGivesThePooledMeanEnergy) {
  const Experiment e = experiment();
  // Two samples of different size and scale: the mean of the per-sample means differs from the pooled mean.
  const std::vector<SampleRecord> records{sample(0, 0, 10.0, beEnergies(5, -0.05, 500, 7)),
                                          sample(0, 1, 10.0, beEnergies(2.5, -0.05, 2000, 8))};
  const StudyAnalysis a = analyseStudy(e, records);
  const auto& p = a.ensemble.pressures.at(0);
  ASSERT_GT(std::fabs(p.pooled.meanEnergy - p.meanEnergy.mean), 0.01 * p.pooled.meanEnergy);
  const std::string table = section(report(e, records, a), "<h2>Ensemble", "</table>");
  EXPECT_NE(table.find("<td>" + brief(p.pooled.meanEnergy) + "</td>"), std::string::npos) << table;
  EXPECT_EQ(table.find(brief(p.meanEnergy.mean)), std::string::npos) << table;
  EXPECT_NE(table.find("pooled"), std::string::npos) << table;
  // The product <E> beta, pooled, beside it; the line is said to be ruled by the largest energies.
  EXPECT_NE(table.find("&lt;E&gt; beta (pooled"), std::string::npos) << table;
  char product[32];
  std::snprintf(product, sizeof product, "%.4g", p.pooled.meanEnergy * p.pooled.ml.boseEinstein.beta);
  EXPECT_NE(table.find(std::string("<td>") + product), std::string::npos) << product << "\n" << table;
  // The figure of <E> against 1/beta uses the same value, on logarithmic axes, with BE's own relation at
  // mu = 0- (<E> = 0.770 / beta) drawn for reference; beta against W has a logarithmic beta axis.
  int checked = 0;
  for (const auto& f : studyFigures(e, a)) {
    if (f.name == "energy_vs_inverse_beta") {
      ++checked;
      ASSERT_FALSE(f.spec.series.empty());
      ASSERT_FALSE(f.spec.series[0].y.empty());
      EXPECT_EQ(f.spec.series[0].y[0], p.pooled.meanEnergy);
      EXPECT_EQ(f.spec.xScale, AxisScale::Log);
      EXPECT_EQ(f.spec.yScale, AxisScale::Log);
      const auto& ref = f.spec.series.back();
      ASSERT_EQ(ref.x.size(), 2u);
      for (std::size_t k = 0; k < 2; ++k) EXPECT_NEAR(ref.y[k] / ref.x[k], 0.7703, 1e-4);
    }
    if (f.name == "beta_vs_work") {
      ++checked;
      EXPECT_EQ(f.spec.yScale, AxisScale::Log);
    }
  }
  EXPECT_EQ(checked, 2);
  // A line fit that is close to perfect but not perfect does not read "R^2 = 1".
  StudyAnalysis b = a;
  b.ensemble.meanEnergyVsInverseBeta.ok = true;
  b.ensemble.meanEnergyVsInverseBeta.rSquared = 0.999994;
  const std::string line = section(report(e, records, b), "<h2>Ensemble", "<table");
  EXPECT_NE(line.find("R<sup>2</sup> &gt; 0.9999"), std::string::npos) << line;
  EXPECT_EQ(line.find("R<sup>2</sup> = 1"), std::string::npos) << line;
}

TEST(Report, SamplesTableGivesEachPressuresPackingsOverItsConvergedSamples) {
  const Experiment e = experiment();
  // Pressure 10: two converged samples; pressure 20: one converged and one that hit the step limit, whose
  // numbers must not enter the row.
  std::vector<SampleRecord> records{sample(0, 0, 10.0, beEnergies(5, -0.05, 500, 7)),
                                    sample(0, 1, 10.0, beEnergies(5, -0.05, 500, 8)),
                                    sample(1, 0, 20.0, beEnergies(2.5, -0.05, 500, 9)),
                                    sample(1, 1, 20.0, beEnergies(2.5, -0.05, 500, 10))};
  const double phi[4] = {0.58, 0.59, 0.60, 0.99}, zn[4] = {6.1, 6.3, 6.5, 9.9};
  const std::int64_t steps[4] = {1000, 3000, 500, 7};
  for (int k = 0; k < 4; ++k) {
    records[k].packingFraction = phi[k];
    records[k].coordination = zn[k] - 0.5;
    records[k].coordinationNonRattler = zn[k];
    records[k].rattlers = 5 * (k + 1);
    records[k].steps = steps[k];
    records[k].wallSeconds = 0.25 * (k + 1);
  }
  records[3].status = "step_limit";
  records[3].converged = false;
  const StudyAnalysis a = analyseStudy(e, records);
  ASSERT_EQ(a.used.size(), 3u);
  SweepResult s;
  s.records = records;
  const std::string table = samplesTableHtml(s, a);
  const std::string html = report(e, records, a);
  EXPECT_NE(html.find(table), std::string::npos);
  EXPECT_EQ(html.find("Mean packing fraction"), std::string::npos)
      << "one mean over all pressures says nothing";
  const std::string row10 = section(table, "<tr><td>10</td>", "</tr>");
  const std::string row20 = section(table, "<tr><td>20</td>", "</tr>");
  ASSERT_FALSE(row10.empty()) << table;
  ASSERT_FALSE(row20.empty()) << table;
  // Mean and standard deviation of two samples: 0.585 +- 0.00707, 6.2 +- 0.141; rattlers 5% and 10%.
  EXPECT_NE(row10.find("<td>2 of 2</td>"), std::string::npos) << row10;
  EXPECT_NE(row10.find("<td>" + valueWithErrorHtml(0.585, std::sqrt(0.00005)) + "</td>"), std::string::npos)
      << row10;
  EXPECT_NE(row10.find("<td>" + valueWithErrorHtml(6.2, std::sqrt(0.02)) + "</td>"), std::string::npos)
      << row10;
  EXPECT_NE(row10.find("<td>" + valueWithErrorHtml(7.5, std::sqrt(12.5)) + "</td>"), std::string::npos)
      << row10;
  EXPECT_NE(row10.find("<td>2000 (1000&ndash;3000)</td>"), std::string::npos) << row10;
  EXPECT_NE(row10.find("<td>0.38</td>"), std::string::npos) << row10;  // (0.25 + 0.5) / 2, to 2 decimals
  // One converged sample of two: its own values, no spread, no range; the step-limit run is left out.
  EXPECT_NE(row20.find("<td>1 of 2</td>"), std::string::npos) << row20;
  EXPECT_NE(row20.find("<td>0.6</td>"), std::string::npos) << row20;
  EXPECT_NE(row20.find("<td>6.5</td>"), std::string::npos) << row20;
  EXPECT_NE(row20.find("<td>500</td>"), std::string::npos) << row20;
  EXPECT_EQ(row20.find("0.99"), std::string::npos) << row20;
  EXPECT_EQ(row20.find("9.9"), std::string::npos) << row20;
  EXPECT_EQ(samplesTableHtml(SweepResult{}, a), "");
}

TEST(Report, ExcessCoordinationIsTabledAndItsGrowthWithPressureFitted) {
  // Excess coordination 0.3 p^(1/2) (jamming theory's law for linear contacts), two samples per pressure
  // spread by +-5% about it: the table gives each pressure's mean and spread, and the slope on log axes
  // comes back as 1/2. One negative sample is counted as not rigid.
  const Experiment e = experiment();
  std::vector<SampleRecord> records;
  const double ps[4] = {1, 4, 16, 64};
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 2; ++j) {
      records.push_back(sample(k, j, ps[k], beEnergies(5, -0.05, 300, 11 + 2 * k + j)));
      records.back().excessCoordination = 0.3 * std::sqrt(ps[k]) * (j == 0 ? 0.95 : 1.05) * (1 + 0.01 * k);
    }
  const StudyAnalysis a = analyseStudy(e, records);
  SweepResult s;
  s.records = records;
  const std::string table = samplesTableHtml(s, a);
  EXPECT_NE(table.find("excess coordination &Delta;Z"), std::string::npos) << table;
  const std::string row16 = section(table, "<tr><td>16</td>", "</tr>");
  const double m16 = 0.3 * 4 * 1.02, sd16 = std::sqrt(2.0) * 0.05 * 0.3 * 4 * 1.02;
  EXPECT_NE(row16.find("<td>" + valueWithErrorHtml(m16, sd16) + "</td>"), std::string::npos) << row16;
  EXPECT_NE(table.find("at least 0 in all 8 samples"), std::string::npos) << table;
  const auto at = table.find("p<sup>s</sup> with s = ");
  ASSERT_NE(at, std::string::npos) << table;
  const double slope = std::stod(table.substr(at + std::string("p<sup>s</sup> with s = ").size()));
  EXPECT_NEAR(slope, 0.5, 0.01) << table;
  EXPECT_NE(table.find("s = 1/2 for linear contacts"), std::string::npos);
  // One sample below isostatic: said, with the count.
  records[0].excessCoordination = -0.1;
  SweepResult s2;
  s2.records = records;
  const StudyAnalysis a2 = analyseStudy(e, records);
  EXPECT_NE(samplesTableHtml(s2, a2).find("negative (a network with fewer contacts than degrees of freedom, "
                                          "not rigid) in 1 of 8 samples"),
            std::string::npos);
  // Frictional samples (no isostatic count): a dash in the column and no sentence.
  for (auto& r : records) r.excessCoordination = std::numeric_limits<double>::quiet_NaN();
  SweepResult s3;
  s3.records = records;
  const std::string t3 = samplesTableHtml(s3, analyseStudy(e, records));
  EXPECT_EQ(t3.find("&Delta;Z = 2"), std::string::npos) << t3;
  EXPECT_NE(section(t3, "<tr><td>16</td>", "</tr>").find("<td>&ndash;</td>"), std::string::npos) << t3;
}

TEST(Report, TheLettersBetaIsComparedAsARatioAndPlacedAtAPressure) {
  // BE contacts with beta 8 at p = 10 and 2.5 at p = 20: the letter's procedure brackets 5.13, so the
  // report names the pressure where our beta equals it and gives each row's ratio, with no verdict per
  // pressure (a beta at another pressure compares pressures, not laws).
  const Experiment e = experiment();
  const std::vector<SampleRecord> records{sample(0, 0, 10.0, beEnergies(8, -0.01, 3000, 7)),
                                          sample(1, 0, 20.0, beEnergies(2.5, -0.01, 3000, 8))};
  const StudyAnalysis a = analyseStudy(e, records);
  const std::string html = report(e, records, a);
  const std::string table = section(html, "<h2>Our numbers", "</table>");
  ASSERT_FALSE(table.empty());
  EXPECT_EQ(html.find("combined standard errors"), std::string::npos);
  for (const auto& p : a.ensemble.pressures) {
    const auto& L = p.pooled.letterBe.forceFit;
    ASSERT_TRUE(L.ok) << L.message;
    char ratio[32];
    std::snprintf(ratio, sizeof ratio, "%.3g", L.beta / 5.13);
    const std::string row = section(table, "<tr><td>" + figureNumber(p.pressure) + "</td>", "</tr>");
    const std::string last = std::string("<td>") + ratio + "</td>";  // the last column
    ASSERT_GE(row.size(), last.size()) << row;
    EXPECT_EQ(row.substr(row.size() - last.size()), last) << row;
  }
  const double p = letterBetaPressure(a);
  ASSERT_TRUE(p > 10 && p < 20) << p;
  char at[64];
  std::snprintf(at, sizeof at, "at p &asymp; %.2g ", p);
  EXPECT_NE(html.find(at), std::string::npos) << at;
}

TEST(Report, EveryFigureHasItsOwnTitleAndOneSampleIsSingular) {
  const Experiment e = experiment();
  const std::vector<SampleRecord> records{sample(0, 0, 10.0, beEnergies(5, -0.05, 1500, 9))};
  const StudyAnalysis a = analyseStudy(e, records);
  const auto figures = studyFigures(e, a);
  ASSERT_GE(figures.size(), 5u);
  std::set<std::string> titles;
  for (const auto& f : figures) {
    EXPECT_TRUE(titles.insert(f.spec.title).second) << "shared title: " << f.spec.title;
    EXPECT_EQ(f.spec.title.find("1 samples"), std::string::npos) << f.spec.title;
  }
  for (const auto& [name, words] :
       std::vector<std::pair<std::string, std::string>>{{"force_linlin", "linear"},
                                                        {"force_linlog", "lin-log"},
                                                        {"force_loglog", "log-log"},
                                                        {"energy_linlin", "linear"},
                                                        {"energy_loglog", "log-log"}})
    for (const auto& f : figures) {
      if (f.name == name) {
        EXPECT_NE(f.spec.title.find(words), std::string::npos) << f.spec.title;
      }
    }
  std::vector<double> en = beEnergies(5, -0.05, 2000, 10), fo;
  for (double E : en) fo.push_back(std::sqrt(2 * kKn * E));
  titles.clear();
  for (const auto& f : contactFigures(analyseContacts(en, fo, kKn, 0, 1), 800, 600, ""))
    EXPECT_TRUE(titles.insert(f.spec.title).second) << "shared title: " << f.spec.title;
  const std::string html = report(e, records, a);
  EXPECT_EQ(html.find("1 samples"), std::string::npos);
  EXPECT_NE(html.find("1 sample ("), std::string::npos);
}

TEST(Report, BootstrapFloorAndValuesWithErrorsAsTheFiguresRoundThem) {
  const Experiment e = experiment(20);
  const std::vector<SampleRecord> records{sample(0, 0, 10.0, beEnergies(5, -0.05, 1500, 11)),
                                          sample(0, 1, 10.0, beEnergies(5, -0.05, 1500, 12))};
  const StudyAnalysis a = analyseStudy(e, records);
  const auto& x = a.extras.at(0);
  ASSERT_TRUE(x.bootstrapMb.ok);
  ASSERT_EQ(x.bootstrapMb.replicas, 20u);
  // MB on BE energies: no replica is as far from its law as the data, p = 1/21, the floor.
  ASSERT_NEAR(x.bootstrapMb.pValue, 1.0 / 21.0, 1e-12);
  const std::string html = report(e, records, a);
  const std::string boot = section(html, "Parametric-bootstrap", "</p>");
  EXPECT_NE(boot.find("MB p &lt; 0.048"), std::string::npos) << boot;
  EXPECT_NE(boot.find("20 replicas"), std::string::npos) << boot;
  EXPECT_EQ(boot.find("0.047619"), std::string::npos) << boot;
  // Above the floor: two significant digits (20 replicas resolve p to about 0.05, not to six digits).
  if (x.bootstrapBe.ok && x.bootstrapBe.pValue > 1.5 / 21.0) {
    const auto at = boot.find("BE p = ");
    ASSERT_NE(at, std::string::npos) << boot;
    const std::string num = boot.substr(at + 7, boot.find_first_of(" ,(<", at + 7) - (at + 7));
    EXPECT_LE(num.size(), 4u) << num;
    EXPECT_NEAR(std::stod(num), x.bootstrapBe.pValue, 0.006) << num;
  }
  // Values with errors: withError's rule everywhere (no "1.266 +- 0.19" from the stats texts).
  ASSERT_TRUE(x.forceLaws.tailFitted);
  EXPECT_EQ(html.find("+-"), std::string::npos);
  std::string alpha = withError(x.forceLaws.tail.alpha, x.forceLaws.tail.alphaError);
  alpha.replace(alpha.find("\u00b1"), std::string("\u00b1").size(), "&plusmn;");
  EXPECT_NE(html.find("alpha = " + alpha), std::string::npos) << alpha;
}

// ---- 6. docs/findings.md: the paper preset's findings, on one sample per pressure
// ---------------------------

TEST(Findings, ThePaperPresetsVerdictsHoldOnOneSamplePerPressure) {
  // What docs/findings.md states for the letter's set-up, checked on the paper preset with one sample per
  // pressure instead of eight (about 3000 contacts each): at every pressure the BE fit of the energies runs
  // to mu -> 0- (or stays within its errors of 0), the gamma law is preferred by AICc, and the letter's
  // R^2 = 0.999 is reached neither with
  // Poisson weights nor unweighted, while BE's R^2 stays above MB's.
  TempDir d("findings");
  std::string out;
  ASSERT_EQ(runBinary("run --preset paper --set sweep.samples=1 --set outputs.image3d=false --set "
                      "outputs.network=false --jobs 2 --quiet --out " +
                          d.path,
                      out),
            0)
      << out;
  const CsvTable fits = parseCsv(readFile(d / "fits.csv"), "fits.csv");
  auto col = [&](const std::vector<std::string>& row, const char* name) {
    return row[static_cast<std::size_t>(fits.column(name))];
  };
  std::map<std::string, std::map<std::string, std::vector<std::string>>> at;  // pressure -> key -> row
  for (const auto& row : fits.rows)
    at[col(row, "pressure")][col(row, "model") + "/" + col(row, "method") + "/" + col(row, "variable")] = row;
  ASSERT_EQ(at.size(), 8u);
  for (auto& [p, rows] : at) {
    const auto& be = rows["BoseEinstein/ml/energy"];
    ASSERT_FALSE(be.empty()) << p;
    // mu at its bound 0-, or (one sample has fewer contacts) within 2 errors of 0 with |beta mu| far below
    // the letter's 0.029.
    if (col(be, "note").find("mu at its bound 0-") == std::string::npos) {
      const double beta = std::stod(col(be, "value1")), mu = std::stod(col(be, "value2")),
                   muError = std::stod(col(be, "error2"));
      EXPECT_LT(std::fabs(mu), 2 * muError) << p;
      EXPECT_LT(std::fabs(beta * mu), 1e-4) << p;
    }
    EXPECT_EQ(std::stod(col(rows["Gamma/ml/energy"], "delta_aicc")), 0.0) << p;
    EXPECT_GT(std::stod(col(be, "delta_aicc")), 20.0) << p;  // decisive even on one sample
    const double r2 = std::stod(col(rows["BoseEinstein/letter_histogram/force"], "r2"));
    const double r2flat = std::stod(col(rows["BoseEinstein/letter_histogram_unweighted/force"], "r2"));
    const double r2mb = std::stod(col(rows["MaxwellBoltzmann/letter_histogram/force"], "r2"));
    EXPECT_LT(r2, 0.9985) << p;
    EXPECT_LT(r2flat, 0.9985) << p;
    EXPECT_GE(r2flat, r2) << p;  // no weighting beats the unweighted fit's R^2
    EXPECT_GT(r2, r2mb) << p;
  }
  const std::string html = readFile(d / "report.html");
  const std::string v = section(html, "<h2>Verdict", "<h2>");
  EXPECT_NE(v.find("is reached at none of them"), std::string::npos) << v;
  // The ensemble: the product <E> beta pressure by pressure, and the slope on logarithmic axes.
  const std::string ens = section(html, "<h2>Ensemble", "<table");
  EXPECT_NE(ens.find("Pressure by pressure, &lt;E&gt; beta runs from 0.7"), std::string::npos) << ens;
  EXPECT_NE(ens.find("(1/beta)<sup>s</sup> with s = "), std::string::npos) << ens;
  // The force-law tables: BE's mu~ at its bound reads as such, not as the last digits of a zero.
  EXPECT_NE(html.find("mu~ = 0&minus; (at bound)"), std::string::npos);
  EXPECT_FALSE(std::regex_search(html, std::regex("mu~ = -[0-9.]+e-")));  // e.g. "mu~ = -2.07004e-10"
  EXPECT_NE(v.find("not borne out at any of the 8"), std::string::npos) << v;
  // The packings (docs/findings.md, "The packings themselves"): every one is rigid, and its excess
  // coordination over isostaticity grows with the pressure.
  const CsvTable summary = parseCsv(readFile(d / "summary.csv"), "summary.csv");
  ASSERT_EQ(summary.rows.size(), 8u);
  std::map<double, double> dz;
  for (const auto& row : summary.rows)
    dz[std::stod(row[static_cast<std::size_t>(summary.column("pressure"))])] =
        std::stod(row[static_cast<std::size_t>(summary.column("excess_coordination"))]);
  for (const auto& [p, x] : dz) EXPECT_GE(x, 0.0) << "p = " << p;
  EXPECT_GT(dz.rbegin()->second, dz.begin()->second);
  EXPECT_NE(html.find("It is at least 0 in all 8 samples."), std::string::npos);
  EXPECT_NE(html.find("grows as p<sup>s</sup> with s = 0."), std::string::npos);
}
