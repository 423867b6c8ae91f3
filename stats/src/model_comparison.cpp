// compareModels (model_comparison.h).
#include "elaston/stats/model_comparison.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "elaston/stats/format.h"
#include "validate.h"
#include "elaston/text/numbers.h"

namespace elaston::stats {
namespace {

ModelScore scoreOf(ModelKind model, bool ok, const FitQuality& q, std::string note) {
  ModelScore s;
  s.model = model;
  s.ok = ok;
  s.parameters = q.parameters;
  s.logLikelihood = q.logLikelihood;
  s.aicc = q.aicc;
  s.bic = q.bic;
  s.ks = q.ks;
  s.note = std::move(note);
  return s;
}

std::string fixed(double v, int digits) {
  return text::format("%.*f", digits, v);
}

}  // namespace

ModelComparison compareModels(std::span<const double> energies, const MlOptions& options) {
  ModelComparison c;
  c.boseEinstein = fitBoseEinsteinMl(energies, options);
  c.maxwellBoltzmann = fitMaxwellBoltzmannMl(energies, options);
  c.gamma = fitGammaMl(energies, options);
  c.beAtBoundary = c.boseEinstein.atBoundary;
  c.beDegenerateToMB = c.boseEinstein.degenerateToMB;

  std::string beNote = "k = 2 (beta, mu)";
  if (c.boseEinstein.atBoundary)
    beNote += "; mu at its bound 0- (still counted: the bound was reached by fitting), mu > " +
              detail::fmt(c.boseEinstein.muLowerLimit95) + " at 95%";
  if (c.boseEinstein.degenerateToMB)
    beNote +=
        "; BE indistinguishable from its MB limit (mu -> -inf): same likelihood as MB within 1.35, so "
        "AICc/BIC rightly charge BE for the extra parameter";
  if (!c.boseEinstein.ok) beNote += "; fit failed: " + reasonText(c.boseEinstein.message);
  std::string gNote = "k = 2 (shape, rate); MB is the special case shape = 3/2";
  if (c.gamma.ok)
    gNote += " (fitted shape " + withError(c.gamma.shape, c.gamma.shapeError) + ")";
  else
    gNote += "; fit failed: " + reasonText(c.gamma.message);
  c.scores.push_back(scoreOf(ModelKind::BoseEinstein, c.boseEinstein.ok, c.boseEinstein.quality, beNote));
  c.scores.push_back(scoreOf(ModelKind::MaxwellBoltzmann, c.maxwellBoltzmann.ok, c.maxwellBoltzmann.quality,
                             "k = 1 (beta)"));
  c.scores.push_back(scoreOf(ModelKind::Gamma, c.gamma.ok, c.gamma.quality, gNote));

  double minAicc = HUGE_VAL, minBic = HUGE_VAL;
  for (const ModelScore& s : c.scores) {
    if (!s.ok) continue;
    if (s.aicc < minAicc) {
      minAicc = s.aicc;
      c.bestByAicc = s.model;
    }
    if (s.bic < minBic) {
      minBic = s.bic;
      c.bestByBic = s.model;
    }
  }
  double wsum = 0.0;
  for (ModelScore& s : c.scores) {
    if (!s.ok) continue;
    s.deltaAicc = s.aicc - minAicc;
    s.deltaBic = s.bic - minBic;
    s.akaikeWeight = std::exp(-0.5 * s.deltaAicc);
    wsum += s.akaikeWeight;
  }
  double secondAicc = HUGE_VAL;
  for (ModelScore& s : c.scores) {
    if (!s.ok) continue;
    s.akaikeWeight /= wsum;
    if (s.model != c.bestByAicc) secondAicc = std::min(secondAicc, s.deltaAicc);
  }
  c.summary = std::string("AICc prefers ") + displayName(c.bestByAicc) +
              " (next model dAICc = " + fixed(secondAicc, 2) + "); BIC prefers " + displayName(c.bestByBic) +
              ".";
  if (c.beAtBoundary)
    c.summary += " The BE fit has mu at its bound 0-: report the one-sided limit, not an error.";
  if (c.beDegenerateToMB) c.summary += " The BE fit runs to mu -> -inf: BE adds nothing to MB on these data.";
  // KS distances with fitted parameters are not a test by themselves: their p-values need the parametric
  // bootstrap (bootstrapGoodnessOfFit), which the reports run and the live fits do not.
  c.summary += " KS distances (with the fitted parameters; p-values need a parametric bootstrap): BE " +
               fixed(c.scores[0].ks, 4) + ", MB " + fixed(c.scores[1].ks, 4) + ", gamma " +
               fixed(c.scores[2].ks, 4) + ".";
  return c;
}

}  // namespace elaston::stats
