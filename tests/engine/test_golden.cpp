// Golden reference files (tests/engine/golden/, format in golden_file.h and at the top of each file): a
// committed relaxed packing (121 spheres; 115 with friction), loaded into the engine, must give the committed
// contact forces, net forces and torques, Love-Weber stress, wall forces and energies, frictionless and with
// friction (mu = 0.5). Three frames per file: at rest (the spring law and the geometry alone), with
// committed velocities set (the dashpots), and after a fixed number of steps from there (the tangential
// springs, their Coulomb limit and the integrator).
//
// Tolerances, relative to the largest magnitude of the compared group (a net force, a stress component
// or an overlap is a difference of terms that cancel, so its own magnitude is no scale):
//  - frames rest and moving, 1e-12. The overlap r_a + r_b - |x_a - x_b| is ~1e-3 and computed from
//    numbers ~1, so one rounding of |x_a - x_b| (1.1e-16) is ~1e-13 of the largest overlap, and so of
//    the forces and energies that follow from it. A legitimate change of the engine's arithmetic (another
//    summation order, another rounding of a formula) moves the values by a few such roundings; moving
//    every committed x coordinate by one ulp (up to 8.9e-16 at x ~ 5) moved them by at most 5e-13
//    (measured). A change of the law is larger: Kn or Gn off by 1e-10 is caught (tested below).
//  - frame stepped, 1e-11: 200 steps carry those differences along the trajectory; the one-ulp shift
//    above grew to at most 1.5e-12 in the stepped frame (measured, frictionless 9e-13), while Kn, Gn or
//    mu off by 1e-10 still fail it.
//  - contact sets and contact counts: exact (a contact that appears or vanishes is a failure).
// This build reproduces the files bit for bit (the figures printed as "max deviation" are 0). Builds
// whose arithmetic differs stay inside the tolerances while test_determinism's pinned hashes fail
// (measured): with -ffast-math the deviations were at most 4.2e-14 (rest, moving) and 1.3e-12
// (stepped); with fused multiply-adds (-march=x86-64-v3 -ffp-contract=fast) 3.4e-14 and 1.2e-12.
//
// Regenerate (after a deliberate change of the engine's results, with the reason in the commit):
//   ELASTON_REGENERATE_GOLDEN=1 ctest --test-dir build/release -R Golden        (frames, same packing)
//   ELASTON_REGENERATE_GOLDEN=packing ctest --test-dir build/release -R Golden  (the packing as well)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <utility>

#include "elaston/simulation.h"
#include "engine_test_support.h"
#include "golden_file.h"

#ifndef ELASTON_GOLDEN_DIR
#error "ELASTON_GOLDEN_DIR (the source folder of the golden files) must be defined by the build"
#endif

namespace elaston {
namespace {

using test::GoldenConfig;
using test::GoldenFile;
using test::GoldenFrame;

struct GoldenCase {
  const char* name;  ///< file tests/engine/golden/<name>.txt
  double mu, gtOverGn;
  std::uint64_t seed;  ///< of the thinned HCP sample the packing is relaxed from
};
constexpr GoldenCase kFrictionless{"frictionless", 0.0, 0.0, 11};
constexpr GoldenCase kFrictional{"frictional", 0.5, 0.5, 12};

constexpr double kPressure = 10;     ///< hydrostatic stress the packing is relaxed under (p R / kn = 5e-4)
constexpr double kShearRate = 0.05;  ///< velocity field of frame "moving", per unit distance from the centre
constexpr double kDt = 5e-4;
constexpr std::int64_t kSteps = 200;

std::string goldenPath(const GoldenCase& c) {
  return std::string(ELASTON_GOLDEN_DIR) + "/" + c.name + ".txt";
}

std::string regenerateMode() {
  const char* v = std::getenv("ELASTON_REGENERATE_GOLDEN");
  return v ? std::string(v) : std::string();
}

/// The packing: a thinned HCP cube of side 5 (150 sites, 80 % kept) relaxed by FIRE under kPressure with
/// stress-controlled walls and the case's friction; the velocities of frame "moving" a shear and rotation
/// field about the centre.
GoldenFile buildPacking(const GoldenCase& c) {
  const Sample s = test::hcpCube(5, 0.8, c.seed);
  SimulationConfig cfg;
  cfg.walls.setHydrostatic(kPressure);
  cfg.material.mu = c.mu;
  Simulation sim(s, cfg, c.seed);
  const RunResult r = sim.relax();
  if (r.status != RunStatus::Converged)
    throw std::runtime_error(std::string("the golden packing did not relax: ") + runStatusName(r.status));
  GoldenFile g;
  g.comment = "## " + std::string(c.name) + ": test::hcpCube(5, 0.8, seed " + std::to_string(c.seed) +
              "), relaxed by FIRE under p = " + text::shortest(kPressure) +
              " (stress-controlled walls, mu = " + text::shortest(c.mu) + "), " + std::to_string(r.steps) +
              " steps.\n";
  const State& st = sim.state();
  const auto N = st.x.size();
  g.positions.resize(N);
  g.radii.resize(N);
  g.velocities.resize(N);
  for (std::size_t k = 0; k < N; ++k) {
    const auto i = static_cast<std::size_t>(st.id[k]);
    g.positions[i] = st.x[k];
    g.radii[i] = st.radius[k];
  }
  g.walls = st.walls.position;
  const Vec3 mid{(g.walls[0] + g.walls[1]) / 2, (g.walls[2] + g.walls[3]) / 2, (g.walls[4] + g.walls[5]) / 2};
  for (std::size_t i = 0; i < N; ++i) {
    const Vec3 d = g.positions[i] - mid;
    g.velocities[i] = Vec3{d.z, 0.5 * d.x, -0.25 * d.y} * kShearRate;
  }
  GoldenConfig& gc = g.config;
  gc.kn = cfg.material.kn;
  gc.gn = cfg.material.gn;
  gc.mu = c.mu;
  gc.ktOverKn = cfg.material.ktOverKn;
  gc.gtOverGn = c.gtOverGn;
  gc.wallKn = cfg.material.wallKn;
  gc.density = cfg.material.density;
  gc.dt = kDt;
  gc.steps = kSteps;
  return g;
}

SimulationConfig configOf(const GoldenConfig& c) {
  SimulationConfig cfg;
  cfg.material.kn = c.kn;
  cfg.material.gn = c.gn;
  cfg.material.mu = c.mu;
  cfg.material.ktOverKn = c.ktOverKn;
  cfg.material.gtOverGn = c.gtOverGn;
  cfg.material.wallKn = c.wallKn;
  cfg.material.density = c.density;
  cfg.walls.mode = WallMode::Fixed;
  cfg.relaxation.method = Relaxation::Dashpot;
  cfg.integration.dt = c.dt;
  cfg.integration.lanes = 1;
  return cfg;
}

GoldenFrame capture(const Simulation& sim, const std::string& name) {
  GoldenFrame f;
  f.name = name;
  auto contacts = sim.elastons();
  std::sort(contacts.begin(), contacts.end(),
            [](const Elaston& p, const Elaston& q) { return std::pair(p.a, p.b) < std::pair(q.a, q.b); });
  for (const Elaston& e : contacts)
    f.contacts.push_back(
        {e.a, e.b, e.overlap, e.normalForce, e.tangentialForce, e.energy, e.normal * e.normalForce});
  const State& st = sim.state();
  f.forces.resize(st.x.size());
  for (std::size_t k = 0; k < st.x.size(); ++k) {
    auto& out = f.forces[static_cast<std::size_t>(st.id[k])];
    out.id = st.id[k];
    out.force = st.f[k];
    if (sim.frictional()) out.torque = st.torque[k];
  }
  const Observables o = sim.observables();
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) f.stress[3 * p + q] = o.stress[p][q];
  f.wallForce = st.walls.force;
  f.contactCount = o.contacts;
  f.wallContactCount = o.wallContacts;
  f.elasticNormal = o.energy.elasticNormal;
  f.elasticTangential = o.energy.elasticTangential;
  f.kineticSpheres = o.energy.kineticSpheres;
  f.dashpot = o.energy.dashpot;
  f.friction = o.energy.friction;
  return f;
}

/// Loads the file's packing into a new simulation and evaluates the three frames.
std::vector<GoldenFrame> evaluate(const GoldenFile& g, const SimulationConfig& cfg) {
  Sample s;
  s.positions = g.positions;
  s.radii = g.radii;
  s.box.lo = {g.walls[0], g.walls[2], g.walls[4]};
  s.box.hi = {g.walls[1], g.walls[3], g.walls[5]};
  Simulation sim(s, cfg, 1);
  std::vector<GoldenFrame> frames;
  frames.push_back(capture(sim, "rest"));
  sim.setVelocities(g.velocities);
  frames.push_back(capture(sim, "moving"));
  const RunResult r = sim.advance(g.config.steps);
  if (r.status != RunStatus::Running) throw std::runtime_error("the golden steps ended early: " + r.message);
  frames.push_back(capture(sim, "stepped"));
  return frames;
}

/// Compares values group by group against tol times the group's largest reference magnitude, keeping
/// the worst deviation and the first few failures by name.
class Comparison {
 public:
  explicit Comparison(double tol) : tol_(tol) {}
  void group(const std::string& what,
             const std::vector<std::pair<std::string, std::pair<double, double>>>& v) {
    double scale = 0;
    for (const auto& [name, ab] : v) scale = std::max(scale, std::abs(ab.second));
    if (scale == 0) scale = 1;  // an all-zero reference (no torque without friction) must stay zero
    for (const auto& [name, ab] : v) {
      const double dev = std::abs(ab.first - ab.second) / scale;
      maxDev_ = std::max(maxDev_, std::isnan(dev) ? INFINITY : dev);
      if (!(dev <= tol_))
        fail(what + " " + name + ": " + text::exact(ab.first) + ", expected " + text::exact(ab.second) +
             " (deviation " + text::shortest(dev) + " of the scale " + text::shortest(scale) + ")");
    }
  }
  void fail(const std::string& msg) {
    if (++failures_ <= 8) messages_ += "  " + msg + "\n";
  }
  int failures() const { return failures_; }
  double maxDeviation() const { return maxDev_; }
  const std::string& messages() const { return messages_; }

 private:
  double tol_;
  double maxDev_ = 0;
  int failures_ = 0;
  std::string messages_;
};

using Values = std::vector<std::pair<std::string, std::pair<double, double>>>;

void compareFrame(const GoldenFrame& got, const GoldenFrame& ref, Comparison& cmp) {
  std::map<std::pair<std::int64_t, std::int64_t>, const test::GoldenContact*> mine;
  for (const auto& e : got.contacts) mine[{e.a, e.b}] = &e;
  Values overlap, fn, ft, energy, fvec, force, torque;
  double fnMax = 0;
  for (const auto& r : ref.contacts) {
    fnMax = std::max(fnMax, std::abs(r.fn));
    const std::string id = text::format("(%lld, %lld)", r.a, r.b);
    const auto it = mine.find({r.a, r.b});
    if (it == mine.end()) {
      cmp.fail("contact " + id + " is missing");
      continue;
    }
    const auto& e = *it->second;
    mine.erase(it);
    overlap.push_back({id, {e.overlap, r.overlap}});
    fn.push_back({id, {e.fn, r.fn}});
    ft.push_back({id, {e.ft, r.ft}});
    energy.push_back({id, {e.energy, r.energy}});
    for (int a = 0; a < 3; ++a) fvec.push_back({text::format("%s[%d]", id, a), {e.force[a], r.force[a]}});
  }
  for (const auto& [key, e] : mine)
    cmp.fail(text::format("contact (%lld, %lld) is not in the file", key.first, key.second));
  cmp.group("overlap", overlap);
  cmp.group("Fn", fn);
  cmp.group("Ft", ft);
  cmp.group("energy", energy);
  cmp.group("normal force vector", fvec);
  if (got.forces.size() != ref.forces.size()) cmp.fail("sphere count differs");
  // Net forces and torques cancel: their scale is the contact force (and its lever arm, a radius ~ 0.5).
  const std::size_t n = std::min(got.forces.size(), ref.forces.size());
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) {
      const std::string id = text::format("%zu[%d]", i, a);
      force.push_back({id, {got.forces[i].force[a], ref.forces[i].force[a]}});
      torque.push_back({id, {got.forces[i].torque[a], ref.forces[i].torque[a]}});
    }
  force.push_back({"(contact force scale)", {fnMax, fnMax}});
  torque.push_back({"(contact torque scale)", {0.5 * fnMax, 0.5 * fnMax}});
  cmp.group("net force on sphere", force);
  cmp.group("net torque on sphere", torque);
  Values stress, walls;
  for (int k = 0; k < 9; ++k) stress.push_back({std::to_string(k), {got.stress[k], ref.stress[k]}});
  for (int w = 0; w < 6; ++w) walls.push_back({std::to_string(w), {got.wallForce[w], ref.wallForce[w]}});
  cmp.group("stress", stress);
  cmp.group("wall force", walls);
  if (got.contactCount != ref.contactCount) cmp.fail("sphere-sphere contact count differs");
  if (got.wallContactCount != ref.wallContactCount) cmp.fail("sphere-wall contact count differs");
  const double eScale = ref.elasticNormal + ref.elasticTangential;
  cmp.group("elastic energy", {{"normal", {got.elasticNormal, ref.elasticNormal}},
                               {"tangential", {got.elasticTangential, ref.elasticTangential}},
                               {"(scale)", {eScale, eScale}}});
  cmp.group("kinetic energy", {{"spheres", {got.kineticSpheres, ref.kineticSpheres}}});
  const double dScale = ref.dashpot + ref.friction;
  cmp.group("dissipated energy", {{"dashpot", {got.dashpot, ref.dashpot}},
                                  {"friction", {got.friction, ref.friction}},
                                  {"(scale)", {dScale, dScale}}});
}

double toleranceOf(const std::string& frame) {
  return frame == "stepped" ? 1e-11 : 1e-12;
}

/// Compares every frame; returns the failures (empty when all agree) and prints the worst deviations.
std::string compareAll(const std::vector<GoldenFrame>& got, const GoldenFile& ref) {
  std::string out;
  if (got.size() != ref.frames.size())
    return "the file has " + std::to_string(ref.frames.size()) + " frames, not 3";
  for (std::size_t k = 0; k < got.size(); ++k) {
    Comparison cmp(toleranceOf(ref.frames[k].name));
    if (got[k].name != ref.frames[k].name) cmp.fail("frame " + ref.frames[k].name + " is out of order");
    compareFrame(got[k], ref.frames[k], cmp);
    test::report("golden." + ref.frames[k].name + ".maxDeviation", cmp.maxDeviation());
    if (cmp.failures() > 0)
      out += "frame " + ref.frames[k].name + ": " + std::to_string(cmp.failures()) +
             " values off (tolerance " + text::shortest(toleranceOf(ref.frames[k].name)) + ")\n" +
             cmp.messages();
  }
  return out;
}

/// The committed file, or, when ELASTON_REGENERATE_GOLDEN is set, a file rewritten from this engine.
GoldenFile loadOrRegenerate(const GoldenCase& c) {
  const std::string path = goldenPath(c), mode = regenerateMode();
  if (!mode.empty()) {
    if (mode != "1" && mode != "packing")
      throw std::runtime_error("ELASTON_REGENERATE_GOLDEN = '" + mode + "'; accepted: 1 (frames) or packing");
    GoldenFile g =
        mode == "packing" || !std::filesystem::exists(path) ? buildPacking(c) : test::readGolden(path);
    g.frames = evaluate(g, configOf(g.config));
    test::writeGolden(path, g);
    std::printf("[ golden   ] rewrote %s\n", path.c_str());
  }
  if (!std::filesystem::exists(path))
    throw std::runtime_error(path + " is missing; ELASTON_REGENERATE_GOLDEN=packing writes it");
  return test::readGolden(path);
}

void checkCase(const GoldenCase& c) {
  const GoldenFile g = loadOrRegenerate(c);
  ASSERT_EQ(g.frames.size(), 3u);
  ASSERT_EQ(g.config.mu, c.mu) << "the file is not the " << c.name << " case";
  ASSERT_GE(g.frames[0].contactCount, 150) << "the packing is not a packing";
  const std::string failures = compareAll(evaluate(g, configOf(g.config)), g);
  EXPECT_TRUE(failures.empty()) << goldenPath(c) << " disagrees with this engine:\n" << failures;
}

// Proves: the frictionless packing gives the committed spring forces (rest), dashpot forces (moving)
// and forces after 200 steps (stepped), net forces, stress, wall forces and energies.
TEST(Golden, FrictionlessPackingMatchesTheCommittedReference) {
  checkCase(kFrictionless);
}

// Proves: the same with friction (mu = 0.5, tangential dashpot 0.5 Gn): the tangential springs and
// dashpots, the torques, and the Coulomb limit: contacts slid during the steps (the stepped frame's
// friction dissipation is positive, checked).
TEST(Golden, FrictionalPackingMatchesTheCommittedReference) {
  checkCase(kFrictional);
  const GoldenFile g = test::readGolden(goldenPath(kFrictional));
  EXPECT_GT(g.frames[2].friction, 0) << "nothing slid: the file does not test the Coulomb limit";
  EXPECT_GT(g.frames[2].elasticTangential, 0) << "no tangential spring is loaded";
}

// Proves: the comparison is not vacuous. Kn off by 1e-10 fails every frame; Gn off by 1e-10 leaves
// the rest frame (no velocities, no dashpot force) in agreement and fails the two others; mu off by
// 1e-10 changes only the frictional stepped frame, where contacts slide.
TEST(Golden, ASmallChangeOfTheLawIsCaught) {
  const GoldenFile g = test::readGolden(goldenPath(kFrictionless));
  auto frameFails = [&](const SimulationConfig& cfg, const GoldenFile& file) {
    const auto got = evaluate(file, cfg);
    std::vector<bool> fails;
    for (std::size_t k = 0; k < got.size(); ++k) {
      Comparison cmp(toleranceOf(file.frames[k].name));
      compareFrame(got[k], file.frames[k], cmp);
      fails.push_back(cmp.failures() > 0);
    }
    return fails;
  };
  SimulationConfig kn = configOf(g.config);
  kn.material.kn *= 1 + 1e-10;
  EXPECT_EQ(frameFails(kn, g), (std::vector<bool>{true, true, true}));
  SimulationConfig gn = configOf(g.config);
  gn.material.gn *= 1 + 1e-10;
  EXPECT_EQ(frameFails(gn, g), (std::vector<bool>{false, true, true}));
  const GoldenFile f = test::readGolden(goldenPath(kFrictional));
  SimulationConfig mu = configOf(f.config);
  mu.material.mu *= 1 + 1e-10;
  EXPECT_EQ(frameFails(mu, f), (std::vector<bool>{false, false, true}));
}

}  // namespace
}  // namespace elaston
