// Files that are never half-written: everything goes to a temporary name in the same directory and is
// renamed over the target only when complete (rename is atomic within a file system). A failure throws
// PipelineError naming the path and the system's reason, removes the temporary, and leaves an older
// file of the same name intact.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "elaston/stats/format.h"

namespace elaston::pipeline {

/// Creates the directory and its parents; throws PipelineError if it cannot be created or written.
void makeDirectories(const std::string& dir);
/// Writes `content` to `path` atomically (see above), flushed to disk before the rename.
void writeFileAtomic(const std::string& path, const std::string& content);
/// Reads a whole file; throws PipelineError naming the path.
std::string readFile(const std::string& path);
bool fileExists(const std::string& path);
/// The temporary name used for `path` (ends in ".tmp"); left-over temporaries are removed on resume.
std::string temporaryName(const std::string& path);
/// Removes `*.tmp` files under dir (recursively): leftovers of an interrupted run. `skip`: a directory
/// under dir whose files are left (another process may be writing there).
std::size_t removeTemporaries(const std::string& dir, const std::string& skip = "");

/// An exclusive lock on dir/.elaston.lock (flock), held until destroyed. The shards of one sweep
/// (elaston run --shard) take it to write the study's own files (experiment.json, summary.csv, ...)
/// one at a time; a second lock on the same directory, in this process or another, waits. Throws
/// PipelineError naming the file if it cannot be created.
class DirectoryLock {
 public:
  explicit DirectoryLock(const std::string& dir);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

/// A CSV table read back: header and rows of cells. Quoted cells ("a,b", "say ""hi""") are supported.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::size_t> lines;  ///< the line of the text each row came from (from 1), for messages
  /// Index of a column by name (case-insensitive), or -1.
  int column(const std::string& name) const;
};
/// Parses CSV text (comma separated, first non-comment line is the header; lines starting with '#' are
/// comments). Throws PipelineError naming `origin` and the line for a row with the wrong cell count.
CsvTable parseCsv(const std::string& text, const std::string& origin);

/// Formats a double with enough digits to read back exactly ("%.17g"), "nan"/"inf" as such.
std::string exact(double x);
/// Formats a double for people (6 significant digits).
std::string brief(double x);
// Figure and report numbers ("31.6") and values with errors ("81.6 ± 2.1"): the statistics' own
// formatters (elaston/stats/format.h), so the stats texts quoted in figures and reports read alike.
using stats::figureNumber;
using stats::withError;
/// Quotes a CSV cell if it needs it.
std::string csvCell(const std::string& s);

}  // namespace elaston::pipeline
