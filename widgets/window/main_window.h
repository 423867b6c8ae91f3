// The workbench's main window: the live 3D force network with its display choices, the live energy and
// force histograms with their fitted laws, the fit tables, the sweep chart; the parameter panel; files
// (open/save samples, exports, sweeps), settings and shortcuts. GUI thread only.
#pragma once

#include <QElapsedTimer>
#include <QMainWindow>
#include <QString>
#include <memory>
#include <string>

#include "window/live_types.h"

class QAction;
class QCheckBox;
class QComboBox;
class QLabel;
class QMenu;
class QProgressBar;
class QSettings;
class QSlider;
class QScrollArea;
class QSplitter;
class QTabWidget;
class QTimer;

namespace elaston::charts {
class HistogramChart;
class FitTable;
class SweepChart;
struct SweepPoint;
}  // namespace elaston::charts
namespace elaston::view3d {
class ForceNetworkView;
struct PickResult;
}  // namespace elaston::view3d
namespace elaston::pipeline {
struct SweepProgress;
}

namespace elaston::window {

class ControlPanel;
class SessionController;
class SweepPanel;

struct WorkbenchOptions {
  /// An INI file for the settings (tests); empty: the user's settings (organisation "Elaston").
  QString settingsPath;
  /// The experiment preset of the start-up sample (its sweep's first sample).
  std::string preset = "paper";
  /// A state file to open at start instead (empty: none).
  QString openPath;
};

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  enum class Action {
    Open,
    Save,
    SaveAs,
    ExportCharts,
    ExportView,
    ExportElastons,
    ExportNetwork,
    ExportHistograms,
    Quit,
    Run,
    Pause,
    Step,
    Reset,
    RunSweep,
    CancelSweep,
    ResetCamera
  };

  explicit MainWindow(const WorkbenchOptions& options = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  SessionController* controller() const { return controller_; }
  ControlPanel* controlPanel() const { return controls_; }
  view3d::ForceNetworkView* view() const { return view_; }
  charts::HistogramChart* energyChart() const { return energyChart_; }
  charts::HistogramChart* forceChart() const { return forceChart_; }
  charts::FitTable* energyFitTable() const { return energyTable_; }
  charts::FitTable* forceLawTable() const { return forceTable_; }
  charts::SweepChart* sweepChart() const;
  QTabWidget* tabs() const { return tabs_; }
  QAction* action(Action a) const;
  QLabel* pickLabel() const { return pickLabel_; }
  /// The shown packing in one line: phi, z, the load-bearing network's z and excess coordination, rattlers.
  QLabel* packingLabel() const { return packingLabel_; }

  /// The setup of the sample shown (with the live changes made since it was built).
  SessionSetup currentSetup() const;
  std::shared_ptr<const LiveFrame> shownFrame() const { return frame_; }
  std::shared_ptr<const LiveFits> shownFits() const { return fits_; }

  // Files. Each returns an error message, empty on success (the menu actions show it in a dialog).
  /// Reads a state file and continues its sample (its experiment from the file's metadata).
  QString openSample(const QString& path);
  /// Asks the worker for the state and writes it (sampleSaved() or saveFailed() follow).
  void saveSample(const QString& path);
  /// energy_histogram, force_histogram (and the sweep panels if they hold points) as PNG and SVG.
  QString exportCharts(const QString& dir, int width = 1000, int height = 720);
  QString exportViewImage(const QString& path, int width, int height);
  QString exportElastonsCsv(const QString& path);
  /// The spheres and the contact network as network.vtkhdf (ParaView, h5py; docs/network_vtkhdf.md).
  QString exportNetwork(const QString& path);
  /// energy_histogram.csv and force_histogram.csv (series, x, y, y_error as the pipeline writes them).
  QString exportHistogramsCsv(const QString& dir);

  /// Runs a sweep of `e` into `dir` (jobs 0: all cores); false with a message if one is running.
  bool startSweep(const pipeline::Experiment& e, const QString& dir, int jobs, QString* error = nullptr);
  void cancelSweep();
  bool sweepRunning() const;
  /// Notes of the last sweep's outputs (figures not drawn and why).
  QStringList lastSweepNotes() const;

 signals:
  void frameShown(std::shared_ptr<const elaston::window::LiveFrame> frame);
  void fitsShown(std::shared_ptr<const elaston::window::LiveFits> fits);
  void sampleSaved(const QString& path, quint64 stateHash);
  void saveFailed(const QString& message);
  void sweepFinished(bool ok, const QString& message);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void buildActions();
  void buildMenus();
  QWidget* buildViewPanel();
  QWidget* buildChartsPanel();
  void buildStatusBar();
  void loadSettings();
  void saveSettings();
  void addRecent(const QString& path);
  void rebuildRecentMenu();

  void onFrame(std::shared_ptr<const LiveFrame> frame);
  void showInView(std::shared_ptr<const Snapshot> snapshot, bool newSample);
  void onFits(std::shared_ptr<const LiveFits> fits);
  void scheduleFits();
  qint64 fitsWait() const;  ///< ms until new fits may go on the charts
  void showFits(std::shared_ptr<const LiveFits> fits);
  void showFitsOnCharts();
  void onState(std::shared_ptr<const SavedState> state);
  void onWorkerError(const QString& message);
  void onPicked(const view3d::PickResult& hit);
  void onRebuildRequested();
  void updateActions();

  void openDialog();
  void saveAction(bool askPath);
  void exportChartsDialog();
  void exportViewDialog();
  void exportElastonsDialog();
  void exportNetworkDialog();
  void exportHistogramsDialog();
  QString lastDir(const QString& key) const;
  void setLastDir(const QString& key, const QString& path);

  WorkbenchOptions options_;
  std::unique_ptr<QSettings> settings_;
  SessionController* controller_ = nullptr;
  SweepPanel* sweepPanel_ = nullptr;
  SessionSetup setup_;
  std::shared_ptr<const LiveFrame> frame_;
  std::shared_ptr<const LiveFits> fits_;
  std::uint64_t generation_ = 0;
  QString currentPath_, pendingSavePath_;
  bool interactiveSave_ = false;
  bool blowUpShown_ = false;  ///< the panel shows a blow-up's message

  ControlPanel* controls_ = nullptr;
  view3d::ForceNetworkView* view_ = nullptr;
  charts::HistogramChart *energyChart_ = nullptr, *forceChart_ = nullptr;
  charts::FitTable *energyTable_ = nullptr, *forceTable_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  QScrollArea* fitsScroll_ = nullptr;  ///< the Fits tab (scrolls as a whole on a short screen)
  QSplitter *mainSplitter_ = nullptr, *chartSplitter_ = nullptr;
  QLabel *fitSummary_ = nullptr, *forceSummary_ = nullptr;

  // View controls
  QComboBox *coloring_ = nullptr, *clipAxis_ = nullptr;
  QSlider *threshold_ = nullptr, *clipFraction_ = nullptr;
  QLabel* thresholdLabel_ = nullptr;
  QCheckBox *walls_ = nullptr, *spheres_ = nullptr, *chains_ = nullptr;
  QLabel* pickLabel_ = nullptr;
  QLabel* packingLabel_ = nullptr;
  QTimer* viewTimer_ = nullptr;
  std::shared_ptr<const Snapshot> viewPending_;
  QElapsedTimer viewClock_, renderClock_;
  qint64 viewInterval_ = 200;  ///< ms between pictures, from the measured cost of one
  bool rendering_ = false;
  // The two heavy things the GUI thread does while a sample runs (a new picture, new fits on the charts)
  // are spaced by kBreathMs, so that input and timers are served between them (issue 5: no GUI frame
  // over 100 ms). heavyClock_ restarts when either has been put on screen.
  static constexpr qint64 kBreathMs = 25;
  QTimer* fitsTimer_ = nullptr;
  std::shared_ptr<const LiveFits> fitsPending_;
  QElapsedTimer heavyClock_;

  // Status bar
  QLabel *statusState_ = nullptr, *statusStep_ = nullptr, *statusTime_ = nullptr,
         *statusUnbalanced_ = nullptr, *statusRatio_ = nullptr, *statusRate_ = nullptr,
         *statusBeta_ = nullptr;
  QProgressBar* statusProgress_ = nullptr;

  QMenu* recentMenu_ = nullptr;
  QAction* actions_[static_cast<int>(Action::ResetCamera) + 1] = {};  // ResetCamera: the last Action
};

}  // namespace elaston::window
