// statistics.wallLayer: the statistics of the bulk leave out the sphere-sphere contacts near the walls,
// count them, and say so; a layer that would leave no bulk is refused with its range.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numeric>

#include "app_test_support.h"
#include "pipeline/analysis.h"
#include "pipeline/files.h"
#include "pipeline/outputs.h"
#include "pipeline/sample_run.h"
#include "pipeline/sweep.h"
#include "pipeline/statefile/state_file.h"

using namespace elaston;
using namespace elaston::pipeline;
using elaston::testing::smallExperiment;
using elaston::testing::TempDir;

namespace {

// A sphere-sphere elaston of spheres a (at xa, radius R) and b along the unit normal n (from b to a).
Elaston contact(std::int64_t a, std::int64_t b, Vec3 n, double overlap, double energy) {
  Elaston c;
  c.a = a, c.b = b, c.normal = n, c.overlap = overlap, c.energy = energy, c.normalForce = 10 * energy;
  return c;
}

}  // namespace

// Proves, on contacts placed by hand in a 10 x 8 x 6 box: a contact is left out exactly when its contact
// point (R_a - overlap / 2 from a's centre, against the normal) is nearer than the layer to any of the six
// faces, whichever axis that is; wall contacts are never in the statistics; layer 0 gives what
// contactStatistics gives; the count returned is the number left out.
TEST(WallLayer, BulkStatisticsLeaveOutTheContactsWithinTheLayer) {
  Snapshot s;
  s.observables.box.lo = {0, 0, 0};
  s.observables.box.hi = {10, 8, 6};
  // Sphere 0 deep inside; 1 with its contact point 0.99 from x = 10; 2 with its contact point 1.11 from
  // y = 0; 3 with its contact point 0.95 from z = 6; 4, of another radius, 1.11 from z = 0.
  s.positions = {{5, 4, 3}, {8.52, 4, 3}, {5, 1.6, 3}, {5, 4, 4.56}, {5, 4, 1.8}};
  s.radii = {0.5, 0.5, 0.5, 0.5, 0.7};
  const double d = 0.02;  // every overlap: the point is R_a - 0.01 from sphere a, against the normal
  s.elastons = {
      contact(0, 7, {1, 0, 0}, d, 1.0),    // point (4.51, 4, 3): 3 from z = 0 and z = 6
      contact(1, 8, {-1, 0, 0}, d, 2.0),   // point (9.01, 4, 3): 0.99 from x = 10
      contact(2, 9, {0, 1, 0}, d, 3.0),    // point (5, 1.11, 3): 1.11 from y = 0
      contact(3, 9, {0, 0, -1}, d, 4.0),   // point (5, 4, 5.05): 0.95 from z = 6
      contact(4, 9, {0, 0, 1}, d, 5.0),    // point (5, 4, 1.11): 1.11 from z = 0
      contact(1, -2, {-1, 0, 0}, d, 6.0),  // a wall contact: never in the statistics
  };
  const std::vector<double> expected = {3.0, 0.99, 1.11, 0.95, 1.11, 0.0};
  for (std::size_t k = 0; k < expected.size(); ++k)
    EXPECT_NEAR(wallDistance(s, s.elastons[k]), expected[k], 1e-12) << "contact " << k;
  std::vector<double> e, f;
  EXPECT_EQ(bulkContactStatistics(s, 1.0, e, f), 2);
  EXPECT_EQ(e, (std::vector<double>{1.0, 3.0, 5.0}));
  EXPECT_EQ(f, (std::vector<double>{10.0, 30.0, 50.0}));
  EXPECT_EQ(bulkContactStatistics(s, 1.2, e, f), 4) << "only the deep contact is 1.2 or more from a wall";
  EXPECT_EQ(e, (std::vector<double>{1.0}));
  EXPECT_EQ(bulkContactStatistics(s, 0.0, e, f), 0);
  std::vector<double> e0, f0;
  contactStatistics(s.elastons, e0, f0);
  EXPECT_EQ(e, e0);
  EXPECT_EQ(f, f0);
  EXPECT_EQ(e.size(), 5u);
}

// Proves, on relaxed samples: each record's statistics are its sphere-sphere contacts less those within
// the layer, checked against the contact points taken another way (the middle of the branch vector,
// which for equal spheres is the contact point); the summary counts them per sample, the pooled fits
// take the rest, and the report says how many were left out. A result.json from before the key reads
// as "none left out".
TEST(WallLayer, ASweepsStatisticsTakeTheBulkAndSaySo) {
  Experiment e = smallExperiment();  // L = 5: a layer of 1 diameter holds most contacts
  e.sweep.pressures = {100.0};
  e.statistics.wallLayer = 1.0;
  const SampleTask task = planSweep(e)[0];
  SampleSession session(e, task);
  ASSERT_EQ(session.relax().status, RunStatus::Converged);
  const SampleRecord r = session.record();
  const auto snap = session.simulation().snapshot();
  const Box& box = snap->observables.box;
  std::vector<double> kept;
  std::int64_t left = 0, sphereContacts = 0;
  for (const Elaston& c : snap->elastons) {
    if (c.a < 0 || c.b < 0) continue;
    ++sphereContacts;
    const Vec3 mid = snap->positions[static_cast<std::size_t>(c.a)] - c.branch * 0.5;
    double depth = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) depth = std::min({depth, mid[k] - box.lo[k], box.hi[k] - mid[k]});
    if (depth < 1.0)
      ++left;
    else
      kept.push_back(c.energy);
  }
  EXPECT_EQ(sphereContacts, r.contacts);
  EXPECT_EQ(r.wallLayerContacts, left);
  EXPECT_GT(left, 0);
  EXPECT_GT(kept.size(), 10u);
  EXPECT_EQ(r.energies, kept);

  TempDir d("wall_layer");
  SweepOptions o;
  o.jobs = 2;
  const SweepResult sweep = runSweep(e, d.path, o);
  const StudyAnalysis a = analyseStudy(e, sweep.records, sweep.extras);
  writeStudyOutputs(e, d.path, sweep, a, nullptr);
  // elastons.csv gives each contact's distance to the nearest wall: the layer's count follows from it.
  for (const SampleRecord& rec : sweep.records) {
    const CsvTable el = parseCsv(readFile(d / ("samples/" + rec.task.id + "/elastons.csv")), "elastons.csv");
    const int cId2 = el.column("id2"), cDist = el.column("wall_distance");
    ASSERT_GE(cDist, 0);
    std::int64_t near = 0;
    for (auto& row : el.rows) {
      const double dist = std::stod(row[static_cast<std::size_t>(cDist)]);
      if (std::stoll(row[static_cast<std::size_t>(cId2)]) < 0) {
        EXPECT_EQ(dist, 0.0) << "a wall contact is on its wall";
      } else {
        near += dist < 1.0;
      }
    }
    EXPECT_EQ(near, rec.wallLayerContacts) << rec.task.id;
  }
  const CsvTable t = parseCsv(readFile(d / "summary.csv"), "summary.csv");
  const int cLayer = t.column("wall_layer_contacts"), cContacts = t.column("contacts");
  ASSERT_GE(cLayer, 0);
  std::int64_t keptAll = 0, leftAll = 0;
  for (const SampleRecord& rec : sweep.records) {
    keptAll += std::count_if(rec.energies.begin(), rec.energies.end(), [](double x) { return x > 0; });
    leftAll += rec.wallLayerContacts;
    EXPECT_EQ(rec.wallLayerContacts + static_cast<std::int64_t>(rec.energies.size()), rec.contacts);
  }
  ASSERT_EQ(t.rows.size(), sweep.records.size());
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_EQ(std::stoll(t.rows[i][static_cast<std::size_t>(cLayer)]), sweep.records[i].wallLayerContacts);
    EXPECT_EQ(std::stoll(t.rows[i][static_cast<std::size_t>(cContacts)]), sweep.records[i].contacts);
  }
  const auto same = std::find_if(sweep.records.begin(), sweep.records.end(),
                                 [&](const SampleRecord& x) { return x.task.id == task.id; });
  ASSERT_NE(same, sweep.records.end());
  EXPECT_EQ(same->energies, r.energies) << "the sweep's sample is the session's";
  const CsvTable fits = parseCsv(readFile(d / "fits.csv"), "fits.csv");
  bool sawMl = false;
  for (auto& row : fits.rows)
    if (row[static_cast<std::size_t>(fits.column("model"))] == "BoseEinstein" &&
        row[static_cast<std::size_t>(fits.column("method"))] == "ml" &&
        row[static_cast<std::size_t>(fits.column("variable"))] == "energy") {
      EXPECT_EQ(std::stoll(row[static_cast<std::size_t>(fits.column("n"))]), keptAll);
      sawMl = true;
    }
  EXPECT_TRUE(sawMl);
  // The figures of the distributions say that they draw the bulk.
  int bulkTitles = 0;
  for (const NamedFigure& f : studyFigures(e, a))
    bulkTitles += f.spec.title.find("bulk") != std::string::npos;
  EXPECT_EQ(bulkTitles, 6) << "five distributions at the top pressure and the three pressures' energies";
  const std::string report = readFile(d / "report.html");
  EXPECT_NE(report.find("Statistics of the bulk"), std::string::npos);
  EXPECT_NE(
      report.find(std::to_string(leftAll) + " of the " +
                  std::to_string(leftAll + static_cast<std::int64_t>(std::accumulate(
                                               sweep.records.begin(), sweep.records.end(), std::size_t{0},
                                               [](std::size_t n, const SampleRecord& x) {
                                                 return n + x.energies.size();
                                               })))),
      std::string::npos);

  // A result.json written before the key: nothing was left out then.
  std::string old = sampleRecordJson(r);
  const auto at = old.find("\"wall_layer_contacts\"");
  ASSERT_NE(at, std::string::npos);
  old.erase(at, old.find(',', at) - at + 1);
  std::ofstream(d / "old.json") << old;
  EXPECT_EQ(readSampleRecord(d / "old.json").wallLayerContacts, 0);

  // Without a layer the report has no such paragraph and the column is 0.
  Experiment all = e;
  all.statistics.wallLayer = 0;
  TempDir d0("wall_layer0");
  const SweepResult s0 = runSweep(all, d0.path, o);
  const StudyAnalysis a0 = analyseStudy(all, s0.records, s0.extras);
  writeStudyOutputs(all, d0.path, s0, a0, nullptr);
  for (const NamedFigure& f : studyFigures(all, a0)) EXPECT_EQ(f.spec.title.find("bulk"), std::string::npos);
  EXPECT_EQ(readFile(d0 / "report.html").find("Statistics of the bulk"), std::string::npos);
  for (const SampleRecord& rec : s0.records) {
    EXPECT_EQ(rec.wallLayerContacts, 0);
    EXPECT_EQ(static_cast<std::int64_t>(rec.energies.size()), rec.contacts);
  }
}

// Proves: a layer that leaves no bulk (half the smallest side or more), a negative one and NaN are
// refused with the key, the value and the accepted range; the key reads from and writes to JSON.
TEST(WallLayer, ALayerOutsideItsRangeIsRefused) {
  Experiment e = smallExperiment();
  e.sample.lz = 4;
  auto message = [&](double layer) -> std::string {
    Experiment x = e;
    x.statistics.wallLayer = layer;
    try {
      x.validate();
    } catch (const PipelineError& err) {
      return err.what();
    }
    return "";
  };
  EXPECT_EQ(message(1.99), "");
  EXPECT_EQ(message(2),
            "key 'statistics.wallLayer' = 2 is out of range: accepted [0, 2) diameters (less than half the "
            "smallest side of this 5 x 5 x 4 box)");
  EXPECT_NE(message(-0.5).find("'statistics.wallLayer' = -0.5 is out of range"), std::string::npos);
  EXPECT_NE(message(std::nan("")).find("'statistics.wallLayer' = nan"), std::string::npos);
  Experiment parsed = parseExperiment(R"({"statistics": {"wallLayer": 1.5}})", e, "test.json");
  EXPECT_EQ(parsed.statistics.wallLayer, 1.5);
  EXPECT_NE(toJson(parsed).find("wallLayer"), std::string::npos);
}
