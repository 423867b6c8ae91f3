#pragma once
// HDF5 helpers for the state-file and network-file tests: what a written file's datasets are and how
// they are stored (filters, chunks and where those chunks lie in the file), read with HDF5's C API.

#include <H5Cpp.h>

#include <cstdint>
#include <string>
#include <vector>

namespace elaston::test {

/// How one dataset of a file is stored.
struct StoredDataset {
  std::string path;      ///< e.g. "/spheres/position"
  hsize_t elements = 0;  ///< number of values
  H5D_layout_t layout = H5D_LAYOUT_ERROR;
  bool fletcher32 = false;
  std::vector<hsize_t> chunkDims;  ///< empty unless chunked
  struct Chunk {
    haddr_t address = 0;  ///< byte offset in the file
    hsize_t size = 0;     ///< bytes stored (data and checksum)
  };
  std::vector<Chunk> chunks;
};

namespace detail {
/// The paths of the datasets below group `g` (at `path`), depth first in name order.
inline void collectDatasets(const H5::Group& g, const std::string& path, std::vector<std::string>& out) {
  for (hsize_t k = 0; k < g.getNumObjs(); ++k) {
    const std::string name = g.getObjnameByIdx(k);
    const std::string sub = path == "/" ? "/" + name : path + "/" + name;
    const H5O_type_t type = g.childObjType(name);
    if (type == H5O_TYPE_DATASET) out.push_back(sub);
    if (type == H5O_TYPE_GROUP) collectDatasets(g.openGroup(name), sub, out);
  }
}
}  // namespace detail

/// Every dataset of the HDF5 file at `file`, in name order, with its storage.
inline std::vector<StoredDataset> storedDatasets(const std::string& file) {
  H5::Exception::dontPrint();
  const H5::H5File f(file, H5F_ACC_RDONLY);
  std::vector<std::string> names;
  detail::collectDatasets(f.openGroup("/"), "/", names);
  std::vector<StoredDataset> out;
  for (const std::string& n : names) {
    const H5::DataSet d = f.openDataSet(n);
    StoredDataset s;
    s.path = n;
    s.elements = static_cast<hsize_t>(d.getSpace().getSimpleExtentNpoints());
    const H5::DSetCreatPropList p = d.getCreatePlist();
    s.layout = p.getLayout();
    for (int k = 0; k < p.getNfilters(); ++k) {
      unsigned flags = 0, config = 0;
      std::size_t nValues = 0;
      char name[64];
      if (H5Pget_filter2(p.getId(), static_cast<unsigned>(k), &flags, &nValues, nullptr, sizeof name, name,
                         &config) == H5Z_FILTER_FLETCHER32)
        s.fletcher32 = true;
    }
    if (s.layout == H5D_CHUNKED) {
      s.chunkDims.resize(static_cast<std::size_t>(p.getChunk(0, nullptr)));
      p.getChunk(static_cast<int>(s.chunkDims.size()), s.chunkDims.data());
      const H5::DataSpace space = d.getSpace();  // HDF5 1.10 does not take H5S_ALL here
      hsize_t count = 0;
      H5Dget_num_chunks(d.getId(), space.getId(), &count);
      for (hsize_t k = 0; k < count; ++k) {
        std::vector<hsize_t> offset(s.chunkDims.size());
        unsigned mask = 0;
        StoredDataset::Chunk c;
        H5Dget_chunk_info(d.getId(), space.getId(), k, offset.data(), &mask, &c.address, &c.size);
        s.chunks.push_back(c);
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace elaston::test
