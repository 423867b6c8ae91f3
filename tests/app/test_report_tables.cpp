// report.html's tables and texts: one <E>, the samples table and the excess coordination, the letter's beta
// as a ratio and a pressure, titles that say what differs, plurals, bootstrap floors, values with errors
// rounded like the figures (withError); and docs/findings.md's verdicts on the paper preset.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <regex>
#include <set>

#include "pipeline/files.h"
#include "pipeline/outputs.h"
#include "test_report_support.h"

using namespace elaston;
using namespace elaston::testing::report;  // and elaston::pipeline

// ---- 1. One <E>, titles that say what differs, plurals, bootstrap floors, rounding ------------------------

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
  const auto from = at + std::string("p<sup>s</sup> with s = ").size();
  const double slope = number(table.substr(from, table.find_first_of(" &", from) - from));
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
    EXPECT_NEAR(number(num), x.bootstrapBe.pValue, 0.006) << num;
  }
  // Values with errors: withError's rule everywhere (no "1.266 +- 0.19" from the stats texts).
  ASSERT_TRUE(x.forceLaws.tailFitted);
  EXPECT_EQ(html.find("+-"), std::string::npos);
  std::string alpha = withError(x.forceLaws.tail.alpha, x.forceLaws.tail.alphaError);
  alpha.replace(alpha.find("\u00b1"), std::string("\u00b1").size(), "&plusmn;");
  EXPECT_NE(html.find("alpha = " + alpha), std::string::npos) << alpha;
}

// ---- 2. docs/findings.md: the paper preset's findings, on one sample per pressure ------------------------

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
      const double beta = number(col(be, "value1")), mu = number(col(be, "value2")),
                   muError = number(col(be, "error2"));
      EXPECT_LT(std::fabs(mu), 2 * muError) << p;
      EXPECT_LT(std::fabs(beta * mu), 1e-4) << p;
    }
    EXPECT_EQ(number(col(rows["Gamma/ml/energy"], "delta_aicc")), 0.0) << p;
    EXPECT_GT(number(col(be, "delta_aicc")), 20.0) << p;  // decisive even on one sample
    const double r2 = number(col(rows["BoseEinstein/letter_histogram/force"], "r2"));
    const double r2flat = number(col(rows["BoseEinstein/letter_histogram_unweighted/force"], "r2"));
    const double r2mb = number(col(rows["MaxwellBoltzmann/letter_histogram/force"], "r2"));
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
    dz[number(row[static_cast<std::size_t>(summary.column("pressure"))])] =
        number(row[static_cast<std::size_t>(summary.column("excess_coordination"))]);
  for (const auto& [p, x] : dz) EXPECT_GE(x, 0.0) << "p = " << p;
  EXPECT_GT(dz.rbegin()->second, dz.begin()->second);
  EXPECT_NE(html.find("It is at least 0 in all 8 samples."), std::string::npos);
  EXPECT_NE(html.find("grows as p<sup>s</sup> with s = 0."), std::string::npos);
}
