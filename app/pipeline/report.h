// report.html: the figures, the fit tables, our numbers beside the letter's, the verdicts of the model
// comparisons, and (when DIR/speed_error.csv exists) the speed-against-error study.
#pragma once

#include <string>
#include <vector>

#include "pipeline/analysis.h"
#include "pipeline/outputs.h"
#include "pipeline/sweep.h"

namespace elaston::pipeline {

/// The letter's quoted fit (its figure of the force distribution).
struct LetterValues {
  static constexpr double beta = 5.13, betaError = 0.12, mu = -0.0056, muError = 0.0009, rSquared = 0.999;
};

std::string reportHtml(const Experiment& e, const SweepResult& sweep, const StudyAnalysis& a,
                       const std::vector<NamedFigure>& figures, const std::vector<std::string>& extraImages,
                       const std::vector<std::string>& notes, const std::string& speedErrorCsv);

/// The verdict on the letter's claim in plain words (an HTML list), computed from the analysis.
std::string verdictHtml(const StudyAnalysis& a);

/// In plain words: how far our value is from the letter's, in combined standard errors.
std::string compareWithLetter(double ours, double oursError, double letter, double letterError);

}  // namespace elaston::pipeline
