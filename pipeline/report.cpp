// report.html: the page put together from its sections (report_sections.h), the texts every section
// shares, and writeStudyOutputs.
#include "pipeline/report.h"

#include <cmath>

#include "elaston/text/numbers.h"
#include "pipeline/files.h"
#include "pipeline/report_sections.h"

namespace elaston::pipeline {
std::string htmlText(const std::string& s) {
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
std::string valueWithErrorHtml(double v, double e) {
  if (!std::isfinite(v)) return "&ndash;";
  if (!(std::isfinite(e) && e > 0)) return brief(v);
  std::string s = withError(v, e);
  const std::string plusMinus = "\u00b1";
  if (const auto at = s.find(plusMinus); at != std::string::npos) s.replace(at, plusMinus.size(), "&plusmn;");
  return s;
}

std::string rSquaredHtml(double x) {
  if (x < 1.0 && x >= 0.99995) return "&gt; 0.9999";  // not "1": only a perfect fit has R^2 = 1
  if (!std::isfinite(x)) return brief(x);
  return text::format("%.4g", x);
}

// A bootstrap p-value: at 1/(R+1) (no replica as far from its law as the data) it is the floor of what R
// replicas resolve, reported as "p < 1/(R+1)" (rounded up, so the bound holds).
std::string bootstrapPHtml(const stats::GoodnessOfFitTest& t) {
  if (!t.ok) return "not computed (" + htmlText(t.message) + ")";
  const double floor = 1.0 / static_cast<double>(t.replicas + 1);
  if (!(t.pValue > floor * (1 + 1e-9))) {
    const double unit = std::pow(10.0, std::floor(std::log10(floor)) - 1);
    return std::string("p &lt; ") + text::format("%.2g", std::ceil(floor / unit * (1 - 1e-12)) * unit);
  }
  // two significant digits: R replicas resolve p only to about 1/R
  return std::string("p = ") + text::format("%.2g", t.pValue);
}

namespace report_detail {
std::string plural(std::size_t n, const std::string& word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

// x to `digits` significant digits, for numbers a reader compares rather than reuses (fits.csv keeps
// every digit): R^2 to 4, Akaike weights and one-sided limits to 2, KS distances to 3.
std::string significant(double x, int digits) {
  if (!std::isfinite(x)) return brief(x);
  return text::format("%.*g", digits, x);
}
}  // namespace report_detail

using namespace report_detail;

std::string reportHtml(const Experiment& e, const SweepResult& sweep, const StudyAnalysis& a,
                       const std::vector<NamedFigure>& figures, const std::vector<std::string>& extraImages,
                       const std::vector<std::string>& notes, const std::string& speedErrorCsv) {
  // The verdict, in plain words, computed from the fits of the sections after it.
  return headHtml(e) + overviewHtml(e, sweep, a) + "<h2>Verdict on the letter's claim</h2>\n" +
         verdictHtml(a) + "\n" + letterComparisonHtml(a) + modelComparisonHtml(a) + ensembleHtml(a) +
         figuresHtml(figures, extraImages) + speedErrorHtml(speedErrorCsv) + samplesHtml(sweep, a, notes) +
         "</body></html>\n";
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
