#include "window/exports.h"

#include "pipeline/files.h"

namespace elaston::window {

std::string elastonsCsv(const Snapshot& snapshot) {
  using pipeline::exact;
  std::string s;
  s.reserve(snapshot.elastons.size() * 200 + 512);
  s += "# Elaston Workbench: every contact at step " + std::to_string(snapshot.observables.step) +
       ". id < 0 is a wall (-1..-6 = x-,x+,y-,y+,z-,z+).\n"
       "# force = normal force (repulsive > 0), energy = 1/2 kn overlap^2 (+ 1/2 kt |xi|^2), normal from id2 "
       "to id1, branch from id2's centre (or the wall contact point) to id1's centre.\n";
  s +=
      "id1,id2,overlap,force,tangential_force,energy,normal_x,normal_y,normal_z,branch_x,branch_y,branch_z\n";
  for (const Elaston& c : snapshot.elastons) {
    s += std::to_string(c.a) + "," + std::to_string(c.b) + "," + exact(c.overlap) + "," +
         exact(c.normalForce) + "," + exact(c.tangentialForce) + "," + exact(c.energy) + "," +
         exact(c.normal.x) + "," + exact(c.normal.y) + "," + exact(c.normal.z) + "," + exact(c.branch.x) +
         "," + exact(c.branch.y) + "," + exact(c.branch.z) + "\n";
  }
  return s;
}

}  // namespace elaston::window
