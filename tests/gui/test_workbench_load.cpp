// A sample opened from a study's state.h5 gets its statistics at once, without being stepped: the fits
// arrive for the opened sample, the status bar shows its beta, and the numbers are those `elaston analyze`
// gives on the sample's elastons.csv (the same pipeline function on the same contacts). The panel names
// the sample shown: its id, pressure and own lattice seed.
#include <gtest/gtest.h>

#include <QLabel>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <memory>
#include <string>

#include "elaston/text/numbers.h"
#include "pipeline/analysis.h"
#include "pipeline/contacts.h"
#include "pipeline/files.h"
#include "pipeline/sample_run.h"
#include "pipeline/sweep.h"
#include "window/fits_panel.h"
#include "window/heavy_pacer.h"
#include "workbench_fixture.h"

using namespace elaston;
using namespace elaston::window;
using namespace gui_test;

namespace {

// 2 pressures x 2 samples of ~100 spheres, as the pipeline tests' small study.
pipeline::Experiment smallStudy() {
  pipeline::Experiment e = pipeline::preset("paper");
  e.name = "load";
  e.sample.lx = e.sample.ly = e.sample.lz = 5;
  e.sweep.pressures = {30.0, 100.0};
  e.sweep.samples = 2;
  e.outputs.bootstrapReplicas = 0;
  e.outputs.image3d = false;
  e.outputs.network = false;
  return e;
}

// The status bar's beta field ("β = ..." or "β —").
QString statusBeta(const MainWindow& w) {
  for (QLabel* l : w.findChildren<QLabel*>())
    if (l->text().startsWith(QStringLiteral("β"))) return l->text();
  return {};
}

// One sample of a study (p01_s01: neither sample 0 nor the base seed's lattice), relaxed and written
// into `study` as `elaston run` writes it; returns its record.
pipeline::SampleRecord writeStudySample(const pipeline::Experiment& e, const std::string& study) {
  const pipeline::SampleTask task = pipeline::planSweep(e).at(3);
  EXPECT_EQ(task.id, "p01_s01");
  pipeline::SampleSession session(e, task);
  session.relax();
  const pipeline::SampleRecord record = session.record();
  EXPECT_TRUE(record.converged) << record.message;
  pipeline::writeSample(e, study, session, record);
  return record;
}

// What `elaston analyze STUDY/samples/ID/elastons.csv --kn Kn` computes.
pipeline::ContactAnalysis analyzeCsv(const std::string& csv, double kn) {
  pipeline::ContactsOptions co;
  co.kn = kn;
  pipeline::Contacts contacts = pipeline::readContacts(pipeline::readFile(csv), csv, co);
  pipeline::ContactAnalysisOptions o;
  o.relation = co.relation();
  return pipeline::analyseContacts(
      pipeline::statisticsContacts(contacts.energies, contacts.forces, o.relation), o);
}

}  // namespace

TEST_F(Workbench, AnOpenedStudySampleGetsItsFitsWithoutRunning) {
  const pipeline::Experiment e = smallStudy();
  const std::string study = dir.filePath("study").toStdString();
  const pipeline::SampleRecord record = writeStudySample(e, study);
  const pipeline::SampleTask& task = record.task;
  ASSERT_TRUE(record.converged);
  const std::string sampleDir = study + "/samples/" + task.id;

  const auto gen = w->shownFrame()->status.generation;
  ASSERT_EQ(w->openSample(QString::fromStdString(sampleDir + "/state.h5")), QString());
  // The fits of the opened sample arrive by themselves (bounded wait; nothing is stepped).
  ASSERT_TRUE(QTest::qWaitFor(
      [&] {
        auto f = w->shownFits();
        auto fr = w->shownFrame();
        return f && fr && fr->status.generation > gen && f->generation == fr->status.generation;
      },
      60000))
      << "no fits of the opened sample; status bar: " << statusBeta(*w).toStdString();
  const auto frame = w->shownFrame();
  EXPECT_FALSE(frame->status.running);
  EXPECT_EQ(frame->status.step, record.steps) << "the opened sample was stepped";
  EXPECT_EQ(frame->status.stateHash, record.stateHash);
  const LiveFits& fits = *w->shownFits();
  ASSERT_TRUE(fits.ok) << fits.message;
  const double beta = fits.energyModels.boseEinstein.beta;
  EXPECT_TRUE(std::isfinite(beta) && beta > 0) << beta;
  EXPECT_TRUE(QTest::qWaitFor([&] { return statusBeta(*w).startsWith(QStringLiteral("β =")); }, 10000))
      << statusBeta(*w).toStdString();

  // `elaston analyze samples/p01_s01/elastons.csv --kn Kn`: the same function on the same contacts.
  const pipeline::ContactAnalysis cli = analyzeCsv(sampleDir + "/elastons.csv", e.config.material.kn);
  EXPECT_EQ(fits.contacts, cli.fits.contacts);
  EXPECT_EQ(beta, cli.fits.ml.boseEinstein.beta);
  EXPECT_EQ(fits.energyModels.boseEinstein.mu, cli.fits.ml.boseEinstein.mu);
  EXPECT_EQ(fits.energyModels.maxwellBoltzmann.beta, cli.fits.ml.maxwellBoltzmann.beta);

  // The panel says which sample is shown: its id, its pressure and its own lattice seed (not the
  // experiment's base seed).
  const QString shown = w->controlPanel()->sampleLabel()->text();
  EXPECT_TRUE(shown.contains(QStringLiteral("p01_s01"))) << shown.toStdString();
  EXPECT_TRUE(shown.contains(QString::number(task.seed))) << shown.toStdString();
  EXPECT_TRUE(shown.contains(QString::fromStdString(text::shortest(task.pressure)))) << shown.toStdString();
  EXPECT_EQ(w->currentSetup().task.seed, task.seed);
}

// As `elaston gui STUDY/samples/p01_s01/state.h5` starts: the window opens the file while it is built
// (its start-up sample is still being made), and the opened sample's fits come without a step.
TEST(WorkbenchStart, OnAStateFileShowsThatSamplesFitsAtOnce) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const pipeline::Experiment e = smallStudy();
  const std::string study = dir.filePath("study").toStdString();
  const pipeline::SampleRecord record = writeStudySample(e, study);
  const std::string sampleDir = study + "/samples/" + record.task.id;
  WorkbenchOptions o;
  o.settingsPath = dir.filePath("settings.ini");
  o.openPath = QString::fromStdString(sampleDir + "/state.h5");
  auto w = std::make_unique<MainWindow>(o);
  w->resize(1280, 860);
  w->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(w.get()));
  ASSERT_TRUE(QTest::qWaitFor(
      [&] {
        auto f = w->shownFits();
        auto fr = w->shownFrame();
        return f && fr && fr->sampleId == record.task.id && f->generation == fr->status.generation;
      },
      60000))
      << "no fits of the opened sample; status bar: " << statusBeta(*w).toStdString();
  EXPECT_EQ(w->shownFrame()->status.step, record.steps);
  EXPECT_FALSE(w->shownFrame()->status.running);
  const LiveFits& fits = *w->shownFits();
  ASSERT_TRUE(fits.ok) << fits.message;
  const pipeline::ContactAnalysis cli = analyzeCsv(sampleDir + "/elastons.csv", e.config.material.kn);
  EXPECT_EQ(fits.energyModels.boseEinstein.beta, cli.fits.ml.boseEinstein.beta);
  EXPECT_TRUE(QTest::qWaitFor([&] { return statusBeta(*w).startsWith(QStringLiteral("β =")); }, 10000))
      << statusBeta(*w).toStdString();
  EXPECT_TRUE(w->controlPanel()->sampleLabel()->text().contains(QStringLiteral("p01_s01")));
  w->close();
}

// The fit thread can finish a small sample's fits before the GUI thread has taken that sample's frame
// (it was busy drawing the sample before: the start-up sample, under a sanitizer or on a slow machine).
// Those fits wait for their frame: a stopped sample sends no second frame, so dropping them left its
// charts empty for good. Fits of a sample already replaced are still dropped.
TEST(FitsPanelOrder, FitsThatArriveBeforeTheirFrameAreShownWhenItComes) {
  HeavyPacer pacer;
  FitsPanel panel(&pacer);
  panel.startSample(1, true);
  auto fitsOf = [](std::uint64_t generation) {
    auto f = std::make_shared<LiveFits>();
    f->generation = generation;
    return std::shared_ptr<const LiveFits>(std::move(f));
  };
  panel.offer(fitsOf(2));  // the frame of sample 2 is not shown yet
  QTest::qWait(400);
  EXPECT_FALSE(panel.shownFits()) << "fits shown for a sample whose frame has not come";
  panel.startSample(2, true);
  EXPECT_TRUE(QTest::qWaitFor([&] { return panel.shownFits() && panel.shownFits()->generation == 2; }, 5000))
      << "the early fits of sample 2 were lost when its frame came";
  panel.offer(fitsOf(1));  // of a sample since replaced
  QTest::qWait(400);
  EXPECT_EQ(panel.shownFits()->generation, 2u);
  panel.startSample(3, true);
  panel.offer(fitsOf(2));
  QTest::qWait(400);
  EXPECT_EQ(panel.shownFits()->generation, 2u) << "fits of a replaced sample went on sample 3's charts";
  panel.startSample(4, true);  // early fits are kept only for the sample they belong to
  QTest::qWait(400);
  EXPECT_EQ(panel.shownFits()->generation, 2u);
}
