// Contact data from anywhere (elaston analyze): a CSV file of contacts, read and checked row by row. The
// columns are found by name (case-insensitive): force, energy, overlap, id1, id2, tangential_force,
// wall_distance; others are ignored. Every refusal names the file, its line and the column, with the value
// and what is accepted.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "elaston/contact_law.h"

namespace elaston::pipeline {

/// The relative tolerance of the check E = 1/2 Kn overlap^2, made on every sphere-sphere row that has an
/// energy and an overlap when Kn is given: |E - 1/2 Kn overlap^2| <= kEnergyOverlapTolerance *
/// 1/2 Kn overlap^2 (only E >= (1 - tolerance) 1/2 Kn overlap^2 on a row with a nonzero tangential_force,
/// whose energy includes the tangential spring's). The project's own elastons.csv (%.17g numbers, the
/// energy computed as 1/2 kn overlap^2) agrees to rounding, ~1e-16; 1e-3 lets through a file written with
/// four significant digits and refuses a wrong Kn or a swapped column.
inline constexpr double kEnergyOverlapTolerance = 1e-3;

struct ContactsOptions {
  double kn = std::nan("");   ///< Kn if given (> 0): the conversions and the energy check need it
  bool includeWalls = false;  ///< keep the rows with a negative id1 or id2 (contacts with a wall)
  /// A length > 0: leave out the sphere-sphere rows whose wall_distance is below it, as a study with
  /// statistics.wallLayer does (this length = statistics.wallLayer times sample.diameter); 0: keep them.
  /// Needs a wall_distance column (elastons.csv has one).
  double wallLayer = 0;
  /// The file's contact law as --kn gives it: the linear one, E = F^2 / (2 Kn). (The overlap columns'
  /// F = Kn overlap and E = 1/2 Kn overlap^2 are that law's too.)
  EnergyForceRelation relation() const { return EnergyForceRelation{ContactLawKind::Linear, kn}; }
};

struct Contacts {
  std::vector<double> energies;      ///< one per contact kept
  std::vector<double> forces;        ///< one per contact kept, or empty (no force column and no Kn)
  std::size_t rows = 0;              ///< data rows in the file
  std::size_t wallsLeftOut = 0;      ///< rows with a wall, left out (ContactsOptions::includeWalls false)
  std::size_t wallLayerLeftOut = 0;  ///< sphere-sphere rows within ContactsOptions::wallLayer, left out
  /// Rows kept with a negative force and an overlap > 0 (a dashpot pulling), taken as F = 0 as a study
  /// takes them.
  std::size_t pullingForces = 0;
};

/// Reads the contacts CSV text (`origin` names it in messages). Throws PipelineError for: a binary file
/// (a state.h5 given by mistake), no force, energy or overlap column, energies that need Kn without it, a
/// cell that is not a number, a negative or non-finite overlap or energy, a non-finite force or a negative
/// one on a row without an overlap > 0, a wall distance that is not a number, an id that
/// is not an integer, an energy that disagrees with 1/2 Kn overlap^2 (kEnergyOverlapTolerance), a wall
/// layer without a wall_distance column, or no contacts.
Contacts readContacts(const std::string& text, const std::string& origin, const ContactsOptions& options);

}  // namespace elaston::pipeline
