// compareForceLaws (force_law_comparison.h).
#include "elaston/stats/force_law_comparison.h"

#include <cmath>
#include <string>
#include <vector>

#include "elaston/stats/errors.h"
#include "elaston/stats/format.h"
#include "validate.h"
#include "elaston/text/numbers.h"

namespace elaston::stats {
namespace {

std::string num(double v, int digits = 4) {
  if (!std::isfinite(v)) return detail::fmt(v);
  return text::format("%.*g", digits, v);
}

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return detail::fmt(v);
  return text::format("%.*f", digits, v);
}

ForceLawScore rowOf(ForceLawKind law, bool ok, const std::string& message, const FitQuality& q,
                    double lawMean) {
  ForceLawScore s;
  s.law = law;
  s.name = toString(law);
  s.ok = ok;
  s.message = message;
  s.parameters = parameterCount(law);
  s.parametersWithUnit = s.parameters + (dependsOnForceUnit(law) ? 1 : 0);
  s.logLikelihood = q.logLikelihood;
  s.aicc = q.aicc;
  s.bic = q.bic;
  s.ks = q.ks;
  s.lawMean = lawMean;
  return s;
}

ForceLawScore boseEinsteinRow(const BoseEinsteinForceFit& fit, double meanForce, double kn) {
  const BoseEinsteinMlFit& m = fit.ml;
  ForceLawScore s = rowOf(ForceLawKind::BoseEinstein, fit.ok, fit.message, fit.quality, fit.lawMean);
  s.estimates = {{"beta~", m.beta, m.betaError}, {"mu~", m.mu, m.muError}};
  std::string note =
      "P(f) ~ f^2 / (exp(beta~ (f^2 - mu~)) - 1), beta~ = beta <F>^2/(2 Kn), mu~ = 2 Kn mu/<F>^2";
  if (fit.ok && std::isfinite(kn)) {
    const double unit = meanForce * meanForce / (2.0 * kn);  // energy of a contact carrying <F>
    s.estimates.push_back({"beta", m.beta / unit, m.betaError / unit});
    s.estimates.push_back({"mu", m.mu * unit, m.muError * unit});
    note += "; beta, mu in energy units for Kn = " + num(kn);
  }
  if (m.atBoundary)
    note += "; mu~ at its bound 0- (k = 2 still counted), mu~ > " + num(m.muLowerLimit95) + " at 95%";
  if (m.degenerateToMB)
    note += "; indistinguishable from its MB limit mu -> -inf: BE adds nothing to MB here";
  s.note = note;
  return s;
}

ForceLawScore maxwellBoltzmannRow(const MaxwellBoltzmannForceFit& fit, double meanForce, double kn) {
  ForceLawScore s = rowOf(ForceLawKind::MaxwellBoltzmann, fit.ok, fit.message, fit.quality, fit.lawMean);
  s.estimates = {{"beta~", fit.ml.beta, fit.ml.betaError}};
  s.note = "P(f) ~ f^2 exp(-beta~ f^2), the limit mu -> -inf of BE (so BE vs MB is not a chi2_1 test)";
  if (fit.ok && std::isfinite(kn)) {
    const double unit = meanForce * meanForce / (2.0 * kn);
    s.estimates.push_back({"beta", fit.ml.beta / unit, fit.ml.betaError / unit});
  }
  return s;
}

ForceLawScore radjaiRow(const RadjaiFit& fit) {
  ForceLawScore s = rowOf(ForceLawKind::Radjai, fit.ok, fit.message, fit.quality, fit.lawMean);
  s.estimates = {{"a", fit.a, fit.aError}, {"b", fit.b, fit.bError}};
  s.note = "P(f) ~ f^-a below f = 1 (the mean force), exp(b (1 - f)) above; " + std::to_string(fit.below) +
           " values below the break; law's own mean " + num(fit.lawMean);
  return s;
}

ForceLawScore qModelRow(const QModelFit& fit) {
  ForceLawScore s = rowOf(ForceLawKind::QModel, fit.ok, fit.message, fit.quality, 1.0);
  s.estimates = {{"N", fit.n, fit.nError}};
  s.note =
      "gamma law of shape N and rate N (mean 1 by construction); on F the gamma law whose ML scale is "
      "the sample mean";
  return s;
}

ForceLawScore muethRow(const MuethFit& fit) {
  ForceLawScore s = rowOf(ForceLawKind::Mueth, fit.ok, fit.message, fit.quality, fit.lawMean);
  s.estimates = {{"b", fit.b, fit.bError}, {"c", fit.c, fit.cError}, {"a", fit.a, fit.aError}};
  s.note = "P(f) = a (1 - b exp(-f^2)) exp(-c f), a derived from (b, c) (not counted); law's own mean " +
           num(fit.lawMean);
  if (fit.bAtBound) s.note += "; b at its bound 1 (P(0) = 0; k = 2 still counted), bError not given";
  return s;
}

struct Ranking {
  int best = -1, runnerUp = -1;
};

// Best and second-best ok rows by a criterion given per row.
template <class Criterion>
Ranking rank(const std::vector<ForceLawScore>& rows, Criterion&& crit) {
  Ranking r;
  for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
    if (!rows[i].ok || !std::isfinite(crit(rows[i]))) continue;
    if (r.best < 0 || crit(rows[i]) < crit(rows[r.best])) {
      r.runnerUp = r.best;
      r.best = i;
    } else if (r.runnerUp < 0 || crit(rows[i]) < crit(rows[r.runnerUp])) {
      r.runnerUp = i;
    }
  }
  return r;
}

void validateOptions(const ForceLawOptions& o) {
  constexpr const char* where = "compareForceLaws";
  if (!std::isnan(o.kn)) detail::requirePositive(where, "options.kn", o.kn);
  if (o.fitTail) {
    detail::requirePositive(where, "options.tail.threshold", o.tail.threshold);
    if (!(std::isfinite(o.tail.prefactorPower) && o.tail.prefactorPower > -1.0))
      detail::fail(where, "options.tail.prefactorPower = " + detail::fmt(o.tail.prefactorPower) +
                              " is invalid; accepted: finite and > -1");
  }
}

}  // namespace

const char* toString(ForceLawKind law) {
  switch (law) {
    case ForceLawKind::BoseEinstein:
      return "BoseEinstein";
    case ForceLawKind::MaxwellBoltzmann:
      return "MaxwellBoltzmann";
    case ForceLawKind::Radjai:
      return "Radjai";
    case ForceLawKind::QModel:
      return "QModel";
    case ForceLawKind::Mueth:
      return "MuethJaegerNagel";
  }
  return "?";
}

int parameterCount(ForceLawKind law) {
  return (law == ForceLawKind::MaxwellBoltzmann || law == ForceLawKind::QModel) ? 1 : 2;
}

bool dependsOnForceUnit(ForceLawKind law) {
  return law == ForceLawKind::Radjai || law == ForceLawKind::QModel || law == ForceLawKind::Mueth;
}

ForceLawComparison compareForceLaws(std::span<const double> forces, const ForceLawOptions& options) {
  constexpr const char* where = "compareForceLaws";
  validateOptions(options);
  ForceLawComparison c;
  std::vector<double> used;
  used.reserve(forces.size());
  for (std::size_t i = 0; i < forces.size(); ++i) {
    const double v = forces[i];
    if (!(std::isfinite(v) && v >= 0.0))
      detail::fail(where, "forces[" + std::to_string(i) + "] = " + detail::fmt(v) +
                              " is invalid; accepted: finite and >= 0");
    if (v == 0.0)
      ++c.droppedZeroForces;
    else
      used.push_back(v);
  }
  detail::requirePositiveSample(where, "forces > 0", used, kMinMlSamples);
  c.n = used.size();
  double sum = 0.0;
  for (double v : used) sum += v;
  c.meanForce = sum / static_cast<double>(used.size());
  std::vector<double> f(used.size());
  for (std::size_t i = 0; i < used.size(); ++i) f[i] = used[i] / c.meanForce;

  c.boseEinstein = fitBoseEinsteinInF(f, options.ml);
  c.maxwellBoltzmann = fitMaxwellBoltzmannInF(f, options.ml);
  c.radjai = fitRadjaiMl(f, options.ml);
  c.qModel = fitQModelMl(f, options.ml);
  c.mueth = fitMuethMl(f, options.ml);
  c.scores = {boseEinsteinRow(c.boseEinstein, c.meanForce, options.kn),
              maxwellBoltzmannRow(c.maxwellBoltzmann, c.meanForce, options.kn), radjaiRow(c.radjai),
              qModelRow(c.qModel), muethRow(c.mueth)};

  const Ranking byAicc = rank(c.scores, [](const ForceLawScore& s) { return s.aicc; });
  const Ranking byBic = rank(c.scores, [](const ForceLawScore& s) { return s.bic; });
  const Ranking byUnit = rank(
      c.scores, [&](const ForceLawScore& s) { return aicc(s.logLikelihood, s.parametersWithUnit, c.n); });
  c.ok = byAicc.best >= 0;
  std::string failed;
  for (const ForceLawScore& s : c.scores)
    if (!s.ok)
      failed += std::string(" Not fitted: ") + displayName(s.law) + " (" + reasonText(s.message) + ").";
  if (!c.ok) {
    c.verdict = "No law could be fitted." + failed;
    return c;
  }
  const ForceLawScore& best = c.scores[byAicc.best];
  double wsum = 0.0;
  for (ForceLawScore& s : c.scores) {
    if (!s.ok) continue;
    s.deltaAicc = s.aicc - best.aicc;
    s.deltaBic = s.bic - c.scores[byBic.best].bic;
    s.akaikeWeight = std::exp(-0.5 * s.deltaAicc);
    wsum += s.akaikeWeight;
  }
  for (ForceLawScore& s : c.scores)
    if (s.ok) s.akaikeWeight /= wsum;
  c.bestByAicc = best.law;
  c.bestByBic = c.scores[byBic.best].law;
  c.robustToUnitCount = byUnit.best == byAicc.best;

  std::string v = std::string("AICc prefers ") + displayName(best.law);
  if (byAicc.runnerUp >= 0) {
    const ForceLawScore& second = c.scores[byAicc.runnerUp];
    c.runnerUp = second.law;
    c.margin = second.deltaAicc;
    c.strength = c.margin > 10.0 ? "decisive" : (c.margin >= 2.0 ? "positive" : "not decisive");
    v += std::string(" over ") + displayName(second.law) + " (next best) by dAICc = " + fixed(c.margin, 1) +
         " (evidence ratio 10^" + fixed(0.5 * c.margin / std::log(10.0), 1) + ", Akaike weight " +
         fixed(best.akaikeWeight, 3) + "): " + c.strength + ".";
  } else {
    c.runnerUp = best.law;
    c.strength = "not decisive";
    v += ", the only law that could be fitted.";
  }
  const ForceLawScore& bestBic = c.scores[byBic.best];
  v += byBic.best == byAicc.best ? std::string(" BIC agrees")
                                 : std::string(" BIC prefers ") + displayName(bestBic.law) + " instead";
  if (byBic.runnerUp >= 0) v += " (next dBIC = " + fixed(c.scores[byBic.runnerUp].deltaBic, 1) + ")";
  v += ".";
  if (std::isfinite(best.ks))
    v += std::string(" KS distance of ") + displayName(best.law) + ": " + num(best.ks, 3) + ".";
  v += c.robustToUnitCount
           ? std::string(
                 " Counting <F> as a parameter of the q-model, Radjai and Mueth laws (their shapes refer "
                 "to it) leaves the preference unchanged.")
           : std::string(
                 " Caution: counting <F> as a parameter of the q-model, Radjai and Mueth laws (their "
                 "shapes refer to it) would make ") +
                 displayName(c.scores[byUnit.best].law) + " the preferred law.";
  if (c.boseEinstein.ml.atBoundary) v += " BE: mu~ at its bound 0-.";
  if (c.boseEinstein.ml.degenerateToMB) v += " BE: indistinguishable from MB.";
  if (c.mueth.bAtBound) v += " Mueth: b at its bound 1.";
  v += failed;
  if (c.droppedZeroForces > 0)
    v += " " + std::to_string(c.droppedZeroForces) +
         (c.droppedZeroForces == 1 ? " zero force dropped." : " zero forces dropped.");

  if (options.fitTail) {
    try {
      c.tail = fitForceTail(used, options.tail);
      c.tailFitted = c.tail.ok;
      c.tailMessage = c.tail.message;
    } catch (const InvalidInput& e) {
      c.tailMessage = e.what();
    }
    if (c.tailFitted)
      v += " Tail (apart from the table: a conditional law on f > " + num(options.tail.threshold) +
           "): alpha = " + withError(c.tail.alpha, c.tail.alphaError) +
           ", k = " + withError(c.tail.c, c.tail.cError) + " from " + std::to_string(c.tail.nTail) +
           " values.";
    else
      v += " Tail not fitted: " + reasonText(c.tailMessage);
  }
  c.verdict = v;
  return c;
}

}  // namespace elaston::stats
