// Observables of a relaxed letter sample (L = 10, keep 0.8, p R / Kn = 1e-4): physical ranges, and
// every derived number recomputed independently from the elastons and the state.
#include <gtest/gtest.h>

#include "elaston/simulation.h"
#include "engine_test_support.h"

namespace elaston {
namespace {

using test::report;

// Rattlers as documented: spheres with fewer than `threshold` contacts (walls included), removed
// iteratively. Returns the flags (sample-id order) and the contact count of each non-rattler.
std::vector<char> rattlersOf(const std::vector<Elaston>& el, std::size_t N, std::vector<int>& count,
                             int threshold = 4) {
  std::vector<char> rattler(N, 0);
  for (bool changed = true; changed;) {
    changed = false;
    count.assign(N, 0);
    for (const auto& e : el) {
      const auto a = static_cast<std::size_t>(e.a);
      if (rattler[a] || (e.b >= 0 && rattler[static_cast<std::size_t>(e.b)])) continue;
      ++count[a];
      if (e.b >= 0) ++count[static_cast<std::size_t>(e.b)];
    }
    for (std::size_t i = 0; i < N; ++i)
      if (!rattler[i] && count[i] < threshold) rattler[i] = 1, changed = true;
  }
  return rattler;
}

class RelaxedLetterSample : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    SimulationConfig cfg;
    cfg.walls.setHydrostatic(1e-4 * cfg.material.kn / 0.5);
    sim_ = new Simulation(test::hcpCube(10, 0.8, 1), cfg, 1);
    result_ = new RunResult(sim_->relax());
  }
  static void TearDownTestSuite() {
    delete sim_;
    delete result_;
    sim_ = nullptr;
    result_ = nullptr;
  }
  static Simulation* sim_;
  static RunResult* result_;
};
Simulation* RelaxedLetterSample::sim_ = nullptr;
RunResult* RelaxedLetterSample::result_ = nullptr;

// Proves: the relaxed letter sample is a plausible granular packing: converged, packing fraction in
// 0.55 .. 0.65, coordination 4.5 .. 6.5 (thinned HCP keeps order: physics.md quotes 4.9 .. 5.7 and
// 0.58 .. 0.61 from other codes), rattlers present and counted, the non-rattlers with >= 4 contacts.
TEST_F(RelaxedLetterSample, PackingFractionCoordinationAndRattlersAreSane) {
  const Observables& o = result_->final;
  report("letter.steps", static_cast<double>(result_->steps));
  report("letter.seconds", result_->wallSeconds);
  report("letter.spheres", static_cast<double>(o.spheres));
  report("letter.packingFraction", o.packingFraction);
  report("letter.coordination", o.coordination);
  report("letter.rattlers", static_cast<double>(o.rattlers));
  report("letter.coordinationNonRattler", o.coordinationNonRattler);
  ASSERT_EQ(result_->status, RunStatus::Converged) << result_->message;
  ASSERT_TRUE(test::observablesSane(o));
  EXPECT_GT(o.packingFraction, 0.55);
  EXPECT_LT(o.packingFraction, 0.65);
  EXPECT_GT(o.coordination, 4.5);
  EXPECT_LT(o.coordination, 6.5);
  EXPECT_GT(o.rattlers, 0);
  EXPECT_LT(o.rattlers, o.spheres / 5);
  EXPECT_GE(o.coordinationNonRattler, 4.0);
}

// Proves: rattlers are what the documentation says -- spheres left with fewer than 4 contacts (walls
// included) after removing rattlers iteratively -- recomputed here from the elastons, together with
// the coordination of the non-rattlers and the contact counts.
TEST_F(RelaxedLetterSample, RattlersAndCountsRecomputedFromElastons) {
  const Observables& o = result_->final;
  const auto el = sim_->elastons();
  const auto N = static_cast<std::size_t>(o.spheres);
  std::int64_t sphereContacts = 0, wallContacts = 0;
  for (const auto& e : el) (e.b >= 0 ? sphereContacts : wallContacts)++;
  EXPECT_EQ(sphereContacts, o.contacts);
  EXPECT_EQ(wallContacts, o.wallContacts);
  EXPECT_DOUBLE_EQ(o.coordination, 2.0 * static_cast<double>(sphereContacts) / static_cast<double>(N));
  std::vector<int> count;
  const auto rattler = rattlersOf(el, N, count);
  std::int64_t nr = 0, sum = 0;
  for (std::size_t i = 0; i < N; ++i) rattler[i] ? ++nr : sum += count[i];
  EXPECT_EQ(nr, o.rattlers);
  EXPECT_NEAR(o.coordinationNonRattler,
              static_cast<double>(sum) / static_cast<double>(static_cast<std::int64_t>(N) - nr), 1e-12);
}

// Proves: each elaston's energy is 1/2 kn overlap^2 (walls: the same kn), the energies sum to
// energy.elasticNormal, the geometry of each contact is consistent (unit normal along the branch,
// |branch| = r_a + r_b - overlap, walls: the branch along the wall's axis), and at rest the normal
// force is the spring force kn overlap (the dashpot share vanishes with the velocities).
TEST_F(RelaxedLetterSample, ElastonEnergiesAreHalfKnOverlapSquaredAndSumToTheLedger) {
  const Observables& o = result_->final;
  const auto snap = sim_->snapshot();
  const double kn = sim_->config().material.kn;
  double sum = 0, maxDashShare = 0;
  for (const auto& e : snap->elastons) {
    ASSERT_GT(e.overlap, 0);
    EXPECT_NEAR(e.energy, 0.5 * kn * e.overlap * e.overlap, 1e-12 * e.energy);
    sum += e.energy;
    EXPECT_NEAR(norm(e.normal), 1.0, 1e-12);
    const double ra = snap->radii[static_cast<std::size_t>(e.a)];
    if (e.b >= 0) {
      const double rb = snap->radii[static_cast<std::size_t>(e.b)];
      EXPECT_NEAR(norm(e.branch), ra + rb - e.overlap, 1e-12);
      EXPECT_NEAR(dot(e.normal, e.branch), norm(e.branch), 1e-12);
      const Vec3 d =
          snap->positions[static_cast<std::size_t>(e.a)] - snap->positions[static_cast<std::size_t>(e.b)];
      EXPECT_NEAR(norm(d - e.branch), 0, 1e-12);
    } else {
      EXPECT_GE(e.b, -6);
      const int axis = wallAxis(static_cast<int>(-1 - e.b));
      EXPECT_NEAR(std::abs(e.branch[axis]), ra - e.overlap, 1e-12);
      EXPECT_NEAR(std::abs(e.normal[axis]), 1.0, 0);
    }
    maxDashShare = std::max(maxDashShare, std::abs(e.normalForce - kn * e.overlap) / o.meanContactForce);
  }
  report("letter.elastons", static_cast<double>(snap->elastons.size()));
  report("letter.meanElastonEnergy", sum / static_cast<double>(snap->elastons.size()));
  report("letter.maxDashpotShareOverMeanForce", maxDashShare);
  EXPECT_NEAR(sum, o.energy.elasticNormal, 1e-12 * sum);
  EXPECT_NEAR(snap->observables.energy.elasticNormal, o.energy.elasticNormal, 1e-12 * sum);
  EXPECT_LT(maxDashShare, 1e-2);
}

// Proves: the scalar observables are what their documentation says, recomputed from the snapshot and
// the state: Love-Weber stress (1/V) sum f n (x) l, its mean, packing fraction, wall stresses (force on
// the wall / face area), mean contact force, unbalanced-force ratio, and the kinetic-energy ratio of
// the load-bearing spheres and walls (the rattlers' kinetic energy left out and reported apart).
TEST_F(RelaxedLetterSample, ScalarObservablesRecomputed) {
  const auto snap = sim_->snapshot();
  const Observables& o = snap->observables;
  std::array<std::array<double, 3>, 3> lw{};
  std::array<double, 6> wallForce{};
  double sumF = 0;
  for (const auto& e : snap->elastons) {
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q) lw[p][q] += e.normalForce * e.normal[p] * e.branch[q] / o.volume;
    sumF += std::abs(e.normalForce);
    if (e.b < 0) wallForce[static_cast<std::size_t>(-1 - e.b)] += e.normalForce;
  }
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) EXPECT_NEAR(o.stress[p][q], lw[p][q], 1e-12 * o.meanStress);
  EXPECT_NEAR(o.meanStress, (lw[0][0] + lw[1][1] + lw[2][2]) / 3, 1e-12 * o.meanStress);
  EXPECT_NEAR(o.meanContactForce, sumF / static_cast<double>(snap->elastons.size()),
              1e-12 * o.meanContactForce);
  EXPECT_NEAR(o.volume, o.box.volume(), 1e-12 * o.volume);
  double vs = 0;
  for (double r : snap->radii) vs += 4.0 / 3.0 * M_PI * r * r * r;
  EXPECT_NEAR(o.packingFraction, vs / o.volume, 1e-12);
  const Vec3 L = o.box.size();
  for (int w = 0; w < 6; ++w) {
    const int a = wallAxis(w);
    const double area = L[(a + 1) % 3] * L[(a + 2) % 3];
    EXPECT_NEAR(o.wallStress[w], wallForce[static_cast<std::size_t>(w)] / area, 1e-3 * o.wallStress[w])
        << wallName(w);
  }
  const State& st = sim_->state();
  double net = 0;
  for (const Vec3& f : st.f) net += norm(f);
  EXPECT_NEAR(o.unbalancedForce, net / static_cast<double>(st.f.size()) / o.meanContactForce,
              1e-12 * o.unbalancedForce);
  // kineticRatio leaves out the rattlers' kinetic energy (they carry no load), reported apart.
  std::vector<int> count;
  const auto rattler = rattlersOf(snap->elastons, st.x.size(), count);
  double keRattlers = 0;
  for (std::size_t k = 0; k < st.x.size(); ++k)
    if (rattler[static_cast<std::size_t>(st.id[k])]) keRattlers += 0.5 * norm2(st.v[k]) / st.invMass[k];
  EXPECT_NEAR(o.kineticRattlers, keRattlers, 1e-12 * o.energy.kinetic());
  EXPECT_NEAR(o.kineticRatio, (o.energy.kinetic() - keRattlers) / o.energy.elastic(), 1e-9 * o.kineticRatio);
  report("letter.kineticRattlersOverTotal", keRattlers / o.energy.kinetic());
  // Snapshot positions are in sample-id order.
  for (std::size_t k = 0; k < st.x.size(); ++k)
    EXPECT_EQ(snap->positions[static_cast<std::size_t>(st.id[k])], st.x[k]);
}

}  // namespace
}  // namespace elaston
