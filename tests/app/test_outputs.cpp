// Outputs: the figures' data from fits (log bins never see a zero), fits.csv rows, the report's verdict.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "elaston/stats/distributions.h"
#include "elaston/stats/sampling.h"
#include "pipeline/analysis.h"
#include "pipeline/files.h"
#include "pipeline/outputs.h"
#include "pipeline/report.h"

using namespace elaston;
using namespace elaston::pipeline;

namespace {
/// Energies drawn from a BE law (beta 5, mu -0.05), forces F = sqrt(2 Kn E), and a few contacts at zero.
void draw(std::vector<double>& e, std::vector<double>& f, double kn, std::size_t n) {
  const stats::BoseEinsteinEnergy law(5.0, -0.05);
  std::uint64_t x = 12345;
  for (std::size_t i = 0; i < n; ++i) {
    x = x * 6364136223846793005ull + 1442695040888963407ull;
    const double u = (static_cast<double>(x >> 11) + 0.5) / 9007199254740992.0;
    const double E = law.quantile(u);
    e.push_back(E);
    f.push_back(std::sqrt(2 * kn * E));
  }
  for (int i = 0; i < 5; ++i) e.push_back(1e-3), f.push_back(0.0);  // dashpot-clipped forces
}
}  // namespace

TEST(Outputs, FiguresOfContactsWithZeroForcesAreDrawnWithoutThem) {
  std::vector<double> e, f;
  const double kn = 1e4;
  draw(e, f, kn, 4000);
  const ContactAnalysis c = analyseContacts(e, f, kn, 0, 1);
  const auto figs = contactFigures(c, 800, 600, "");
  ASSERT_EQ(figs.size(), 5u);
  for (const auto& fig : figs) {
    ASSERT_FALSE(fig.spec.series.empty()) << fig.name;
    const auto& data = fig.spec.series[0];
    EXPECT_GT(data.x.size(), 5u) << fig.name;
    if (fig.spec.xScale == AxisScale::Log) {
      for (double x : data.x) EXPECT_GT(x, 0) << fig.name;
    }
    if (fig.name == "force_loglog") {
      EXPECT_NE(data.name.find("5 at zero left out"), std::string::npos) << data.name;
    }
    // The BE curve drawn is the fitted law, and it follows the histogram: on E in (0.1, 0.5) each of its
    // points is the fitted pdf (1e-12 relative), and at each bin centre there the curve (interpolated
    // linearly between its points) is the fitted pdf to the interpolation error and the histogram
    // density within 20% (as tests/charts/test_histogram_chart.cpp checks the widget's curve).
    if (fig.name == "energy_linlin") {
      ASSERT_GE(fig.spec.series.size(), 2u);
      const auto& be = fig.spec.series[1];
      EXPECT_EQ(be.style, FigureSeries::Style::Line);
      ASSERT_EQ(be.x.size(), be.y.size());
      ASSERT_GT(be.x.size(), 100u);
      const stats::BoseEinsteinEnergy fitted(c.fits.ml.boseEinstein.beta, c.fits.ml.boseEinstein.mu);
      std::size_t points = 0, bins = 0;
      for (std::size_t k = 0; k < be.x.size(); ++k)
        if (be.x[k] > 0.1 && be.x[k] < 0.5) {
          ++points;
          EXPECT_NEAR(be.y[k], fitted.pdf(be.x[k]), 1e-12 * fitted.pdf(be.x[k])) << "E = " << be.x[k];
        }
      for (std::size_t i = 0; i < data.x.size(); ++i) {
        const double x = data.x[i];
        if (!(x > 0.1 && x < 0.5)) continue;
        std::size_t k = 1;
        while (k < be.x.size() && be.x[k] < x) ++k;
        ASSERT_LT(k, be.x.size());
        ASSERT_LE(be.x[k - 1], x);
        const double t = (x - be.x[k - 1]) / (be.x[k] - be.x[k - 1]);
        const double y = be.y[k - 1] + t * (be.y[k] - be.y[k - 1]);
        ++bins;
        EXPECT_NEAR(y, fitted.pdf(x), 1e-3 * fitted.pdf(x)) << "E = " << x;
        EXPECT_NEAR(y, data.y[i], 0.2 * data.y[i]) << "E = " << x;
      }
      EXPECT_GT(points, 20u);
      EXPECT_GT(bins, 5u);
    }
  }
  // The BE fit recovers the law it was drawn from.
  EXPECT_NEAR(c.fits.ml.boseEinstein.beta, 5.0, 3 * c.fits.ml.boseEinstein.betaError);
  // The data behind each figure read back as CSV with the same points.
  const CsvTable t = parseCsv(figureCsv(figs[0].spec), "csv");
  std::size_t points = 0;
  for (auto& s : figs[0].spec.series) points += s.x.size();
  EXPECT_EQ(t.rows.size(), points);
}

TEST(Outputs, TheBeLegendGivesMuWithItsErrorOrAtItsBoundAsZero) {
  // Inside its range (beta 5, mu -0.05) mu is given with its error; at the bound (energies drawn at
  // mu = 0) as "0-", not as the optimiser's digits of a zero (-1.25e-15 on the paper study).
  const double kn = 1e4;
  auto legendOf = [&](const std::vector<double>& e, const std::vector<double>& f) {
    const ContactAnalysis c = analyseContacts(e, f, kn, 0, 1);
    for (const auto& fig : contactFigures(c, 800, 600, ""))
      if (fig.name == "energy_loglog" && fig.spec.series.size() > 1)
        return std::make_pair(c, fig.spec.series[1].name);
    return std::make_pair(c, std::string());
  };
  std::vector<double> e, f;
  draw(e, f, kn, 4000);
  const auto [inside, insideLabel] = legendOf(e, f);
  ASSERT_FALSE(inside.fits.ml.boseEinstein.atBoundary);
  const auto& b = inside.fits.ml.boseEinstein;
  EXPECT_NE(insideLabel.find("mu = " + withError(b.mu, b.muError)), std::string::npos) << insideLabel;
  const stats::BoseEinsteinEnergy atZero(5.0, 0.0);
  std::vector<double> e0, f0;
  for (int i = 0; i < 4000; ++i) {
    e0.push_back(atZero.quantile((i + 0.5) / 4000.0));
    f0.push_back(std::sqrt(2 * kn * e0.back()));
  }
  const auto [bound, boundLabel] = legendOf(e0, f0);
  ASSERT_TRUE(bound.fits.ml.boseEinstein.atBoundary);
  EXPECT_NE(boundLabel.find("mu = 0- (at its bound)"), std::string::npos) << boundLabel;
  EXPECT_EQ(boundLabel.find("e-"), std::string::npos) << boundLabel;
}

TEST(Outputs, FitsCsvHasEveryModelWithFiniteParameters) {
  std::vector<double> e, f;
  draw(e, f, 1e4, 3000);
  const ContactAnalysis c = analyseContacts(e, f, 1e4, 0, 1);
  const CsvTable t =
      parseCsv(fitsCsvHeader() + fitsCsvRows(std::nan(""), std::nan(""), c.fits, c.extras), "fits");
  std::set<std::string> seen;
  for (auto& row : t.rows) {
    const std::string key = row[2] + "/" + row[3] + "/" + row[4];
    seen.insert(key);
    if (row[static_cast<std::size_t>(t.column("ok"))] == "1") {
      EXPECT_TRUE(std::isfinite(std::stod(row[static_cast<std::size_t>(t.column("value1"))]))) << key;
    }
  }
  for (const char* k :
       {"BoseEinstein/ml/energy", "MaxwellBoltzmann/ml/energy", "Gamma/ml/energy",
        "BoseEinstein/letter_histogram/force", "MaxwellBoltzmann/letter_histogram/force",
        "BoseEinstein/letter_histogram_unweighted/force",
        "MaxwellBoltzmann/letter_histogram_unweighted/force", "Radjai/ml/f=F/<F>", "QModel/ml/f=F/<F>",
        "MuethJaegerNagel/ml/f=F/<F>", "StretchedExponentialTail/ml_tail/f=F/<F>"})
    EXPECT_TRUE(seen.count(k)) << k;
}

TEST(Outputs, TheLettersBetaIsPlacedAtThePressureWhereOursEqualsIt) {
  // beta = 5.13 (p / 50)^-1.7 exactly: interpolation on log axes gives back p = 50, whatever the order of
  // the pressures and with an unusable fit (ok = 0, beta far off) between them left out.
  auto at = [](double p, double beta, bool ok) {
    stats::PressureAnalysis q;
    q.pressure = p;
    q.pooled.letterBe.forceFit.ok = ok;
    q.pooled.letterBe.forceFit.beta = beta;
    return q;
  };
  auto law = [](double p) { return 5.13 * std::pow(p / 50.0, -1.7); };
  StudyAnalysis a;
  a.ensemble.pressures = {at(150, law(150), true), at(20, law(20), true), at(45, 1e4, false),
                          at(60, law(60), true)};
  EXPECT_NEAR(letterBetaPressure(a), 50.0, 1e-9);
  EXPECT_NE(letterPressureHtml(a).find("p &asymp; 50 "), std::string::npos) << letterPressureHtml(a);
  // Not bracketed: every beta above the letter's (all pressures too low) gives no pressure, and says why.
  a.ensemble.pressures = {at(1, law(1), true), at(10, law(10), true)};
  EXPECT_TRUE(std::isnan(letterBetaPressure(a)));
  EXPECT_NE(letterPressureHtml(a).find("no pressure of this run corresponds"), std::string::npos)
      << letterPressureHtml(a);
  a.ensemble.pressures = {at(1, law(1), false)};
  EXPECT_NE(letterPressureHtml(a).find("no pressure of this run has a usable least-squares fit"),
            std::string::npos);
}
