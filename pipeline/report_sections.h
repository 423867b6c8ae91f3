// The sections of report.html (reportHtml puts them in order) and the number texts they share. Private to
// the report: report.cpp (the page and its texts), report_verdict.cpp (the verdict on the letter's claim),
// report_sections.cpp (every other section).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "pipeline/report.h"

namespace elaston::pipeline::report_detail {

/// "1 sample", "2 samples".
std::string plural(std::size_t n, const std::string& word);
/// x to `digits` significant digits, for numbers a reader compares rather than reuses (fits.csv keeps
/// every digit): R^2 to 4, Akaike weights and one-sided limits to 2, KS distances to 3.
std::string significant(double x, int digits);

/// The page's head (title, style) and its heading.
std::string headHtml(const Experiment& e);
/// What ran: the program, the samples, steps and wall time, and the files behind the report; with a wall
/// layer, how many contacts it left out.
std::string overviewHtml(const Experiment& e, const SweepResult& sweep, const StudyAnalysis& a);
/// "Our numbers beside the letter's": the letter's fit and ours, pressure by pressure.
std::string letterComparisonHtml(const StudyAnalysis& a);
/// "Model comparison": per pressure the energies' verdict, the force laws' table and tail, and the
/// parametric-bootstrap goodness of fit.
std::string modelComparisonHtml(const StudyAnalysis& a);
/// "Ensemble": <E> against 1/beta and the per-pressure table.
std::string ensembleHtml(const StudyAnalysis& a);
/// "Figures": the figures (PNG, SVG and data links) and the extra images.
std::string figuresHtml(const std::vector<NamedFigure>& figures, const std::vector<std::string>& extraImages);
/// "Speed against error": the speed_error.csv table, or how to measure it.
std::string speedErrorHtml(const std::string& speedErrorCsv);
/// "Samples": the excluded samples, the samples table, the notes and the sweep's errors.
std::string samplesHtml(const SweepResult& sweep, const StudyAnalysis& a,
                        const std::vector<std::string>& notes);

}  // namespace elaston::pipeline::report_detail
