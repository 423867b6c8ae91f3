// True triaxial stress through the command line: `elaston run` with walls.stressRatio = [1,2,3] writes
// samples at static equilibrium whose walls each carry their own axis's target, and whose Love-Weber
// stress has the wall stresses on its diagonal. Everything is read back from the files the run writes
// (summary.csv, experiment.json, samples/<id>/elastons.csv and state.h5).
//
// Tolerances (tests/engine/test_triaxial.cpp derives them): the stopping rule holds every wall within
// tolerances.wallStress (1%) of its target, and the Love-Weber diagonal LW_aa within
// B_a = (L_a / 2) N u <F> / V of the mean of axis a's two wall stresses, u = tolerances.unbalancedForce.
// The wall stresses here are summed from elastons.csv, whose dashpots see the state's velocities (the
// run's stopping check used the predicted ones): at rest they differ by well under 1e-4 of the stress,
// which is added to the 1%.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "app_test_support.h"
#include "elaston/text/numbers.h"
#include "pipeline/experiment.h"
#include "pipeline/files.h"
#include "pipeline/statefile/state_file.h"

using namespace elaston;
using namespace elaston::pipeline;
using elaston::testing::TempDir;

namespace {

double number(const std::vector<std::string>& row, const CsvTable& t, const char* column) {
  const int c = t.column(column);
  EXPECT_GE(c, 0) << column;
  if (c < 0) return NAN;
  const auto v = text::parseDouble(row[static_cast<std::size_t>(c)]);
  EXPECT_TRUE(v.has_value()) << column << " = '" << row[static_cast<std::size_t>(c)] << "'";
  return v.value_or(NAN);
}

const char* const kAxis[3] = {"x", "y", "z"};

// Runs a 1:2:3 study at pressure 10 (stresses 10, 20, 30) of two L = 6 samples and checks every sample
// against its targets from its files. `lwFromFile`: the Love-Weber stress summed from elastons.csv
// alone (complete for frictionless contacts, where the force is the normal force); otherwise the
// engine's (tangential forces included) on the state read back from state.h5.
void checkTriaxialRun(const std::string& extra, bool lwFromFile) {
  TempDir d("triaxial");
  const elaston::testing::Result r = elaston::testing::run(
      "run --preset quick --set 'walls.stressRatio=[1,2,3]' --set 'sweep.pressures=[10]' --set "
      "sweep.samples=2 " +
      extra +
      " --set outputs.figures=false --set outputs.image3d=false --set outputs.report=false"
      " --set outputs.network=false --set outputs.bootstrapReplicas=0 --jobs 2 --quiet --out " +
      d.path);
  ASSERT_EQ(r.status, 0) << r.output;
  const Experiment e = loadExperiment(d / "experiment.json", preset("paper"));
  EXPECT_EQ(e.stressRatio, (std::array<double, 3>{1, 2, 3})) << "the run recorded its load";
  const double wallTol = e.config.tolerances.wallStress, ufTol = e.config.tolerances.unbalancedForce;
  const CsvTable summary = parseCsv(readFile(d / "summary.csv"), "summary.csv");
  ASSERT_EQ(summary.rows.size(), 2u);
  for (const auto& row : summary.rows) {
    const std::string id = row[0];
    SCOPED_TRACE("sample " + id);
    EXPECT_EQ(number(row, summary, "converged"), 1.0) << "not at static equilibrium";
    EXPECT_LE(number(row, summary, "stress_error"), wallTol);
    const double pressure = number(row, summary, "pressure");
    const double spheres = number(row, summary, "spheres");

    const LoadedState loaded = readStateFile(d / ("samples/" + id + "/state.h5"));
    const auto& wp = loaded.state.walls.position;
    const std::array<double, 3> L{wp[1] - wp[0], wp[3] - wp[2], wp[5] - wp[4]};
    const double V = L[0] * L[1] * L[2];
    EXPECT_NEAR(V, number(row, summary, "volume"), 1e-9 * V);

    const CsvTable el = parseCsv(readFile(d / ("samples/" + id + "/elastons.csv")), "elastons.csv");
    std::array<double, 6> wallForce{};
    std::array<double, 3> lwFile{};
    double sumF = 0;
    for (const auto& c : el.rows) {
      const double id2 = number(c, el, "id2"), f = number(c, el, "force");
      const Vec3 n{number(c, el, "normal_x"), number(c, el, "normal_y"), number(c, el, "normal_z")};
      const Vec3 l{number(c, el, "branch_x"), number(c, el, "branch_y"), number(c, el, "branch_z")};
      if (id2 < 0) wallForce[static_cast<std::size_t>(-1 - id2)] += f;
      for (int a = 0; a < 3; ++a) lwFile[a] += f * n[a] * l[a] / V;
      sumF += std::abs(f);
    }
    const double meanF = sumF / static_cast<double>(el.rows.size());
    std::array<double, 3> lw = lwFile;
    if (!lwFromFile) {
      const auto sim = simulationFromState(loaded.state);
      for (int a = 0; a < 3; ++a) lw[a] = sim->observables().stress[a][a];
    }
    for (int a = 0; a < 3; ++a) {
      const double target = pressure * (a + 1);
      const double area = V / L[a];
      const double lo = wallForce[2 * a] / area, hi = wallForce[2 * a + 1] / area;
      const double bound = 0.5 * L[a] * spheres * ufTol * meanF / V;
      std::printf("[ measure  ] %s %s: walls %.6g %.6g, Love-Weber %.6g (target %g), bound %.3g\n",
                  id.c_str(), kAxis[a], lo / target, hi / target, lw[a] / target, target, bound / target);
      EXPECT_LE(std::abs(lo - target), (wallTol + 1e-4) * target) << kAxis[a] << "-lo wall";
      EXPECT_LE(std::abs(hi - target), (wallTol + 1e-4) * target) << kAxis[a] << "-hi wall";
      EXPECT_LE(std::abs(lw[a] - 0.5 * (lo + hi)), bound) << "Love-Weber " << kAxis[a] << kAxis[a];
      EXPECT_LE(std::abs(lw[a] - target), (wallTol + 1e-4) * target + bound) << kAxis[a] << kAxis[a];
    }
  }
}

}  // namespace

// Proves: frictional samples (mu = 0.5, 90% of the sites) loaded 1:2:3 from the command line end at
// each wall's own target, with the Love-Weber diagonal of the state they wrote (tangential forces
// included) on the wall stresses summed from their elastons.csv.
TEST(TriaxialCli, FrictionalSamplesEndAtEachWallsTargetWithLoveWeberOnTheWalls) {
  checkTriaxialRun("--set material.mu=0.5 --set sample.keep=0.9", false);
}

// Proves: the same for frictionless samples (which flow into a slab before they can carry 1:2:3, see
// tests/engine/test_triaxial.cpp), with the Love-Weber stress summed from elastons.csv alone: the file's
// forces, normals and branch vectors carry the wall stresses.
TEST(TriaxialCli, FrictionlessSamplesEndAtEachWallsTargetWithLoveWeberFromTheirContactsFile) {
  checkTriaxialRun("", true);
}
