#include "pipeline/files.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "elaston/text/numbers.h"
#include "pipeline/statefile/state_file.h"

namespace elaston::pipeline {
namespace fs = std::filesystem;

void makeDirectories(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw PipelineError("cannot create the directory '" + dir + "': " + ec.message());
  if (!fs::is_directory(dir)) throw PipelineError("'" + dir + "' exists and is not a directory");
  if (::access(dir.c_str(), W_OK) != 0)
    throw PipelineError("the directory '" + dir + "' is not writable: " + std::strerror(errno));
}

std::string temporaryName(const std::string& path) {
  return path + ".tmp";
}

void writeFileAtomic(const std::string& path, const std::string& content) {
  const std::string tmp = temporaryName(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw PipelineError("cannot write '" + path + "': its temporary '" + tmp + "' cannot be created (" +
                        std::strerror(errno) + "); the old file, if any, is unchanged");
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      throw PipelineError("cannot write '" + path + "': " + why + " (the old file, if any, is unchanged)");
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw PipelineError("cannot write '" + path + "': " + why + " (the old file, if any, is unchanged)");
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw PipelineError("cannot write '" + path + "': " + why + " (the old file, if any, is unchanged)");
  }
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PipelineError("cannot read '" + path + "': " + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw PipelineError("cannot read '" + path + "'");
  return s.str();
}

bool fileExists(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

std::size_t removeTemporaries(const std::string& dir, const std::string& skip) {
  std::size_t n = 0;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return 0;
  const fs::path skipped = skip.empty() ? fs::path() : fs::path(dir) / skip;
  for (auto it = fs::recursive_directory_iterator(dir, ec); it != fs::recursive_directory_iterator(); ++it) {
    if (!skip.empty() && it->is_directory() && it->path() == skipped) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file() && it->path().extension() == ".tmp") {
      fs::remove(it->path(), ec);
      ++n;
    }
  }
  return n;
}

DirectoryLock::DirectoryLock(const std::string& dir) {
  const std::string path = dir + "/.elaston.lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw PipelineError("cannot create the lock file '" + path + "': " + std::strerror(errno));
  while (::flock(fd_, LOCK_EX) != 0) {
    if (errno == EINTR) continue;
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw PipelineError("cannot lock '" + path + "': " + why);
  }
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the only descriptor releases the lock
}

int CsvTable::column(const std::string& name) const {
  auto lower = [](std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
  };
  const std::string n = lower(name);
  for (std::size_t i = 0; i < header.size(); ++i)
    if (lower(header[i]) == n) return static_cast<int>(i);
  return -1;
}

namespace {
std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < line.size() && line[i + 1] == '"')
          cur += '"', ++i;
        else
          quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  cells.push_back(cur);
  for (auto& s : cells) {  // trim spaces
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t");
    s = b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  }
  return cells;
}
}  // namespace

CsvTable parseCsv(const std::string& text, const std::string& origin) {
  CsvTable t;
  std::istringstream in(text);
  std::string line;
  std::size_t lineNo = 0;
  bool haveHeader = false;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty() || line == "\r" || line[0] == '#') continue;
    auto cells = splitCsvLine(line);
    if (!haveHeader) {
      t.header = std::move(cells);
      haveHeader = true;
      continue;
    }
    if (cells.size() != t.header.size())
      throw PipelineError(origin + ": line " + std::to_string(lineNo) + " has " +
                          std::to_string(cells.size()) + " cells, the header has " +
                          std::to_string(t.header.size()));
    t.rows.push_back(std::move(cells));
    t.lines.push_back(lineNo);
  }
  if (!haveHeader) throw PipelineError(origin + ": no header line (the file is empty)");
  return t;
}

std::string exact(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return text::exact(x);
}

std::string brief(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return text::format("%.6g", x);
}

std::string csvCell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string r = "\"";
  for (char c : s) r += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return r + "\"";
}

}  // namespace elaston::pipeline
