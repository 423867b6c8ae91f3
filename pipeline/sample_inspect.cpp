#include "pipeline/sample_inspect.h"

#include <algorithm>
#include <limits>

namespace elaston::pipeline {

SphereContacts sphereContacts(const Snapshot& snapshot, std::int64_t sphereId) {
  SphereContacts s;
  for (const Elaston& c : snapshot.elastons) {
    if (c.a != sphereId && c.b != sphereId) continue;
    ++s.contacts;
    s.largestForce = std::max(s.largestForce, c.normalForce);
    s.summedForce += c.normalForce;
    s.largestOverlap = std::max(s.largestOverlap, c.overlap);
    s.energy += c.energy;
  }
  return s;
}

std::string contactEndName(std::int64_t id) {
  // The engine's wall ids, -1 to -6: x-, x+, y-, y+, z-, z+ (observables.h).
  static const char* walls[6] = {"wall x-", "wall x+", "wall y-", "wall y+", "wall z-", "wall z+"};
  if (id >= 0) return "sphere " + std::to_string(id);
  return walls[std::clamp<std::int64_t>(-id - 1, 0, 5)];
}

double relativeForce(const Elaston& contact, const Observables& observables) {
  if (!(observables.meanContactForce > 0)) return std::numeric_limits<double>::quiet_NaN();
  return contact.normalForce / observables.meanContactForce;
}

}  // namespace elaston::pipeline
