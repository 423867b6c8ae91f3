#include "pipeline/report.h"

#include <QDateTime>
#include <cmath>
#include <map>

#include "pipeline/files.h"

#ifndef ELASTON_VERSION
#define ELASTON_VERSION "unknown"
#endif

namespace elaston::pipeline {
namespace {
std::string esc(const std::string& s) {
  std::string r;
  for (char c : s) {
    if (c == '<')
      r += "&lt;";
    else if (c == '>')
      r += "&gt;";
    else if (c == '&')
      r += "&amp;";
    else if (c == '"')
      r += "&quot;";
    else
      r += c;
  }
  return r;
}
// A value with its standard error as a paper gives it (the error to two significant digits, the value
// to the same place: withError); a value without a usable error keeps brief's six digits.
std::string pm(double v, double e) {
  if (!std::isfinite(v)) return "&ndash;";
  if (!(std::isfinite(e) && e > 0)) return brief(v);
  std::string s = withError(v, e);
  const std::string plusMinus = "\u00b1";
  if (const auto at = s.find(plusMinus); at != std::string::npos) s.replace(at, plusMinus.size(), "&plusmn;");
  return s;
}
}  // namespace

std::string verdictHtml(const StudyAnalysis& a) {
  const auto& P = a.ensemble.pressures;
  std::size_t n = 0, atBound = 0, degenerate = 0, beBest = 0, mbBest = 0, gammaBest = 0, letterMuOk = 0,
              fl = 0;
  std::map<std::string, std::size_t> forceBest;
  double minW = 1, maxW = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const auto& ml = P[i].pooled.ml;
    if (!P[i].pooled.ok) continue;
    ++n;
    atBound += ml.boseEinstein.atBoundary;
    degenerate += ml.boseEinstein.degenerateToMB;
    beBest += ml.bestByAicc == stats::ModelKind::BoseEinstein;
    mbBest += ml.bestByAicc == stats::ModelKind::MaxwellBoltzmann;
    gammaBest += ml.bestByAicc == stats::ModelKind::Gamma;
    for (auto& sc : ml.scores)
      if (sc.model == stats::ModelKind::BoseEinstein && std::isfinite(sc.akaikeWeight))
        minW = std::min(minW, sc.akaikeWeight), maxW = std::max(maxW, sc.akaikeWeight);
    const auto& L = P[i].pooled.letterBe.forceFit;
    // The letter's mu is finite and negative, more than 2 sigma from 0.
    if (L.ok && std::isfinite(L.mu) && std::isfinite(L.muError) && L.mu < -2 * L.muError) ++letterMuOk;
    if (i < a.extras.size() && a.extras[i].forceLaws.ok) {
      ++fl;
      ++forceBest[stats::toString(a.extras[i].forceLaws.bestByAicc)];
    }
  }
  std::string h = "<ul>\n";
  h += "<li>Unbinned maximum likelihood: at " + std::to_string(atBound) + " of " + std::to_string(n) +
       " pressures the Bose-Einstein fit of the energies runs to its bound mu &rarr; 0&minus; (mu = 0 is the "
       "largest value the law allows); at " +
       std::to_string(degenerate) + " it runs to the Maxwell-Boltzmann limit mu &rarr; &minus;&infin;. ";
  if (atBound == n && n > 0)
    h += "The data do not support a finite negative mu such as the letter's &minus;0.0056 &plusmn; 0.0009.";
  h += "</li>\n<li>Preferred energy law by AICc (BE, MB, free-shape gamma): BE at " + std::to_string(beBest) +
       ", MB at " + std::to_string(mbBest) + ", gamma at " + std::to_string(gammaBest) + " of " +
       std::to_string(n) + " pressures; the Akaike weight of BE ranges from " + brief(minW) + " to " +
       brief(maxW) + ".</li>\n";
  h += "<li>The letter's own procedure (weighted least squares on the force histogram) on our contacts gives "
       "a "
       "mu more than 2 standard errors below 0 at " +
       std::to_string(letterMuOk) + " of " + std::to_string(n) +
       " pressures. Its R<sup>2</sup> is close to 1 whatever the law, so it does not discriminate between "
       "laws "
       "(the table below gives it for BE and MB).</li>\n";
  if (fl) {
    h += "<li>Force laws (f = F/&lt;F&gt;, maximum likelihood, AICc): preferred ";
    bool first = true;
    for (auto& [name, k] : forceBest) {
      h += (first ? "" : ", ") + name + " at " + std::to_string(k);
      first = false;
    }
    h += " of " + std::to_string(fl) + " pressures.</li>\n";
  }
  h += "</ul>\n<p>" +
       std::string(
           beBest == n && atBound < n
               ? "On these data the Bose-Einstein law is preferred at every pressure."
               : "On these data the Bose-Einstein law, as the letter states it (finite negative mu), is not "
                 "borne out: where BE fits, it does so at its mu = 0 boundary, and other laws are preferred "
                 "at the pressures listed above.") +
       " These statements are computed from the fits of this run, not written in advance.</p>";
  return h;
}

std::string compareWithLetter(double ours, double oursError, double letter, double letterError) {
  if (!std::isfinite(ours)) return "not available (the fit did not converge)";
  if (!std::isfinite(oursError) || oursError > std::fabs(ours))
    return "uninformative: our error (" + brief(oursError) + ") exceeds the value";
  const double s =
      std::sqrt((std::isfinite(oursError) ? oursError * oursError : 0.0) + letterError * letterError);
  const double z = (ours - letter) / s;
  char b[160];
  std::snprintf(b, sizeof b, "%+.1f combined standard errors from the letter (%s)", z,
                std::fabs(z) < 2 ? "consistent" : (std::fabs(z) < 5 ? "in tension" : "disagrees"));
  return b;
}

std::string reportHtml(const Experiment& e, const SweepResult& sweep, const StudyAnalysis& a,
                       const std::vector<NamedFigure>& figures, const std::vector<std::string>& extraImages,
                       const std::vector<std::string>& notes, const std::string& speedErrorCsv) {
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Elaston Workbench report: " +
       esc(e.name) +
       "</title>\n<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;line-height:1.45}"
       "table{border-collapse:collapse;margin:1em 0;font-size:0.92em}td,th{border:1px solid #bbb;padding:3px "
       "7px;"
       "text-align:right}th{background:#eef}td.l,th.l{text-align:left}img{max-width:100%;border:1px solid "
       "#ddd}"
       ".verdict{background:#f6f6e8;padding:0.6em 1em;border-left:4px solid #c90}</style></head><body>\n";
  h += "<h1>Elaston Workbench report: " + esc(e.name) + "</h1>\n";
  double secs = 0;
  std::int64_t steps = 0;
  for (auto& r : sweep.records) secs += r.wallSeconds, steps += r.steps;
  h += "<p>Program " ELASTON_VERSION ", written " +
       QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString() + ". " +
       std::to_string(sweep.records.size()) + " samples (" + std::to_string(a.used.size()) +
       " at static equilibrium and analysed, " + std::to_string(a.excluded.size()) + " excluded); " +
       std::to_string(steps) + " steps, " + brief(secs) +
       " s of simulation in all. Every parameter is in <code>experiment.json</code>; one row per sample in "
       "<code>summary.csv</code>; every fit in <code>fits.csv</code>; the data behind each figure in "
       "<code>histograms/</code>.</p>\n";

  // ---- The verdict, in plain words, computed from the fits below ----
  const auto& P = a.ensemble.pressures;
  h += "<h2>Verdict on the letter's claim</h2>\n" + verdictHtml(a) + "\n";

  // ---- The letter's numbers beside ours ----
  h +=
      "<h2>Our numbers beside the letter's</h2>\n<p>The letter fits the force histogram by least squares and "
      "quotes beta = 5.13 &plusmn; 0.12, mu = &minus;0.0056 &plusmn; 0.0009, R<sup>2</sup> = 0.999. It does "
      "not "
      "state the pressure of that figure (a mean elaston energy of about 0.18 suggests p of order 50 at d = "
      "1, "
      "Kn = 1e4: an inference). Below, per pressure: the letter's procedure on our pooled contacts (weighted "
      "least squares on the force histogram), the unbinned maximum-likelihood fit of the energies, and which "
      "energy law the data prefer.</p>\n";
  h += "<table><tr><th>p</th><th>samples</th><th>contacts</th><th>beta (letter's procedure)</th>"
       "<th>mu (letter's procedure)</th><th>R<sup>2</sup></th><th>beta (ML)</th><th>mu (ML)</th>"
       "<th class=l>preferred energy law (AICc)</th><th class=l>beta against the letter's 5.13</th></tr>\n";
  h += "<tr><td>letter</td><td>8</td><td>&ndash;</td><td>5.13 &plusmn; 0.12</td><td>&minus;0.0056 &plusmn; "
       "0.0009</td><td>0.999</td><td>&ndash;</td><td>&ndash;</td><td class=l>BE "
       "(claimed)</td><td></td></tr>\n";
  for (const auto& p : P) {
    const auto& L = p.pooled.letterBe.forceFit;
    const auto& b = p.pooled.ml.boseEinstein;
    std::string muMl =
        b.atBoundary ? "0&minus; (at bound; &gt; " + brief(b.muLowerLimit95) + ")" : pm(b.mu, b.muError);
    h += "<tr><td>" + brief(p.pressure) + "</td><td>" + std::to_string(p.samples) + "</td><td>" +
         std::to_string(p.pooled.contacts) + "</td><td>" + pm(L.beta, L.betaError) + "</td><td>" +
         pm(L.mu, L.muError) + "</td><td>" + brief(L.rSquared) + "</td><td>" + pm(b.beta, b.betaError) +
         "</td><td>" + muMl + "</td><td class=l>" +
         (p.pooled.ok ? stats::toString(p.pooled.ml.bestByAicc) : "&ndash;") + "</td><td class=l>" +
         compareWithLetter(L.beta, L.betaError, LetterValues::beta, LetterValues::betaError) + "</td></tr>\n";
  }
  h += "</table>\n";
  h +=
      "<p>beta scales with the pressure (beta ~ 1/&lt;E&gt;), so a single beta can only be compared at the "
      "letter's (unstated) pressure. mu is the sharper test: the letter's mu &lt; 0 with a small error would "
      "mean the BE law is preferred over its mu &rarr; 0&minus; limit.</p>\n";

  // Verdicts
  h += "<h2>Model comparison</h2>\n";
  for (std::size_t i = 0; i < P.size(); ++i) {
    h += "<h3>p = " + brief(P[i].pressure) + "</h3>\n<p class=verdict><b>Energies:</b> " +
         esc(P[i].pooled.ml.summary) + "</p>\n";
    const auto& fl = a.extras[i].forceLaws;
    if (fl.ok) {
      h += "<p class=verdict><b>Forces:</b> " + esc(fl.verdict) + "</p>\n";
      h += "<table><tr><th class=l>force law (f = F/&lt;F&gt;)</th><th>k</th><th class=l>parameters</th>"
           "<th>ln L</th><th>AICc</th><th>&Delta;AICc</th><th>BIC</th><th>Akaike "
           "weight</th><th>KS</th></tr>\n";
      for (auto& s : fl.scores) {
        std::string params;
        for (auto& q : s.estimates)
          params += (params.empty() ? "" : ", ") + esc(q.name) + " = " + pm(q.value, q.error);
        h += "<tr><td class=l>" + esc(s.name) + "</td><td>" + std::to_string(s.parameters) +
             "</td><td class=l>" + (s.ok ? params : esc(s.message)) + "</td><td>" + brief(s.logLikelihood) +
             "</td><td>" + brief(s.aicc) + "</td><td>" + brief(s.deltaAicc) + "</td><td>" + brief(s.bic) +
             "</td><td>" + brief(s.akaikeWeight) + "</td><td>" + brief(s.ks) + "</td></tr>\n";
      }
      h += "</table>\n";
      if (fl.tailFitted)
        h += "<p>Tail above f = " + brief(fl.tail.threshold) + " (" + std::to_string(fl.tail.nTail) +
             " contacts): P ~ exp(&minus;k f<sup>alpha</sup>) with alpha = " +
             pm(fl.tail.alpha, fl.tail.alphaError) + ", k = " + pm(fl.tail.c, fl.tail.cError) +
             ". The BE law predicts a Gaussian tail (alpha &rarr; 2) only asymptotically; compare with the "
             "same "
             "estimator on forces drawn from the fitted BE law (stats/README.md).</p>\n";
    } else if (!a.extras[i].forceLawMessage.empty()) {
      h += "<p>Force laws not compared: " + esc(a.extras[i].forceLawMessage) + "</p>\n";
    }
    const auto& bb = a.extras[i].bootstrapBe;
    const auto& bm = a.extras[i].bootstrapMb;
    if (bb.ok || bm.ok)
      h += "<p>Parametric-bootstrap goodness of fit (" + std::to_string(bb.replicas) +
           " replicas): BE p = " + brief(bb.pValue) + " (KS " + brief(bb.ksObserved) +
           "), MB p = " + brief(bm.pValue) + " (KS " + brief(bm.ksObserved) + ").</p>\n";
  }

  // Ensemble
  h += "<h2>Ensemble: beta against W, &lt;E&gt; against 1/beta</h2>\n";
  const auto& L = a.ensemble.meanEnergyVsInverseBeta;
  // One pair of parentheses around each term ("(1.2 &plusmn; 0.3)e-04" brings its own).
  auto term = [](const std::string& t) { return t.front() == '(' ? t : "(" + t + ")"; };
  if (L.ok)
    h += "<p>&lt;E&gt; = " + term(pm(L.slope, L.slopeError)) + " / beta + " +
         term(pm(L.intercept, L.interceptError)) + ", R<sup>2</sup> = " + brief(L.rSquared) +
         ". Under BE the slope is (3/2) Li<sub>5/2</sub>(z)/Li<sub>3/2</sub>(z): 0.770 at mu = 0&minus;, 1.5 "
         "in "
         "the MB limit, and constant only if beta mu is.</p>\n";
  h += "<table><tr><th>p</th><th>W</th><th>&lt;V&gt;</th><th>beta (pooled ML)</th><th>beta spread over "
       "samples "
       "(std)</th><th>&lt;E&gt;</th><th>samples with mu at 0&minus;</th></tr>\n";
  for (const auto& p : P)
    h += "<tr><td>" + brief(p.pressure) + "</td><td>" + brief(p.work) + "</td><td>" + brief(p.meanVolume) +
         "</td><td>" + pm(p.pooled.ml.boseEinstein.beta, p.pooled.ml.boseEinstein.betaError) + "</td><td>" +
         brief(p.beta.std) + "</td><td>" + brief(p.meanEnergy.mean) + "</td><td>" +
         std::to_string(p.samplesMuAtBoundary) + " / " + std::to_string(p.samples) + "</td></tr>\n";
  h += "</table>\n";

  // Figures
  h += "<h2>Figures</h2>\n";
  for (const auto& f : figures)
    h += "<figure><img src=\"figures/" + esc(f.name) + ".png\" alt=\"" + esc(f.spec.title) +
         "\"><figcaption>" + esc(f.spec.title) + " (<a href=\"figures/" + esc(f.name) +
         ".svg\">SVG</a>, <a href=\"histograms/" + esc(f.name) + ".csv\">data</a>)</figcaption></figure>\n";
  for (const auto& img : extraImages)
    h += "<figure><img src=\"figures/" + esc(img) + "\" alt=\"" + esc(img) + "\"><figcaption>" + esc(img) +
         "</figcaption></figure>\n";

  // Speed against error
  h += "<h2>Speed against error</h2>\n";
  if (!speedErrorCsv.empty()) {
    const CsvTable t = parseCsv(speedErrorCsv, "speed_error.csv");
    h +=
        "<p>How the fitted beta, mu and the mean energy move as the time-step factor, the equilibrium "
        "tolerance and the relaxation method change, against the wall time each costs, relative to a tightly "
        "converged reference run (<code>speed_error.csv</code>).</p>\n<table><tr>";
    for (auto& c : t.header) h += "<th>" + esc(c) + "</th>";
    h += "</tr>\n";
    for (auto& row : t.rows) {
      h += "<tr>";
      for (auto& c : row) h += "<td>" + esc(c) + "</td>";
      h += "</tr>\n";
    }
    h += "</table>\n";
  } else {
    h += "<p>Not measured in this run (<code>elaston speed-study --out DIR</code> writes "
         "<code>speed_error.csv</code> into DIR; the report then shows it).</p>\n";
  }

  // Samples
  h += "<h2>Samples</h2>\n";
  if (!a.excluded.empty()) {
    h += "<p>Excluded (not at static equilibrium):</p><ul>\n";
    for (auto* r : a.excluded)
      h += "<li>" + esc(r->task.id) + ": " + esc(r->status) + " " + esc(r->message) + "</li>\n";
    h += "</ul>\n";
  }
  double phi = 0, z = 0;
  for (auto* r : a.used) phi += r->packingFraction, z += r->coordination;
  if (!a.used.empty())
    h += "<p>Mean packing fraction " + brief(phi / static_cast<double>(a.used.size())) +
         ", mean contacts per sphere " + brief(z / static_cast<double>(a.used.size())) +
         " (sphere-sphere, rattlers included).</p>\n";
  for (auto& n : notes) h += "<p>Note: " + esc(n) + "</p>\n";
  for (auto& n : sweep.errors) h += "<p>Error: " + esc(n) + "</p>\n";
  h += "</body></html>\n";
  return h;
}

StudyOutputs writeStudyOutputs(const Experiment& e, const std::string& dir, const SweepResult& sweep,
                               const StudyAnalysis& a, FigureRenderer* renderer,
                               const std::vector<std::string>& extraImages) {
  StudyOutputs out;
  writeFileAtomic(dir + "/summary.csv", summaryCsv(sweep.records, a));
  writeFileAtomic(dir + "/fits.csv", fitsCsv(a));
  const auto figures = studyFigures(e, a);
  if (e.outputs.figures) {
    out.notes = writeFigures(dir, figures, renderer);
  } else {
    writeFigures(dir, figures, nullptr);
  }
  if (e.outputs.report) {
    const std::string speed = fileExists(dir + "/speed_error.csv") ? readFile(dir + "/speed_error.csv") : "";
    writeFileAtomic(
        dir + "/report.html",
        reportHtml(e, sweep, a, e.outputs.figures && renderer ? figures : std::vector<NamedFigure>{},
                   extraImages, out.notes, speed));
  }
  return out;
}

}  // namespace elaston::pipeline
