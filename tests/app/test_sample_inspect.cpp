// pipeline/sample_inspect: what the workbench reads off a picked sphere or contact of a snapshot.
#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/sample_inspect.h"

using namespace elaston;

namespace {

Elaston contact(std::int64_t a, std::int64_t b, double force, double overlap, double energy) {
  Elaston c;
  c.a = a;
  c.b = b;
  c.normalForce = force;
  c.overlap = overlap;
  c.energy = energy;
  return c;
}

}  // namespace

TEST(SampleInspect, ASpheresContactsAreTheElastonsItIsAnEndOf) {
  Snapshot s;
  s.elastons = {contact(0, 1, 2.0, 0.01, 0.5), contact(1, 2, 5.0, 0.03, 1.25), contact(2, 0, 1.0, 0.02, 0.25),
                contact(1, -3, 4.0, 0.05, 0.75)};
  const pipeline::SphereContacts one = pipeline::sphereContacts(s, 1);  // ends of 0, 1 and 3 (a wall)
  EXPECT_EQ(one.contacts, 3);
  EXPECT_EQ(one.summedForce, 11.0);
  EXPECT_EQ(one.largestForce, 5.0);
  EXPECT_EQ(one.largestOverlap, 0.05);
  EXPECT_EQ(one.energy, 2.5);
  const pipeline::SphereContacts zero = pipeline::sphereContacts(s, 0);
  EXPECT_EQ(zero.contacts, 2);
  EXPECT_EQ(zero.summedForce, 3.0);
  EXPECT_EQ(zero.largestOverlap, 0.02);
}

TEST(SampleInspect, ASphereWithNoContactHasNone) {
  Snapshot s;
  s.elastons = {contact(0, 1, 2.0, 0.01, 0.5)};
  const pipeline::SphereContacts none = pipeline::sphereContacts(s, 7);
  EXPECT_EQ(none.contacts, 0);
  EXPECT_EQ(none.summedForce, 0.0);
  EXPECT_EQ(none.largestForce, 0.0);
  EXPECT_EQ(none.largestOverlap, 0.0);
  EXPECT_EQ(none.energy, 0.0);
  EXPECT_EQ(pipeline::sphereContacts(Snapshot{}, 0).contacts, 0);
}

TEST(SampleInspect, TheEndsOfAContactAreNamed) {
  EXPECT_EQ(pipeline::contactEndName(0), "sphere 0");
  EXPECT_EQ(pipeline::contactEndName(1234), "sphere 1234");
  EXPECT_EQ(pipeline::contactEndName(kWallXLo), "wall x-");
  EXPECT_EQ(pipeline::contactEndName(kWallXHi), "wall x+");
  EXPECT_EQ(pipeline::contactEndName(kWallYLo), "wall y-");
  EXPECT_EQ(pipeline::contactEndName(kWallYHi), "wall y+");
  EXPECT_EQ(pipeline::contactEndName(kWallZLo), "wall z-");
  EXPECT_EQ(pipeline::contactEndName(kWallZHi), "wall z+");
}

TEST(SampleInspect, TheRelativeForceIsOverTheMeanContactForce) {
  Observables o;
  o.meanContactForce = 4.0;
  EXPECT_EQ(pipeline::relativeForce(contact(0, 1, 6.0, 0.0, 0.0), o), 1.5);
  o.meanContactForce = 0.0;  // no contact yet
  EXPECT_TRUE(std::isnan(pipeline::relativeForce(contact(0, 1, 6.0, 0.0, 0.0), o)));
}
