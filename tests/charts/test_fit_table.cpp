// FitTable: the cells show the values given, from plain rows and from the stats comparisons.
#include <gtest/gtest.h>

#include <QApplication>
#include <QHeaderView>
#include <QRegularExpression>
#include <cmath>

#include "charts/chart_style.h"
#include "charts/fit_table.h"
#include "charts_test_data.h"
#include "charts_test_util.h"
#include "elaston/stats/force_law_comparison.h"
#include "elaston/stats/histogram_fit.h"
#include "elaston/stats/model_comparison.h"
#include "elaston/stats/sampling.h"

using namespace elaston;
using charts::FitTable;

namespace {

double parse(const QString& s) {
  bool ok = false;
  const double v = s.toDouble(&ok);
  return ok ? v : NAN;
}

void saveGrab(QWidget& w, const char* name) {
  const QByteArray dir = qgetenv("ELASTON_CHARTS_TEST_OUT");
  if (!dir.isEmpty()) w.grab().save(QString::fromLocal8Bit(dir) + u'/' + QString::fromLatin1(name));
}

}  // namespace

TEST(FitTable, ShowsTheValuesItWasGiven) {
  charts::FitTableRow be;
  be.model = "Bose-Einstein";
  be.parameters = {{"beta", 5.1298, 0.1234, {}}, {"mu", -0.0213, 0.0042, {}}};
  be.rSquared = 0.99912;
  be.logLikelihood = -1234.56;
  be.aicc = 2473.12;
  be.deltaAicc = 0.0;
  be.akaikeWeight = 0.7312;
  be.ks = 0.01234;
  be.best = true;
  be.note = "mu well inside its range";
  charts::FitTableRow mb;
  mb.model = "Maxwell-Boltzmann";
  mb.parameters = {{"beta", 3.0, NAN, {}}};
  mb.logLikelihood = -240.04;
  mb.aicc = 482.08;
  mb.deltaAicc = 8.88;
  mb.akaikeWeight = 2.5e-5;
  mb.ks = 0.05;
  charts::FitTableRow failed;
  failed.model = "Gamma";
  failed.ok = false;
  failed.note = "did not converge";

  FitTable t;
  t.setRows({be, mb, failed}, "BE preferred");
  ASSERT_EQ(t.rowCount(), 3);
  ASSERT_EQ(t.columnCount(), FitTable::ColumnCount);
  EXPECT_EQ(t.cellText(0, FitTable::Model), "Bose-Einstein");
  EXPECT_EQ(t.cellText(0, FitTable::Parameters), "beta = 5.13 ± 0.12, mu = -0.0213 ± 0.0042");
  EXPECT_EQ(t.cellText(0, FitTable::RSquared), "0.9991");
  EXPECT_EQ(t.cellText(0, FitTable::LogLikelihood), "-1235");  // in the thousands: to the unit
  EXPECT_EQ(t.cellText(0, FitTable::Aicc), "2473");
  EXPECT_EQ(t.cellText(0, FitTable::DeltaAicc), "0.0");
  EXPECT_EQ(t.cellText(0, FitTable::AkaikeWeight), "0.731");
  EXPECT_EQ(t.cellText(0, FitTable::Ks), "0.0123");
  EXPECT_TRUE(t.item(0, FitTable::Model)->font().bold());
  EXPECT_EQ(t.item(0, FitTable::Aicc)->toolTip(), "mu well inside its range");

  EXPECT_EQ(t.cellText(1, FitTable::Parameters), "beta = 3.000");
  EXPECT_EQ(t.cellText(1, FitTable::RSquared), "—");
  EXPECT_EQ(t.cellText(1, FitTable::DeltaAicc), "8.9");
  EXPECT_EQ(t.cellText(1, FitTable::LogLikelihood), "-240.0");  // below a thousand: one decimal
  EXPECT_EQ(t.cellText(1, FitTable::Aicc), "482.1");
  EXPECT_EQ(t.cellText(1, FitTable::AkaikeWeight), "2.5×10⁻⁵");
  EXPECT_FALSE(t.item(1, FitTable::Model)->font().bold());

  EXPECT_EQ(t.cellText(2, FitTable::Parameters), "fit failed");
  EXPECT_EQ(t.cellText(2, FitTable::Aicc), "—");
  EXPECT_EQ(t.item(2, FitTable::Model)->toolTip(), "did not converge");
  EXPECT_EQ(t.toolTip(), "BE preferred");
  EXPECT_TRUE(t.toTsv().startsWith("Model\tParameters\tR²\t"));
  EXPECT_EQ(t.toTsv().count(u'\n'), 4);
  // Read-only.
  EXPECT_FALSE(t.item(0, 0)->flags() & Qt::ItemIsEditable);
}

TEST(FitTable, EnergyComparisonFromTheStatsLibrary) {
  const auto energies = charts_test::boseEinsteinEnergies(20000);
  const auto cmp = stats::compareModels(energies);
  const auto h = charts_test::energyHistogram(energies);
  const auto beHist = stats::fitHistogram(h, stats::ModelKind::BoseEinstein);
  const auto mbHist = stats::fitHistogram(h, stats::ModelKind::MaxwellBoltzmann);
  FitTable t;
  t.setModelComparison(cmp, &beHist, &mbHist);
  ASSERT_EQ(t.rowCount(), 3);
  EXPECT_EQ(t.cellText(0, FitTable::Model), "Bose-Einstein");
  EXPECT_EQ(t.cellText(1, FitTable::Model), "Maxwell-Boltzmann");
  EXPECT_EQ(t.cellText(2, FitTable::Model), "Gamma");
  // The BE parameters as the fit gave them, formatted value ± error.
  const auto& f = cmp.boseEinstein;
  EXPECT_TRUE(t.cellText(0, FitTable::Parameters)
                  .startsWith("beta = " + charts::formatValueError(f.beta, f.betaError)))
      << t.cellText(0, FitTable::Parameters).toStdString();
  EXPECT_NEAR(parse(t.cellText(0, FitTable::RSquared)), beHist.rSquared, 1e-4);
  EXPECT_NEAR(parse(t.cellText(1, FitTable::RSquared)), mbHist.rSquared, 1e-4);
  EXPECT_EQ(t.cellText(2, FitTable::RSquared), "—");  // no histogram fit for the gamma law
  for (int r = 0; r < 3; ++r) {
    const auto& s = cmp.scores[static_cast<std::size_t>(r)];
    EXPECT_NEAR(parse(t.cellText(r, FitTable::LogLikelihood)), s.logLikelihood, 0.51);
    EXPECT_NEAR(parse(t.cellText(r, FitTable::Aicc)), s.aicc, 0.51);
    EXPECT_NEAR(parse(t.cellText(r, FitTable::Ks)), s.ks, 5.1e-5);
  }
  // BE data: BE is the best row (bold, dAICc 0.0), MB far behind.
  EXPECT_EQ(cmp.bestByAicc, stats::ModelKind::BoseEinstein);
  EXPECT_TRUE(t.item(0, FitTable::Model)->font().bold());
  EXPECT_EQ(t.cellText(0, FitTable::DeltaAicc), "0.0");
  EXPECT_GT(parse(t.cellText(1, FitTable::DeltaAicc)), 10.0);
  EXPECT_EQ(t.toolTip().toStdString(), cmp.summary);
  t.resize(900, 160);
  t.show();
  QApplication::processEvents();
  saveGrab(t, "fit_table_energy.png");
}

TEST(FitTable, ForceLawComparisonWithTheTailApart) {
  const double kn = 1e4;
  const auto energies = charts_test::boseEinsteinEnergies(20000);
  const auto forces = stats::forcesFromEnergies(energies, kn);
  stats::ForceLawOptions o;
  o.kn = kn;
  const auto cmp = stats::compareForceLaws(forces, o);
  ASSERT_TRUE(cmp.ok);
  FitTable t;
  t.setForceLawComparison(cmp);
  ASSERT_EQ(t.rowCount(), 6);
  const QStringList names = {"Bose-Einstein", "Maxwell-Boltzmann",  "Radjai",
                             "q-model",       "Mueth-Jaeger-Nagel", "Stretched-exponential tail"};
  for (int r = 0; r < 6; ++r) EXPECT_EQ(t.cellText(r, FitTable::Model), names[r]);
  for (int r = 0; r < 5; ++r) {
    const auto& s = cmp.scores[static_cast<std::size_t>(r)];
    ASSERT_TRUE(s.ok) << s.message;
    EXPECT_NEAR(parse(t.cellText(r, FitTable::Aicc)), s.aicc, 0.51);
    EXPECT_NEAR(parse(t.cellText(r, FitTable::DeltaAicc)), s.deltaAicc, 0.051);
    for (const auto& e : s.estimates) {
      EXPECT_TRUE(t.cellText(r, FitTable::Parameters).contains(QString::fromStdString(e.name) + " = "));
    }
  }
  // Radjai's a and b as estimated.
  const auto& radjai = cmp.scores[2];
  EXPECT_TRUE(t.cellText(2, FitTable::Parameters)
                  .startsWith("a = " + charts::formatValueError(radjai.estimates[0].value,
                                                                radjai.estimates[0].error)));
  // The tail: its exponent and threshold, and no criteria (not comparable with whole-range laws).
  ASSERT_TRUE(cmp.tailFitted) << cmp.tailMessage;
  EXPECT_TRUE(t.cellText(5, FitTable::Parameters)
                  .startsWith("alpha = " + charts::formatValueError(cmp.tail.alpha, cmp.tail.alphaError)));
  EXPECT_TRUE(t.cellText(5, FitTable::Parameters).contains(QString("n_tail = %1").arg(cmp.tail.nTail)));
  for (int c = FitTable::RSquared; c < FitTable::ColumnCount; ++c) {
    EXPECT_EQ(t.cellText(5, static_cast<FitTable::Column>(c)), "—");
  }
  // BE forces: BE is preferred.
  EXPECT_EQ(cmp.bestByAicc, stats::ForceLawKind::BoseEinstein);
  EXPECT_TRUE(t.item(0, FitTable::Model)->font().bold());
  EXPECT_EQ(t.toolTip().toStdString(), cmp.verdict);
  t.resize(1000, 230);
  t.show();
  QApplication::processEvents();
  saveGrab(t, "fit_table_forces.png");
  // R² belongs to the letter's histogram fits: no force law has one, so the column is not shown.
  EXPECT_TRUE(t.isColumnHidden(FitTable::RSquared));
  // In the window's panel (~600 px at a 1280 px window) every column is in view: the parameters wrap
  // instead of pushing the criteria out of sight (they used to need sideways scrolling).
  t.resize(600, 400);
  QApplication::processEvents();
  EXPECT_TRUE(t.fitsItsWidth()) << t.horizontalHeader()->length() << " px in " << t.viewport()->width();
  const int oneLine = t.fontMetrics().lineSpacing();
  EXPECT_GE(t.rowHeight(0), 2 * oneLine) << "BE's four parameters wrap onto several lines";
  EXPECT_GT(t.columnWidth(FitTable::Parameters), 150);
  // Wider, the parameters get the room.
  t.resize(1400, 400);
  QApplication::processEvents();
  EXPECT_EQ(t.horizontalHeader()->length(), t.viewport()->width());
  EXPECT_LT(t.rowHeight(0), 2 * oneLine);
  // The clipboard's header names the weight in full.
  EXPECT_TRUE(t.toTsv().contains("\tAkaike weight\t"));
}

TEST(FitTable, ForceLawBoseEinsteinAtItsBoundSaysSo) {
  // Forces of BE energies with mu = 0: the force-law fit of BE runs to mu~ -> 0-, and its mu~ and mu, which
  // have no error there, read "0−" and say that they sit at the bound (they read as bare numbers like
  // -1.8e-10, the optimiser's digits, not the data's).
  const double kn = 1e4;
  const stats::BoseEinsteinEnergy law(5.0, 0.0);
  std::vector<double> e;
  for (int i = 0; i < 5000; ++i) e.push_back(law.quantile((i + 0.5) / 5000.0));
  stats::ForceLawOptions o;
  o.kn = kn;
  const auto cmp = stats::compareForceLaws(stats::forcesFromEnergies(e, kn), o);
  ASSERT_TRUE(cmp.ok);
  ASSERT_TRUE(cmp.boseEinstein.ml.atBoundary) << cmp.boseEinstein.message;
  FitTable t;
  t.setForceLawComparison(cmp);
  const QString be = t.cellText(0, FitTable::Parameters);
  EXPECT_TRUE(be.contains("mu~ = 0− (at its bound)")) << be.toStdString();
  EXPECT_TRUE(be.contains(", mu = 0− (at its bound)")) << be.toStdString();
  EXPECT_FALSE(be.contains("10⁻")) << be.toStdString();  // no digits of a zero
  EXPECT_TRUE(be.contains(QRegularExpression("^beta~ = [0-9.]+ ± [0-9.]+, mu~"))) << be.toStdString();
  EXPECT_FALSE(t.cellText(2, FitTable::Parameters).contains("bound"));  // Radjai has no such remark
}

TEST(FitTable, BoseEinsteinAtItsBoundShowsTheOneSidedLimit) {
  stats::ModelComparison cmp;
  cmp.boseEinstein.ok = true;
  cmp.boseEinstein.beta = 5.02;
  cmp.boseEinstein.betaError = 0.05;
  cmp.boseEinstein.mu = -1e-9;
  cmp.boseEinstein.atBoundary = true;
  cmp.boseEinstein.muLowerLimit95 = -0.03112;
  cmp.maxwellBoltzmann.ok = true;
  cmp.maxwellBoltzmann.beta = 7.1;
  cmp.maxwellBoltzmann.betaError = 0.04;
  stats::ModelScore be, mb;
  be.model = stats::ModelKind::BoseEinstein;
  be.ok = true;
  be.note = "mu at its bound";
  mb.model = stats::ModelKind::MaxwellBoltzmann;
  mb.ok = true;
  cmp.scores = {be, mb};
  cmp.bestByAicc = stats::ModelKind::BoseEinstein;
  FitTable t;
  t.setModelComparison(cmp);
  ASSERT_EQ(t.rowCount(), 2);
  EXPECT_EQ(t.cellText(0, FitTable::Parameters),
            "beta = 5.020 ± 0.050, mu = 0− (at its bound; > -0.0311 at 95%)");
  EXPECT_EQ(t.cellText(1, FitTable::Parameters), "beta = 7.100 ± 0.040");
  // Degenerate to MB without a limit: the remark alone.
  cmp.boseEinstein.atBoundary = false;
  cmp.boseEinstein.degenerateToMB = true;
  cmp.boseEinstein.mu = -INFINITY;
  cmp.boseEinstein.muUpperLimit95 = NAN;
  t.setModelComparison(cmp);
  EXPECT_EQ(t.cellText(0, FitTable::Parameters), "beta = 5.020 ± 0.050, mu = -∞ (MB limit)");
  EXPECT_TRUE(t.item(0, FitTable::Aicc)->toolTip().startsWith("mu at its bound"));
}
