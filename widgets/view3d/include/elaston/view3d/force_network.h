// The force network as drawable data, built from a Snapshot and the view options, and picking on it.
// No Qt, no VTK: the view turns this into geometry, and the tests check it without a display.
#pragma once

#include <cstdint>
#include <vector>

#include "elaston/simulation.h"
#include "elaston/view3d/view_options.h"

namespace elaston::view3d {

struct DrawnChain {
  std::int32_t elaston = 0;  ///< index into Snapshot::elastons
  Vec3 p0, p1;               ///< a's centre; b's centre, or the contact point on the wall
  double width = 0;          ///< world units
  double r0 = 0, r1 = 0;     ///< drawn sphere radius at each end (0: none): the ribbon starts at the surfaces
};

struct ForceNetwork {
  std::vector<std::int32_t> spheres;         ///< ids of the drawn spheres (clipping applied)
  std::vector<double> sphereEnergy;          ///< per sphere id (all spheres): summed elaston energy
  std::vector<unsigned char> sphereVisible;  ///< per sphere id: survives the clipping plane
  std::vector<DrawnChain> chains;            ///< drawn chains (threshold, wall and clipping options applied)
  double meanForce = 0;                      ///< <|F|> over all elastons
  double meanRadius = 0;
  double chainColorMax = 1;   ///< top of the chain energy colour range (options.colorRangeMax if set)
  double sphereColorMax = 1;  ///< top of the summed sphere energy colour range (always automatic)
  Box box;                    ///< the walls (Observables::box; the spheres' extent if that is empty)
};

/// Fills `out` (its vectors keep their capacity: called a few times a second on large packings).
/// Elastons whose ids are out of range for the snapshot are ignored.
void buildForceNetwork(const Snapshot& snap, const ViewOptions& options, ForceNetwork& out);

/// A pick ray from the camera. A hit within `tolerancePixels` of a chain's axis counts even when the
/// chain is thinner than that; worldPerPixel(t) = worldPerPixel0 + worldPerPixelSlope * t converts
/// (t = distance along the ray; perspective: slope > 0, parallel projection: slope = 0).
struct PickRay {
  Vec3 origin;
  Vec3 direction;  ///< unit
  double worldPerPixel0 = 0;
  double worldPerPixelSlope = 0;
  double tolerancePixels = 3;
};

/// The nearest drawn sphere (drawn radius sphereScale * R) or chain along the ray; Kind::None if none.
PickResult pickForceNetwork(const Snapshot& snap, const ForceNetwork& net, const ViewOptions& options,
                            const PickRay& ray);

/// The q-quantile (0..1) of the values, by selection on a scratch copy (O(n)). 0 for no values.
double quantile(const std::vector<double>& values, double q, std::vector<double>& scratch);

}  // namespace elaston::view3d
