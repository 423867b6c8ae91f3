// The window as a composition of panels: every tab of a sample at equilibrium, grabbed into
// ELASTON_GUI_OUTPUT_DIR (tab_<n>.png, to look at beside the baseline), shows its charts and tables; a
// pick on a sphere reads that sphere's contacts from the pipeline's inspection of the shown snapshot.
#include <gtest/gtest.h>

#include <QDir>
#include <QImage>
#include <QLabel>
#include <QTabWidget>
#include <QTest>

#include "charts/fit_table.h"
#include "charts/histogram_chart.h"
#include "elaston/view3d/force_network_view.h"
#include "pipeline/sample_inspect.h"
#include "workbench_fixture.h"

using namespace elaston;
using namespace elaston::window;
using namespace gui_test;

TEST_F(Workbench, EveryTabOfASampleAtEquilibriumIsDrawn) {
  rebuildAt(5, 0.8);
  runToEquilibrium();
  ASSERT_EQ(w->tabs()->count(), 3);
  EXPECT_EQ(w->tabs()->tabText(0), QStringLiteral("Histograms"));
  EXPECT_EQ(w->tabs()->tabText(1), QStringLiteral("Fits"));
  EXPECT_EQ(w->tabs()->tabText(2), QStringLiteral("Sweep"));
  QDir().mkpath(ELASTON_GUI_OUTPUT_DIR);
  for (int t = 0; t < w->tabs()->count(); ++t) {
    w->tabs()->setCurrentIndex(t);
    for (int i = 0; i < 5; ++i) {
      QCoreApplication::processEvents();
      QTest::qWait(20);
    }
    const QImage shot = w->grab().toImage();
    shot.save(QStringLiteral(ELASTON_GUI_OUTPUT_DIR "/tab_%1.png").arg(t));
    EXPECT_GT(distinctColours(shot), 40) << "tab " << t;
  }
  w->tabs()->setCurrentIndex(0);
  // The Fits tab holds the two fit tables with their rows.
  EXPECT_GT(w->energyFitTable()->rowCount(), 0);
  EXPECT_GT(w->forceLawTable()->rowCount(), 0);
  const auto* status = w->findChild<QLabel*>(QStringLiteral("sweepStatus"));
  ASSERT_NE(status, nullptr);
  EXPECT_TRUE(status->text().startsWith(QStringLiteral("No sweep yet"))) << status->text().toStdString();
}

TEST_F(Workbench, APickedSphereReadsItsContactsFromTheShownSnapshot) {
  rebuildAt(5, 0.8);
  runToEquilibrium();
  const auto snap = w->view()->snapshot();
  ASSERT_TRUE(snap && !snap->elastons.empty());
  // The sphere of the first sphere-sphere contact: it has at least that one.
  std::int64_t id = -1;
  for (const Elaston& c : snap->elastons)
    if (c.a >= 0) {
      id = c.a;
      break;
    }
  ASSERT_GE(id, 0);
  const pipeline::SphereContacts sums = pipeline::sphereContacts(*snap, id);
  ASSERT_GT(sums.contacts, 0);
  view3d::PickResult hit;
  hit.kind = view3d::PickResult::Kind::Sphere;
  hit.sphereId = id;
  hit.sphereEnergy = sums.energy;
  emit w->view()->picked(hit);
  const QString text = w->pickLabel()->text();
  EXPECT_TRUE(text.contains(QStringLiteral("<b>Sphere %1</b>: %2 contacts").arg(id).arg(sums.contacts)))
      << text.toStdString();
}
