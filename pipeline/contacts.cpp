#include "pipeline/contacts.h"

#include <cmath>

#include "elaston/text/numbers.h"
#include "pipeline/files.h"
#include "pipeline/statefile/state_file.h"

namespace elaston::pipeline {

namespace {
// "line 7, column 3 (energy)": where a cell is, as an editor shows it.
std::string where(const std::string& origin, const CsvTable& t, std::size_t row, int col) {
  return origin + ": line " + std::to_string(t.lines.at(row)) + ", column " + std::to_string(col + 1) + " (" +
         t.header.at(static_cast<std::size_t>(col)) + ")";
}
}  // namespace

Contacts readContacts(const std::string& text, const std::string& origin, const ContactsOptions& o) {
  if (text.rfind("\x89HDF", 0) == 0 || text.find('\0') != std::string::npos)
    throw PipelineError(origin + " is a binary file" + (text.rfind("\x89HDF", 0) == 0 ? " (HDF5)" : "") +
                        ", not a CSV; accepted: comma-separated text with a header row (for a saved state, "
                        "its samples/<id>/elastons.csv)");
  const CsvTable t = parseCsv(text, origin);
  const int cf = t.column("force"), ce = t.column("energy"), co = t.column("overlap"), c1 = t.column("id1"),
            c2 = t.column("id2"), ct = t.column("tangential_force"), cw = t.column("wall_distance");
  if (cf < 0 && ce < 0 && co < 0) {
    // A LAMMPS `dump local` or a YADE text export is separated by blanks: say so rather than only
    // "no column named force".
    const bool blanks = t.header.size() == 1 && t.header[0].find_first_of(" \t") != std::string::npos;
    std::string h;
    for (auto& c : t.header) h += (h.empty() ? "" : ",") + c;
    throw PipelineError(
        origin + ": no column named force, energy or overlap (header: " + h + ")" +
        (blanks ? "; the columns seem separated by blanks: accepted comma-separated columns" : ""));
  }
  const double kn = o.kn;
  const EnergyForceRelation relation = o.relation();
  const bool haveKn = std::isfinite(kn) && kn > 0;
  if (ce < 0 && !haveKn)
    throw PipelineError(origin +
                        (cf >= 0 ? ": without an energy column the energies come from E = F^2 / (2 Kn)"
                                 : ": without an energy column the energies come from E = Kn overlap^2 / 2") +
                        ": give --kn");
  if (!(o.wallLayer >= 0) || !std::isfinite(o.wallLayer))
    throw PipelineError("the wall layer " + text::shortest(o.wallLayer) +
                        " is out of range: accepted a length in [0, inf)");
  if (o.wallLayer > 0 && cw < 0)
    throw PipelineError(origin +
                        ": no column named wall_distance: a wall layer needs each contact's distance to the "
                        "nearest wall (elastons.csv has it)");
  Contacts c;
  c.rows = t.rows.size();
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    // A finite number >= 0 (an overlap, a force, an energy).
    auto value = [&](int col, const char* what) {
      const std::string& s = row[static_cast<std::size_t>(col)];
      const auto v = text::parseDouble(s);
      if (!v)
        throw PipelineError(where(origin, t, r, col) + " = '" + s +
                            "' is not a number; accepted a finite number >= 0 (C notation: 1.5e-3)");
      if (!std::isfinite(*v) || *v < 0)
        throw PipelineError(where(origin, t, r, col) + " = '" + s +
                            "': " + (std::isfinite(*v) ? "a negative " : "a non-finite ") + what +
                            "; accepted a finite number >= 0" +
                            (col == cf && std::isfinite(*v)
                                 ? " (a negative force only with an overlap > 0: a dashpot pulling)"
                                 : ""));
      return *v;
    };
    auto id = [&](int col) -> long long {
      if (col < 0) return 0;
      const std::string& s = row[static_cast<std::size_t>(col)];
      const auto v = text::parseInt64(s);
      if (!v)
        throw PipelineError(where(origin, t, r, col) + " = '" + s +
                            "' is not an integer; accepted an integer id (< 0 for a wall)");
      return *v;
    };
    const bool wall = id(c1) < 0 || id(c2) < 0;
    const double E = ce >= 0 ? value(ce, "energy") : std::nan("");
    const double d = co >= 0 ? value(co, "overlap") : std::nan("");
    // A spring-dashpot contact whose spring is compressed (overlap > 0) carries a negative normal force
    // while its dashpot pulls it apart faster than the spring pushes (F = Kn delta - Gn v_n, as the
    // engine and LAMMPS gran/hooke leave it): taken as F = 0, as a study's statistics take it
    // (contactStatistics). Without an overlap > 0 a negative force is refused (a sign convention or a
    // column mixed up).
    double F = std::nan("");
    if (cf >= 0) {
      const std::string& s = row[static_cast<std::size_t>(cf)];
      const auto v = text::parseDouble(s);
      if (v && std::isfinite(*v) && *v < 0 && d > 0) {
        F = 0;
        ++c.pullingForces;
      } else {
        F = value(cf, "force");
      }
    }
    // Checked on sphere-sphere rows only: a wall's stiffness may differ from Kn (material.wallKn).
    if (ce >= 0 && co >= 0 && haveKn && !wall) {
      const double normal = 0.5 * kn * d * d;
      const bool tangential =
          ct >= 0 && text::parseDouble(row[static_cast<std::size_t>(ct)]).value_or(0) != 0;
      const double tol = kEnergyOverlapTolerance * normal;
      if (E < normal - tol || (!tangential && E > normal + tol))
        throw PipelineError(
            where(origin, t, r, ce) + " = '" + row[static_cast<std::size_t>(ce)] +
            "' disagrees with 1/2 Kn overlap^2 = " + text::format("%.17g", normal) +
            " (Kn = " + text::shortest(kn) + ", overlap = " + row[static_cast<std::size_t>(co)] +
            ") by more than the relative tolerance " + text::shortest(kEnergyOverlapTolerance) +
            (ct >= 0 ? " (with a nonzero tangential_force, E may exceed it: the tangential "
                       "spring's energy)"
                     : "") +
            "; check --kn and the columns");
    }
    if (wall && !o.includeWalls) {
      ++c.wallsLeftOut;
      continue;
    }
    // The bulk's statistics, as bulkContactStatistics takes them: a sphere-sphere contact nearer to a wall
    // than the layer is left out.
    // (A contact point pushed past a wall has a negative distance: it is within the layer too.)
    auto distance = [&] {
      const std::string& s = row[static_cast<std::size_t>(cw)];
      const auto v = text::parseDouble(s);
      if (!v || std::isnan(*v))
        throw PipelineError(where(origin, t, r, cw) + " = '" + s +
                            "' is not a number; accepted a distance (C notation: 1.5e-3)");
      return *v;
    };
    if (!wall && o.wallLayer > 0 && distance() < o.wallLayer) {
      ++c.wallLayerLeftOut;
      continue;
    }
    double force = F;
    if (cf < 0 && co >= 0 && haveKn) force = kn * d;
    const double energy = ce >= 0 ? E : relation.energyFromForce(force);
    // A finite cell may still give a derived force or energy beyond a double (F = 1e200: F^2 overflows).
    if (!std::isfinite(energy) || (cf < 0 && co >= 0 && !std::isfinite(force))) {
      const int col = cf >= 0 ? cf : co;
      throw PipelineError(where(origin, t, r, col) + " = '" + row[static_cast<std::size_t>(col)] +
                          "' gives " +
                          (std::isfinite(force) ? "an energy E = F^2 / (2 Kn)" : "a force F = Kn overlap") +
                          " beyond the range of a double (Kn = " + text::shortest(kn) +
                          "); accepted values whose derived energy is finite (below about 1e308)");
    }
    c.energies.push_back(energy);
    if (std::isfinite(force)) c.forces.push_back(force);
  }
  if (c.energies.empty())
    throw PipelineError(origin + ": no contacts to analyse (" + std::to_string(t.rows.size()) + " data rows" +
                        (c.wallsLeftOut ? ", " + std::to_string(c.wallsLeftOut) +
                                              " of them wall contacts, left out without --include-walls"
                                        : "") +
                        (c.wallLayerLeftOut ? ", " + std::to_string(c.wallLayerLeftOut) +
                                                  " of them within the wall layer, left out"
                                            : "") +
                        ")");
  return c;
}

}  // namespace elaston::pipeline
