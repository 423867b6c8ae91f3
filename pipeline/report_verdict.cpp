// The verdict on the letter's claim, computed from the study's fits: which pressures are fitted, the
// unbinned fits' and the letter's procedure's statements, and the pressure where our beta meets the
// letter's.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "pipeline/files.h"
#include "pipeline/report.h"
#include "pipeline/report_sections.h"

namespace elaston::pipeline {
using report_detail::plural;
using report_detail::significant;

namespace {
// "= 0.9358" for one value, "from 0.9221 to 0.9815" for a range.
std::string r2Range(double lo, double hi) {
  return lo == hi ? "= " + rSquaredHtml(lo) : "from " + rSquaredHtml(lo) + " to " + rSquaredHtml(hi);
}

// A count of pressures after "at": "none" for 0, so that "at 0" is not read as a pressure.
std::string atCount(std::size_t k) {
  return k == 0 ? "none" : std::to_string(k);
}

// "p = 10", "p = 10 and 31.6", "p = 10, 31.6 and 100".
std::string pressureList(const std::vector<double>& p) {
  std::string s = "p = ";
  for (std::size_t k = 0; k < p.size(); ++k)
    s += (k == 0 ? "" : k + 1 == p.size() ? " and " : ", ") + figureNumber(p[k]);
  return s;
}

// The letter's procedure on our contacts, law by law, over the fitted pressures: R^2 as found, how many
// fits are not usable and why, and what R^2 can say on these data.
std::string letterProcedureHtml(const StudyAnalysis& a, const std::vector<std::size_t>& fitted) {
  const auto& P = a.ensemble.pressures;
  const std::size_t n = fitted.size();
  struct Law {
    std::string name;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    std::size_t ok = 0;
    std::vector<double> failed, notRun;                // their pressures
    std::vector<double> undetermined, undeterminedR2;  // converged, parameters not determined
  };
  Law be, mb;
  be.name = "BE";
  mb.name = "MB";
  std::size_t muBelow = 0, both = 0, beHigher = 0;
  auto tally = [](Law& L, const stats::HistogramFit& f, double pressure) {
    if (f.ok) {
      ++L.ok;
      if (std::isfinite(f.rSquared)) L.lo = std::min(L.lo, f.rSquared), L.hi = std::max(L.hi, f.rSquared);
    } else if (f.message.empty()) {
      L.notRun.push_back(pressure);
    } else if (std::isfinite(f.rSquared)) {
      L.undetermined.push_back(pressure);  // converged (R^2 computed), parameters not determined
      L.undeterminedR2.push_back(f.rSquared);
    } else {
      L.failed.push_back(pressure);
    }
  };
  for (std::size_t i : fitted) {
    const auto& B = P[i].pooled.letterBe.forceFit;
    const auto& M = P[i].pooled.letterMb.forceFit;
    tally(be, B, P[i].pressure);
    tally(mb, M, P[i].pressure);
    if (B.ok && std::isfinite(B.mu) && std::isfinite(B.muError) && B.mu < -2 * B.muError) ++muBelow;
    if (B.ok && M.ok && std::isfinite(B.rSquared) && std::isfinite(M.rSquared)) {
      ++both;
      beHigher += B.rSquared > M.rSquared;
    }
  }
  auto lawText = [&](const Law& L) {
    std::string t = L.name + ": ";
    if (L.ok == 0)
      t += n == 1 ? "no usable fit" : "no usable fit at any of the " + plural(n, "pressure");
    else if (L.lo > L.hi)
      t += "usable at " + std::to_string(L.ok) + " of " + plural(n, "pressure") +
           " (R<sup>2</sup> not finite)";
    else
      t += "R<sup>2</sup> " + r2Range(L.lo, L.hi) + " (" + std::to_string(L.ok) + " of " +
           plural(n, "pressure") + ")";
    std::vector<std::string> why;
    if (!L.undetermined.empty()) {
      std::string r2;
      for (double r : L.undeterminedR2) r2 += (r2.empty() ? "" : ", ") + rSquaredHtml(r);
      why.push_back("at " + pressureList(L.undetermined) +
                    " it converged but its parameters are not determined (an error not finite, or above 10 "
                    "times its value; R<sup>2</sup> " +
                    r2 + ")");
    }
    if (!L.failed.empty()) why.push_back("at " + pressureList(L.failed) + " it did not converge");
    if (!L.notRun.empty())
      why.push_back("at " + pressureList(L.notRun) + " it could not be run (too few histogram bins)");
    for (std::size_t k = 0; k < why.size(); ++k)
      t += (k > 0       ? ", "
            : L.ok == 0 ? " (ok = 0 in fits.csv): "
                        : "; at the others, ok = 0 in fits.csv: ") +
           why[k];
    return t + ".";
  };
  std::string h =
      "The letter's own procedure (weighted least squares on the force histogram) on our contacts: " +
      lawText(be) + " " + lawText(mb);
  if (be.ok)
    h += " The BE fit gives a mu more than 2 standard errors below 0 at " + std::to_string(muBelow) +
         " of the " + plural(be.ok, "pressure") + " where it is usable.";
  if (be.ok == n && mb.ok == n && be.lo <= be.hi && mb.lo <= mb.hi && std::min(be.lo, mb.lo) >= 0.99)
    h += " Both laws reach R<sup>2</sup> &ge; 0.99 at every pressure, so R<sup>2</sup> does not discriminate "
         "between them here.";
  else if (both)
    h += " Where both fits are usable (" + plural(both, "pressure") +
         "), BE has the higher R<sup>2</sup> at " + std::to_string(beHigher) + ".";

  // The same laws with every bin weighing the same: the fits that maximise R^2. Can any weighting reach
  // the letter's 0.999, and how much does a least-squares beta depend on the weights?
  Law beU, mbU;
  std::size_t reaches = 0, compared = 0;
  double maxShift = 0.0;
  for (std::size_t i : fitted) {
    const auto& U = P[i].pooled.letterBeUnweighted.forceFit;
    const auto& B = P[i].pooled.letterBe.forceFit;
    tally(beU, U, P[i].pressure);
    tally(mbU, P[i].pooled.letterMbUnweighted.forceFit, P[i].pressure);
    if (U.ok && std::isfinite(U.rSquared)) reaches += U.rSquared >= 0.9985;  // 0.999 to 3 decimals
    if (U.ok && B.ok && B.beta > 0) {
      ++compared;
      maxShift = std::max(maxShift, std::fabs(U.beta / B.beta - 1.0));
    }
  }
  if (beU.ok && beU.lo <= beU.hi) {
    h += " With every bin weighing the same (unweighted least squares, the fit that maximises "
         "R<sup>2</sup>; rows <code>letter_histogram_unweighted</code> in fits.csv), BE reaches "
         "R<sup>2</sup> " +
         r2Range(beU.lo, beU.hi) + " (" + std::to_string(beU.ok) + " of " + plural(n, "pressure") + ")";
    if (mbU.ok && mbU.lo <= mbU.hi) h += ", MB " + r2Range(mbU.lo, mbU.hi);
    h += ": the letter's R<sup>2</sup> = 0.999 is reached at " +
         (reaches == 0 ? "none" : std::to_string(reaches)) + " of them.";
    if (compared)
      h += " The unweighted BE beta differs from the weighted one by up to " +
           significant(100.0 * maxShift, 2) + "%: a least-squares beta depends on how the bins are weighted.";
  }
  return h + " The table below gives R<sup>2</sup> for both laws.";
}
}  // namespace

bool pressureFitted(const stats::PressureAnalysis& p) {
  return p.pooled.ok;
}

std::size_t fittedPressureCount(const StudyAnalysis& a) {
  std::size_t n = 0;
  for (const auto& p : a.ensemble.pressures) n += pressureFitted(p) ? 1 : 0;
  return n;
}

std::string notFittedReason(const stats::PressureAnalysis& p) {
  std::string s = plural(p.pooled.contacts, "contact") + " with E > 0";
  if (p.pooled.droppedZeroEnergies)
    s += " (" + std::to_string(p.pooled.droppedZeroEnergies) + " at E = 0 left out)";
  s += " from " + plural(p.samples, "sample");
  if (p.pooled.contacts < stats::kMinMlSamples)
    s += "; the unbinned fits need at least " + std::to_string(stats::kMinMlSamples);
  else if (!p.pooled.message.empty())
    s += "; " + p.pooled.message;
  return s;
}

std::string verdictHtml(const StudyAnalysis& a) {
  const auto& P = a.ensemble.pressures;
  std::vector<std::size_t> fitted, left;
  for (std::size_t i = 0; i < P.size(); ++i) (pressureFitted(P[i]) ? fitted : left).push_back(i);
  const std::size_t n = fitted.size();
  auto leftOut = [&] {
    std::string h = "<ul>\n";
    for (std::size_t i : left) {
      h += "<li>p = " + figureNumber(P[i].pressure) + ": " + htmlText(notFittedReason(P[i]));
      if (!P[i].pooled.letterMessage.empty()) h += "; " + htmlText(P[i].pooled.letterMessage);
      h += ".</li>\n";
    }
    return h + "</ul>\n";
  };
  if (n == 0) {
    // Nothing to judge: say what there was and what is needed, and draw no conclusion.
    return "<p><b>Nothing could be fitted</b>: " +
           std::string(P.size() == 1 ? "the one pressure has no usable fit"
                                     : "none of the " + plural(P.size(), "pressure") + " has a usable fit") +
           ", so this run draws no verdict on the letter's claim and names no law.</p>\n" + leftOut() +
           "<p>More contacts per pressure come from larger samples (<code>sample.lx</code>, "
           "<code>sample.ly</code>, "
           "<code>sample.lz</code>, <code>sample.keep</code>) or more samples per pressure "
           "(<code>sweep.samples</code>).</p>";
  }
  // Every count below is over the fitted pressures only.
  const std::string ofN =
      " of " + (left.empty() ? plural(n, "pressure")
                             : std::to_string(n) + (n == 1 ? " fitted pressure" : " fitted pressures"));
  std::size_t atBound = 0, degenerate = 0, beBest = 0, mbBest = 0, gammaBest = 0, supportive = 0, fl = 0;
  std::map<std::string, std::size_t> forceBest;
  double minW = HUGE_VAL, maxW = -HUGE_VAL;
  for (std::size_t i : fitted) {
    const auto& ml = P[i].pooled.ml;
    atBound += ml.boseEinstein.atBoundary;
    degenerate += ml.boseEinstein.degenerateToMB;
    beBest += ml.bestByAicc == stats::ModelKind::BoseEinstein;
    mbBest += ml.bestByAicc == stats::ModelKind::MaxwellBoltzmann;
    gammaBest += ml.bestByAicc == stats::ModelKind::Gamma;
    supportive += ml.bestByAicc == stats::ModelKind::BoseEinstein && !ml.boseEinstein.atBoundary &&
                  !ml.boseEinstein.degenerateToMB;
    for (auto& sc : ml.scores)
      if (sc.model == stats::ModelKind::BoseEinstein && std::isfinite(sc.akaikeWeight))
        minW = std::min(minW, sc.akaikeWeight), maxW = std::max(maxW, sc.akaikeWeight);
    if (i < a.extras.size() && a.extras[i].forceLaws.ok) {
      ++fl;
      ++forceBest[stats::displayName(a.extras[i].forceLaws.bestByAicc)];
    }
  }
  std::string h = "<ul>\n";
  if (!left.empty())
    h += "<li>Left out: " + std::to_string(left.size()) + " of " + plural(P.size(), "pressure") +
         (left.size() == 1 ? " has" : " have") + " no usable fit; the statements below count the " +
         std::to_string(n) + (n == 1 ? " fitted pressure" : " fitted pressures") + " only." + leftOut() +
         "</li>\n";
  h += "<li>Unbinned maximum likelihood: at " + std::to_string(atBound) + ofN +
       " the Bose-Einstein fit of the energies runs to its bound mu &rarr; 0&minus; (mu = 0 is the "
       "largest value the law allows); at " +
       atCount(degenerate) + " it runs to the Maxwell-Boltzmann limit mu &rarr; &minus;&infin;. ";
  if (atBound == n)
    h += "The data do not support a finite negative mu such as the letter's &minus;0.0056 &plusmn; 0.0009.";
  h += "</li>\n<li>Preferred energy law by AICc (BE, MB, free-shape gamma): BE at " + atCount(beBest) +
       ", MB at " + atCount(mbBest) + ", gamma at " + std::to_string(gammaBest) + ofN;
  if (minW <= maxW)
    h += minW == maxW ? "; the Akaike weight of BE is " + significant(minW, 2)
                      : "; the Akaike weight of BE ranges from " + significant(minW, 2) + " to " +
                            significant(maxW, 2);
  h += ".</li>\n<li>" + letterProcedureHtml(a, fitted) + "</li>\n";
  if (fl) {
    h += "<li>Force laws (f = F/&lt;F&gt;, maximum likelihood, AICc): preferred ";
    bool first = true;
    for (auto& [name, k] : forceBest) {
      h += (first ? "" : ", ") + name + " at " + std::to_string(k);
      first = false;
    }
    h += " of " + plural(fl, "pressure") + " where they could be compared.</li>\n";
  }
  h += "</ul>\n<p>";
  const std::string letterLaw =
      "the Bose-Einstein law as the letter states it (preferred, with a finite negative mu)";
  if (supportive == n) {
    h += "On these data " + letterLaw + " is borne out at " +
         (n == 1 ? "the fitted pressure" : "every fitted pressure") +
         ": AICc prefers BE, and its mu is neither at the bound 0&minus; nor at the MB limit.";
  } else {
    h += "On these data " + letterLaw + " is not borne out at " +
         (supportive == 0
              ? std::string(n == 1 ? "the fitted pressure"
                                   : "any of the " + std::to_string(n) + " fitted pressures")
              : std::to_string(n - supportive) + ofN + " (it holds at " + std::to_string(supportive) + ")") +
         ":";
    std::string why;
    auto add = [&](std::size_t k, const std::string& what) {
      if (k) why += (why.empty() ? " " : "; ") + std::string("at ") + std::to_string(k) + " " + what;
    };
    add(atBound, "the BE fit's mu is at its bound 0&minus;");
    add(degenerate, "BE reduces to its MB limit");
    add(mbBest, "AICc prefers MB");
    add(gammaBest, "AICc prefers the gamma law");
    h += why + ".";
  }
  h += " These statements are computed from the fits of this run (" + std::to_string(n) + " of " +
       plural(P.size(), "pressure") + " fitted), not written in advance.</p>";
  return h;
}

double letterBetaPressure(const StudyAnalysis& a) {
  std::vector<std::pair<double, double>> pb;  // (p, beta of the letter's procedure), usable fits only
  for (const auto& p : a.ensemble.pressures) {
    const auto& L = p.pooled.letterBe.forceFit;
    if (L.ok && L.beta > 0 && p.pressure > 0) pb.emplace_back(p.pressure, L.beta);
  }
  std::sort(pb.begin(), pb.end());
  const double target = std::log(LetterValues::beta);
  for (std::size_t k = 0; k + 1 < pb.size(); ++k) {
    const double b0 = std::log(pb[k].second), b1 = std::log(pb[k + 1].second);
    if ((b0 - target) * (b1 - target) > 0 || b0 == b1) continue;
    const double u = (target - b0) / (b1 - b0);
    return std::exp(std::log(pb[k].first) + u * (std::log(pb[k + 1].first) - std::log(pb[k].first)));
  }
  for (const auto& [p, b] : pb)
    if (b == LetterValues::beta) return p;
  return std::numeric_limits<double>::quiet_NaN();
}

std::string letterPressureHtml(const StudyAnalysis& a) {
  const double p = letterBetaPressure(a);
  if (std::isfinite(p))
    return "here at p &asymp; " + significant(p, 2) +
           " (interpolated on logarithmic axes between the two pressures whose beta brackets 5.13), the "
           "pressure the letter's figure would correspond to in our units.";
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& q : a.ensemble.pressures)
    if (q.pooled.letterBe.forceFit.ok) {
      lo = std::min(lo, q.pooled.letterBe.forceFit.beta);
      hi = std::max(hi, q.pooled.letterBe.forceFit.beta);
    }
  if (lo > hi) return "no pressure of this run has a usable least-squares fit to place it.";
  return "our betas run from " + significant(lo, 3) + " to " + significant(hi, 3) +
         ", so no pressure of this run corresponds to the letter's 5.13.";
}

}  // namespace elaston::pipeline
