// A sweep run from the workbench: a pipeline::Study run and finished in a thread of its own (the study runs
// the samples on threads of its own), with progress, a point per finished sample for the live sweep chart,
// and cancel. The study writes DIR exactly as `elaston run` does (the same Study::run and Study::finish);
// only its figures and its 3D image are drawn in the GUI thread (QtCharts and the VTK views are GUI-thread
// only): the study's thread hands each one over and waits for it. Progress and points cross threads through
// a mutex-protected mailbox; the notification is a queued call without arguments.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "charts/sweep_chart.h"
#include "pipeline/experiment.h"
#include "pipeline/study.h"
#include "pipeline/sweep.h"

namespace elaston::window {

/// What a finished (or failed, or cancelled) sweep left.
struct SweepOutcome {
  pipeline::Experiment experiment;
  std::string dir;
  bool ok = false;    ///< Study::run returned (cancelled or not)
  std::string error;  ///< Study::run threw (bad directory, different experiment there, ...)
  pipeline::SweepResult result;
  bool finished = false;         ///< Study::finish returned: `finish` says what it wrote
  std::string finishError;       ///< Study::finish threw (an output that could not be written)
  pipeline::StudyFinish finish;  ///< points into result.records: keep the two together
};

/// What the window shows of an outcome: whether the study's files were written, the status line, and the
/// notes (figures or the 3D image not drawn, and why).
struct SweepSummary {
  bool ok = false;
  QString message;
  QStringList notes;
};

class SweepRunner : public QObject {
  Q_OBJECT

 public:
  explicit SweepRunner(QObject* parent = nullptr);
  /// Cancels a running sweep and waits for it.
  ~SweepRunner() override;

  /// Starts the sweep (false, doing nothing, if one is running).
  bool start(const pipeline::Experiment& e, const std::string& dir, int jobs);
  /// Asks the running samples to stop at their next check (completed samples stay in DIR: resumable).
  void cancel();
  bool running() const { return running_; }
  /// The last outcome (after finished()); null before.
  std::shared_ptr<const SweepOutcome> outcome() const { return outcome_; }

  /// The status line and notes of an outcome.
  static SweepSummary summarise(const SweepOutcome& out);

 signals:
  void progressed(const elaston::pipeline::SweepProgress& progress);
  void samplePoint(const elaston::charts::SweepPoint& point);
  void finished();

 private slots:
  void onMail();

 private:
  void onProgress(const pipeline::SweepProgress& p);  // sweep threads (serialised by runSweep)
  /// Runs `job` in the GUI thread and waits for it (from the study's thread); rethrows what it threw.
  /// Throws if the runner is destroyed meanwhile.
  void inGuiThread(const std::function<void()>& job);
  void post();  // under mailMutex_: a queued onMail unless one is pending

  std::thread thread_;
  std::atomic<bool> cancel_{false};
  bool running_ = false;
  std::shared_ptr<const SweepOutcome> outcome_;

  struct GuiJob;
  std::mutex mailMutex_;
  std::condition_variable jobDone_;
  bool closing_ = false;
  bool mailPending_ = false;
  std::deque<pipeline::SweepProgress> progressMail_;
  std::deque<charts::SweepPoint> pointMail_;
  std::deque<std::shared_ptr<GuiJob>> jobMail_;
  std::shared_ptr<const SweepOutcome> doneMail_;

  // Used only by onProgress (serialised) and start (before the thread).
  std::map<int, double> firstVolume_;  ///< sample index -> volume at the first pressure
  double firstPressure_ = 0;
};

}  // namespace elaston::window
