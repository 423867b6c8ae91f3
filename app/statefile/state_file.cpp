// The HDF5 state file (layout: docs/state_h5.md). Every field of elaston::State is written and read
// back bit for bit: float64 as IEEE little-endian doubles (no conversion on x86-64), integers at their
// own width, enums as strings, booleans as h5py's enum (FALSE = 0, TRUE = 1).
//
// The configuration, the run clock, FIRE's variables and the ledger are written and read through one
// field list per struct (a visitor), so a field cannot be written and forgotten on reading.
#include "statefile/state_file.h"

#include <H5Cpp.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <mutex>
#include <optional>
#include <string>
#include <system_error>
#include <tuple>
#include <vector>

#ifndef ELASTON_VERSION
#error "ELASTON_VERSION must be defined by the build (app/statefile/CMakeLists.txt)"
#endif

namespace elaston::pipeline {

const char* stateFileProgramVersion() {
  return ELASTON_VERSION;
}

namespace {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "arrays of Vec3 are written as (N, 3) float64");
static_assert(std::numeric_limits<double>::is_iec559, "float64 must be IEEE 754");
static_assert(sizeof(int) == 4, "int fields are written as int32");

/// A problem with the file's content, in words; the entry points prefix the path.
struct FileProblem : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// ---------------------------------------------------------------------------------------------------
// HDF5 session: one lock for all our HDF5 calls (the serial library is not thread-safe), and HDF5's
// automatic error printing off while we work (errors become exceptions with our own messages). The
// handler installed before is put back afterwards, since other code in the process shares the library.

std::mutex& hdf5Mutex() {
  static std::mutex m;
  return m;
}

class Hdf5Session {
 public:
  Hdf5Session() : lock_(hdf5Mutex()) {
    H5::Exception::getAutoPrint(func_, &data_);
    H5::Exception::dontPrint();
  }
  ~Hdf5Session() {
    try {
      H5::Exception::setAutoPrint(func_, data_);
    } catch (...) {  // cannot fail for a handler that was installed; nothing to do if it does
    }
  }
  Hdf5Session(const Hdf5Session&) = delete;
  Hdf5Session& operator=(const Hdf5Session&) = delete;

 private:
  std::lock_guard<std::mutex> lock_;
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

herr_t collectError(unsigned /*n*/, const H5E_error2_t* e, void* out) {
  auto& v = *static_cast<std::vector<std::string>*>(out);
  if (e != nullptr && e->desc != nullptr && e->desc[0] != '\0') v.emplace_back(e->desc);
  return 0;
}

/// What HDF5 said: the innermost message of its error stack (where the problem was found, e.g.
/// "truncated file: eof = ..."), then the outermost, else the C++ wrapper's message.
std::string hdf5Detail(const H5::Exception& ex) {
  std::vector<std::string> msgs;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collectError, &msgs);
  H5Eclear2(H5E_DEFAULT);
  std::string out;
  if (!msgs.empty()) {
    out = msgs.front();
    if (msgs.size() > 1 && msgs.back() != msgs.front()) out += " (" + msgs.back() + ")";
  }
  const std::string wrapper = ex.getDetailMsg();
  if (out.empty()) return wrapper.empty() ? std::string("unknown HDF5 error") : wrapper;
  return out;
}

// ---------------------------------------------------------------------------------------------------
// Types. Files always use little-endian IEEE float64 and fixed-width integers; memory uses the native
// types (the same bytes on x86-64, so no conversion touches a double).

template <class T>
struct Hdf;
template <>
struct Hdf<double> {
  static const H5::PredType& file() { return H5::PredType::IEEE_F64LE; }
  static const H5::PredType& mem() { return H5::PredType::NATIVE_DOUBLE; }
  static constexpr H5T_class_t cls = H5T_FLOAT;
  static constexpr bool isSigned = true;
  static constexpr const char* name = "float64";
};
template <>
struct Hdf<std::int32_t> {
  static const H5::PredType& file() { return H5::PredType::STD_I32LE; }
  static const H5::PredType& mem() { return H5::PredType::NATIVE_INT32; }
  static constexpr H5T_class_t cls = H5T_INTEGER;
  static constexpr bool isSigned = true;
  static constexpr const char* name = "int32";
};
template <>
struct Hdf<std::int64_t> {
  static const H5::PredType& file() { return H5::PredType::STD_I64LE; }
  static const H5::PredType& mem() { return H5::PredType::NATIVE_INT64; }
  static constexpr H5T_class_t cls = H5T_INTEGER;
  static constexpr bool isSigned = true;
  static constexpr const char* name = "int64";
};
template <>
struct Hdf<std::uint64_t> {
  static const H5::PredType& file() { return H5::PredType::STD_U64LE; }
  static const H5::PredType& mem() { return H5::PredType::NATIVE_UINT64; }
  static constexpr H5T_class_t cls = H5T_INTEGER;
  static constexpr bool isSigned = false;
  static constexpr const char* name = "uint64";
};

template <>
struct Hdf<std::uint8_t> {  // the VTK cell types of the network file
  static const H5::PredType& file() { return H5::PredType::STD_U8LE; }
  static const H5::PredType& mem() { return H5::PredType::NATIVE_UINT8; }
  static constexpr H5T_class_t cls = H5T_INTEGER;
  static constexpr bool isSigned = false;
};

/// Variable-length UTF-8 string: h5py reads such an attribute as a Python str.
H5::StrType utf8Type() {
  H5::StrType t(H5::PredType::C_S1, H5T_VARIABLE);
  t.setCset(H5T_CSET_UTF8);
  return t;
}

/// h5py's boolean: an enum on int8 with FALSE = 0 and TRUE = 1 (h5py reads it as numpy.bool_).
H5::EnumType boolType() {
  H5::EnumType t{H5::IntType(H5::PredType::STD_I8LE)};
  std::int8_t no = 0, yes = 1;
  t.insert("FALSE", &no);
  t.insert("TRUE", &yes);
  return t;
}

std::string describeType(const H5::DataType& t) {
  const std::size_t bits = t.getSize() * 8;
  switch (t.getClass()) {
    case H5T_FLOAT:
      return "float" + std::to_string(bits);
    case H5T_INTEGER:
      return std::string(H5Tget_sign(t.getId()) == H5T_SGN_NONE ? "uint" : "int") + std::to_string(bits);
    case H5T_STRING:
      return "string";
    case H5T_ENUM:
      return "enum";
    case H5T_COMPOUND:
      return "compound";
    default:
      return "another type";
  }
}

template <class T>
void requireType(const H5::DataType& t, const std::string& where) {
  const bool ok =
      t.getClass() == Hdf<T>::cls && t.getSize() == sizeof(T) &&
      (Hdf<T>::cls != H5T_INTEGER || (H5Tget_sign(t.getId()) != H5T_SGN_NONE) == Hdf<T>::isSigned);
  if (!ok) throw FileProblem(where + " has type " + describeType(t) + "; expected " + Hdf<T>::name);
}

std::string shapeText(const std::vector<hsize_t>& dims) {
  if (dims.empty()) return "() (scalar)";
  std::string s = "(";
  for (std::size_t k = 0; k < dims.size(); ++k) s += (k ? ", " : "") + std::to_string(dims[k]);
  return s + (dims.size() == 1 ? ",)" : ")");
}

std::vector<hsize_t> extent(const H5::DataSpace& space) {
  if (space.getSimpleExtentType() == H5S_SCALAR) return {};
  if (space.getSimpleExtentType() != H5S_SIMPLE) return {0};
  std::vector<hsize_t> dims(static_cast<std::size_t>(space.getSimpleExtentNdims()));
  if (!dims.empty()) space.getSimpleExtentDims(dims.data());
  return dims;
}

// ---------------------------------------------------------------------------------------------------
// Writing.

template <class T>
void putScalar(H5::H5Object& o, const char* name, T v) {
  H5::Attribute a = o.createAttribute(name, Hdf<T>::file(), H5::DataSpace(H5S_SCALAR));
  a.write(Hdf<T>::mem(), &v);
}

template <class T>
void putAttrArray(H5::H5Object& o, const char* name, const T* v, hsize_t n) {
  const hsize_t dims[1] = {n};
  H5::Attribute a = o.createAttribute(name, Hdf<T>::file(), H5::DataSpace(1, dims));
  a.write(Hdf<T>::mem(), v);
}

void putString(H5::H5Object& o, const char* name, const std::string& v) {
  const H5::StrType t = utf8Type();
  H5::Attribute a = o.createAttribute(name, t, H5::DataSpace(H5S_SCALAR));
  a.write(t, v);
}

void putBool(H5::H5Object& o, const char* name, bool v) {
  const H5::EnumType t = boolType();
  H5::Attribute a = o.createAttribute(name, t, H5::DataSpace(H5S_SCALAR));
  const std::int8_t b = v ? 1 : 0;
  a.write(t, &b);
}

/// A dataset of rows x cols (cols = 0: one dimension). Empty datasets are created with no write.
template <class T>
void putData(H5::Group& g, const char* name, const T* data, hsize_t rows, hsize_t cols = 0) {
  const hsize_t dims[2] = {rows, cols};
  H5::DataSet d = g.createDataSet(name, Hdf<T>::file(), H5::DataSpace(cols ? 2 : 1, dims));
  if (rows > 0) d.write(data, Hdf<T>::mem());
}

template <class T>
void putVector(H5::Group& g, const char* name, const std::vector<T>& v) {
  putData(g, name, v.data(), v.size());
}

void putVec3(H5::Group& g, const char* name, const std::vector<Vec3>& v) {
  putData(g, name, v.empty() ? nullptr : &v[0].x, v.size(), 3);
}

const char* wallModeName(WallMode m) {
  switch (m) {
    case WallMode::StressControlled:
      return "stress_controlled";
    case WallMode::Fixed:
      return "fixed";
    case WallMode::None:
      return "none";
  }
  return "?";
}

constexpr std::array<WallMode, 3> kWallModes = {WallMode::StressControlled, WallMode::Fixed, WallMode::None};

/// Every relaxation method the engine names (relaxationName gives "?" past the last), so that a method
/// added to the engine is read without a change here.
std::vector<Relaxation> relaxationMethods() {
  std::vector<Relaxation> all;
  for (int k = 0; k < 256; ++k) {
    const auto r = static_cast<Relaxation>(k);
    if (std::strcmp(relaxationName(r), "?") == 0) break;
    all.push_back(r);
  }
  return all;
}

/// Writes each visited field as an attribute of one group.
struct AttrWriter {
  H5::H5Object& o;
  void operator()(const char* n, double v) { putScalar(o, n, v); }
  void operator()(const char* n, int v) { putScalar<std::int32_t>(o, n, v); }
  void operator()(const char* n, std::int64_t v) { putScalar(o, n, v); }
  void operator()(const char* n, std::uint64_t v) { putScalar(o, n, v); }
  void operator()(const char* n, bool v) { putBool(o, n, v); }
  void operator()(const char* n, const std::array<double, 3>& v) { putAttrArray(o, n, v.data(), 3); }
  void operator()(const char* n, const Vec3& v) { putAttrArray(o, n, &v.x, 3); }
  void operator()(const char* n, WallMode v) { putString(o, n, wallModeName(v)); }
  void operator()(const char* n, Relaxation v) { putString(o, n, relaxationName(v)); }
};

// ---------------------------------------------------------------------------------------------------
// The field lists: one per struct, shared by the writer and the reader. /config uses the engine's own
// field names (params.h); the other groups use snake_case names (docs/state_h5.md).

template <class M, class V>
void materialFields(M& m, V& v) {
  v("kn", m.kn);
  v("gn", m.gn);
  v("restitution", m.restitution);
  v("density", m.density);
  v("mu", m.mu);
  v("ktOverKn", m.ktOverKn);
  v("gtOverGn", m.gtOverGn);
  v("wallKn", m.wallKn);
}

template <class W, class V>
void wallControlFields(W& w, V& v) {
  v("mode", w.mode);
  v("stress", w.stress);
  v("rampTime", w.rampTime);
  v("massFactor", w.massFactor);
  v("damping", w.damping);
  v("dampingRatio", w.dampingRatio);
}

template <class R, class V>
void relaxationFields(R& r, V& v) {
  v("method", r.method);
  v("viscousZeta", r.viscousZeta);
  v("localLambda", r.localLambda);
  v("fireNMin", r.fireNMin);
  v("fireFInc", r.fireFInc);
  v("fireFDec", r.fireFDec);
  v("fireAlpha0", r.fireAlpha0);
  v("fireFAlpha", r.fireFAlpha);
  v("fireDtMaxFactor", r.fireDtMaxFactor);
  v("fire2Delay", r.fire2Delay);
  v("fire2Alpha0", r.fire2Alpha0);
  v("fire2DtMaxFactor", r.fire2DtMaxFactor);
  v("fire2DtMinFactor", r.fire2DtMinFactor);
  v("preloadLevel", r.preloadLevel);
  v("preloadStages", r.preloadStages);
  v("preloadTolerance", r.preloadTolerance);
}

template <class T, class V>
void toleranceFields(T& t, V& v) {
  v("unbalancedForce", t.unbalancedForce);
  v("kineticRatio", t.kineticRatio);
  v("wallStress", t.wallStress);
  v("checkInterval", t.checkInterval);
  v("maxSteps", t.maxSteps);
}

template <class I, class V>
void integrationFields(I& i, V& v) {
  v("dtFactor", i.dtFactor);
  v("dt", i.dt);
  v("skin", i.skin);
  v("lanes", i.lanes);
  v("sortSpheres", i.sortSpheres);
  v("gravity", i.gravity);
  v("exactEnergyBooks", i.exactEnergyBooks);
  v("checkpointInterval", i.checkpointInterval);
}

/// /run: the clock and the scalars of State.
template <class S, class V>
void runFields(S& s, V& v) {
  v("dt0", s.dt0);
  v("dt", s.dt);
  v("time", s.time);
  v("step", s.step);
  v("sample_seed", s.sampleSeed);
  v("preload_done", s.preloadDone);
  v("initial_box_lo", s.initialBox.lo);
  v("initial_box_hi", s.initialBox.hi);
}

template <class F, class V>
void fireFields(F& f, V& v) {
  v("alpha", f.alpha);
  v("positive_steps", f.positiveSteps);
  v("resets", f.resets);
}

template <class L, class V>
void ledgerFields(L& e, V& v) {
  v("kinetic_spheres", e.kineticSpheres);
  v("kinetic_walls", e.kineticWalls);
  v("elastic_normal", e.elasticNormal);
  v("elastic_tangential", e.elasticTangential);
  v("wall_work", e.wallWork);
  v("gravity_work", e.gravityWork);
  v("injected", e.injected);
  v("dashpot", e.dashpot);
  v("friction", e.friction);
  v("wall_damping", e.wallDamping);
  v("viscous", e.viscous);
  v("local", e.local);
  v("fire", e.fire);
}

template <class M, class V>
void metaFields(M& m, V& v) {
  v("program_version", m.programVersion);
  v("experiment_json", m.experimentJson);
  v("sample_id", m.sampleId);
  v("pressure", m.pressure);
  v("seed", m.seed);
  v("status", m.status);
}

constexpr std::array<const char*, 6> kWallListNames = {"wall_xlo", "wall_xhi", "wall_ylo",
                                                       "wall_yhi", "wall_zlo", "wall_zhi"};

// ---------------------------------------------------------------------------------------------------
// Consistency: what the engine indexes without checking. A state that fails here would read out of
// bounds, so it is neither written nor loaded.

std::optional<std::string> inconsistency(const State& s) {
  const std::size_t N = s.id.size();
  if (N == 0) return "no sphere (spheres/id is empty)";
  if (N > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    return "too many spheres for int32 indices";
  auto sized = [&](const char* what, std::size_t n, std::size_t want) -> std::optional<std::string> {
    if (n != want)
      return std::string(what) + " has " + std::to_string(n) + " rows; expected " + std::to_string(want);
    return std::nullopt;
  };
  const bool fric = s.config.material.mu > 0;
  const std::size_t P = s.list.pi.size();
  const std::pair<const char*, std::pair<std::size_t, std::size_t>> exact[] = {
      {"spheres/radius", {s.radius.size(), N}},
      {"spheres/inv_mass", {s.invMass.size(), N}},
      {"spheres/position", {s.x.size(), N}},
      {"spheres/velocity", {s.v.size(), N}},
      {"spheres/force", {s.f.size(), N}},
      {"neighbors/pj", {s.list.pj.size(), P}},
      {"neighbors/start", {s.list.start.size(), N + 1}},
      {"neighbors/x_ref", {s.list.xRef.size(), N}},
  };
  for (const auto& [what, nw] : exact)
    if (auto e = sized(what, nw.first, nw.second)) return e;
  // Present (N rows, history one per pair) or absent; the friction arrays must be there when mu > 0.
  auto optionalRows = [&](const char* what, std::size_t n, std::size_t want,
                          bool required) -> std::optional<std::string> {
    if (n == 0 && !required) return std::nullopt;
    if (auto e = sized(what, n, want)) return *e + (required ? " (required when mu > 0)" : "");
    return std::nullopt;
  };
  const std::tuple<const char*, std::size_t, std::size_t, bool> optional[] = {
      {"spheres/dash_force", s.fd.size(), N, false},
      {"spheres/tangential_force", s.ft.size(), N, fric},
      {"spheres/inv_inertia", s.invInertia.size(), N, fric},
      {"spheres/angular_velocity", s.omega.size(), N, fric},
      {"spheres/torque", s.torque.size(), N, fric},
      {"neighbors/history", s.history.size(), P, fric},
  };
  for (const auto& [what, n, want, required] : optional)
    if (auto e = optionalRows(what, n, want, required)) return e;
  // Sample ids: a permutation of 0 .. N-1.
  std::vector<char> seen(N, 0);
  for (std::size_t k = 0; k < N; ++k) {
    const std::int64_t i = s.id[k];
    if (i < 0 || static_cast<std::size_t>(i) >= N || seen[static_cast<std::size_t>(i)])
      return "spheres/id is not a permutation of 0.." + std::to_string(N - 1) + " (row " + std::to_string(k) +
             " holds " + std::to_string(i) + ")";
    seen[static_cast<std::size_t>(i)] = 1;
  }
  // The half list in CSR form: pairs of sphere i are [start[i], start[i+1]), each (i, j) with i < j < N.
  const auto& L = s.list;
  if (L.start[0] != 0 || static_cast<std::size_t>(L.start[N]) != P)
    return "neighbors/start must begin at 0 and end at the pair count " + std::to_string(P);
  for (std::size_t i = 0; i < N; ++i) {
    if (L.start[i + 1] < L.start[i]) return "neighbors/start decreases at row " + std::to_string(i + 1);
    for (auto k = static_cast<std::size_t>(L.start[i]); k < static_cast<std::size_t>(L.start[i + 1]); ++k)
      if (static_cast<std::size_t>(L.pi[k]) != i || L.pj[k] <= L.pi[k] ||
          static_cast<std::size_t>(L.pj[k]) >= N)
        return "neighbors/pi, pj: pair " + std::to_string(k) + " = (" + std::to_string(L.pi[k]) + ", " +
               std::to_string(L.pj[k]) + ") does not fit neighbors/start (sphere " + std::to_string(i) +
               " of " + std::to_string(N) + ")";
  }
  for (int w = 0; w < 6; ++w)
    for (const std::int32_t i : L.wall[w])
      if (i < 0 || static_cast<std::size_t>(i) >= N)
        return std::string("neighbors/") + kWallListNames[w] + " holds sphere " + std::to_string(i) + " of " +
               std::to_string(N);
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------------
// Reading.

/// A group being read, with its path for messages.
class Node {
 public:
  Node(H5::Group g, std::string path) : g_(std::move(g)), path_(std::move(path)) {}

  std::string sub(const std::string& name) const { return path_ == "/" ? "/" + name : path_ + "/" + name; }
  bool has(const char* name) const { return g_.nameExists(name); }

  Node child(const char* name) const {
    if (!has(name)) throw FileProblem("missing group " + sub(name));
    if (g_.childObjType(name) != H5O_TYPE_GROUP) throw FileProblem(sub(name) + " is not a group");
    return Node(g_.openGroup(name), sub(name));
  }

  // Attributes.
  H5::Attribute attribute(const char* name) const {
    if (!g_.attrExists(name)) throw FileProblem("missing attribute " + attrWhere(name));
    return g_.openAttribute(name);
  }
  std::string attrWhere(const char* name) const {
    std::string s = "'";  // built by appends: GCC 12 warns falsely (-Wrestrict) on "'" + std::string
    s.append(name).append("' of ").append(path_);
    return s;
  }

  template <class T>
  T scalar(const char* name) const {
    const H5::Attribute a = attribute(name);
    requireScalar(a, name);
    requireType<T>(a.getDataType(), "attribute " + attrWhere(name));
    T v{};
    a.read(Hdf<T>::mem(), &v);
    return v;
  }

  template <class T, std::size_t M>
  void array(const char* name, T* out) const {
    const H5::Attribute a = attribute(name);
    const auto dims = extent(a.getSpace());
    if (dims.size() != 1 || dims[0] != M)
      throw FileProblem("attribute " + attrWhere(name) + " has shape " + shapeText(dims) + "; expected " +
                        shapeText({M}));
    requireType<T>(a.getDataType(), "attribute " + attrWhere(name));
    a.read(Hdf<T>::mem(), out);
  }

  std::string string(const char* name) const {
    const H5::Attribute a = attribute(name);
    requireScalar(a, name);
    if (a.getTypeClass() != H5T_STRING)
      throw FileProblem("attribute " + attrWhere(name) + " has type " + describeType(a.getDataType()) +
                        "; expected string");
    std::string s;
    a.read(a.getStrType(), s);
    return s;
  }

  bool boolean(const char* name) const {
    const H5::Attribute a = attribute(name);
    requireScalar(a, name);
    std::int8_t b = -1;
    const H5::DataType t = a.getDataType();
    if (t.getClass() == H5T_ENUM && t.getSize() == 1)
      a.read(boolType(), &b);  // converted by member name: FALSE, TRUE
    else if (t.getClass() == H5T_INTEGER)
      a.read(H5::PredType::NATIVE_INT8, &b);
    else
      throw FileProblem("attribute " + attrWhere(name) + " has type " + describeType(t) + "; expected bool");
    if (b != 0 && b != 1) throw FileProblem("attribute " + attrWhere(name) + " is not a boolean (0 or 1)");
    return b == 1;
  }

  // Datasets: `rows` rows (any number when rows < 0), cols = 0 for one dimension, else (rows, cols).
  bool hasData(const char* name) const {
    if (!has(name)) return false;
    if (g_.childObjType(name) != H5O_TYPE_DATASET) throw FileProblem(sub(name) + " is not a dataset");
    return true;
  }

  template <class T>
  std::vector<T> data(const char* name, std::int64_t rows, hsize_t cols = 0) const {
    if (!hasData(name)) throw FileProblem("missing dataset " + sub(name));
    const H5::DataSet d = g_.openDataSet(name);
    const auto dims = extent(d.getSpace());
    const bool shapeOk = dims.size() == (cols ? 2u : 1u) && (!cols || dims[1] == cols) &&
                         (rows < 0 || dims[0] == static_cast<hsize_t>(rows));
    if (!shapeOk) {
      const std::string r = rows < 0 ? "n" : std::to_string(rows);
      throw FileProblem("dataset " + sub(name) + " has shape " + shapeText(dims) + "; expected (" + r +
                        (cols ? ", " + std::to_string(cols) + ")" : ",)"));
    }
    requireType<T>(d.getDataType(), "dataset " + sub(name));
    std::vector<T> v(static_cast<std::size_t>(dims[0] * (cols ? cols : 1)));
    if (!v.empty()) d.read(v.data(), Hdf<T>::mem());
    return v;
  }

  std::vector<Vec3> vec3(const char* name, std::int64_t rows) const {
    const std::vector<double> flat = data<double>(name, rows, 3);
    std::vector<Vec3> v(flat.size() / 3);
    if (!v.empty()) std::memcpy(static_cast<void*>(v.data()), flat.data(), flat.size() * sizeof(double));
    return v;
  }

  template <class T, std::size_t M>
  std::array<T, M> fixed(const char* name) const {
    const std::vector<T> v = data<T>(name, static_cast<std::int64_t>(M));
    std::array<T, M> a{};
    std::copy(v.begin(), v.end(), a.begin());
    return a;
  }

 private:
  void requireScalar(const H5::Attribute& a, const char* name) const {
    const auto dims = extent(a.getSpace());
    if (!(dims.empty() || (dims.size() == 1 && dims[0] == 1)))
      throw FileProblem("attribute " + attrWhere(name) + " has shape " + shapeText(dims) +
                        "; expected a scalar");
  }

  H5::Group g_;
  std::string path_;
};

template <class E, class List>
E parseEnum(const std::string& s, const List& all, const char* (*nameOf)(E), const std::string& where) {
  std::string accepted;
  for (const E e : all) {
    if (s == nameOf(e)) return e;
    accepted += std::string(accepted.empty() ? "" : ", ") + nameOf(e);
  }
  throw FileProblem(where + " = '" + s + "' is not one of: " + accepted);
}

/// Reads each visited field from the attributes of one group.
struct AttrReader {
  const Node& n;
  void operator()(const char* k, double& v) { v = n.scalar<double>(k); }
  void operator()(const char* k, int& v) { v = n.scalar<std::int32_t>(k); }
  void operator()(const char* k, std::int64_t& v) { v = n.scalar<std::int64_t>(k); }
  void operator()(const char* k, std::uint64_t& v) { v = n.scalar<std::uint64_t>(k); }
  void operator()(const char* k, bool& v) { v = n.boolean(k); }
  void operator()(const char* k, std::string& v) { v = n.string(k); }
  void operator()(const char* k, std::array<double, 3>& v) { n.array<double, 3>(k, v.data()); }
  void operator()(const char* k, Vec3& v) { n.array<double, 3>(k, &v.x); }
  void operator()(const char* k, WallMode& v) {
    v = parseEnum(n.string(k), kWallModes, wallModeName, "attribute " + n.attrWhere(k));
  }
  void operator()(const char* k, Relaxation& v) {
    v = parseEnum(n.string(k), relaxationMethods(), relaxationName, "attribute " + n.attrWhere(k));
  }
};

/// AttrWriter plus strings (for /meta).
struct MetaWriter : AttrWriter {
  using AttrWriter::operator();
  void operator()(const char* n, const std::string& v) { putString(o, n, v); }
};

void writeAll(H5::H5File& f, const State& s, const StateFileMeta& meta) {
  putString(f, "format", kStateFormatName);
  putScalar<std::int32_t>(f, "format_version", kStateFormatVersion);
  putString(f, "program_version", ELASTON_VERSION);

  {
    H5::Group g = f.createGroup("run");
    AttrWriter w{g};
    runFields(s, w);
  }
  {
    H5::Group c = f.createGroup("config");
    H5::Group m = c.createGroup("material"), wl = c.createGroup("walls"), r = c.createGroup("relaxation"),
              t = c.createGroup("tolerances"), i = c.createGroup("integration");
    AttrWriter wm{m}, ww{wl}, wr{r}, wt{t}, wi{i};
    materialFields(s.config.material, wm);
    wallControlFields(s.config.walls, ww);
    relaxationFields(s.config.relaxation, wr);
    toleranceFields(s.config.tolerances, wt);
    integrationFields(s.config.integration, wi);
  }
  {
    H5::Group g = f.createGroup("spheres");
    putVector(g, "id", s.id);
    putVector(g, "radius", s.radius);
    putVector(g, "inv_mass", s.invMass);
    putVec3(g, "position", s.x);
    putVec3(g, "velocity", s.v);
    putVec3(g, "force", s.f);
    if (!s.fd.empty()) putVec3(g, "dash_force", s.fd);
    if (!s.ft.empty()) putVec3(g, "tangential_force", s.ft);
    if (!s.invInertia.empty()) putVector(g, "inv_inertia", s.invInertia);
    if (!s.omega.empty()) putVec3(g, "angular_velocity", s.omega);
    if (!s.torque.empty()) putVec3(g, "torque", s.torque);
  }
  {
    H5::Group g = f.createGroup("walls");
    const WallState& w = s.walls;
    putData(g, "position", w.position.data(), 6);
    putData(g, "velocity", w.velocity.data(), 6);
    putData(g, "force", w.force.data(), 6);
    putData(g, "dash_force", w.dashForce.data(), 6);
    putData(g, "mass", w.mass.data(), 6);
    putData(g, "load_prev", s.wallLoadPrev.data(), 6);
    putData(g, "ramp_from", w.rampFrom.data(), 3);
    putScalar(g, "ramp_start", w.rampStart);
  }
  {
    H5::Group g = f.createGroup("neighbors");
    const NeighborList& L = s.list;
    putVector(g, "pi", L.pi);
    putVector(g, "pj", L.pj);
    putVector(g, "start", L.start);
    for (int w = 0; w < 6; ++w) putVector(g, kWallListNames[w], L.wall[w]);
    putVec3(g, "x_ref", L.xRef);
    putData(g, "wall_ref", L.wallRef.data(), 6);
    putScalar(g, "builds", L.builds);
    if (!s.history.empty()) putVec3(g, "history", s.history);
  }
  {
    H5::Group g = f.createGroup("fire");
    AttrWriter w{g};
    fireFields(s.fire, w);
  }
  {
    H5::Group g = f.createGroup("ledger");
    AttrWriter w{g};
    ledgerFields(s.ledger, w);
  }
  {
    H5::Group g = f.createGroup("meta");
    StateFileMeta m = meta;
    if (m.programVersion.empty()) m.programVersion = ELASTON_VERSION;
    MetaWriter w{{g}};
    metaFields(m, w);
  }
}

LoadedState readAll(H5::H5File& f) {
  const Node root(f.openGroup("/"), "/");
  // Ours, and a version we read?
  if (!f.attrExists("format"))
    throw FileProblem(
        std::string("not an Elaston state file: the root group has no 'format' attribute (expected '") +
        kStateFormatName + "')");
  std::string format;
  try {
    format = root.string("format");
  } catch (const FileProblem& e) {
    throw FileProblem(std::string("not an Elaston state file: ") + e.what());
  }
  if (format != kStateFormatName)
    throw FileProblem("not an Elaston state file: format = '" + format + "', expected '" + kStateFormatName +
                      "'");
  const std::int32_t version = root.scalar<std::int32_t>("format_version");
  if (version > kStateFormatVersion)
    throw FileProblem("format_version " + std::to_string(version) + " is newer than this program reads (" +
                      std::to_string(kStateFormatVersion) + "); it was written by Elaston " +
                      (f.attrExists("program_version") ? root.string("program_version") : std::string("?")) +
                      ", this is " + ELASTON_VERSION);
  if (version < 1) throw FileProblem("format_version " + std::to_string(version) + " is not a valid version");

  LoadedState out;
  State& s = out.state;
  {
    const Node g = root.child("run");
    AttrReader r{g};
    runFields(s, r);
  }
  {
    const Node c = root.child("config");
    const Node m = c.child("material"), wl = c.child("walls"), rl = c.child("relaxation"),
               t = c.child("tolerances"), i = c.child("integration");
    AttrReader rm{m}, rw{wl}, rr{rl}, rt{t}, ri{i};
    materialFields(s.config.material, rm);
    wallControlFields(s.config.walls, rw);
    relaxationFields(s.config.relaxation, rr);
    toleranceFields(s.config.tolerances, rt);
    integrationFields(s.config.integration, ri);
  }
  const bool fric = s.config.material.mu > 0;
  std::int64_t N = 0;
  {
    const Node g = root.child("spheres");
    s.id = g.data<std::int64_t>("id", -1);
    N = static_cast<std::int64_t>(s.id.size());
    if (N == 0) throw FileProblem("dataset /spheres/id is empty: a state has at least one sphere");
    s.radius = g.data<double>("radius", N);
    s.invMass = g.data<double>("inv_mass", N);
    s.x = g.vec3("position", N);
    s.v = g.vec3("velocity", N);
    s.f = g.vec3("force", N);
    // Present only when the engine keeps them; the friction arrays must be there when mu > 0.
    if (g.hasData("dash_force")) s.fd = g.vec3("dash_force", N);
    if (fric || g.hasData("tangential_force")) s.ft = g.vec3("tangential_force", N);
    if (fric || g.hasData("inv_inertia")) s.invInertia = g.data<double>("inv_inertia", N);
    if (fric || g.hasData("angular_velocity")) s.omega = g.vec3("angular_velocity", N);
    if (fric || g.hasData("torque")) s.torque = g.vec3("torque", N);
  }
  {
    const Node g = root.child("walls");
    WallState& w = s.walls;
    w.position = g.fixed<double, 6>("position");
    w.velocity = g.fixed<double, 6>("velocity");
    w.force = g.fixed<double, 6>("force");
    w.dashForce = g.fixed<double, 6>("dash_force");
    w.mass = g.fixed<double, 6>("mass");
    s.wallLoadPrev = g.fixed<double, 6>("load_prev");
    w.rampFrom = g.fixed<double, 3>("ramp_from");
    w.rampStart = g.scalar<double>("ramp_start");
  }
  {
    const Node g = root.child("neighbors");
    NeighborList& L = s.list;
    L.pi = g.data<std::int32_t>("pi", -1);
    const auto P = static_cast<std::int64_t>(L.pi.size());
    L.pj = g.data<std::int32_t>("pj", P);
    L.start = g.data<std::int32_t>("start", N + 1);
    for (int w = 0; w < 6; ++w) L.wall[w] = g.data<std::int32_t>(kWallListNames[w], -1);
    L.xRef = g.vec3("x_ref", N);
    L.wallRef = g.fixed<double, 6>("wall_ref");
    L.builds = g.scalar<std::int64_t>("builds");
    // The tangential springs exist whenever mu > 0, even for an empty list (then the file has none).
    if (g.hasData("history") || (fric && P > 0)) s.history = g.vec3("history", P);
  }
  {
    const Node g = root.child("fire");
    AttrReader r{g};
    fireFields(s.fire, r);
  }
  {
    const Node g = root.child("ledger");
    AttrReader r{g};
    ledgerFields(s.ledger, r);
  }
  {
    const Node g = root.child("meta");
    AttrReader r{g};
    metaFields(out.meta, r);
  }
  return out;
}

/// Validates what the engine needs: consistent arrays, then the parameters (InvalidParameter's text).
void checkLoadable(const State& s) {
  if (auto e = inconsistency(s)) throw FileProblem("inconsistent state: " + *e);
  try {
    s.config.validate();
  } catch (const InvalidParameter& e) {
    throw FileProblem(std::string("invalid parameter: ") + e.what());
  }
}

void syncPath(const std::string& p, int flags) {
  const int fd = ::open(p.c_str(), flags | O_CLOEXEC);
  if (fd < 0) throw std::system_error(errno, std::generic_category(), "open " + p);
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  // Directories on some file systems refuse fsync (EINVAL): nothing to flush there.
  if (rc != 0 && err != EINVAL) throw std::system_error(err, std::generic_category(), "fsync " + p);
}

}  // namespace

namespace {

/// Writes an HDF5 file atomically: `body` fills `path + ".tmp"`, which is then closed, flushed to disk
/// and renamed onto `path`. On any failure the temporary file is removed, a file at `path` is left as it
/// was, and PipelineError says `prefix` + the cause.
void writeHdf5Atomically(const std::string& path, const std::string& prefix,
                         const std::function<void(H5::H5File&)>& body) {
  const std::string tmp = path + ".tmp";
  // The common mistakes in plain words (HDF5's own text for them is a dump of flags and errno).
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  const std::string folder = parent.empty() ? std::string(".") : parent.string();
  {
    std::error_code ec;
    const auto st = std::filesystem::status(folder, ec);
    if (!std::filesystem::exists(st))
      throw PipelineError(prefix + "the folder " + folder + " does not exist");
    if (!std::filesystem::is_directory(st)) throw PipelineError(prefix + folder + " is not a folder");
    if (::access(folder.c_str(), W_OK) != 0)
      throw PipelineError(prefix + "the folder " + folder + " is not writable (" + std::strerror(errno) +
                          ")");
  }
  bool created = false;
  try {
    {
      Hdf5Session session;
      try {
        H5::H5File f(tmp, H5F_ACC_TRUNC);
        created = true;
        body(f);
        f.close();
      } catch (const H5::Exception& e) {
        throw FileProblem((created ? "" : "cannot create " + tmp + ": ") + hdf5Detail(e));
      }
    }
    syncPath(tmp, O_RDONLY);
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw std::system_error(errno, std::generic_category(), "rename " + tmp + " -> " + path);
    syncPath(folder, O_RDONLY | O_DIRECTORY);
  } catch (const std::exception& e) {
    if (created) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
    }
    throw PipelineError(prefix + e.what());
  } catch (const H5::Exception& e) {  // not a std::exception; only the session's set-up can throw it here
    if (created) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
    }
    throw PipelineError(prefix + hdf5Detail(e));
  }
}

/// A fixed-length ASCII string attribute (VTK's HDF reader reads the Type attribute as one).
void putFixedString(H5::H5Object& o, const char* name, const std::string& v) {
  H5::StrType t(H5::PredType::C_S1, v.size());
  t.setStrpad(H5T_STR_NULLPAD);
  H5::Attribute a = o.createAttribute(name, t, H5::DataSpace(H5S_SCALAR));
  a.write(t, v.data());
}

}  // namespace

void writeStateFile(const std::string& path, const State& state, const StateFileMeta& meta) {
  const std::string prefix = "cannot write state file " + path + ": ";
  if (auto e = inconsistency(state)) throw PipelineError(prefix + "inconsistent state: " + *e);
  writeHdf5Atomically(path, prefix, [&](H5::H5File& f) { writeAll(f, state, meta); });
}

void writeNetworkFile(const std::string& path, const Snapshot& snap, const NetworkFileMeta& meta) {
  const std::string prefix = "cannot write network file " + path + ": ";
  const auto N = static_cast<std::int64_t>(snap.positions.size());
  if (snap.radii.size() != snap.positions.size())
    throw PipelineError(prefix + "the snapshot has " + std::to_string(snap.radii.size()) + " radii for " +
                        std::to_string(N) + " spheres");
  // Points: the spheres (row = sample id), then one point per wall contact: where the sphere touches
  // the wall (its centre minus the branch vector). Cells: one line per elaston, in elastons.csv's order.
  std::vector<Vec3> points(snap.positions);
  std::vector<double> radius(snap.radii);
  std::vector<std::int64_t> pointId(static_cast<std::size_t>(N)), contacts(static_cast<std::size_t>(N), 0);
  for (std::int64_t i = 0; i < N; ++i) pointId[static_cast<std::size_t>(i)] = i;
  const std::size_t M = snap.elastons.size();
  std::vector<std::int64_t> connectivity, offsets, bodyA, bodyB;
  std::vector<std::uint8_t> types(M, 3);  // VTK_LINE
  std::vector<double> normalForce, tangentialForce, energy, overlap;
  connectivity.reserve(2 * M), offsets.reserve(M + 1), bodyA.reserve(M), bodyB.reserve(M);
  normalForce.reserve(M), tangentialForce.reserve(M), energy.reserve(M), overlap.reserve(M);
  offsets.push_back(0);
  auto sphere = [&](std::int64_t id) {
    if (id < 0 || id >= N)
      throw PipelineError(prefix + "an elaston names sphere " + std::to_string(id) + " of " +
                          std::to_string(N));
    return id;
  };
  for (const Elaston& e : snap.elastons) {
    const std::int64_t a = sphere(e.a);
    std::int64_t b;
    if (e.b >= 0) {
      b = sphere(e.b);
      ++contacts[static_cast<std::size_t>(b)];
    } else {
      b = static_cast<std::int64_t>(points.size());
      points.push_back(snap.positions[static_cast<std::size_t>(a)] - e.branch);
      radius.push_back(0.0);
      pointId.push_back(e.b);
      contacts.push_back(1);
    }
    ++contacts[static_cast<std::size_t>(a)];
    connectivity.push_back(a);
    connectivity.push_back(b);
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    bodyA.push_back(e.a);
    bodyB.push_back(e.b);
    normalForce.push_back(e.normalForce);
    tangentialForce.push_back(e.tangentialForce);
    energy.push_back(e.energy);
    overlap.push_back(e.overlap);
  }
  writeHdf5Atomically(path, prefix, [&](H5::H5File& f) {
    // VTKHDF 1.0, an UnstructuredGrid in one piece (docs/network_vtkhdf.md).
    H5::Group v = f.createGroup("VTKHDF");
    const std::int64_t version[2] = {1, 0};
    putAttrArray(v, "Version", version, 2);
    putFixedString(v, "Type", "UnstructuredGrid");
    const std::int64_t nPoints = static_cast<std::int64_t>(points.size()),
                       nCells = static_cast<std::int64_t>(M),
                       nConn = static_cast<std::int64_t>(connectivity.size());
    putData(v, "NumberOfPoints", &nPoints, 1);
    putData(v, "NumberOfCells", &nCells, 1);
    putData(v, "NumberOfConnectivityIds", &nConn, 1);
    putVec3(v, "Points", points);
    putVector(v, "Types", types);
    putVector(v, "Offsets", offsets);
    putVector(v, "Connectivity", connectivity);
    H5::Group pd = v.createGroup("PointData");
    putVector(pd, "radius", radius);
    putVector(pd, "id", pointId);
    putVector(pd, "contacts", contacts);
    H5::Group cd = v.createGroup("CellData");
    putVector(cd, "normal_force", normalForce);
    putVector(cd, "tangential_force", tangentialForce);
    putVector(cd, "energy", energy);
    putVector(cd, "overlap", overlap);
    putVector(cd, "body_a", bodyA);
    putVector(cd, "body_b", bodyB);
    // Outside /VTKHDF (ignored by VTK's reader): what the file is and where it came from.
    H5::Group m = f.createGroup("elaston");
    putString(m, "format", "elaston-network");
    putScalar(m, "format_version", std::int32_t{1});
    putString(m, "program_version", ELASTON_VERSION);
    putString(m, "sample_id", meta.sampleId);
    putScalar(m, "pressure", meta.pressure);
    putScalar(m, "kn", meta.kn);
    putScalar(m, "spheres", N);
    putAttrArray(m, "box_lo", &snap.observables.box.lo.x, 3);
    putAttrArray(m, "box_hi", &snap.observables.box.hi.x, 3);
  });
}

LoadedState readStateFile(const std::string& path) {
  const std::string prefix = "cannot read state file " + path + ": ";
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) throw PipelineError(prefix + "no such file");
  if (!std::filesystem::is_regular_file(st)) throw PipelineError(prefix + "not a regular file");
  LoadedState out;
  try {
    Hdf5Session session;
    bool isHdf5 = false;
    try {
      isHdf5 = H5::H5File::isHdf5(path);
    } catch (const H5::Exception& e) {
      throw FileProblem("cannot be opened: " + hdf5Detail(e));
    }
    if (!isHdf5) throw FileProblem("not an HDF5 file (no HDF5 signature)");
    H5::H5File f;
    try {
      f.openFile(path, H5F_ACC_RDONLY);
    } catch (const H5::Exception& e) {
      throw FileProblem("damaged or truncated HDF5 file: " + hdf5Detail(e));
    }
    try {
      out = readAll(f);
    } catch (const H5::Exception& e) {
      throw FileProblem("damaged HDF5 file: " + hdf5Detail(e));
    }
  } catch (const FileProblem& e) {
    throw PipelineError(prefix + e.what());
  } catch (const H5::Exception& e) {  // the session's set-up, or a call outside the guarded blocks
    throw PipelineError(prefix + hdf5Detail(e));
  }
  try {
    checkLoadable(out.state);
  } catch (const FileProblem& e) {
    throw PipelineError(prefix + e.what());
  }
  return out;
}

std::unique_ptr<Simulation> simulationFromState(const State& state) {
  const std::string prefix = "cannot continue from the state: ";
  try {
    checkLoadable(state);
  } catch (const FileProblem& e) {
    throw PipelineError(prefix + e.what());
  }
  // A sample in sample-id order that the constructor accepts; restoreState then replaces every field.
  const std::size_t N = state.id.size();
  Sample sample;
  sample.positions.resize(N);
  sample.radii.resize(N);
  for (std::size_t k = 0; k < N; ++k) {
    const auto i = static_cast<std::size_t>(state.id[k]);
    sample.positions[i] = state.x[k];
    sample.radii[i] = state.radius[k];
  }
  sample.box = state.initialBox;
  try {
    auto sim = std::make_unique<Simulation>(sample, state.config, state.sampleSeed);
    sim->restoreState(state);
    return sim;
  } catch (const InvalidParameter& e) {
    throw PipelineError(prefix + e.what());
  }
}

}  // namespace elaston::pipeline
