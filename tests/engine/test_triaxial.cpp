// True triaxial stress: a sample loaded 1:2:3 on its three axes relaxes to each wall's own target, and
// the Love-Weber stress of its contacts has the wall stresses on its diagonal.
//
// Why the diagonal must match (frictionless walls, no gravity): the Love-Weber sum over contacts,
// sum_c f_c (x) l_c with l_c from the other body's centre (or the contact point on a wall) to the
// sphere's centre, regroups per sphere as sum_i F_i (x) (x_i - c) - sum_walls F_w (x) (p_w - c), F_i the
// net contact force on sphere i, p_w the contact points, c the box centre. A wall on axis a pushes along
// a only, from a plane at L_a/2 from c, so the diagonal term a is (F_a,lo + F_a,hi) L_a / 2 / V =
// (sigma_a,lo + sigma_a,hi) / 2. What is left is the spheres' unbalance:
//   |LW_aa - (sigma_a,lo + sigma_a,hi) / 2| <= (1/V) sum_i |F_i| |x_i,a - c_a| <= (L_a / 2) N u <F> / V,
// with u = mean |F_i| / mean contact force <F>, which the stopping rule holds below
// tolerances.unbalancedForce (1e-3). That bound B_a is the tolerance here (about 0.3-0.8% of the
// stresses at L = 6). The stopping rule also holds every wall within tolerances.wallStress (1%) of its
// target, so LW_aa lies within 1% + B_a of the target of axis a. (The wall forces are those of the last
// force evaluation, whose dashpots saw the predicted velocities, the elastons' the state's: at rest,
// E_kin / E_el < 1e-4, they differ by far less than B_a.)
#include <gtest/gtest.h>

#include "elaston/simulation.h"
#include "engine_test_support.h"

namespace elaston {
namespace {

using test::report;

const char* const kAxis[3] = {"x", "y", "z"};

// Checks a relaxed run against the targets and the Love-Weber identity; returns the largest deviation
// of a diagonal from its walls' mean, relative to the bound.
double checkTriaxial(const Simulation& sim, const RunResult& r, const std::string& tag) {
  const Observables& o = r.final;
  const SimulationConfig& cfg = sim.config();
  EXPECT_EQ(r.status, RunStatus::Converged) << r.message;
  EXPECT_TRUE(test::observablesSane(o));
  report(tag + ".steps", static_cast<double>(r.steps));
  report(tag + ".unbalancedForce", o.unbalancedForce);
  double worst = 0;
  const double N = static_cast<double>(sim.sphereCount());
  for (int a = 0; a < 3; ++a) {
    const double target = cfg.walls.stress[a];
    const double lo = o.wallStress[2 * a], hi = o.wallStress[2 * a + 1];
    const double L = o.box.hi[a] - o.box.lo[a];
    const double bound = 0.5 * L * N * cfg.tolerances.unbalancedForce * o.meanContactForce / o.volume;
    const double lw = o.stress[a][a];
    report(tag + ".wall_" + kAxis[a] + "lo/target", lo / target);
    report(tag + ".wall_" + kAxis[a] + "hi/target", hi / target);
    report(tag + ".LW_" + kAxis[a] + kAxis[a] + "/target", lw / target);
    report(tag + ".LW-wallMean_" + kAxis[a] + "/bound", (lw - 0.5 * (lo + hi)) / bound);
    report(tag + ".bound_" + kAxis[a] + "/target", bound / target);
    EXPECT_EQ(o.targetStress[a], target);
    EXPECT_NEAR(o.appliedStress[a], target, 1e-12 * target) << "the load has reached its target";
    EXPECT_LE(std::abs(lo - target), cfg.tolerances.wallStress * target) << kAxis[a] << "-lo wall";
    EXPECT_LE(std::abs(hi - target), cfg.tolerances.wallStress * target) << kAxis[a] << "-hi wall";
    EXPECT_LE(std::abs(lw - 0.5 * (lo + hi)), bound) << "Love-Weber " << kAxis[a] << kAxis[a];
    EXPECT_LE(std::abs(lw - target), cfg.tolerances.wallStress * target + bound) << kAxis[a] << kAxis[a];
    worst = std::max(worst, std::abs(lw - 0.5 * (lo + hi)) / bound);
    // Sharper: the identity itself, with the spheres' net forces of the last force evaluation. The
    // residual is the dashpots' (predicted velocities there, the state's in the elastons): measured
    // below 1e-3 of B_a.
    const State& st = sim.state();
    const double c = 0.5 * (o.box.lo[a] + o.box.hi[a]);
    double unbalance = 0;
    for (std::size_t i = 0; i < st.x.size(); ++i) unbalance += st.f[i][a] * (st.x[i][a] - c);
    unbalance /= o.volume;
    report(tag + ".identityResidual_" + kAxis[a] + "/bound", (lw - 0.5 * (lo + hi) - unbalance) / bound);
    EXPECT_LE(std::abs(lw - 0.5 * (lo + hi) - unbalance), 1e-2 * bound)
        << "Love-Weber identity, " << kAxis[a];
  }
  const Box& b0 = sim.state().initialBox;
  for (int a = 0; a < 3; ++a)
    report(tag + ".L_" + kAxis[a] + "/L0", (o.box.hi[a] - o.box.lo[a]) / (b0.hi[a] - b0.lo[a]));
  report(tag + ".packingFraction", o.packingFraction);
  report(tag + ".LW_xy/LW_mean", o.stress[0][1] / o.meanStress);
  report(tag + ".LW_xz/LW_mean", o.stress[0][2] / o.meanStress);
  report(tag + ".LW_yz/LW_mean", o.stress[1][2] / o.meanStress);
  return worst;
}

SimulationConfig triaxialConfig(double mu) {
  SimulationConfig cfg;
  cfg.walls.stress = {10, 20, 30};  // p R / kn = 5e-4 .. 1.5e-3
  cfg.material.mu = mu;
  return cfg;
}

// Edge lengths over the initial box's.
std::array<double, 3> stretch(const Simulation& sim, const Observables& o) {
  const Box& b0 = sim.state().initialBox;
  std::array<double, 3> e{};
  for (int a = 0; a < 3; ++a) e[a] = (o.box.hi[a] - o.box.lo[a]) / (b0.hi[a] - b0.lo[a]);
  return e;
}

// Proves: frictional L = 6 samples (mu = 0.5, 90% of the lattice sites kept) loaded 10:20:30 from the
// start relax to static equilibrium with every wall within 1% of its own axis's target (the stopping
// rule holds each wall, not just the mean) and the Love-Weber diagonal within B_a of each axis's wall
// stresses (see the top of the file), carrying the load in bulk: no edge changes by more than 1%, and x,
// the least loaded axis, shortens least. A 1:2:3 load needs a friction angle of at least 30 degrees
// (sin phi = (3 - 1) / (3 + 1)); these packings have it (all four seeds tried, ramped or not, hold).
TEST(TrueTriaxial, FrictionalSamplesCarryTheLoadAtEachWallsTargetAndLoveWeberAgrees) {
  for (std::uint64_t seed : {31, 32}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    Simulation sim(test::hcpCube(6, 0.9, seed), triaxialConfig(0.5));
    ASSERT_TRUE(sim.frictional());
    const RunResult r = sim.relax();
    const double worst = checkTriaxial(sim, r, "frictional.seed" + std::to_string(seed));
    report("frictional.worstLWDeviation/bound", worst);
    const auto e = stretch(sim, r.final);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(e[a], 1.0, 0.01) << kAxis[a];
    EXPECT_GT(e[0], e[1]);
    EXPECT_GT(e[0], e[2]);
  }
}

// Proves: frictionless spheres, whose packings have a friction angle of a few degrees, cannot carry
// 1:2:3 in bulk: the sample flows (x, the least loaded axis, grows by more than half, z shrinks by more
// than a fifth) until the box is a slab of a few layers that can, and even then relaxes to static
// equilibrium at each wall's target with the Love-Weber diagonal on the wall stresses: the walls' long
// travel (and the neighbour rebuilds on the way) leave the books of the load straight.
TEST(TrueTriaxial, AFrictionlessSampleFlowsToASlabYetEndsAtEachWallsTarget) {
  Simulation sim(test::hcpCube(6, 0.8, 31), triaxialConfig(0));
  const RunResult r = sim.relax();
  checkTriaxial(sim, r, "frictionless");
  const auto e = stretch(sim, r.final);
  EXPECT_GT(e[0], 1.5) << "x flowed out";
  EXPECT_LT(e[2], 0.8) << "z squeezed";
}

// Proves: a frictional sample at rest under a hydrostatic 20 takes a new 10:20:30 load as the window
// gives it (setTargetStress, ramped over rampTime): it relaxes again to each wall's new target, with the
// Love-Weber diagonal following, the box shortening along z and lengthening along x from its hydrostatic
// shape.
TEST(TrueTriaxial, ARestingSampleTakesANewTriaxialLoad) {
  SimulationConfig cfg = triaxialConfig(0.5);
  cfg.walls.setHydrostatic(20);
  cfg.walls.rampTime = 0.5;
  Simulation sim(test::hcpCube(6, 0.9, 33), cfg);
  const RunResult iso = sim.relax();
  ASSERT_EQ(iso.status, RunStatus::Converged) << iso.message;
  sim.setTargetStress({10, 20, 30});
  const RunResult r = sim.relax();
  checkTriaxial(sim, r, "reloaded");
  const Box &b0 = iso.final.box, &b1 = r.final.box;
  EXPECT_LT(b1.hi.z - b1.lo.z, b0.hi.z - b0.lo.z) << "z carries more than before: shorter";
  EXPECT_GT(b1.hi.x - b1.lo.x, b0.hi.x - b0.lo.x) << "x carries less than before: longer";
}

}  // namespace
}  // namespace elaston
