// The workbench's fits panel: the Histograms page (the live energy and force histograms with their
// fitted laws) and the Fits page (the tables of the energy laws and of the force laws, with their
// summaries). New fits go on screen paced with the 3D view's pictures (HeavyPacer). GUI thread only.
#pragma once

#include <QObject>
#include <cstdint>
#include <memory>

#include "window/live_types.h"

class QLabel;
class QScrollArea;
class QSettings;
class QSplitter;
class QTimer;
class QWidget;

namespace elaston::charts {
class HistogramChart;
class FitTable;
}  // namespace elaston::charts

namespace elaston::window {

class HeavyPacer;

class FitsPanel : public QObject {
  Q_OBJECT

 public:
  explicit FitsPanel(HeavyPacer* pacer, QObject* parent = nullptr);

  /// The pages, for the window's tabs (unparented until added).
  QWidget* histogramsPage() const;
  QWidget* fitsPage() const;

  charts::HistogramChart* energyChart() const { return energyChart_; }
  charts::HistogramChart* forceChart() const { return forceChart_; }
  charts::FitTable* energyFitTable() const { return energyTable_; }
  charts::FitTable* forceLawTable() const { return forceTable_; }
  std::shared_ptr<const LiveFits> shownFits() const { return fits_; }

  /// The sample shown is `generation` from now on; a new sample's charts and tables are emptied unless
  /// the fits shown are of it already. Returns true when they were emptied.
  bool startSample(std::uint64_t generation, bool newSample);
  /// Fits of the worker: put on screen when the pacing allows (a newer result replaces one not yet shown);
  /// fits of a sample since replaced are dropped, those of a sample whose frame is still to come wait for it.
  void offer(std::shared_ptr<const LiveFits> fits);
  /// The 3D view's picture is on screen: fits waiting for it may go.
  void onPictureShown();

  void loadSettings(const QSettings& s);
  void saveSettings(QSettings& s) const;

 signals:
  void fitsShown(std::shared_ptr<const elaston::window::LiveFits> fits);

 private:
  void scheduleFits();
  void showFits(std::shared_ptr<const LiveFits> fits);
  void showFitsOnCharts();

  HeavyPacer* pacer_;
  bool haveSample_ = false;
  std::uint64_t generation_ = 0;  ///< of the sample shown
  std::shared_ptr<const LiveFits> fits_;
  QTimer* fitsTimer_ = nullptr;
  std::shared_ptr<const LiveFits> fitsPending_;
  /// Fits of a sample whose first frame is not shown yet: the fit thread can finish a small sample's fits
  /// before the GUI thread takes its frame (busy drawing the sample before), and a stopped sample sends
  /// no second frame, so they wait here for startSample() instead of being dropped.
  std::shared_ptr<const LiveFits> fitsEarly_;

  charts::HistogramChart *energyChart_ = nullptr, *forceChart_ = nullptr;
  charts::FitTable *energyTable_ = nullptr, *forceTable_ = nullptr;
  QSplitter* chartSplitter_ = nullptr;
  QScrollArea* fitsScroll_ = nullptr;  ///< the Fits page (scrolls as a whole on a short screen)
  QLabel *fitSummary_ = nullptr, *forceSummary_ = nullptr;
};

}  // namespace elaston::window
