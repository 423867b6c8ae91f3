#include "window/main_window.h"

#include <QAction>
#include <QApplication>
#include <QChartView>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>
#include <exception>

#include "charts/chart_style.h"
#include "charts/fit_curves.h"
#include "charts/fit_table.h"
#include "charts/histogram_chart.h"
#include "charts/qtcharts_figure_renderer.h"
#include "charts/sweep_chart.h"
#include "elaston/stats/distributions.h"
#include "elaston/view3d/display.h"
#include "elaston/view3d/force_network_view.h"
#include "elaston/view3d/render_png.h"
#include "pipeline/files.h"
#include "pipeline/outputs.h"
#include "pipeline/parallel/thread_pool.h"
#include "pipeline/sample_run.h"
#include "pipeline/statefile/state_file.h"
#include "window/control_panel.h"
#include "window/session_controller.h"
#include "window/sweep_panel.h"

namespace elaston::window {

using charts::AxisMode;
using charts::formatNumber;
using charts::formatValueError;

namespace {

// Holds back the repaints of some widgets while a batch of changes is applied, then lets them repaint
// once, in the same pass of the event loop. Without it a fit result repainted the window four times
// (each chart's scene settles in two queued calls, and QProgressBar::setValue repaints at once), and
// with a QOpenGLWidget in the window every repaint composes the whole window: 10-15 ms each on
// llvmpipe, back to back. The scenes' queued calls and the pending layout requests are delivered
// before the repaints are let go, so what is painted is the settled chart.
class HeldRepaints {
 public:
  HeldRepaints(std::initializer_list<QWidget*> widgets, std::initializer_list<QObject*> scenes)
      : widgets_(widgets), scenes_(scenes) {
    for (QWidget*& w : widgets_) {
      if (w->updatesEnabled()) {
        w->setUpdatesEnabled(false);
      } else {
        w = nullptr;  // held by someone else: theirs to release
      }
    }
  }
  ~HeldRepaints() {
    if (!scenes_.empty()) QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
    for (QObject* s : scenes_) QCoreApplication::sendPostedEvents(s, QEvent::MetaCall);
    for (QWidget* w : widgets_)
      if (w) w->setUpdatesEnabled(true);
  }
  HeldRepaints(const HeldRepaints&) = delete;
  HeldRepaints& operator=(const HeldRepaints&) = delete;

 private:
  std::vector<QWidget*> widgets_;
  std::vector<QObject*> scenes_;
};

constexpr int kMaxRecent = 8;
constexpr std::size_t kLargeSample = 4000;  // spheres above which the view shows the strong network only

QString g(double v, int digits = 4) {
  return formatNumber(v, digits);
}

// "φ = 0.5837 · z = 5.51 · load-bearing: z = 6.12, ΔZ = 0.46 · 39 rattlers (3.6%)", with no line break
// inside "name = value" when the label wraps.
QString packingText(const Observables& o) {
  const QString eq = QStringLiteral("\u00a0=\u00a0");
  QString t =
      QStringLiteral("φ") + eq + g(o.packingFraction) + QStringLiteral(" · z") + eq + g(o.coordination, 3);
  if (o.spheres > o.rattlers) {
    t += QObject::tr(" · load-bearing: z") + eq + g(o.coordinationNonRattler, 3);
    if (std::isfinite(o.excessCoordination)) t += QStringLiteral(", ΔZ") + eq + g(o.excessCoordination, 2);
  }
  const double share =
      o.spheres > 0 ? 100.0 * static_cast<double>(o.rattlers) / static_cast<double>(o.spheres) : 0;
  t += QObject::tr(" · %1\u00a0rattlers (%2%)").arg(o.rattlers).arg(share, 0, 'f', 1);
  return t;
}

QString statusText(const LiveStatus& s) {
  if (s.running) return QObject::tr("Running");
  switch (s.status) {
    case RunStatus::Converged:
      return QObject::tr("At equilibrium");
    case RunStatus::StepLimit:
      return QObject::tr("Step limit reached");
    case RunStatus::BlewUp:
      return QObject::tr("Blew up");
    default:
      return QObject::tr("Paused");
  }
}

QLabel* statusLabel(QWidget* parent, const QString& tip, int minWidth) {
  auto* l = new QLabel(parent);
  l->setToolTip(tip);
  l->setMinimumWidth(minWidth);
  l->setAlignment(Qt::AlignCenter);
  return l;
}

}  // namespace

MainWindow::MainWindow(const WorkbenchOptions& options, QWidget* parent)
    : QMainWindow(parent), options_(options) {
  settings_ = options.settingsPath.isEmpty()
                  ? std::make_unique<QSettings>(QStringLiteral("Elaston"), QStringLiteral("Workbench"))
                  : std::make_unique<QSettings>(options.settingsPath, QSettings::IniFormat);
  setWindowTitle(tr("Elaston Workbench"));
  controller_ = new SessionController(this);

  controls_ = new ControlPanel;
  auto* scroll = new QScrollArea;
  scroll->setWidget(controls_);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setMinimumWidth(controls_->sizeHint().width() + 16);
  auto* dock = new QDockWidget(tr("Parameters"), this);
  dock->setObjectName("parametersDock");
  dock->setWidget(scroll);
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::LeftDockWidgetArea, dock);

  mainSplitter_ = new QSplitter(Qt::Horizontal, this);
  mainSplitter_->addWidget(buildViewPanel());
  mainSplitter_->addWidget(buildChartsPanel());
  mainSplitter_->setStretchFactor(0, 5);
  mainSplitter_->setStretchFactor(1, 6);
  mainSplitter_->setChildrenCollapsible(false);
  setCentralWidget(mainSplitter_);

  buildActions();
  buildMenus();
  buildStatusBar();

  connect(controller_, &SessionController::frameReady, this, &MainWindow::onFrame);
  connect(controller_, &SessionController::fitsReady, this, &MainWindow::onFits);
  connect(controller_, &SessionController::stateReady, this, &MainWindow::onState);
  connect(controller_, &SessionController::error, this, &MainWindow::onWorkerError);
  connect(controls_, &ControlPanel::pressureChanged, this, [this](double p) {
    setup_.task.pressure = p;
    controller_->setPressure(p);
  });
  connect(controls_, &ControlPanel::stressRatioChanged, this, [this](const std::array<double, 3>& r) {
    setup_.experiment.stressRatio = r;
    controller_->setStressRatio(r);
  });
  connect(controls_, &ControlPanel::knChanged, this, [this](double kn) {
    setup_.experiment.config.material.kn = kn;
    controller_->setKn(kn);
  });
  connect(controls_, &ControlPanel::tolerancesChanged, this, [this](const Tolerances& t) {
    setup_.experiment.config.tolerances = t;
    controller_->setTolerances(t);
  });
  connect(controls_, &ControlPanel::rebuildRequested, this, &MainWindow::onRebuildRequested);
  connect(this, &MainWindow::saveFailed, this, [this](const QString& m) {
    statusBar()->showMessage(tr("Not saved: %1").arg(m), 15000);
    if (interactiveSave_) QMessageBox::warning(this, tr("Save sample"), m);
    interactiveSave_ = false;
  });
  connect(this, &MainWindow::sampleSaved, this, [this] { interactiveSave_ = false; });

  loadSettings();

  setup_ = presetSetup(options.preset);
  controls_->setSetup(setup_);
  controller_->rebuild(setup_);
  if (!options.openPath.isEmpty()) {
    const QString err = openSample(options.openPath);
    if (!err.isEmpty()) statusBar()->showMessage(err, 10000);
  }
  updateActions();
}

MainWindow::~MainWindow() {
  sweepPanel_->cancelSweep();
  controller_->shutdown();
}

// ---- building
// ----------------------------------------------------------------------------------------------

QWidget* MainWindow::buildViewPanel() {
  auto* panel = new QWidget;
  auto* layout = new QVBoxLayout(panel);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->setSpacing(4);

  auto* bar1 = new QHBoxLayout;
  bar1->setSpacing(6);
  coloring_ = new QComboBox(panel);
  coloring_->addItem(tr("Spheres: plain"), static_cast<int>(view3d::SphereColoring::Plain));
  coloring_->addItem(tr("Spheres: energy"), static_cast<int>(view3d::SphereColoring::Energy));
  coloring_->setToolTip(
      tr("Colour of the spheres: one neutral colour, or the summed energy of their contacts "
         "(chains are always coloured by their energy)"));
  bar1->addWidget(coloring_);
  walls_ = new QCheckBox(tr("Walls"), panel);
  walls_->setChecked(true);
  spheres_ = new QCheckBox(tr("Spheres"), panel);
  spheres_->setChecked(true);
  chains_ = new QCheckBox(tr("Chains"), panel);
  chains_->setChecked(true);
  bar1->addWidget(walls_);
  bar1->addWidget(spheres_);
  bar1->addWidget(chains_);
  bar1->addStretch(1);
  layout->addLayout(bar1);

  auto* bar2 = new QHBoxLayout;
  bar2->setSpacing(6);
  bar2->addWidget(new QLabel(tr("Chains F >"), panel));
  threshold_ = new QSlider(Qt::Horizontal, panel);
  threshold_->setRange(0, 40);  // k in tenths
  threshold_->setValue(0);
  threshold_->setToolTip(tr("Draw only the contacts carrying more than k times the mean force"));
  threshold_->setMinimumWidth(60);
  bar2->addWidget(threshold_, 1);
  thresholdLabel_ = new QLabel(panel);
  thresholdLabel_->setMinimumWidth(52);
  bar2->addWidget(thresholdLabel_);
  layout->addLayout(bar2);
  auto* bar3 = new QHBoxLayout;
  bar3->setSpacing(6);
  bar3->addWidget(new QLabel(tr("Clip"), panel));
  clipAxis_ = new QComboBox(panel);
  clipAxis_->addItem(tr("none"), static_cast<int>(view3d::ClipAxis::None));
  clipAxis_->addItem(QStringLiteral("x"), static_cast<int>(view3d::ClipAxis::X));
  clipAxis_->addItem(QStringLiteral("y"), static_cast<int>(view3d::ClipAxis::Y));
  clipAxis_->addItem(QStringLiteral("z"), static_cast<int>(view3d::ClipAxis::Z));
  clipAxis_->setToolTip(tr("Clipping plane normal to this axis: only spheres below it are drawn"));
  bar3->addWidget(clipAxis_);
  clipFraction_ = new QSlider(Qt::Horizontal, panel);
  clipFraction_->setRange(0, 100);
  clipFraction_->setValue(50);
  clipFraction_->setEnabled(false);
  clipFraction_->setMinimumWidth(60);
  clipFraction_->setToolTip(tr("Position of the clipping plane across the box"));
  bar3->addWidget(clipFraction_, 1);
  auto* resetCam = new QToolButton(panel);
  resetCam->setText(tr("Reset camera"));
  resetCam->setToolTip(tr("Back to the default view of the whole box (R in the view)"));
  bar3->addWidget(resetCam);
  layout->addLayout(bar3);

  view_ = new view3d::ForceNetworkView(panel);
  view_->setMinimumSize(300, 300);
  view_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  layout->addWidget(view_, 1);
  viewTimer_ = new QTimer(this);
  viewTimer_->setSingleShot(true);
  connect(viewTimer_, &QTimer::timeout, this, [this] {
    if (!viewPending_) return;
    if (const qint64 since = heavyClock_.elapsed(); since < kBreathMs) {
      viewTimer_->start(static_cast<int>(kBreathMs - since));
      return;
    }
    renderClock_.restart();
    rendering_ = true;
    viewClock_.restart();
    view_->setSnapshot(std::move(viewPending_));
    viewPending_.reset();
  });
  connect(view_, &QOpenGLWidget::frameSwapped, this, [this] {
    if (!rendering_) return;
    rendering_ = false;
    const qint64 cost = renderClock_.elapsed();
    viewInterval_ = std::clamp<qint64>(5 * cost, 200, 2000);
    heavyClock_.restart();
    if (fitsPending_) scheduleFits();
  });
  viewClock_.start();
  heavyClock_.start();
  fitsTimer_ = new QTimer(this);
  fitsTimer_->setSingleShot(true);
  connect(fitsTimer_, &QTimer::timeout, this, [this] {
    if (!fitsPending_) return;
    if (fitsWait() > 0) {  // a picture was asked for or went on screen since this was scheduled
      scheduleFits();
      return;
    }
    showFits(std::move(fitsPending_));  // leaves fitsPending_ empty
    heavyClock_.restart();
  });

  packingLabel_ = new QLabel(panel);
  packingLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  packingLabel_->setWordWrap(true);  // on two lines in a narrow panel, not a wider window
  packingLabel_->setToolTip(
      tr("φ: packing fraction. z: sphere-sphere contacts per sphere. Load-bearing: the spheres left when "
         "the rattlers (fewer than 4 contacts, 2 with friction, walls included) are taken away; their z "
         "counts wall contacts, and ΔZ = 2 (N_c − N_dof) / N_nr is their excess over isostaticity "
         "(≥ 0 for a rigid frictionless packing; not defined with friction)."));
  layout->addWidget(packingLabel_);
  pickLabel_ = new QLabel(tr("Click a sphere or a force chain to read it."), panel);
  pickLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  pickLabel_->setMinimumHeight(38);
  pickLabel_->setWordWrap(true);
  pickLabel_->setFrameShape(QFrame::StyledPanel);
  pickLabel_->setMargin(4);
  layout->addWidget(pickLabel_);

  auto updateThreshold = [this] {
    const double k = threshold_->value() / 10.0;
    thresholdLabel_->setText(k > 0 ? QStringLiteral("%1 ⟨F⟩").arg(k, 0, 'f', 1) : tr("all"));
    view_->setChainThreshold(k);
  };
  connect(threshold_, &QSlider::valueChanged, this, updateThreshold);
  updateThreshold();
  connect(walls_, &QCheckBox::toggled, view_, &view3d::ForceNetworkView::setWallsVisible);
  connect(spheres_, &QCheckBox::toggled, view_, &view3d::ForceNetworkView::setSpheresVisible);
  connect(chains_, &QCheckBox::toggled, view_, &view3d::ForceNetworkView::setChainsVisible);
  connect(coloring_, &QComboBox::currentIndexChanged, this, [this] {
    view_->setSphereColoring(static_cast<view3d::SphereColoring>(coloring_->currentData().toInt()));
  });
  auto updateClip = [this] {
    const auto axis = static_cast<view3d::ClipAxis>(clipAxis_->currentData().toInt());
    clipFraction_->setEnabled(axis != view3d::ClipAxis::None);
    view_->setClipPlane(axis, clipFraction_->value() / 100.0);
  };
  connect(clipAxis_, &QComboBox::currentIndexChanged, this, updateClip);
  connect(clipFraction_, &QSlider::valueChanged, this, updateClip);
  connect(resetCam, &QToolButton::clicked, view_, &view3d::ForceNetworkView::resetCamera);
  connect(view_, &view3d::ForceNetworkView::picked, this, &MainWindow::onPicked);
  return panel;
}

QWidget* MainWindow::buildChartsPanel() {
  tabs_ = new QTabWidget;
  tabs_->setDocumentMode(true);

  chartSplitter_ = new QSplitter(Qt::Vertical);
  energyChart_ = new charts::HistogramChart;
  energyChart_->setLabels("Elastic energy of the contacts", "E", "P(E)");
  forceChart_ = new charts::HistogramChart;
  forceChart_->setLabels("Normal contact force", "F", "P(F)");
  chartSplitter_->addWidget(energyChart_);
  chartSplitter_->addWidget(forceChart_);
  chartSplitter_->setChildrenCollapsible(false);
  tabs_->addTab(chartSplitter_, tr("Histograms"));

  auto* fits = new QWidget;
  auto* fl = new QVBoxLayout(fits);
  // Short titles: a group box is at least as wide as its title, and the window's minimum width is the sum
  // of its panels' (the R² column's header tooltip says where R² comes from).
  auto* eg = new QGroupBox(tr("Energy laws: maximum likelihood on E"));
  eg->setToolTip(
      tr("Unbinned maximum likelihood on the elaston energies; R² is that of the letter's "
         "least-squares fit to the histogram."));
  auto* el = new QVBoxLayout(eg);
  energyTable_ = new charts::FitTable;
  // Parameters in full (with errors and bound remarks), wrapped so that every column stays in view; the
  // table scrolls sideways only when the panel is narrower than its numbers.
  energyTable_->setHorizontalScrollMode(QAbstractItemView::ScrollPerPixel);
  fitSummary_ = new QLabel;
  fitSummary_->setWordWrap(true);
  fitSummary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  el->addWidget(energyTable_, 1);
  el->addWidget(fitSummary_);
  auto* fg = new QGroupBox(tr("Force laws: maximum likelihood on f = F / ⟨F⟩"));
  auto* fgl = new QVBoxLayout(fg);
  forceTable_ = new charts::FitTable;
  forceTable_->setHorizontalScrollMode(QAbstractItemView::ScrollPerPixel);
  forceSummary_ = new QLabel;
  forceSummary_->setWordWrap(true);
  forceSummary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  fgl->addWidget(forceTable_, 1);
  fgl->addWidget(forceSummary_);
  fl->addWidget(eg, 2);
  fl->addWidget(fg, 3);
  // The tables ask for the height of all their rows; on a short screen the tab scrolls as a whole
  // rather than squeezing each table to a row and a half behind its own scroll bar.
  fitsScroll_ = new QScrollArea;
  fitsScroll_->setWidgetResizable(true);
  fitsScroll_->setFrameShape(QFrame::NoFrame);
  fitsScroll_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  fitsScroll_->setWidget(fits);
  tabs_->addTab(fitsScroll_, tr("Fits"));

  sweepPanel_ = new SweepPanel(settings_.get(), controls_, view_);
  tabs_->addTab(sweepPanel_, tr("Sweep"));
  connect(sweepPanel_, &SweepPanel::runningChanged, this, &MainWindow::updateActions);
  connect(sweepPanel_, &SweepPanel::startedFromDialog, this,
          [this] { tabs_->setCurrentWidget(sweepPanel_); });
  connect(sweepPanel_, &SweepPanel::sweepFinished, this, &MainWindow::sweepFinished);

  connect(energyChart_, &charts::HistogramChart::axisModeChanged, this, [this] { showFitsOnCharts(); });
  connect(forceChart_, &charts::HistogramChart::axisModeChanged, this, [this] { showFitsOnCharts(); });
  return tabs_;
}

void MainWindow::buildActions() {
  auto make = [this](Action a, const QString& text, const QKeySequence& key, const QString& tip, auto slot) {
    auto* act = new QAction(text, this);
    if (!key.isEmpty()) act->setShortcut(key);
    act->setToolTip(tip + (key.isEmpty()
                               ? QString()
                               : QStringLiteral(" (%1)").arg(key.toString(QKeySequence::NativeText))));
    act->setStatusTip(tip);
    connect(act, &QAction::triggered, this, slot);
    actions_[static_cast<int>(a)] = act;
    return act;
  };
  make(Action::Open, tr("&Open sample..."), QKeySequence::Open, tr("Open a sample state file (HDF5)"),
       [this] { openDialog(); });
  make(Action::Save, tr("&Save sample"), QKeySequence::Save, tr("Save the sample's state (HDF5)"),
       [this] { saveAction(false); });
  make(Action::SaveAs, tr("Save sample &as..."), QKeySequence::SaveAs,
       tr("Save the sample's state under a new name"), [this] { saveAction(true); });
  make(Action::ExportCharts, tr("&Charts (PNG, SVG)..."), QKeySequence(tr("Ctrl+E")),
       tr("Export the histograms (and the sweep panels) as PNG and SVG"), [this] { exportChartsDialog(); });
  make(Action::ExportView, tr("&3D view (PNG)..."), QKeySequence(tr("Ctrl+Shift+E")),
       tr("Render the 3D view to a PNG at a chosen resolution"), [this] { exportViewDialog(); });
  make(Action::ExportElastons, tr("&Elastons (CSV)..."), QKeySequence(),
       tr("Every contact of the sample as CSV (as samples/<id>/elastons.csv)"),
       [this] { exportElastonsDialog(); });
  make(Action::ExportNetwork, tr("Contact &network for ParaView (VTKHDF)..."), QKeySequence(),
       tr("The spheres and the contact network as a VTKHDF file that ParaView opens (as "
          "samples/<id>/network.vtkhdf)"),
       [this] { exportNetworkDialog(); });
  make(Action::ExportHistograms, tr("&Histograms (CSV)..."), QKeySequence(),
       tr("The energy and force histograms and fitted laws as CSV"), [this] { exportHistogramsDialog(); });
  make(Action::Quit, tr("&Quit"), QKeySequence::Quit, tr("Quit the workbench"), [this] { close(); });
  make(Action::Run, tr("&Run"), QKeySequence(tr("Ctrl+R")), tr("Relax the sample towards static equilibrium"),
       [this] { controller_->run(); });
  make(Action::Pause, tr("&Pause"), QKeySequence(tr("Ctrl+P")), tr("Pause the run"),
       [this] { controller_->pause(); });
  make(Action::Step, tr("S&tep"), QKeySequence(tr("Ctrl+T")),
       tr("Advance by the number of steps set in the panel"),
       [this] { controller_->step(controls_->stepSize()); });
  make(Action::Reset, tr("R&eset"), QKeySequence(tr("Ctrl+Shift+R")),
       tr("Rebuild the sample from the lattice with the current parameters"), [this] {
         setup_ = controls_->setup();
         controller_->rebuild(setup_);
       });
  make(Action::RunSweep, tr("Run &sweep..."), QKeySequence(tr("Ctrl+Shift+W")),
       tr("Run a pressure sweep into a folder, as `elaston run` does"),
       [this] { sweepPanel_->sweepDialog(); });
  make(Action::CancelSweep, tr("&Cancel sweep"), QKeySequence(),
       tr("Stop the sweep (finished samples stay: run it again to resume)"), [this] { cancelSweep(); });
  make(Action::ResetCamera, tr("Reset &camera"), QKeySequence(tr("Ctrl+0")), tr("Back to the default view"),
       [this] { view_->resetCamera(); });
  auto std = [this](Action a, QStyle::StandardPixmap p) { action(a)->setIcon(style()->standardIcon(p)); };
  std(Action::Run, QStyle::SP_MediaPlay);
  std(Action::Pause, QStyle::SP_MediaPause);
  std(Action::Step, QStyle::SP_MediaSeekForward);
  std(Action::Reset, QStyle::SP_BrowserReload);
  std(Action::Open, QStyle::SP_DialogOpenButton);
  std(Action::Save, QStyle::SP_DialogSaveButton);
}

QAction* MainWindow::action(Action a) const {
  return actions_[static_cast<int>(a)];
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(action(Action::Open));
  recentMenu_ = file->addMenu(tr("Open &recent"));
  file->addSeparator();
  file->addAction(action(Action::Save));
  file->addAction(action(Action::SaveAs));
  file->addSeparator();
  QMenu* exp = file->addMenu(tr("&Export"));
  exp->addAction(action(Action::ExportCharts));
  exp->addAction(action(Action::ExportView));
  exp->addAction(action(Action::ExportElastons));
  exp->addAction(action(Action::ExportNetwork));
  exp->addAction(action(Action::ExportHistograms));
  file->addSeparator();
  file->addAction(action(Action::Quit));

  QMenu* sim = menuBar()->addMenu(tr("&Simulation"));
  sim->addAction(action(Action::Run));
  sim->addAction(action(Action::Pause));
  sim->addAction(action(Action::Step));
  sim->addSeparator();
  sim->addAction(action(Action::Reset));

  QMenu* sweep = menuBar()->addMenu(tr("S&weep"));
  sweep->addAction(action(Action::RunSweep));
  sweep->addAction(action(Action::CancelSweep));

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(action(Action::ResetCamera));
  for (auto* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Elaston Workbench"), this, [this] {
    QMessageBox::about(
        this, tr("About Elaston Workbench"),
        tr("<h3>Elaston Workbench</h3><p>Contact forces in granular packings: a DEM of the true "
           "triaxial test and the statistics of the elastic energy stored in the contacts "
           "(Bose-Einstein against Maxwell-Boltzmann and the rival force laws).</p>"));
  });
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);

  auto* tb = addToolBar(tr("Simulation"));
  tb->setObjectName("simulationToolBar");
  tb->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  tb->addAction(action(Action::Run));
  tb->addAction(action(Action::Pause));
  tb->addAction(action(Action::Step));
  tb->addAction(action(Action::Reset));
  tb->addSeparator();
  tb->addAction(action(Action::Open));
  tb->addAction(action(Action::Save));
}

void MainWindow::buildStatusBar() {
  QStatusBar* sb = statusBar();
  statusState_ = statusLabel(sb, tr("Run state"), 110);
  statusStep_ = statusLabel(sb, tr("Steps taken"), 90);
  statusTime_ = statusLabel(sb, tr("Simulated time"), 90);
  statusUnbalanced_ =
      statusLabel(sb, tr("Unbalanced force ratio: mean |net force| / mean |contact force|"), 130);
  statusRatio_ = statusLabel(sb, tr("Kinetic / elastic energy ratio"), 130);
  statusRate_ = statusLabel(sb, tr("Steps per second of the simulation worker"), 90);
  statusBeta_ = statusLabel(sb, tr("Bose-Einstein beta of the energies (maximum likelihood)"), 150);
  statusProgress_ = new QProgressBar(sb);
  statusProgress_->setRange(0, 1000);
  statusProgress_->setMaximumWidth(160);
  statusProgress_->setFormat(tr("equilibrium %p%"));
  // Its text on one line at any window width (at 1024 px the bar was squeezed and the text wrapped).
  statusProgress_->setMinimumWidth(statusProgress_->fontMetrics().horizontalAdvance(tr("equilibrium 100%")) +
                                   24);
  statusProgress_->setToolTip(
      tr("Towards static equilibrium: the slowest of log(measure) / log(tolerance) "
         "over the unbalanced force, the energy ratio and the wall stress error"));
  for (QWidget* w : std::initializer_list<QWidget*>{statusState_, statusStep_, statusTime_, statusUnbalanced_,
                                                    statusRatio_, statusRate_, statusBeta_})
    sb->addPermanentWidget(w);
  sb->addPermanentWidget(statusProgress_);
}

// ---- settings
// ----------------------------------------------------------------------------------------------

void MainWindow::loadSettings() {
  QSettings& s = *settings_;
  const QByteArray geo = s.value("window/geometry").toByteArray();
  if (geo.isEmpty() || !restoreGeometry(geo)) {
    const QRect avail = screen() ? screen()->availableGeometry() : QRect(0, 0, 1440, 900);
    resize(std::min(1440, avail.width() - 40), std::min(900, avail.height() - 60));
  }
  restoreState(s.value("window/state").toByteArray());
  mainSplitter_->restoreState(s.value("window/mainSplitter").toByteArray());
  chartSplitter_->restoreState(s.value("window/chartSplitter").toByteArray());
  threshold_->setValue(s.value("view/threshold", 0).toInt());
  walls_->setChecked(s.value("view/walls", true).toBool());
  spheres_->setChecked(s.value("view/spheres", true).toBool());
  chains_->setChecked(s.value("view/chains", true).toBool());
  coloring_->setCurrentIndex(std::clamp(s.value("view/coloring", 0).toInt(), 0, coloring_->count() - 1));
  energyChart_->setAxisMode(static_cast<AxisMode>(std::clamp(s.value("charts/energyMode", 1).toInt(), 0, 2)));
  forceChart_->setAxisMode(static_cast<AxisMode>(std::clamp(s.value("charts/forceMode", 1).toInt(), 0, 2)));
  controls_->stepSizeBox()->setValue(s.value("run/stepSize", 100).toInt());
  tabs_->setCurrentIndex(std::clamp(s.value("window/tab", 0).toInt(), 0, tabs_->count() - 1));
  rebuildRecentMenu();
}

void MainWindow::saveSettings() {
  QSettings& s = *settings_;
  s.setValue("window/geometry", saveGeometry());
  s.setValue("window/state", saveState());
  s.setValue("window/mainSplitter", mainSplitter_->saveState());
  s.setValue("window/chartSplitter", chartSplitter_->saveState());
  s.setValue("window/tab", tabs_->currentIndex());
  s.setValue("view/threshold", threshold_->value());
  s.setValue("view/walls", walls_->isChecked());
  s.setValue("view/spheres", spheres_->isChecked());
  s.setValue("view/chains", chains_->isChecked());
  s.setValue("view/coloring", coloring_->currentIndex());
  s.setValue("charts/energyMode", static_cast<int>(energyChart_->axisMode()));
  s.setValue("charts/forceMode", static_cast<int>(forceChart_->axisMode()));
  s.setValue("run/stepSize", controls_->stepSizeBox()->value());
  s.sync();
}

void MainWindow::addRecent(const QString& path) {
  QStringList list = settings_->value("files/recent").toStringList();
  const QString abs = QFileInfo(path).absoluteFilePath();
  list.removeAll(abs);
  list.prepend(abs);
  while (list.size() > kMaxRecent) list.removeLast();
  settings_->setValue("files/recent", list);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList list = settings_->value("files/recent").toStringList();
  int i = 0;
  for (const QString& p : list) {
    QAction* a = recentMenu_->addAction(QStringLiteral("&%1 %2").arg(++i).arg(QFileInfo(p).fileName()));
    a->setToolTip(p);
    a->setStatusTip(p);
    connect(a, &QAction::triggered, this, [this, p] {
      const QString err = openSample(p);
      if (!err.isEmpty()) QMessageBox::warning(this, tr("Open sample"), err);
    });
  }
  recentMenu_->setEnabled(!list.isEmpty());
  if (!list.isEmpty()) {
    recentMenu_->addSeparator();
    recentMenu_->addAction(tr("Clear the list"), this, [this] {
      settings_->setValue("files/recent", QStringList());
      rebuildRecentMenu();
    });
  }
}

QString MainWindow::lastDir(const QString& key) const {
  return settings_->value("dirs/" + key, QDir::homePath()).toString();
}

void MainWindow::setLastDir(const QString& key, const QString& path) {
  const QFileInfo fi(path);
  settings_->setValue("dirs/" + key, fi.isDir() ? fi.absoluteFilePath() : fi.absolutePath());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  // Finished samples are in the folder already: the same sweep resumes where it stopped.
  sweepPanel_->cancelSweep();
  saveSettings();
  controller_->shutdown();
  event->accept();
}

// ---- live data
// ---------------------------------------------------------------------------------------------

SessionSetup MainWindow::currentSetup() const {
  return setup_;
}

void MainWindow::onFrame(std::shared_ptr<const LiveFrame> frame) {
  const bool newSample = !frame_ || frame->status.generation != frame_->status.generation;
  frame_ = frame;
  if (newSample) pickLabel_->setText(tr("Click a sphere or a force chain to read it."));
  showInView(frame->snapshot, newSample);  // a large sample says there what the view leaves out
  if (newSample) {
    generation_ = frame->status.generation;
    if (!fits_ || fits_->generation != generation_) {
      energyChart_->clearCurves();
      forceChart_->clearCurves();
      energyChart_->setHistogramData({}, {}, {});
      forceChart_->setHistogramData({}, {}, {});
      energyTable_->clearRows();
      forceTable_->clearRows();
      statusBeta_->setText(QStringLiteral("β —"));
    }
  }
  const HeldRepaints held({statusBar()}, {});
  const LiveStatus& s = frame->status;
  if (frame->snapshot) packingLabel_->setText(packingText(frame->snapshot->observables));
  statusState_->setText(statusText(s));
  const QString color = s.status == RunStatus::BlewUp                    ? QStringLiteral("#b00020")
                        : s.status == RunStatus::Converged && !s.running ? QStringLiteral("#007a3d")
                                                                         : QString();
  if (statusState_->property("stateColor").toString() != color) {
    statusState_->setProperty("stateColor", color);
    statusState_->setStyleSheet(color.isEmpty() ? QString()
                                                : QStringLiteral("color: %1; font-weight: bold;").arg(color));
  }
  statusStep_->setText(tr("step %1").arg(s.step));
  statusTime_->setText(QStringLiteral("t = %1").arg(g(s.time)));
  statusUnbalanced_->setText(tr("unbalanced %1").arg(g(s.unbalancedForce, 3)));
  statusRatio_->setText(QStringLiteral("E_kin/E_el %1").arg(g(s.kineticRatio, 3)));
  statusRate_->setText(s.running ? tr("%1 steps/s").arg(std::lround(s.stepsPerSecond)) : tr("— steps/s"));
  statusProgress_->setValue(static_cast<int>(std::lround(1000 * s.progress)));
  if (!s.message.empty() && !s.running) statusBar()->showMessage(QString::fromStdString(s.message), 15000);
  // A blow-up's cause and fix stay in view in the panel: the status bar's message has little room beside
  // its fields (it was not seen at all at 1280 px). The panel shows the values of the state the sample
  // went back to; a new pressure or Kn lets it go on from there. The message goes once it does.
  if (s.status == RunStatus::BlewUp && !s.message.empty()) {
    if (!blowUpShown_) {
      SessionSetup back = controls_->setup();
      back.task.pressure = s.pressure;
      back.experiment.config.material.kn = s.kn;
      controls_->setSetup(back);
      setup_ = back;
    }
    controls_->showMessage(tr("Blew up %1").arg(QString::fromStdString(s.message)), true);
    blowUpShown_ = true;
  } else if (blowUpShown_) {
    controls_->showMessage(QString(), false);
    blowUpShown_ = false;
  }
  const QString title =
      tr("Elaston Workbench — %1 spheres, p = %2, Kn = %3").arg(s.spheres).arg(g(s.pressure)).arg(g(s.kn));
  if (title != windowTitle()) setWindowTitle(title);
  updateActions();
  emit frameShown(frame);
}

void MainWindow::showInView(std::shared_ptr<const Snapshot> snapshot, bool newSample) {
  if (newSample) {
    // A large packing draws its strong network (F > <F>, Radjai's "strong" contacts) unless the user chose
    // a threshold: every one of ~3 chains a sphere costs too much to render a few times a second.
    const auto n = snapshot ? snapshot->positions.size() : 0;
    if (n > kLargeSample && threshold_->value() == 0) {
      threshold_->setValue(10);
      // Under the view, where it stays until a pick (the status bar had room for its first 40 characters).
      pickLabel_->setText(tr("%1 spheres: showing the strong force network (F > ⟨F⟩); move the chain "
                             "threshold to 0 to draw every contact. Click a sphere or a chain to read it.")
                              .arg(n));
    }
    viewPending_.reset();
    viewTimer_->stop();
    view_->setSnapshot(std::move(snapshot));
    view_->resetCamera();
    viewClock_.restart();
    return;
  }
  // Paced: a new picture at most every viewInterval_, which follows the measured cost of a picture, so that
  // drawing takes at most about a fifth of the GUI thread's time however large the sample.
  viewPending_ = std::move(snapshot);
  if (viewTimer_->isActive()) return;
  const qint64 wait = std::max<qint64>(0, viewInterval_ - viewClock_.elapsed());
  viewTimer_->start(static_cast<int>(wait));
}

void MainWindow::onFits(std::shared_ptr<const LiveFits> fits) {
  if (!frame_ || fits->generation != frame_->status.generation) return;  // of a sample since replaced
  fitsPending_ = std::move(fits);  // a newer result replaces one not yet shown
  scheduleFits();
}

// After the picture being drawn is on screen (frameSwapped calls this again), or at the latest 300 ms
// after it was asked for (a hidden view never swaps), and kBreathMs after the last heavy update.
qint64 MainWindow::fitsWait() const {
  qint64 wait = kBreathMs - heavyClock_.elapsed();
  if (rendering_) wait = std::max(wait, 300 - renderClock_.elapsed());
  return std::max<qint64>(0, wait);
}

void MainWindow::scheduleFits() {
  fitsTimer_->start(static_cast<int>(fitsWait()));
}

void MainWindow::showFits(std::shared_ptr<const LiveFits> fits) {
  if (!frame_ || fits->generation != frame_->status.generation) return;  // of a sample since replaced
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
    const auto& be = f.energyModels.boseEinstein;
    statusBeta_->setText(QStringLiteral("β = %1").arg(formatValueError(be.beta, be.betaError)));
  } else {
    energyTable_->clearRows();
    fitSummary_->setText(QString::fromStdString(f.message));
    statusBeta_->setText(QStringLiteral("β —"));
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

void MainWindow::showFitsOnCharts() {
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
    // The same maximum-likelihood laws as on the energy chart, as force laws: with F = Kn delta and
    // E = F^2 / (2 Kn), P_F(F) = P_E(F^2 / (2 Kn)) F / Kn (stats::ForceLaw).
    forceChart_->clearCurves();
    if (f.ok && f.kn > 0) {
      const auto& h =
          forceChart_->axisMode() == AxisMode::LogLog && f.forceLog ? *f.forceLog : *f.forceLinear;
      const charts::CurveRange range = charts::curveRange(h);
      const auto& be = f.energyModels.boseEinstein;
      const auto& mb = f.energyModels.maxwellBoltzmann;
      try {
        if (be.ok && be.beta > 0 && std::isfinite(be.beta) && !std::isnan(be.mu)) {
          charts::Curve c;
          if (std::isinf(be.mu)) {
            const stats::MaxwellBoltzmannForce law(stats::MaxwellBoltzmannEnergy(be.beta), f.kn);
            c = charts::sampleCurve([&](double x) { return law.pdf(x); }, range);
          } else {
            const stats::BoseEinsteinForce law(stats::BoseEinsteinEnergy(be.beta, std::min(be.mu, 0.0)),
                                               f.kn);
            c = charts::sampleCurve([&](double x) { return law.pdf(x); }, range);
          }
          forceChart_->setCurve(charts::HistogramChart::kBoseEinsteinCurve, std::move(c.x), std::move(c.y));
        }
        if (mb.ok && mb.beta > 0 && std::isfinite(mb.beta)) {
          const stats::MaxwellBoltzmannForce law(stats::MaxwellBoltzmannEnergy(mb.beta), f.kn);
          charts::Curve c = charts::sampleCurve([&](double x) { return law.pdf(x); }, range);
          forceChart_->setCurve(charts::HistogramChart::kMaxwellBoltzmannCurve, std::move(c.x),
                                std::move(c.y));
        }
      } catch (const std::exception&) {
        forceChart_->clearCurves();
      }
    }
  }
}

void MainWindow::onPicked(const view3d::PickResult& hit) {
  using K = view3d::PickResult::Kind;
  const std::shared_ptr<const Snapshot> shown = view_->snapshot();  // what was clicked on (may lag frame_)
  if (hit.kind == K::Chain) {
    const Elaston& c = hit.contact;
    auto who = [](std::int64_t id) {
      static const char* walls[6] = {"wall x-", "wall x+", "wall y-", "wall y+", "wall z-", "wall z+"};
      return id >= 0 ? tr("sphere %1").arg(id)
                     : QString::fromLatin1(walls[std::clamp<std::int64_t>(-id - 1, 0, 5)]);
    };
    pickLabel_->setText(
        tr("<b>Contact %1</b> (%2 – %3): normal force F = %4, overlap δ = %5, energy E = %6%7")
            .arg(hit.elastonIndex)
            .arg(who(c.a), who(c.b))
            .arg(g(c.normalForce), g(c.overlap), g(c.energy))
            .arg(frame_ && frame_->snapshot && frame_->snapshot->observables.meanContactForce > 0
                     ? tr(", F/⟨F⟩ = %1")
                           .arg(g(c.normalForce / frame_->snapshot->observables.meanContactForce, 3))
                     : QString()));
  } else if (hit.kind == K::Sphere) {
    int contacts = 0;
    double fmax = 0, fsum = 0, dmax = 0;
    if (shown) {
      for (const Elaston& c : shown->elastons) {
        if (c.a != hit.sphereId && c.b != hit.sphereId) continue;
        ++contacts;
        fmax = std::max(fmax, c.normalForce);
        fsum += c.normalForce;
        dmax = std::max(dmax, c.overlap);
      }
    }
    pickLabel_->setText(tr("<b>Sphere %1</b>: %2 contacts, summed force %3 (largest %4), largest overlap %5, "
                           "stored energy %6")
                            .arg(hit.sphereId)
                            .arg(contacts)
                            .arg(g(fsum), g(fmax), g(dmax), g(hit.sphereEnergy)));
  }
}

void MainWindow::onWorkerError(const QString& message) {
  controls_->showMessage(message, true);
  statusBar()->showMessage(message, 15000);
}

void MainWindow::onRebuildRequested() {
  setup_ = controls_->setup();
  controller_->rebuild(setup_);
}

void MainWindow::updateActions() {
  const bool running = frame_ && frame_->status.running;
  // After a blow-up too: the sample is at its last good state and may go on from there.
  action(Action::Run)->setEnabled(!running);
  action(Action::Pause)->setEnabled(running);
  action(Action::Step)->setEnabled(!running);
  const bool sweeping = sweepPanel_->running();
  action(Action::RunSweep)->setEnabled(!sweeping);
  action(Action::CancelSweep)->setEnabled(sweeping);
}

// ---- files
// -------------------------------------------------------------------------------------------------

QString MainWindow::openSample(const QString& path) {
  try {
    const std::string p = path.toStdString();
    pipeline::LoadedState loaded = pipeline::readStateFile(p);
    SessionSetup s;
    s.experiment = pipeline::parseExperiment(loaded.meta.experimentJson, pipeline::Experiment{}, p);
    s.task.id = loaded.meta.sampleId;
    s.task.pressure = loaded.meta.pressure;
    s.task.seed = loaded.meta.seed;
    int pi = -1, si = -1;
    if (std::sscanf(loaded.meta.sampleId.c_str(), "p%d_s%d", &pi, &si) == 2) {
      s.task.pressureIndex = pi;
      s.task.sampleIndex = si;
    }
    // The live Kn and tolerances are those of the state (the experiment's may predate a live change).
    s.experiment.config.material.kn = loaded.state.config.material.kn;
    auto sim = pipeline::simulationFromState(loaded.state);
    setup_ = s;
    controls_->setSetup(s);
    controller_->adopt(s, std::move(sim));
    currentPath_ = path;
    addRecent(path);
    setLastDir("samples", path);
    statusBar()->showMessage(tr("Opened %1").arg(path), 5000);
    return {};
  } catch (const std::exception& ex) {
    return QString::fromUtf8(ex.what());
  }
}

void MainWindow::saveSample(const QString& path) {
  pendingSavePath_ = path;
  controller_->requestState();
}

void MainWindow::onState(std::shared_ptr<const SavedState> state) {
  if (pendingSavePath_.isEmpty()) return;
  const QString path = pendingSavePath_;
  pendingSavePath_.clear();
  try {
    pipeline::StateFileMeta meta;
    meta.experimentJson = state->experimentJson;
    meta.sampleId = state->task.id;
    meta.pressure = state->task.pressure;
    meta.seed = state->task.seed;
    meta.status = state->status;
    pipeline::writeStateFile(path.toStdString(), state->state, meta);
  } catch (const std::exception& ex) {
    emit saveFailed(QString::fromUtf8(ex.what()));
    return;
  }
  currentPath_ = path;
  addRecent(path);
  setLastDir("samples", path);
  statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
  emit sampleSaved(path, static_cast<quint64>(state->stateHash));
}

QString MainWindow::exportCharts(const QString& dir, int width, int height) {
  try {
    pipeline::makeDirectories(dir.toStdString());
    const std::string d = dir.toStdString() + "/";
    energyChart_->exportFigure(d + "energy_histogram.png", d + "energy_histogram.svg", width, height);
    forceChart_->exportFigure(d + "force_histogram.png", d + "force_histogram.svg", width, height);
    if (!sweepPanel_->chart()->samples().empty()) {
      sweepPanel_->chart()->exportFigure(charts::SweepChart::Panel::BetaVsWork, d + "beta_vs_work.png",
                                         d + "beta_vs_work.svg", width, height);
      sweepPanel_->chart()->exportFigure(charts::SweepChart::Panel::EnergyVsInverseBeta,
                                         d + "energy_vs_inverse_beta.png", d + "energy_vs_inverse_beta.svg",
                                         width, height);
    }
    return {};
  } catch (const std::exception& ex) {
    return QString::fromUtf8(ex.what());
  }
}

QString MainWindow::exportViewImage(const QString& path, int width, int height) {
  try {
    view_->saveImage(path, width, height);
    return {};
  } catch (const std::exception& ex) {
    return QString::fromUtf8(ex.what());
  }
}

QString MainWindow::exportElastonsCsv(const QString& path) {
  if (!frame_ || !frame_->snapshot) return tr("no sample to export yet");
  try {
    pipeline::writeFileAtomic(
        path.toStdString(),
        pipeline::elastonsCsv(*frame_->snapshot,
                              "at step " + std::to_string(frame_->snapshot->observables.step)));
    return {};
  } catch (const std::exception& ex) {
    return QString::fromUtf8(ex.what());
  }
}

QString MainWindow::exportNetwork(const QString& path) {
  if (!frame_ || !frame_->snapshot) return tr("no sample to export yet");
  try {
    pipeline::NetworkFileMeta meta;
    meta.sampleId = setup_.task.id;
    meta.pressure = frame_->status.pressure;
    meta.kn = frame_->status.kn;
    pipeline::writeNetworkFile(path.toStdString(), *frame_->snapshot, meta);
    return {};
  } catch (const std::exception& ex) {
    return QString::fromUtf8(ex.what());
  }
}

QString MainWindow::exportHistogramsCsv(const QString& dir) {
  try {
    pipeline::makeDirectories(dir.toStdString());
    const std::string d = dir.toStdString() + "/";
    pipeline::writeFileAtomic(d + "energy_histogram.csv", pipeline::figureCsv(energyChart_->figureSpec()));
    pipeline::writeFileAtomic(d + "force_histogram.csv", pipeline::figureCsv(forceChart_->figureSpec()));
    return {};
  } catch (const std::exception& ex) {
    return QString::fromUtf8(ex.what());
  }
}

void MainWindow::openDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open sample"), lastDir("samples"),
                                                    tr("Elaston state (*.h5 *.hdf5);;All files (*)"));
  if (path.isEmpty()) return;
  const QString err = openSample(path);
  if (!err.isEmpty()) QMessageBox::warning(this, tr("Open sample"), err);
}

void MainWindow::saveAction(bool askPath) {
  QString path = currentPath_;
  if (askPath || path.isEmpty()) {
    path = QFileDialog::getSaveFileName(
        this, tr("Save sample"), lastDir("samples") + "/" + QString::fromStdString(setup_.task.id) + ".h5",
        tr("Elaston state (*.h5)"));
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += ".h5";
  }
  interactiveSave_ = true;  // a failure is shown in a dialog (tests call saveSample directly)
  saveSample(path);
}

void MainWindow::exportChartsDialog() {
  const QString dir =
      QFileDialog::getExistingDirectory(this, tr("Export charts into folder"), lastDir("exports"));
  if (dir.isEmpty()) return;
  setLastDir("exports", dir);
  const QString err = exportCharts(dir);
  if (!err.isEmpty())
    QMessageBox::warning(this, tr("Export charts"), err);
  else
    statusBar()->showMessage(tr("Charts written to %1").arg(dir), 5000);
}

void MainWindow::exportViewDialog() {
  QDialog dlg(this);
  dlg.setWindowTitle(tr("Export 3D view"));
  auto* form = new QFormLayout(&dlg);
  auto* w = new QSpinBox(&dlg);
  auto* h = new QSpinBox(&dlg);
  for (QSpinBox* b : {w, h}) {
    b->setRange(16, 16384);
    b->setSuffix(tr(" px"));
    b->setToolTip(tr("Accepted: 16 to 16384 pixels"));
  }
  w->setValue(settings_->value("export/viewWidth", 1920).toInt());
  h->setValue(settings_->value("export/viewHeight", 1080).toInt());
  form->addRow(tr("Width"), w);
  form->addRow(tr("Height"), h);
  auto* sizeMessage = new QLabel(&dlg);
  sizeMessage->setStyleSheet("color: #b00020;");
  sizeMessage->setWordWrap(true);
  form->addRow(sizeMessage);
  auto* typed = new TypedValueGuard([sizeMessage](const QString& m) { sizeMessage->setText(m); }, &dlg);
  typed->watch(w, tr("Width"));
  typed->watch(h, tr("Height"));
  auto* bb = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dlg);
  form->addRow(bb);
  connect(bb, &QDialogButtonBox::accepted, &dlg, &QDialog::accept);
  connect(bb, &QDialogButtonBox::rejected, &dlg, &QDialog::reject);
  if (dlg.exec() != QDialog::Accepted) return;
  settings_->setValue("export/viewWidth", w->value());
  settings_->setValue("export/viewHeight", h->value());
  QString path = QFileDialog::getSaveFileName(
      this, tr("Export 3D view"), lastDir("exports") + "/force_network.png", tr("PNG image (*.png)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += ".png";
  setLastDir("exports", path);
  const QString err = exportViewImage(path, w->value(), h->value());
  if (!err.isEmpty())
    QMessageBox::warning(this, tr("Export 3D view"), err);
  else
    statusBar()->showMessage(tr("Wrote %1").arg(path), 5000);
}

void MainWindow::exportElastonsDialog() {
  QString path = QFileDialog::getSaveFileName(this, tr("Export elastons"),
                                              lastDir("exports") + "/elastons.csv", tr("CSV (*.csv)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += ".csv";
  setLastDir("exports", path);
  const QString err = exportElastonsCsv(path);
  if (!err.isEmpty())
    QMessageBox::warning(this, tr("Export elastons"), err);
  else
    statusBar()->showMessage(tr("Wrote %1").arg(path), 5000);
}

void MainWindow::exportNetworkDialog() {
  QString path =
      QFileDialog::getSaveFileName(this, tr("Export the contact network"),
                                   lastDir("exports") + "/network.vtkhdf", tr("VTKHDF (*.vtkhdf *.hdf)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += ".vtkhdf";
  setLastDir("exports", path);
  const QString err = exportNetwork(path);
  if (!err.isEmpty())
    QMessageBox::warning(this, tr("Export the contact network"), err);
  else
    statusBar()->showMessage(tr("Wrote %1").arg(path), 5000);
}

void MainWindow::exportHistogramsDialog() {
  const QString dir =
      QFileDialog::getExistingDirectory(this, tr("Export histograms into folder"), lastDir("exports"));
  if (dir.isEmpty()) return;
  setLastDir("exports", dir);
  const QString err = exportHistogramsCsv(dir);
  if (!err.isEmpty())
    QMessageBox::warning(this, tr("Export histograms"), err);
  else
    statusBar()->showMessage(tr("Histograms written to %1").arg(dir), 5000);
}

// ---- sweeps
// ------------------------------------------------------------------------------------------------

bool MainWindow::sweepRunning() const {
  return sweepPanel_->running();
}

bool MainWindow::startSweep(const pipeline::Experiment& e, const QString& dir, int jobs, QString* error) {
  return sweepPanel_->startSweep(e, dir, jobs, error);
}

void MainWindow::cancelSweep() {
  sweepPanel_->cancelSweep();
}

charts::SweepChart* MainWindow::sweepChart() const {
  return sweepPanel_->chart();
}

QStringList MainWindow::lastSweepNotes() const {
  return sweepPanel_->notes();
}

}  // namespace elaston::window
