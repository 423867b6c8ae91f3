// The texts people read: numbers and values with errors as a paper gives them (the figures, reports and
// windows quote them), law names in prose, and the fit summaries and verdicts written with both.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "elaston/stats/force_law_comparison.h"
#include "elaston/stats/force_law_sampling.h"
#include "elaston/stats/force_laws.h"
#include "elaston/stats/format.h"
#include "elaston/stats/model_comparison.h"
#include "elaston/stats/rng.h"
#include "elaston/stats/sampling.h"

namespace es = elaston::stats;
using es::figureNumber;
using es::withError;

TEST(FigureText, NumbersAndValuesWithErrorsReadLikeAPaper) {
  EXPECT_EQ(figureNumber(31.6227766), "31.6");
  EXPECT_EQ(figureNumber(1000), "1000");
  EXPECT_EQ(figureNumber(0.01), "0.01");
  EXPECT_EQ(figureNumber(2.5e-7), "2.50e-07");
  EXPECT_EQ(figureNumber(std::nan("")), "nan");
  EXPECT_EQ(withError(81.5566, 3.41), "81.6 \u00b1 3.4");
  EXPECT_EQ(withError(11.7137, 0.462053), "11.71 \u00b1 0.46");
  EXPECT_EQ(withError(6660.4, 540), "6660 \u00b1 540");
  EXPECT_EQ(withError(0.75423, 0.00074), "0.75423 \u00b1 0.00074");
  EXPECT_EQ(withError(-5.8e-4, 2.8e-4), "(-5.8 \u00b1 2.8)e-04");
  EXPECT_EQ(withError(1.5e-7, 3e-9), "(1.500 \u00b1 0.030)e-07");
  EXPECT_EQ(withError(2.0e7, 3.3e5), "(2.000 \u00b1 0.033)e+07");
  // An error far above the value sets the scale.
  EXPECT_EQ(withError(1e-10, 1.0), "0.0 \u00b1 1.0");
  EXPECT_EQ(withError(2e-12, 3e-8), "(0.0 \u00b1 3.0)e-08");
  EXPECT_EQ(withError(0.0, 0.25), "0.00 \u00b1 0.25");
  // No usable error: the value alone.
  EXPECT_EQ(withError(81.5566, std::nan("")), "81.6");
  EXPECT_EQ(withError(81.5566, 0), "81.6");
  EXPECT_EQ(withError(81.5566, -1), "81.6");
}
TEST(FigureText, LawsAreNamedInProseAndByIdentifierInFiles) {
  EXPECT_STREQ(es::displayName(es::ModelKind::BoseEinstein), "Bose-Einstein");
  EXPECT_STREQ(es::toString(es::ModelKind::BoseEinstein), "BoseEinstein");
  EXPECT_STREQ(es::displayName(es::ForceLawKind::Mueth), "Mueth-Jaeger-Nagel");
  EXPECT_STREQ(es::toString(es::ForceLawKind::Mueth), "MuethJaegerNagel");
  EXPECT_STREQ(es::displayName(es::ForceLawKind::QModel), "q-model");
}

// The summaries are shown as they are (the window's fit tab, the reports): no code identifiers, no
// "+-", and the counts in the right number.
void expectProse(const std::string& text) {
  for (const char* id :
       {"BoseEinstein", "MaxwellBoltzmann", "MuethJaegerNagel", "QModel", "+-", "bootstrapGoodnessOfFit",
        "fitForceTail", "fitQModelMl", "fitRadjaiMl", "fitMuethMl"})
    EXPECT_EQ(text.find(id), std::string::npos) << id << " in: " << text;
}

TEST(FigureText, FitSummariesAreWrittenForPeople) {
  es::Rng rng(12);
  // Gamma(3/2) energies are MB's: MB (or its BE limit) is preferred and named in prose.
  const auto e = es::sampleMaxwellBoltzmann(es::MaxwellBoltzmannEnergy(2.0), 4000, rng);
  const auto c = es::compareModels(e);
  expectProse(c.summary);
  EXPECT_NE(c.summary.find(std::string("AICc prefers ") + es::displayName(c.bestByAicc)), std::string::npos)
      << c.summary;
  for (const auto& s : c.scores) expectProse(s.note);
  EXPECT_NE(c.scores[2].note.find(" \u00b1 "), std::string::npos) << c.scores[2].note;  // the fitted shape

  auto f = es::sampleQModel(es::QModelLaw(3.0), 3000, rng);
  f[0] = 0.0;  // one zero force: "1 zero force dropped"
  es::ForceLawOptions o;
  o.tail.threshold = 1.5;
  const auto fl = es::compareForceLaws(f, o);
  ASSERT_TRUE(fl.ok && fl.tailFitted) << fl.verdict;
  expectProse(fl.verdict);
  EXPECT_NE(fl.verdict.find(std::string("AICc prefers ") + es::displayName(fl.bestByAicc)), std::string::npos)
      << fl.verdict;
  EXPECT_NE(fl.verdict.find(" 1 zero force dropped."), std::string::npos) << fl.verdict;
  EXPECT_NE(fl.verdict.find("alpha = " + withError(fl.tail.alpha, fl.tail.alphaError)), std::string::npos)
      << fl.verdict;
}

TEST(FigureText, ALibraryMessageReadsAsAReason) {
  EXPECT_EQ(es::reasonText("fitForceTail: 5 forces lie above threshold 1 <F>"),
            "5 forces lie above threshold 1 <F>");
  EXPECT_EQ(es::reasonText("fitQModelMl: Newton on N did not converge"), "Newton on N did not converge");
  EXPECT_EQ(es::reasonText("stats::fit_x: bad"), "bad");
  // Prose with a colon is left alone: only a code identifier is taken off.
  for (const char* prose :
       {"note: this stays", "Tail not fitted: 5 forces", "k = 2: beta", "", "fitForceTail"})
    EXPECT_EQ(es::reasonText(prose), prose);
}

// A fit that cannot be made is explained without the library's function names: a tail above every force
// (the window's 7-sphere sample had 5 forces above <F> for 20 needed).
TEST(FigureText, AFailedTailFitIsExplainedInProse) {
  es::Rng rng(5);
  const auto f = es::sampleQModel(es::QModelLaw(3.0), 200, rng);
  es::ForceLawOptions o;
  o.tail.threshold = 4.0;
  o.tail.minTailPoints = 20;
  const auto c = es::compareForceLaws(f, o);
  ASSERT_TRUE(c.ok);
  ASSERT_FALSE(c.tailFitted);
  expectProse(c.verdict);
  EXPECT_NE(c.verdict.find("Tail not fitted: "), std::string::npos) << c.verdict;
  EXPECT_NE(c.verdict.find(" are needed (a lower threshold or more contacts)"), std::string::npos)
      << c.verdict;
}
