// The energy-force relation of a contact law: how the statistics go from a contact's force to the
// elastic energy its spring stores and back, without knowing which law the engine ran.
//   linear spring F = k delta:          E = F^2 / (2 k),            F = sqrt(2 k E)
//   Hertz F = k delta^(3/2):            E = 2/5 k delta^(5/2) = 2/5 F^(5/3) k^(-2/3),
//                                       F = (5/2 E)^(3/5) k^(2/5)
#pragma once

#include <cmath>

namespace elaston {

/// The contact laws the engine knows. Linear: the letter's spring-dashpot law F = Kn delta - Gn v_n.
enum class ContactLawKind { Linear, Hertz };

/// The law's name as configurations spell it ("linear", "hertz"); "?" for a value outside the enum.
inline const char* contactLawName(ContactLawKind k) {
  switch (k) {
    case ContactLawKind::Linear:
      return "linear";
    case ContactLawKind::Hertz:
      return "hertz";
  }
  return "?";
}

struct EnergyForceRelation {
  ContactLawKind kind = ContactLawKind::Linear;
  double stiffness = 1.0;  ///< Kn of the linear law (force / length), k_H of Hertz (force / length^1.5)

  /// The energy stored by a contact carrying the normal force F >= 0.
  double energyFromForce(double F) const {
    if (kind == ContactLawKind::Linear) return F * F / (2.0 * stiffness);
    return 0.4 * std::pow(F, 5.0 / 3.0) * std::pow(stiffness, -2.0 / 3.0);
  }
  /// The normal force of a contact storing the energy E >= 0.
  double forceFromEnergy(double E) const {
    if (kind == ContactLawKind::Linear) return std::sqrt(2.0 * stiffness * E);
    return std::pow(2.5 * E, 0.6) * std::pow(stiffness, 0.4);
  }
};

}  // namespace elaston
