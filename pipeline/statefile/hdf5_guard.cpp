#include "pipeline/statefile/hdf5_guard.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string_view>

namespace elaston::pipeline {

namespace {
std::uint64_t littleEndian(const unsigned char* p, std::size_t bytes) {
  std::uint64_t v = 0;
  for (std::size_t k = bytes; k-- > 0;) v = (v << 8) | p[k];
  return v;
}

struct Superblock {
  std::size_t at = 0;       ///< where it is (0, 512, 1024, ...): the base of the file's addresses
  std::size_t offsets = 0;  ///< "size of offsets", bytes
  std::size_t lengths = 0;  ///< "size of lengths", bytes; 0 when there is no superblock
};

/// The superblock's sizes (HDF5 format spec, superblock versions 0 to 3); lengths = 0 when there is no
/// superblock at 0, 512, 1024, ... (then HDF5 refuses the file itself).
Superblock superblock(std::string_view f) {
  static constexpr std::string_view kSignature("\x89HDF\r\n\x1a\n", 8);
  for (std::size_t at = 0; at + 16 <= f.size(); at = at ? 2 * at : 512) {
    if (f.substr(at, 8) != kSignature) continue;
    const auto* p = reinterpret_cast<const unsigned char*>(f.data() + at);
    const bool v01 = p[8] <= 1;
    return {at, v01 ? p[13] : p[9], v01 ? p[14] : p[10]};
  }
  return {};
}
}  // namespace

std::optional<std::string> damagedGlobalHeap(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const std::string_view f(bytes);
  const Superblock sb = superblock(f);
  const std::size_t L = sb.lengths, O = sb.offsets;
  if ((L != 2 && L != 4 && L != 8) || (O != 2 && O != 4 && O != 8))
    return std::nullopt;  // HDF5 refuses such a superblock itself
  const auto* data = reinterpret_cast<const unsigned char*>(f.data());
  // A collection: "GCOL", version 1, 3 reserved zero bytes, its size (L bytes, header included); then
  // objects: index (2 bytes), reference count (2), reserved (4), size (L), the data padded to 8 bytes.
  // Index 0 is the free space, whose size counts its header. As libhdf5 walks them (H5HG cache).
  const std::size_t header = 8 + L, objectHeader = 8 + L;
  for (std::size_t at = f.find("GCOL\x01", 0, 5); at != std::string_view::npos;
       at = f.find("GCOL\x01", at + 1, 5)) {
    if (at + header > f.size() || data[at + 5] || data[at + 6] || data[at + 7]) continue;
    const std::uint64_t size = littleEndian(data + at + 8, L);
    const std::string where = "the global heap collection at byte " + std::to_string(at);
    if (size < header) return where + " is smaller than its own header";
    if (size > f.size() - at)
      return where + " runs past the end of the file (" + std::to_string(size) + " bytes)";
    std::uint64_t p = header;
    while (p < size) {
      if (p + objectHeader > size) break;  // a remainder too small for an object: free space
      const unsigned index = static_cast<unsigned>(littleEndian(data + at + p, 2));
      const std::uint64_t objectSize = littleEndian(data + at + p + 8, L);
      const std::uint64_t left = size - p;
      const std::uint64_t need = index == 0 ? objectSize : objectHeader + ((objectSize + 7) / 8) * 8;
      if (need == 0 || need > left || (index != 0 && objectSize > left))
        return where + " holds an object (index " + std::to_string(index) + ", " +
               std::to_string(objectSize) + " bytes) that does not fit it";
      p += need;
    }
  }
  // A local heap (the names of a group's members): "HEAP", version 0, 3 reserved zero bytes, the data
  // segment's size (L bytes), the offset of its first free block (L; 1: none), the segment's address (O).
  // libhdf5 allocates and clears the segment before checking it against the file (a damaged size of
  // gigabytes takes minutes and the memory), and follows the free list, each block (next offset, size)
  // in the segment, without noticing a cycle (then it allocates until the memory is gone).
  for (std::size_t at = f.find("HEAP\x00", 0, 5); at != std::string_view::npos;
       at = f.find("HEAP\x00", at + 1, 5)) {
    if (at + 8 + L > f.size() || data[at + 5] || data[at + 6] || data[at + 7]) continue;
    const std::uint64_t size = littleEndian(data + at + 8, L);
    if (size > f.size())
      return "the local heap at byte " + std::to_string(at) + " claims " + std::to_string(size) +
             " bytes, more than the file's " + std::to_string(f.size());
    if (at + 8 + 2 * L + O > f.size()) continue;
    const std::uint64_t segment = sb.at + littleEndian(data + at + 8 + 2 * L, O);
    std::uint64_t free = littleEndian(data + at + 8 + L, L);
    // Each free block takes at least 2 L bytes of the segment: more blocks than that is a cycle.
    for (std::uint64_t blocks = 0; free != 1; ++blocks) {
      if (free >= size || blocks > size / (2 * L) || segment > f.size() || free + 2 * L > f.size() - segment)
        break;  // out of the segment or the file: HDF5 refuses that itself
      free = littleEndian(data + segment + free, L);
      if (free != 1 && blocks == size / (2 * L))
        return "the free list of the local heap at byte " + std::to_string(at) + " loops";
    }
  }
  return std::nullopt;
}

}  // namespace elaston::pipeline
