// `elaston speed-study`: speed against error of the relaxation, written to DIR/speed_error.csv.
#include <unistd.h>

#include <cmath>
#include <ostream>

#include "elaston/text/numbers.h"
#include "pipeline/files.h"
#include "pipeline/speed_study.h"
#include "program/cli_common.h"

namespace elaston::cli {
using namespace elaston::pipeline;

namespace {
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

}  // namespace

int speedStudyCommand(const std::vector<std::string>& a, std::ostream& out, std::ostream& err) {
  std::string file, presetName, outDir;
  std::vector<std::string> sets;
  SpeedStudyOptions so;
  const auto args = readArgs("speed-study", a,
                             {{"--preset", nullptr, true},
                              {"--set", nullptr, true},
                              {"--out", nullptr, true},
                              {"--pressure", nullptr, true},
                              {"--samples", nullptr, true},
                              {"--jobs", "-j", true}});
  if (wantsHelp(args)) {
    out << kSpeedHelp;
    return kExitOk;
  }
  for (const Arg& o : args) {
    if (takeStudyOption(o, presetName, sets, outDir)) continue;
    if (o.name == "--pressure") {
      so.pressure = positiveNumber("--pressure", o.value);
    } else if (o.name == "--samples") {
      so.samples = static_cast<int>(integerIn("--samples", o.value, 1, 1000));
    } else if (o.name == "--jobs") {
      so.jobs = parseJobs(o.value);
    } else if (file.empty()) {
      file = o.value;
    } else {
      throw UsageError("elaston speed-study: one experiment FILE only (got '" + file + "' and '" + o.value +
                       "')");
    }
  }
  if (outDir.empty())
    throw UsageError("elaston speed-study: --out DIR is required (see elaston speed-study --help)");
  const Experiment e = composeExperiment(presetName, file, sets);
  installInterruptHandler();
  so.cancel = cancelFlag();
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
  std::vector<SpeedRow> rows;
  try {
    rows = runSpeedStudy(e, so);
  } catch (const PipelineError&) {
    if (!interrupted()) throw;
    err << "interrupted: speed study stopped, nothing written\n";
    return interruptExitStatus();
  }
  makeDirectories(outDir);
  const std::string csv = speedErrorCsv(rows, so.pressure);
  writeFileAtomic(outDir + "/speed_error.csv", csv);
  out << "speed against error at p = " << brief(so.pressure) << " (" << so.samples
      << " lattices per variant):\n";
  out << text::format("%-50s %9s %9s %10s %10s %8s %9s %10s  %s\n", "variant", "steps", "seconds", "beta",
                      "d_beta", "(stat)", "(lattice)", "d<E>", "status");
  for (auto& r : rows) {
    const std::string status = r.converged == r.samples ? "ok"
                                                        : std::to_string(r.samples - r.converged) + " of " +
                                                              std::to_string(r.samples) + " not converged";
    out << text::format("%-50s %9.0f %9.3g %10.5g %+10.2e %+8.2f %+9.2f %+10.2e  %s\n", r.variant.name,
                        r.steps, r.wallSeconds, r.beta, r.dBeta, r.dBetaSigma, r.dBetaLattice, r.dMeanEnergy,
                        status);
  }
  out << "(stat): d_beta in standard errors of the reference's pooled fit; (lattice): in standard errors of "
         "the "
         "spread between lattices, the scale that counts\n";
  out << "wrote " << outDir << "/speed_error.csv\n";
  if (fileExists(outDir + "/experiment.json"))
    out << "DIR holds a study: run the same `elaston run` on it again to put this table into report.html "
           "(the "
           "samples are read back, nothing is run again)\n";
  return kExitOk;
}

}  // namespace elaston::cli
