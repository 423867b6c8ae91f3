// What the fuzz targets share: a private scratch directory per process (inputs that the readers take as
// files are written there), the input as a string, and a failed property reported as a crash.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace elaston::fuzz {

inline std::string asText(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// $TMPDIR/elaston-fuzz-<pid>/ (created on first use, left for the OS: libFuzzer ends with _exit).
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("elaston-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

/// Writes the input to scratch()/name and returns the path.
inline std::string writeInput(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = (scratch() / name).string();
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  f.close();
  if (!f) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

/// A property of the reader that does not hold: libFuzzer keeps the input as a crash.
[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz property failed: %s\n", what.c_str());
  std::abort();
}

}  // namespace elaston::fuzz

/// A property every accepted input must have: when `condition` is false the input is kept as a crash, with
/// the condition and `what` (evaluated only then) in the report.
#define ELASTON_FUZZ_ASSERT(condition, what)                                          \
  do {                                                                                \
    if (!(condition)) ::elaston::fuzz::fail(std::string(#condition) + ": " + (what)); \
  } while (false)
