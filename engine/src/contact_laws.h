// The normal contact laws as types: the force kernels, the stored energies of the observables and the
// time step are templates on a law (resolved once, outside every loop, by withContactLaw), so the hot
// loop makes no indirect call and no switch per pair.
//
// A law is a stateless type with
//   kind                           its ContactLawKind
//   elasticForce(k, delta)         the elastic normal force at overlap delta > 0 (stiffness k)
//   storedEnergy(k, delta)         the energy its spring stores at overlap delta > 0
//   stepStiffness(k)               the stiffness the time step and the viscous damping must resolve
//   restitutionDashpot(m, k, e)    the normal dashpot giving restitution e for two spheres of mass m
//   relation(k)                    the energy-force relation the statistics use
// Adding a law (Hertz: F = k delta^1.5) is one new type here plus its case in withContactLaw, and its
// acceptance in Material::validate (engine/src/params.cpp). The dashpot and the tangential spring
// (pairForcesFrictional) are the linear law's; a Hertz-Mindlin law would scale them with the contact
// radius as well.
#pragma once

#include <cmath>
#include <string>

#include "elaston/contact_law.h"
#include "elaston/types.h"

namespace elaston::detail {

/// The letter's linear spring F = Kn delta (the dashpot -Gn v_n is added by the kernels).
struct LinearLaw {
  static constexpr ContactLawKind kind = ContactLawKind::Linear;
  static double elasticForce(double k, double delta) { return k * delta; }
  static double storedEnergy(double k, double delta) { return 0.5 * k * delta * delta; }
  static double stepStiffness(double k) { return k; }
  /// gamma = 2 sqrt(m_eff k) (-ln e) / sqrt(pi^2 + ln^2 e), m_eff = m / 2 (two equal spheres).
  static double restitutionDashpot(double m, double k, double e) {
    const double le = std::log(e);
    return 2 * std::sqrt(0.5 * m * k) * (-le) / std::sqrt(M_PI * M_PI + le * le);
  }
  static EnergyForceRelation relation(double k) { return {kind, k}; }
};

/// Calls f(Law{}) for the law of kind k: the one switch from the run's configuration to a law type.
template <class F>
decltype(auto) withContactLaw(ContactLawKind k, F&& f) {
  switch (k) {
    case ContactLawKind::Linear:
      return f(LinearLaw{});
    case ContactLawKind::Hertz:  // refused by Material::validate until its law type exists
      break;
  }
  throw InvalidParameter(std::string("material.law = ") + contactLawName(k) +
                         " has no implementation in the engine; accepted: linear");
}

}  // namespace elaston::detail
