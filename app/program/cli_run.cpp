// `elaston run`: a sweep (or one saved sample continued) relaxed, analysed and written into DIR.
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <memory>
#include <ostream>

#include "elaston/stats/format.h"
#include "pipeline/parallel/thread_pool.h"
#include "pipeline/analysis.h"
#include "pipeline/experiment.h"
#include "pipeline/files.h"
#include "pipeline/outputs.h"
#include "pipeline/report.h"
#include "pipeline/sweep.h"
#include "program/cli_common.h"
#include "pipeline/statefile/state_file.h"

#ifndef ELASTON_VERSION
#define ELASTON_VERSION "unknown"
#endif

namespace elaston::cli {
using namespace elaston::pipeline;

namespace {
const char* kRunHelp =
    "usage: elaston run [FILE] [--preset NAME] [--set key=value]... --out DIR [--jobs N] [--shard I/N]\n"
    "       elaston run --from STATE.h5 [--set tolerances|statistics|outputs.key=value]... --out DIR\n"
    "\n"
    "Runs an experiment: every (pressure, sample) of its sweep relaxed to static equilibrium, in parallel,\n"
    "then the statistics, the figures and the report, all written into DIR.\n"
    "\n"
    "  FILE              experiment file (JSON); its keys override the preset (default preset: paper)\n"
    "  --preset NAME     start from a built-in preset: paper (the letter's set-up), quick (a small sweep)\n"
    "  --set key=value   override one key after FILE (value in JSON syntax), e.g. --set material.kn=2e4\n"
    "                    or --set sweep.pressures=[1,10,100]; `elaston keys` lists every key\n"
    "  --out DIR         output directory (created); running again on the same DIR resumes\n"
    "  --jobs N          samples run at once, [1, 256] (default: the cores this process may use, its CPU\n"
    "                    affinity: taskset, a cluster job's allocation); cores left over\n"
    "                    run each sample's lanes (--set integration.lanes=L) on threads\n"
    "  --shard I/N       run only shard I of N (1 <= I <= N <= 10000): the samples k with k % N == I - 1,\n"
    "                    for N jobs or machines writing into one DIR at once; the last shard to finish\n"
    "                    writes the summary, fits and report (or run again without --shard)\n"
    "  --from STATE.h5   continue one saved sample (samples/<id>/state.h5) bit for bit\n"
    "  --quiet           no progress output\n"
    "\n"
    "Ctrl-C stops cleanly: finished samples stay in DIR, nothing half-written; run again to resume.\n"
    "Outputs (README \"Outputs\"): experiment.json, summary.csv, fits.csv, samples/<id>/{elastons.csv,\n"
    "state.h5,result.json}, histograms/*.csv, figures/*.png|svg, report.html.\n";

class ProgressPrinter {
 public:
  ProgressPrinter(std::ostream& err, bool quiet, int lanes)
      : err_(err), quiet_(quiet), tty_(::isatty(2) == 1), lanes_(lanes) {}
  void operator()(const SweepProgress& p) {
    if (quiet_) return;
    if (!printedPlan_) {
      printedPlan_ = true;
      const std::string plan = threadsPlan(p, lanes_);
      if (!plan.empty()) err_ << plan << "\n";
    }
    if (tty_) {
      const int width = 30;
      const double frac =
          p.total ? static_cast<double>(p.done + p.failed) / static_cast<double>(p.total) : 1.0;
      const int fill = static_cast<int>(frac * width);
      err_ << "\r[" << std::string(static_cast<std::size_t>(fill), '#')
           << std::string(static_cast<std::size_t>(width - fill), '.') << "] " << (p.done + p.failed) << "/"
           << p.total << " samples, " << p.running << " running, elapsed " << duration(p.elapsedSeconds)
           << ", ETA " << duration(p.etaSeconds)
           << (p.failed ? ", " + std::to_string(p.failed) + " failed" : "") << "   " << std::flush;
      if (p.done + p.failed == p.total) err_ << "\n";
    } else if (!p.lastFinished.empty() || p.done + p.failed == p.skipped) {
      if (p.lastFinished.empty() && printedStart_) return;
      printedStart_ = true;
      err_ << "progress: " << (p.done + p.failed) << "/" << p.total << " samples"
           << (p.lastFinished.empty() ? "" : " (" + p.lastFinished + (p.lastFailed ? " failed)" : " done)"))
           << ", elapsed " << duration(p.elapsedSeconds) << ", ETA " << duration(p.etaSeconds) << "\n"
           << std::flush;
    }
  }

 private:
  std::ostream& err_;
  bool quiet_, tty_;
  int lanes_;
  bool printedStart_ = false, printedPlan_ = false;
};

// ---- run ------------------------------------------------------------------------------------------------
void forceNetworkImage(const Experiment& e, const std::string& dir, const SweepResult& sweep,
                       const Services& sv, std::vector<std::string>& images, std::ostream& err) {
  if (!e.outputs.image3d || !e.outputs.figures) return;
  if (!sv.forceNetworkImage) {
    err << "note: no 3D image (this build has no force-network renderer)\n";
    return;
  }
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    err << "note: no 3D image of the force network: no display (run under xvfb-run to get one)\n";
    return;
  }
  const SampleRecord* pick = nullptr;
  for (auto& r : sweep.records)
    if (r.converged && (!pick || r.task.pressure > pick->task.pressure)) pick = &r;
  if (!pick) return;
  const std::string state = dir + "/samples/" + pick->task.id + "/state.h5";
  if (!fileExists(state)) {
    err << "note: no 3D image: " << state << " was not written (outputs.state = false)\n";
    return;
  }
  try {
    const auto loaded = readStateFile(state);
    const auto sim = simulationFromState(loaded.state);
    makeDirectories(dir + "/figures");
    sv.forceNetworkImage(*sim->snapshot(), dir + "/figures/force_network.png", e.outputs.figureWidth,
                         e.outputs.figureHeight);
    images.push_back("force_network.png");
  } catch (const std::exception& ex) {
    err << "note: no 3D image: " << ex.what() << "\n";
  }
}

int finishStudy(const Experiment& e, const std::string& dir, const SweepResult& sweep, const Services& sv,
                std::ostream& out, std::ostream& err) {
  for (auto& m : sweep.errors) err << "error: " << m << "\n";
  if (sweep.cancelled) {
    err << "interrupted: " << sweep.records.size() << " samples are complete in " << dir
        << "; run the same command again to resume\n";
    return interruptExitStatus();
  }
  if (sweep.missing > 0) {
    // A shard done before the others: a summary now would describe part of the study.
    out << "this shard ran " << sweep.ran << (sweep.ran == 1 ? " sample; " : " samples; ")
        << sweep.records.size() << " of " << sweep.records.size() + sweep.missing + sweep.failed
        << " samples are complete in " << dir
        << ". The last shard to finish writes summary.csv, fits.csv and report.html (or run the same "
           "command without --shard once the others are done)\n";
    return sweep.failed > 0 ? 1 : 0;
  }
  if (sweep.failed > 0) {
    // A sample with no result (it could not be built, or its files could not be written): a summary,
    // fits and report without it would describe another study. The old ones stay as they were.
    err << "error: " << sweep.failed << (sweep.failed == 1 ? " sample has" : " samples have")
        << " no result (see above): summary.csv, fits.csv and report.html in " << dir
        << " were left as they were; " << sweep.records.size()
        << " samples are complete. Fix the cause and run the same command again to resume\n";
    return 1;
  }
  const DirectoryLock lock(dir);  // shards finishing together write the study's files one at a time
  StudyAnalysis a;
  try {
    a = analyseStudy(e, sweep.records, sweep.extras);
  } catch (const PipelineError& ex) {
    writeFileAtomic(dir + "/summary.csv", summaryCsv(sweep.records, a));
    err << "error: " << ex.what() << "\n";
    return 1;
  }
  std::vector<std::string> images;
  forceNetworkImage(e, dir, sweep, sv, images, err);
  const auto res = writeStudyOutputs(e, dir, sweep, a, sv.figures, images);
  for (auto& n : res.notes) err << "note: " << n << "\n";
  std::size_t conv = a.used.size();
  out << sweep.records.size() << (sweep.records.size() == 1 ? " sample (" : " samples (") << sweep.ran
      << " run now, " << sweep.skipped << " read back), " << conv << " at static equilibrium\n";
  for (std::size_t i = 0; i < a.ensemble.pressures.size(); ++i) {
    const auto& p = a.ensemble.pressures[i];
    const auto& be = p.pooled.ml.boseEinstein;
    if (!p.pooled.ok || !std::isfinite(be.beta)) {
      out << "  p = " << std::setw(8) << brief(p.pressure) << ": no fit (" << p.pooled.contacts
          << " contacts with E > 0: too few to fit)\n";
      continue;
    }
    out << "  p = " << std::setw(8) << figureNumber(p.pressure)
        << ": beta = " << withError(be.beta, be.betaError) << ", mu = " << muSummary(be)
        << ", <E> = " << figureNumber(p.pooled.meanEnergy)
        << ", preferred energy law: " << stats::displayName(p.pooled.ml.bestByAicc) << "\n";
  }
  out << "wrote " << dir << "/" << (e.outputs.report ? "report.html, " : "") << "summary.csv, fits.csv\n";
  return 0;
}

}  // namespace

int runStudyCommand(const std::vector<std::string>& a, const Services& sv, std::ostream& out,
                    std::ostream& err) {
  std::string file, presetName, outDir, from;
  std::vector<std::string> sets;
  int jobs = 0;
  std::pair<int, int> shard{0, 1};
  bool quiet = false;
  const auto args = readArgs("run", a,
                             {{"--preset", nullptr, true},
                              {"--set", nullptr, true},
                              {"--out", nullptr, true},
                              {"--jobs", "-j", true},
                              {"--shard", nullptr, true},
                              {"--from", nullptr, true},
                              {"--quiet", "-q", false}});
  if (wantsHelp(args)) {
    out << kRunHelp;
    return kExitOk;
  }
  for (const Arg& o : args) {
    if (o.name == "--preset") {
      presetName = o.value;
    } else if (o.name == "--set") {
      sets.push_back(o.value);
    } else if (o.name == "--out") {
      outDir = o.value;
    } else if (o.name == "--jobs") {
      jobs = parseJobs(o.value);
    } else if (o.name == "--shard") {
      shard = parseShard(o.value);
    } else if (o.name == "--from") {
      from = o.value;
    } else if (o.name == "--quiet") {
      quiet = true;
    } else if (file.empty()) {
      file = o.value;
    } else {
      throw UsageError("elaston run: one experiment FILE only (got '" + file + "' and '" + o.value + "')");
    }
  }
  if (outDir.empty()) throw UsageError("elaston run: --out DIR is required (see elaston run --help)");
  installInterruptHandler();

  if (!from.empty()) {
    if (!file.empty() || !presetName.empty())
      throw UsageError("elaston run --from: the experiment comes from the state file; no FILE or --preset");
    if (shard.second > 1) throw UsageError("elaston run --from: one sample; --shard splits a sweep");
    refuseStudyDirectory(outDir, "elaston run --from (a new one-sample study)");
    LoadedState loaded = readStateFile(from);
    Experiment e = parseExperiment(loaded.meta.experimentJson, Experiment{}, from + " (its experiment)");
    for (auto& s : sets) {
      const std::string key = s.substr(0, s.find('='));
      if (key.rfind("tolerances.", 0) != 0 && key.rfind("outputs.", 0) != 0 &&
          key.rfind("statistics.", 0) != 0)
        throw UsageError("--set " + s +
                         ": with --from only tolerances.*, statistics.* and outputs.* can change (the "
                         "state fixes the rest)");
    }
    applySettings(e, sets);
    loaded.state.config.tolerances = e.config.tolerances;
    SampleTask task;
    for (auto& t : planSweep(e))
      if (t.id == loaded.meta.sampleId) task = t;
    if (task.id.empty()) {
      task.id = loaded.meta.sampleId.empty() ? "from" : loaded.meta.sampleId;
      task.pressure = loaded.meta.pressure;
      task.seed = loaded.meta.seed;
    }
    SampleSession session(e, task, simulationFromState(loaded.state));
    const int lanes = session.simulation().config().integration.lanes;
    const int threads = threadsPerSample(lanes, 1, availableCores());
    std::unique_ptr<ThreadPool> pool;
    if (threads > 1) {
      pool = std::make_unique<ThreadPool>(threads);
      session.simulation().setExecutor(pool.get());
      if (!quiet) err << "its " << lanes << " lanes (integration.lanes) run on " << threads << " threads\n";
    }
    makeDirectories(outDir);
    writeFileAtomic(outDir + "/experiment.json", toJson(e));
    if (!quiet) err << "continuing " << task.id << " from step " << session.simulation().state().step << "\n";
    const RunResult rr = session.relax({}, cancelFlag());
    if (rr.status == RunStatus::Cancelled) {
      err << "interrupted: nothing written for " << task.id << "\n";
      return interruptExitStatus();
    }
    const SampleRecord r = session.record();
    writeSample(e, outDir, session, r);
    SweepResult sweep;
    sweep.records.push_back(r);
    sweep.ran = 1;
    if (rr.status == RunStatus::BlewUp) sweep.errors.push_back(task.id + ": " + rr.message);
    out << task.id << ": " << r.status << " after " << rr.steps << " more steps (step "
        << session.simulation().state().step << "), state hash " << std::hex << r.stateHash << std::dec
        << "\n";
    return finishStudy(e, outDir, sweep, sv, out, err);
  }

  const Experiment e = composeExperiment(presetName, file, sets);
  ProgressPrinter printer(err, quiet, e.config.integration.lanes);
  SweepOptions so;
  so.jobs = jobs;
  so.shardIndex = shard.first;
  so.shardCount = shard.second;
  so.cancel = cancelFlag();
  so.progress = [&](const SweepProgress& p) { printer(p); };
  if (!quiet)
    err << "elaston " ELASTON_VERSION ": experiment '" << e.name << "', " << e.pressures().size()
        << " pressures x " << e.sweep.samples << " samples"
        << (shard.second > 1
                ? ", shard " + std::to_string(shard.first + 1) + "/" + std::to_string(shard.second)
                : std::string())
        << " -> " << outDir << "\n";
  const SweepResult sweep = runSweep(e, outDir, so);
  return finishStudy(e, outDir, sweep, sv, out, err);
}

// The threads line before the first sample (declared and described in cli.h).
std::string threadsPlan(const pipeline::SweepProgress& p, int lanes) {
  if (p.total <= p.skipped) return "";
  if (p.threadsPerSample > 1)
    return "each sample's " + std::to_string(lanes) + " lanes (integration.lanes) run on " +
           std::to_string(p.threadsPerSample) + " threads";
  const int free = p.jobs > 0 ? p.cores / p.jobs : 0;
  if (lanes != 1 || free < 2) return "";
  const std::string samples =
      p.jobs == 1 ? "1 sample at a time leaves " : std::to_string(p.jobs) + " samples at a time leave ";
  return "note: " + samples + std::to_string(p.cores - p.jobs) + " of " + std::to_string(p.cores) +
         " cores idle; --set integration.lanes=" + std::to_string(free) + " would run each sample on " +
         std::to_string(free) +
         " threads (another trajectory: a run's result depends on its lanes, never on its threads)";
}

}  // namespace elaston::cli
