// What the workbench reads off a shown sample when a sphere or a contact is picked: a sphere's contacts
// with their summed and largest force, largest overlap and stored energy; the name of a contact's end
// (a sphere or one of the six walls); a contact's force relative to the sample's mean contact force.
#pragma once

#include <cstdint>
#include <string>

#include "elaston/simulation.h"

namespace elaston::pipeline {

/// The contacts of one sphere in a snapshot (sphere-sphere and sphere-wall alike).
struct SphereContacts {
  int contacts = 0;
  double summedForce = 0;     ///< sum of the normal forces
  double largestForce = 0;    ///< the largest normal force (0 with no contact)
  double largestOverlap = 0;  ///< the largest overlap (0 with no contact)
  double energy = 0;          ///< summed elastic energy of its contacts
};

/// The contacts of sphere `sphereId` among `snapshot.elastons` (all zero for an id with no contact).
SphereContacts sphereContacts(const Snapshot& snapshot, std::int64_t sphereId);

/// "sphere 12" for a sphere id >= 0; "wall x-", "wall x+", ..., "wall z+" for the walls' ids -1 to -6.
std::string contactEndName(std::int64_t id);

/// F / <F>: the contact's normal force over the snapshot's mean contact force; NaN when that mean is
/// not > 0 (no contact yet).
double relativeForce(const Elaston& contact, const Observables& observables);

}  // namespace elaston::pipeline
