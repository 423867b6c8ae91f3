// Two study directories compared file by file, the timings aside: what `elaston run` writes under two
// locales (test_locale), or from the command line and from the window's sweep (test_study_window).
#pragma once

#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app_test_support.h"
#include "pipeline/files.h"

namespace elaston::testing {

/// A result.json without its wall time (the only key that differs between equal runs).
inline std::string withoutWallTime(const std::string& json) {
  QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(json)).object();
  EXPECT_TRUE(o.contains("wall_seconds"));
  o.remove("wall_seconds");
  return QJsonDocument(o).toJson().toStdString();
}

/// Every regular file under dir, relative paths, sorted.
inline std::vector<std::string> filesUnder(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(std::filesystem::relative(e.path(), dir).string());
  std::sort(out.begin(), out.end());
  return out;
}

inline bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// Compares two study directories: the same files, and the text files byte for byte (summary.csv without
/// its wall_seconds column, result.json without its wall_seconds key). HDF5, PNG and the report (which
/// gives wall times) are left to the caller. Returns how many files it compared.
inline std::size_t expectSameStudy(const std::string& a, const std::string& b) {
  const auto files = filesUnder(a);
  EXPECT_EQ(files, filesUnder(b));
  std::size_t compared = 0;
  for (const std::string& f : files) {
    if (!pipeline::fileExists(b + "/" + f)) continue;
    const std::string x = pipeline::readFile(a + "/" + f), y = pipeline::readFile(b + "/" + f);
    if (f == "summary.csv") {
      EXPECT_EQ(withoutColumn(x, "wall_seconds"), withoutColumn(y, "wall_seconds")) << f;
    } else if (endsWith(f, "result.json")) {
      EXPECT_EQ(withoutWallTime(x), withoutWallTime(y)) << f;
    } else if (endsWith(f, ".csv") || endsWith(f, ".json") || endsWith(f, ".svg")) {
      EXPECT_EQ(x, y) << f;
    } else {
      continue;
    }
    ++compared;
  }
  return compared;
}

}  // namespace elaston::testing
