// report.html: the figures, the fit tables, our numbers beside the letter's, the verdicts of the model
// comparisons, and (when DIR/speed_error.csv exists) the speed-against-error study.
#pragma once

#include <cstddef>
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

/// The "Samples" table: per pressure of the sweep, how many samples reached static equilibrium (of those
/// run) and, over those, packing fraction, contacts per sphere, contacts per non-rattler, rattlers, steps
/// and wall time (mean &plusmn; the samples' standard deviation). Empty without records.
std::string samplesTableHtml(const SweepResult& sweep, const StudyAnalysis& a);

/// Whether a pressure has a usable fit: the unbinned maximum-likelihood fits of its pooled energies ran
/// (stats::SampleAnalysis::ok of the pool). Only such pressures enter the verdict's counts.
bool pressureFitted(const stats::PressureAnalysis& p);
/// How many of the study's pressures have a usable fit.
std::size_t fittedPressureCount(const StudyAnalysis& a);
/// Why a pressure has no usable fit, in plain words (not HTML): its contacts with E > 0, from how many
/// samples, and what the fits need ("7 contacts with E > 0 from 1 sample; the unbinned fits need at
/// least 10").
std::string notFittedReason(const stats::PressureAnalysis& p);

/// The verdict on the letter's claim in plain words (HTML), computed from the analysis. Counts are over the
/// fitted pressures only (the others are listed with notFittedReason); with none fitted it says so and
/// draws no verdict.
std::string verdictHtml(const StudyAnalysis& a);

/// Text for HTML (<, >, &, " escaped).
std::string htmlText(const std::string& s);
/// A value with its standard error as a paper gives it, for HTML ("81.6 &plusmn; 3.4"; withError).
std::string valueWithErrorHtml(double value, double error);
/// An R^2 as the report gives it: 4 significant digits, "&gt; 0.9999" just below 1.
std::string rSquaredHtml(double r2);
/// A parametric-bootstrap p-value for HTML: "p = 0.31", or "p &lt; 0.048" at the floor 1/(R+1) that R
/// replicas resolve; "not computed (why)" when the test did not run.
std::string bootstrapPHtml(const stats::GoodnessOfFitTest& t);

/// The pressure at which the least-squares beta of the letter's procedure equals the letter's 5.13,
/// interpolated linearly in (ln p, ln beta) between the two adjacent fitted pressures that bracket it
/// (beta falls with p); NaN when no pair of usable fits brackets it.
double letterBetaPressure(const StudyAnalysis& a);
/// That pressure in words for the report ("here at p &asymp; 56 (...)"), or why there is none.
std::string letterPressureHtml(const StudyAnalysis& a);

}  // namespace elaston::pipeline
