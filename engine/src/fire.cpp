// FIRE and FIRE 2.0 (relaxation.method fire, fire2): the velocity mixing and time-step control after
// each step, and FIRE 2.0's half step back on P <= 0, both booked in the energy ledger's FIRE column.
#include <algorithm>
#include <cmath>
#include <vector>

#include "elaston/simulation.h"
#include "sim_impl.h"

namespace elaston {

// Mixing per group (sphere translation, rotation, walls) under one global power P = F.v.
void Simulation::fireUpdate_(const detail::StepContext& sc) {
  const double power = sc.power + sc.wallPower, keBefore = sc.kinetic + sc.wallKinetic;
  const double f2 = sc.f2, v2 = sc.v2, t2s = sc.t2, w2 = sc.w2, wallF2 = sc.wallF2, wallV2 = sc.wallV2;
  Impl& I = *impl_;
  const RelaxationParams& rp = s_.config.relaxation;
  const bool fric = frictional();
  const bool movingWalls = s_.config.walls.mode == WallMode::StressControlled;
  FireState& fs = s_.fire;
  const bool fire2 = rp.method == Relaxation::Fire2;
  double after = 0;
  if (power > 0) {
    const double a = fs.alpha;
    const double sv = f2 > 0 ? std::sqrt(v2 / f2) : 0, sw = t2s > 0 ? std::sqrt(w2 / t2s) : 0;
    const double sWall = wallF2 > 0 ? std::sqrt(wallV2 / wallF2) : 0;
    std::vector<double> keAfter(I.lanes, 0.0);
    lanes_([&](int k) {
      double e = 0;
      for (std::int32_t i = I.chunkBegin[k]; i < I.chunkBegin[k + 1]; ++i) {
        Vec3& vi = s_.v[i];
        vi = vi * (1 - a) + s_.f[i] * (a * sv);
        e += 0.5 * norm2(vi) / s_.invMass[i];
        if (fric) {
          Vec3& w = s_.omega[i];
          w = w * (1 - a) + s_.torque[i] * (a * sw);
          e += 0.5 * norm2(w) / s_.invInertia[i];
        }
      }
      keAfter[k] = e;
    });
    for (double e : keAfter) after += e;
    if (movingWalls)
      for (int w = 0; w < 6; ++w) {
        double& V = s_.walls.velocity[w];
        V = V * (1 - a) + (s_.walls.force[w] + s_.wallLoadPrev[w]) * (a * sWall);
        after += 0.5 * s_.walls.mass[w] * V * V;
      }
    if (++fs.positiveSteps > (fire2 ? rp.fire2Delay : rp.fireNMin)) {
      s_.dt = std::min({s_.dt * rp.fireFInc, (fire2 ? rp.fire2DtMaxFactor : rp.fireDtMaxFactor) * s_.dt0,
                        std::max(I.dtGrowthLimit, s_.dt0)});
      fs.alpha *= rp.fireFAlpha;
    }
  } else {
    if (fire2) {
      // FIRE 2.0: no dt decrease (and no alpha reset) during the first fire2Delay steps, dt not below
      // dt_min; then a step back by dt/2 (the new dt) along the current velocities.
      if (s_.step >= rp.fire2Delay) {
        if (s_.dt * rp.fireFDec >= rp.fire2DtMinFactor * s_.dt0) s_.dt *= rp.fireFDec;
        fs.alpha = rp.fire2Alpha0;
      }
      fire2StepBack_(-0.5 * s_.dt);
    }
    lanes_([&](int k) {
      for (std::int32_t i = I.chunkBegin[k]; i < I.chunkBegin[k + 1]; ++i) {
        s_.v[i] = Vec3{};
        if (fric) s_.omega[i] = Vec3{};
      }
    });
    s_.walls.velocity = {0, 0, 0, 0, 0, 0};
    if (!fire2) {
      // FIRE 2.0's floor on dt keeps a run from stalling after many resets.
      s_.dt = std::max(s_.dt * rp.fireFDec, 0.02 * s_.dt0);
      fs.alpha = rp.fireAlpha0;
    }
    fs.positiveSteps = 0;
    ++fs.resets;
  }
  s_.ledger.fire += keBefore - after;
}

// FIRE 2.0's step back on P <= 0: spheres and walls move by `by` (= -dt/2) times their velocity, the
// forces stay those of the position before (as in Guenole et al.). It is booked: the wall loads' work
// over it and the change of stored energy go to the ledger (FIRE's column), which so stays closed.
void Simulation::fire2StepBack_(double by) {
  Impl& I = *impl_;
  const bool movingWalls = s_.config.walls.mode == WallMode::StressControlled;
  const double storedBefore = elasticEnergy_();
  lanes_([&](int k) {
    for (std::int32_t i = I.chunkBegin[k]; i < I.chunkBegin[k + 1]; ++i) s_.x[i] += s_.v[i] * by;
  });
  double work = 0;
  if (movingWalls) {
    const std::array<double, 6> oldPos = s_.walls.position;
    for (int w = 0; w < 6; ++w) s_.walls.position[w] += by * s_.walls.velocity[w];
    std::array<double, 6> loadNow{};
    for (int w = 0; w < 6; ++w) {
      loadNow[w] = wallLoad_(w, s_.time);
      work += 0.5 * (s_.wallLoadPrev[w] + loadNow[w]) * (s_.walls.position[w] - oldPos[w]);
    }
    s_.wallLoadPrev = loadNow;
    s_.ledger.wallWork += work;
  }
  s_.ledger.fire += work - (elasticEnergy_() - storedBefore);
}

}  // namespace elaston
