// Checks made on a file's bytes before HDF5 reads it, for damage on which libhdf5 itself does not stop
// (docs/state_h5.md, "Damaged files"): the library is not hardened against damaged files, and some damage
// makes it loop forever instead of failing.
#pragma once

#include <optional>
#include <string>

namespace elaston::pipeline {

/// What is wrong with a global heap collection of the HDF5 file at `path`, or nullopt. libhdf5 1.10
/// loops forever on a collection holding a free-space object of size 0 (zeroed bytes, or a collection
/// running past the end of the file, which reads as zeros), and reads past a collection whose object
/// runs beyond it; both are refused here. The variable-length string attributes (experiment_json,
/// sample_id, ...) live in these collections. A local heap claiming more bytes than the file holds is
/// refused too (libhdf5 allocates and clears them before it finds out).
std::optional<std::string> damagedGlobalHeap(const std::string& path);

}  // namespace elaston::pipeline
