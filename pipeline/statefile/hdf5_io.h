// HDF5 plumbing shared by the state file and the network file (internal to elaston_statefile; users
// include "statefile/state_file.h", which names no HDF5 type).
//
// Integrity: HDF5 checksums its metadata only in the newer file format, and never raw data unless a
// filter does. So every file is written in the HDF5 1.10 format (superblock, object headers and chunk
// indexes carry checksums), links and attributes are kept in the object headers (covered by those
// checksums), and every non-empty dataset is chunked with the Fletcher32 filter, which HDF5 verifies on
// every read. What HDF5 leaves unprotected are the variable-length strings (global heap): the state file
// covers them with its own sum (TextChecksum). Layout and guarantees: docs/state_h5.md.
#pragma once

#include <H5Cpp.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "elaston/types.h"

namespace elaston::pipeline::h5 {

/// A problem with a file's content, in words; the entry points prefix the path.
struct FileProblem : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// One lock for all our HDF5 calls (the serial library is not thread-safe), and HDF5's automatic error
/// printing off while we work (errors become exceptions with our own messages). The handler installed
/// before is put back afterwards, since other code in the process shares the library.
class Session {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

 private:
  std::lock_guard<std::mutex> lock_;
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

/// What HDF5 said about the failures since the session began or clearErrors(): the innermost message of
/// its error stack (where the problem was found, e.g. "truncated file: eof = ..."), then the outermost,
/// else the C++ wrapper's message. Clears what it read.
std::string detail(const H5::Exception& ex);
void clearErrors();

/// `where` (e.g. "dataset /spheres/position") could not be read: a FileProblem saying whether a checksum
/// failed (Fletcher32 on the data, or HDF5's own on its metadata) or the structure is damaged otherwise.
FileProblem damaged(const std::string& where, const H5::Exception& ex);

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
  static constexpr const char* name = "uint8";
};

/// Variable-length UTF-8 string: h5py reads such an attribute as a Python str.
H5::StrType utf8Type();
/// h5py's boolean: an enum on int8 with FALSE = 0 and TRUE = 1 (h5py reads it as numpy.bool_).
H5::EnumType boolType();
std::string describeType(const H5::DataType& t);
std::string shapeText(const std::vector<hsize_t>& dims);
std::vector<hsize_t> extent(const H5::DataSpace& space);

template <class T>
void requireType(const H5::DataType& t, const std::string& where) {
  const bool ok =
      t.getClass() == Hdf<T>::cls && t.getSize() == sizeof(T) &&
      (Hdf<T>::cls != H5T_INTEGER || (H5Tget_sign(t.getId()) != H5T_SGN_NONE) == Hdf<T>::isSigned);
  if (!ok) throw FileProblem(where + " has type " + describeType(t) + "; expected " + Hdf<T>::name);
}

// ---------------------------------------------------------------------------------------------------
// The state file's sum over its string attributes (HDF5 keeps variable-length strings in its global
// heap, which has no checksum): for each attribute, FNV-1a 64 of "<object path>\0<name>\0<value>", the
// hashes added modulo 2^64 (so the order of reading does not matter). Stored as the root attribute
// text_checksum.

class TextChecksum {
 public:
  void add(const std::string& object, const char* name, const std::string& value);
  std::uint64_t value() const { return sum_; }

 private:
  std::uint64_t sum_ = 0;
};

// ---------------------------------------------------------------------------------------------------
// Writing.

/// The largest chunk of a dataset: a dataset up to this size is one chunk, a larger one is cut into as
/// few chunks of whole rows as fit this size, of (nearly) equal size. 1 MiB is HDF5's default chunk cache per
/// dataset (so h5py reading a slice decodes each chunk once) and far below HDF5's 4 GiB limit on a chunk; the
/// cost per chunk (an index entry and a 4-byte checksum) is negligible at this size.
inline constexpr hsize_t kMaxChunkBytes = hsize_t{1} << 20;

/// Rows per chunk for a dataset of `rows` rows of `rowBytes` bytes each (rows > 0).
hsize_t chunkRows(hsize_t rows, hsize_t rowBytes);

/// A group whose links and attributes stay in its object header (under HDF5's checksum), with no
/// modification times (the same state gives the same bytes).
H5::Group createGroup(const H5::Group& parent, const char* name);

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

/// A variable-length UTF-8 string attribute, added to `sum` when given.
void putString(H5::H5Object& o, const char* name, const std::string& v, TextChecksum* sum = nullptr);
void putBool(H5::H5Object& o, const char* name, bool v);
/// A fixed-length ASCII string attribute (VTK's HDF reader reads the Type attribute as one).
void putFixedString(H5::H5Object& o, const char* name, const std::string& v);

/// Creation properties of a non-empty dataset of shape dims (rank 1 or 2): chunked (chunkRows) with the
/// Fletcher32 checksum, no modification times.
H5::DSetCreatPropList checkedLayout(int rank, const hsize_t* dims, std::size_t elementBytes);

/// A dataset of rows x cols (cols = 0: one dimension). An empty dataset is created with no storage
/// (nothing to check); any other is chunked with Fletcher32 (checkedLayout).
template <class T>
void putData(H5::Group& g, const char* name, const T* data, hsize_t rows, hsize_t cols = 0) {
  const int rank = cols ? 2 : 1;
  const hsize_t dims[2] = {rows, cols};
  const H5::DataSpace space(rank, dims);
  if (rows == 0) {
    g.createDataSet(name, Hdf<T>::file(), space);
    return;
  }
  H5::DataSet d = g.createDataSet(name, Hdf<T>::file(), space, checkedLayout(rank, dims, sizeof(T)));
  d.write(data, Hdf<T>::mem());
}

template <class T>
void putVector(H5::Group& g, const char* name, const std::vector<T>& v) {
  putData(g, name, v.data(), v.size());
}

inline void putVec3(H5::Group& g, const char* name, const std::vector<Vec3>& v) {
  putData(g, name, v.empty() ? nullptr : &v[0].x, v.size(), 3);
}

/// Writes an HDF5 file atomically: `body` fills the file in memory (HDF5 1.10 format, links and
/// attributes of the root group in its header); its bytes are written to `path + ".tmp"`, flushed to
/// disk, and that is renamed onto `path`. On any failure the temporary file is removed, a file at `path` is
/// left as it was, and PipelineError says `prefix` + the cause.
void writeAtomically(const std::string& path, const std::string& prefix,
                     const std::function<void(H5::H5File&)>& body);

// ---------------------------------------------------------------------------------------------------
// Reading.

/// What a reader checks beyond shapes and types: Fletcher32 on every non-empty dataset (files of a
/// format that writes it), and the sum of the string attributes read.
struct Integrity {
  bool requireChecksums = false;
  TextChecksum text;
};

/// A group being read, with its path for messages. Any HDF5 failure below it is reported as a
/// FileProblem naming the group, dataset or attribute (damaged()).
class Node {
 public:
  Node(H5::Group g, std::string path, Integrity* integrity = nullptr)
      : g_(std::move(g)), path_(std::move(path)), integrity_(integrity) {}

  std::string sub(const std::string& name) const { return path_ == "/" ? "/" + name : path_ + "/" + name; }
  bool has(const char* name) const;
  Node child(const char* name) const;

  // Attributes.
  bool hasAttribute(const char* name) const;
  std::string attrWhere(const char* name) const;

  template <class T>
  T scalar(const char* name) const {
    return guarded("attribute " + attrWhere(name), [&] {
      const H5::Attribute a = attribute(name);
      requireScalar(a, name);
      requireType<T>(a.getDataType(), "attribute " + attrWhere(name));
      T v{};
      a.read(Hdf<T>::mem(), &v);
      return v;
    });
  }

  template <class T, std::size_t M>
  void array(const char* name, T* out) const {
    guarded("attribute " + attrWhere(name), [&] {
      const H5::Attribute a = attribute(name);
      const auto dims = extent(a.getSpace());
      if (dims.size() != 1 || dims[0] != M)
        throw FileProblem("attribute " + attrWhere(name) + " has shape " + shapeText(dims) + "; expected " +
                          shapeText({M}));
      requireType<T>(a.getDataType(), "attribute " + attrWhere(name));
      a.read(Hdf<T>::mem(), out);
      return 0;
    });
  }

  /// A string attribute (added to the integrity's text sum).
  std::string string(const char* name) const;
  bool boolean(const char* name) const;

  // Datasets: `rows` rows (any number when rows < 0), cols = 0 for one dimension, else (rows, cols).
  bool hasData(const char* name) const;

  template <class T>
  std::vector<T> data(const char* name, std::int64_t rows, hsize_t cols = 0) const {
    if (!hasData(name)) throw FileProblem("missing dataset " + sub(name));
    return guarded("dataset " + sub(name), [&] {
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
      // A damaged extent can claim more rows than the file stores: refuse it before allocating them.
      if (const hsize_t stored = d.getStorageSize(); dims[0] > stored / sizeof(T) / (cols ? cols : 1))
        throw FileProblem("dataset " + sub(name) + " has shape " + shapeText(dims) + " but only " +
                          std::to_string(stored) + " bytes stored");
      std::vector<T> v(static_cast<std::size_t>(dims[0] * (cols ? cols : 1)));
      if (!v.empty()) {
        requireChecksum(d, name);
        d.read(v.data(), Hdf<T>::mem());
      }
      return v;
    });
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
  /// Runs f, turning an HDF5 failure into a FileProblem naming `where`.
  template <class F>
  auto guarded(const std::string& where, F&& f) const -> decltype(f()) {
    clearErrors();
    try {
      return f();
    } catch (const H5::Exception& e) {
      throw damaged(where, e);
    }
  }
  H5::Attribute attribute(const char* name) const;
  void requireScalar(const H5::Attribute& a, const char* name) const;
  void requireChecksum(const H5::DataSet& d, const char* name) const;

  H5::Group g_;
  std::string path_;
  Integrity* integrity_ = nullptr;
};

}  // namespace elaston::pipeline::h5
