// Small experiments and temporary directories for the pipeline tests.
#pragma once

#include <unistd.h>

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

}  // namespace elaston::testing
