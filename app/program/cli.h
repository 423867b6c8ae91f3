// The headless command line: `elaston run`, `elaston analyze`, `elaston keys`. main() supplies what
// needs widgets (the QtCharts figure renderer, the VTK force-network image), so this library stays free
// of them and the tests can drive it in-process.
#pragma once

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "elaston/simulation.h"
#include "pipeline/figure_spec.h"
#include "pipeline/sweep.h"

namespace elaston::cli {

struct Services {
  pipeline::FigureRenderer* figures = nullptr;  ///< null: figures are skipped (data still in histograms/)
  /// Renders the force network of a snapshot to a PNG; throws with a message (e.g. no display). Null: none.
  std::function<void(const Snapshot&, const std::string& path, int w, int h)> forceNetworkImage;
};

/// Runs the command in args (args[0] is the command: "run", "analyze", "keys", "help"). Messages go to
/// out/err; returns the exit status (0 success, 1 bad input or failure, 130 interrupted).
int runCommand(const std::vector<std::string>& args, const Services& services, std::ostream& out,
               std::ostream& err);

/// The line `elaston run` prints about threads before its first sample: how each sample's `lanes` are
/// spread over threads, or which --set would use the cores the samples leave idle. Empty when there is
/// nothing to say (every core has a sample, or nothing runs).
std::string threadsPlan(const pipeline::SweepProgress& p, int lanes);

/// The top-level usage text.
std::string usage();

/// Installs a SIGINT/SIGTERM handler that asks running sweeps to stop (a second Ctrl-C exits at once).
void installInterruptHandler();

}  // namespace elaston::cli
