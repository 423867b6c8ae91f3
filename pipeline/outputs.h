// What a finished sweep writes into DIR (README "Outputs"): summary.csv, fits.csv, histograms/*.csv,
// figures/*.png|svg and report.html. Every file is written atomically (files.h).
#pragma once

#include <string>
#include <vector>

#include "pipeline/analysis.h"
#include "pipeline/experiment.h"
#include "pipeline/figure_spec.h"
#include "pipeline/sweep.h"

namespace elaston::pipeline {

/// summary.csv: one row per sample (converged or not).
std::string summaryCsv(const std::vector<SampleRecord>& records, const StudyAnalysis& a);
/// fits.csv rows of one data set (long format: one row per model and method). `pressure`, `work` may be NaN.
std::string fitsCsvHeader();
std::string fitsCsvRows(double pressure, double work, const stats::SampleAnalysis& pooled,
                        const PressureExtras& x);
std::string fitsCsv(const StudyAnalysis& a);

struct NamedFigure {
  std::string name;  ///< file stem: figures/<name>.png, figures/<name>.svg, histograms/<name>.csv
  FigureSpec spec;
};
/// The letter's figures for a study (featured pressure: the highest).
std::vector<NamedFigure> studyFigures(const Experiment& e, const StudyAnalysis& a);
/// The same force and energy figures for one set of contacts.
std::vector<NamedFigure> contactFigures(const ContactAnalysis& c, int width, int height,
                                        const std::string& label);
/// The data behind a figure, as CSV (series, x, y, y_error).
std::string figureCsv(const FigureSpec& spec);

/// Writes histograms/<name>.csv for every figure and, if a renderer is given, figures/<name>.png|svg.
/// Returns one line per figure that could not be drawn (the run goes on).
std::vector<std::string> writeFigures(const std::string& dir, const std::vector<NamedFigure>& figures,
                                      FigureRenderer* renderer);

/// Everything after the sweep: summary.csv, fits.csv, figures, report.html. `extraImages`: file names in
/// figures/ to show in the report too (e.g. the 3D force network).
struct StudyOutputs {
  std::vector<std::string> notes;  ///< figures not drawn, and why
};
StudyOutputs writeStudyOutputs(const Experiment& e, const std::string& dir, const SweepResult& sweep,
                               const StudyAnalysis& a, FigureRenderer* renderer,
                               const std::vector<std::string>& extraImages = {});

}  // namespace elaston::pipeline
