// A sweep run from the workbench: pipeline::runSweep in a thread of its own (which runs the samples on
// its own threads), with progress, a point per finished sample for the live sweep chart, and cancel.
// After the sweep the same thread analyses the study (analyseStudy, with its bootstraps); the figures
// are drawn afterwards by the caller in the GUI thread (QtCharts is GUI-thread only), so that DIR ends
// up as `elaston run` writes it. Progress and points cross threads through a mutex-protected mailbox;
// the notification is a queued call without arguments.
#pragma once

#include <QObject>
#include <atomic>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "charts/sweep_chart.h"
#include "pipeline/analysis.h"
#include "pipeline/experiment.h"
#include "pipeline/sweep.h"

namespace elaston::window {

/// What a finished (or failed, or cancelled) sweep left.
struct SweepOutcome {
  pipeline::Experiment experiment;
  std::string dir;
  bool ok = false;    ///< runSweep returned (cancelled or not)
  std::string error;  ///< runSweep threw (bad directory, different experiment there, ...)
  pipeline::SweepResult result;
  bool analysed = false;
  std::string analysisError;         ///< analyseStudy threw (e.g. no sample converged)
  pipeline::StudyAnalysis analysis;  ///< points into result.records: keep the two together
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

 signals:
  void progressed(const elaston::pipeline::SweepProgress& progress);
  void samplePoint(const elaston::charts::SweepPoint& point);
  void finished();

 private slots:
  void onMail();

 private:
  void onProgress(const pipeline::SweepProgress& p);  // sweep threads (serialised by runSweep)

  std::thread thread_;
  std::atomic<bool> cancel_{false};
  bool running_ = false;
  std::shared_ptr<const SweepOutcome> outcome_;

  std::mutex mailMutex_;
  bool mailPending_ = false;
  std::deque<pipeline::SweepProgress> progressMail_;
  std::deque<charts::SweepPoint> pointMail_;
  std::shared_ptr<const SweepOutcome> doneMail_;

  // Used only by onProgress (serialised) and start (before the thread).
  std::string dir_;
  std::map<int, double> firstVolume_;  ///< sample index -> volume at the first pressure
  double firstPressure_ = 0;
};

}  // namespace elaston::window
