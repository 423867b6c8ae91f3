// Small experiments, temporary directories and the `elaston` binary (ELASTON_BIN) for the pipeline tests.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "pipeline/experiment.h"
#include "pipeline/files.h"

namespace elaston::testing {

/// A fresh directory under the system temp dir, removed by the destructor.
struct TempDir {
  std::string path;
  explicit TempDir(const std::string& tag) {
    path = (std::filesystem::temp_directory_path() /
            ("elaston_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(std::rand())))
               .string();
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string operator/(const std::string& rel) const { return path + "/" + rel; }
};

/// 2 pressures x 2 samples of ~100 spheres: seconds, not minutes.
inline pipeline::Experiment smallExperiment() {
  pipeline::Experiment e = pipeline::preset("paper");
  e.name = "test";
  e.sample.lx = e.sample.ly = e.sample.lz = 5;
  e.sweep.pressures = {30.0, 100.0};
  e.sweep.samples = 2;
  e.outputs.bootstrapReplicas = 0;
  return e;
}

/// CSV text (a summary.csv) without one column, e.g. the timing that differs between equal runs.
inline std::string withoutColumn(const std::string& csv, const std::string& name) {
  const pipeline::CsvTable t = pipeline::parseCsv(csv, name);
  const int c = t.column(name);
  EXPECT_GE(c, 0) << name;
  std::string out;
  for (auto& row : t.rows) {
    for (std::size_t i = 0; i < row.size(); ++i)
      if (static_cast<int>(i) != c) out += row[i] + ",";
    out += "\n";
  }
  return out;
}

#ifdef ELASTON_BIN
/// What a run of the binary gave: its exit status (128 + the signal if one ended it) and its output
/// (stdout and stderr together).
struct Result {
  int status = -1;
  std::string output;
};

/// Runs the binary with `args` through the shell (`extraEnv` goes before it: "LC_ALL=de_DE.UTF-8 ",
/// "env -u DISPLAY "). `renders`: it draws the 3D image (VTK on Mesa), whose GL driver leaks at exit from
/// an unloaded module no suppression can name, so an ASan build checks everything but leaks there (the
/// pipeline's own leaks are checked in-process by test_sweep and test_outputs). Other runs pass
/// --set outputs.image3d=false.
inline Result run(const std::string& args, bool renders = false, const std::string& extraEnv = "") {
  // Under ThreadSanitizer: Qt (not instrumented) hands QPainter's buffers to its own pooled threads, and
  // TSan sees the new and the delete but not Qt's synchronisation; ignore_noninstrumented_modules drops
  // reports whose frames are all in such libraries (as tests/gui does). No effect in other builds.
  std::string env = "TSAN_OPTIONS=ignore_noninstrumented_modules=1:halt_on_error=1 ";
  if (renders) env += "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 ";
  env += extraEnv;
  const std::string cmd = env + std::string(ELASTON_BIN) + " " + args + " 2>&1";
  Result r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  return r;
}
#endif

/// The --set options of a one-pressure study of ~100 spheres with no figures (append --set sweep.samples).
inline const std::string kSmallStudy =
    " --set sample.lx=5 --set sample.ly=5 --set sample.lz=5 --set sweep.pressures=[50] "
    "--set outputs.bootstrapReplicas=0 --set outputs.figures=false --set outputs.image3d=false --quiet";

}  // namespace elaston::testing
