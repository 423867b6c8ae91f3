// peers_compare: the analysis side of the peer comparison (bench/peers/README.md).
//
//   peers_compare import-lammps --pairs PAIRS.dump --spheres SPHERES.dump --kn KN --out CONTACTS.csv
//       LAMMPS's final contacts -> the `elaston analyze` contact format (id1,id2,overlap,force,energy;
//       sphere ids from 0 in sample order, walls -1..-6 for x-, x+, y-, y+, z-, z+ as in the workbench).
//       PAIRS.dump: `dump local` of patom1 patom2 (compute property/local) and dist force (compute
//       pair/local, gran/hooke's own normal force, dashpot included). SPHERES.dump: `dump custom` of
//       id radius and, per wall fix (fix wall/gran/region ... contacts), the contact flag, the force on
//       the wall along the wall's axis and the sphere-wall separation along it.
//
//   peers_compare ks A.csv[,A2.csv,...] B.csv[,B2.csv,...] [--walls yes|no]
//       Two-sample Kolmogorov-Smirnov distance between the normal forces of two contact files (or two
//       pooled lists), raw and normalised (f = F / <F> of each file). Sphere-sphere contacts only, as
//       `elaston analyze` fits them, unless --walls yes. Prints one JSON line.
//
//   peers_compare fit CONTACTS.csv --out DIR
//       Fallback while `elaston analyze` is not built: unbinned maximum-likelihood Bose-Einstein and
//       Maxwell-Boltzmann fits of the sphere-sphere elaston energies with the stats library; writes
//       DIR/fits.csv with the columns of `elaston analyze` (model,beta,beta_err,mu,mu_err,loglik,aicc,ks).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "elaston/stats/ml_fit.h"

namespace fs = std::filesystem;

namespace {

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  int col(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return static_cast<int>(i);
    throw std::runtime_error("no column '" + name + "'");
  }
};

std::vector<std::string> splitWs(const std::string& s) {
  std::istringstream is(s);
  std::vector<std::string> out;
  for (std::string t; is >> t;) out.push_back(t);
  return out;
}

double toNumber(const std::string& s, const std::string& where) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') throw std::runtime_error(where + ": '" + s + "' is not a number");
  return v;
}

// The last snapshot of a LAMMPS text dump (custom or local): columns from "ITEM: ATOMS" / "ITEM: ENTRIES".
Table readDump(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  Table t;
  bool inRows = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("ITEM:", 0) == 0) {
      inRows = false;
      const bool atoms = line.rfind("ITEM: ATOMS", 0) == 0, entries = line.rfind("ITEM: ENTRIES", 0) == 0;
      if (atoms || entries) {
        auto w = splitWs(line);
        t.columns.assign(w.begin() + 2, w.end());
        t.rows.clear();
        inRows = true;
      }
      continue;
    }
    if (!inRows) continue;
    auto w = splitWs(line);
    if (w.empty()) continue;
    if (w.size() != t.columns.size())
      throw std::runtime_error(file.string() + ": a row has the wrong column count");
    std::vector<double> r;
    r.reserve(w.size());
    for (auto& x : w) r.push_back(toNumber(x, file.string()));
    t.rows.push_back(std::move(r));
  }
  if (t.columns.empty())
    throw std::runtime_error(file.string() + ": no ITEM: ATOMS or ITEM: ENTRIES section");
  return t;
}

// A contacts CSV with a header row; returns the named column, leaving out wall contacts (an id < 0) as
// `elaston analyze` does unless walls is set.
std::vector<double> readCsvColumn(const fs::path& file, const std::string& name, bool walls = false) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(file.string() + " is empty");
  std::vector<std::string> head;
  {
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) head.push_back(c);
  }
  const auto it = std::find(head.begin(), head.end(), name);
  if (it == head.end()) throw std::runtime_error(file.string() + " has no column '" + name + "'");
  const auto k = static_cast<std::size_t>(it - head.begin());
  std::vector<std::size_t> idCols;
  for (const char* id : {"id1", "id2"}) {
    const auto jt = std::find(head.begin(), head.end(), id);
    if (jt != head.end()) idCols.push_back(static_cast<std::size_t>(jt - head.begin()));
  }
  std::vector<double> out;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (cells.size() <= k) throw std::runtime_error(file.string() + ": short row");
    bool wall = false;
    for (auto c : idCols)
      if (c < cells.size() && toNumber(cells[c], file.string()) < 0) wall = true;
    if (wall && !walls) continue;
    out.push_back(toNumber(cells[k], file.string()));
  }
  return out;
}

std::map<std::string, std::string> options(int argc, char** argv, int from,
                                           std::vector<std::string>& positional) {
  std::map<std::string, std::string> kv;
  for (int i = from; i < argc; ++i) {
    std::string a = argv[i];
    if (a.rfind("--", 0) == 0) {
      if (i + 1 >= argc) throw std::runtime_error(a + " needs a value");
      kv[a.substr(2)] = argv[++i];
    } else {
      positional.push_back(a);
    }
  }
  return kv;
}

std::string need(const std::map<std::string, std::string>& kv, const std::string& k) {
  auto it = kv.find(k);
  if (it == kv.end()) throw std::runtime_error("--" + k + " is required");
  return it->second;
}

int importLammps(const std::map<std::string, std::string>& kv) {
  const double kn = toNumber(need(kv, "kn"), "--kn");
  const Table pairs = readDump(need(kv, "pairs"));
  const Table sph = readDump(need(kv, "spheres"));
  std::map<long, double> radius;
  const int cId = sph.col("id"), cR = sph.col("radius");
  for (const auto& r : sph.rows)
    radius[static_cast<long>(r[static_cast<std::size_t>(cId)])] = r[static_cast<std::size_t>(cR)];
  std::ofstream out(need(kv, "out"));
  if (!out) throw std::runtime_error("cannot write " + need(kv, "out"));
  out.precision(17);
  out << "id1,id2,overlap,force,energy\n";
  // Pair columns: the first two are the atom ids, then dist and force (see the LAMMPS templates).
  if (pairs.columns.size() != 4)
    throw std::runtime_error("the pair dump must have 4 columns: id1 id2 dist force");
  std::size_t np = 0, nw = 0;
  double pairSum = 0, pairAbsSum = 0;
  for (const auto& r : pairs.rows) {
    const long i = static_cast<long>(r[0]), j = static_cast<long>(r[1]);
    const auto ri = radius.find(i), rj = radius.find(j);
    if (ri == radius.end() || rj == radius.end())
      throw std::runtime_error("pair with an atom not in the sphere dump");
    const double overlap = ri->second + rj->second - r[2];
    if (overlap <= 0) continue;  // pair/local with cutoff radius lists touching pairs only; be safe
    out << i - 1 << "," << j - 1 << "," << overlap << "," << r[3] << "," << 0.5 * kn * overlap * overlap
        << "\n";
    pairSum += r[3];
    pairAbsSum += std::abs(r[3]);
    ++np;
  }
  // Wall columns f_fw_<wall>[k] of fix wall/gran/region's contacts array (k = 1 flag, 2-4 force, 5-7
  // the contact point on the wall; measured, the documentation of 29Sep2021 calls them the separation)
  // for the walls x-, x+, y-, y+, z-, z+. The overlap is R - |x_axis - contact point_axis|. The force is
  // the one on the sphere (see in.scene.lmp): the repulsive normal force is +f on a low wall, -f on a
  // high one.
  const int cx[3] = {sph.col("x"), sph.col("y"), sph.col("z")};
  double sumF = 0, sumAbsF = 0;
  for (int w = 0; w < 6; ++w) {
    static const char* names[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};
    const std::string f = std::string("f_fw_") + names[w] + "[";
    const int a = w / 2;
    const int cf = sph.col(f + "1]"), cfw = sph.col(f + std::to_string(2 + a) + "]"),
              cs = sph.col(f + std::to_string(5 + a) + "]");
    for (const auto& r : sph.rows) {
      if (r[static_cast<std::size_t>(cf)] < 0.5) continue;
      const double xa = r[static_cast<std::size_t>(cx[a])];
      const double overlap = r[static_cast<std::size_t>(cR)] - std::abs(xa - r[static_cast<std::size_t>(cs)]);
      const double fn = (w % 2 ? -1.0 : 1.0) * r[static_cast<std::size_t>(cfw)];
      out << static_cast<long>(r[static_cast<std::size_t>(cId)]) - 1 << "," << -1 - w << "," << overlap << ","
          << fn << "," << 0.5 * kn * overlap * overlap << "\n";
      sumF += fn;
      sumAbsF += std::abs(fn);
      ++nw;
    }
  }
  // The sum of magnitudes against the signed sum (the stopping rule's denominator in LAMMPS, see
  // in.scene.lmp): they differ only by the dashpot pulls of opening contacts.
  std::printf(
      "{\"pair_contacts\": %zu, \"wall_contacts\": %zu, \"pair_force_sum\": %.10g, \"pair_force_abs_sum\": "
      "%.10g, "
      "\"wall_force_sum\": %.10g, \"wall_force_abs_sum\": %.10g}\n",
      np, nw, pairSum, pairAbsSum, sumF, sumAbsF);
  return 0;
}

// sup |F_a - F_b| of two samples.
double ks2(std::vector<double> a, std::vector<double> b) {
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  std::size_t i = 0, j = 0;
  double d = 0;
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  while (i < a.size() && j < b.size()) {
    const double x = std::min(a[i], b[j]);
    while (i < a.size() && a[i] <= x) ++i;
    while (j < b.size() && b[j] <= x) ++j;
    d = std::max(d, std::abs(static_cast<double>(i) / na - static_cast<double>(j) / nb));
  }
  return d;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

// Forces of one side of a KS comparison: a file, or a comma-separated list of files pooled. The
// normalised forces f = F / <F> are normalised per file before pooling.
void poolForces(const std::string& list, bool walls, std::vector<double>& raw, std::vector<double>& norm) {
  std::stringstream ss(list);
  for (std::string file; std::getline(ss, file, ',');) {
    if (file.empty()) continue;
    const auto f = readCsvColumn(file, "force", walls);
    if (f.empty()) throw std::runtime_error("ks: " + file + " has no contact rows");
    const double m = mean(f);
    for (double x : f) {
      raw.push_back(x);
      norm.push_back(x / m);
    }
  }
}

int ks(const std::vector<std::string>& files, bool walls) {
  if (files.size() != 2)
    throw std::runtime_error("ks takes two contact files (or two comma-separated lists)");
  std::vector<double> a, b, na, nb;
  poolForces(files[0], walls, a, na);
  poolForces(files[1], walls, b, nb);
  const double ma = mean(a), mb = mean(b);
  // The classical two-sample 5% critical value 1.358 sqrt((n1 + n2) / (n1 n2)) assumes independent
  // values; contacts of one packing are correlated, so it is a lower bound on the real scatter.
  const double n1 = static_cast<double>(a.size()), n2 = static_cast<double>(b.size());
  std::printf(
      "{\"n1\": %zu, \"n2\": %zu, \"mean1\": %.10g, \"mean2\": %.10g, \"ks_raw\": %.6g, \"ks_norm\": %.6g, "
      "\"ks_iid_crit95\": %.6g}\n",
      a.size(), b.size(), ma, mb, ks2(a, b), ks2(na, nb), 1.358 * std::sqrt((n1 + n2) / (n1 * n2)));
  return 0;
}

std::string num(double x) {
  if (!std::isfinite(x)) return std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

int fit(const std::vector<std::string>& files, const std::map<std::string, std::string>& kv) {
  if (files.size() != 1) throw std::runtime_error("fit takes one contact file");
  const fs::path dir = need(kv, "out");
  fs::create_directories(dir);
  const auto e = readCsvColumn(files[0], "energy");  // sphere-sphere contacts, as elaston analyze
  namespace st = elaston::stats;
  const auto be = st::fitBoseEinsteinMl(e);
  const auto mb = st::fitMaxwellBoltzmannMl(e);
  std::ofstream out(dir / "fits.csv");
  out << "model,beta,beta_err,mu,mu_err,loglik,aicc,ks,source\n";
  out << "BoseEinstein," << num(be.beta) << "," << num(be.betaError) << "," << num(be.mu) << ","
      << num(be.muError) << "," << num(be.quality.logLikelihood) << "," << num(be.quality.aicc) << ","
      << num(be.quality.ks) << ",peers_compare-stats-fallback\n";
  out << "MaxwellBoltzmann," << num(mb.beta) << "," << num(mb.betaError) << ",nan,nan,"
      << num(mb.quality.logLikelihood) << "," << num(mb.quality.aicc) << "," << num(mb.quality.ks)
      << ",peers_compare-stats-fallback\n";
  if (!be.ok) std::fprintf(stderr, "BE fit: %s\n", be.message.c_str());
  return be.ok ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help") {
    std::fprintf(argc < 2 ? stderr : stdout,
                 "usage: peers_compare import-lammps --pairs F --spheres F --kn KN --out CSV\n"
                 "       peers_compare ks A.csv[,A2.csv..] B.csv[,B2.csv..] [--walls yes|no]\n"
                 "       peers_compare fit CONTACTS.csv --out DIR\n");
    return argc < 2 ? 2 : 0;
  }
  try {
    const std::string mode = argv[1];
    std::vector<std::string> pos;
    const auto kv = options(argc, argv, 2, pos);
    if (mode == "import-lammps") return importLammps(kv);
    if (mode == "ks") {
      const auto it = kv.find("walls");
      if (it != kv.end() && it->second != "yes" && it->second != "no")
        throw std::runtime_error("--walls takes yes or no, not '" + it->second + "'");
      return ks(pos, it != kv.end() && it->second == "yes");
    }
    if (mode == "fit") return fit(pos, kv);
    std::fprintf(stderr, "unknown mode '%s'\n", mode.c_str());
    return 2;
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "peers_compare: %s\n", ex.what());
    return 1;
  }
}
