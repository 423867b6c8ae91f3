// Bad input is rejected with a message a user can act on; a numerical blow-up ends cleanly and leaves
// the last good state behind.
#include <gtest/gtest.h>

#include <functional>
#include <sstream>

#include "elaston/simulation.h"
#include "engine_test_support.h"

namespace elaston {
namespace {

using test::report;

// Runs f, which must throw InvalidParameter whose message names `name` and says what is "accepted".
::testing::AssertionResult throwsNaming(const std::function<void()>& f, const std::string& name) {
  try {
    f();
  } catch (const InvalidParameter& e) {
    const std::string msg = e.what();
    if (msg.find(name) == std::string::npos)
      return ::testing::AssertionFailure() << "message \"" << msg << "\" does not name " << name;
    if (msg.find("accepted") == std::string::npos)
      return ::testing::AssertionFailure() << "message \"" << msg << "\" does not give the accepted range";
    return ::testing::AssertionSuccess() << msg;
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "wrong exception type: " << e.what();
  }
  return ::testing::AssertionFailure() << "no exception for " << name;
}

// A number as the engine's messages print it (an ostream with the default precision).
std::string formatted(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

Sample smallSample() {
  return test::hcpCube(4, 1.0, 1);
}

void construct(const SimulationConfig& cfg, const Sample& s = smallSample()) {
  Simulation sim(s, cfg);
}

// Proves: a parameter outside its documented range throws InvalidParameter at construction,
// and the message contains the parameter's name and the word "accepted" with the range.
TEST(Validation, BadParametersThrowNamingTheParameter) {
  struct Case {
    std::string name;
    std::function<void(SimulationConfig&)> mutate;
  };
  const std::vector<Case> cases = {
      {"material.kn", [](SimulationConfig& c) { c.material.kn = 0; }},
      {"material.kn", [](SimulationConfig& c) { c.material.kn = -1e4; }},
      {"material.kn", [](SimulationConfig& c) { c.material.kn = NAN; }},
      {"material.kn", [](SimulationConfig& c) { c.material.kn = INFINITY; }},
      {"material.density", [](SimulationConfig& c) { c.material.density = 0; }},
      {"material.density", [](SimulationConfig& c) { c.material.density = -1; }},
      {"material.gn", [](SimulationConfig& c) { c.material.gn = -1; }},
      {"material.restitution", [](SimulationConfig& c) { c.material.restitution = 1.5; }},
      {"material.mu", [](SimulationConfig& c) { c.material.mu = -0.1; }},
      {"walls.stress[x]",
       [](SimulationConfig& c) {
         c.walls.stress = {-1, 1, 1};
       }},
      {"walls.stress[z]",
       [](SimulationConfig& c) {
         c.walls.stress = {1, 1, -2};
       }},
      {"walls.rampTime", [](SimulationConfig& c) { c.walls.rampTime = -1; }},
      {"walls.massFactor", [](SimulationConfig& c) { c.walls.massFactor = 0; }},
      {"integration.dt", [](SimulationConfig& c) { c.integration.dt = -1e-3; }},
      {"integration.dtFactor", [](SimulationConfig& c) { c.integration.dtFactor = 0.8; }},
      {"integration.dtFactor", [](SimulationConfig& c) { c.integration.dtFactor = 0; }},
      {"integration.lanes", [](SimulationConfig& c) { c.integration.lanes = 0; }},
      {"integration.lanes", [](SimulationConfig& c) { c.integration.lanes = 65; }},
      {"integration.skin", [](SimulationConfig& c) { c.integration.skin = 0; }},
      {"relaxation.localLambda", [](SimulationConfig& c) { c.relaxation.localLambda = 1.0; }},
      {"relaxation.fireDtMaxFactor", [](SimulationConfig& c) { c.relaxation.fireDtMaxFactor = 20; }},
      {"relaxation.fire2Delay", [](SimulationConfig& c) { c.relaxation.fire2Delay = -1; }},
      {"relaxation.fire2Delay", [](SimulationConfig& c) { c.relaxation.fire2Delay = 1001; }},
      {"relaxation.fire2Alpha0", [](SimulationConfig& c) { c.relaxation.fire2Alpha0 = 1.0; }},
      {"relaxation.fire2Alpha0", [](SimulationConfig& c) { c.relaxation.fire2Alpha0 = 0.0; }},
      {"relaxation.fire2DtMaxFactor", [](SimulationConfig& c) { c.relaxation.fire2DtMaxFactor = 0.5; }},
      {"relaxation.fire2DtMaxFactor", [](SimulationConfig& c) { c.relaxation.fire2DtMaxFactor = 21; }},
      {"relaxation.fire2DtMinFactor", [](SimulationConfig& c) { c.relaxation.fire2DtMinFactor = 0; }},
      {"relaxation.fire2DtMinFactor", [](SimulationConfig& c) { c.relaxation.fire2DtMinFactor = 1.5; }},
      {"tolerances.checkInterval", [](SimulationConfig& c) { c.tolerances.checkInterval = 0; }},
      {"tolerances.maxSteps", [](SimulationConfig& c) { c.tolerances.maxSteps = 0; }},
  };
  for (const auto& c : cases) {
    SimulationConfig cfg;
    c.mutate(cfg);
    EXPECT_TRUE(throwsNaming([&] { construct(cfg); }, c.name)) << c.name;
    EXPECT_TRUE(throwsNaming([&] { cfg.validate(); }, c.name)) << c.name;
  }
  // The exact wording for one of them: name, value and range.
  SimulationConfig cfg;
  cfg.material.kn = -1;
  try {
    construct(cfg);
    FAIL() << "material.kn = -1 was accepted";
  } catch (const InvalidParameter& e) {
    EXPECT_STREQ(e.what(), "material.kn = -1 is out of range: accepted (0, inf)");
  }
  // dtFactor: the accepted range is (0, 0.5] (0.7 is velocity Verlet's edge of stability).
  cfg = SimulationConfig{};
  cfg.integration.dtFactor = 0.51;
  EXPECT_TRUE(throwsNaming([&] { construct(cfg); }, "(0, 0.5]"));
}

// Proves: bad samples and bad live changes are rejected the same way: no sphere, radii that do not
// match the positions, a non-positive radius, a non-finite position; setKn <= 0, a negative
// setTargetStress, a velocity array of the wrong size.
TEST(Validation, BadSamplesAndLiveChangesThrow) {
  const SimulationConfig cfg;
  Sample empty;
  empty.box = {{0, 0, 0}, {1, 1, 1}};
  EXPECT_TRUE(throwsNaming([&] { construct(cfg, empty); }, "sample"));
  Sample s = smallSample();
  s.radii.pop_back();
  EXPECT_TRUE(throwsNaming([&] { construct(cfg, s); }, "radii"));
  s = smallSample();
  s.radii[3] = 0;
  EXPECT_TRUE(throwsNaming([&] { construct(cfg, s); }, "sample.radius"));
  s = smallSample();
  s.positions[2].y = NAN;
  EXPECT_THROW(construct(cfg, s), InvalidParameter);

  Simulation sim(smallSample(), cfg);
  const auto h = sim.stateHash();
  EXPECT_TRUE(throwsNaming([&] { sim.setKn(0); }, "material.kn"));
  EXPECT_TRUE(throwsNaming([&] { sim.setKn(-5); }, "material.kn"));
  EXPECT_TRUE(throwsNaming([&] { sim.setTargetStress({1, -1, 1}); }, "walls.stress[y]"));
  EXPECT_TRUE(throwsNaming([&] { sim.setVelocities(std::vector<Vec3>(3)); }, "setVelocities"));
  // A rejected change leaves the simulation as it was.
  EXPECT_EQ(sim.stateHash(), h);
  EXPECT_EQ(sim.config().material.kn, 1e4);
  EXPECT_EQ(sim.config().walls.stress[1], 1.0);
}

// Proves: a fixed dt far beyond the stability limit (5 sqrt(m / kn), omega dt ~ 7 > 2) ends with
// RunStatus::BlewUp, a message naming the cause (unstable integration / energy rise) and a fix (a
// smaller dt, quoting the dt that was set), and the simulation rolled back to its last good state: finite,
// and identical to a state the run really passed through (here the initial one, the only checkpoint before
// the blow-up).
TEST(Validation, TooLargeTimeStepBlowsUpCleanly) {
  SimulationConfig cfg;
  cfg.walls.setHydrostatic(2.0);
  cfg.integration.dt = 5 * std::sqrt(test::sphereMass(0.5) / cfg.material.kn);
  const Sample s = test::hcpCube(5, 0.8, 1);
  Simulation sim(s, cfg);
  const std::uint64_t h0 = sim.stateHash();
  const RunResult r = sim.relax();
  std::printf("status %s after %lld steps: %s\n", runStatusName(r.status), static_cast<long long>(r.steps),
              r.message.c_str());
  ASSERT_EQ(r.status, RunStatus::BlewUp);
  EXPECT_TRUE(r.message.find("integration.dt") != std::string::npos ||
              r.message.find("integration.dtFactor") != std::string::npos)
      << "the message names no fix: " << r.message;
  EXPECT_TRUE(
      r.message.find("unstable") != std::string::npos || r.message.find("energy rose") != std::string::npos ||
      r.message.find("left the box") != std::string::npos || r.message.find("collapsed") != std::string::npos)
      << "the message names no cause: " << r.message;
  // The message must quote the step the user set (the one to lower), not FIRE's current multiple of it
  // (FIRE halves dt at every reset, so by the time of the check it may be far below the stable limit).
  EXPECT_NE(r.message.find(formatted(cfg.integration.dt)), std::string::npos)
      << "the message does not quote the configured integration.dt = " << formatted(cfg.integration.dt);
  EXPECT_TRUE(test::stateFinite(sim.state()));
  EXPECT_TRUE(test::observablesSane(r.final));
  EXPECT_TRUE(test::observablesSane(sim.observables()));
  EXPECT_EQ(r.final.step, sim.state().step);
  EXPECT_EQ(sim.state().step, 0);
  EXPECT_EQ(sim.stateHash(), h0);
}

// Proves: a blow-up in the middle of a run (a fixed dt made unstable by raising Kn 1000x) rolls back to
// the last checkpoint (checkpointInterval = 500: the state at step 1000, before the change), which is
// bit-identical to the state the run had then; the simulation stays usable (finite observables).
TEST(Validation, MidRunBlowUpRollsBackToTheLastCheckpoint) {
  SimulationConfig cfg;
  cfg.walls.setHydrostatic(2.0);
  cfg.integration.dt = 1e-3;
  cfg.integration.checkpointInterval = 500;
  Simulation sim(test::hcpCube(5, 0.8, 1), cfg);
  ASSERT_EQ(sim.advance(1000).status, RunStatus::Running);
  const std::uint64_t h1000 = sim.stateHash();
  sim.setKn(1e7);  // omega dt = sqrt(2e7 / m) * 1e-3 ~ 6
  const RunResult r = sim.advance(2000);
  std::printf("status %s: %s\n", runStatusName(r.status), r.message.c_str());
  report("midRunBlowUp.rolledBackTo", static_cast<double>(sim.state().step));
  ASSERT_EQ(r.status, RunStatus::BlewUp);
  EXPECT_FALSE(r.message.empty());
  EXPECT_NE(r.message.find("integration.dt"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find(formatted(cfg.integration.dt)), std::string::npos)
      << "the message does not quote the configured integration.dt = " << formatted(cfg.integration.dt);
  EXPECT_TRUE(test::stateFinite(sim.state()));
  EXPECT_TRUE(test::observablesSane(sim.observables()));
  EXPECT_EQ(sim.state().step, 1000);
  EXPECT_EQ(sim.stateHash(), h1000);
  // The checkpoint predates setKn, so the rollback also restores the configuration of that state:
  // the books and the derived time step stay consistent with it.
  EXPECT_EQ(sim.config().material.kn, 1e4);
  EXPECT_EQ(sim.state().dt0, 1e-3);
  EXPECT_EQ(sim.advance(100).status, RunStatus::Running);
}

// Proves: a blow-up at an absurd p R / kn (10: contacts overlapping by radii; the workbench reached it with
// Kn = 5 at p = 100) names the stiffness as the fault and its fix, not the time step, which is derived from
// kn and fine (the message used to say "the time step is too large for kn = 5; lower
// integration.dtFactor", a fix the window does not even offer).
TEST(Validation, ABlowUpAtAnAbsurdPressureBlamesTheStiffness) {
  SimulationConfig cfg;
  cfg.material.kn = 5;
  cfg.walls.setHydrostatic(100.0);
  Simulation sim(test::hcpCube(5, 0.8, 1), cfg);
  const RunResult r = sim.relax();
  std::printf("status %s after %lld steps: %s\n", runStatusName(r.status), static_cast<long long>(r.steps),
              r.message.c_str());
  ASSERT_EQ(r.status, RunStatus::BlewUp) << r.message;
  EXPECT_NE(r.message.find("p R / kn = 10"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("lower the pressure or raise kn"), std::string::npos) << r.message;
  EXPECT_EQ(r.message.find("dtFactor"), std::string::npos) << r.message;
  EXPECT_TRUE(test::stateFinite(sim.state()));
}

}  // namespace
}  // namespace elaston
