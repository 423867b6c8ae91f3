// One study, two front ends: the same experiment run by `elaston run` (the binary) and by the window's
// sweep (SweepRunner: pipeline::Study run and finished in its thread, the figures drawn in the GUI thread)
// writes the same files, byte for byte, the wall times aside. The window's side runs in this process on a
// QApplication with the offscreen platform (as the binary's figures are drawn), so no display is needed;
// the 3D image (VTK, a display's) is off on both sides.
#include <gtest/gtest.h>

#include <QApplication>
#include <QEventLoop>
#include <QTimer>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app_test_support.h"
#include "pipeline/experiment.h"
#include "pipeline/files.h"
#include "study_compare.h"
#include "window/sweep_runner.h"

using namespace elaston;
using elaston::testing::TempDir;

namespace {
// The quick preset cut small: 2 pressures x 1 sample of ~50 spheres.
const std::vector<std::string> kSettings = {"sweep.samples=1", "sweep.pressures=[10,40]",
                                            "sample.lx=4",     "sample.ly=4",
                                            "sample.lz=4",     "outputs.image3d=false"};

pipeline::Experiment windowExperiment() {
  pipeline::Experiment e = pipeline::preset("quick");
  for (const auto& s : kSettings) pipeline::applySetting(e, s);
  return e;
}

std::string commandLine(const std::string& out) {
  std::string args = "run --preset quick --jobs 1 --quiet --out " + out;
  for (const auto& s : kSettings) args += " --set '" + s + "'";
  return args;
}

// Runs the window's sweep into dir and waits for it (at most 5 minutes).
std::shared_ptr<const window::SweepOutcome> runInWindow(const pipeline::Experiment& e,
                                                        const std::string& dir) {
  window::SweepRunner runner;
  QEventLoop loop;
  QObject::connect(&runner, &window::SweepRunner::finished, &loop, &QEventLoop::quit);
  QTimer::singleShot(300000, &loop, &QEventLoop::quit);
  EXPECT_TRUE(runner.start(e, dir, 1));
  loop.exec();
  EXPECT_FALSE(runner.running()) << "the window's sweep did not finish in 5 minutes";
  return runner.outcome();
}

// report.html without what depends on the clock: the time it was written, the seconds of simulation, and
// the samples table's last column (wall seconds per sample).
std::string reportWithoutTimes(const std::string& html) {
  std::istringstream in(html);
  std::string line, out;
  bool inTimes = false;
  const std::regex written("written [0-9T:Z-]+"), simulated("[0-9.e+-]+ s of simulation");
  const std::regex lastCell("<td>[^<]*</td></tr>$");
  while (std::getline(in, line)) {
    line = std::regex_replace(line, written, "written (time)");
    line = std::regex_replace(line, simulated, "(time) s of simulation");
    if (line.find("wall seconds per sample") != std::string::npos) inTimes = true;
    if (line.find("</table>") != std::string::npos) inTimes = false;
    if (inTimes) line = std::regex_replace(line, lastCell, "</tr>");
    out += line + "\n";
  }
  return out;
}
}  // namespace

TEST(StudyWindow, TheWindowsSweepWritesTheSameFilesAsElastonRun) {
  TempDir d("study_window");
  const elaston::testing::Result cli = elaston::testing::run(commandLine(d / "cli"));
  ASSERT_EQ(cli.status, 0) << cli.output;

  const auto out = runInWindow(windowExperiment(), d / "window");
  ASSERT_NE(out, nullptr);
  const window::SweepSummary s = window::SweepRunner::summarise(*out);
  ASSERT_TRUE(s.ok) << s.message.toStdString();
  EXPECT_TRUE(s.message.startsWith("Sweep finished: 2 samples")) << s.message.toStdString();

  // Every file: the same names; every text file (CSV, JSON, SVG) the same bytes.
  const std::size_t compared = elaston::testing::expectSameStudy(d / "cli", d / "window");
  EXPECT_GE(compared, 20u) << "experiment.json, summary.csv, fits.csv, 2 result.json, 2 elastons.csv, "
                              "histograms and SVG figures";
  EXPECT_TRUE(pipeline::fileExists(d / "window/figures/force_linlog.svg"));
  EXPECT_EQ(reportWithoutTimes(pipeline::readFile(d / "cli/report.html")),
            reportWithoutTimes(pipeline::readFile(d / "window/report.html")));
  // The comparison can fail: the window's sweep of another lattice seed is told apart.
  pipeline::Experiment other = windowExperiment();
  pipeline::applySetting(other, "sweep.seed=2");
  const auto otherOut = runInWindow(other, d / "other");
  ASSERT_NE(otherOut, nullptr);
  ASSERT_TRUE(window::SweepRunner::summarise(*otherOut).ok);
  const auto summary = [&](const std::string& rel) {
    return elaston::testing::withoutColumn(pipeline::readFile(d / (rel + "/summary.csv")), "wall_seconds");
  };
  EXPECT_NE(summary("cli"), summary("other"));
  EXPECT_NE(pipeline::readFile(d / "cli/fits.csv"), pipeline::readFile(d / "other/fits.csv"));
}

TEST(StudyWindow, ReportWithoutTimesLeavesEverythingButTheClock) {
  const std::string a =
      "<p>Program 0.1.0, written 2026-12-21T19:26:44Z. 2 samples; 5200 steps, 0.0232995 s of "
      "simulation.</p>\n"
      "<th>steps</th><th>wall seconds per sample</th></tr>\n<tr><td>10</td><td>3000</td><td>0.01</td></tr>\n"
      "</table>\n<tr><td>beta</td><td>60.5</td></tr>\n";
  std::string b = a;
  b.replace(b.find("19:26:44"), 8, "20:01:02");
  b.replace(b.find("0.0232995"), 9, "0.5");
  b.replace(b.find("0.01</td>"), 4, "0.73");
  EXPECT_EQ(reportWithoutTimes(a), reportWithoutTimes(b));
  std::string c = a;
  c.replace(c.find("3000"), 4, "3001");  // a step count is not a time
  EXPECT_NE(reportWithoutTimes(a), reportWithoutTimes(c));
  std::string f = a;
  f.replace(f.find("60.5"), 4, "60.6");  // a fit after the table is not either
  EXPECT_NE(reportWithoutTimes(a), reportWithoutTimes(f));
}

// The window closing while its study is being finished (its figures wait for the GUI thread): the
// runner's destructor tells the study's thread that no figure will be drawn and joins it, without a hang.
TEST(StudyWindow, ClosingWhileTheStudyIsFinishedEndsItsThread) {
  TempDir d("study_window_close");
  std::atomic<bool> destroyed{false};
  std::thread guard([&] {
    for (int i = 0; i < 1200 && !destroyed.load(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (!destroyed.load()) {
      std::fprintf(stderr, "the runner's destructor hung for 120 s\n");
      std::abort();
    }
  });
  auto runner = std::make_unique<window::SweepRunner>();
  QEventLoop loop;
  // The last sample done: the study's thread goes on to finish it, and asks for its first figure soon.
  QObject::connect(runner.get(), &window::SweepRunner::progressed, &loop,
                   [&](const pipeline::SweepProgress& p) {
                     if (p.total > 0 && p.done == p.total) loop.quit();
                   });
  QTimer::singleShot(300000, &loop, &QEventLoop::quit);
  ASSERT_TRUE(runner->start(windowExperiment(), d / "closing", 1));
  loop.exec();
  runner.reset();
  destroyed.store(true);
  guard.join();
  // Whatever was written is complete: the samples are, and a resumed sweep finishes the study.
  const auto out = runInWindow(windowExperiment(), d / "closing");
  ASSERT_NE(out, nullptr);
  const window::SweepSummary s = window::SweepRunner::summarise(*out);
  EXPECT_TRUE(s.ok) << s.message.toStdString();
  EXPECT_EQ(out->result.skipped, 2u);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // The binary draws its figures offscreen; so does this process, whatever display is there.
  setenv("QT_QPA_PLATFORM", "offscreen", 1);
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}
