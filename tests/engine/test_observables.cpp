// Observables of a hand-built row of three spheres against answers worked out by hand, and of a relaxed
// letter sample (L = 10, keep 0.8, p R / Kn = 1e-4): physical ranges, and every derived number checked
// for consistency with the elastons and the state it is defined from.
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

// A hand-built configuration with answers known in closed form: three unit spheres in a row along x
// in a fixed box, the row pressed between the x walls and lying on the y- and z- walls, every contact
// (two sphere-sphere, two x walls, three y-, three z-) overlapping by the same delta, at rest. The
// y+ and z+ walls are far away. With xPlusGap > 0 the x+ wall is moved off the last sphere.
struct Row {
  static constexpr double d = 1.0, r = 0.5, delta = 0.01, Ly = 2.0, Lz = 2.0;
  static constexpr double Lx = 3 * d - 4 * delta;  // r - delta + 2 (d - delta) + r - delta
  static Sample sample(double xPlusGap = 0) {
    Sample s;
    for (int i = 0; i < 3; ++i) s.positions.push_back({r - delta + i * (d - delta), r - delta, r - delta});
    s.radii = {r, r, r};
    s.box = {{0, 0, 0}, {Lx + xPlusGap, Ly, Lz}};
    return s;
  }
  static SimulationConfig config() {
    SimulationConfig cfg;
    cfg.walls.mode = WallMode::Fixed;
    return cfg;
  }
};

// Proves: the observables of the hand-built row are the answers worked out by hand (not by the
// engine's formulas). F = kn delta on every contact.
//  - Love-Weber stress sigma = (1/V) sum_c f_c n_c (x) l_c. Along x the branch vectors of the chain add up
//    to the wall separation: two wall half-branches r - delta plus two centre distances d - delta make
//    3 d - 4 delta = L_x, all carrying F, so sigma_xx = F L_x / V = F / (L_y L_z): the force per area of
//    the x walls. Along y (and z) three wall contacts, branch r - delta each: sigma_yy = sigma_zz =
//    3 F (r - delta) / V. Every contact's normal is along an axis and its branch along the same axis, so
//    the off-diagonal components are 0.
//  - Wall stresses (force / face area): x walls F / (L_y L_z), y- 3 F / (L_x L_z), z- 3 F / (L_x L_y),
//    y+ and z+ 0.
//  - Packing fraction 3 (pi/6) d^3 / V; coordination 2 x 2 sphere-sphere contacts / 3 spheres = 4/3.
//  - Rattlers (fewer than 4 contacts, walls included, removed iteratively): each sphere has exactly 4
//    (end spheres: x wall, neighbour, y-, z-; middle: two neighbours, y-, z-), so none, and the
//    non-rattlers' coordination is 4. With the x+ wall moved off, sphere 3 has 3 contacts and is a
//    rattler; removing it leaves sphere 2 with 3, then sphere 1 with 3: all three are rattlers, found
//    only by iterating (one pass finds one).
//  - Unbalanced force: along x each sphere is balanced (equal overlaps), along y and z each is pushed
//    by F with nothing opposite: |net| = sqrt(2) F on every sphere, the mean contact force is F, the
//    ratio sqrt(2).
//  - Energy: 10 contacts of 1/2 kn delta^2, no kinetic energy.
TEST(HandBuiltRow, ObservablesAreTheAnswersWorkedOutByHand) {
  const SimulationConfig cfg = Row::config();
  Simulation sim(Row::sample(), cfg);
  const Observables o = sim.observables();
  const double kn = cfg.material.kn, F = kn * Row::delta;
  const double Lx = Row::Lx, Ly = Row::Ly, Lz = Row::Lz, V = Lx * Ly * Lz;
  const double tol = 1e-12;
  EXPECT_NEAR(o.volume, V, tol * V);
  EXPECT_NEAR(o.stress[0][0], F * Lx / V, tol * F);
  EXPECT_NEAR(o.stress[0][0], F / (Ly * Lz), tol * F);
  EXPECT_NEAR(o.stress[1][1], 3 * F * (Row::r - Row::delta) / V, tol * F);
  EXPECT_NEAR(o.stress[2][2], 3 * F * (Row::r - Row::delta) / V, tol * F);
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q)
      if (p != q) {
        EXPECT_EQ(o.stress[p][q], 0.0) << p << q;
      }
  EXPECT_NEAR(o.meanStress, (F / (Ly * Lz) + 6 * F * (Row::r - Row::delta) / V) / 3, tol * F);
  const double wallExpected[6] = {F / (Ly * Lz), F / (Ly * Lz), 3 * F / (Lx * Lz), 0, 3 * F / (Lx * Ly), 0};
  for (int w = 0; w < 6; ++w) EXPECT_NEAR(o.wallStress[w], wallExpected[w], tol * F) << wallName(w);
  EXPECT_NEAR(o.packingFraction, 3 * M_PI / 6 / V, tol);
  EXPECT_EQ(o.spheres, 3);
  EXPECT_EQ(o.contacts, 2);
  EXPECT_EQ(o.wallContacts, 8);
  EXPECT_DOUBLE_EQ(o.coordination, 4.0 / 3.0);
  EXPECT_EQ(o.rattlers, 0);
  EXPECT_DOUBLE_EQ(o.coordinationNonRattler, 4.0);
  // Isostaticity with fixed walls: 10 constraints on 3 x 3 degrees of freedom, one more than needed.
  EXPECT_EQ(o.nonRattlerContacts, 10);
  EXPECT_DOUBLE_EQ(o.excessCoordination, 2.0 * (10 - 9) / 3.0);
  EXPECT_NEAR(o.meanContactForce, F, tol * F);
  EXPECT_NEAR(o.unbalancedForce, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(o.energy.elasticNormal, 10 * 0.5 * kn * Row::delta * Row::delta, tol * F);
  EXPECT_EQ(o.energy.kinetic(), 0.0);
  EXPECT_EQ(o.kineticRatio, 0.0);
  report("row.unbalancedForce", o.unbalancedForce);
  report("row.stressXX", o.stress[0][0]);

  // The x+ wall moved off the last sphere: the rattlers cascade along the row.
  Simulation loose(Row::sample(0.1), cfg);
  const Observables l = loose.observables();
  EXPECT_EQ(l.contacts, 2);
  EXPECT_EQ(l.wallContacts, 7);
  EXPECT_EQ(l.rattlers, 3);
  EXPECT_EQ(l.coordinationNonRattler, 0.0);
  EXPECT_DOUBLE_EQ(l.coordination, 4.0 / 3.0);
  EXPECT_EQ(l.nonRattlerContacts, 0);
  EXPECT_TRUE(std::isnan(l.excessCoordination)) << "no rigid network, no isostatic count";
  // With friction the isostatic count is not sharp (it lies between d + 1 and 2d): not given.
  SimulationConfig rough = cfg;
  rough.material.mu = 0.5;
  Simulation frictional(Row::sample(), rough);
  EXPECT_EQ(frictional.observables().nonRattlerContacts, 10);
  EXPECT_TRUE(std::isnan(frictional.observables().excessCoordination));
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
// 0.55 .. 0.65, coordination 4.5 .. 6.5 (thinned HCP keeps order: other codes report 4.9 .. 5.7 and
// 0.58 .. 0.61 for such packings), rattlers present and counted, the non-rattlers with >= 4 contacts.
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

// Proves: the excess coordination counts the rigid network's constraints against its degrees of freedom:
// contacts between non-rattlers (walls included), recomputed from the elastons, against 3 per
// non-rattler plus 3 for the stress-controlled walls (6 translations, less the 3 of the whole). And the
// physics: a packing at static equilibrium under pressure is rigid, so it has at least as many
// constraints as degrees of freedom (excess >= 0); a relaxation that stopped on a floppy, still-moving
// network would fail this.
TEST_F(RelaxedLetterSample, ExcessCoordinationCountsTheRigidNetworkAndIsNotNegative) {
  const Observables& o = result_->final;
  const auto el = sim_->elastons();
  const auto N = static_cast<std::size_t>(o.spheres);
  std::vector<int> count;
  const auto rattler = rattlersOf(el, N, count);
  std::int64_t nr = 0, constraints = 0;
  for (std::size_t i = 0; i < N; ++i) nr += rattler[i];
  for (const auto& e : el)
    if (!rattler[static_cast<std::size_t>(e.a)] && (e.b < 0 || !rattler[static_cast<std::size_t>(e.b)]))
      ++constraints;
  EXPECT_EQ(o.nonRattlerContacts, constraints);
  const double n = static_cast<double>(static_cast<std::int64_t>(N) - nr);
  EXPECT_NEAR(o.excessCoordination, 2.0 * (static_cast<double>(constraints) - (3.0 * n + 3.0)) / n, 1e-12);
  report("letter.excessCoordination", o.excessCoordination);
  EXPECT_GE(o.excessCoordination, 0.0);
  EXPECT_LT(o.excessCoordination, 3.0);  // far below the lattice's: the thinned HCP has collapsed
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

// Proves: on a large relaxed packing, the scalar observables agree with their documented definitions
// evaluated on the snapshot and the state: Love-Weber stress (1/V) sum f n (x) l, its mean, packing
// fraction, wall stresses (force on the wall / face area), mean contact force, unbalanced-force ratio,
// and the kinetic-energy ratio of the load-bearing spheres and walls (the rattlers' kinetic energy left
// out and reported apart). This is a consistency check, not an independent one: it applies the same
// formulas as the engine to the same data (the row above checks them against answers worked out by
// hand). It does tie the observables to the snapshot's elastons and positions and to the walls' state.
TEST_F(RelaxedLetterSample, ScalarObservablesAgreeWithTheirDefinitions) {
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
  const auto& wp = sim_->state().walls.position;  // walls x-, x+, y-, y+, z-, z+
  EXPECT_NEAR(o.volume, (wp[1] - wp[0]) * (wp[3] - wp[2]) * (wp[5] - wp[4]), 1e-12 * o.volume);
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
