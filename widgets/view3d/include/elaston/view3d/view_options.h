// What the 3D force-network view draws, and what a click on it hit. Plain data (no Qt, no VTK): the
// widget, the headless renderer and the GUI panels share it.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "elaston/observables.h"
#include "elaston/types.h"

namespace elaston::view3d {

enum class SphereColoring {
  Plain,   ///< one neutral colour
  Energy,  ///< summed elaston energy of the sphere's contacts, through the colour map
};

enum class ClipAxis { None, X, Y, Z };

struct ViewOptions {
  // Spheres. Drawn as shaded impostors of radius sphereScale * R. At 1 they touch and hide the chains,
  // which run between their centres; the default shrinks them so that the network shows through.
  bool showSpheres = true;
  SphereColoring sphereColoring = SphereColoring::Plain;
  double sphereScale = 0.22;

  // Force chains: one segment per contact between the two centres (a wall contact runs from the sphere
  // to its contact point on the wall). Width = chainWidth * <R> * F / <F> (world units, so it scales
  // with the zoom), colour = elaston energy. <F> is the mean |normal force| over all contacts, walls
  // included (the same mean as Observables::meanContactForce).
  bool showChains = true;
  double chainThreshold = 0;  ///< > 0: draw only contacts with F > chainThreshold * <F>; <= 0: all
  double chainWidth = 0.15;
  bool showWallContacts = true;

  // Colour range of the energy map: [0, colorRangeMax] for the chains when colorRangeMax > 0, else
  // [0, the colorQuantile quantile] of all elaston energies (chains) or of all summed sphere energies
  // (spheres): energies have a long tail, and the maximum would leave almost every chain at the bottom
  // of the map. Values above the range take the top colour. The range ignores threshold and clipping,
  // so that a chain keeps its colour while they change.
  double colorRangeMax = 0;
  double colorQuantile = 0.98;
  bool showScalarBar = true;

  // The six walls: the three back faces as if translucent over the background (tinted by wallOpacity;
  // the front faces are culled so that they never veil the packing) and the box edges.
  bool showWalls = true;
  double wallOpacity = 0.15;

  // Clipping: with an axis, only spheres whose centre lies below (clipKeepBelow) or above the plane at
  // lo + clipFraction * (hi - lo) of the current box are drawn, and only chains whose ends both survive.
  ClipAxis clipAxis = ClipAxis::None;
  double clipFraction = 0.5;
  bool clipKeepBelow = true;

  // The default view that resetCamera() restores (z up; degrees about the box centre).
  double azimuth = -35;
  double elevation = 20;
};

/// What a click hit.
struct PickResult {
  enum class Kind { None, Sphere, Chain };
  Kind kind = Kind::None;
  std::int64_t sphereId = -1;      ///< Sphere: its id (sample order)
  double sphereEnergy = 0;         ///< Sphere: summed energy of its elastons (walls included)
  std::int64_t elastonIndex = -1;  ///< Chain: index into Snapshot::elastons
  Elaston contact;                 ///< Chain: the elaston (a, b, overlap, normalForce, energy, ...)
  Vec3 point;                      ///< where the ray hit (world)
  double distance = 0;             ///< along the pick ray from the camera
};

/// The energy colour map (a perceptual dark-violet -> orange -> yellow ramp), t clamped to [0, 1].
/// RGB in [0, 1]. The view's lookup tables and scalar bar are built from it.
std::array<double, 3> energyColor(double t);

/// The region of the image the scalar bar occupies (normalised viewport coordinates, origin at the
/// bottom left): x0, y0, x1, y1. The bar's colour strip lies inside it.
std::array<double, 4> scalarBarRegion();

/// The scalar bar's tick values for a colour range [0, top]: 0 and round multiples (1, 2, 2.5 or 5 times
/// a power of ten) up to top, 4 to 6 of them, so that a figure reads 0, 2, 4, 6, 8 and not 0, 2, 4.01,
/// 6.01, 8.02. {0} when top is not a positive finite number.
std::vector<double> scalarBarTicks(double top);

}  // namespace elaston::view3d
