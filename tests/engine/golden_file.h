#pragma once
// The golden reference files of tests/engine/golden/: what one holds, and reading and writing it. The
// format is documented at the top of every file (kGoldenHeader below); numbers are written with
// text::exact (%.17g, C locale), so a written file reads back bit for bit.

#include <array>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "elaston/text/numbers.h"
#include "elaston/types.h"

namespace elaston::test {

inline constexpr const char* kGoldenHeader =
    R"(# Elaston golden reference: a small relaxed packing, its contact forces, stress and energies.
#
# Checked by tests/engine/test_golden.cpp (ctest -R Golden). Regenerate from the current engine with
#   ELASTON_REGENERATE_GOLDEN=1 ctest --test-dir build/release -R Golden        (frames only)
#   ELASTON_REGENERATE_GOLDEN=packing ctest --test-dir build/release -R Golden  (the packing as well)
# and commit the files with the reason: a changed reference is a changed engine.
#
# One record per line, fields separated by spaces; numbers %.17g in the C locale; '#' starts a comment.
# Input:
#   config kn <> gn <> mu <> ktOverKn <> gtOverGn <> wallKn <> density <> dt <> steps <>
#       the material; walls Fixed at the positions below; Relaxation::Dashpot; one lane; fixed dt
#   walls <x-> <x+> <y-> <y+> <z-> <z+>          wall plane coordinates (the sample's box)
#   sphere <id> <x> <y> <z> <r> <vx> <vy> <vz>   position, radius, the velocity of frame "moving"
# Expected, one block per frame:
#   frame rest      the packing loaded at rest (spring forces only)
#   frame moving    the same positions with the velocities above set (the dashpots' share added)
#   frame stepped   after <steps> steps from "moving" (tangential springs and Coulomb sliding with mu > 0)
#   contact <a> <b> <overlap> <Fn> <Ft> <energy> <Fx> <Fy> <Fz>
#       one per contact, sorted by (a, b); b < 0 is a wall (-1..-6 = x-, x+, y-, y+, z-, z+); Fn the
#       normal force (repulsive positive), Ft |tangential force|, energy its stored elastic energy, and
#       (Fx, Fy, Fz) = Fn n the normal force vector on a (n the unit normal from b to a)
#   force <id> <fx> <fy> <fz> <tx> <ty> <tz>     net force and torque on each sphere (torque 0 when mu = 0)
#   stress <s_xx> <s_xy> <s_xz> <s_yx> <s_yy> <s_yz> <s_zx> <s_zy> <s_zz>   Love-Weber stress
#   wallforce <x-> <x+> <y-> <y+> <z-> <z+>      contact force on each wall along +axis
#   totals <contacts> <wallContacts> <elasticNormal> <elasticTangential> <kineticSpheres> <dashpot> <friction>
#       sphere-sphere and sphere-wall contact counts, energies, and the energy the dashpots and Coulomb
#       sliding took over the steps (0 before them)
#   end
)";

struct GoldenConfig {
  double kn = 1e4, gn = 16, mu = 0, ktOverKn = 2.0 / 7.0, gtOverGn = 0, wallKn = 0, density = 1, dt = 1e-3;
  std::int64_t steps = 0;
};

struct GoldenContact {
  std::int64_t a = 0, b = 0;
  double overlap = 0, fn = 0, ft = 0, energy = 0;
  Vec3 force;
};

struct GoldenSphereForce {
  std::int64_t id = 0;
  Vec3 force, torque;
};

struct GoldenFrame {
  std::string name;
  std::vector<GoldenContact> contacts;
  std::vector<GoldenSphereForce> forces;
  std::array<double, 9> stress{};
  std::array<double, 6> wallForce{};
  std::int64_t contactCount = 0, wallContactCount = 0;
  double elasticNormal = 0, elasticTangential = 0, kineticSpheres = 0, dashpot = 0, friction = 0;
};

struct GoldenFile {
  std::string comment;  ///< the case's own comment lines (how the packing was made), kept on rewrite
  GoldenConfig config;
  std::array<double, 6> walls{};
  std::vector<Vec3> positions, velocities;  ///< sample-id order
  std::vector<double> radii;
  std::vector<GoldenFrame> frames;
};

namespace golden_detail {

inline std::vector<std::string> fields(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string f; in >> f;) out.push_back(f);
  return out;
}

/// Reads the numbers of one record, naming the file's line on a bad field.
class Record {
 public:
  Record(std::vector<std::string> f, std::string where) : f_(std::move(f)), where_(std::move(where)) {}
  std::size_t size() const { return f_.size(); }
  const std::string& word(std::size_t k) const { return at(k); }
  double num(std::size_t k) const {
    const auto v = text::parseDouble(at(k));
    if (!v)
      throw std::runtime_error(where_ + ": field " + std::to_string(k) + " '" + at(k) + "' is not a number");
    return *v;
  }
  std::int64_t integer(std::size_t k) const {
    const auto v = text::parseInt64(at(k));
    if (!v)
      throw std::runtime_error(where_ + ": field " + std::to_string(k) + " '" + at(k) +
                               "' is not an integer");
    return *v;
  }
  void expectSize(std::size_t n) const {
    if (f_.size() != n)
      throw std::runtime_error(where_ + ": " + std::to_string(f_.size()) + " fields, expected " +
                               std::to_string(n));
  }

 private:
  const std::string& at(std::size_t k) const {
    if (k >= f_.size()) throw std::runtime_error(where_ + ": missing field " + std::to_string(k));
    return f_[k];
  }
  std::vector<std::string> f_;
  std::string where_;
};

}  // namespace golden_detail

inline GoldenFile readGolden(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  GoldenFile g;
  GoldenFrame* frame = nullptr;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.rfind("#", 0) == 0) {
      // "# " lines are the shared header (rewritten from kGoldenHeader); "## " lines are the case's own.
      if (line.rfind("## ", 0) == 0) g.comment += line + "\n";
      continue;
    }
    const golden_detail::Record r(golden_detail::fields(line), path + ":" + std::to_string(n));
    if (r.size() == 0) continue;
    const std::string& key = r.word(0);
    if (key == "config") {
      r.expectSize(19);
      GoldenConfig& c = g.config;
      double* slots[] = {&c.kn, &c.gn, &c.mu, &c.ktOverKn, &c.gtOverGn, &c.wallKn, &c.density, &c.dt};
      for (int k = 0; k < 8; ++k) *slots[k] = r.num(2 + 2 * k);
      c.steps = r.integer(18);
    } else if (key == "walls") {
      r.expectSize(7);
      for (int w = 0; w < 6; ++w) g.walls[w] = r.num(1 + w);
    } else if (key == "sphere") {
      r.expectSize(9);
      if (r.integer(1) != static_cast<std::int64_t>(g.positions.size()))
        throw std::runtime_error(path + ":" + std::to_string(n) + ": sphere ids must run 0, 1, 2, ...");
      g.positions.push_back({r.num(2), r.num(3), r.num(4)});
      g.radii.push_back(r.num(5));
      g.velocities.push_back({r.num(6), r.num(7), r.num(8)});
    } else if (key == "frame") {
      r.expectSize(2);
      g.frames.emplace_back();
      frame = &g.frames.back();
      frame->name = r.word(1);
    } else if (key == "end") {
      frame = nullptr;
    } else if (frame == nullptr) {
      throw std::runtime_error(path + ":" + std::to_string(n) + ": '" + key + "' outside a frame");
    } else if (key == "contact") {
      r.expectSize(10);
      frame->contacts.push_back({r.integer(1),
                                 r.integer(2),
                                 r.num(3),
                                 r.num(4),
                                 r.num(5),
                                 r.num(6),
                                 {r.num(7), r.num(8), r.num(9)}});
    } else if (key == "force") {
      r.expectSize(8);
      frame->forces.push_back({r.integer(1), {r.num(2), r.num(3), r.num(4)}, {r.num(5), r.num(6), r.num(7)}});
    } else if (key == "stress") {
      r.expectSize(10);
      for (int k = 0; k < 9; ++k) frame->stress[k] = r.num(1 + k);
    } else if (key == "wallforce") {
      r.expectSize(7);
      for (int w = 0; w < 6; ++w) frame->wallForce[w] = r.num(1 + w);
    } else if (key == "totals") {
      r.expectSize(8);
      frame->contactCount = r.integer(1);
      frame->wallContactCount = r.integer(2);
      frame->elasticNormal = r.num(3);
      frame->elasticTangential = r.num(4);
      frame->kineticSpheres = r.num(5);
      frame->dashpot = r.num(6);
      frame->friction = r.num(7);
    } else {
      throw std::runtime_error(path + ":" + std::to_string(n) + ": unknown record '" + key + "'");
    }
  }
  return g;
}

inline void writeGolden(const std::string& path, const GoldenFile& g) {
  using text::exact;
  std::ostringstream o;
  o << kGoldenHeader << g.comment << "\n";
  const GoldenConfig& c = g.config;
  o << "config kn " << exact(c.kn) << " gn " << exact(c.gn) << " mu " << exact(c.mu) << " ktOverKn "
    << exact(c.ktOverKn) << " gtOverGn " << exact(c.gtOverGn) << " wallKn " << exact(c.wallKn) << " density "
    << exact(c.density) << " dt " << exact(c.dt) << " steps " << c.steps << "\n";
  o << "walls";
  for (double w : g.walls) o << " " << exact(w);
  o << "\n";
  for (std::size_t i = 0; i < g.positions.size(); ++i) {
    const Vec3 &x = g.positions[i], &v = g.velocities[i];
    o << "sphere " << i << " " << exact(x.x) << " " << exact(x.y) << " " << exact(x.z) << " "
      << exact(g.radii[i]) << " " << exact(v.x) << " " << exact(v.y) << " " << exact(v.z) << "\n";
  }
  for (const GoldenFrame& f : g.frames) {
    o << "\nframe " << f.name << "\n";
    for (const GoldenContact& e : f.contacts)
      o << "contact " << e.a << " " << e.b << " " << exact(e.overlap) << " " << exact(e.fn) << " "
        << exact(e.ft) << " " << exact(e.energy) << " " << exact(e.force.x) << " " << exact(e.force.y) << " "
        << exact(e.force.z) << "\n";
    for (const GoldenSphereForce& s : f.forces)
      o << "force " << s.id << " " << exact(s.force.x) << " " << exact(s.force.y) << " " << exact(s.force.z)
        << " " << exact(s.torque.x) << " " << exact(s.torque.y) << " " << exact(s.torque.z) << "\n";
    o << "stress";
    for (double s : f.stress) o << " " << exact(s);
    o << "\nwallforce";
    for (double w : f.wallForce) o << " " << exact(w);
    o << "\ntotals " << f.contactCount << " " << f.wallContactCount << " " << exact(f.elasticNormal) << " "
      << exact(f.elasticTangential) << " " << exact(f.kineticSpheres) << " " << exact(f.dashpot) << " "
      << exact(f.friction) << "\nend\n";
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << o.str();
  if (!out.flush()) throw std::runtime_error("cannot write " + path);
}

}  // namespace elaston::test
