#include "charts/fit_table.h"

#include <QHeaderView>
#include <QScrollBar>
#include <QStringList>
#include <algorithm>
#include <cmath>

#include "charts/chart_style.h"
#include "elaston/stats/format.h"

namespace elaston::charts {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Notes are read by people: the library's messages lose their "functionName: " prefix.
std::string joinNotes(const std::string& first, const std::string& second) {
  const std::string a = stats::reasonText(first), b = stats::reasonText(second);
  if (a.empty()) return b;
  if (b.empty() || a == b) return a;
  return a + "\n" + b;
}

/// "at its bound; > -0.031 at 95%" (the limit left out when the fit gave none).
std::string boundRemark(const char* bound, const char* relation, double limit) {
  std::string s = bound;
  if (std::isfinite(limit))
    s += std::string("; ") + relation + " " + formatNumber(limit, 3).toStdString() + " at 95%";
  return s;
}

QString formatFixed(double v, int decimals) {
  if (std::isnan(v)) return QStringLiteral("—");
  if (std::isinf(v)) return v > 0 ? QStringLiteral("∞") : QStringLiteral("-∞");
  return QString::number(v, 'f', decimals);
}

QString formatWeight(double w) {
  if (std::isnan(w)) return QStringLiteral("—");
  if (w == 0.0) return QStringLiteral("0");
  if (w >= 1e-3) return QString::number(w, 'f', 3);
  return formatNumber(w, 2);
}

QString formatParameterValue(const FitParameter& p) {
  const double v = p.value;
  if (p.atBound) return QStringLiteral("0−");
  if (std::isfinite(v) && !(p.error > 0.0) && std::abs(v) < 1e9 && v == std::round(v) &&
      std::abs(v) >= 10.0) {
    return QString::number(static_cast<long long>(v));  // counts (n_tail)
  }
  return formatValueError(v, p.error);
}

}  // namespace

QString formatParameters(const std::vector<FitParameter>& parameters) {
  QStringList parts;
  for (const auto& p : parameters) {
    QString s = QString::fromStdString(p.name) + QStringLiteral(" = ") + formatParameterValue(p);
    if (!p.remark.empty()) s += QStringLiteral(" (") + QString::fromStdString(p.remark) + u')';
    parts << s;
  }
  return parts.join(QStringLiteral(", "));
}

std::vector<FitTableRow> fitTableRows(const stats::ModelComparison& comparison,
                                      const stats::HistogramFit* beHistogram,
                                      const stats::HistogramFit* mbHistogram) {
  std::vector<FitTableRow> rows;
  for (const auto& s : comparison.scores) {
    FitTableRow r;
    r.model = stats::displayName(s.model);
    r.ok = s.ok;
    r.logLikelihood = s.logLikelihood;
    r.aicc = s.aicc;
    r.deltaAicc = s.deltaAicc;
    r.akaikeWeight = s.akaikeWeight;
    r.ks = s.ks;
    r.best = s.ok && s.model == comparison.bestByAicc;
    r.note = s.note;
    const stats::HistogramFit* hist = nullptr;
    switch (s.model) {
      case stats::ModelKind::BoseEinstein: {
        const auto& f = comparison.boseEinstein;
        r.parameters.push_back({"beta", f.beta, f.betaError, {}});
        if (f.atBoundary) {
          r.parameters.push_back(
              {"mu", f.mu, kNan, boundRemark("at its bound", ">", f.muLowerLimit95), true});
        } else if (f.degenerateToMB) {
          r.parameters.push_back({"mu", f.mu, kNan, boundRemark("MB limit", "<", f.muUpperLimit95)});
        } else {
          r.parameters.push_back({"mu", f.mu, f.muError, {}});
        }
        r.note = joinNotes(r.note, f.message);
        hist = beHistogram;
        break;
      }
      case stats::ModelKind::MaxwellBoltzmann: {
        const auto& f = comparison.maxwellBoltzmann;
        r.parameters.push_back({"beta", f.beta, f.betaError, {}});
        r.note = joinNotes(r.note, f.message);
        hist = mbHistogram;
        break;
      }
      case stats::ModelKind::Gamma: {
        const auto& f = comparison.gamma;
        r.parameters.push_back({"shape", f.shape, f.shapeError, {}});
        r.parameters.push_back({"rate", f.rate, f.rateError, {}});
        r.note = joinNotes(r.note, f.message);
        break;
      }
    }
    if (hist && hist->ok) {
      r.rSquared = hist->rSquared;
      r.note =
          joinNotes(r.note,
                    "R² is that of the histogram least-squares fit (the letter's method); the parameters, "
                    "ln L, AICc and KS are of the unbinned maximum-likelihood fit.");
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

std::vector<FitTableRow> fitTableRows(const stats::ForceLawComparison& comparison) {
  std::vector<FitTableRow> rows;
  for (const auto& s : comparison.scores) {
    FitTableRow r;
    r.model = stats::displayName(s.law);
    r.ok = s.ok;
    // BE's mu~ (and mu) at the bound 0- carry no error: they read "0−" and the remark says why.
    const bool atBound = s.law == stats::ForceLawKind::BoseEinstein && comparison.boseEinstein.ml.atBoundary;
    for (const auto& e : s.estimates) {
      const bool here = atBound && e.name.rfind("mu", 0) == 0 && std::isnan(e.error);
      r.parameters.push_back(
          {e.name, e.value, e.error, here ? std::string("at its bound") : std::string(), here});
    }
    r.logLikelihood = s.logLikelihood;
    r.aicc = s.aicc;
    r.deltaAicc = s.deltaAicc;
    r.akaikeWeight = s.akaikeWeight;
    r.ks = s.ks;
    r.best = s.ok && s.law == comparison.bestByAicc;
    r.note = s.ok ? s.note : joinNotes(s.message, s.note);
    rows.push_back(std::move(r));
  }
  FitTableRow tail;
  tail.model = "Stretched-exponential tail";
  const auto& t = comparison.tail;
  tail.ok = comparison.tailFitted && t.ok;
  if (tail.ok) {
    tail.parameters = {{"alpha", t.alpha, t.alphaError, {}},
                       {"k", t.c, t.cError, {}},
                       {"f0", t.threshold, kNan, {}},
                       {"n_tail", static_cast<double>(t.nTail), kNan, {}}};
    tail.note =
        "P(f) ~ exp(-k f^alpha) on f > f0: a law of the n_tail largest forces alone, so its likelihood is "
        "not comparable with the whole-range laws above and it has no AICc or weight.";
  } else {
    tail.note = joinNotes(comparison.tailMessage, t.message);
    if (tail.note.empty()) tail.note = "The tail was not fitted.";
  }
  rows.push_back(std::move(tail));
  return rows;
}

namespace {
constexpr int kModelColumnWidth = 100;    ///< the longer names ("Maxwell-Boltzmann") on two lines
constexpr int kMinParametersWidth = 140;  ///< below this the table scrolls rather than wrap word by word
}  // namespace

FitTable::FitTable(QWidget* parent) : QTableWidget(parent) {
  setColumnCount(ColumnCount);
  setHorizontalHeaderLabels({tr("Model"), tr("Parameters"), QStringLiteral("R²"), tr("ln L"), tr("AICc"),
                             QStringLiteral("ΔAICc"), tr("weight"), tr("KS")});
  const char* tips[ColumnCount] = {
      "The law fitted",
      "Fitted parameters with their standard errors",
      "Coefficient of determination of the histogram least-squares fit (does not discriminate BE from MB)",
      "Log-likelihood of the unbinned fit",
      "Small-sample corrected Akaike criterion: -2 ln L + 2k + 2k(k+1)/(n-k-1)",
      "AICc minus the lowest AICc: < 2 not decisive, 2-10 positive, > 10 decisive",
      "Akaike weight: exp(-ΔAICc/2), normalised over the laws that fitted",
      "Kolmogorov-Smirnov distance to the fitted law (parameters from the same data: not a p-value)"};
  for (int c = 0; c < ColumnCount; ++c) horizontalHeaderItem(c)->setToolTip(tr(tips[c]));
  verticalHeader()->setVisible(false);
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setSelectionBehavior(QAbstractItemView::SelectRows);
  setAlternatingRowColors(true);
  // The numbers keep their width; the law's name and its parameters wrap, so that the whole table fits
  // the panel (about 600 px at a 1280 px window) with no column hidden behind a scroll bar.
  setWordWrap(true);
  setTextElideMode(Qt::ElideNone);
  setSortingEnabled(false);
  horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  horizontalHeader()->setSectionResizeMode(Model, QHeaderView::Interactive);
  horizontalHeader()->resizeSection(Model, kModelColumnWidth);
  horizontalHeader()->setSectionResizeMode(Parameters, QHeaderView::Interactive);
  horizontalHeader()->setMinimumSectionSize(40);
  // Sized here rather than by QHeaderView::Stretch, so that it also follows the other columns' contents.
  connect(horizontalHeader(), &QHeaderView::sectionResized, this, [this](int section, int, int) {
    if (section != Parameters) fitParametersColumn();
  });
  verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  // Rows rewrap when the width changes: the height the table asks for changes with them.
  connect(verticalHeader(), &QHeaderView::sectionResized, this, [this] { updateGeometry(); });
}

QSize FitTable::minimumSizeHint() const {
  QSize s = QTableWidget::minimumSizeHint();
  const int rows = rowCount() > 0 ? verticalHeader()->length() : verticalHeader()->defaultSectionSize();
  int h = 2 * frameWidth() + horizontalHeader()->height() + rows;
  if (!fitsItsWidth()) h += horizontalScrollBar()->sizeHint().height();
  s.setHeight(std::max(s.height(), h));
  return s;
}

bool FitTable::showsEveryRow() const {
  return verticalHeader()->length() <= viewport()->height();
}

void FitTable::setRows(std::vector<FitTableRow> rows, const std::string& summary) {
  rows_ = std::move(rows);
  summary_ = summary;
  setRowCount(static_cast<int>(rows_.size()));
  for (int r = 0; r < rowCount(); ++r) {
    const FitTableRow& row = rows_[static_cast<std::size_t>(r)];
    QString cells[ColumnCount];
    cells[Model] = QString::fromStdString(row.model);
    if (row.ok) {
      cells[Parameters] = formatParameters(row.parameters);
      cells[RSquared] = formatFixed(row.rSquared, 4);
      // Criteria in the thousands to the unit: their differences (ΔAICc) carry the decimal.
      cells[LogLikelihood] = formatFixed(row.logLikelihood, std::abs(row.logLikelihood) >= 1000 ? 0 : 1);
      cells[Aicc] = formatFixed(row.aicc, std::abs(row.aicc) >= 1000 ? 0 : 1);
      cells[DeltaAicc] = formatFixed(row.deltaAicc, 1);
      cells[AkaikeWeight] = formatWeight(row.akaikeWeight);
      cells[Ks] = formatFixed(row.ks, 4);
    } else {
      cells[Parameters] = tr("fit failed");
      for (int c = RSquared; c < ColumnCount; ++c) cells[c] = QStringLiteral("—");
    }
    const QString tip = QString::fromStdString(row.note);
    for (int c = 0; c < ColumnCount; ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
      item->setTextAlignment(c >= RSquared ? (Qt::AlignRight | Qt::AlignVCenter)
                                           : (Qt::AlignLeft | Qt::AlignVCenter));
      // The parameters cell may be cut short: its tooltip repeats it in full.
      const QString cellTip =
          c == Parameters && row.ok ? cells[c] + (tip.isEmpty() ? QString() : "\n\n" + tip) : tip;
      if (!cellTip.isEmpty()) item->setToolTip(cellTip);
      if (row.best) {
        QFont f = item->font();
        f.setBold(true);
        item->setFont(f);
      }
      if (!row.ok) item->setForeground(palette().color(QPalette::Disabled, QPalette::Text));
      setItem(r, c, item);
    }
  }
  setToolTip(QString::fromStdString(summary_));
  // R² belongs to the letter's histogram fits: a table with none (the force laws) does not show it.
  setColumnHidden(RSquared, std::none_of(rows_.begin(), rows_.end(), [](const FitTableRow& r) {
                    return r.ok && std::isfinite(r.rSquared);
                  }));
  fitParametersColumn();
  updateGeometry();
}

void FitTable::fitParametersColumn() {
  int others = 0;
  for (int c = 0; c < ColumnCount; ++c)
    if (c != Parameters && !isColumnHidden(c)) others += horizontalHeader()->sectionSize(c);
  const int width = std::max(kMinParametersWidth, viewport()->width() - others);
  if (horizontalHeader()->sectionSize(Parameters) != width)
    horizontalHeader()->resizeSection(Parameters, width);
}

void FitTable::resizeEvent(QResizeEvent* event) {
  QTableWidget::resizeEvent(event);
  fitParametersColumn();
}

bool FitTable::fitsItsWidth() const {
  return horizontalHeader()->length() <= viewport()->width();
}

void FitTable::setModelComparison(const stats::ModelComparison& comparison,
                                  const stats::HistogramFit* boseEinsteinHistogramFit,
                                  const stats::HistogramFit* maxwellBoltzmannHistogramFit) {
  setRows(fitTableRows(comparison, boseEinsteinHistogramFit, maxwellBoltzmannHistogramFit),
          comparison.summary);
}

void FitTable::setForceLawComparison(const stats::ForceLawComparison& comparison) {
  setRows(fitTableRows(comparison), comparison.verdict);
}

void FitTable::clearRows() {
  setRows({}, {});
}

QString FitTable::cellText(int row, Column column) const {
  const QTableWidgetItem* i = item(row, column);
  return i ? i->text() : QString();
}

QString FitTable::toTsv() const {
  QStringList lines;
  QStringList header;
  // The header's short "weight" in full, for a spreadsheet.
  for (int c = 0; c < ColumnCount; ++c)
    header << (c == AkaikeWeight ? tr("Akaike weight") : horizontalHeaderItem(c)->text());
  lines << header.join(u'\t');
  for (int r = 0; r < rowCount(); ++r) {
    QStringList cells;
    for (int c = 0; c < ColumnCount; ++c) cells << cellText(r, static_cast<Column>(c));
    lines << cells.join(u'\t');
  }
  return lines.join(u'\n') + u'\n';
}

}  // namespace elaston::charts
