// Sweeps: parallel runs give the same results as serial ones, an interrupted sweep resumes to the same
// results, a saved sample continues bit for bit, and files are never half-written.
#include <gtest/gtest.h>
#include <sched.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <thread>
#include <utility>

#include "app_test_support.h"
#include "pipeline/parallel/thread_pool.h"
#include "pipeline/analysis.h"
#include "pipeline/files.h"
#include "pipeline/outputs.h"
#include "pipeline/sweep.h"
#include "pipeline/statefile/state_file.h"

using namespace elaston;
using namespace elaston::pipeline;
using elaston::testing::smallExperiment;
using elaston::testing::TempDir;

namespace {
/// summary.csv without the timing column.
std::string summaryWithoutTiming(const std::string& dir) {
  return elaston::testing::withoutColumn(readFile(dir + "/summary.csv"), "wall_seconds");
}

void finish(const Experiment& e, const std::string& dir, const SweepResult& r) {
  const StudyAnalysis a = analyseStudy(e, r.records, r.extras);
  writeStudyOutputs(e, dir, r, a, nullptr);
}
}  // namespace

// The extras (force-law tables, bootstraps) of a pressure are computed by the worker that finishes its
// last sample, while the other goes on relaxing: the same numbers as computing them all at the end.
TEST(Sweep, ExtrasComputedAsPressuresFinishEqualThoseComputedAfter) {
  Experiment e = smallExperiment();
  e.outputs.bootstrapReplicas = 5;
  TempDir d1("extras_during"), d2("extras_after");
  SweepOptions during, after;
  during.jobs = after.jobs = 2;
  after.extrasAsPressuresFinish = false;
  const SweepResult r1 = runSweep(e, d1.path, during);
  const SweepResult r2 = runSweep(e, d2.path, after);
  EXPECT_EQ(r1.extras.size(), 2u) << "one per pressure, computed during the sweep";
  EXPECT_TRUE(r2.extras.empty());
  for (const PressureExtras& x : r1.extras) {
    EXPECT_EQ(x.sampleIds.size(), 2u);
    EXPECT_TRUE(x.bootstrapBe.ok) << x.bootstrapBe.message;
    EXPECT_EQ(x.bootstrapBe.replicas + x.bootstrapBe.failedReplicas, 5u);
  }
  const StudyAnalysis a1 = analyseStudy(e, r1.records, r1.extras);
  const StudyAnalysis a2 = analyseStudy(e, r2.records);
  ASSERT_EQ(a1.extras.size(), a2.extras.size());
  for (std::size_t i = 0; i < a1.extras.size(); ++i) {
    EXPECT_EQ(a1.extras[i].sampleIds, a2.extras[i].sampleIds);
    EXPECT_EQ(a1.extras[i].bootstrapBe.ksReplicas, a2.extras[i].bootstrapBe.ksReplicas);
    EXPECT_EQ(a1.extras[i].bootstrapMb.pValue, a2.extras[i].bootstrapMb.pValue);
    EXPECT_EQ(a1.extras[i].forceLaws.bestByAicc, a2.extras[i].forceLaws.bestByAicc);
  }
  writeStudyOutputs(e, d1.path, r1, a1, nullptr);
  writeStudyOutputs(e, d2.path, r2, a2, nullptr);
  EXPECT_EQ(readFile(d1 / "fits.csv"), readFile(d2 / "fits.csv"));
  // Extras of another set of samples (here: one sample fewer) are not used: recomputed for the set.
  std::vector<SampleRecord> fewer(r1.records.begin() + 1, r1.records.end());
  const StudyAnalysis a3 = analyseStudy(e, fewer, r1.extras);
  ASSERT_FALSE(a3.extras.empty());
  EXPECT_EQ(a3.extras[0].sampleIds.size(), 1u);
  EXPECT_EQ(a3.extras[0].energies.size(), fewer[0].energies.size());
}

TEST(Sweep, OneAndTwoJobsGiveIdenticalSummaries) {
  const Experiment e = smallExperiment();
  TempDir d1("jobs1"), d2("jobs2");
  SweepOptions o1, o2;
  o1.jobs = 1;
  o2.jobs = 2;
  const SweepResult r1 = runSweep(e, d1.path, o1);
  const SweepResult r2 = runSweep(e, d2.path, o2);
  ASSERT_EQ(r1.records.size(), 4u);
  ASSERT_EQ(r2.records.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_TRUE(r1.records[i].converged) << r1.records[i].task.id << " " << r1.records[i].message;
    EXPECT_EQ(r1.records[i].stateHash, r2.records[i].stateHash) << r1.records[i].task.id;
  }
  finish(e, d1.path, r1);
  finish(e, d2.path, r2);
  EXPECT_EQ(summaryWithoutTiming(d1.path), summaryWithoutTiming(d2.path));
  EXPECT_EQ(readFile(d1 / "fits.csv"), readFile(d2 / "fits.csv"));
}

// Cores that no sample takes run each sample's lanes on threads of their own. The plan gives a sample
// min(lanes, cores / jobs) threads; the pool is installed (each record says how many threads ran it),
// and the results are those of the same lanes on one thread, to the bit.
TEST(Sweep, IdleCoresRunEachSamplesLanesWithTheSameResults) {
  EXPECT_EQ(threadsPerSample(1, 1, 2), 1);  // one lane: no work to share
  EXPECT_EQ(threadsPerSample(2, 1, 2), 2);
  EXPECT_EQ(threadsPerSample(2, 2, 2), 1);  // every core has a sample
  EXPECT_EQ(threadsPerSample(4, 1, 2), 2);  // no more threads than cores
  EXPECT_EQ(threadsPerSample(2, 1, 8), 2);  // ... nor than lanes
  EXPECT_EQ(threadsPerSample(8, 3, 8), 2);  // 8 cores / 3 samples: 2 threads each, 2 cores left
  EXPECT_EQ(threadsPerSample(0, 1, 2), 1);
  EXPECT_EQ(threadsPerSample(2, 0, 2), 1);

  Experiment e = smallExperiment();
  e.config.integration.lanes = 2;
  TempDir d1("lanes_serial"), d2("lanes_threads");
  SweepOptions serial, threaded;
  serial.jobs = threaded.jobs = 1;
  serial.cores = 1;
  threaded.cores = 2;
  const SweepResult r1 = runSweep(e, d1.path, serial);
  const SweepResult r2 = runSweep(e, d2.path, threaded);
  EXPECT_EQ(r1.jobs, 1);
  EXPECT_EQ(r1.threadsPerSample, 1);
  EXPECT_EQ(r2.threadsPerSample, 2);
  ASSERT_EQ(r1.records.size(), 4u);
  ASSERT_EQ(r2.records.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_TRUE(r2.records[i].converged) << r2.records[i].task.id << " " << r2.records[i].message;
    EXPECT_EQ(r1.records[i].threads, 1);
    EXPECT_EQ(r2.records[i].threads, 2) << "the pool was not installed";
    EXPECT_EQ(r1.records[i].stateHash, r2.records[i].stateHash) << r1.records[i].task.id;
    EXPECT_EQ(r1.records[i].energies, r2.records[i].energies);
  }
  const std::string id = r2.records[0].task.id;
  EXPECT_EQ(readSampleRecord(d2 / ("samples/" + id + "/result.json")).threads, 2);
  // A result.json written before threads were recorded comes from a sample that ran on one thread.
  std::string old = readFile(d2 / ("samples/" + id + "/result.json"));
  const auto at = old.find("\"threads\"");
  ASSERT_NE(at, std::string::npos);
  old.erase(at, old.find(',', at) - at + 1);  // compact JSON: the key, its value and the comma
  std::ofstream(d2 / "old.json") << old;
  EXPECT_EQ(readSampleRecord(d2 / "old.json").threads, 1);
  finish(e, d2.path, r2);
  const CsvTable t = parseCsv(readFile(d2 / "summary.csv"), "summary.csv");
  const int c = t.column("threads");
  ASSERT_GE(c, 0);
  for (auto& row : t.rows) EXPECT_EQ(row[static_cast<std::size_t>(c)], "2");
  EXPECT_NE(readFile(d2 / "report.html").find("(each sample's lanes on up to 2 threads)"), std::string::npos);

  // Every core has a sample: no pool, one thread each, as before.
  TempDir d3("lanes_busy");
  SweepOptions busy;
  busy.jobs = 2;
  busy.cores = 2;
  const SweepResult r3 = runSweep(e, d3.path, busy);
  EXPECT_EQ(r3.threadsPerSample, 1);
  for (std::size_t i = 0; i < r3.records.size(); ++i) {
    EXPECT_EQ(r3.records[i].threads, 1);
    EXPECT_EQ(r3.records[i].stateHash, r1.records[i].stateHash);
  }
}

// "The number of cores" is the CPUs this process may run on (taskset, a cluster job's allocation), not
// the machine's: on one allowed CPU a sweep runs one sample at a time, and a 2-lane sample on one thread.
TEST(Sweep, TheCoresAreThoseOfTheAffinityMask) {
  cpu_set_t saved;
  ASSERT_EQ(::sched_getaffinity(0, sizeof saved, &saved), 0);
  EXPECT_EQ(availableCores(), CPU_COUNT(&saved));
  cpu_set_t one;
  CPU_ZERO(&one);
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &saved)) {
      CPU_SET(c, &one);
      break;
    }
  ASSERT_EQ(::sched_setaffinity(0, sizeof one, &one), 0);
  const int cores = availableCores();
  Experiment e = smallExperiment();
  e.config.integration.lanes = 2;
  TempDir d("affinity");
  const SweepResult r = runSweep(e, d.path, {});
  ASSERT_EQ(::sched_setaffinity(0, sizeof saved, &saved), 0);
  EXPECT_EQ(cores, 1);
  EXPECT_EQ(r.jobs, 1);
  EXPECT_EQ(r.threadsPerSample, 1);
  EXPECT_EQ(availableCores(), CPU_COUNT(&saved));
}

// Shards of one sweep into one DIR: each runs the tasks i with i % N == I - 1 and reads the others'
// samples back; the results are those of one run, and a shard done first leaves the summary alone.
TEST(Sweep, ShardsRunTheirOwnTasksAndTogetherGiveTheWholeSweep) {
  const Experiment e = smallExperiment();
  TempDir whole("shard_whole"), split("shard_split");
  const SweepResult all = runSweep(e, whole.path, {});
  SweepOptions first, second;
  first.shardCount = second.shardCount = 2;
  first.shardIndex = 0;
  second.shardIndex = 1;
  const SweepResult r1 = runSweep(e, split.path, first);
  EXPECT_EQ(r1.ran, 2u);
  EXPECT_EQ(r1.missing, 2u);
  ASSERT_EQ(r1.records.size(), 2u);
  EXPECT_EQ(r1.records[0].task.id, "p00_s00");  // tasks 0 and 2 of p00_s00, p00_s01, p01_s00, p01_s01
  EXPECT_EQ(r1.records[1].task.id, "p01_s00");
  EXPECT_TRUE(r1.extras.empty()) << "no pressure is whole yet";
  EXPECT_FALSE(fileExists(split / "samples/p00_s01/result.json"));
  const SweepResult r2 = runSweep(e, split.path, second);
  EXPECT_EQ(r2.ran, 2u);
  EXPECT_EQ(r2.skipped, 2u);
  EXPECT_EQ(r2.missing, 0u);
  EXPECT_EQ(r2.extras.size(), 2u) << "each pressure was whole when this shard's sample of it finished";
  ASSERT_EQ(r2.records.size(), all.records.size());
  for (std::size_t i = 0; i < all.records.size(); ++i) {
    EXPECT_EQ(r2.records[i].task.id, all.records[i].task.id);
    EXPECT_EQ(r2.records[i].stateHash, all.records[i].stateHash) << all.records[i].task.id;
  }
  finish(e, whole.path, all);
  finish(e, split.path, r2);
  EXPECT_EQ(summaryWithoutTiming(split.path), summaryWithoutTiming(whole.path));
  EXPECT_EQ(readFile(split / "fits.csv"), readFile(whole / "fits.csv"));
  // Running a shard again runs nothing: its samples are there.
  EXPECT_EQ(runSweep(e, split.path, first).ran, 0u);

  for (auto [index, count] :
       {std::pair{2, 2}, std::pair{-1, 2}, std::pair{0, 0}, std::pair{0, kMaxShards + 1}}) {
    SweepOptions bad;
    bad.shardIndex = index;
    bad.shardCount = count;
    TempDir d("shard_bad");
    try {
      runSweep(e, d.path, bad);
      ADD_FAILURE() << index << "/" << count << " accepted";
    } catch (const PipelineError& ex) {
      EXPECT_NE(
          std::string(ex.what()).find("is out of range: accepted I/N with integers 1 <= I <= N <= 10000"),
          std::string::npos)
          << ex.what();
    }
    EXPECT_FALSE(fileExists(d / "experiment.json"));
  }
}

TEST(Sweep, SameLatticeAtEveryPressure) {
  const auto tasks = planSweep(smallExperiment());
  ASSERT_EQ(tasks.size(), 4u);
  EXPECT_EQ(tasks[0].seed, tasks[2].seed);  // sample 0 at both pressures
  EXPECT_NE(tasks[0].seed, tasks[1].seed);
  EXPECT_EQ(tasks[3].id, "p01_s01");
}

TEST(Sweep, InterruptedSweepResumesToTheSameResults) {
  Experiment e = smallExperiment();
  e.sweep.samples = 3;
  TempDir full("full"), cut("cut");
  SweepOptions o;
  o.jobs = 2;
  const SweepResult ref = runSweep(e, full.path, o);
  finish(e, full.path, ref);

  std::atomic<bool> cancel{false};
  SweepOptions oc = o;
  oc.cancel = &cancel;
  oc.progress = [&](const SweepProgress& p) {
    if (p.done >= 2) cancel = true;
  };
  const SweepResult part = runSweep(e, cut.path, oc);
  EXPECT_TRUE(part.cancelled);
  EXPECT_LT(part.records.size(), 6u);
  EXPECT_GE(part.records.size(), 2u);
  // Only complete samples are on disk: every sample directory has its result.json, no temporaries.
  std::size_t complete = 0;
  for (auto& d : std::filesystem::directory_iterator(cut / "samples")) {
    if (std::filesystem::exists(d.path() / "result.json")) ++complete;
    for (auto& f : std::filesystem::directory_iterator(d.path()))
      EXPECT_NE(f.path().extension(), ".tmp") << f.path();
  }
  EXPECT_EQ(complete, part.records.size());
  EXPECT_FALSE(fileExists(cut / "summary.csv"));

  const SweepResult resumed = runSweep(e, cut.path, o);
  EXPECT_FALSE(resumed.cancelled);
  EXPECT_EQ(resumed.skipped, part.records.size());
  EXPECT_EQ(resumed.ran, 6u - part.records.size());
  finish(e, cut.path, resumed);
  EXPECT_EQ(summaryWithoutTiming(full.path), summaryWithoutTiming(cut.path));
  EXPECT_EQ(readFile(full / "fits.csv"), readFile(cut / "fits.csv"));
}

TEST(Sweep, ResultJsonKeepsTheExcessCoordinationAndItsAbsence) {
  // A frictional sample has no isostatic count (NaN); JSON has no NaN, so it is written as null and read
  // back as NaN, not as 0 (a rigid-looking "0" would be a claim). A result.json from before the field
  // existed reads as NaN too. A value reads back exactly.
  TempDir d("record");
  SampleRecord r;
  r.task.id = "p00_s00";
  r.task.pressure = 10;
  r.status = "converged";
  r.converged = true;
  r.energies = {1e-3, 2e-3};
  r.forces = {4.5, 6.3};
  auto roundTrip = [&](double excess) {
    r.excessCoordination = excess;
    const std::string path = d / "result.json";
    std::ofstream(path) << sampleRecordJson(r);
    return readSampleRecord(path).excessCoordination;
  };
  EXPECT_EQ(roundTrip(0.4593021), 0.4593021);
  EXPECT_NE(sampleRecordJson(r).find("\"excess_coordination\""), std::string::npos);
  EXPECT_TRUE(std::isnan(roundTrip(std::numeric_limits<double>::quiet_NaN())));
  std::string old = sampleRecordJson(r);
  const auto at = old.find("\"excess_coordination\"");
  ASSERT_NE(at, std::string::npos);
  old.erase(at, old.find(',', at) - at + 1);  // compact JSON: the key, its value and the comma
  ASSERT_EQ(old.find("excess_coordination"), std::string::npos);
  std::ofstream(d / "old.json") << old;
  EXPECT_TRUE(std::isnan(readSampleRecord(d / "old.json").excessCoordination));
}

TEST(Sweep, ADifferentExperimentInTheSameDirectoryIsRefused) {
  Experiment e = smallExperiment();
  e.sweep.pressures = {100.0};
  e.sweep.samples = 1;
  TempDir d("diff");
  runSweep(e, d.path);
  Experiment other = e;
  other.config.material.kn = 2e4;
  try {
    runSweep(other, d.path);
    FAIL() << "expected a refusal";
  } catch (const PipelineError& err) {
    EXPECT_NE(std::string(err.what()).find("material.kn"), std::string::npos) << err.what();
  }
  // Outputs may change between runs (e.g. turning the figures off).
  Experiment sameButQuiet = e;
  sameButQuiet.outputs.figures = false;
  EXPECT_NO_THROW(runSweep(sameButQuiet, d.path));
}

TEST(Sweep, SavedSampleContinuesBitForBit) {
  Experiment e = smallExperiment();
  e.config.tolerances.maxSteps = 1000;  // stops before equilibrium
  const SampleTask task = planSweep(e).at(0);
  TempDir d("cont");
  SampleSession first(e, task);
  EXPECT_EQ(first.relax().status, RunStatus::StepLimit);
  writeSample(e, d.path, first, first.record());

  Experiment longer = e;
  longer.config.tolerances.maxSteps = 2'000'000;
  SampleSession straight(longer, task);
  straight.relax();
  ASSERT_TRUE(straight.record().converged);

  LoadedState loaded = readStateFile(d / ("samples/" + task.id + "/state.h5"));
  EXPECT_EQ(loaded.meta.sampleId, task.id);
  EXPECT_EQ(parseExperiment(loaded.meta.experimentJson, Experiment{}, "").config.tolerances.maxSteps, 1000);
  loaded.state.config.tolerances = longer.config.tolerances;
  SampleSession resumed(longer, task, simulationFromState(loaded.state));
  resumed.relax();
  EXPECT_EQ(resumed.simulation().state().step, straight.simulation().state().step);
  EXPECT_EQ(resumed.simulation().stateHash(), straight.simulation().stateHash());
  EXPECT_EQ(resumed.record().energies, straight.record().energies);
}

// The lock the shards write the study's files under: a second holder waits until the first lets go.
TEST(Files, DirectoryLockExcludesASecondHolderUntilReleased) {
  TempDir d("lock");
  std::atomic<int> stage{0};
  std::thread other;
  {
    const DirectoryLock held(d.path);
    other = std::thread([&] {
      const DirectoryLock mine(d.path);  // a second open file description: flock excludes it
      stage.store(stage.load() == 1 ? 2 : -1);
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    EXPECT_EQ(stage.load(), 0) << "the second lock was taken while the first was held";
    stage.store(1);
  }
  other.join();
  EXPECT_EQ(stage.load(), 2);
  EXPECT_TRUE(fileExists(d / ".elaston.lock"));
  try {
    const DirectoryLock none(d / "no/such/dir");
    FAIL() << "expected an error";
  } catch (const PipelineError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create the lock file '" + (d / "no/such/dir/.elaston.lock")),
              std::string::npos)
        << e.what();
  }
}

TEST(Files, AtomicWriteLeavesTheOldFileOnFailure) {
  TempDir d("atomic");
  const std::string path = d / "summary.csv";
  writeFileAtomic(path, "old\n");
  EXPECT_EQ(readFile(path), "old\n");
  // A full disk: the temporary is a link to /dev/full, so every write fails with ENOSPC.
  ASSERT_EQ(::symlink("/dev/full", temporaryName(path).c_str()), 0);
  try {
    writeFileAtomic(path, std::string(1 << 16, 'x'));
    FAIL() << "expected an error";
  } catch (const PipelineError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No space"), std::string::npos) << e.what();
  }
  EXPECT_EQ(readFile(path), "old\n");
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(temporaryName(path))));
  // An unwritable place (a directory below a regular file).
  EXPECT_THROW(writeFileAtomic(path + "/below", "x"), PipelineError);
  EXPECT_THROW(makeDirectories(path + "/sub"), PipelineError);
  EXPECT_EQ(readFile(path), "old\n");
  // A directory where the temporary goes: the message names the temporary, not the file, as the culprit.
  std::filesystem::create_directories(temporaryName(path));
  try {
    writeFileAtomic(path, "new\n");
    FAIL() << "expected an error";
  } catch (const PipelineError& e) {
    EXPECT_NE(std::string(e.what()).find("its temporary '" + temporaryName(path) + "'"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(readFile(path), "old\n");
}

TEST(Files, CsvReadsQuotedCellsAndRejectsRaggedRows) {
  const CsvTable t = parseCsv("# comment\na,b\n1,\"x, \"\"y\"\"\"\n", "t.csv");
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0][1], "x, \"y\"");
  EXPECT_EQ(t.column("B"), 1);
  EXPECT_THROW(parseCsv("a,b\n1\n", "t.csv"), PipelineError);
  EXPECT_EQ(exact(0.1), "0.10000000000000001");
}
