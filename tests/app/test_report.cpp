// report.html and fits.csv say only what this run's numbers support: nothing when nothing could be fitted,
// counts over the fitted pressures only, the letter's R^2 as found for each law, and a letter's histogram
// fit with undetermined parameters marked ok = 0. The tables, figures and rounding: test_report_tables.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "elaston/stats/histogram.h"
#include "elaston/stats/histogram_fit.h"
#include "elaston/stats/rng.h"
#include "elaston/stats/sampling.h"
#include "pipeline/files.h"
#include "pipeline/outputs.h"
#include "test_report_support.h"

using namespace elaston;
using namespace elaston::testing::report;  // and elaston::pipeline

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
    forces.push_back(number(row[static_cast<std::size_t>(t.column("force"))]));
    energies.push_back(number(row[static_cast<std::size_t>(t.column("energy"))]));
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
    const double v = number(row[static_cast<std::size_t>(fits.column("value1"))]);
    const double err = number(row[static_cast<std::size_t>(fits.column("error1"))]);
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
