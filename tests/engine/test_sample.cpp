// Sample builder: the HCP lattice geometry and site counts of the MechSys generator, thinning
// statistics, exact counts, the symmetry-breaking jitter, reproducibility (golden values that pin the
// platform-independent generator), polydispersity and the rejection of invalid specs. The lattice
// tests use jitter = 0 (the ideal lattice); the others the builder's default.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <tuple>

#include "elaston/rng.h"
#include "elaston/sample.h"
#include "engine_test_support.h"

namespace elaston {
namespace {

using test::hcpCube;

Sample idealCube(double L, double keep, std::uint64_t seed) {
  return hcpCube(L, keep, seed, 0.0);
}
using test::scanPairs;

// Index of each sphere of `s` among the sites of the unthinned lattice `full` (same spec, keep = 1).
std::vector<std::int64_t> siteIndices(const Sample& s, const Sample& full) {
  std::map<std::tuple<double, double, double>, std::int64_t> where;
  for (std::size_t n = 0; n < full.positions.size(); ++n) {
    const Vec3& p = full.positions[n];
    where[{p.x, p.y, p.z}] = static_cast<std::int64_t>(n);
  }
  std::vector<std::int64_t> idx;
  for (const Vec3& p : s.positions) {
    auto it = where.find({p.x, p.y, p.z});
    idx.push_back(it == where.end() ? -1 : it->second);
  }
  return idx;
}

// Proves: the lattice rule floor(L), floor(L / (sqrt(3) R)), floor(L / (sqrt(8/3) R)) reproduces the
// author's site counts 150, 1320, 6460, 16744, 36720 for cubes of 5, 10, 17, 23, 30 diameters, and
// keep = 1 keeps every site.
TEST(SampleBuilder, LatticeSiteCountsMatchTheMechSysGenerator) {
  const std::pair<double, std::int64_t> cases[] = {
      {5, 150}, {10, 1320}, {17, 6460}, {23, 16744}, {30, 36720}};
  for (const auto& [L, sites] : cases) {
    SampleSpec spec;
    spec.lx = spec.ly = spec.lz = L;
    int nx = 0, ny = 0, nz = 0;
    hcpDimensions(spec, nx, ny, nz);
    EXPECT_EQ(static_cast<std::int64_t>(nx) * ny * nz, sites) << "L = " << L;
    const Sample s = buildHcpSample(spec);
    EXPECT_EQ(s.sites, sites) << "L = " << L;
    EXPECT_EQ(static_cast<std::int64_t>(s.positions.size()), sites) << "L = " << L;
    EXPECT_EQ(s.radii.size(), s.positions.size());
    EXPECT_EQ(s.nx, nx);
  }
}

// Proves: the spheres of a full lattice do not overlap, touch their nearest neighbours exactly at one
// diameter (the HCP spacing is right in all three directions), no sphere has more than the 12
// neighbours of a close packing and the interior ones have exactly 12; all spheres lie inside the
// box, and the box is the tight bounding box of the sites.
TEST(SampleBuilder, FullLatticeIsAnHcpClosePackingInsideItsBox) {
  for (double L : {5.0, 10.0, 17.0, 30.0}) {
    const Sample s = idealCube(L, 1.0, 1);
    const auto scan = scanPairs(s.positions, s.radii, 1e-9);
    EXPECT_GT(scan.minGap, -1e-12) << "overlap at the start, L = " << L;
    EXPECT_LT(scan.minGap, 1e-12) << "nearest neighbours not in contact, L = " << L;
    int maxTouch = 0;
    std::int64_t twelve = 0;
    for (int t : scan.touching) {
      maxTouch = std::max(maxTouch, t);
      twelve += t == 12;
    }
    EXPECT_EQ(maxTouch, 12) << "L = " << L;
    EXPECT_GT(twelve, 0) << "L = " << L;
    Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
    for (std::size_t i = 0; i < s.positions.size(); ++i)
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], s.positions[i][a] - s.radii[i]);
        hi[a] = std::max(hi[a], s.positions[i][a] + s.radii[i]);
      }
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(lo[a], s.box.lo[a] - 1e-12) << "axis " << a << " L = " << L;
      EXPECT_LE(hi[a], s.box.hi[a] + 1e-12) << "axis " << a << " L = " << L;
      EXPECT_NEAR(lo[a], s.box.lo[a], 1e-12) << "box not tight, axis " << a;
      EXPECT_NEAR(hi[a], s.box.hi[a], 1e-12) << "box not tight, axis " << a;
      // The MechSys rule counts sites by their spacing, so the box of the sites exceeds L by less than
      // one diameter (e.g. 6 layers of 0.816 plus the two outer radii give 5.08 for L = 5).
      EXPECT_GT(s.box.size()[a], L - 1.0) << "axis " << a << " L = " << L;
      EXPECT_LT(s.box.size()[a], L + 1.0) << "axis " << a << " L = " << L;
    }
    // The packing fraction of the sites approaches pi / (3 sqrt 2) = 0.7405 (the close packing) from
    // below as the box grows (the boundary layer costs ~ 1/L).
    const double phi = static_cast<double>(s.positions.size()) * M_PI / 6.0 / s.box.volume();
    EXPECT_LT(phi, M_PI / (3 * std::sqrt(2.0)));
    if (L >= 30) {
      EXPECT_GT(phi, 0.68);
    }
  }
}

// Proves: thinning keeps each site with probability keep (the count is binomial: within 5 sigma for
// several seeds and box sizes, and the total over seeds is within 5 sigma too), keeps only lattice
// sites, each at most once, in lattice order, and leaves the walls' box unchanged.
TEST(SampleBuilder, ThinningKeepsTheRequestedFractionBinomially) {
  const Sample full10 = idealCube(10, 1.0, 1);
  double sumKept = 0, sumSites = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Sample s = idealCube(10, 0.8, seed);
    const double n = static_cast<double>(s.sites), k = static_cast<double>(s.positions.size());
    EXPECT_LT(std::abs(k - 0.8 * n), 5 * std::sqrt(n * 0.8 * 0.2)) << "seed " << seed;
    sumKept += k, sumSites += n;
    EXPECT_EQ(s.box.lo, full10.box.lo);
    EXPECT_EQ(s.box.hi, full10.box.hi);
    const auto idx = siteIndices(s, full10);
    for (std::size_t i = 0; i < idx.size(); ++i) {
      ASSERT_GE(idx[i], 0) << "sphere " << i << " is not on a lattice site";
      if (i > 0) {
        ASSERT_LT(idx[i - 1], idx[i]) << "not in lattice order or repeated";
      }
    }
  }
  EXPECT_LT(std::abs(sumKept - 0.8 * sumSites), 5 * std::sqrt(sumSites * 0.8 * 0.2));
  for (double keep : {0.3, 0.5, 0.95}) {
    const Sample s = hcpCube(23, keep, 7);
    const double n = static_cast<double>(s.sites), k = static_cast<double>(s.positions.size());
    EXPECT_LT(std::abs(k - keep * n), 5 * std::sqrt(n * keep * (1 - keep))) << "keep " << keep;
  }
}

// Proves: targetCount gives exactly N distinct lattice sites (1, some, and all of them).
TEST(SampleBuilder, TargetCountGivesExactlyN) {
  const Sample full = idealCube(10, 1.0, 1);
  for (std::int64_t n :
       {std::int64_t{1}, std::int64_t{2}, std::int64_t{500}, std::int64_t{1000}, std::int64_t{1320}}) {
    SampleSpec spec;
    spec.lx = spec.ly = spec.lz = 10;
    spec.targetCount = n;
    spec.keep = 0.5;  // ignored when targetCount >= 1
    spec.seed = 3;
    spec.jitter = 0;
    const Sample s = buildHcpSample(spec);
    ASSERT_EQ(static_cast<std::int64_t>(s.positions.size()), n);
    const auto idx = siteIndices(s, full);
    std::set<std::int64_t> distinct(idx.begin(), idx.end());
    EXPECT_EQ(static_cast<std::int64_t>(distinct.size()), n);
    EXPECT_EQ(distinct.count(-1), 0u);
  }
}

// Proves: the same spec gives the same sample bit for bit, and another seed gives another sample.
TEST(SampleBuilder, SameSeedSameSampleDifferentSeedDifferentSample) {
  for (auto poly : {Polydispersity::None, Polydispersity::Uniform, Polydispersity::Lognormal}) {
    SampleSpec spec;
    spec.lx = 8, spec.ly = 9, spec.lz = 10;
    spec.keep = 0.8;
    spec.seed = 11;
    spec.poly = poly;
    spec.polyWidth = poly == Polydispersity::None ? 0.0 : 0.2;
    const Sample a = buildHcpSample(spec), b = buildHcpSample(spec);
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.radii, b.radii);
    EXPECT_EQ(a.box.lo, b.box.lo);
    EXPECT_EQ(a.box.hi, b.box.hi);
    spec.seed = 12;
    const Sample c = buildHcpSample(spec);
    EXPECT_TRUE(c.positions != a.positions || c.radii != a.radii);
    EXPECT_NE(c.positions, a.positions);  // the kept set differs (and the radii too, when spread)
  }
  SampleSpec t;
  t.targetCount = 700;
  t.seed = 5;
  const Sample x = buildHcpSample(t);
  t.seed = 6;
  EXPECT_NE(buildHcpSample(t).positions, x.positions);
}

// Proves: the random generator is the standard's mt19937_64 (its 10000th output from the default
// seed 5489 is fixed by [rand.predef]) and our own mappings to [0, 1), [0, n) and N(0, 1) give the same
// numbers everywhere (golden values recorded on x86-64 / g++ 12; any change here is a change of every
// sample).
TEST(SampleBuilder, GoldenRandomNumbers) {
  Rng std5489(5489);
  std::uint64_t r = 0;
  for (int i = 0; i < 10000; ++i) r = std5489.raw();
  EXPECT_EQ(r, 9981545732273789042ull);

  Rng g(42);
  EXPECT_EQ(g.raw(), 13930160852258120406ull);
  EXPECT_EQ(g.uniform(), 0x1.472f1f73724ap-1);
  EXPECT_EQ(g.below(1000), 450u);
  EXPECT_EQ(g.normal(), 0x1.a395912c45a0cp+0);
}

// Proves (GOLDEN): seed 42, L = 10, keep = 0.8 keeps exactly this set of sites (1074 of 1320) and,
// with the default jitter (1e-3 d), these positions, on every platform; with jitter 0 the ideal
// lattice positions. The literals were recorded once; a change means the generator, the lattice or the
// jitter moved (the kept set does not depend on the jitter: it is drawn first).
TEST(SampleBuilder, GoldenSeed42L10Keep08) {
  const Sample s0 = idealCube(10, 0.8, 42);
  const Sample full = idealCube(10, 1.0, 42);
  const Sample s = hcpCube(10, 0.8, 42);
  ASSERT_EQ(SampleSpec{}.jitter, 1e-3) << "the default jitter changed: re-record the golden positions";
  const auto idx = siteIndices(s0, full);
  auto coordsOf = [](const Sample& x) {
    std::vector<double> c;
    for (const Vec3& p : x.positions) c.insert(c.end(), {p.x, p.y, p.z});
    return c;
  };
  std::printf("kept %zu, site hash %llu, position hash %llu (jitter 0: %llu), first sites:",
              s.positions.size(), static_cast<unsigned long long>(test::fnvInts(idx)),
              static_cast<unsigned long long>(test::fnvDoubles(coordsOf(s))),
              static_cast<unsigned long long>(test::fnvDoubles(coordsOf(s0))));
  for (int i = 0; i < 10; ++i) std::printf(" %lld", static_cast<long long>(idx[static_cast<std::size_t>(i)]));
  std::printf("\n");
  EXPECT_EQ(s.positions.size(), 1074u);
  EXPECT_EQ(s0.positions.size(), 1074u);
  EXPECT_EQ(test::fnvInts(idx), 4902451164346302705ull);
  EXPECT_EQ(test::fnvDoubles(coordsOf(s)), 15532579902477972836ull);
  EXPECT_EQ(test::fnvDoubles(coordsOf(s0)), 18392166144881378604ull);
  EXPECT_EQ(s.positions[0], (Vec3{0x1.0071eb0c96415p-1, 0x1.00bba26798c69p-1, 0x1.008723b163fa5p-1}));
  const std::vector<std::int64_t> first(idx.begin(), idx.begin() + 10);
  EXPECT_EQ(first, (std::vector<std::int64_t>{0, 1, 2, 3, 5, 6, 7, 8, 9, 10}));
}

// Proves: the jitter keeps the same sites as the ideal lattice (drawn after thinning), moves each
// sphere by at most jitter * d from its site of the lattice stretched by (1 + 2 jitter), uniformly in a
// ball (mean displacement 3/4 of the radius), never makes two spheres overlap and keeps them in the
// box, which grows by jitter * d on every side.
TEST(SampleBuilder, JitterMovesSpheresWithinItsBallWithoutOverlap) {
  for (double j : {1e-3, 0.05}) {
    const Sample s0 = idealCube(10, 0.8, 5);
    const Sample s = hcpCube(10, 0.8, 5, j);
    ASSERT_EQ(s.positions.size(), s0.positions.size());
    double maxD = 0, meanD = 0;
    for (std::size_t i = 0; i < s.positions.size(); ++i) {
      const double d = norm(s.positions[i] - s0.positions[i] * (1 + 2 * j));
      maxD = std::max(maxD, d);
      meanD += d / static_cast<double>(s.positions.size());
    }
    EXPECT_LE(maxD, j * (1 + 1e-9)) << "jitter " << j;
    EXPECT_GT(maxD, 0.9 * j) << "jitter " << j;
    // |d| of a uniform point in a ball of radius J: mean 3J/4, sd J sqrt(3/80).
    EXPECT_NEAR(meanD, 0.75 * j, 5 * j * std::sqrt(3.0 / 80.0 / static_cast<double>(s.positions.size())));
    const auto scan = scanPairs(s.positions, s.radii, 0.0);
    EXPECT_GE(scan.minGap, -1e-12) << "jitter " << j;
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(s.box.lo[a], -j, 1e-12);
      EXPECT_NEAR(s.box.hi[a], s0.box.hi[a] * (1 + 2 * j) + j, 1e-9);
    }
    for (std::size_t i = 0; i < s.positions.size(); ++i)
      for (int a = 0; a < 3; ++a) {
        EXPECT_GE(s.positions[i][a] - s.radii[i], s.box.lo[a] - 1e-12);
        EXPECT_LE(s.positions[i][a] + s.radii[i], s.box.hi[a] + 1e-12);
      }
  }
}

// Proves: uniform and lognormal size spreads give radii inside their documented ranges, actually
// spread (not all equal, mean near R0), and the stretched lattice still has no initial overlap and
// fits in its box.
TEST(SampleBuilder, PolydisperseRadiiInRangeAndNoOverlap) {
  struct Case {
    Polydispersity poly;
    double w, rMin, rMax;
  };
  const double R0 = 0.5;
  const Case cases[] = {{Polydispersity::Uniform, 0.2, R0 * 0.8, R0 * 1.2},
                        {Polydispersity::Uniform, 0.9, R0 * 0.1, R0 * 1.9},
                        {Polydispersity::Lognormal, 0.2, R0 * std::exp(-0.6), R0 * std::exp(0.6)},
                        {Polydispersity::Lognormal, 1.0, R0 * std::exp(-3.0), R0 * std::exp(3.0)}};
  for (const auto& c : cases) {
    SampleSpec spec;
    spec.lx = spec.ly = spec.lz = 10;
    spec.keep = 0.8;
    spec.seed = 9;
    spec.poly = c.poly;
    spec.polyWidth = c.w;
    const Sample s = buildHcpSample(spec);
    double lo = INFINITY, hi = 0, mean = 0, meanLog = 0;
    for (double r : s.radii) {
      lo = std::min(lo, r), hi = std::max(hi, r);
      mean += r, meanLog += std::log(r / R0);
    }
    const double n = static_cast<double>(s.radii.size());
    mean /= n, meanLog /= n;
    EXPECT_GE(lo, c.rMin * (1 - 1e-12)) << "w = " << c.w;
    EXPECT_LE(hi, c.rMax * (1 + 1e-12)) << "w = " << c.w;
    EXPECT_LT(lo, R0 * (1 - 0.5 * c.w * (c.poly == Polydispersity::Uniform ? 1.0 : 0.5)));
    EXPECT_GT(hi, R0 * (1 + 0.5 * c.w * (c.poly == Polydispersity::Uniform ? 1.0 : 0.5)));
    if (c.poly == Polydispersity::Uniform) {  // mean R0, sd R0 w / sqrt(3)
      EXPECT_LT(std::abs(mean - R0), 5 * R0 * c.w / std::sqrt(3.0 * n));
    } else {  // ln(R/R0) ~ N(0, w^2), clipped symmetrically
      EXPECT_LT(std::abs(meanLog), 5 * c.w / std::sqrt(n));
    }
    const auto scan = scanPairs(s.positions, s.radii, 0.0);
    EXPECT_GE(scan.minGap, -1e-12) << "initial overlap, w = " << c.w;
    for (std::size_t i = 0; i < s.positions.size(); ++i)
      for (int a = 0; a < 3; ++a) {
        EXPECT_GE(s.positions[i][a] - s.radii[i], s.box.lo[a] - 1e-12);
        EXPECT_LE(s.positions[i][a] + s.radii[i], s.box.hi[a] + 1e-12);
      }
  }
}

// Proves: an invalid spec is rejected with InvalidParameter whose message names the field, its value
// and the accepted range (so a user can fix it without reading the code).
TEST(SampleBuilder, InvalidSpecsThrowNamingFieldAndRange) {
  struct Case {
    const char* what;
    SampleSpec spec;
    std::vector<std::string> mustContain;
  };
  std::vector<Case> cases;
  auto add = [&](const char* what, auto mutate, std::vector<std::string> words) {
    SampleSpec s;
    mutate(s);
    cases.push_back({what, s, std::move(words)});
  };
  add("keep 0", [](SampleSpec& s) { s.keep = 0; }, {"sample.keep", "accepted", "(0, 1]"});
  add("keep 1.5", [](SampleSpec& s) { s.keep = 1.5; }, {"sample.keep", "1.5", "accepted", "(0, 1]"});
  add("keep NaN", [](SampleSpec& s) { s.keep = NAN; }, {"sample.keep", "accepted"});
  add("lx 0", [](SampleSpec& s) { s.lx = 0; }, {"sample.lx", "accepted", "[1, 10000]"});
  add("lz -3", [](SampleSpec& s) { s.lz = -3; }, {"sample.lz", "accepted"});
  add("targetCount > sites", [](SampleSpec& s) { s.targetCount = 1321; },
      {"sample.targetCount", "1321", "accepted", "[1, 1320]"});
  add("targetCount < 0", [](SampleSpec& s) { s.targetCount = -1; }, {"sample.targetCount", "accepted"});
  add("diameter 0", [](SampleSpec& s) { s.diameter = 0; }, {"sample.diameter", "accepted"});
  add("uniform width 1", [](SampleSpec& s) { s.poly = Polydispersity::Uniform, s.polyWidth = 1.0; },
      {"sample.polyWidth", "accepted", "[0, 1)"});
  add("jitter 0.2", [](SampleSpec& s) { s.jitter = 0.2; }, {"sample.jitter", "accepted", "[0, 0.1]"});
  add("jitter -1e-3", [](SampleSpec& s) { s.jitter = -1e-3; }, {"sample.jitter", "accepted"});
  add("lognormal width 1.5", [](SampleSpec& s) { s.poly = Polydispersity::Lognormal, s.polyWidth = 1.5; },
      {"sample.polyWidth", "accepted", "[0, 1]"});
  for (const auto& c : cases) {
    try {
      (void)buildHcpSample(c.spec);
      ADD_FAILURE() << c.what << ": no exception";
    } catch (const InvalidParameter& e) {
      const std::string msg = e.what();
      for (const auto& w : c.mustContain)
        EXPECT_NE(msg.find(w), std::string::npos) << c.what << ": \"" << msg << "\" lacks \"" << w << "\"";
    } catch (const std::exception& e) {
      ADD_FAILURE() << c.what << ": wrong exception type: " << e.what();
    }
  }
}

}  // namespace
}  // namespace elaston
