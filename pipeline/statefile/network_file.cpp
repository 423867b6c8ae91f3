// The network file (layout: docs/network_vtkhdf.md): a snapshot's spheres and contact network as a
// VTKHDF 1.0 UnstructuredGrid, every dataset with a Fletcher32 checksum (hdf5_io.h).
#include <H5Cpp.h>

#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/statefile/hdf5_io.h"
#include "pipeline/statefile/state_file.h"

#ifndef ELASTON_VERSION
#error "ELASTON_VERSION must be defined by the build (pipeline/statefile/CMakeLists.txt)"
#endif

namespace elaston::pipeline {

namespace {

using namespace h5;  // NOLINT: the HDF5 plumbing of this library

/// /elaston's format_version: 2 since the datasets carry Fletcher32 checksums (version 1 had none).
constexpr std::int32_t kNetworkFormatVersion = 2;

}  // namespace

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
  writeAtomically(path, prefix, [&](H5::H5File& f) {
    // VTKHDF 1.0, an UnstructuredGrid in one piece (docs/network_vtkhdf.md).
    H5::Group v = createGroup(f, "VTKHDF");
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
    H5::Group pd = createGroup(v, "PointData");
    putVector(pd, "radius", radius);
    putVector(pd, "id", pointId);
    putVector(pd, "contacts", contacts);
    H5::Group cd = createGroup(v, "CellData");
    putVector(cd, "normal_force", normalForce);
    putVector(cd, "tangential_force", tangentialForce);
    putVector(cd, "energy", energy);
    putVector(cd, "overlap", overlap);
    putVector(cd, "body_a", bodyA);
    putVector(cd, "body_b", bodyB);
    // Outside /VTKHDF (ignored by VTK's reader): what the file is and where it came from.
    H5::Group m = createGroup(f, "elaston");
    putString(m, "format", "elaston-network");
    putScalar(m, "format_version", kNetworkFormatVersion);
    putString(m, "program_version", ELASTON_VERSION);
    putString(m, "sample_id", meta.sampleId);
    putScalar(m, "pressure", meta.pressure);
    putScalar(m, "kn", meta.kn);
    putScalar(m, "spheres", N);
    putAttrArray(m, "box_lo", &snap.observables.box.lo.x, 3);
    putAttrArray(m, "box_hi", &snap.observables.box.hi.x, 3);
  });
}

}  // namespace elaston::pipeline
