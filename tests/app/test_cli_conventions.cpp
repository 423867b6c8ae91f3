// The conventions a shell and a cluster expect of `elaston`: exit statuses (0 success, 1 failure, 2 usage
// error, 130 SIGINT, 143 SIGTERM, the study resumable after either), --help on every command with no
// display, `--opt=value` for every option, numbers on the command line whatever the locale.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "app_test_support.h"
#include "elaston/text/numbers.h"
#include "pipeline/files.h"

using namespace elaston::pipeline;
using elaston::testing::kSmallStudy;
using elaston::testing::Result;
using elaston::testing::run;
using elaston::testing::TempDir;
using elaston::testing::withoutColumn;
namespace fs = std::filesystem;

TEST(Cli, EveryCommandHasHelpWithoutADisplay) {
  for (const char* cmd : {"run", "analyze", "speed-study", "keys", "gui"})
    for (const char* help : {"--help", "-h"}) {
      const Result r = run(std::string(cmd) + " " + help, false, "env -u DISPLAY ");
      EXPECT_EQ(r.status, 0) << cmd << " " << help << "\n" << r.output;
      EXPECT_NE(r.output.find("usage: elaston"), std::string::npos) << cmd << "\n" << r.output;
      EXPECT_EQ(r.output.find("error:"), std::string::npos) << cmd << "\n" << r.output;
    }
  // --help wins over the rest of the line.
  EXPECT_EQ(run("run --bogus --help").status, 0);
  EXPECT_EQ(run("gui --preset nosuch --help", false, "env -u DISPLAY ").status, 0);
  const Result top = run("--help");
  EXPECT_EQ(top.status, 0);
  for (const char* s : {"Exit status: 0 success; 1 failure", "2 usage error", "130 interrupted by SIGINT",
                        "143 by SIGTERM", "--out=DIR"})
    EXPECT_NE(top.output.find(s), std::string::npos) << s << "\n" << top.output;
}

// 2 for the command line's mistakes (the message names the option and the value), 1 for a failure of the
// command itself.
TEST(Cli, UsageErrorsExit2AndFailuresExit1) {
  TempDir d("status");
  writeFileAtomic(d / "c.csv", "force\n1\n2\n");
  const struct {
    std::string args, expect;
  } usage[] = {
      {"frobnicate", "unknown command 'frobnicate'"},
      {"run --bogus --out " + (d / "o"), "unknown option '--bogus'"},
      {"run --preset quick --out", "--out needs a value"},
      {"run --preset quick --out " + (d / "o") + " --jobs x", "--jobs x is not an integer"},
      {"run --preset quick --out " + (d / "o") + " --shard 3/2", "--shard 3/2 is out of range"},
      {"run --preset quick --out " + (d / "o") + " --quiet=1", "--quiet takes no value"},
      {"run --preset nosuch --out " + (d / "o"), "unknown preset 'nosuch'"},
      {"run --preset quick --out " + (d / "o") + " --set material.kn=abc", "material.kn"},
      {"run --preset quick --out " + (d / "o") + " --set material.kn=-5", "material.kn"},
      {"run --preset quick --out " + (d / "o") + " --set material.knn=5", "unknown key 'material.knn'"},
      {"run a.json b.json --out " + (d / "o"), "one experiment FILE only"},
      {"analyze " + (d / "c.csv") + " --kn -1 --out " + (d / "o"), "--kn -1 is out of range"},
      {"analyze " + (d / "c.csv") + " --kn 1,5 --out " + (d / "o"), "--kn 1,5 is not a number"},
      {"analyze " + (d / "c.csv") + " --bootstrap -1 --out " + (d / "o"), "--bootstrap -1 is out of range"},
      {"analyze --kn 1 --out " + (d / "o"), "no CONTACTS.csv given"},
      {"speed-study --preset quick --samples 0 --out " + (d / "o"), "--samples 0 is out of range"},
      {"speed-study --preset quick --pressure abc --out " + (d / "o"), "--pressure abc is not a number"},
      {"keys extra", "unexpected argument 'extra'"},
      {"gui --bogus", "unknown option '--bogus'"},
      {"gui --preset nosuch", "unknown preset 'nosuch'"},
      {"gui a.h5 b.h5", "one state file at most"},
  };
  for (const auto& c : usage) {
    // No display for gui: its arguments are refused before one is needed.
    const Result r = run(c.args, false, "env -u DISPLAY ");
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.args << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(d / "o")) << "a refused command line writes nothing";
  const struct {
    std::string args, expect;
  } failure[] = {
      {"run " + (d / "missing.json") + " --out " + (d / "o"), "missing.json"},
      {"run --from " + (d / "missing.h5") + " --out " + (d / "o"), "missing.h5"},
      {"analyze " + (d / "missing.csv") + " --kn 1 --out " + (d / "o"), "missing.csv"},
      {"gui " + (d / "missing.h5"), ELASTON_GUI_BUILD ? "no state file" : "this build has no window"},
  };
  for (const auto& c : failure) {
    const Result r = run(c.args, false, "DISPLAY=:4242 ");
    EXPECT_EQ(r.status, 1) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.args << "\n" << r.output;
  }
  // The window with no display is a failure, not a usage error.
  EXPECT_EQ(run("gui", false, "env -u DISPLAY ").status, 1);
}

// `--opt=value` is read as `--opt value`, for every option that takes a value: the same study either way.
TEST(Cli, OptionsTakeTheirValueJoinedWithEquals) {
  TempDir d("equals");
  const std::string sets =
      "set sample.lx=5 --set sample.ly=5 --set sample.lz=5 --set sweep.pressures=[50] --set sweep.samples=1 "
      "--set outputs.bootstrapReplicas=0 --set outputs.figures=false --set outputs.image3d=false";
  std::string joined = sets;
  for (std::size_t at = joined.find("set "); at != std::string::npos; at = joined.find("set ", at + 1))
    joined[at + 3] = '=';
  Result r = run("run --preset paper --" + sets + " --jobs 1 --shard 1/1 --quiet --out " + (d / "spaced"));
  ASSERT_EQ(r.status, 0) << r.output;
  r = run("run --preset=paper --" + joined + " --jobs=1 --shard=1/1 -q --out=" + (d / "joined"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(withoutColumn(readFile(d / "spaced/summary.csv"), "wall_seconds"),
            withoutColumn(readFile(d / "joined/summary.csv"), "wall_seconds"));
  EXPECT_EQ(readFile(d / "spaced/experiment.json"), readFile(d / "joined/experiment.json"));
  r = run("run --from=" + (d / "spaced/samples/p00_s00/state.h5") +
          " --set=tolerances.unbalancedForce=1e-5 --quiet --out=" + (d / "from"));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string el = d / "spaced/samples/p00_s00/elastons.csv";
  r = run("analyze " + el + " --kn 1e4 --bootstrap 0 --out " + (d / "a1"));
  ASSERT_EQ(r.status, 0) << r.output;
  r = run("analyze " + el + " --kn=1e4 --bootstrap=0 --include-walls --out=" + (d / "a2"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(readFile(d / "a1/fits.csv"), readFile(d / "a2/fits.csv")) << "--include-walls was read";
  r = run("analyze " + el + " --kn=1e4 --bootstrap=0 --out=" + (d / "a3"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(readFile(d / "a1/fits.csv"), readFile(d / "a3/fits.csv"));
  // The joined values reach the same checks.
  for (const char* bad : {"--samples=0", "--pressure=-1", "--jobs=0"}) {
    r = run(std::string("speed-study --preset quick ") + bad + " --out " + (d / "s"));
    EXPECT_EQ(r.status, 2) << bad << "\n" << r.output;
    std::string named = bad;
    named[named.find('=')] = ' ';
    EXPECT_NE(r.output.find(named), std::string::npos) << r.output;
  }
  r = run("speed-study --preset=quick --out=" + (d / "s") + " --bogus=1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("unknown option '--bogus=1'"), std::string::npos) << r.output;
}

// A contacts file is refused at its first bad cell, named by the file's line (comments and the header
// counted, as an editor numbers them) and the column: a negative or non-finite overlap, force or energy,
// and an energy that disagrees with 1/2 Kn overlap^2 by more than the stated relative tolerance 1e-3.

TEST(Cli, NumbersOnTheCommandLineIgnoreTheLocale) {
  FILE* p = ::popen("locale -a 2>/dev/null", "r");
  ASSERT_TRUE(p);
  std::string list;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) list.append(buf, n);
  ::pclose(p);
  ASSERT_TRUE(list.find("de_DE.utf8") != std::string::npos || list.find("de_DE.UTF-8") != std::string::npos)
      << "no de_DE.UTF-8 locale (locale-gen de_DE.UTF-8; scripts/install-deps.sh does it):\n"
      << list;
  TempDir d("locale");
  const std::string de = "LC_ALL=de_DE.UTF-8 ";
  std::string contacts = "overlap\n";
  for (int i = 1; i <= 12; ++i) contacts += elaston::text::exact(0.001 * i) + "\n";
  writeFileAtomic(d / "ov.csv", contacts);
  Result r = run("analyze " + (d / "ov.csv") + " --kn 2.5e4 --bootstrap 0 --out " + (d / "a"), false, de);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(readFile(d / "a/analysis.json").find("\"kn\": 25000,"), std::string::npos);
  r = run("run --preset paper" + kSmallStudy + " --set sweep.samples=1 --set material.kn=2.5e4 --out " +
              (d / "s"),
          false, de);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(readFile(d / "s/experiment.json").find("\"kn\": 25000"), std::string::npos)
      << readFile(d / "s/experiment.json");
  // A decimal comma is not a number here, in any locale.
  r = run("analyze " + (d / "ov.csv") + " --kn 2,5e4 --out " + (d / "b"), false, de);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--kn 2,5e4 is not a number"), std::string::npos) << r.output;
}

namespace {
// A study of 12 samples run one at a time: after the first sample is written, 11 remain, ~0.3 s each
// (~3 s in all on one core of CI's), so the signal sent then always finds the sweep running; the test
// fails, not passes, if it does not (exit 0, no samples left).
const std::string kInterruptible =
    "run --preset paper --set sample.lx=8 --set sample.ly=8 --set sample.lz=8 "
    "--set sweep.pressures=[20,40] --set sweep.samples=6 --set outputs.bootstrapReplicas=0 "
    "--set outputs.figures=false --set outputs.image3d=false --jobs 1 --out ";
constexpr std::size_t kInterruptibleSamples = 12;

std::size_t completeSamples(const std::string& dir) {
  std::size_t n = 0;
  std::error_code ec;
  for (auto& s : fs::directory_iterator(dir + "/samples", ec)) n += fs::exists(s.path() / "result.json");
  return n;
}

// Starts the interruptible study in `dir`, sends `sig` once its first sample is complete, and checks what
// the interrupt leaves: exit 128 + sig, some samples complete and some not, no half-written file and no
// summary; then the same command resumes, reading back the complete samples.
void interruptAndResume(int sig, int expectedStatus, const std::string& dir) {
  const std::string args = kInterruptible + dir;
  const std::string log = dir + ".log";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c",
            ("exec " + std::string(ELASTON_BIN) + " " + args + " >" + log + " 2>&1").c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto t0 = std::chrono::steady_clock::now();
  int st = 0;
  bool exited = false;
  while (completeSamples(dir) == 0 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(300)) {
    if (::waitpid(pid, &st, WNOHANG) == pid) {
      exited = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_FALSE(exited) << "the study ended before its first sample was written:\n" << readFile(log);
  ASSERT_GE(completeSamples(dir), 1u) << "no sample complete after 300 s";
  ASSERT_EQ(::kill(pid, sig), 0);
  ASSERT_EQ(::waitpid(pid, &st, 0), pid);
  const std::string output = readFile(log);
  ASSERT_TRUE(WIFEXITED(st)) << "ended by signal " << WTERMSIG(st) << "\n" << output;
  EXPECT_EQ(WEXITSTATUS(st), expectedStatus) << output;
  const std::size_t complete = completeSamples(dir);
  EXPECT_GE(complete, 1u);
  EXPECT_LT(complete, kInterruptibleSamples) << "samples left to resume";
  EXPECT_NE(output.find("interrupted: " + std::to_string(complete) + " samples are complete in " + dir +
                        "; run the same command again to resume"),
            std::string::npos)
      << output;
  for (auto& s : fs::directory_iterator(dir + "/samples"))
    for (auto& f : fs::directory_iterator(s.path())) EXPECT_NE(f.path().extension(), ".tmp") << f.path();
  EXPECT_FALSE(fileExists(dir + "/summary.csv")) << "an interrupted sweep writes no summary";

  const Result r = run(args + " --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  // The finished samples are read back, not run again.
  EXPECT_NE(r.output.find(std::to_string(kInterruptibleSamples - complete) + " run now, " +
                          std::to_string(complete) + " read back"),
            std::string::npos)
      << r.output;
  const CsvTable summary = parseCsv(readFile(dir + "/summary.csv"), "summary.csv");
  EXPECT_EQ(summary.rows.size(), kInterruptibleSamples);
}
}  // namespace

TEST(Cli, CtrlCLeavesOnlyCompleteFilesExits130AndResumes) {
  TempDir d("sigint");
  interruptAndResume(SIGINT, 130, d / "study");
}

// What a cluster's scheduler sends at the end of a job's time (and before SIGKILL).
TEST(Cli, SigtermLeavesOnlyCompleteFilesExits143AndResumes) {
  TempDir d("sigterm");
  interruptAndResume(SIGTERM, 143, d / "study");
}

// Every command answers --help with its usage and exit 0, with no display (the window's included: its
// arguments are read before a display is looked for); the top-level usage lists the exit statuses.
