// Contact force kernels: the hot loop of the engine.
#pragma once

#include <array>
#include <cmath>

#include "elaston/contact_law.h"
#include "elaston/state.h"

namespace elaston::detail {

struct ContactParams {
  /// The normal law of the springs (contact_laws.h): the kernels run the instantiation for it.
  ContactLawKind law = ContactLawKind::Linear;
  double kn = 0, gn = 0, kw = 0, kt = 0, gt = 0, mu = 0, dt = 0;
  /// Velocities the dashpots see: the predicted full-step velocities v(t + dt/2) + dt/2 a(t) during a
  /// step (the half-step velocity lags by dt/2, a first-order error), the state's velocities otherwise.
  const Vec3* dashV = nullptr;
  const double* dashWallV = nullptr;
};

/// The normal dashpot force -gn v_n, corrected for a contact that begins or ends within the window
/// [t - dt/2, t + dt/2] over which velocity Verlet applies the force of time t: with tau = delta/|v_n|
/// the time since onset (or until release), the window holds the contact for a fraction 1/2 + tau/dt
/// of its length when tau < dt (assuming v_n steady over one step). Without it the dashpot impulse of
/// every collision is off by O(gn v dt) and restitution converges only at first order.
inline double dashpotForce(double gn, double vn, double delta, double dt) {
  const double full = -gn * vn;
  const double part = -gn * (0.5 * vn + std::copysign(delta, vn) / dt);
  return delta < std::abs(vn) * dt ? part : full;
}

/// Frictionless sphere-sphere forces of pairs [b, e) of the list, added into F, under the law p.law
/// (chosen once per call, outside the loop).
/// The loop has no data-dependent branch but the rare contact onset: non-touching pairs add +0.0
/// through a bit mask (a plain `?:` select was compiled back into a branch on whether the pair touches,
/// and the loop's speed then depended on the code layout).
/// With FD != nullptr the dashpot share of each force is also added into FD (exact energy books).
void pairForcesFrictionless(const State& s, std::int32_t b, std::int32_t e, Vec3* __restrict F,
                            Vec3* __restrict FD, const ContactParams& p);

/// Frictional sphere-sphere forces and torques of pairs [b, e); advances the tangential history by
/// one step when `advance` (a time step), else evaluates the forces of the current springs as they are.
/// The dashpot share goes also into FD and the tangential share into FT.
void pairForcesFrictional(State& s, std::int32_t b, std::int32_t e, Vec3* F, Vec3* T, Vec3* FD, Vec3* FT,
                          const ContactParams& p, bool advance);

struct WallAccum {
  std::array<double, 6> force{};      ///< contact force on each wall along +axis
  std::array<double, 6> dashForce{};  ///< the dashpots' share of it
};

/// Sphere-wall forces (frictionless walls) for the candidates with index in [i0, i1), added into F.
void wallForces(const State& s, std::int32_t i0, std::int32_t i1, Vec3* F, Vec3* FD, WallAccum& acc,
                const ContactParams& p);

}  // namespace elaston::detail
