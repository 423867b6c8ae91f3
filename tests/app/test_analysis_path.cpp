// One analysis path: the same contacts give the same fits through the window's live fits
// (window::computeLiveFits on the sample's snapshot), `elaston analyze` (pipeline::analyseContacts on the
// sample's elastons.csv) and one pressure of a study (pipeline::analyseStudy's pooled fits and extras),
// to the last bit; the wall layer leaves out the same contacts live, in the study and in `elaston analyze
// --wall-layer`.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "app_test_support.h"
#include "elaston/text/numbers.h"
#include "pipeline/analysis.h"
#include "pipeline/contacts.h"
#include "pipeline/files.h"
#include "pipeline/sample_run.h"
#include "pipeline/statefile/state_file.h"
#include "pipeline/sweep.h"
#if ELASTON_LIVE_PATH
#include "window/live_types.h"
#endif

using namespace elaston;
using namespace elaston::pipeline;
using elaston::testing::smallExperiment;
using elaston::testing::TempDir;

namespace {

// Equal, NaN equal to NaN (a fit that did not run on both sides).
bool same(double a, double b) {
  return a == b || (std::isnan(a) && std::isnan(b));
}
#define EXPECT_SAME(a, b) EXPECT_PRED2(same, a, b)

void expectSameHistogramFit(const stats::HistogramFit& a, const stats::HistogramFit& b, const char* what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(a.ok, b.ok);
  EXPECT_SAME(a.beta, b.beta);
  EXPECT_SAME(a.mu, b.mu);
  EXPECT_SAME(a.amplitude, b.amplitude);
  EXPECT_SAME(a.rSquared, b.rSquared);
  EXPECT_SAME(a.chi2, b.chi2);
}

void expectSameFits(const stats::SampleAnalysis& a, const stats::SampleAnalysis& b) {
  EXPECT_EQ(a.contacts, b.contacts);
  EXPECT_EQ(a.droppedZeroEnergies, b.droppedZeroEnergies);
  EXPECT_SAME(a.meanEnergy, b.meanEnergy);
  EXPECT_EQ(a.ok, b.ok);
  const auto &x = a.ml, &y = b.ml;
  EXPECT_SAME(x.boseEinstein.beta, y.boseEinstein.beta);
  EXPECT_SAME(x.boseEinstein.betaError, y.boseEinstein.betaError);
  EXPECT_SAME(x.boseEinstein.mu, y.boseEinstein.mu);
  EXPECT_SAME(x.boseEinstein.muError, y.boseEinstein.muError);
  EXPECT_SAME(x.boseEinstein.muLowerLimit95, y.boseEinstein.muLowerLimit95);
  EXPECT_SAME(x.maxwellBoltzmann.beta, y.maxwellBoltzmann.beta);
  EXPECT_SAME(x.gamma.shape, y.gamma.shape);
  EXPECT_SAME(x.gamma.rate, y.gamma.rate);
  EXPECT_EQ(x.bestByAicc, y.bestByAicc);
  expectSameHistogramFit(a.letterBe.forceFit, b.letterBe.forceFit, "letter BE force");
  expectSameHistogramFit(a.letterBe.energyFit, b.letterBe.energyFit, "letter BE energy");
  expectSameHistogramFit(a.letterMb.forceFit, b.letterMb.forceFit, "letter MB force");
  expectSameHistogramFit(a.letterBeUnweighted.forceFit, b.letterBeUnweighted.forceFit, "unweighted BE");
}

void expectSameForceLaws(const stats::ForceLawComparison& a, const stats::ForceLawComparison& b) {
  EXPECT_EQ(a.ok, b.ok);
  EXPECT_EQ(a.n, b.n);
  EXPECT_SAME(a.meanForce, b.meanForce);
  ASSERT_EQ(a.scores.size(), b.scores.size());
  for (std::size_t i = 0; i < a.scores.size(); ++i) {
    SCOPED_TRACE(a.scores[i].name);
    EXPECT_EQ(a.scores[i].ok, b.scores[i].ok);
    EXPECT_SAME(a.scores[i].logLikelihood, b.scores[i].logLikelihood);
    EXPECT_SAME(a.scores[i].aicc, b.scores[i].aicc);
  }
  EXPECT_EQ(a.bestByAicc, b.bestByAicc);
  EXPECT_EQ(a.tailFitted, b.tailFitted);
  EXPECT_SAME(a.tail.alpha, b.tail.alpha);
}

// A study of one sample per pressure, run in-process: each sample's session is kept, so the live path can
// fit the very snapshot the study's record was taken from.
struct SmallStudy {
  Experiment e;
  std::vector<std::unique_ptr<SampleSession>> sessions;
  std::vector<SampleRecord> records;
};

SmallStudy runStudy(double wallLayer, int bootstrap, const std::string& dir) {
  SmallStudy s;
  s.e = smallExperiment();
  s.e.sweep.samples = 1;
  s.e.statistics.wallLayer = wallLayer;
  s.e.outputs.bootstrapReplicas = bootstrap;
  s.e.outputs.image3d = false;
  s.e.outputs.network = false;
  s.e.outputs.state = false;
  for (const SampleTask& t : planSweep(s.e)) {
    auto session = std::make_unique<SampleSession>(s.e, t);
    session->relax();
    s.records.push_back(session->record());
    EXPECT_TRUE(s.records.back().converged) << t.id << ": " << s.records.back().message;
    writeSample(s.e, dir, *session, s.records.back());
    s.sessions.push_back(std::move(session));
  }
  return s;
}

}  // namespace

TEST(AnalysisPath, TheLiveFitsTheCommandLineAndAStudyPressureGiveTheSameFits) {
  TempDir dir("analysis_path");
  const int bootstrap = 20;
  const SmallStudy s = runStudy(0.0, bootstrap, dir.path);
  const StudyAnalysis study = analyseStudy(s.e, s.records);
  const std::size_t k = 1;  // the higher pressure, p01_s00
  ASSERT_EQ(study.ensemble.pressures.size(), 2u);
  ASSERT_EQ(study.ensemble.pressures[k].samples, 1u);
  const SampleRecord& r = s.records[k];
  ASSERT_EQ(r.task.id, "p01_s00");
  const stats::SampleAnalysis& studyFits = study.ensemble.pressures[k].pooled;
  ASSERT_TRUE(studyFits.ok) << studyFits.message;

  // `elaston analyze samples/p01_s00/elastons.csv --kn Kn --bootstrap 20`, with the study's bootstrap seed.
  ContactsOptions co;
  co.kn = s.e.config.material.kn;
  const std::string csv = dir / ("samples/" + r.task.id + "/elastons.csv");
  const Contacts contacts = readContacts(readFile(csv), csv, co);
  ContactAnalysisOptions o;
  o.relation = co.relation();
  o.bootstrapReplicas = bootstrap;
  o.seed = pressureSeed(s.e.sweep.seed, r.task.pressureIndex);
  const ContactAnalysis cli =
      analyseContacts(statisticsContacts(contacts.energies, contacts.forces, o.relation), o);
  {
    SCOPED_TRACE("elaston analyze against the study");
    expectSameFits(cli.fits, studyFits);
    expectSameForceLaws(cli.extras.forceLaws, study.extras[k].forceLaws);
    EXPECT_EQ(cli.extras.energies, study.extras[k].energies);
    EXPECT_EQ(cli.extras.forces, study.extras[k].forces);
    ASSERT_TRUE(study.extras[k].bootstrapBe.ok) << study.extras[k].bootstrapBe.message;
    EXPECT_SAME(cli.extras.bootstrapBe.pValue, study.extras[k].bootstrapBe.pValue);
    EXPECT_SAME(cli.extras.bootstrapMb.pValue, study.extras[k].bootstrapMb.pValue);
  }

#if ELASTON_LIVE_PATH
  // The window's live fits of the same sample (the worker's frame: the run's relation, the wall layer).
  window::LiveFrame frame;
  frame.snapshot = s.sessions[k]->simulation().snapshot();
  frame.relation = experimentRelation(s.e);
  frame.wallLayer = 0;
  const window::LiveFits live = window::computeLiveFits(frame);
  ASSERT_TRUE(live.ok) << live.message;
  {
    SCOPED_TRACE("live fits against the study");
    EXPECT_EQ(live.contacts, studyFits.contacts);
    expectSameFits(live.analysis.fits, studyFits);
    expectSameForceLaws(live.forceLaws, study.extras[k].forceLaws);
    EXPECT_SAME(live.energyModels.boseEinstein.beta, studyFits.ml.boseEinstein.beta);
    expectSameHistogramFit(live.forceBeHist, studyFits.letterBe.forceFit, "live force histogram BE");
    EXPECT_FALSE(live.analysis.extras.bootstrapBe.ok) << "the live fits run no bootstrap";
    ASSERT_TRUE(live.energyLinear && live.forceLinear);
    EXPECT_EQ(live.energyLinear->total(), studyFits.contacts);
  }
#endif
}

// With statistics.wallLayer the study leaves out the contacts near the walls; the live fits of the same
// snapshot leave out the same ones (the frame carries the experiment's layer), and so does `elaston
// analyze --wall-layer` on the sample's elastons.csv (its wall_distance column).
TEST(AnalysisPath, TheWallLayerLeavesOutTheSameContactsLiveAsInTheStudy) {
  TempDir dir("analysis_path_layer");
  const SmallStudy s = runStudy(0.5, 0, dir.path);
  const StudyAnalysis study = analyseStudy(s.e, s.records);
  const std::size_t k = 1;
  const SampleRecord& r = s.records[k];
  ASSERT_GT(r.wallLayerContacts, 0) << "the layer left out nothing: the test would prove nothing";
  const stats::SampleAnalysis& studyFits = study.ensemble.pressures[k].pooled;
  // The snapshot's contacts as the pipeline takes them for this experiment.
  const StatisticsContacts c =
      snapshotContacts(*s.sessions[k]->simulation().snapshot(),
                       s.e.statistics.wallLayer * s.e.sample.diameter, experimentRelation(s.e));
  EXPECT_EQ(c.energies.size(), studyFits.contacts);
  ContactAnalysisOptions o;
  o.relation = experimentRelation(s.e);
  expectSameFits(analyseContacts(c, o).fits, studyFits);
  // `elaston analyze samples/p01_s00/elastons.csv --kn Kn --wall-layer 0.5 d` takes the same bulk.
  const double layer = s.e.statistics.wallLayer * s.e.sample.diameter;
  ContactsOptions co;
  co.kn = s.e.config.material.kn;
  co.wallLayer = layer;
  const std::string csv = dir / ("samples/" + r.task.id + "/elastons.csv");
  const Contacts read = readContacts(readFile(csv), csv, co);
  EXPECT_EQ(read.wallLayerLeftOut, static_cast<std::size_t>(r.wallLayerContacts));
  const ContactAnalysis cli = analyseContacts(statisticsContacts(read.energies, read.forces, o.relation), o);
  expectSameFits(cli.fits, studyFits);
  const auto run = elaston::testing::run("analyze " + csv + " --kn " + text::exact(co.kn) + " --wall-layer " +
                                         text::exact(layer) + " --bootstrap 0 --out " + (dir / "analyze"));
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_EQ(run.output.rfind(std::to_string(studyFits.contacts) + " contacts (", 0), 0u) << run.output;
  EXPECT_NE(run.output.find(", " + std::to_string(r.wallLayerContacts) + " within the wall layer left out)"),
            std::string::npos)
      << run.output;
#if ELASTON_LIVE_PATH
  window::LiveFrame frame;
  frame.snapshot = s.sessions[k]->simulation().snapshot();
  frame.relation = experimentRelation(s.e);
  frame.wallLayer = s.e.statistics.wallLayer * s.e.sample.diameter;
  const window::LiveFits live = window::computeLiveFits(frame);
  EXPECT_EQ(live.contacts, studyFits.contacts);
  expectSameFits(live.analysis.fits, studyFits);
  expectSameForceLaws(live.forceLaws, study.extras[k].forceLaws);
#endif
}

// --wall-layer: a file without the distances it compares is refused naming the column, a layer out of
// range naming its range.
TEST(AnalysisPath, AWallLayerNeedsTheWallDistanceColumnAndAPositiveLength) {
  TempDir d("analysis_path_refused");
  std::string csv = "id1,id2,force\n";
  for (int i = 1; i <= 12; ++i)
    csv += std::to_string(i) + "," + std::to_string(i + 1) + "," + std::to_string(i) + "\n";
  writeFileAtomic(d / "forces.csv", csv);
  auto r = elaston::testing::run("analyze " + (d / "forces.csv") + " --kn 1e4 --wall-layer 0.5 --out " +
                                 (d / "a"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("forces.csv: no column named wall_distance"), std::string::npos) << r.output;
  r = elaston::testing::run("analyze " + (d / "forces.csv") + " --kn 1e4 --wall-layer -1 --out " + (d / "a"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--wall-layer -1 is out of range: accepted a number in (0, inf)"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(d / "a")) << "refused input writes nothing";
}

// A contact whose dashpot pulls (overlap > 0, F = Kn delta - Gn v_n < 0: the project's own elastons.csv
// of a large sample has some) is read as a study takes it, F = 0 with its energy kept; a negative force
// without an overlap is still refused.
TEST(AnalysisPath, APullingDashpotContactIsReadAsAStudyTakesIt) {
  std::string csv = "id1,id2,overlap,force,energy\n";
  for (int i = 1; i <= 12; ++i) {
    const double ov = 0.001 * i;
    csv += std::to_string(i) + ",0," + text::exact(ov) + "," + text::exact(100 * ov) + "," +
           text::exact(0.5 * 100 * ov * ov) + "\n";
  }
  const std::string pulling = csv + "13,0,0.001,-0.1,5e-05\n";
  ContactsOptions co;
  co.kn = 100;
  const Contacts c = readContacts(pulling, "pulling.csv", co);
  EXPECT_EQ(c.pullingForces, 1u);
  ASSERT_EQ(c.forces.size(), 13u);
  EXPECT_EQ(c.forces.back(), 0.0);
  EXPECT_EQ(c.energies.back(), 5e-05);
  // The study's reading of the same contact (the engine's elaston).
  Elaston e;
  e.a = 13, e.b = 0, e.overlap = 0.001, e.normalForce = -0.1, e.energy = 5e-05;
  std::vector<double> energies, forces;
  contactStatistics({e}, energies, forces);
  EXPECT_EQ(forces.at(0), c.forces.back());
  EXPECT_EQ(energies.at(0), c.energies.back());
  try {
    (void)readContacts(csv + "13,0,0,-0.1,0\n", "pushed.csv", co);
    ADD_FAILURE() << "a negative force without an overlap was read";
  } catch (const PipelineError& ex) {
    EXPECT_NE(std::string(ex.what()).find("pushed.csv: line 14, column 4 (force) = '-0.1': a negative force"),
              std::string::npos)
        << ex.what();
  }
}
