#include "elaston/params.h"

#include <string>

#include "elaston/text/numbers.h"
#include "validate.h"

namespace elaston {

using detail::Bound;
using detail::requireNonNegative;
using detail::requirePositive;
using detail::requireRange;

const char* wallName(int wall) {
  static const char* names[6] = {"x-", "x+", "y-", "y+", "z-", "z+"};
  return (wall >= 0 && wall < 6) ? names[wall] : "?";
}

const char* relaxationName(Relaxation r) {
  switch (r) {
    case Relaxation::Dashpot:
      return "dashpot";
    case Relaxation::Viscous:
      return "viscous";
    case Relaxation::Local:
      return "local";
    case Relaxation::Fire:
      return "fire";
    case Relaxation::Fire2:
      return "fire2";
  }
  return "?";
}

void Material::validate() const {
  // Every law the engine runs has a case in detail::withContactLaw (engine/src/contact_laws.h); a law
  // accepted here and missing there would be a run without forces.
  if (law != ContactLawKind::Linear) {
    const std::string value = contactLawName(law) == std::string("?")
                                  ? text::format("%d (not a contact law)", static_cast<int>(law))
                                  : std::string(contactLawName(law)) + " (not implemented yet)";
    throw InvalidParameter("material.law = " + value + "; accepted: linear");
  }
  requirePositive("material.kn", kn);
  requireNonNegative("material.gn", gn);
  requireRange("material.restitution", restitution, 0, Bound::Closed, 1, Bound::Closed);
  requirePositive("material.density", density);
  requireNonNegative("material.mu", mu);
  requirePositive("material.ktOverKn", ktOverKn);
  requireNonNegative("material.gtOverGn", gtOverGn);
  requireNonNegative("material.wallKn", wallKn);
}

void WallControl::validate() const {
  static const char* names[3] = {"walls.stress[x]", "walls.stress[y]", "walls.stress[z]"};
  for (int a = 0; a < 3; ++a) requireNonNegative(names[a], stress[a]);
  requireNonNegative("walls.rampTime", rampTime);
  requirePositive("walls.massFactor", massFactor);
  requireNonNegative("walls.damping", damping);
  requireNonNegative("walls.dampingRatio", dampingRatio);
}

void RelaxationParams::validate() const {
  requireNonNegative("relaxation.viscousZeta", viscousZeta);
  requireRange("relaxation.localLambda", localLambda, 0, Bound::Closed, 1, Bound::Open);
  requireRange("relaxation.fireNMin", fireNMin, 0, Bound::Closed, 1000, Bound::Closed);
  requireRange("relaxation.fireFInc", fireFInc, 1, Bound::Closed, 2, Bound::Closed);
  requireRange("relaxation.fireFDec", fireFDec, 0, Bound::Open, 1, Bound::Open);
  requireRange("relaxation.fireAlpha0", fireAlpha0, 0, Bound::Open, 1, Bound::Open);
  requireRange("relaxation.fireFAlpha", fireFAlpha, 0, Bound::Open, 1, Bound::Closed);
  requireRange("relaxation.fireDtMaxFactor", fireDtMaxFactor, 1, Bound::Closed, 10, Bound::Closed);
  requireRange("relaxation.fire2Delay", fire2Delay, 0, Bound::Closed, 1000, Bound::Closed);
  requireRange("relaxation.fire2Alpha0", fire2Alpha0, 0, Bound::Open, 1, Bound::Open);
  requireRange("relaxation.fire2DtMaxFactor", fire2DtMaxFactor, 1, Bound::Closed, 20, Bound::Closed);
  requireRange("relaxation.fire2DtMinFactor", fire2DtMinFactor, 0, Bound::Open, 1, Bound::Closed);
  requireRange("relaxation.preloadLevel", preloadLevel, 0, Bound::Closed, 0.1, Bound::Closed);
  requireRange("relaxation.preloadStages", preloadStages, 1, Bound::Closed, 20, Bound::Closed);
  requireRange("relaxation.preloadTolerance", preloadTolerance, 0, Bound::Open, 1, Bound::Closed);
}

void Tolerances::validate() const {
  requirePositive("tolerances.unbalancedForce", unbalancedForce);
  requirePositive("tolerances.kineticRatio", kineticRatio);
  requirePositive("tolerances.wallStress", wallStress);
  requireRange("tolerances.checkInterval", checkInterval, 1, Bound::Closed, 1e6, Bound::Closed);
  requireRange("tolerances.maxSteps", static_cast<double>(maxSteps), 1, Bound::Closed, 1e15, Bound::Closed);
}

void IntegrationParams::validate() const {
  requireRange("integration.dtFactor", dtFactor, 0, Bound::Open, 0.5, Bound::Closed);
  requireNonNegative("integration.dt", dt);
  requireRange("integration.skin", skin, 0, Bound::Open, 2, Bound::Closed);
  requireRange("integration.lanes", lanes, 1, Bound::Closed, 64, Bound::Closed);
  requireRange("integration.checkpointInterval", static_cast<double>(checkpointInterval), 1, Bound::Closed,
               1e15, Bound::Closed);
  requireRange("integration.gravity.x", gravity.x, -INFINITY, Bound::Open, INFINITY, Bound::Open);
  requireRange("integration.gravity.y", gravity.y, -INFINITY, Bound::Open, INFINITY, Bound::Open);
  requireRange("integration.gravity.z", gravity.z, -INFINITY, Bound::Open, INFINITY, Bound::Open);
}

void SimulationConfig::validate() const {
  material.validate();
  walls.validate();
  relaxation.validate();
  tolerances.validate();
  integration.validate();
  // Six stress-controlled walls each carry sigma A, so the sample's weight is balanced by nothing: the
  // whole assembly falls, and no static equilibrium exists (a run would only reach its step limit).
  const Vec3& g = integration.gravity;
  if (walls.mode == WallMode::StressControlled && (g.x != 0 || g.y != 0 || g.z != 0)) {
    throw InvalidParameter(
        text::format("integration.gravity = (%g, %g, %g)", g.x, g.y, g.z) +
        " with walls.mode = stress-controlled has no static equilibrium (each wall carries "
        "sigma x area, nothing carries the weight); accepted: gravity (0, 0, 0) with "
        "stress-controlled walls, any gravity with fixed walls or none");
  }
}

}  // namespace elaston
