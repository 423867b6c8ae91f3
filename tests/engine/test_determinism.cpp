// Determinism: the trajectory depends on the configuration (lanes included), never on the threads
// that execute the lanes; a run repeats bit for bit; a saved state continues bit for bit.
#include <gtest/gtest.h>

#include "elaston/executor.h"
#include "elaston/simulation.h"
#include "engine_test_support.h"
#include "pipeline/parallel/thread_pool.h"

namespace elaston {
namespace {

SimulationConfig relaxingConfig(int lanes, double mu, Relaxation method = Relaxation::Fire) {
  SimulationConfig cfg;
  cfg.walls.setHydrostatic(2.0);
  cfg.material.mu = mu;
  cfg.relaxation.method = method;
  cfg.integration.lanes = lanes;
  return cfg;
}

std::uint64_t runHash(const Sample& s, const SimulationConfig& cfg, Executor* ex, std::int64_t steps) {
  Simulation sim(s, cfg, 1);
  sim.setExecutor(ex);
  const RunResult r = sim.advance(steps);
  EXPECT_EQ(r.status, RunStatus::Running) << r.message;
  return sim.stateHash();
}

// Proves: with a fixed lane count the result is the same bit for bit on one thread (SerialExecutor)
// and on a ThreadPool of 2, and the same again on a second identical run: 3000 steps of a sample
// collapsing under its walls (frictionless and frictional mu = 0.5; FIRE and FIRE 2.0), lanes 2 and 4.
TEST(Determinism, SameHashOnSerialExecutorAndThreadPoolAndOnRepeat) {
  const Sample s = test::hcpCube(6, 0.8, 4);
  SerialExecutor serial;
  ThreadPool pool(2);
  for (Relaxation method : {Relaxation::Fire, Relaxation::Fire2})
    for (double mu : {0.0, 0.5})
      for (int lanes : {2, 4}) {
        const auto cfg = relaxingConfig(lanes, mu, method);
        const std::uint64_t a = runHash(s, cfg, &serial, 3000);
        const std::uint64_t b = runHash(s, cfg, &pool, 3000);
        const std::uint64_t c = runHash(s, cfg, &serial, 3000);
        EXPECT_EQ(a, b) << relaxationName(method) << " serial vs pool, mu = " << mu << ", lanes = " << lanes;
        EXPECT_EQ(a, c) << relaxationName(method) << " repeat, mu = " << mu << ", lanes = " << lanes;
        if (lanes == 2) {
          EXPECT_EQ(b, runHash(s, cfg, &pool, 3000)) << "repeat on the pool, mu = " << mu;
          EXPECT_EQ(a, runHash(s, cfg, nullptr, 3000)) << "no executor (serial), mu = " << mu;
        }
      }
}

// Proves: the hash sees the state: another seed of the sample, one more step or another lane count
// (a different summation order) or FIRE 2.0 instead of FIRE gives another hash, so the equalities
// above are not vacuous.
TEST(Determinism, HashDistinguishesDifferentRuns) {
  const Sample s = test::hcpCube(6, 0.8, 4);
  const auto cfg = relaxingConfig(2, 0.0);
  const std::uint64_t a = runHash(s, cfg, nullptr, 2000);
  EXPECT_NE(a, runHash(s, cfg, nullptr, 2001));
  EXPECT_NE(a, runHash(test::hcpCube(6, 0.8, 5), cfg, nullptr, 2000));
  EXPECT_NE(a, runHash(s, relaxingConfig(3, 0.0), nullptr, 2000));
  EXPECT_NE(a, runHash(s, relaxingConfig(2, 0.0, Relaxation::Fire2), nullptr, 2000));
}

// Proves: with one lane the Verlet skin is a pure speed setting. A tiny skin (a rebuild every step or
// two) and a huge one (lists several diameters deep, rebuilt rarely) give the default's trajectory bit
// for bit on a collapsing sample, frictionless and frictional: the lists never miss a contact (a missed
// or late one changes the forces), their rows are sorted by index (so touching pairs add in the same
// order) and pairs that do not touch add nothing. The sphere order is sorted on cells that do not
// depend on the skin, else the sums would come in another order.
TEST(Determinism, TheSkinChangesTheSpeedNotTheTrajectory) {
  const Sample s = test::hcpCube(6, 0.8, 4);
  for (double mu : {0.0, 0.5}) {
    auto cfg = relaxingConfig(1, mu);
    const std::uint64_t ref = runHash(s, cfg, nullptr, 3000);
    for (double skin : {0.005, 0.03, 0.5, 2.0}) {
      cfg.integration.skin = skin;
      Simulation sim(s, cfg, 1);
      ASSERT_EQ(sim.advance(3000).status, RunStatus::Running);
      EXPECT_EQ(sim.stateHash(), ref) << "skin " << skin << ", mu = " << mu;
      // The settings are far apart: 78-664 builds against 1 (measured).
      if (skin == 0.005) {
        EXPECT_GT(sim.state().list.builds, 50) << "mu = " << mu;
      }
      if (skin == 2.0) {
        EXPECT_LE(sim.state().list.builds, 2) << "mu = " << mu;
      }
    }
  }
}

// Proves: the arithmetic of this build is the arithmetic the values below were taken with. 2,000 steps
// of a sample collapsing under its walls (FIRE, frictionless and mu = 0.5, one lane and two) end on the
// committed state hashes. The trajectory multiplies every rounding difference, so a build flag that
// changes how the engine's floating point is evaluated fails here: -ffast-math (reassociation,
// reciprocals), fused multiply-add contraction (-ffp-contract=fast with -march=x86-64-v3 or native;
// elaston_fastmath sets -ffp-contract=off), x87 arithmetic, or another libm's pow/exp/log (the engine
// calls them for masses and dashpots). So does any change of the engine's results: when one is meant,
// take the new values from this test's failure message and say why in the commit. The hash reads the
// doubles' bytes in memory order (little-endian platforms). Measured: an engine built with -ffast-math,
// or with -march=x86-64-v3 -ffp-contract=fast, fails all four (test_golden's files still hold there).
TEST(Determinism, PinnedStateHashOfAShortTrajectory) {
  const Sample s = test::hcpCube(6, 0.8, 4);
  struct Pinned {
    double mu;
    int lanes;
    std::uint64_t hash;
  };
  const Pinned pinned[] = {{0.0, 1, 15858973132673266574ull},
                           {0.0, 2, 12510310001173646634ull},
                           {0.5, 1, 4753705657073424825ull},
                           {0.5, 2, 10017653490281413620ull}};
  for (const Pinned& p : pinned)
    EXPECT_EQ(runHash(s, relaxingConfig(p.lanes, p.mu), nullptr, 2000), p.hash)
        << "mu = " << p.mu << ", lanes = " << p.lanes << ": the trajectory's arithmetic changed";
}

struct RestoreCase {
  const char* name;
  Relaxation method;
  double mu;
  Polydispersity poly;
  double restitution;
};

class SaveRestore : public ::testing::TestWithParam<RestoreCase> {};

// Proves: saveState at step k, run on to step n, restoreState, run to n again: bit-identical hash; the
// same when the saved state is restored into a new Simulation built from the same sample. For each
// relaxation method, with friction, and with polydisperse spheres (whose derived quantities -- mean
// mass, viscous coefficient, dashpot from a restitution -- must be rebuilt exactly from the state).
TEST_P(SaveRestore, RestoredRunContinuesBitForBit) {
  const RestoreCase& c = GetParam();
  SampleSpec spec;
  spec.lx = spec.ly = spec.lz = 6;
  spec.keep = 0.8;
  spec.seed = 4;
  spec.poly = c.poly;
  spec.polyWidth = c.poly == Polydispersity::None ? 0.0 : 0.2;
  const Sample s = buildHcpSample(spec);
  auto cfg = relaxingConfig(2, c.mu, c.method);
  cfg.material.restitution = c.restitution;
  cfg.integration.checkpointInterval = 700;  // checkpoints inside the run, too
  Simulation sim(s, cfg, 4);
  ASSERT_EQ(sim.advance(1000).status, RunStatus::Running);
  const State saved = sim.saveState();
  ASSERT_EQ(sim.advance(2000).status, RunStatus::Running);
  const std::uint64_t h1 = sim.stateHash();
  const Observables o1 = sim.observables();
  sim.restoreState(saved);
  EXPECT_EQ(sim.state().step, 1000);
  ASSERT_EQ(sim.advance(2000).status, RunStatus::Running);
  EXPECT_EQ(sim.stateHash(), h1) << c.name << ": restored run diverged";
  EXPECT_EQ(sim.observables().energy.wallWork, o1.energy.wallWork);

  Simulation fresh(s, cfg, 4);
  fresh.restoreState(saved);
  ASSERT_EQ(fresh.advance(2000).status, RunStatus::Running);
  EXPECT_EQ(fresh.stateHash(), h1) << c.name << ": restored into a new simulation, diverged";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SaveRestore,
    ::testing::Values(RestoreCase{"Dashpot", Relaxation::Dashpot, 0.0, Polydispersity::None, 0.0},
                      RestoreCase{"Viscous", Relaxation::Viscous, 0.0, Polydispersity::None, 0.0},
                      RestoreCase{"Local", Relaxation::Local, 0.0, Polydispersity::None, 0.0},
                      RestoreCase{"Fire", Relaxation::Fire, 0.0, Polydispersity::None, 0.0},
                      RestoreCase{"FireFriction", Relaxation::Fire, 0.5, Polydispersity::None, 0.0},
                      RestoreCase{"Fire2", Relaxation::Fire2, 0.0, Polydispersity::None, 0.0},
                      RestoreCase{"Fire2Friction", Relaxation::Fire2, 0.5, Polydispersity::None, 0.0},
                      RestoreCase{"PolyFire", Relaxation::Fire, 0.0, Polydispersity::Uniform, 0.0},
                      RestoreCase{"PolyViscous", Relaxation::Viscous, 0.0, Polydispersity::Uniform, 0.0},
                      RestoreCase{"PolyRestitution", Relaxation::Dashpot, 0.0, Polydispersity::Lognormal,
                                  0.5}),
    [](const ::testing::TestParamInfo<RestoreCase>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace elaston
