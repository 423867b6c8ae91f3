// The contact-law seam: the energy-force relation of each law (round trips and hand values), the
// relation a simulation reports for its run, the observables' energies against that relation on a
// relaxed packing, and the refusal of a law the engine does not implement.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "elaston/contact_law.h"
#include "engine_test_support.h"

namespace elaston {
namespace {

using test::hcpCube;

// Runs f, which must throw InvalidParameter whose message contains every one of `parts`.
template <class F>
void expectRefusal(F&& f, std::initializer_list<const char*> parts) {
  try {
    f();
    ADD_FAILURE() << "no InvalidParameter thrown";
  } catch (const InvalidParameter& e) {
    const std::string msg = e.what();
    for (const char* p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
  }
}

// Proves: for both laws, force -> energy -> force and energy -> force -> energy return the value they
// started from (to a few roundings) over twelve decades of energy and five of stiffness.
TEST(ContactLaw, RelationRoundTrips) {
  for (ContactLawKind kind : {ContactLawKind::Linear, ContactLawKind::Hertz}) {
    for (double k : {1.0, 1e4, 3.7e7}) {
      const EnergyForceRelation rel{kind, k};
      for (double E : {1e-12, 3e-7, 1e-3, 1.0, 42.0, 1e6}) {
        EXPECT_NEAR(rel.energyFromForce(rel.forceFromEnergy(E)), E, 1e-13 * E)
            << contactLawName(kind) << " k = " << k << " E = " << E;
        const double F = rel.forceFromEnergy(E);
        EXPECT_GT(F, 0);
        EXPECT_NEAR(rel.forceFromEnergy(rel.energyFromForce(F)), F, 1e-13 * F);
      }
      EXPECT_EQ(rel.energyFromForce(0.0), 0.0);
      EXPECT_EQ(rel.forceFromEnergy(0.0), 0.0);
    }
  }
}

// Proves: the linear relation is E = F^2 / (2 k) and F = sqrt(2 k E) (values worked by hand).
TEST(ContactLaw, LinearHandValues) {
  const EnergyForceRelation rel{ContactLawKind::Linear, 1e4};
  EXPECT_DOUBLE_EQ(rel.energyFromForce(2.0), 2e-4);  // 4 / 2e4
  EXPECT_DOUBLE_EQ(rel.forceFromEnergy(2e-4), 2.0);  // sqrt(2 1e4 2e-4) = sqrt(4)
  EXPECT_DOUBLE_EQ(rel.energyFromForce(30.0), 0.045);
  // The default relation is the linear one.
  EXPECT_EQ(EnergyForceRelation{}.kind, ContactLawKind::Linear);
}

// Proves: the Hertz relation is E = 2/5 k delta^(5/2) for F = k delta^(3/2): with k = 8 and delta = 4,
// F = 8 * 8 = 64 and E = 0.4 * 8 * 32 = 102.4; with k = 7.5 and delta = 1, F = 7.5 and E = 3.
TEST(ContactLaw, HertzHandValues) {
  const EnergyForceRelation rel{ContactLawKind::Hertz, 8.0};
  EXPECT_NEAR(rel.energyFromForce(64.0), 102.4, 1e-12);
  EXPECT_NEAR(rel.forceFromEnergy(102.4), 64.0, 1e-12);
  const EnergyForceRelation unit{ContactLawKind::Hertz, 7.5};
  EXPECT_NEAR(unit.energyFromForce(7.5), 3.0, 1e-14);
  EXPECT_NEAR(unit.forceFromEnergy(3.0), 7.5, 1e-14);
}

TEST(ContactLaw, Names) {
  EXPECT_STREQ(contactLawName(ContactLawKind::Linear), "linear");
  EXPECT_STREQ(contactLawName(ContactLawKind::Hertz), "hertz");
  EXPECT_STREQ(contactLawName(static_cast<ContactLawKind>(7)), "?");
  EXPECT_EQ(Material{}.law, ContactLawKind::Linear);
}

// Proves: the simulation reports the linear relation with its run's stiffness, material.kn, and follows
// a live change of kn.
TEST(ContactLaw, SimulationRelationIsTheRunsKn) {
  SimulationConfig c;
  c.material.kn = 2.5e4;
  c.walls.setHydrostatic(1e-3 * c.material.kn / 0.5);
  Simulation sim(hcpCube(4, 0.8, 3), c, 3);
  EnergyForceRelation rel = sim.energyForceRelation();
  EXPECT_EQ(rel.kind, ContactLawKind::Linear);
  EXPECT_EQ(rel.stiffness, 2.5e4);
  sim.setKn(4e4);
  rel = sim.energyForceRelation();
  EXPECT_EQ(rel.kind, ContactLawKind::Linear);
  EXPECT_EQ(rel.stiffness, 4e4);
}

// Proves: on a relaxed packing, every elaston's energy is the run's relation applied to its normal
// force (to rounding), and the ledger's normal elastic energy is their sum; a relation of another
// stiffness or law would miss by far more than the tolerance. Without dashpots (FIRE relaxes alone), so
// that the normal force is the spring's.
TEST(ContactLaw, ObservablesEnergiesFollowTheRelation) {
  SimulationConfig c;
  c.material.gn = 0;
  c.walls.setHydrostatic(1e-3 * c.material.kn / 0.5);
  c.tolerances.unbalancedForce = 1e-5;
  c.tolerances.kineticRatio = 1e-8;
  c.tolerances.wallStress = 1e-4;
  Simulation sim(hcpCube(5, 0.8, 2), c, 2);
  const RunResult r = sim.relax();
  ASSERT_EQ(r.status, RunStatus::Converged) << r.message;
  const EnergyForceRelation rel = sim.energyForceRelation();
  const auto elastons = sim.elastons();
  ASSERT_GT(elastons.size(), 100u);
  double sum = 0, worst = 0;
  int wallContacts = 0;
  for (const Elaston& e : elastons) {
    ASSERT_GT(e.normalForce, 0);
    const double fromForce = rel.energyFromForce(e.normalForce);
    worst = std::max(worst, std::abs(fromForce - e.energy) / e.energy);
    sum += e.energy;
    if (e.b < 0) ++wallContacts;
  }
  EXPECT_GT(wallContacts, 0);
  EXPECT_LT(worst, 1e-12);
  const Observables o = sim.observables();
  EXPECT_NEAR(o.energy.elasticNormal, sum, 1e-12 * sum);
  // The check has teeth: twice the stiffness halves every energy, and Hertz' relation is another curve.
  const EnergyForceRelation stiffer{ContactLawKind::Linear, 2 * rel.stiffness};
  const EnergyForceRelation hertz{ContactLawKind::Hertz, rel.stiffness};
  const Elaston& e0 = elastons.front();
  EXPECT_GT(std::abs(stiffer.energyFromForce(e0.normalForce) - e0.energy) / e0.energy, 0.4);
  EXPECT_GT(std::abs(hertz.energyFromForce(e0.normalForce) - e0.energy) / e0.energy, 0.4);
}

// Proves: a law the engine does not implement (Hertz, for now) and a value outside the enum are refused
// by the configuration's validation and by the simulation's construction, naming the field, the value
// and the accepted law.
TEST(ContactLaw, UnsupportedOrUnknownLawIsRefused) {
  SimulationConfig c;
  c.material.law = ContactLawKind::Hertz;
  expectRefusal([&] { c.validate(); }, {"material.law", "hertz", "accepted: linear"});
  expectRefusal([&] { Simulation sim(hcpCube(3, 1.0, 1), c, 1); },
                {"material.law", "hertz", "accepted: linear"});
  c.material.law = static_cast<ContactLawKind>(7);
  expectRefusal([&] { c.validate(); }, {"material.law = 7", "not a contact law", "accepted: linear"});
  c.material.law = ContactLawKind::Linear;
  EXPECT_NO_THROW(c.validate());
}

}  // namespace
}  // namespace elaston
