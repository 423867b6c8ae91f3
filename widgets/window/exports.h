// Plain-text exports of the live sample.
#pragma once

#include <string>

#include "elaston/simulation.h"

namespace elaston::window {

/// Every contact of a snapshot as CSV, in the columns of the sweep's samples/<id>/elastons.csv
/// (id1, id2, overlap, force, tangential_force, energy, normal_xyz, branch_xyz; walls are ids -1..-6).
std::string elastonsCsv(const Snapshot& snapshot);

}  // namespace elaston::window
