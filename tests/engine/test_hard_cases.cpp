// Hard cases: stiff contacts, extreme pressures, very loose samples, one and two spheres, live changes
// of Kn and pressure, a sample that starts overlapped. Each must end stable or with a clean status.
#include <gtest/gtest.h>

#include "elaston/simulation.h"
#include "engine_test_support.h"

namespace elaston {
namespace {

using test::observablesSane;
using test::report;

bool cleanStatus(const RunResult& r) {
  if (r.status == RunStatus::Converged) return true;
  return (r.status == RunStatus::StepLimit || r.status == RunStatus::BlewUp) && !r.message.empty();
}

// Loads the walls hydrostatically at p R / Kn = level (unit diameter) and returns the pressure.
double loadAt(SimulationConfig& cfg, double level) {
  const double p = level * cfg.material.kn / 0.5;
  cfg.walls.setHydrostatic(p);
  return p;
}

// Proves: Kn = 1e8 (10^4 times the letter's) with the automatic time step relaxes without blow-up at
// the same p R / Kn = 1e-4: dt follows sqrt(m / Kn) (the documented formula), and the
// wall stresses meet the tolerance and the Love-Weber stress equals the pressure within 1%.
TEST(HardCases, VeryStiffContactsWithAutomaticTimeStep) {
  SimulationConfig cfg;
  cfg.material.kn = 1e8;
  const double p = loadAt(cfg, 1e-4);
  Simulation sim(test::hcpCube(6, 0.8, 2), cfg);
  EXPECT_NEAR(sim.state().dt0, test::automaticDt(cfg, test::sphereMass(0.5)), 1e-12 * sim.state().dt0);
  const RunResult r = sim.relax();
  report("kn1e8.steps", static_cast<double>(r.steps));
  report("kn1e8.seconds", r.wallSeconds);
  report("kn1e8.wallStressError", r.final.wallStressError);
  ASSERT_TRUE(observablesSane(r.final));
  ASSERT_EQ(r.status, RunStatus::Converged) << r.message;
  EXPECT_LT(r.final.wallStressError, cfg.tolerances.wallStress);
  EXPECT_NEAR(r.final.meanStress, p, 0.01 * p);
  EXPECT_TRUE(test::stateFinite(sim.state()));
}

// Proves: the automatic time step is the documented damping-aware formula dtFactor sqrt(m/k)
// (sqrt(1 + zeta^2) - zeta): 9.3e-4 for the letter's numbers (zeta = 0.156), below the undamped
// 0.15 sqrt(m/k) = 1.09e-3; the same through Simulation::automaticTimeStep; a fixed dt overrides it.
TEST(HardCases, AutomaticTimeStepIsTheDocumentedDampingAwareFormula) {
  SimulationConfig cfg;
  const double m = test::sphereMass(0.5);
  Simulation sim(test::hcpCube(4, 1.0, 1), cfg);
  report("automaticDt.letter", sim.state().dt0);
  EXPECT_NEAR(sim.state().dt0, test::automaticDt(cfg, m), 1e-12 * sim.state().dt0);
  EXPECT_NEAR(sim.state().dt0, 9.3e-4, 0.05e-4);
  EXPECT_NEAR(Simulation::automaticTimeStep(cfg, m, cfg.material.gn), sim.state().dt0,
              1e-12 * sim.state().dt0);
  cfg.material.gn = 0;
  EXPECT_NEAR(Simulation(test::hcpCube(4, 1.0, 1), cfg).state().dt0, 0.15 * std::sqrt(m / 1e4), 1e-15);
  cfg.integration.dt = 2e-4;
  EXPECT_EQ(Simulation(test::hcpCube(4, 1.0, 1), cfg).state().dt0, 2e-4);
  // Bit for bit, for the dtFactors the presets use: the step's rounding is part of every trajectory (an
  // algebraically equal reordering once changed the GUI's fixed-seed run at dtFactor 0.1).
  cfg = SimulationConfig{};
  for (double f : {0.1, 0.15, 0.2, 0.3}) {
    cfg.integration.dtFactor = f;
    EXPECT_EQ(Simulation(test::hcpCube(4, 1.0, 1), cfg).state().dt0, test::automaticDt(cfg, m)) << f;
  }
  // Strong dashpots: the spring formula at dtFactor 0.5 exceeds the dashpots' limit m / (8 gn), which
  // then sets the step.
  cfg.integration.dt = 0;
  cfg.integration.dtFactor = 0.5;
  cfg.material.gn = 200;
  const double dt = Simulation(test::hcpCube(4, 1.0, 1), cfg).state().dt0;
  EXPECT_DOUBLE_EQ(dt, Simulation::dampingStepLimit(m, 200));
  EXPECT_DOUBLE_EQ(dt, m / 1600);
  EXPECT_DOUBLE_EQ(dt, test::automaticDt(cfg, m));
}

// Proves: the whole accepted range of dtFactor works with FIRE (the default method), whose dt grows to
// 3 dt0: at 0.3 and 0.5 that was 0.9 and 1.5 sqrt(m / k), past velocity Verlet's limit (~0.7), and both
// runs were stopped as blow-ups at step 50. FIRE's growth now stops at half the spring scale.
TEST(HardCases, LargeDtFactorsRelaxWithFire) {
  for (double f : {0.3, 0.5}) {
    SimulationConfig cfg;
    cfg.integration.dtFactor = f;
    const double p = loadAt(cfg, 1e-3);
    Simulation sim(test::hcpCube(6, 0.8, 3), cfg);
    double largest = 0;
    const RunResult r = sim.relax([&](const Observables&) {
      largest = std::max(largest, sim.state().dt);
      return true;
    });
    report("dtFactor" + std::to_string(f) + ".steps", static_cast<double>(r.steps));
    ASSERT_EQ(r.status, RunStatus::Converged) << "dtFactor " << f << ": " << r.message;
    EXPECT_LT(std::abs(r.final.energy.relativeImbalance()), 0.03) << f;
    EXPECT_NEAR(r.final.meanStress, p, 0.01 * p) << f;
    const double scale = Simulation::springStepScale(cfg, test::sphereMass(0.5), cfg.material.gn);
    EXPECT_LE(largest, std::max(0.5 * scale, sim.state().dt0) * (1 + 1e-12)) << f;
  }
}

// Proves: gravity. With six stress-controlled walls it is refused (each wall carries sigma A and nothing
// the weight: no static equilibrium; such a run only reached its step limit). In a fixed box the spheres
// settle: the run converges and the bottom wall carries the sample's weight (Newton's third law through
// the packing) within 1%, the top wall nothing.
TEST(HardCases, GravityIsRefusedWithStressControlledWallsAndSettlesInAFixedBox) {
  SimulationConfig cfg;
  cfg.integration.gravity = {0, 0, -1};
  EXPECT_THROW(Simulation(test::hcpCube(6, 0.8, 3), cfg), InvalidParameter);
  try {
    Simulation sim(test::hcpCube(6, 0.8, 3), cfg);
    FAIL() << "gravity with stress-controlled walls was accepted";
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("integration.gravity"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("fixed walls"), std::string::npos) << e.what();
  }
  cfg.walls.mode = WallMode::Fixed;
  const Sample sample = test::hcpCube(6, 0.8, 3);
  Simulation sim(sample, cfg);
  const RunResult r = sim.relax();
  report("gravity.steps", static_cast<double>(r.steps));
  ASSERT_EQ(r.status, RunStatus::Converged) << r.message;
  double weight = 0;
  for (double rad : sample.radii) weight += test::sphereMass(rad);
  const auto& f = sim.state().walls.force;  // contact force on each wall along +axis; wall 4 is z low
  report("gravity.bottomOverWeight", -f[4] / weight);
  EXPECT_NEAR(-f[4], weight, 0.01 * weight);
  EXPECT_NEAR(f[5], 0.0, 0.01 * weight);
}

// Proves: a tangential spring much stiffer than the normal one (kt = 10 kn, mu 0.5) sets the automatic
// step: for solid spheres it acts like a normal spring of 3.5 kt, so dt0 is sqrt(35) times smaller than
// with the default kt = 2/7 kn (which is exactly kn and leaves the step as it was). The run converges with
// the books closed within 1%; before, the step ignored kt, the scheme gained 3% of the work done and the
// run reached its step limit at an unbalanced force of 0.11.
TEST(HardCases, StiffTangentialSpringsSetTheAutomaticStep) {
  SimulationConfig cfg;
  cfg.material.mu = 0.5;
  const double p = loadAt(cfg, 1e-3);
  const double m = test::sphereMass(0.5);
  const double dtDefault = Simulation(test::hcpCube(6, 0.8, 3), cfg).state().dt0;
  cfg.material.mu = 0;
  EXPECT_EQ(dtDefault, Simulation(test::hcpCube(6, 0.8, 3), cfg).state().dt0)
      << "kt = 2/7 kn changed the step";
  cfg.material.mu = 0.5;
  cfg.material.ktOverKn = 10;
  Simulation sim(test::hcpCube(6, 0.8, 3), cfg);
  EXPECT_EQ(sim.state().dt0, test::automaticDt(cfg, m));
  EXPECT_LT(sim.state().dt0, dtDefault / 5);
  const RunResult r = sim.relax();
  report("stiffTangential.steps", static_cast<double>(r.steps));
  ASSERT_EQ(r.status, RunStatus::Converged) << r.message;
  EXPECT_LT(std::abs(r.final.energy.relativeImbalance()), 0.01);
  EXPECT_NEAR(r.final.meanStress, p, 0.01 * p);
}

// Proves: light walls (walls.massFactor 0.01: a wall of ~1.5 spheres' mass on ~50 contacts) relax cleanly
// with the automatic step, which follows the walls' own frequency (omega^2 = n k_w / M) when they are
// faster than the spheres: the step is below the spheres' formula, the run converges with the books
// closed within 1% and the mean stress at the pressure. Before, the step ignored the walls and the run
// stopped as a blow-up at step 50 ("energy rose by 15 above the work done, 32").
TEST(HardCases, LightWallsSetTheAutomaticStep) {
  SimulationConfig cfg;
  cfg.walls.massFactor = 0.01;
  const double p = loadAt(cfg, 1e-3);
  Simulation sim(test::hcpCube(6, 0.8, 3), cfg);
  EXPECT_LT(sim.state().dt0, 0.5 * test::automaticDt(cfg, test::sphereMass(0.5)));
  const RunResult r = sim.relax();
  report("lightWalls.steps", static_cast<double>(r.steps));
  report("lightWalls.dt0", sim.state().dt0);
  report("lightWalls.relativeImbalance", r.final.energy.relativeImbalance());
  ASSERT_EQ(r.status, RunStatus::Converged) << r.message;
  EXPECT_LT(std::abs(r.final.energy.relativeImbalance()), 0.01);
  EXPECT_NEAR(r.final.meanStress, p, 0.01 * p);
  // The default wall (a monolayer of mean spheres) leaves the spheres' formula in charge.
  cfg.walls.massFactor = 1;
  EXPECT_DOUBLE_EQ(Simulation(test::hcpCube(6, 0.8, 3), cfg).state().dt0,
                   test::automaticDt(cfg, test::sphereMass(0.5)));
}

// Proves: strong contact dashpots (restitution 0.1, gn ~ 61, four times the letter's) relax with FIRE
// without the scheme gaining energy. FIRE grows dt to 3 dt0; with such dashpots that overshoots (the
// velocity of a sphere on many contacts reverses within a step) and the run was stopped as a blow-up
// ("energy rose by 11% above the work done") before FIRE's growth was capped at dampingStepLimit. Now it
// converges, the books close within 1% and dt never exceeds the limit.
TEST(HardCases, StrongDashpotsRelaxWithFireWithoutGainingEnergy) {
  SimulationConfig cfg;
  cfg.material.restitution = 0.1;
  const double p = loadAt(cfg, 1e-3);
  Simulation sim(test::hcpCube(8, 0.8, 1), cfg);
  const double m = test::sphereMass(0.5);
  const double le = std::log(0.1);
  const double gn = 2 * std::sqrt(0.5 * m * cfg.material.kn) * (-le) / std::sqrt(M_PI * M_PI + le * le);
  const double limit = Simulation::dampingStepLimit(m, gn);
  ASSERT_LT(limit, cfg.relaxation.fireDtMaxFactor * sim.state().dt0) << "the case must hit the cap";
  double largest = 0;
  const RunResult r = sim.relax([&](const Observables&) {
    largest = std::max(largest, sim.state().dt);
    return true;
  });
  report("strongDashpots.steps", static_cast<double>(r.steps));
  report("strongDashpots.largestDtOverLimit", largest / limit);
  report("strongDashpots.relativeImbalance", r.final.energy.relativeImbalance());
  ASSERT_EQ(r.status, RunStatus::Converged) << r.message;
  EXPECT_LE(largest, limit * (1 + 1e-12));
  EXPECT_LT(std::abs(r.final.energy.relativeImbalance()), 0.01);
  EXPECT_NEAR(r.final.meanStress, p, 0.01 * p);
}

// Proves: from p R / Kn = 5e-7 to 5e-2 (p = 1e-2 ... 1e3 at Kn = 1e4, L = 5) a relaxation ends cleanly:
// converged, or a step-limit / blow-up status with a message; never a NaN in the observables or the
// state. The moderate pressures 1e-1 .. 1e2 (p R / Kn 5e-6 .. 5e-3) must converge, with the Love-Weber
// stress at the pressure within 1%. A "converged" packing must be a stable equilibrium: 20000 more
// steps (~20 time units; a collapse of an unstable packing shows within a few thousand) must leave the
// packing fraction within 1e-3.
TEST(HardCases, PressuresOverFiveDecades) {
  for (double p : {1e-2, 1e-1, 1.0, 10.0, 100.0, 1e3}) {
    SimulationConfig cfg;
    cfg.walls.setHydrostatic(p);
    cfg.tolerances.maxSteps = 400000;
    Simulation sim(test::hcpCube(5, 0.8, 3), cfg);
    const RunResult r = sim.relax();
    const std::string tag = "p=" + std::to_string(p);
    report(tag + ".status", static_cast<double>(r.status));
    report(tag + ".steps", static_cast<double>(r.steps));
    report(tag + ".seconds", r.wallSeconds);
    report(tag + ".meanStressOverP", r.final.meanStress / p);
    report(tag + ".packingFraction", r.final.packingFraction);
    report(tag + ".maxOverlap", [&] {
      double m = 0;
      for (const auto& e : sim.elastons()) m = std::max(m, e.overlap);
      return m;
    }());
    std::printf("p = %g: %s after %lld steps%s%s\n", p, runStatusName(r.status),
                static_cast<long long>(r.steps), r.message.empty() ? "" : ": ", r.message.c_str());
    EXPECT_TRUE(observablesSane(r.final)) << tag;
    EXPECT_TRUE(test::stateFinite(sim.state())) << tag;
    EXPECT_TRUE(cleanStatus(r)) << tag << ": " << runStatusName(r.status) << " " << r.message;
    if (p >= 0.1 && p <= 100) {
      EXPECT_EQ(r.status, RunStatus::Converged) << tag << ": " << r.message;
      EXPECT_NEAR(r.final.meanStress, p, 0.01 * p) << tag;
    }
    if (r.status == RunStatus::Converged) {
      const RunResult more = sim.advance(20000);
      const double dphi = more.final.packingFraction - r.final.packingFraction;
      report(tag + ".phiChangeAfterConvergence", dphi);
      EXPECT_LT(std::abs(dphi), 1e-3)
          << tag << ": converged after " << r.steps << " steps to an unstable packing (phi "
          << r.final.packingFraction << " -> " << more.final.packingFraction << " in 20000 more steps)";
      EXPECT_TRUE(observablesSane(more.final)) << tag;
    }
  }
}

// Proves: a very loose sample (keep = 0.3: a third of the sites) collapses under its walls and ends
// cleanly (it must converge: nothing about it is extreme once it has collapsed), denser than it began.
TEST(HardCases, VeryLooseSample) {
  SimulationConfig cfg;
  cfg.walls.setHydrostatic(2.0);
  const Sample s = test::hcpCube(6, 0.3, 6);
  Simulation sim(s, cfg);
  const double phi0 = sim.observables().packingFraction;
  const RunResult r = sim.relax();
  report("keep0.3.steps", static_cast<double>(r.steps));
  report("keep0.3.phi0", phi0);
  report("keep0.3.phi", r.final.packingFraction);
  report("keep0.3.rattlers", static_cast<double>(r.final.rattlers));
  ASSERT_TRUE(observablesSane(r.final));
  ASSERT_EQ(r.status, RunStatus::Converged) << r.message;
  EXPECT_GT(r.final.packingFraction, phi0 + 0.1);
  EXPECT_NEAR(r.final.meanStress, 2.0, 0.02);
}

// Proves: one sphere, and two spheres, between six stress-controlled walls do not crash; they reach
// equilibrium or end with a clean status, never NaN. A lone sphere (diameter d) squeezed by six walls
// has a closed form in which the face area shrinks as the walls move in. Derivation (engine: the load on
// a wall of axis a is sigma faceArea_(a), the product of the other two axes' wall separations; the
// sphere-wall spring is kw = kn): the sphere is in equilibrium along each axis b only if its overlaps
// with the two walls of b are equal, delta_b; both walls then sit r - delta_b from its centre, so they
// are d - 2 delta_b apart. Wall a balances kn delta_a = p (d - 2 delta_b)(d - 2 delta_c), and the
// hydrostatic solution is kn delta = p (d - 2 delta)^2 on each face. The Love-Weber stress is then p
// exactly: 2 kn delta (d/2 - delta) / (d - 2 delta)^3 = kn delta / (d - 2 delta)^2. It is tested at
// p = 500 (p R / Kn = 0.025, inside the range PressuresOverFiveDecades covers), where delta = 0.0420
// is 16% below the fixed-area answer p / kn = 0.05 (at the other cases' p = 2 the area correction is
// 0.08%, invisible): an engine that loaded the walls by p times the initial area would fail.
TEST(HardCases, OneAndTwoSpheresInTheBox) {
  const double p = 2.0;
  // One sphere touching all six walls of a unit box.
  {
    const double pOne = 500.0;
    Sample s;
    s.positions = {{0.5, 0.5, 0.5}};
    s.radii = {0.5};
    s.box = {{0, 0, 0}, {1, 1, 1}};
    SimulationConfig cfg;
    cfg.walls.setHydrostatic(pOne);
    cfg.tolerances.wallStress = 1e-6;
    cfg.tolerances.unbalancedForce = 1e-6;
    Simulation sim(s, cfg);
    const RunResult r = sim.relax();
    report("oneSphere.steps", static_cast<double>(r.steps));
    ASSERT_TRUE(observablesSane(r.final));
    ASSERT_EQ(r.status, RunStatus::Converged) << r.message;
    // kn delta = p (1 - 2 delta)^2, d = 1: the root in (0, 1/2) of the quadratic
    // 4 p delta^2 - (4 p + kn) delta + p = 0.
    const double kn = cfg.material.kn;
    const double delta =
        ((4 * pOne + kn) - std::sqrt((4 * pOne + kn) * (4 * pOne + kn) - 16 * pOne * pOne)) / (8 * pOne);
    report("oneSphere.closedFormDelta", delta);
    report("oneSphere.fixedAreaDelta", pOne / kn);
    ASSERT_NEAR(kn * delta, pOne * (1 - 2 * delta) * (1 - 2 * delta), 1e-9 * kn * delta);
    // The case must tell the shrinking face from a fixed one (kn delta = p).
    ASSERT_GT(std::abs(delta - pOne / kn), 0.1 * delta);
    // The tolerances (1e-6 on the wall stresses and the sphere's net force) fix delta to ~1e-6.
    EXPECT_EQ(r.final.wallContacts, 6);
    const auto el = sim.elastons();
    ASSERT_EQ(el.size(), 6u);
    double worst = 0;
    for (const auto& e : el) {
      worst = std::max(worst, std::abs(e.overlap / delta - 1));
      EXPECT_NEAR(e.overlap, delta, 1e-5 * delta) << "wall " << -1 - e.b;
    }
    report("oneSphere.maxRelOverlapError", worst);
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(r.final.box.hi[a] - r.final.box.lo[a], 1 - 2 * delta, 1e-5 * delta) << "axis " << a;
    EXPECT_NEAR(r.final.meanStress, pOne, 1e-5 * pOne);
  }
  // One and two spheres left in the box of a 5 x 5 x 5 lattice: the walls travel far to find them.
  for (std::int64_t n : {1, 2}) {
    SampleSpec spec;
    spec.lx = spec.ly = spec.lz = 5;
    spec.targetCount = n;
    spec.seed = 10;
    SimulationConfig cfg;
    cfg.walls.setHydrostatic(p);
    cfg.tolerances.maxSteps = 400000;
    Simulation sim(buildHcpSample(spec), cfg);
    const RunResult r = sim.relax();
    report("targetCount" + std::to_string(n) + ".status", static_cast<double>(r.status));
    report("targetCount" + std::to_string(n) + ".steps", static_cast<double>(r.steps));
    std::printf("%lld sphere(s) in the L = 5 box: %s after %lld steps%s%s\n", static_cast<long long>(n),
                runStatusName(r.status), static_cast<long long>(r.steps), r.message.empty() ? "" : ": ",
                r.message.c_str());
    EXPECT_TRUE(observablesSane(r.final));
    EXPECT_TRUE(test::stateFinite(sim.state()));
    EXPECT_TRUE(cleanStatus(r)) << runStatusName(r.status);
  }
}

// Proves: raising Kn 100x and dropping the pressure 10x in the middle of a run (setKn, setTargetStress)
// is taken cleanly: the automatic dt follows Kn at once, the energy of the existing overlaps changed by
// the jump is booked as injected, and the run relaxes again to the new target with the Love-Weber
// stress at the new pressure (1%) and the books closed within a few % (relativeImbalance < 3%).
TEST(HardCases, KnUpHundredfoldAndPressureDownTenfoldMidRun) {
  // From p R / Kn = 1e-3 to 1e-6. (From the letter's 1e-4 to 1e-7 the second relaxation takes ~7e5
  // steps on this sample -- 6 s in Release, minutes under the sanitizers -- for the same checks.)
  SimulationConfig cfg;
  cfg.walls.setHydrostatic(20.0);
  Simulation sim(test::hcpCube(6, 0.8, 8), cfg);
  const RunResult r1 = sim.relax();
  ASSERT_EQ(r1.status, RunStatus::Converged) << r1.message;
  const double dt0 = sim.state().dt0;
  const Observables before = sim.observables();
  sim.setKn(1e6);
  sim.setTargetStress({2.0, 2.0, 2.0});
  const Observables jumped = sim.observables();
  SimulationConfig stiff = cfg;
  stiff.material.kn = 1e6;
  EXPECT_NEAR(sim.state().dt0, test::automaticDt(stiff, test::sphereMass(0.5)), 1e-12 * dt0);
  // The stored energy scales with Kn at fixed overlaps, and the jump is booked.
  EXPECT_NEAR(jumped.energy.elasticNormal, 100 * before.energy.elasticNormal,
              1e-9 * jumped.energy.elasticNormal);
  EXPECT_NEAR(jumped.energy.injected - before.energy.injected,
              jumped.energy.elasticNormal - before.energy.elasticNormal, 1e-9 * jumped.energy.elasticNormal);
  EXPECT_LT(std::abs(jumped.energy.relativeImbalance()), 0.03);
  const RunResult r2 = sim.relax();
  report("knJump.steps", static_cast<double>(r2.steps));
  report("knJump.relativeImbalance", r2.final.energy.relativeImbalance());
  ASSERT_TRUE(observablesSane(r2.final));
  ASSERT_EQ(r2.status, RunStatus::Converged) << r2.message;
  EXPECT_NEAR(r2.final.meanStress, 2.0, 0.01 * 2.0);
  for (int w = 0; w < 6; ++w) EXPECT_NEAR(r2.final.wallStress[w], 2.0, 0.01 * 2.0);
  EXPECT_LT(std::abs(r2.final.energy.relativeImbalance()), 0.03);
}

// Proves: a hand-built sample whose spheres overlap at the start (here every lattice neighbour by
// 0.5% of a diameter, in open space, no velocities) is not a blow-up: the energy stored in the initial
// overlaps is energy the user put in, so the books must start closed (relativeImbalance 0) and the
// expanding cluster must run without a false "energy rose" alarm.
TEST(HardCases, InitiallyOverlappedSampleStartsWithClosedBooks) {
  Sample s = test::hcpCube(5, 0.8, 3);
  for (auto& x : s.positions) x *= 0.995;
  SimulationConfig cfg;
  cfg.walls.mode = WallMode::None;
  Simulation sim(s, cfg);
  const Observables o0 = sim.observables();
  report("overlapped.initialElastic", o0.energy.elastic());
  report("overlapped.initialImbalance", o0.energy.relativeImbalance());
  EXPECT_GT(o0.energy.elastic(), 0);
  EXPECT_LT(std::abs(o0.energy.relativeImbalance()), 1e-12);
  const RunResult r = sim.advance(2000);
  EXPECT_EQ(r.status, RunStatus::Running) << r.message;
  EXPECT_LT(std::abs(r.final.energy.relativeImbalance()), 1e-2);
}

}  // namespace
}  // namespace elaston
