#include "program/cli.h"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iomanip>
#include <memory>
#include <ostream>
#include <sstream>
#include <utility>

#include "elaston/stats/format.h"
#include "parallel/thread_pool.h"
#include "pipeline/analysis.h"
#include "pipeline/experiment.h"
#include "pipeline/files.h"
#include "pipeline/outputs.h"
#include "pipeline/report.h"
#include "pipeline/speed_study.h"
#include "pipeline/sweep.h"
#include "statefile/state_file.h"

#ifndef ELASTON_VERSION
#define ELASTON_VERSION "unknown"
#endif

namespace elaston::cli {
using namespace elaston::pipeline;

namespace {
// mu as the console summary gives it: at its bound 0-, where the fit's own value only says "0", the bound
// and the one-sided 95% limit; otherwise with its error.
std::string muSummary(const stats::BoseEinsteinMlFit& be) {
  if (!be.atBoundary) return withError(be.mu, be.muError);
  if (!std::isfinite(be.muLowerLimit95)) return "0- (at its bound)";
  char b[32];
  std::snprintf(b, sizeof b, "%.2g", be.muLowerLimit95);
  return std::string("0- (at its bound; > ") + b + " at 95%)";
}

std::atomic<bool> g_cancel{false};
std::atomic<int> g_signals{0};

extern "C" void onInterrupt(int sig) {
  if (g_signals.fetch_add(1) >= 1) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  g_cancel.store(true);
}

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

const char* kAnalyzeHelp =
    "usage: elaston analyze CONTACTS.csv --out DIR [--kn VALUE] [--include-walls] [--bootstrap N]\n"
    "\n"
    "The workbench's statistics on contact data from anywhere (LAMMPS, YADE, ... exported to CSV).\n"
    "CONTACTS.csv: comma separated, a header row naming the columns; '#' lines are comments. Columns\n"
    "recognised by name (case-insensitive; others are ignored):\n"
    "  force     normal contact force F (>= 0)\n"
    "  energy    elastic energy of the contact (>= 0); if missing, E = F^2 / (2 Kn) (needs --kn)\n"
    "  overlap   normal overlap; with --kn and no energy/force columns, E = Kn overlap^2 / 2, F = Kn "
    "overlap\n"
    "  id1, id2  the two bodies; a negative id is a wall (left out unless --include-walls)\n"
    "At least one of force, energy, overlap is needed.\n"
    "  --kn VALUE        contact stiffness Kn (> 0): needed for force fits and conversions\n"
    "  --include-walls   keep contacts with a wall (an id < 0)\n"
    "  --bootstrap N     parametric-bootstrap replicas for KS p-values, [0, 100000] (default 100)\n"
    "Writes DIR/fits.csv, DIR/analysis.json, DIR/histograms/*.csv, DIR/figures/*.png|svg, DIR/report.html.\n";

bool parseDouble(const std::string& s, double& v) {
  try {
    std::size_t pos = 0;
    v = std::stod(s, &pos);
    return pos == s.size();
  } catch (...) {
    return false;
  }
}
bool parseInt(const std::string& s, long long& v) {
  try {
    std::size_t pos = 0;
    v = std::stoll(s, &pos);
    return pos == s.size();
  } catch (...) {
    return false;
  }
}

/// The experiment of a command line: a preset (default paper), the keys of FILE over it, then each --set.
Experiment composeExperiment(const std::string& presetName, const std::string& file,
                             const std::vector<std::string>& sets) {
  Experiment e = preset(presetName.empty() ? "paper" : presetName);
  if (!file.empty()) e = loadExperiment(file, e);
  for (auto& s : sets) applySetting(e, s);
  e.validate();
  return e;
}

/// --shard I/N: shard I (from 1) of N, 1 <= I <= N <= kMaxShards. Returns {I - 1, N}.
std::pair<int, int> parseShard(const std::string& v) {
  const std::string accepted =
      "accepted I/N with integers 1 <= I <= N <= " + std::to_string(pipeline::kMaxShards) + ", e.g. 2/8";
  const auto slash = v.find('/');
  long long i = 0, n = 0;
  if (slash == std::string::npos || !parseInt(v.substr(0, slash), i) || !parseInt(v.substr(slash + 1), n))
    throw PipelineError("--shard " + v + " is not of the form I/N: " + accepted);
  if (n < 1 || n > pipeline::kMaxShards || i < 1 || i > n)
    throw PipelineError("--shard " + v + " is out of range: " + accepted);
  return {static_cast<int>(i - 1), static_cast<int>(n)};
}

/// --jobs N, [1, 256].
int parseJobs(const std::string& v) {
  long long n = 0;
  if (!parseInt(v, n))
    throw PipelineError("--jobs " + v + " is not an integer: accepted an integer in [1, 256]");
  if (n < 1 || n > 256)
    throw PipelineError("--jobs " + v + " is out of range: accepted an integer in [1, 256]");
  return static_cast<int>(n);
}

std::string duration(double s) {
  if (s < 0) return "--:--";
  const long t = std::lround(s);
  char b[32];
  if (t >= 3600)
    std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  else
    std::snprintf(b, sizeof b, "%ld:%02ld", t / 60, t % 60);
  return b;
}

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

// A directory holding a study of `elaston run` (its experiment.json or summary.csv): another command's
// outputs written into it would replace parts of the study and leave a directory that contradicts itself.
void refuseStudyDirectory(const std::string& dir, const std::string& command) {
  for (const char* f : {"experiment.json", "summary.csv"})
    if (fileExists(dir + "/" + f))
      throw PipelineError("--out " + dir + " already holds a study (" + dir + "/" + f + "); " + command +
                          " would overwrite parts of it: give a new or empty directory");
}

// ---- Results of one set of contacts: analysis.json -------------------------------------------------------
std::string analysisJson(const ContactAnalysis& c, const std::string& source) {
  std::ostringstream s;
  const auto& be = c.fits.ml.boseEinstein;
  const auto& mb = c.fits.ml.maxwellBoltzmann;
  auto num = [](double x) { return std::isfinite(x) ? exact(x) : std::string("null"); };
  s << "{\n  \"format\": \"elaston-analysis\",\n  \"program_version\": \"" ELASTON_VERSION "\",\n"
    << "  \"source\": \"" << source << "\",\n  \"contacts\": " << c.fits.contacts
    << ",\n  \"dropped_zero_energies\": " << c.fits.droppedZeroEnergies << ",\n  \"kn\": " << num(c.kn)
    << ",\n  \"mean_energy\": " << num(c.fits.meanEnergy) << ",\n  \"be\": {\"beta\": " << num(be.beta)
    << ", \"beta_err\": " << num(be.betaError) << ", \"mu\": " << num(be.mu)
    << ", \"mu_err\": " << num(be.muError) << ", \"at_boundary\": " << (be.atBoundary ? "true" : "false")
    << ", \"mu_lower95\": " << num(be.muLowerLimit95) << "},\n  \"mb\": {\"beta\": " << num(mb.beta)
    << ", \"beta_err\": " << num(mb.betaError) << "},\n"
    << "  \"best_energy_law_aicc\": \"" << stats::toString(c.fits.ml.bestByAicc) << "\",\n"
    << "  \"best_force_law_aicc\": \""
    << (c.extras.forceLaws.ok ? stats::toString(c.extras.forceLaws.bestByAicc) : "") << "\"\n}\n";
  return s.str();
}

void writeAnalysisReport(const std::string& dir, const ContactAnalysis& c,
                         const std::vector<NamedFigure>& figures, const std::vector<std::string>& notes,
                         const std::string& source) {
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>elaston analyze: " + source +
      "</title><style>body{font-family:sans-serif;max-width:1100px;margin:2em auto}"
      "img{max-width:100%}</style></head><body>\n<h1>Contact statistics of " +
      source + "</h1>\n";
  h += "<p>" + std::to_string(c.fits.contacts) + " contacts with E &gt; 0 (" +
       std::to_string(c.fits.droppedZeroEnergies) + " with E = 0 left out), Kn = " + brief(c.kn) + ".</p>\n";
  h += "<p><b>Energies:</b> " + htmlText(c.fits.ml.summary) + "</p>\n";
  if (const auto& fl = c.extras.forceLaws; fl.ok) {
    // The tail has its own paragraph below, so the comparison's tail sentence is left out (as in the run's
    // report).
    std::string verdict = fl.verdict;
    if (const auto at = verdict.find(" Tail (apart from the table"); fl.tailFitted && at != std::string::npos)
      verdict.erase(at);
    h += "<p><b>Forces:</b> " + htmlText(verdict) + "</p>\n";
    if (fl.tailFitted)
      h += "<p>Tail above f = " + brief(fl.tail.threshold) + " (" + std::to_string(fl.tail.nTail) +
           " contacts; a conditional law): P ~ exp(&minus;k f<sup>alpha</sup>) with alpha = " +
           valueWithErrorHtml(fl.tail.alpha, fl.tail.alphaError) +
           ", k = " + valueWithErrorHtml(fl.tail.c, fl.tail.cError) + ".</p>\n";
  }
  const auto& bb = c.extras.bootstrapBe;
  const auto& bm = c.extras.bootstrapMb;
  if (bb.ok || bm.ok)
    h += "<p>Parametric-bootstrap goodness of fit (KS against the fitted law, refitted on every replica): "
         "BE " +
         bootstrapPHtml(bb) + (bb.ok ? " (" + std::to_string(bb.replicas) + " replicas)" : "") + ", MB " +
         bootstrapPHtml(bm) + (bm.ok ? " (" + std::to_string(bm.replicas) + " replicas)" : "") + ".</p>\n";
  // The letter's procedure, weighted and unweighted (the highest R^2 each law reaches), BE and MB.
  auto letterFits = [&](const stats::HistogramFit& be, const stats::HistogramFit& mb) {
    std::string t = "BE ";
    if (be.ok)
      t += "beta = " + valueWithErrorHtml(be.beta, be.betaError) + ", mu = " +
           (be.muAtBound ? std::string("0&minus; (at its bound)") : valueWithErrorHtml(be.mu, be.muError)) +
           ", R<sup>2</sup> = " + rSquaredHtml(be.rSquared);
    else
      t += "no usable fit (" + htmlText(stats::reasonText(be.message)) + ")";
    t += "; MB " + (mb.ok ? "R<sup>2</sup> = " + rSquaredHtml(mb.rSquared)
                          : "no usable fit (" + htmlText(stats::reasonText(mb.message)) + ")");
    return t;
  };
  h += "<p>The letter's procedure (least squares on the force histogram, Poisson weights): " +
       letterFits(c.fits.letterBe.forceFit, c.fits.letterMb.forceFit) +
       ". Unweighted (every bin alike, the highest R<sup>2</sup> each law reaches): " +
       letterFits(c.fits.letterBeUnweighted.forceFit, c.fits.letterMbUnweighted.forceFit) +
       ". The letter: beta = 5.13 &plusmn; 0.12, mu = &minus;0.0056 &plusmn; 0.0009, R<sup>2</sup> = 0.999. "
       "Every fit is in <code>fits.csv</code>.</p>\n";
  for (auto& f : figures)
    h += "<figure><img src=\"figures/" + f.name + ".png\"><figcaption>" + f.spec.title +
         "</figcaption></figure>\n";
  for (auto& n : notes) h += "<p>Note: " + htmlText(n) + "</p>\n";
  h += "</body></html>\n";
  writeFileAtomic(dir + "/report.html", h);
}

int analyzeCommand(const std::vector<std::string>& a, const Services& sv, std::ostream& out,
                   std::ostream& err) {
  std::string input, outDir;
  double kn = std::nan("");
  bool walls = false;
  long long boot = 100;
  for (std::size_t i = 1; i < a.size(); ++i) {
    const std::string& o = a[i];
    auto value = [&](const char* name) -> std::string {
      if (i + 1 >= a.size()) throw PipelineError(std::string(name) + " needs a value");
      return a[++i];
    };
    if (o == "--help" || o == "-h") {
      out << kAnalyzeHelp;
      return 0;
    } else if (o == "--out") {
      outDir = value("--out");
    } else if (o == "--kn") {
      const std::string v = value("--kn");
      if (!parseDouble(v, kn))
        throw PipelineError("--kn " + v + " is not a number: accepted a number in (0, inf)");
      if (!(kn > 0) || !std::isfinite(kn))
        throw PipelineError("--kn " + v + " is out of range: accepted a number in (0, inf)");
    } else if (o == "--include-walls") {
      walls = true;
    } else if (o == "--bootstrap") {
      const std::string v = value("--bootstrap");
      if (!parseInt(v, boot))
        throw PipelineError("--bootstrap " + v + " is not an integer: accepted an integer in [0, 100000]");
      if (boot < 0 || boot > 100000)
        throw PipelineError("--bootstrap " + v + " is out of range: accepted an integer in [0, 100000]");
    } else if (!o.empty() && o[0] == '-') {
      throw PipelineError("elaston analyze: unknown option '" + o + "' (see elaston analyze --help)");
    } else if (input.empty()) {
      input = o;
    } else {
      throw PipelineError("elaston analyze: one CONTACTS.csv only (got '" + input + "' and '" + o + "')");
    }
  }
  if (input.empty())
    throw PipelineError("elaston analyze: no CONTACTS.csv given (see elaston analyze --help)");
  if (outDir.empty()) throw PipelineError("elaston analyze: --out DIR is required");
  refuseStudyDirectory(outDir, "elaston analyze");
  const std::string text = readFile(input);
  if (text.rfind("\x89HDF", 0) == 0 || text.find('\0') != std::string::npos)
    throw PipelineError(input + " is a binary file" + (text.rfind("\x89HDF", 0) == 0 ? " (HDF5)" : "") +
                        ", not a CSV; accepted: comma-separated text with a header row (for a saved state, "
                        "its samples/<id>/elastons.csv)");
  const CsvTable t = parseCsv(text, input);
  const int cf = t.column("force"), ce = t.column("energy"), co = t.column("overlap"), c1 = t.column("id1"),
            c2 = t.column("id2");
  if (cf < 0 && ce < 0 && co < 0) {
    // A LAMMPS `dump local` or a YADE text export is separated by blanks: say so rather than only
    // "no column named force".
    const bool blanks = t.header.size() == 1 && t.header[0].find_first_of(" \t") != std::string::npos;
    throw PipelineError(input + ": no column named force, energy or overlap (header: " + [&] {
      std::string h;
      for (auto& c : t.header) h += (h.empty() ? "" : ",") + c;
      return h;
    }() + ")" + (blanks ? "; the columns seem separated by blanks: accepted comma-separated columns" : ""));
  }
  const bool haveKn = std::isfinite(kn);
  if (ce < 0 && !haveKn)
    throw PipelineError(input +
                        (cf >= 0 ? ": without an energy column the energies come from E = F^2 / (2 Kn)"
                                 : ": without an energy column the energies come from E = Kn overlap^2 / 2") +
                        ": give --kn");
  std::vector<double> energies, forces;
  std::size_t wallsLeft = 0;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    auto cell = [&](int c, const char* name) {
      double v;
      if (!parseDouble(t.rows[r][static_cast<std::size_t>(c)], v) || !std::isfinite(v) || v < 0)
        throw PipelineError(input + ": row " + std::to_string(r + 1) + ", column " + name + " = '" +
                            t.rows[r][static_cast<std::size_t>(c)] + "': accepted a finite number >= 0");
      return v;
    };
    if (!walls && (c1 >= 0 || c2 >= 0)) {
      long long i1 = 0, i2 = 0;
      if (c1 >= 0) parseInt(t.rows[r][static_cast<std::size_t>(c1)], i1);
      if (c2 >= 0) parseInt(t.rows[r][static_cast<std::size_t>(c2)], i2);
      if (i1 < 0 || i2 < 0) {
        ++wallsLeft;
        continue;
      }
    }
    double E = std::nan(""), F = std::nan("");
    if (ce >= 0) E = cell(ce, "energy");
    if (cf >= 0) F = cell(cf, "force");
    if (co >= 0 && haveKn && cf < 0) F = kn * cell(co, "overlap");
    if (ce < 0) E = F * F / (2.0 * kn);
    energies.push_back(E);
    if (std::isfinite(F)) forces.push_back(F);
  }
  if (energies.empty())
    throw PipelineError(input + ": no contacts to analyse (" + std::to_string(t.rows.size()) + " data rows" +
                        (wallsLeft ? ", " + std::to_string(wallsLeft) +
                                         " of them wall contacts, left out without "
                                         "--include-walls"
                                   : "") +
                        ")");
  if (!haveKn) {
    // Forces cannot be related to energies without Kn; fit the energies only.
    forces.clear();
    kn = 1.0;
    err << "note: no --kn: the force laws are fitted on F = sqrt(2 E) (Kn = 1); give --kn for forces in your "
           "units\n";
  }
  const ContactAnalysis c = analyseContacts(energies, forces, kn, static_cast<int>(boot), 1);
  makeDirectories(outDir);
  writeFileAtomic(outDir + "/fits.csv",
                  fitsCsvHeader() + fitsCsvRows(std::nan(""), std::nan(""), c.fits, c.extras));
  writeFileAtomic(outDir + "/analysis.json", analysisJson(c, input));
  const auto figs = contactFigures(c, 1000, 720, "");
  const auto notes = writeFigures(outDir, figs, sv.figures);
  writeAnalysisReport(outDir, c, sv.figures ? figs : std::vector<NamedFigure>{}, notes, input);
  for (auto& n : notes) err << "note: " << n << "\n";
  const auto& be = c.fits.ml.boseEinstein;
  out << c.fits.contacts << " contacts"
      << (wallsLeft ? " (" + std::to_string(wallsLeft) + " wall contacts left out)" : "")
      << ": BE beta = " << withError(be.beta, be.betaError) << ", mu = " << muSummary(be)
      << "; preferred energy law by AICc: " << stats::displayName(c.fits.ml.bestByAicc) << "\n"
      << "wrote " << outDir << "/fits.csv, analysis.json, report.html\n";
  return 0;
}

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
    return 130;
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

int runCommand_(const std::vector<std::string>& a, const Services& sv, std::ostream& out, std::ostream& err) {
  std::string file, presetName, outDir, from;
  std::vector<std::string> sets;
  int jobs = 0;
  std::pair<int, int> shard{0, 1};
  bool quiet = false;
  for (std::size_t i = 1; i < a.size(); ++i) {
    const std::string& o = a[i];
    auto value = [&](const char* name) -> std::string {
      if (i + 1 >= a.size()) throw PipelineError(std::string(name) + " needs a value");
      return a[++i];
    };
    if (o == "--help" || o == "-h") {
      out << kRunHelp;
      return 0;
    } else if (o == "--preset") {
      presetName = value("--preset");
    } else if (o == "--set") {
      sets.push_back(value("--set"));
    } else if (o.rfind("--set=", 0) == 0) {
      sets.push_back(o.substr(6));
    } else if (o == "--out") {
      outDir = value("--out");
    } else if (o == "--jobs" || o == "-j") {
      jobs = parseJobs(value("--jobs"));
    } else if (o == "--shard") {
      shard = parseShard(value("--shard"));
    } else if (o == "--from") {
      from = value("--from");
    } else if (o == "--quiet" || o == "-q") {
      quiet = true;
    } else if (!o.empty() && o[0] == '-') {
      throw PipelineError("elaston run: unknown option '" + o + "' (see elaston run --help)");
    } else if (file.empty()) {
      file = o;
    } else {
      throw PipelineError("elaston run: one experiment FILE only (got '" + file + "' and '" + o + "')");
    }
  }
  if (outDir.empty()) throw PipelineError("elaston run: --out DIR is required (see elaston run --help)");
  installInterruptHandler();

  if (!from.empty()) {
    if (!file.empty() || !presetName.empty())
      throw PipelineError(
          "elaston run --from: the experiment comes from the state file; no FILE or --preset");
    if (shard.second > 1) throw PipelineError("elaston run --from: one sample; --shard splits a sweep");
    refuseStudyDirectory(outDir, "elaston run --from (a new one-sample study)");
    LoadedState loaded = readStateFile(from);
    Experiment e = parseExperiment(loaded.meta.experimentJson, Experiment{}, from + " (its experiment)");
    for (auto& s : sets) {
      const std::string key = s.substr(0, s.find('='));
      if (key.rfind("tolerances.", 0) != 0 && key.rfind("outputs.", 0) != 0 &&
          key.rfind("statistics.", 0) != 0)
        throw PipelineError("--set " + s +
                            ": with --from only tolerances.*, statistics.* and outputs.* can change (the "
                            "state fixes the rest)");
      applySetting(e, s);
    }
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
    const RunResult rr = session.relax({}, &g_cancel);
    if (rr.status == RunStatus::Cancelled) {
      err << "interrupted: nothing written for " << task.id << "\n";
      return 130;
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
  so.cancel = &g_cancel;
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

const char* kSpeedHelp =
    "usage: elaston speed-study [FILE] [--preset NAME] [--set key=value]... --out DIR [--pressure P]\n"
    "                           [--samples N] [--jobs N]\n"
    "\n"
    "Speed against error of the relaxation: the same lattices relaxed with the experiment's settings, then "
    "one\n"
    "change at a time (time-step factor, unbalanced-force tolerance, relaxation method), each against a "
    "tightly\n"
    "converged reference (dtFactor 0.05, tolerances / 100). Writes DIR/speed_error.csv: steps, wall time, "
    "the\n"
    "fitted beta and mu, <E>, and their deviations from the reference. If DIR holds a study, the\n"
    "table goes into that DIR's report.html the next time `elaston run` writes it.\n"
    "  --pressure P   the pressure (default: the geometric middle of the experiment's pressures)\n"
    "  --samples N    lattices per variant, [1, 1000] (default 3)\n";

int speedCommand(const std::vector<std::string>& a, std::ostream& out, std::ostream& err) {
  std::string file, presetName, outDir;
  std::vector<std::string> sets;
  SpeedStudyOptions so;
  for (std::size_t i = 1; i < a.size(); ++i) {
    const std::string& o = a[i];
    auto value = [&](const char* name) -> std::string {
      if (i + 1 >= a.size()) throw PipelineError(std::string(name) + " needs a value");
      return a[++i];
    };
    if (o == "--help" || o == "-h") {
      out << kSpeedHelp;
      return 0;
    } else if (o == "--preset") {
      presetName = value("--preset");
    } else if (o == "--set") {
      sets.push_back(value("--set"));
    } else if (o == "--out") {
      outDir = value("--out");
    } else if (o == "--pressure") {
      const std::string v = value("--pressure");
      if (!parseDouble(v, so.pressure) || !(so.pressure > 0) || !std::isfinite(so.pressure))
        throw PipelineError("--pressure " + v + " is out of range: accepted a number in (0, inf)");
    } else if (o == "--samples") {
      const std::string v = value("--samples");
      long long n;
      if (!parseInt(v, n) || n < 1 || n > 1000)
        throw PipelineError("--samples " + v + " is out of range: accepted an integer in [1, 1000]");
      so.samples = static_cast<int>(n);
    } else if (o == "--jobs" || o == "-j") {
      so.jobs = parseJobs(value("--jobs"));
    } else if (!o.empty() && o[0] == '-') {
      throw PipelineError("elaston speed-study: unknown option '" + o + "' (see elaston speed-study --help)");
    } else if (file.empty()) {
      file = o;
    } else {
      throw PipelineError("elaston speed-study: one experiment FILE only");
    }
  }
  if (outDir.empty()) throw PipelineError("elaston speed-study: --out DIR is required");
  const Experiment e = composeExperiment(presetName, file, sets);
  installInterruptHandler();
  so.cancel = &g_cancel;
  so.progress = [&](std::size_t done, std::size_t total) {
    if (::isatty(2) == 1)
      err << "\rspeed study: " << done << "/" << total << " runs" << (done == total ? "\n" : "")
          << std::flush;
    else if (done == total || done % 10 == 0)
      err << "speed study: " << done << "/" << total << " runs\n";
  };
  if (so.pressure == 0) {
    const auto ps = e.pressures();
    so.pressure = std::sqrt(ps.front() * ps.back());
  }
  const auto rows = runSpeedStudy(e, so);
  makeDirectories(outDir);
  const std::string csv = speedErrorCsv(rows, so.pressure);
  writeFileAtomic(outDir + "/speed_error.csv", csv);
  out << "speed against error at p = " << brief(so.pressure) << " (" << so.samples
      << " lattices per variant):\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-50s %9s %9s %10s %10s %8s %9s %10s  %s\n", "variant", "steps",
                "seconds", "beta", "d_beta", "(stat)", "(lattice)", "d<E>", "status");
  out << line;
  for (auto& r : rows) {
    const std::string status = r.converged == r.samples ? "ok"
                                                        : std::to_string(r.samples - r.converged) + " of " +
                                                              std::to_string(r.samples) + " not converged";
    std::snprintf(line, sizeof line, "%-50s %9.0f %9.3g %10.5g %+10.2e %+8.2f %+9.2f %+10.2e  %s\n",
                  r.variant.name.c_str(), r.steps, r.wallSeconds, r.beta, r.dBeta, r.dBetaSigma,
                  r.dBetaLattice, r.dMeanEnergy, status.c_str());
    out << line;
  }
  out << "(stat): d_beta in standard errors of the reference's pooled fit; (lattice): in standard errors of "
         "the "
         "spread between lattices, the scale that counts\n";
  out << "wrote " << outDir << "/speed_error.csv\n";
  if (fileExists(outDir + "/experiment.json"))
    out << "DIR holds a study: run the same `elaston run` on it again to put this table into report.html "
           "(the "
           "samples are read back, nothing is run again)\n";
  return 0;
}

int keysCommand(const std::vector<std::string>& a, std::ostream& out) {
  if (a.size() > 1)
    throw PipelineError("elaston keys: unexpected argument '" + a[1] + "' (elaston keys takes none)");
  out << "Experiment keys (JSON: nested objects, e.g. {\"material\": {\"kn\": 1e4}}; --set "
         "material.kn=1e4).\nDefaults are the paper preset's, which `elaston run` starts from without "
         "--preset; where another preset differs, its value is given in ( ).\n\n";
  for (auto& k : experimentKeys())
    out << "  " << std::left << std::setw(34) << k.key << std::setw(9) << k.type << " default "
        << std::setw(12) << k.defaultValue << " accepted " << k.range
        << (k.otherPresets.empty() ? "" : " (" + k.otherPresets + ")") << "\n      " << k.doc << "\n";
  return 0;
}
}  // namespace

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

void installInterruptHandler() {
  g_cancel.store(false);
  g_signals.store(0);
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
}

std::string usage() {
  return "Elaston Workbench " ELASTON_VERSION
         ": contact-force statistics of granular packings.\n\n"
         "usage: elaston                 open the workbench window (needs a display)\n"
         "       elaston gui [STATE.h5]  the window on a saved sample (--preset NAME: on a preset's first)\n"
         "       elaston run ...         run an experiment headless (elaston run --help)\n"
         "       elaston analyze ...     statistics of contact data from any code (elaston analyze --help)\n"
         "       elaston speed-study ... speed against error of the relaxation (elaston speed-study --help)\n"
         "       elaston keys            every experiment key with its default and accepted range\n"
         "       elaston --version\n";
}

int runCommand(const std::vector<std::string>& args, const Services& services, std::ostream& out,
               std::ostream& err) {
  try {
    if (args.empty() || args[0] == "help" || args[0] == "--help" || args[0] == "-h") {
      out << usage();
      return 0;
    }
    if (args[0] == "--version") {
      out << "elaston " ELASTON_VERSION "\n";
      return 0;
    }
    if (args[0] == "run") return runCommand_(args, services, out, err);
    if (args[0] == "analyze" || args[0] == "analyse") return analyzeCommand(args, services, out, err);
    if (args[0] == "keys" || args[0] == "--help-keys") return keysCommand(args, out);
    if (args[0] == "speed-study") return speedCommand(args, out, err);
    err << "elaston: unknown command '" << args[0] << "'\n\n" << usage();
    return 1;
  } catch (const std::exception& ex) {
    err << "error: " << ex.what() << "\n";
    return 1;
  }
}

}  // namespace elaston::cli
