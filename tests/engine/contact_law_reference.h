#pragma once
// The contact law's normal dashpot written out from docs/engine.md, independently of the engine's code,
// for the kernels' bit-for-bit reference tests.

#include <cmath>

namespace elaston::test {

/// The normal dashpot force at overlap delta > 0 and normal velocity vn (positive when separating):
/// -gn vn, except for a contact that starts or ends within the window [t - dt/2, t + dt/2] over which
/// velocity Verlet applies the force of time t, i.e. when tau = delta / |vn| < dt: the dashpot then acts
/// over the fraction 1/2 + tau/dt of the window, -gn vn (1/2 + tau/dt). That product is written here as
/// -gn (vn/2 + sign(vn) delta/dt), the same value with the kernels' rounding (vn (tau/dt) would add
/// two roundings of its own), and tau < dt as delta < |vn| dt (no division, so no rounding at the edge);
/// test_pair_kernel.cpp checks that the product form agrees with this one to rounding.
inline double referenceDashpot(double gn, double vn, double delta, double dt) {
  const bool withinOneStepOfItsEnds = delta < std::abs(vn) * dt;
  if (!withinOneStepOfItsEnds) return -gn * vn;
  const double signedDelta = vn < 0 ? -delta : delta;  // vn != 0 here, and delta > 0
  return -gn * (0.5 * vn + signedDelta / dt);
}

}  // namespace elaston::test
