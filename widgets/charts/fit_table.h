// FitTable: one row per fitted law with its parameters and the criteria that compare the laws.
#pragma once

#include <QTableWidget>
#include <limits>
#include <string>
#include <vector>

#include "elaston/stats/force_law_comparison.h"
#include "elaston/stats/histogram_fit.h"
#include "elaston/stats/model_comparison.h"

namespace elaston::charts {

/// One parameter of a row: "name = value ± error", plus a remark in parentheses when given
/// ("mu = 0− (at its bound; > -0.031 at 95%)"). error NaN: the value alone.
struct FitParameter {
  std::string name;
  double value = std::numeric_limits<double>::quiet_NaN();
  double error = std::numeric_limits<double>::quiet_NaN();
  std::string remark;
  /// At BE's bound mu = 0-: the value shows as "0−" (its digits, ~1e-10, are the optimiser's, not the
  /// data's; fits.csv keeps them), and the remark says where it is.
  bool atBound = false;
};

/// Plain data of one row. Criteria that do not apply are NaN and show as "—".
struct FitTableRow {
  std::string model;
  bool ok = true;  ///< false: the fit failed; `note` says why, the numbers show "—"
  std::vector<FitParameter> parameters;
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double rSquared = nan;  ///< of a histogram least-squares fit (the letter's), if there is one
  double logLikelihood = nan, aicc = nan, deltaAicc = nan, akaikeWeight = nan, ks = nan;
  bool best = false;  ///< shown in bold (lowest AICc)
  std::string note;   ///< the row's tooltip: boundary flags, caveats, the fit's message
};

/// Rows of the energy comparison (BE, MB, gamma by unbinned maximum likelihood; model_comparison.h).
/// R² is that of the letter's histogram fits when given (BE and MB rows; the tooltip says the two methods
/// differ). BE at a bound shows mu with its one-sided 95% limit instead of an error.
std::vector<FitTableRow> fitTableRows(const stats::ModelComparison& comparison,
                                      const stats::HistogramFit* boseEinsteinHistogramFit = nullptr,
                                      const stats::HistogramFit* maxwellBoltzmannHistogramFit = nullptr);
/// Rows of the force-law comparison (force_law_comparison.h): BE, MB, Radjai, q-model, Mueth-Jaeger-Nagel
/// with their named estimates, then the stretched-exponential tail (alpha, k, f0, n_tail) whose criteria are
/// "—": its likelihood is of the tail alone and is not comparable with the whole-range laws.
std::vector<FitTableRow> fitTableRows(const stats::ForceLawComparison& comparison);

/// "beta = 5.13 ± 0.12, mu = -0.021 ± 0.004": the Parameters cell of a row.
QString formatParameters(const std::vector<FitParameter>& parameters);

/// The table. Read-only, one row per law in the order given, the best (lowest AICc) in bold, each row's note
/// as its tooltip; the table's own tooltip is the comparison's summary or verdict. GUI thread only.
class FitTable : public QTableWidget {
  Q_OBJECT

 public:
  enum Column { Model, Parameters, RSquared, LogLikelihood, Aicc, DeltaAicc, AkaikeWeight, Ks, ColumnCount };

  explicit FitTable(QWidget* parent = nullptr);

  void setRows(std::vector<FitTableRow> rows, const std::string& summary = {});
  void setModelComparison(const stats::ModelComparison& comparison,
                          const stats::HistogramFit* boseEinsteinHistogramFit = nullptr,
                          const stats::HistogramFit* maxwellBoltzmannHistogramFit = nullptr);
  void setForceLawComparison(const stats::ForceLawComparison& comparison);
  void clearRows();

  const std::vector<FitTableRow>& rows() const { return rows_; }
  const std::string& summary() const { return summary_; }
  /// The text shown in a cell ("" outside the table).
  QString cellText(int row, Column column) const;
  /// The table as tab-separated text with a header line (for the clipboard and the report).
  QString toTsv() const;
  /// True when every column is inside the viewport (no horizontal scrolling needed).
  bool fitsItsWidth() const;
  /// True when every row is inside the viewport (no vertical scrolling needed).
  bool showsEveryRow() const;
  /// At least the height of the header and every row (as wrapped at the current width), so that a layout
  /// with room for it never hides a row behind the table's own scroll bar.
  QSize minimumSizeHint() const override;

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  /// The parameters column takes the width the others leave (they keep their contents' width), and wraps.
  void fitParametersColumn();

  std::vector<FitTableRow> rows_;
  std::string summary_;
};

}  // namespace elaston::charts
