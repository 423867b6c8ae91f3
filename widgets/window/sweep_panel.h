// The Sweep tab of the workbench: the live sweep chart, the progress of the sweep running into a folder,
// its Run and Cancel buttons and the dialog that starts one; when the sweep is over, the study's outputs
// in that folder (as `elaston run` writes them). Owns the SweepRunner. GUI thread only.
#pragma once

#include <QString>
#include <QStringList>
#include <QWidget>

class QLabel;
class QProgressBar;
class QPushButton;
class QSettings;

namespace elaston::charts {
class SweepChart;
}
namespace elaston::view3d {
class ForceNetworkView;
}
namespace elaston::pipeline {
struct Experiment;
struct SweepProgress;
}  // namespace elaston::pipeline

namespace elaston::window {

class ControlPanel;
class SweepRunner;

class SweepPanel : public QWidget {
  Q_OBJECT

 public:
  /// `settings`: the window's (the dialog's last folder); `controls`: the parameter panel, whose sample,
  /// material and relaxation a sweep started from the dialog takes; `view`: the 3D view, whose display
  /// choices the study's force-network image takes.
  SweepPanel(QSettings* settings, const ControlPanel* controls, const view3d::ForceNetworkView* view,
             QWidget* parent = nullptr);
  /// Cancels a running sweep and waits for it.
  ~SweepPanel() override;

  charts::SweepChart* chart() const { return sweepChart_; }
  /// Runs a sweep of `e` into `dir` (jobs 0: all cores); false with a message if one is running.
  bool startSweep(const pipeline::Experiment& e, const QString& dir, int jobs, QString* error = nullptr);
  void cancelSweep();
  bool running() const;
  /// Notes of the last sweep's outputs (figures not drawn and why).
  QStringList notes() const { return sweepNotes_; }
  /// The dialog that asks for the folder, the pressures and the samples, and starts the sweep.
  void sweepDialog();

 signals:
  /// A sweep started or ended (the window's actions follow).
  void runningChanged();
  /// The dialog started a sweep (the window shows this tab).
  void startedFromDialog();
  void sweepFinished(bool ok, const QString& message);

 private:
  void onSweepProgress(const pipeline::SweepProgress& p);
  void onSweepFinished();
  void updateActions();

  QSettings* settings_;
  const ControlPanel* controls_;
  const view3d::ForceNetworkView* view_;
  SweepRunner* sweep_ = nullptr;
  QStringList sweepNotes_;
  charts::SweepChart* sweepChart_ = nullptr;
  QProgressBar* sweepProgress_ = nullptr;
  QLabel* sweepLabel_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
};

}  // namespace elaston::window
