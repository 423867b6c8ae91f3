// What can be measured on a simulation at any step, and the contacts ("elastons").
#pragma once

#include <array>
#include <cstdint>
#include <limits>

#include "elaston/types.h"

namespace elaston {

/// Energy ledger. Work done on the system by the wall loads (and by parameter changes, e.g. a jump in
/// Kn, which changes the stored energy of existing overlaps) must equal what is stored plus what
/// the dissipation mechanisms took: wallWork + injected = kinetic + elastic + dissipated(), to O(dt^2).
struct EnergyLedger {
  double kineticSpheres = 0;  ///< translational + rotational
  double kineticWalls = 0;
  double elasticNormal = 0;      ///< sum 1/2 kn delta^2 over all contacts (walls included)
  double elasticTangential = 0;  ///< sum 1/2 kt |xi|^2
  double wallWork = 0;           ///< work of the applied wall loads
  double gravityWork = 0;
  double injected = 0;  ///< energy added by parameter changes (Kn jumps)
  double dashpot = 0;   ///< normal (and tangential) contact dashpots
  double friction = 0;  ///< Coulomb sliding
  double wallDamping = 0;
  double viscous = 0;  ///< global viscous damping
  double local = 0;    ///< Cundall local damping
  double fire = 0;     ///< kinetic energy removed by FIRE's velocity mixing and resets
  double kinetic() const { return kineticSpheres + kineticWalls; }
  double elastic() const { return elasticNormal + elasticTangential; }
  double dissipated() const { return dashpot + friction + wallDamping + viscous + local + fire; }
  double input() const { return wallWork + gravityWork + injected; }
  /// (kinetic + elastic + dissipated - input) / max(input, kinetic + elastic): 0 when the books close.
  double relativeImbalance() const;
};

struct Observables {
  std::int64_t step = 0;
  double time = 0, dt = 0;
  EnergyLedger energy;
  /// Love-Weber stress (1/V) sum_c f_i l_j over contacts, walls included (compression positive).
  std::array<std::array<double, 3>, 3> stress{};
  double meanStress = 0;                  ///< trace / 3
  std::array<double, 6> wallStress{};     ///< contact force on each wall / current face area
  std::array<double, 3> appliedStress{};  ///< applied (ramped) stress on each axis
  std::array<double, 3> targetStress{};
  Box box;
  double volume = 0;
  double packingFraction = 0;
  std::int64_t spheres = 0;
  std::int64_t contacts = 0;      ///< sphere-sphere contacts
  std::int64_t wallContacts = 0;  ///< sphere-wall contacts
  double coordination = 0;        ///< 2 * sphere-sphere contacts / spheres
  std::int64_t rattlers = 0;      ///< spheres with fewer than rattlerThreshold contacts, found iteratively
  double coordinationNonRattler = 0;  ///< mean contacts (walls included) of the non-rattlers
  /// Contacts between non-rattlers, sphere-sphere and sphere-wall (the constraints of the rigid network).
  std::int64_t nonRattlerContacts = 0;
  /// Excess coordination over isostaticity, 2 (N_c - N_dof) / N_nr: N_c = nonRattlerContacts, N_dof =
  /// 3 N_nr degrees of freedom of the non-rattlers, plus 3 with stress-controlled walls (6 wall
  /// translations less the 3 translations of the whole, which cost no work). A stable frictionless
  /// packing has it >= 0, and jamming theory has it grow like p^(1/2) for these linear contacts (O'Hern
  /// et al., PRE 68, 011306, 2003). NaN with friction (no sharp isostatic count), without walls, or
  /// without non-rattlers.
  double excessCoordination = std::numeric_limits<double>::quiet_NaN();
  double unbalancedForce = 0;  ///< mean |net force| / mean |contact force|
  double kineticRatio = 0;     ///< E_kin of the load-bearing spheres and the walls / E_elastic
  double kineticRattlers = 0;  ///< E_kin of the rattlers (left out of kineticRatio)
  double wallStressError = 0;  ///< max relative error of the wall stresses against their targets
  double meanContactForce = 0;
  bool rampDone = false;
};

/// One contact. Ids: spheres >= 0 (as in the Sample), walls -1..-6 (x-, x+, y-, y+, z-, z+).
struct Elaston {
  std::int64_t a = 0, b = 0;
  double overlap = 0;
  double normalForce = 0;      ///< kn * overlap - gn * v_n (repulsive positive)
  double tangentialForce = 0;  ///< |Ft|
  double energy = 0;           ///< 1/2 kn overlap^2 + 1/2 kt |xi|^2
  Vec3 normal;                 ///< unit vector from b to a
  Vec3 branch;                 ///< from b's centre (or the contact point on the wall) to a's centre
};

}  // namespace elaston
