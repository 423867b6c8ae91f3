#include "window/sweep_runner.h"

#include <exception>
#include <vector>

#include "elaston/stats/ml_fit.h"

namespace elaston::window {

SweepRunner::SweepRunner(QObject* parent) : QObject(parent) {}

SweepRunner::~SweepRunner() {
  cancel_.store(true);
  if (thread_.joinable()) thread_.join();
}

bool SweepRunner::start(const pipeline::Experiment& e, const std::string& dir, int jobs) {
  if (running_) return false;
  if (thread_.joinable()) thread_.join();
  running_ = true;
  cancel_.store(false);
  dir_ = dir;
  firstVolume_.clear();
  const auto ps = e.pressures();
  firstPressure_ = ps.empty() ? 0.0 : ps.front();
  thread_ = std::thread([this, e, dir, jobs] {
    auto out = std::make_shared<SweepOutcome>();
    out->experiment = e;
    out->dir = dir;
    try {
      pipeline::SweepOptions o;
      o.jobs = jobs;
      o.cancel = &cancel_;
      o.progress = [this](const pipeline::SweepProgress& p) { onProgress(p); };
      out->result = pipeline::runSweep(e, dir, o);
      out->ok = true;
    } catch (const std::exception& ex) {
      out->error = ex.what();
    }
    if (out->ok && !out->result.cancelled) {
      try {
        out->analysis = pipeline::analyseStudy(e, out->result.records, std::move(out->result.extras));
        out->analysed = true;
      } catch (const std::exception& ex) {
        out->analysisError = ex.what();
      }
    }
    bool notify;
    {
      std::lock_guard<std::mutex> lock(mailMutex_);
      doneMail_ = std::move(out);
      notify = !mailPending_;
      mailPending_ = true;
    }
    if (notify) QMetaObject::invokeMethod(this, "onMail", Qt::QueuedConnection);
  });
  return true;
}

void SweepRunner::cancel() {
  cancel_.store(true);
}

void SweepRunner::onProgress(const pipeline::SweepProgress& p) {
  std::deque<charts::SweepPoint> points;
  if (!p.lastFinished.empty() && !p.lastFailed) {
    try {
      const pipeline::SampleRecord r =
          pipeline::readSampleRecord(dir_ + "/samples/" + p.lastFinished + "/result.json");
      if (r.converged) {
        if (r.task.pressure == firstPressure_) firstVolume_[r.task.sampleIndex] = r.volume;
        std::vector<double> e;
        for (double x : r.energies)
          if (x > 0) e.push_back(x);
        charts::SweepPoint pt;
        pt.pressure = r.task.pressure;
        pt.sampleId = r.task.sampleIndex;
        pt.meanEnergy = r.meanEnergy;
        const auto v0 = firstVolume_.find(r.task.sampleIndex);
        if (v0 != firstVolume_.end()) pt.work = r.task.pressure * (v0->second - r.volume);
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
    } catch (const std::exception&) {
      // A record that cannot be read back is reported by the sweep itself; the chart skips it.
    }
  }
  bool notify;
  {
    std::lock_guard<std::mutex> lock(mailMutex_);
    progressMail_.push_back(p);
    for (auto& pt : points) pointMail_.push_back(pt);
    notify = !mailPending_;
    mailPending_ = true;
  }
  if (notify) QMetaObject::invokeMethod(this, "onMail", Qt::QueuedConnection);
}

void SweepRunner::onMail() {
  std::deque<pipeline::SweepProgress> progress;
  std::deque<charts::SweepPoint> points;
  std::shared_ptr<const SweepOutcome> done;
  {
    std::lock_guard<std::mutex> lock(mailMutex_);
    progress.swap(progressMail_);
    points.swap(pointMail_);
    done = std::move(doneMail_);
    doneMail_.reset();
    mailPending_ = false;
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

}  // namespace elaston::window
