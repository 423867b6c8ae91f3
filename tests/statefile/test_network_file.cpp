// The network file (samples/<id>/network.vtkhdf): read back by VTK's own VTKHDF reader, the one ParaView
// uses, and compared with the snapshot it was written from: every sphere a point at its position with its
// radius, every elaston a line between its two bodies (a wall contact ending on the wall) with its force
// and energy, in elastons.csv's order. A failed write leaves the old file.
#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkHDFReader.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "elaston/text/numbers.h"
#include "hdf5_test_support.h"
#include "state_file_test_support.h"

namespace elaston {
namespace {

using pipeline::NetworkFileMeta;
using pipeline::PipelineError;
using pipeline::writeNetworkFile;

struct Squeezed {
  std::shared_ptr<const Snapshot> snap;
  double kn = 0;
};

Squeezed squeezed(double mu) {
  Simulation sim(test::cube(5, 0.8, 7), test::squeezeConfig(mu), 7);
  sim.advance(3000);
  return {sim.snapshot(), sim.config().material.kn};
}

void expectReadByVtk(const std::string& path, const Snapshot& snap) {
  vtkNew<vtkHDFReader> reader;
  ASSERT_TRUE(reader->CanReadFile(path.c_str())) << path;
  reader->SetFileName(path.c_str());
  reader->Update();
  auto* grid = vtkUnstructuredGrid::SafeDownCast(reader->GetOutput());
  ASSERT_NE(grid, nullptr) << "not read as an unstructured grid";
  const auto N = static_cast<vtkIdType>(snap.positions.size());
  vtkIdType walls = 0;
  for (const Elaston& e : snap.elastons) walls += e.b < 0 ? 1 : 0;
  ASSERT_EQ(grid->GetNumberOfPoints(), N + walls);
  ASSERT_EQ(grid->GetNumberOfCells(), static_cast<vtkIdType>(snap.elastons.size()));
  vtkDataArray* radius = grid->GetPointData()->GetArray("radius");
  vtkDataArray* id = grid->GetPointData()->GetArray("id");
  ASSERT_TRUE(radius && id);
  for (vtkIdType i = 0; i < N; ++i) {
    double p[3];
    grid->GetPoint(i, p);
    for (int a = 0; a < 3; ++a) ASSERT_EQ(p[a], snap.positions[static_cast<std::size_t>(i)][a]) << i;
    ASSERT_EQ(radius->GetTuple1(i), snap.radii[static_cast<std::size_t>(i)]);
    ASSERT_EQ(id->GetTuple1(i), static_cast<double>(i));
  }
  vtkDataArray* energy = grid->GetCellData()->GetArray("energy");
  vtkDataArray* force = grid->GetCellData()->GetArray("normal_force");
  vtkDataArray* bodyB = grid->GetCellData()->GetArray("body_b");
  ASSERT_TRUE(energy && force && bodyB);
  vtkNew<vtkIdList> ids;
  for (vtkIdType k = 0; k < grid->GetNumberOfCells(); ++k) {
    const Elaston& e = snap.elastons[static_cast<std::size_t>(k)];
    ASSERT_EQ(grid->GetCellType(k), 3 /* VTK_LINE */);
    grid->GetCellPoints(k, ids);
    ASSERT_EQ(ids->GetNumberOfIds(), 2);
    EXPECT_EQ(ids->GetId(0), e.a);
    EXPECT_EQ(energy->GetTuple1(k), e.energy);
    EXPECT_EQ(force->GetTuple1(k), e.normalForce);
    EXPECT_EQ(bodyB->GetTuple1(k), static_cast<double>(e.b));
    // The line is the branch vector: from b's centre (or the contact point on the wall) to a's centre.
    double pa[3], pb[3];
    grid->GetPoint(ids->GetId(0), pa);
    grid->GetPoint(ids->GetId(1), pb);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(pa[a] - pb[a], e.branch[a], 1e-12) << k;
    if (e.b >= 0) {
      EXPECT_EQ(ids->GetId(1), e.b);
    } else {
      EXPECT_GE(ids->GetId(1), N);
      EXPECT_EQ(radius->GetTuple1(ids->GetId(1)), 0.0);  // a Glyph scaled by radius draws no sphere there
      EXPECT_EQ(id->GetTuple1(ids->GetId(1)), static_cast<double>(e.b));
    }
  }
}

// Proves: VTK's VTKHDF reader (ParaView's) reads the file as the snapshot's spheres and contact network,
// frictionless and frictional, walls included.
TEST(NetworkFile, VtkReadsTheSpheresAndTheContactNetwork) {
  test::ScratchDir dir;
  for (double mu : {0.0, 0.5}) {
    const Squeezed s = squeezed(mu);
    ASSERT_GT(s.snap->elastons.size(), 100u);
    bool wall = false;
    for (const Elaston& e : s.snap->elastons) wall = wall || e.b < 0;
    ASSERT_TRUE(wall) << "the squeezed sample touches no wall";
    const std::string path = dir.path(mu > 0 ? "frictional.vtkhdf" : "frictionless.vtkhdf");
    writeNetworkFile(path, *s.snap, NetworkFileMeta{"p00_s00", 1.0, s.kn});
    expectReadByVtk(path, *s.snap);
  }
}

// Proves: every non-empty dataset of the network file is chunked with the Fletcher32 checksum, and VTK's
// reader, given a file with a byte flipped in the energies, fails instead of showing a different energy.
TEST(NetworkFile, DatasetsCarryChecksumsThatVtkVerifies) {
  test::ScratchDir dir;
  const Squeezed s = squeezed(0.0);
  const std::string path = dir.path("network.vtkhdf"), bad = dir.path("flipped.vtkhdf");
  writeNetworkFile(path, *s.snap, NetworkFileMeta{"p00_s00", 1.0, s.kn});
  int checked = 0;
  test::StoredDataset energy;
  for (const test::StoredDataset& d : test::storedDatasets(path)) {
    if (d.elements == 0) continue;
    EXPECT_EQ(d.layout, H5D_CHUNKED) << d.path;
    EXPECT_TRUE(d.fletcher32) << d.path;
    if (d.path == "/VTKHDF/CellData/energy") energy = d;
    ++checked;
  }
  EXPECT_EQ(checked, 16) << "Points, Types, Offsets, Connectivity, three counts, 3 point and 6 cell arrays";
  ASSERT_EQ(energy.chunks.size(), 1u);
  std::vector<char> bytes = test::fileBytes(path);
  const std::size_t at = energy.chunks[0].address + 8 * 10 + 7;  // the sign and exponent of energy[10]
  bytes[at] = static_cast<char>(bytes[at] ^ 0x40);
  {
    std::ofstream out(bad, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  vtkNew<vtkHDFReader> reader;
  reader->SetFileName(bad.c_str());
  reader->Update();
  auto* grid = vtkUnstructuredGrid::SafeDownCast(reader->GetOutput());
  vtkDataArray* e = grid != nullptr ? grid->GetCellData()->GetArray("energy") : nullptr;
  if (e != nullptr && e->GetNumberOfTuples() > 10) {
    EXPECT_EQ(e->GetTuple1(10), s.snap->elastons[10].energy) << "VTK read a damaged energy";
  }
}

// Proves: a sample with no contact (one sphere far from the walls) gives a valid file with its point and
// no cells; a write into a missing folder fails naming the path and the cause, and one over an existing
// file that fails (the path is a folder's temporary name) leaves that file as it was.
TEST(NetworkFile, EmptyNetworksAndFailedWrites) {
  test::ScratchDir dir;
  Snapshot one;
  one.positions = {Vec3{1, 1, 1}};
  one.radii = {0.5};
  one.observables.box = Box{Vec3{0, 0, 0}, Vec3{4, 4, 4}};
  const std::string path = dir.path("one.vtkhdf");
  writeNetworkFile(path, one, {});
  {
    vtkNew<vtkHDFReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    auto* grid = vtkUnstructuredGrid::SafeDownCast(reader->GetOutput());
    ASSERT_NE(grid, nullptr);
    EXPECT_EQ(grid->GetNumberOfPoints(), 1);
    EXPECT_EQ(grid->GetNumberOfCells(), 0);
  }
  try {
    writeNetworkFile(dir.path("no/such/network.vtkhdf"), one, {});
    ADD_FAILURE() << "written into a missing folder";
  } catch (const PipelineError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write network file " + dir.path("no/such/network.vtkhdf")),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  const std::vector<char> before = test::fileBytes(path);
  std::filesystem::create_directory(path + ".tmp");
  Snapshot bad = one;
  bad.elastons.push_back(Elaston{});
  bad.elastons.back().a = 5;  // names a sphere the snapshot does not have
  EXPECT_THROW(writeNetworkFile(path, bad, {}), PipelineError);
  EXPECT_THROW(writeNetworkFile(path, one, {}), PipelineError);  // the temporary name is taken
  EXPECT_EQ(test::fileBytes(path), before);
}

// Proves: h5py reads the file as docs/network_vtkhdf.md shows: its example, run as written, gives the
// points, the lines and the energies of the snapshot (the energies to the bit).
TEST(NetworkFileH5py, DocumentedExampleReadsTheNetwork) {
  const std::string py = test::pythonWithH5py();
  if (py.empty()) GTEST_SKIP() << "no python3 with h5py (apt-get install python3-h5py python3-numpy)";
  test::ScratchDir dir;
  const Squeezed s = squeezed(0.0);
  const std::string path = dir.path("network.vtkhdf");
  writeNetworkFile(path, *s.snap, NetworkFileMeta{"p00_s00", 1.0, s.kn});
  std::size_t walls = 0;
  double sum = 0;
  for (const Elaston& e : s.snap->elastons) walls += e.b < 0 ? 1 : 0, sum += e.energy;
  const std::string args =
      text::format(" %zu %zu %zu %.17g", s.snap->positions.size(), s.snap->elastons.size(), walls, sum);
  const std::string log = dir.path("h5py.log");
  const std::string cmd = py + " '" ELASTON_NETWORK_H5PY_SCRIPT "' '" + path + "' '" ELASTON_NETWORK_DOC "'" +
                          args + " > '" + log + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  const std::vector<char> out = test::fileBytes(log);
  ASSERT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << cmd << "\n" << std::string(out.begin(), out.end());
}

}  // namespace
}  // namespace elaston
