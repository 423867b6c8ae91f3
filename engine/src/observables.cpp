// Observables: the energy ledger, Love-Weber stress, coordination and rattlers, the elastons and
// the snapshot for viewers. Pure functions of the state.
#include "elaston/simulation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "contact_laws.h"
#include "neighbors.h"
#include "sim_impl.h"
#include "validate.h"

namespace elaston {

using detail::ChunkSums;
using detail::Clock;
using detail::KickBooks;
using detail::seconds;

// The energies and elastic forces below are the run's contact law's (contact_laws.h), resolved once
// per call by withContactLaw.
double Simulation::elasticEnergy_() const {
  return detail::withContactLaw(impl_->cp.law, [&](auto law) { return elasticEnergyOf_(law); });
}

template <class Law>
double Simulation::elasticEnergyOf_(Law) const {
  const auto& cp = impl_->cp;
  double e = 0;
  const auto& L = s_.list;
  for (std::size_t k = 0; k < L.pi.size(); ++k) {
    const auto i = L.pi[k], j = L.pj[k];
    const double d = s_.radius[i] + s_.radius[j] - norm(s_.x[i] - s_.x[j]);
    if (d > 0) {
      e += Law::storedEnergy(cp.kn, d);
      if (frictional()) e += 0.5 * cp.kt * norm2(s_.history[k]);
    }
  }
  if (s_.config.walls.mode != WallMode::None)
    for (int w = 0; w < 6; ++w) {
      const int a = wallAxis(w);
      for (auto i : L.wall[w]) {
        const double dist =
            wallIsHigh(w) ? s_.walls.position[w] - s_.x[i][a] : s_.x[i][a] - s_.walls.position[w];
        const double d = s_.radius[i] - dist;
        if (d > 0) e += Law::storedEnergy(cp.kw, d);
      }
    }
  return e;
}

std::vector<Elaston> Simulation::elastons() const {
  return detail::withContactLaw(impl_->cp.law, [&](auto law) { return elastonsOf_(law); });
}

template <class Law>
std::vector<Elaston> Simulation::elastonsOf_(Law) const {
  const auto& cp = impl_->cp;
  std::vector<Elaston> out;
  const auto& L = s_.list;
  out.reserve(L.pi.size() / 2 + 64);
  for (std::size_t k = 0; k < L.pi.size(); ++k) {
    const auto i = L.pi[k], j = L.pj[k];
    const Vec3 d = s_.x[i] - s_.x[j];
    const double r = norm(d);
    const double delta = s_.radius[i] + s_.radius[j] - r;
    if (delta <= 0) continue;
    Elaston e;
    e.a = s_.id[i];
    e.b = s_.id[j];
    e.overlap = delta;
    e.normal = d * (1.0 / r);
    e.branch = d;
    Vec3 vrel = s_.v[i] - s_.v[j];
    if (frictional()) vrel -= cross(s_.omega[i] * s_.radius[i] + s_.omega[j] * s_.radius[j], e.normal);
    const double vn = dot(vrel, e.normal);
    e.normalForce = Law::elasticForce(cp.kn, delta) - cp.gn * vn;
    e.energy = Law::storedEnergy(cp.kn, delta);
    if (frictional()) {
      const Vec3 vt = vrel - e.normal * vn;
      e.tangentialForce = norm(s_.history[k] * (-cp.kt) - vt * cp.gt);
      e.energy += 0.5 * cp.kt * norm2(s_.history[k]);
    }
    out.push_back(e);
  }
  if (s_.config.walls.mode != WallMode::None)
    for (int w = 0; w < 6; ++w) {
      const int a = wallAxis(w);
      const bool high = wallIsHigh(w);
      for (auto i : L.wall[w]) {
        const double dist = high ? s_.walls.position[w] - s_.x[i][a] : s_.x[i][a] - s_.walls.position[w];
        const double delta = s_.radius[i] - dist;
        if (delta <= 0) continue;
        Elaston e;
        e.a = s_.id[i];
        e.b = wallElastonId(w);
        e.overlap = delta;
        e.normal[a] = high ? -1.0 : 1.0;
        e.branch[a] = high ? -dist : dist;
        const double vn = high ? s_.walls.velocity[w] - s_.v[i][a] : s_.v[i][a] - s_.walls.velocity[w];
        e.normalForce = Law::elasticForce(cp.kw, delta) - cp.gn * vn;
        e.energy = Law::storedEnergy(cp.kw, delta);
        out.push_back(e);
      }
    }
  return out;
}

Observables Simulation::observables() const {
  Observables o;
  const auto N = static_cast<std::int64_t>(s_.x.size());
  o.step = s_.step;
  o.time = s_.time;
  o.dt = s_.dt;
  o.spheres = N;
  EnergyLedger e = s_.ledger;
  e.kineticSpheres = 0;
  for (std::int64_t i = 0; i < N; ++i) {
    e.kineticSpheres += 0.5 * norm2(s_.v[i]) / s_.invMass[i];
    if (frictional()) e.kineticSpheres += 0.5 * norm2(s_.omega[i]) / s_.invInertia[i];
  }
  e.kineticWalls = 0;
  for (int w = 0; w < 6; ++w)
    e.kineticWalls += 0.5 * s_.walls.mass[w] * s_.walls.velocity[w] * s_.walls.velocity[w];

  const bool walls = s_.config.walls.mode != WallMode::None;
  if (walls) {
    for (int a = 0; a < 3; ++a) {
      o.box.lo[a] = s_.walls.position[2 * a];
      o.box.hi[a] = s_.walls.position[2 * a + 1];
    }
  } else {
    o.box.lo = o.box.hi = s_.x[0];
    for (std::int64_t i = 0; i < N; ++i)
      for (int a = 0; a < 3; ++a) {
        o.box.lo[a] = std::min(o.box.lo[a], s_.x[i][a] - s_.radius[i]);
        o.box.hi[a] = std::max(o.box.hi[a], s_.x[i][a] + s_.radius[i]);
      }
  }
  o.volume = o.box.volume();

  // One pass over the contacts: elastic energy, Love-Weber stress, contact counts and forces.
  std::vector<int> nc(N, 0);
  double sumF = 0, eN = 0, eT = 0;
  std::int64_t nContacts = 0;
  const auto elast = elastons();
  for (const auto& c : elast) {
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q) o.stress[p][q] += c.normalForce * c.normal[p] * c.branch[q];
    sumF += std::abs(c.normalForce);
    ++nContacts;
    ++nc[c.a];
    if (c.b >= 0) {
      ++nc[c.b];
      ++o.contacts;
    } else {
      ++o.wallContacts;
    }
    const double en = detail::withContactLaw(impl_->cp.law, [&](auto law) {
      return law.storedEnergy(c.b >= 0 ? impl_->cp.kn : impl_->cp.kw, c.overlap);
    });
    eN += en;
    eT += c.energy - en;
  }
  if (frictional()) {
    // Tangential forces act in the stress too: f = fn n + ft, with ft rebuilt from the springs.
    const auto& L = s_.list;
    const auto& cp = impl_->cp;
    for (std::size_t k = 0; k < L.pi.size(); ++k) {
      const auto i = L.pi[k], j = L.pj[k];
      const Vec3 d = s_.x[i] - s_.x[j];
      if (s_.radius[i] + s_.radius[j] - norm(d) <= 0) continue;
      const Vec3 n = d * (1.0 / norm(d));
      const Vec3 vrel = s_.v[i] - s_.v[j] - cross(s_.omega[i] * s_.radius[i] + s_.omega[j] * s_.radius[j], n);
      const Vec3 vt = vrel - n * dot(vrel, n);
      const Vec3 ft = s_.history[k] * (-cp.kt) - vt * cp.gt;
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) o.stress[p][q] += ft[p] * d[q];
    }
  }
  e.elasticNormal = eN;
  e.elasticTangential = eT;
  // Energy taken by friction = tangential work minus what the tangential springs still hold.
  e.friction = s_.ledger.friction - eT;
  o.energy = e;
  for (auto& row : o.stress)
    for (auto& x : row) x /= o.volume;
  o.meanStress = (o.stress[0][0] + o.stress[1][1] + o.stress[2][2]) / 3.0;
  o.meanContactForce = nContacts ? sumF / static_cast<double>(nContacts) : 0;

  // Rattlers: spheres with fewer than 4 contacts (frictionless; 2 with friction), removed iteratively.
  const int threshold = frictional() ? 2 : 4;
  {
    // The non-rattlers are the largest set in which every sphere has at least `threshold` contacts with
    // walls or with spheres of the set (a k-core: unique, whatever the order of removal). Peeled with a
    // work list in O(contacts): removing one sphere lowers only its neighbours' counts. cnt ends as
    // each non-rattler's contacts within the set.
    std::vector<int> cnt = nc;
    std::vector<char> rattler(N, 0);
    std::vector<std::int32_t> start(N + 1, 0), nbr;
    for (const auto& c : elast)
      if (c.b >= 0) ++start[c.a + 1], ++start[c.b + 1];
    for (std::int64_t i = 0; i < N; ++i) start[i + 1] += start[i];
    nbr.resize(static_cast<std::size_t>(start[N]));
    {
      std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
      for (const auto& c : elast)
        if (c.b >= 0) {
          nbr[fill[c.a]++] = static_cast<std::int32_t>(c.b);
          nbr[fill[c.b]++] = static_cast<std::int32_t>(c.a);
        }
    }
    std::vector<std::int32_t> work;
    for (std::int64_t i = 0; i < N; ++i)
      if (cnt[i] < threshold) {
        rattler[i] = 1;
        work.push_back(static_cast<std::int32_t>(i));
      }
    while (!work.empty()) {
      const std::int32_t i = work.back();
      work.pop_back();
      for (std::int32_t k = start[i]; k < start[i + 1]; ++k) {
        const std::int32_t j = nbr[k];
        if (rattler[j]) continue;
        if (--cnt[j] < threshold) {
          rattler[j] = 1;
          work.push_back(j);
        }
      }
    }
    std::int64_t nr = 0, sumc = 0;
    for (std::int64_t i = 0; i < N; ++i) {
      if (rattler[i])
        ++nr;
      else
        sumc += cnt[i];
    }
    o.rattlers = nr;
    o.coordinationNonRattler = N > nr ? static_cast<double>(sumc) / static_cast<double>(N - nr) : 0;
    for (const auto& c : elast)
      if (!rattler[c.a] && (c.b < 0 || !rattler[c.b])) ++o.nonRattlerContacts;
    const WallMode mode = s_.config.walls.mode;
    if (!frictional() && mode != WallMode::None && N > nr) {
      const double dof = 3.0 * static_cast<double>(N - nr) + (mode == WallMode::StressControlled ? 3.0 : 0.0);
      o.excessCoordination =
          2.0 * (static_cast<double>(o.nonRattlerContacts) - dof) / static_cast<double>(N - nr);
    }
    for (std::int64_t i = 0; i < N; ++i)
      if (rattler[s_.id[i]]) {
        o.kineticRattlers += 0.5 * norm2(s_.v[i]) / s_.invMass[i];
        if (frictional()) o.kineticRattlers += 0.5 * norm2(s_.omega[i]) / s_.invInertia[i];
      }
  }
  o.coordination = 2.0 * static_cast<double>(o.contacts) / static_cast<double>(N);

  double sumNet = 0, vs = 0;
  for (std::int64_t i = 0; i < N; ++i) {
    sumNet += norm(s_.f[i]);
    vs += 4.0 / 3.0 * M_PI * std::pow(s_.radius[i], 3);
  }
  o.packingFraction = vs / o.volume;
  o.unbalancedForce = o.meanContactForce > 0 ? (sumNet / static_cast<double>(N)) / o.meanContactForce
                                             : (sumNet > 0 ? INFINITY : 0.0);
  // Rattlers carry no load: their motion does not disturb the contact network, so it is left out.
  const double keNet = std::max(e.kinetic() - o.kineticRattlers, 0.0);
  o.kineticRatio = e.elastic() > 0 ? keNet / e.elastic() : (keNet > 0 ? INFINITY : 0.0);

  const WallControl& wc = s_.config.walls;
  o.rampDone = wc.rampTime <= 0 || s_.time >= s_.walls.rampStart + wc.rampTime;
  double err = 0;
  for (int a = 0; a < 3; ++a) {
    o.appliedStress[a] = currentAppliedStress(a, s_.time);
    o.targetStress[a] = wc.stress[a];
  }
  if (walls) {
    const double ref = std::max({wc.stress[0], wc.stress[1], wc.stress[2]});
    for (int w = 0; w < 6; ++w) {
      const int a = wallAxis(w);
      const double A = faceArea_(a);
      // Force of the spheres on the wall, outward positive.
      o.wallStress[w] = A > 0 ? (wallIsHigh(w) ? s_.walls.force[w] : -s_.walls.force[w]) / A : 0;
      const double t = wc.stress[a];
      const double denom = t > 0 ? t : (ref > 0 ? ref : 1.0);
      err = std::max(err, std::abs(o.wallStress[w] - t) / denom);
    }
  }
  o.wallStressError = err;
  return o;
}

std::shared_ptr<const Snapshot> Simulation::snapshot() const {
  auto snap = std::make_shared<Snapshot>();
  const auto N = s_.x.size();
  snap->positions.resize(N);
  snap->radii.resize(N);
  for (std::size_t i = 0; i < N; ++i) {
    snap->positions[s_.id[i]] = s_.x[i];
    snap->radii[s_.id[i]] = s_.radius[i];
  }
  snap->elastons = elastons();
  snap->observables = observables();
  return snap;
}

}  // namespace elaston
