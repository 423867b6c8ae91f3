// Bad files are refused with a PipelineError that names the path and the problem; a write that fails
// throws, removes its temporary file and leaves the file that was there as it was.
#include <H5Cpp.h>
#include <sched.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>

#include <functional>
#include <initializer_list>
#include <random>

#include "state_file_test_support.h"

namespace elaston {
namespace {

using pipeline::PipelineError;
using pipeline::readStateFile;
using pipeline::simulationFromState;
using pipeline::writeStateFile;

/// A valid state file (a short frictional or frictionless run) in a scratch directory.
class BadFiles : public ::testing::Test {
 protected:
  void write(double mu) {
    Simulation sim(test::cube(5, 0.8, 2), test::squeezeConfig(mu), 2);
    ASSERT_EQ(sim.advance(120).status, RunStatus::Running);
    state_ = sim.saveState();
    writeStateFile(path_, state_, {});
  }
  void SetUp() override { write(0.0); }

  /// Opens the file for writing with HDF5 and lets `edit` damage it.
  void edit(const std::function<void(H5::H5File&)>& change) {
    H5::Exception::dontPrint();
    H5::H5File f(path_, H5F_ACC_RDWR);
    change(f);
  }

  /// readStateFile must throw PipelineError whose message holds the path and every one of `parts`.
  void expectRefused(std::initializer_list<std::string> parts) { expectRefused(path_, parts); }
  static void expectRefused(const std::string& path, std::initializer_list<std::string> parts) {
    try {
      readStateFile(path);
      ADD_FAILURE() << "readStateFile accepted " << path;
    } catch (const PipelineError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(path), std::string::npos) << "the message does not name the file: " << msg;
      for (const std::string& p : parts)
        EXPECT_NE(msg.find(p), std::string::npos) << "the message does not say '" << p << "': " << msg;
    }
  }

  std::size_t N() const { return state_.x.size(); }

  test::ScratchDir dir_;
  std::string path_ = dir_.path("state.h5");
  State state_;
};

void replaceDoubles(H5::H5File& f, const std::string& name, const H5::PredType& type,
                    std::initializer_list<hsize_t> dims) {
  f.unlink(name);
  hsize_t count = 1;
  for (hsize_t d : dims) count *= d;
  std::vector<double> values(count, 0.5);
  const std::vector<hsize_t> shape(dims);
  H5::DataSet d = f.createDataSet(name, type, H5::DataSpace(static_cast<int>(shape.size()), shape.data()));
  d.write(values.data(), H5::PredType::NATIVE_DOUBLE);
}

template <class T>
void setAttr(H5::H5Object& o, const char* name, const H5::PredType& fileType, const H5::PredType& memType,
             T v) {
  if (o.attrExists(name)) o.removeAttr(name);
  o.createAttribute(name, fileType, H5::DataSpace(H5S_SCALAR)).write(memType, &v);
}

void setString(H5::H5Object& o, const char* name, const std::string& v) {
  if (o.attrExists(name)) o.removeAttr(name);
  const H5::StrType t(H5::PredType::C_S1, H5T_VARIABLE);
  o.createAttribute(name, t, H5::DataSpace(H5S_SCALAR)).write(t, v);
}

// Proves: a path with no file is refused as such.
TEST_F(BadFiles, MissingFile) {
  expectRefused(dir_.path("nothing.h5"), {"no such file"});
}

// Proves: random bytes and an empty file are refused as not HDF5.
TEST_F(BadFiles, RandomBytesAndEmptyFile) {
  std::mt19937_64 rng(42);
  {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    for (int k = 0; k < 8192; ++k) out.put(static_cast<char>(rng() & 0xff));
  }
  expectRefused({"not an HDF5 file"});
  { std::ofstream out(path_, std::ios::binary | std::ios::trunc); }
  expectRefused({"not an HDF5 file"});
}

// Proves: a truncated copy of a valid file is refused as truncated, wherever it was cut (past the
// signature): half way, one byte short, inside the superblock's neighbourhood.
TEST_F(BadFiles, TruncatedCopies) {
  const auto size = std::filesystem::file_size(path_);
  for (const std::uintmax_t cut : {size / 2, size - 1, std::uintmax_t{600}, std::uintmax_t{100}}) {
    const std::string copy = dir_.path("cut.h5");
    std::filesystem::copy_file(path_, copy, std::filesystem::copy_options::overwrite_existing);
    std::filesystem::resize_file(copy, cut);
    SCOPED_TRACE("cut at " + std::to_string(cut) + " of " + std::to_string(size) + " bytes");
    expectRefused(copy, {"truncated"});
  }
}

// Proves: an HDF5 file of someone else (no format attribute, or another format) is refused as not ours.
TEST_F(BadFiles, ForeignHdf5Files) {
  const std::string other = dir_.path("other.h5");
  {
    H5::H5File f(other, H5F_ACC_TRUNC);
    const hsize_t dims[1] = {4};
    const double v[4] = {1, 2, 3, 4};
    f.createDataSet("data", H5::PredType::IEEE_F64LE, H5::DataSpace(1, dims))
        .write(v, H5::PredType::NATIVE_DOUBLE);
  }
  expectRefused(other, {"not an Elaston state file", "'format'"});
  {
    H5::H5File f(other, H5F_ACC_RDWR);
    setString(f, "format", "nexus-thing");
  }
  expectRefused(other, {"not an Elaston state file", "'nexus-thing'", "elaston-state"});
}

// Proves: a newer format_version is refused, naming both versions.
TEST_F(BadFiles, NewerFormatVersion) {
  edit([](H5::H5File& f) {
    setAttr<std::int32_t>(f, "format_version", H5::PredType::STD_I32LE, H5::PredType::NATIVE_INT32,
                          pipeline::kStateFormatVersion + 1);
  });
  expectRefused({"format_version " + std::to_string(pipeline::kStateFormatVersion + 1) + " is newer",
                 "(" + std::to_string(pipeline::kStateFormatVersion) + ")"});
}

// Proves: a missing dataset, group or attribute is refused, naming it.
TEST_F(BadFiles, MissingDataset) {
  edit([](H5::H5File& f) { f.unlink("spheres/velocity"); });
  expectRefused({"missing dataset /spheres/velocity"});
}
TEST_F(BadFiles, MissingGroup) {
  edit([](H5::H5File& f) { f.unlink("ledger"); });
  expectRefused({"missing group /ledger"});
}
TEST_F(BadFiles, MissingAttribute) {
  edit([](H5::H5File& f) { f.openGroup("config/material").removeAttr("kn"); });
  expectRefused({"missing attribute 'kn' of /config/material"});
}

// Proves: the contact law is recorded with the material and a name the program does not know is refused,
// naming the attribute and the accepted laws (it is read before the text checksum is compared).
TEST_F(BadFiles, UnknownContactLaw) {
  {
    H5::Exception::dontPrint();
    H5::H5File f(path_, H5F_ACC_RDONLY);
    const H5::Attribute a = f.openGroup("config/material").openAttribute("law");
    std::string v;
    a.read(a.getStrType(), v);
    EXPECT_EQ(v, "linear");
  }
  edit([](H5::H5File& f) {
    H5::Group g = f.openGroup("config/material");
    setString(g, "law", "quadratic");
  });
  expectRefused({"'law' of /config/material", "'quadratic' is not one of: linear, hertz"});
}

// Proves: with mu > 0 the friction arrays are required: a frictional file without angular velocities
// or without the contact history is refused, naming the dataset.
TEST_F(BadFiles, MissingFrictionArrays) {
  write(0.5);
  edit([](H5::H5File& f) { f.unlink("spheres/angular_velocity"); });
  expectRefused({"missing dataset /spheres/angular_velocity"});
  write(0.5);
  edit([](H5::H5File& f) { f.unlink("neighbors/history"); });
  expectRefused({"missing dataset /neighbors/history"});
}

// Proves: a dataset of the wrong length or the wrong shape is refused, naming it, its shape and the
// expected one.
TEST_F(BadFiles, WrongSizeDataset) {
  const hsize_t n = N();
  edit([n](H5::H5File& f) { replaceDoubles(f, "spheres/radius", H5::PredType::IEEE_F64LE, {n - 1}); });
  expectRefused(
      {"/spheres/radius", "(" + std::to_string(n - 1) + ",)", "expected (" + std::to_string(n) + ",)"});
}
TEST_F(BadFiles, WrongShapeDataset) {
  const hsize_t n = N();
  edit([n](H5::H5File& f) { replaceDoubles(f, "spheres/position", H5::PredType::IEEE_F64LE, {n, 2}); });
  expectRefused({"/spheres/position", "(" + std::to_string(n) + ", 2)"});
  write(0.0);
  edit([](H5::H5File& f) { replaceDoubles(f, "walls/mass", H5::PredType::IEEE_F64LE, {5}); });
  expectRefused({"/walls/mass", "expected (6,)"});
}

// Proves: a dataset stored as float32 (which could not hold the state's doubles) is refused.
TEST_F(BadFiles, WrongTypeDataset) {
  const hsize_t n = N();
  edit([n](H5::H5File& f) { replaceDoubles(f, "spheres/radius", H5::PredType::IEEE_F32LE, {n}); });
  expectRefused({"/spheres/radius", "float32", "expected float64"});
}

// Proves: a parameter out of range is refused with the engine's own message (field, value, range).
TEST_F(BadFiles, InvalidParameter) {
  edit([](H5::H5File& f) {
    H5::Group g = f.openGroup("config/material");
    setAttr(g, "kn", H5::PredType::IEEE_F64LE, H5::PredType::NATIVE_DOUBLE, -1.0);
  });
  expectRefused({"invalid parameter", "material.kn"});
}

// Proves: an enum string the engine does not know is refused, listing the accepted ones.
TEST_F(BadFiles, UnknownEnumString) {
  edit([](H5::H5File& f) {
    H5::Group g = f.openGroup("config/relaxation");
    setString(g, "method", "annealing");
  });
  expectRefused({"'method' of /config/relaxation", "'annealing'", "fire"});
}

// Proves: content the engine would index out of bounds is refused: a neighbour pair beyond the sphere
// count, and sample ids that are not a permutation.
TEST_F(BadFiles, NeighbourIndexOutOfRange) {
  ASSERT_GT(state_.list.pj.size(), 0u);
  std::vector<std::int32_t> pj = state_.list.pj;
  pj[0] = static_cast<std::int32_t>(N() + 5);
  edit([&](H5::H5File& f) { f.openDataSet("neighbors/pj").write(pj.data(), H5::PredType::NATIVE_INT32); });
  expectRefused({"inconsistent state", "neighbors/pi, pj"});
}
TEST_F(BadFiles, IdsNotAPermutation) {
  std::vector<std::int64_t> id = state_.id;
  id[0] = id[1];
  edit([&](H5::H5File& f) { f.openDataSet("spheres/id").write(id.data(), H5::PredType::NATIVE_INT64); });
  expectRefused({"inconsistent state", "not a permutation"});
}

herr_t quietHandler(hid_t, void*) {
  return 0;
}

// Proves: the reader puts back the HDF5 error handler that was installed before (it only silences
// HDF5 for the duration of its own calls).
TEST_F(BadFiles, ErrorPrintingIsRestored) {
  H5E_auto2_t before = nullptr;
  void* data = nullptr;
  H5Eset_auto2(H5E_DEFAULT, quietHandler, nullptr);
  H5Eget_auto2(H5E_DEFAULT, &before, &data);
  ASSERT_EQ(before, &quietHandler);
  edit([](H5::H5File& f) { f.unlink("fire"); });
  H5Eset_auto2(H5E_DEFAULT, before, data);  // edit() turned printing off
  expectRefused({"missing group /fire"});
  H5E_auto2_t after = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &after, &data);
  EXPECT_EQ(after, before);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

// ---------------------------------------------------------------------------------------------------
// Writing.

/// writeStateFile must throw PipelineError naming `path`.
void expectWriteFails(const std::string& path, const State& s) {
  try {
    writeStateFile(path, s, {});
    ADD_FAILURE() << "writeStateFile succeeded on " << path;
  } catch (const PipelineError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

/// What a write attempted in a child process gave.
struct ChildWrite {
  enum Kind { Failed, Succeeded, Unavailable, Broken } kind = Broken;
  std::string text;  ///< the PipelineError's message, or why the set-up was unavailable
};

/// In a child process (so that what `setUp` changes, a user or a mount, stays there): runs `setUp`
/// (which returns an empty string, or why it cannot be done here), then writes `s` to `path`.
ChildWrite writeInChild(const std::function<std::string()>& setUp, const std::string& path, const State& s) {
  int fds[2];
  if (::pipe(fds) != 0) return {ChildWrite::Broken, "pipe failed"};
  std::fflush(stdout);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    char code = 'B';
    std::string text;
    try {
      text = setUp();
      if (!text.empty()) {
        code = 'U';
      } else {
        writeStateFile(path, s, {});
        code = 'S';
      }
    } catch (const PipelineError& e) {
      code = 'F';
      text = e.what();
    } catch (const std::exception& e) {
      text = e.what();
    }
    const std::string out = code + text;
    if (::write(fds[1], out.data(), out.size()) < 0) ::_exit(3);
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) out.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || out.empty())
    return {ChildWrite::Broken, "child died"};
  const std::string text = out.substr(1);
  switch (out[0]) {
    case 'F':
      return {ChildWrite::Failed, text};
    case 'S':
      return {ChildWrite::Succeeded, text};
    case 'U':
      return {ChildWrite::Unavailable, text};
    default:
      return {ChildWrite::Broken, text};
  }
}

std::string errnoText(const char* what) {
  return std::string(what) + ": " + std::strerror(errno);
}

/// Makes `dir` read-only for this process: a read-only bind mount of it in a mount namespace of the
/// process's own (as root, or in a new user namespace otherwise), so root is refused too (EROFS).
std::string readOnlyBindMount(const std::string& dir) {
  if (::unshare(CLONE_NEWNS) != 0 && ::unshare(CLONE_NEWUSER | CLONE_NEWNS) != 0)
    return errnoText("unshare (a mount namespace)");
  if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) return errnoText("mount private");
  if (::mount(dir.c_str(), dir.c_str(), nullptr, MS_BIND, nullptr) != 0) return errnoText("bind mount");
  if (::mount(nullptr, dir.c_str(), nullptr, MS_REMOUNT | MS_BIND | MS_RDONLY, nullptr) != 0)
    return errnoText("remount read-only");
  return {};
}

/// Makes `dir` (mode 0555) unwritable by permissions: as root by becoming the user "nobody" (root
/// ignores directory permissions), otherwise as it is.
std::string withoutWritePermission(const std::string& dir) {
  std::filesystem::permissions(dir, std::filesystem::perms(0555));
  if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) return errnoText("setuid(nobody)");
  return {};
}

// Proves: writing into a folder that cannot be written throws, names the path, and leaves the old file
// there as it was (same bytes, still loadable) with no temporary file. The folder is made unwritable in
// a child process in each of two ways, each run where this system allows it (and at least one must):
// by its permissions (as the user "nobody" when the test runs as root, as CI does), and by a read-only
// bind mount in a mount namespace of the child's own (which refuses root too).
TEST_F(BadFiles, UnwritableDirectoryKeepsTheOldFile) {
  const std::vector<char> before = test::fileBytes(path_);
  Simulation sim(test::cube(5, 0.8, 9), test::squeezeConfig(0.0), 9);
  const std::string folder = dir_.dir().string();
  const std::pair<const char*, std::function<std::string()>> ways[] = {
      {"permissions", [&] { return withoutWritePermission(folder); }},
      {"read-only bind mount", [&] { return readOnlyBindMount(folder); }},
  };
  std::string ran, unavailable;
  for (const auto& [name, setUp] : ways) {
    SCOPED_TRACE(name);
    const ChildWrite w = writeInChild(setUp, path_, sim.state());
    std::filesystem::permissions(dir_.dir(), std::filesystem::perms(0755));
    if (w.kind == ChildWrite::Unavailable) {
      unavailable += std::string(name) + " (" + w.text + ") ";
      continue;
    }
    ran += std::string(name) + " ";
    EXPECT_EQ(w.kind, ChildWrite::Failed) << "the write did not fail: " << w.text;
    EXPECT_NE(w.text.find(path_), std::string::npos) << w.text;
    EXPECT_EQ(test::fileBytes(path_), before) << "the old file was changed";
    EXPECT_FALSE(std::filesystem::exists(path_ + ".tmp"));
  }
  ASSERT_FALSE(ran.empty()) << "no way to make a folder unwritable worked here: " << unavailable;
  std::printf("unwritable folder provoked by: %s; not available: %s\n", ran.c_str(),
              unavailable.empty() ? "none" : unavailable.c_str());
  test::expectSameState(state_, readStateFile(path_).state);
}

// Proves: a write that fails half way (the file-size limit, RLIMIT_FSIZE, stops it as a full disk
// would, and applies to root too) throws naming the path, removes its temporary file and leaves the old
// file as it was.
TEST_F(BadFiles, WriteFailingHalfWayKeepsTheOldFile) {
  const std::vector<char> before = test::fileBytes(path_);
  ASSERT_GT(before.size(), 16384u);
  State other = state_;
  for (Vec3& v : other.v) v = v * 2.0;  // different bytes from the file there
  const ChildWrite w = writeInChild(
      [] {
        ::signal(SIGXFSZ, SIG_IGN);  // the write then fails with EFBIG instead of killing the process
        const rlimit limit{16384, 16384};
        return ::setrlimit(RLIMIT_FSIZE, &limit) == 0 ? std::string() : errnoText("setrlimit");
      },
      path_, other);
  ASSERT_EQ(w.kind, ChildWrite::Failed) << w.text;
  EXPECT_NE(w.text.find(path_), std::string::npos) << w.text;
  EXPECT_EQ(test::fileBytes(path_), before) << "the old file was changed";
  EXPECT_FALSE(std::filesystem::exists(path_ + ".tmp"));
  test::expectSameState(state_, readStateFile(path_).state);
}

// Proves: a directory that does not exist gives an error naming the path and saying so in plain words
// (HDF5's own text was "unable to open file: name = '...', errno = 2, ..., flags = 13, o_flags = 242").
TEST_F(BadFiles, MissingDirectory) {
  expectWriteFails(dir_.path("no/such/dir/state.h5"), state_);
  try {
    writeStateFile(dir_.path("no/such/dir/state.h5"), state_, {});
    ADD_FAILURE() << "written into a missing folder";
  } catch (const PipelineError& e) {
    EXPECT_NE(std::string(e.what()).find("the folder " + dir_.path("no/such/dir") + " does not exist"),
              std::string::npos)
        << e.what();
    EXPECT_EQ(std::string(e.what()).find("o_flags"), std::string::npos) << e.what();
  }
  // A file where the folder should be.
  { std::ofstream(dir_.path("plain")) << "x"; }
  try {
    writeStateFile(dir_.path("plain/state.h5"), state_, {});
    ADD_FAILURE() << "written under a file";
  } catch (const PipelineError& e) {
    EXPECT_NE(std::string(e.what()).find(dir_.path("plain") + " is not a folder"), std::string::npos)
        << e.what();
  }
}

// Proves: when the temporary name is taken (here by a directory) the write fails, the old file is
// unchanged, and what held the temporary name is left alone (it was not ours to remove).
TEST_F(BadFiles, TemporaryNameTakenKeepsTheOldFile) {
  const std::vector<char> before = test::fileBytes(path_);
  std::filesystem::create_directory(path_ + ".tmp");
  { std::ofstream(path_ + ".tmp/keep") << "x"; }
  expectWriteFails(path_, state_);
  EXPECT_EQ(test::fileBytes(path_), before);
  EXPECT_TRUE(std::filesystem::exists(path_ + ".tmp/keep"));
}

// Proves: the rename onto the path failing (the path is a directory) removes the temporary file.
TEST_F(BadFiles, FailedRenameRemovesTheTemporary) {
  const std::string target = dir_.path("is_a_dir");
  std::filesystem::create_directory(target);
  { std::ofstream(target + "/keep") << "x"; }
  expectWriteFails(target, state_);
  EXPECT_FALSE(std::filesystem::exists(target + ".tmp"));
  EXPECT_TRUE(std::filesystem::exists(target + "/keep"));
}

// Proves: a state the reader would refuse (arrays of different lengths) is refused before anything is
// written; the old file stays.
TEST_F(BadFiles, InconsistentStateIsNotWritten) {
  const std::vector<char> before = test::fileBytes(path_);
  State bad = state_;
  bad.v.pop_back();
  try {
    writeStateFile(path_, bad, {});
    ADD_FAILURE() << "an inconsistent state was written";
  } catch (const PipelineError& e) {
    EXPECT_NE(std::string(e.what()).find("spheres/velocity"), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::fileBytes(path_), before);
  EXPECT_FALSE(std::filesystem::exists(path_ + ".tmp"));
}

// Proves: simulationFromState refuses an inconsistent state and an invalid parameter with a
// PipelineError (not a crash or an engine exception).
TEST_F(BadFiles, SimulationFromBadStateIsRefused) {
  State bad = state_;
  bad.list.start.pop_back();
  EXPECT_THROW(simulationFromState(bad), PipelineError);
  bad = state_;
  bad.config.integration.lanes = 0;
  try {
    simulationFromState(bad);
    ADD_FAILURE() << "lanes = 0 accepted";
  } catch (const PipelineError& e) {
    EXPECT_NE(std::string(e.what()).find("integration.lanes"), std::string::npos) << e.what();
  }
  EXPECT_NE(simulationFromState(state_), nullptr);
}

}  // namespace
}  // namespace elaston
