#include "window/fits_panel.h"

#include <QChartView>
#include <QGroupBox>
#include <QLabel>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <exception>

#include "charts/chart_style.h"
#include "charts/fit_curves.h"
#include "charts/fit_table.h"
#include "charts/histogram_chart.h"
#include "window/heavy_pacer.h"
#include "window/held_repaints.h"

namespace elaston::window {

using charts::AxisMode;

namespace {

// A group of fitted laws: its table over the summary under it.
QGroupBox* lawGroup(const QString& title, charts::FitTable** table, QLabel** summary) {
  auto* group = new QGroupBox(title);
  auto* layout = new QVBoxLayout(group);
  *table = new charts::FitTable;
  // Parameters in full (with errors and bound remarks), wrapped so that every column stays in view; the
  // table scrolls sideways only when the panel is narrower than its numbers.
  (*table)->setHorizontalScrollMode(QAbstractItemView::ScrollPerPixel);
  *summary = new QLabel;
  (*summary)->setWordWrap(true);
  (*summary)->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(*table, 1);
  layout->addWidget(*summary);
  return group;
}

}  // namespace

FitsPanel::FitsPanel(HeavyPacer* pacer, QObject* parent) : QObject(parent), pacer_(pacer) {
  chartSplitter_ = new QSplitter(Qt::Vertical);
  energyChart_ = new charts::HistogramChart;
  energyChart_->setLabels("Elastic energy of the contacts", "E", "P(E)");
  forceChart_ = new charts::HistogramChart;
  forceChart_->setLabels("Normal contact force", "F", "P(F)");
  chartSplitter_->addWidget(energyChart_);
  chartSplitter_->addWidget(forceChart_);
  chartSplitter_->setChildrenCollapsible(false);

  auto* fits = new QWidget;
  auto* fl = new QVBoxLayout(fits);
  // Short titles: a group box is at least as wide as its title, and the window's minimum width is the sum
  // of its panels' (the R² column's header tooltip says where R² comes from).
  auto* eg = lawGroup(tr("Energy laws: maximum likelihood on E"), &energyTable_, &fitSummary_);
  eg->setToolTip(
      tr("Unbinned maximum likelihood on the elaston energies; R² is that of the letter's "
         "least-squares fit to the histogram."));
  auto* fg = lawGroup(tr("Force laws: maximum likelihood on f = F / ⟨F⟩"), &forceTable_, &forceSummary_);
  fl->addWidget(eg, 2);
  fl->addWidget(fg, 3);
  // The tables ask for the height of all their rows; on a short screen the tab scrolls as a whole
  // rather than squeezing each table to a row and a half behind its own scroll bar.
  fitsScroll_ = new QScrollArea;
  fitsScroll_->setWidgetResizable(true);
  fitsScroll_->setFrameShape(QFrame::NoFrame);
  fitsScroll_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  fitsScroll_->setWidget(fits);

  connect(energyChart_, &charts::HistogramChart::axisModeChanged, this, [this] { showFitsOnCharts(); });
  connect(forceChart_, &charts::HistogramChart::axisModeChanged, this, [this] { showFitsOnCharts(); });

  fitsTimer_ = new QTimer(this);
  fitsTimer_->setSingleShot(true);
  connect(fitsTimer_, &QTimer::timeout, this, [this] {
    if (!fitsPending_) return;
    if (pacer_->fitsWait() > 0) {  // a picture was asked for or went on screen since this was scheduled
      scheduleFits();
      return;
    }
    showFits(std::move(fitsPending_));  // leaves fitsPending_ empty
    pacer_->heavyDone();
  });
}

QWidget* FitsPanel::histogramsPage() const {
  return chartSplitter_;
}

QWidget* FitsPanel::fitsPage() const {
  return fitsScroll_;
}

bool FitsPanel::startSample(std::uint64_t generation, bool newSample) {
  haveSample_ = true;
  generation_ = generation;
  if (fitsEarly_ && fitsEarly_->generation == generation) {
    fitsPending_ = std::move(fitsEarly_);
    scheduleFits();
  }
  fitsEarly_.reset();
  if (!newSample || (fits_ && fits_->generation == generation)) return false;
  energyChart_->clearCurves();
  forceChart_->clearCurves();
  energyChart_->setHistogramData({}, {}, {});
  forceChart_->setHistogramData({}, {}, {});
  energyTable_->clearRows();
  forceTable_->clearRows();
  return true;
}

void FitsPanel::offer(std::shared_ptr<const LiveFits> fits) {
  if (!haveSample_ || fits->generation != generation_) {
    // Of a sample since replaced, or of one whose frame is still to come (generations only grow).
    if (!haveSample_ || fits->generation > generation_) fitsEarly_ = std::move(fits);
    return;
  }
  fitsPending_ = std::move(fits);  // a newer result replaces one not yet shown
  scheduleFits();
}

void FitsPanel::onPictureShown() {
  if (fitsPending_) scheduleFits();
}

void FitsPanel::scheduleFits() {
  fitsTimer_->start(static_cast<int>(pacer_->fitsWait()));
}

void FitsPanel::showFits(std::shared_ptr<const LiveFits> fits) {
  if (!haveSample_ || fits->generation != generation_) return;  // of a sample since replaced
  fits_ = std::move(fits);
  const HeldRepaints held({energyChart_, forceChart_, energyTable_, forceTable_},
                          {energyChart_->chartView()->scene(), forceChart_->chartView()->scene()});
  showFitsOnCharts();
  const LiveFits& f = *fits_;
  if (f.ok) {
    energyTable_->setModelComparison(f.energyModels, &f.energyBeHist, &f.energyMbHist);
    fitSummary_->setText(tr("%1 contacts at step %2 (fits took %3 s). %4")
                             .arg(f.contacts)
                             .arg(f.step)
                             .arg(f.seconds, 0, 'f', 2)
                             .arg(QString::fromStdString(f.energyModels.summary)));
  } else {
    energyTable_->clearRows();
    fitSummary_->setText(QString::fromStdString(f.message));
  }
  if (f.forceLawsOk) {
    forceTable_->setForceLawComparison(f.forceLaws);
    forceSummary_->setText(QString::fromStdString(f.forceLaws.verdict));
  } else {
    forceTable_->clearRows();
    forceSummary_->setText(QString::fromStdString(f.forceLawMessage.empty() ? f.message : f.forceLawMessage));
  }
  emit fitsShown(fits_);
}

void FitsPanel::showFitsOnCharts() {
  if (!fits_) return;
  const LiveFits& f = *fits_;
  auto place = [](charts::HistogramChart* chart, const std::optional<stats::Histogram>& lin,
                  const std::optional<stats::Histogram>& lg) {
    const auto& h = chart->axisMode() == AxisMode::LogLog && lg ? lg : lin;
    if (h) {
      chart->setHistogram(*h, "contacts");
      return true;
    }
    chart->setHistogramData({}, {}, {});
    chart->clearCurves();
    return false;
  };
  if (place(energyChart_, f.energyLinear, f.energyLog)) {
    if (f.ok)
      energyChart_->setFitCurves(f.energyModels);
    else
      energyChart_->clearCurves();
  }
  if (place(forceChart_, f.forceLinear, f.forceLog)) {
    // The same maximum-likelihood laws as on the energy chart, as force laws (fit_curves.h).
    forceChart_->clearCurves();
    if (f.ok && f.kn > 0) {
      const auto& h =
          forceChart_->axisMode() == AxisMode::LogLog && f.forceLog ? *f.forceLog : *f.forceLinear;
      const charts::CurveRange range = charts::curveRange(h);
      try {
        charts::Curve be = charts::boseEinsteinForceCurve(f.energyModels.boseEinstein, f.kn, range);
        if (!be.x.empty())
          forceChart_->setCurve(charts::HistogramChart::kBoseEinsteinCurve, std::move(be.x), std::move(be.y));
        charts::Curve mb = charts::maxwellBoltzmannForceCurve(f.energyModels.maxwellBoltzmann, f.kn, range);
        if (!mb.x.empty())
          forceChart_->setCurve(charts::HistogramChart::kMaxwellBoltzmannCurve, std::move(mb.x),
                                std::move(mb.y));
      } catch (const std::exception&) {
        forceChart_->clearCurves();
      }
    }
  }
}

void FitsPanel::loadSettings(const QSettings& s) {
  chartSplitter_->restoreState(s.value("window/chartSplitter").toByteArray());
  energyChart_->setAxisMode(static_cast<AxisMode>(std::clamp(s.value("charts/energyMode", 1).toInt(), 0, 2)));
  forceChart_->setAxisMode(static_cast<AxisMode>(std::clamp(s.value("charts/forceMode", 1).toInt(), 0, 2)));
}

void FitsPanel::saveSettings(QSettings& s) const {
  s.setValue("window/chartSplitter", chartSplitter_->saveState());
  s.setValue("charts/energyMode", static_cast<int>(energyChart_->axisMode()));
  s.setValue("charts/forceMode", static_cast<int>(forceChart_->axisMode()));
}

}  // namespace elaston::window
