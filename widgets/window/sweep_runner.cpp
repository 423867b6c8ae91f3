#include "window/sweep_runner.h"

#include <exception>
#include <stdexcept>
#include <vector>

#include "charts/qtcharts_figure_renderer.h"
#include "elaston/stats/ml_fit.h"
#include "elaston/view3d/render_png.h"

namespace elaston::window {

struct SweepRunner::GuiJob {
  std::function<void()> run;
  bool done = false;
  std::exception_ptr error;
};

namespace {
// The study's figures, each drawn by QtCharts in the GUI thread.
class GuiThreadRenderer final : public pipeline::FigureRenderer {
 public:
  explicit GuiThreadRenderer(std::function<void(const std::function<void()>&)> inGui)
      : inGui_(std::move(inGui)) {}
  void write(const pipeline::FigureSpec& spec, const std::string& png, const std::string& svg) override {
    inGui_([&] { charts_.write(spec, png, svg); });
  }

 private:
  std::function<void(const std::function<void()>&)> inGui_;
  charts::QtChartsFigureRenderer charts_;
};
}  // namespace

SweepRunner::SweepRunner(QObject* parent) : QObject(parent) {}

SweepRunner::~SweepRunner() {
  cancel_.store(true);
  {
    std::lock_guard<std::mutex> lock(mailMutex_);
    closing_ = true;
    jobMail_.clear();  // never run: their thread is told below that they will not be
  }
  jobDone_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void SweepRunner::post() {
  if (mailPending_) return;
  mailPending_ = true;
  QMetaObject::invokeMethod(this, "onMail", Qt::QueuedConnection);
}

void SweepRunner::inGuiThread(const std::function<void()>& job) {
  auto j = std::make_shared<GuiJob>();
  j->run = job;
  std::unique_lock<std::mutex> lock(mailMutex_);
  if (closing_) throw std::runtime_error("the window closed before it was drawn");
  jobMail_.push_back(j);
  post();
  jobDone_.wait(lock, [&] { return j->done || closing_; });
  if (!j->done) throw std::runtime_error("the window closed before it was drawn");
  if (j->error) std::rethrow_exception(j->error);
}

bool SweepRunner::start(const pipeline::Experiment& e, const std::string& dir, int jobs) {
  if (running_) return false;
  if (thread_.joinable()) thread_.join();
  running_ = true;
  cancel_.store(false);
  firstVolume_.clear();
  const auto ps = e.pressures();
  firstPressure_ = ps.empty() ? 0.0 : ps.front();
  thread_ = std::thread([this, e, dir, jobs] {
    auto out = std::make_shared<SweepOutcome>();
    out->experiment = e;
    out->dir = dir;
    const auto inGui = [this](const std::function<void()>& job) { inGuiThread(job); };
    GuiThreadRenderer renderer(inGui);
    pipeline::StudyServices services;
    services.figures = &renderer;
    // The same image as `elaston run` draws (the default view options), so DIR does not depend on where
    // the study ran.
    services.forceNetworkImage = [inGui](const Snapshot& s, const std::string& path, int w, int h) {
      inGui([&] { view3d::renderForceNetworkPng(s, path, w, h); });
    };
    const pipeline::Study study(e, dir, services);
    try {
      pipeline::SweepOptions o;
      o.jobs = jobs;
      o.cancel = &cancel_;
      o.progress = [this](const pipeline::SweepProgress& p) { onProgress(p); };
      out->result = study.run(o);
      out->ok = true;
    } catch (const std::exception& ex) {
      out->error = ex.what();
    }
    if (out->ok) {
      try {
        out->finish = study.finish(out->result);
        out->finished = true;
      } catch (const std::exception& ex) {
        out->finishError = ex.what();
      }
    }
    std::lock_guard<std::mutex> lock(mailMutex_);
    doneMail_ = std::move(out);
    post();
  });
  return true;
}

void SweepRunner::cancel() {
  cancel_.store(true);
}

void SweepRunner::onProgress(const pipeline::SweepProgress& p) {
  std::deque<charts::SweepPoint> points;
  if (const pipeline::SampleRecord* r = p.lastRecord; r && r->converged) {
    if (r->task.pressure == firstPressure_) firstVolume_[r->task.sampleIndex] = r->volume;
    std::vector<double> e;
    for (double x : r->energies)
      if (x > 0) e.push_back(x);
    charts::SweepPoint pt;
    pt.pressure = r->task.pressure;
    pt.sampleId = r->task.sampleIndex;
    pt.meanEnergy = r->meanEnergy;
    const auto v0 = firstVolume_.find(r->task.sampleIndex);
    if (v0 != firstVolume_.end()) pt.work = r->task.pressure * (v0->second - r->volume);
    if (e.size() >= stats::kMinMlSamples) {
      stats::MlOptions mo;
      mo.computeKs = false;
      mo.computeLimits = false;
      const auto be = stats::fitBoseEinsteinMl(e, mo);
      if (be.ok) {
        pt.beta = be.beta;
        pt.betaError = be.betaError;
      }
    }
    points.push_back(pt);
  }
  pipeline::SweepProgress copy = p;
  copy.lastRecord = nullptr;  // valid during the call only
  std::lock_guard<std::mutex> lock(mailMutex_);
  progressMail_.push_back(copy);
  for (auto& pt : points) pointMail_.push_back(pt);
  post();
}

void SweepRunner::onMail() {
  std::deque<pipeline::SweepProgress> progress;
  std::deque<charts::SweepPoint> points;
  std::deque<std::shared_ptr<GuiJob>> jobs;
  std::shared_ptr<const SweepOutcome> done;
  {
    std::lock_guard<std::mutex> lock(mailMutex_);
    progress.swap(progressMail_);
    points.swap(pointMail_);
    jobs.swap(jobMail_);
    done = std::move(doneMail_);
    doneMail_.reset();
    mailPending_ = false;
  }
  for (auto& j : jobs) {
    try {
      j->run();
    } catch (...) {
      j->error = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(mailMutex_);
      j->done = true;
    }
    jobDone_.notify_all();
  }
  if (!progress.empty()) emit progressed(progress.back());
  for (const auto& pt : points) emit samplePoint(pt);
  if (done) {
    if (thread_.joinable()) thread_.join();
    running_ = false;
    outcome_ = std::move(done);
    emit finished();
  }
}

SweepSummary SweepRunner::summarise(const SweepOutcome& out) {
  using Outcome = pipeline::StudyFinish::Outcome;
  SweepSummary s;
  const QString dir = QString::fromStdString(out.dir);
  const auto& r = out.result;
  if (!out.ok) {
    s.message = tr("Sweep failed: %1").arg(QString::fromStdString(out.error));
    return s;
  }
  if (!out.finished) {
    s.message = tr("Sweep finished, but its outputs could not be written: %1")
                    .arg(QString::fromStdString(out.finishError));
    return s;
  }
  for (const auto& n : out.finish.notes) s.notes << QString::fromStdString(n);
  switch (out.finish.outcome) {
    case Outcome::Cancelled:
      s.message = tr("Sweep cancelled: %1 samples are complete in %2; run the same sweep again to resume.")
                      .arg(r.records.size())
                      .arg(dir);
      return s;
    case Outcome::ShardIncomplete:
      s.message = tr("Sweep shard finished: %1 of %2 samples are complete in %3; the last shard writes the "
                     "study's files.")
                      .arg(r.records.size())
                      .arg(r.records.size() + r.missing + r.failed)
                      .arg(dir);
      return s;
    case Outcome::SamplesFailed: {
      QStringList errors;
      for (const auto& e : r.errors) errors << QString::fromStdString(e);
      s.message = tr("Sweep finished, but %1 samples have no result (%2): summary.csv, fits.csv and "
                     "report.html in %3 were left as they were; run the same sweep again to resume.")
                      .arg(r.failed)
                      .arg(errors.join(QStringLiteral("; ")))
                      .arg(dir);
      return s;
    }
    case Outcome::AnalysisFailed:
      s.message = tr("Sweep finished, but no analysis: %1").arg(QString::fromStdString(out.finish.error));
      return s;
    case Outcome::Written:
      break;
  }
  s.ok = true;
  s.message =
      tr("Sweep finished: %1 samples (%2 run now, %3 read back, %4 failed) in %5; report.html written.")
          .arg(r.records.size())
          .arg(r.ran)
          .arg(r.skipped)
          .arg(r.failed)
          .arg(dir);
  return s;
}

}  // namespace elaston::window
