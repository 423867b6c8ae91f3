// Wall control: the applied stress and its ramp, the loads on the walls, the walls' own time-step
// scale and their half kick (stress-controlled walls are bodies moving along their normals).
#include <algorithm>
#include <cmath>

#include "elaston/simulation.h"
#include "sim_impl.h"

namespace elaston {

using detail::dampingForce;
using detail::KickBooks;

double Simulation::currentAppliedStress(int axis, double t) const {
  const WallControl& wc = s_.config.walls;
  const double from = s_.walls.rampFrom[axis], to = wc.stress[axis];
  if (wc.rampTime <= 0) return to;
  const double u = std::clamp((t - s_.walls.rampStart) / wc.rampTime, 0.0, 1.0);
  return from + (to - from) * u;
}

double Simulation::faceArea_(int axis) const {
  const auto& p = s_.walls.position;
  const int b = (axis + 1) % 3, c = (axis + 2) % 3;
  return std::max(p[2 * b + 1] - p[2 * b], 0.0) * std::max(p[2 * c + 1] - p[2 * c], 0.0);
}

// Applied load on wall w along +axis (inward for the low wall).
double Simulation::wallLoad_(int w, double t) const {
  if (s_.config.walls.mode != WallMode::StressControlled) return 0;
  const int a = wallAxis(w);
  const double F = currentAppliedStress(a, t) * faceArea_(a);
  return wallIsHigh(w) ? -F : F;
}

// The stress-controlled walls' counterpart of springStepScale: a wall of mass M on at most n contacts
// (the densest packing of the smallest spheres on its face, n = A / (2 sqrt(3) R_min^2)) oscillates at
// omega^2 = n k_w / M, damped by its n dashpots and its own damping. Scaled like the spheres' (whose
// fastest mode has omega^2 <~ 8 k / m), the default wall (a monolayer of mean spheres) gives 2.3
// sqrt(m / k_w) against the spheres' 0.86 sqrt(m / k): it binds only for walls below ~0.14 of that
// mass, which were stopped as blow-ups before (walls.massFactor 0.01: "energy rose" at step 50).
double Simulation::wallStepScale_() const {
  if (s_.config.walls.mode != WallMode::StressControlled) return INFINITY;
  double rMin = INFINITY;
  for (double r : s_.radius) rMin = std::min(rMin, r);
  const double kw = impl_->cp.kw, gn = impl_->cp.gn;
  double scale = INFINITY;
  for (int w = 0; w < 6; ++w) {
    const int a = wallAxis(w);
    const double M = s_.walls.mass[w];
    const double n = std::max(faceArea_(a) / (2 * std::sqrt(3.0) * rMin * rMin), 1.0);
    const double cw = s_.config.walls.damping + s_.config.walls.dampingRatio * 2 * std::sqrt(M * kw);
    const double zeta = (n * gn + cw) / (2 * std::sqrt(n * kw * M));
    // sqrt(8) / omega: the same margin as the spheres' scale, whose omega_max^2 is <~ 8 k / m.
    scale = std::min(scale, std::sqrt(8 * M / (n * kw)) * (std::sqrt(1 + zeta * zeta) - zeta));
  }
  return scale;
}

void Simulation::wallHalfKick_(double h, KickBooks& kb) {
  const Relaxation method = s_.config.relaxation.method;
  const bool damped = method == Relaxation::Viscous || method == Relaxation::Local;
  for (int w = 0; w < 6; ++w) {
    double& V = s_.walls.velocity[w];
    const double M = s_.walls.mass[w], V0 = V;
    const double Fw = s_.walls.force[w] + s_.wallLoadPrev[w];
    const double cw =
        s_.config.walls.damping + s_.config.walls.dampingRatio * 2 * std::sqrt(M * impl_->cp.kw);
    const double own = -cw * V0;
    const double fd =
        damped ? dampingForce(method, Fw, V0, M, impl_->viscousC, s_.config.relaxation.localLambda) : 0;
    V += h * (Fw + own + fd) / M;
    const double avg = 0.5 * (V0 + V);
    s_.ledger.wallDamping -= h * own * avg;
    kb.dashpot -= h * s_.walls.dashForce[w] * avg;
    if (method == Relaxation::Viscous) kb.viscous -= h * fd * avg;
    if (method == Relaxation::Local) kb.local -= h * fd * avg;
  }
}

// Walls: the spheres' half kick and drift, under contact force + applied load - damping; the predicted
// full-step velocities for the dashpots; the largest wall displacement since the last neighbour build.
void Simulation::kickDriftWalls_(detail::StepContext& sc) {
  Impl& I = *impl_;
  sc.wallPosBefore = s_.walls.position;
  if (!sc.movingWalls) return;
  const double dt = sc.dt, h = sc.h;
  wallHalfKick_(h, sc.kb);
  for (int w = 0; w < 6; ++w) {
    I.wallVp[w] = s_.walls.velocity[w] + h * (s_.walls.force[w] + s_.wallLoadPrev[w]) / s_.walls.mass[w];
    s_.walls.position[w] += dt * s_.walls.velocity[w];
    sc.maxWallDisp = std::max(sc.maxWallDisp, std::abs(s_.walls.position[w] - s_.list.wallRef[w]));
  }
}

// Work of the applied loads over the drift (trapezoid in the load, exact in the displacement), with the
// loads at the step's new time.
void Simulation::bookLoadWork_(const detail::StepContext& sc) {
  std::array<double, 6> loadNow{};
  for (int w = 0; w < 6; ++w) {
    loadNow[w] = wallLoad_(w, s_.time);
    s_.ledger.wallWork +=
        0.5 * (s_.wallLoadPrev[w] + loadNow[w]) * (s_.walls.position[w] - sc.wallPosBefore[w]);
  }
  s_.wallLoadPrev = loadNow;
}

// Walls: the second half kick under the new contact forces, and FIRE's sums over the walls.
void Simulation::kickWalls_(detail::StepContext& sc) {
  if (!sc.movingWalls) return;
  wallHalfKick_(sc.h, sc.kb);
  double wallP = 0, wallF2 = 0, wallV2 = 0, wallKe = 0;
  for (int w = 0; w < 6; ++w) {
    const double V = s_.walls.velocity[w], Fw = s_.walls.force[w] + s_.wallLoadPrev[w];
    wallP += Fw * V;
    wallF2 += Fw * Fw;
    wallV2 += V * V;
    wallKe += 0.5 * s_.walls.mass[w] * V * V;
  }
  sc.wallPower = wallP, sc.wallF2 = wallF2, sc.wallV2 = wallV2, sc.wallKinetic = wallKe;
}

}  // namespace elaston
