// HDF5 plumbing of the state and network files (hdf5_io.h): the session, error texts, types, the
// checked dataset layout, the atomic write and the reader's Node.
#include "pipeline/statefile/hdf5_io.h"

#include <fcntl.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "pipeline/statefile/state_file.h"

namespace elaston::pipeline::h5 {

namespace {

std::mutex& hdf5Mutex() {
  static std::mutex m;
  return m;
}

herr_t collectError(unsigned /*n*/, const H5E_error2_t* e, void* out) {
  auto& v = *static_cast<std::vector<std::string>*>(out);
  if (e != nullptr && e->desc != nullptr && e->desc[0] != '\0') v.emplace_back(e->desc);
  return 0;
}

/// The messages of HDF5's error stack at the first failure since clearErrors(), innermost first.
/// HDF5 empties its stack at the next API call, which the C++ wrapper makes before an exception reaches
/// us (closing the objects it unwinds), so the stack is recorded as each failure happens: the session
/// installs recordErrors as HDF5's automatic error handler.
std::vector<std::string>& recorded() {
  static std::vector<std::string> msgs;
  return msgs;
}

herr_t recordErrors(hid_t stack, void* /*data*/) {
  if (recorded().empty()) H5Ewalk2(stack, H5E_WALK_UPWARD, collectError, &recorded());  // the first failure
  return 0;
}

/// The recorded messages (else what is on the stack now); clears both.
std::vector<std::string> takeErrorStack() {
  std::vector<std::string> msgs;
  msgs.swap(recorded());
  if (msgs.empty()) H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collectError, &msgs);
  H5Eclear2(H5E_DEFAULT);
  return msgs;
}

std::string summary(const std::vector<std::string>& msgs, const H5::Exception& ex) {
  std::string out;
  if (!msgs.empty()) {
    out = msgs.front();  // the innermost message of the first failure
    if (msgs.size() > 1 && msgs.back() != msgs.front()) out += " (" + msgs.back() + ")";
  }
  const std::string wrapper = ex.getDetailMsg();
  if (out.empty()) return wrapper.empty() ? std::string("unknown HDF5 error") : wrapper;
  return out;
}

bool mentions(const std::vector<std::string>& msgs, const char* word) {
  for (std::string m : msgs) {
    std::transform(m.begin(), m.end(), m.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (m.find(word) != std::string::npos) return true;
  }
  return false;
}

void check(herr_t rc, const char* what) {
  if (rc < 0) throw H5::PropListIException(what, "HDF5 refused the property");
}

/// Links and attributes stay in the object header up to this many (none of our groups comes near).
constexpr unsigned kMaxCompact = 64;

void keepCompact(hid_t createPlist) {
  check(H5Pset_link_phase_change(createPlist, kMaxCompact, kMaxCompact / 2), "H5Pset_link_phase_change");
  check(H5Pset_attr_phase_change(createPlist, kMaxCompact, kMaxCompact / 2), "H5Pset_attr_phase_change");
}

/// The file HDF5's core driver built in memory: the callbacks below keep track of its buffer and copy it
/// when the driver frees it on closing the file, cut at the end-of-file address of the superblock (the
/// buffer grows in steps of the driver's increment).
struct ImageSink {
  void* buffer = nullptr;
  std::size_t size = 0;
  std::vector<unsigned char> image;
};

void* imageMalloc(std::size_t n, H5FD_file_image_op_t, void* sink) {
  void* p = std::malloc(n);
  if (p != nullptr) *static_cast<ImageSink*>(sink) = {p, n, {}};
  return p;
}

void* imageMemcpy(void* to, const void* from, std::size_t n, H5FD_file_image_op_t, void*) {
  return std::memcpy(to, from, n);
}

void* imageRealloc(void* old, std::size_t n, H5FD_file_image_op_t, void* sink) {
  void* p = std::realloc(old, n);
  if (p != nullptr) {
    auto* s = static_cast<ImageSink*>(sink);
    s->buffer = p;
    s->size = n;
  }
  return p;
}

herr_t imageFree(void* p, H5FD_file_image_op_t op, void* sink) {
  auto* s = static_cast<ImageSink*>(sink);
  if (op == H5FD_FILE_IMAGE_OP_FILE_CLOSE && p == s->buffer && s->size >= 36) {
    const auto* b = static_cast<const unsigned char*>(p);
    // Superblock version 2 or 3 (the 1.10 format) with 8-byte addresses: the end-of-file address at 28.
    std::uint64_t eof = 0;
    for (int k = 7; k >= 0; --k) eof = (eof << 8) | b[28 + k];
    const bool known = b[8] >= 2 && b[9] == 8 && eof > 0 && eof <= s->size;
    s->image.assign(b, b + (known ? eof : s->size));
  }
  std::free(p);
  return 0;
}

void* imageUdataCopy(void* sink) {
  return sink;
}

herr_t imageUdataFree(void*) {
  return 0;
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

std::string objectPath(const H5::H5Object& o) {
  const ssize_t n = H5Iget_name(o.getId(), nullptr, 0);
  if (n <= 0) return "?";
  std::string s(static_cast<std::size_t>(n) + 1, '\0');
  H5Iget_name(o.getId(), s.data(), s.size());
  s.resize(static_cast<std::size_t>(n));
  return s;
}

}  // namespace

Session::Session() : lock_(hdf5Mutex()) {
  H5::Exception::getAutoPrint(func_, &data_);
  H5E_auto2_t record = recordErrors;  // nothing printed; the messages kept for ours
  H5::Exception::setAutoPrint(record, nullptr);
  recorded().clear();
}

Session::~Session() {
  try {
    H5::Exception::setAutoPrint(func_, data_);
  } catch (...) {  // cannot fail for a handler that was installed; nothing to do if it does
  }
}

void clearErrors() {
  recorded().clear();
}

std::string detail(const H5::Exception& ex) {
  return summary(takeErrorStack(), ex);
}

FileProblem damaged(const std::string& where, const H5::Exception& ex) {
  const std::vector<std::string> msgs = takeErrorStack();
  const std::string said = summary(msgs, ex);
  if (mentions(msgs, "fletcher32"))
    return FileProblem(where +
                       ": its data fail their Fletcher32 checksum (the file is damaged; HDF5: " + said + ")");
  if (mentions(msgs, "checksum"))
    return FileProblem(where + ": damaged HDF5 file, a metadata checksum does not match (HDF5: " + said +
                       ")");
  return FileProblem(where + ": damaged HDF5 file (HDF5: " + said + ")");
}

// ---------------------------------------------------------------------------------------------------
// Types.

H5::StrType utf8Type() {
  H5::StrType t(H5::PredType::C_S1, H5T_VARIABLE);
  t.setCset(H5T_CSET_UTF8);
  return t;
}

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

void TextChecksum::add(const std::string& object, const char* name, const std::string& value) {
  std::uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a 64: offset basis, prime 0x100000001b3
  auto mix = [&h](const char* p, std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) {
      h ^= static_cast<unsigned char>(p[k]);
      h *= 0x100000001b3ull;
    }
  };
  mix(object.data(), object.size());
  mix("", 1);
  mix(name, std::strlen(name));
  mix("", 1);
  mix(value.data(), value.size());
  sum_ += h;
}

// ---------------------------------------------------------------------------------------------------
// Writing.

hsize_t chunkRows(hsize_t rows, hsize_t rowBytes) {
  // As few chunks as fit kMaxChunkBytes, all of nearly the same size: HDF5 stores the last chunk at full
  // size, so equal chunks waste less than one row per chunk where full-size ones would waste up to one.
  const hsize_t fit = std::max<hsize_t>(1, kMaxChunkBytes / std::max<hsize_t>(1, rowBytes));
  const hsize_t chunks = (rows + fit - 1) / fit;
  return (rows + chunks - 1) / chunks;
}

H5::Group createGroup(const H5::Group& parent, const char* name) {
  const H5::PropList gcpl(H5P_GROUP_CREATE);  // a new list of that class
  keepCompact(gcpl.getId());
  check(H5Pset_obj_track_times(gcpl.getId(), false), "H5Pset_obj_track_times");
  const hid_t id = H5Gcreate2(parent.getId(), name, H5P_DEFAULT, gcpl.getId(), H5P_DEFAULT);
  if (id < 0) throw H5::GroupIException("createGroup", std::string("cannot create group ") + name);
  H5::Group g(id);  // takes a reference of its own
  H5Idec_ref(id);
  return g;
}

void putString(H5::H5Object& o, const char* name, const std::string& v, TextChecksum* sum) {
  const H5::StrType t = utf8Type();
  H5::Attribute a = o.createAttribute(name, t, H5::DataSpace(H5S_SCALAR));
  a.write(t, v);
  if (sum != nullptr) sum->add(objectPath(o), name, v);
}

void putBool(H5::H5Object& o, const char* name, bool v) {
  const H5::EnumType t = boolType();
  H5::Attribute a = o.createAttribute(name, t, H5::DataSpace(H5S_SCALAR));
  const std::int8_t b = v ? 1 : 0;
  a.write(t, &b);
}

void putFixedString(H5::H5Object& o, const char* name, const std::string& v) {
  H5::StrType t(H5::PredType::C_S1, v.size());
  t.setStrpad(H5T_STR_NULLPAD);
  H5::Attribute a = o.createAttribute(name, t, H5::DataSpace(H5S_SCALAR));
  a.write(t, v.data());
}

H5::DSetCreatPropList checkedLayout(int rank, const hsize_t* dims, std::size_t elementBytes) {
  const hsize_t cols = rank == 2 ? dims[1] : 1;
  const hsize_t chunk[2] = {chunkRows(dims[0], cols * elementBytes), cols};
  H5::DSetCreatPropList p;
  p.setChunk(rank, chunk);
  p.setFletcher32();
  check(H5Pset_obj_track_times(p.getId(), false), "H5Pset_obj_track_times");
  return p;
}

void writeAtomically(const std::string& path, const std::string& prefix,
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
  auto removeTmp = [&] {
    if (!created) return;
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
  };
  try {
    // The file is built in memory (HDF5's core driver, nothing on disk) and its bytes are then written
    // here: a disk that fails (full, over quota, over the file-size limit) is then an ordinary error,
    // where libhdf5 1.10 crashes closing a file whose writes failed.
    ImageSink sink;
    {
      Session session;
      if (H5Zfilter_avail(H5Z_FILTER_FLETCHER32) <= 0)
        throw FileProblem("this program's HDF5 library has no Fletcher32 filter (every dataset carries one)");
      try {
        H5::FileCreatPropList fcpl;
        keepCompact(fcpl.getId());
        H5::FileAccPropList fapl;
        // The HDF5 1.10 format: checksums on the superblock, object headers and chunk indexes. Fixed at
        // 1.10 (not "latest") so that HDF5 1.10 readers (Debian 12's h5py and VTK) read what a newer
        // library writes.
        fapl.setLibverBounds(H5F_LIBVER_V110, H5F_LIBVER_V110);
        fapl.setCore(std::size_t{1} << 20, false);
        H5FD_file_image_callbacks_t callbacks{imageMalloc,    imageMemcpy,    imageRealloc, imageFree,
                                              imageUdataCopy, imageUdataFree, &sink};
        check(H5Pset_file_image_callbacks(fapl.getId(), &callbacks), "H5Pset_file_image_callbacks");
        H5::H5File f(tmp, H5F_ACC_TRUNC, fcpl, fapl);
        body(f);
        f.close();  // the core driver hands its buffer, the complete file, to imageFree
      } catch (const H5::Exception& e) {
        throw FileProblem(detail(e));
      }
    }
    const std::vector<unsigned char>& image = sink.image;
    if (image.size() < 36) throw FileProblem("HDF5 gave no file image");
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) throw std::system_error(errno, std::generic_category(), "cannot create " + tmp);
    created = true;
    std::size_t done = 0;
    while (done < image.size()) {
      const ssize_t w = ::write(fd, image.data() + done, image.size() - done);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) {
        const int err = w < 0 ? errno : EIO;
        ::close(fd);
        throw std::system_error(err, std::generic_category(), "write " + tmp);
      }
      done += static_cast<std::size_t>(w);
    }
    if (::fsync(fd) != 0) {
      const int err = errno;
      ::close(fd);
      throw std::system_error(err, std::generic_category(), "fsync " + tmp);
    }
    if (::close(fd) != 0) throw std::system_error(errno, std::generic_category(), "close " + tmp);
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw std::system_error(errno, std::generic_category(), "rename " + tmp + " -> " + path);
    syncPath(folder, O_RDONLY | O_DIRECTORY);
  } catch (const std::exception& e) {
    removeTmp();
    throw PipelineError(prefix + e.what());
  } catch (const H5::Exception& e) {  // not a std::exception; only the session's set-up can throw it here
    removeTmp();
    throw PipelineError(prefix + detail(e));
  }
}

// ---------------------------------------------------------------------------------------------------
// Reading.

bool Node::has(const char* name) const {
  return guarded("group " + path_, [&] { return g_.nameExists(name); });
}

Node Node::child(const char* name) const {
  if (!has(name)) throw FileProblem("missing group " + sub(name));
  return guarded("group " + sub(name), [&] {
    if (g_.childObjType(name) != H5O_TYPE_GROUP) throw FileProblem(sub(name) + " is not a group");
    return Node(g_.openGroup(name), sub(name), integrity_);
  });
}

bool Node::hasAttribute(const char* name) const {
  return guarded("group " + path_, [&] { return g_.attrExists(name); });
}

std::string Node::attrWhere(const char* name) const {
  std::string s = "'";  // built by appends: GCC 12 warns falsely (-Wrestrict) on "'" + std::string
  s.append(name).append("' of ").append(path_);
  return s;
}

H5::Attribute Node::attribute(const char* name) const {
  if (!g_.attrExists(name)) throw FileProblem("missing attribute " + attrWhere(name));
  return g_.openAttribute(name);
}

void Node::requireScalar(const H5::Attribute& a, const char* name) const {
  const auto dims = extent(a.getSpace());
  if (!(dims.empty() || (dims.size() == 1 && dims[0] == 1)))
    throw FileProblem("attribute " + attrWhere(name) + " has shape " + shapeText(dims) +
                      "; expected a scalar");
}

std::string Node::string(const char* name) const {
  std::string s = guarded("attribute " + attrWhere(name), [&] {
    const H5::Attribute a = attribute(name);
    requireScalar(a, name);
    if (a.getTypeClass() != H5T_STRING)
      throw FileProblem("attribute " + attrWhere(name) + " has type " + describeType(a.getDataType()) +
                        "; expected string");
    std::string v;
    a.read(a.getStrType(), v);
    return v;
  });
  if (integrity_ != nullptr) integrity_->text.add(path_, name, s);
  return s;
}

bool Node::boolean(const char* name) const {
  const std::int8_t b = guarded("attribute " + attrWhere(name), [&] {
    const H5::Attribute a = attribute(name);
    requireScalar(a, name);
    std::int8_t v = -1;
    const H5::DataType t = a.getDataType();
    if (t.getClass() == H5T_ENUM && t.getSize() == 1)
      a.read(boolType(), &v);  // converted by member name: FALSE, TRUE
    else if (t.getClass() == H5T_INTEGER)
      a.read(H5::PredType::NATIVE_INT8, &v);
    else
      throw FileProblem("attribute " + attrWhere(name) + " has type " + describeType(t) + "; expected bool");
    return v;
  });
  if (b != 0 && b != 1) throw FileProblem("attribute " + attrWhere(name) + " is not a boolean (0 or 1)");
  return b == 1;
}

bool Node::hasData(const char* name) const {
  if (!has(name)) return false;
  return guarded("dataset " + sub(name), [&] {
    if (g_.childObjType(name) != H5O_TYPE_DATASET) throw FileProblem(sub(name) + " is not a dataset");
    return true;
  });
}

void Node::requireChecksum(const H5::DataSet& d, const char* name) const {
  if (integrity_ == nullptr || !integrity_->requireChecksums) return;
  const H5::DSetCreatPropList p = d.getCreatePlist();
  const int n = p.getNfilters();
  for (int k = 0; k < n; ++k) {
    unsigned flags = 0;
    std::size_t nValues = 0;
    unsigned filterConfig = 0;
    char filterName[64];
    if (H5Pget_filter2(p.getId(), static_cast<unsigned>(k), &flags, &nValues, nullptr, sizeof filterName,
                       filterName, &filterConfig) == H5Z_FILTER_FLETCHER32)
      return;
  }
  throw FileProblem(
      "dataset " + sub(name) +
      " has no Fletcher32 checksum (this format version carries one on every non-empty dataset)");
}

}  // namespace elaston::pipeline::h5
