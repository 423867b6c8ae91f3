// libFuzzer target: the state-file reader (readStateFile, what `elaston run --from STATE.h5` and the
// window's File > Open load; HDF5). The input bytes are written to a file and loaded; a state that loads is
// then made into a simulation (simulationFromState) and its snapshot taken, as --from and the 3D view do.
// Properties: the file loads or PipelineError is thrown (nothing else, no crash, no sanitizer report), and
// either way no HDF5 object is left open (an open file would keep HDF5's cache of it: the next file read
// from the same path would then be taken for the old one).
#include <H5Fpublic.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_support.h"
#include "pipeline/statefile/state_file.h"

using namespace elaston::pipeline;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = elaston::fuzz::writeInput("state.h5", data, size);
  try {
    const LoadedState loaded = readStateFile(path);
    const auto sim = simulationFromState(loaded.state);
    (void)sim->snapshot();
  } catch (const PipelineError& e) {
    if (std::getenv("ELASTON_FUZZ_VERBOSE")) std::fprintf(stderr, "refused: %s\n", e.what());
  }
  // Files, groups, datasets and attributes (not datatypes: the HDF5 C++ library keeps its predefined
  // types open for the life of the process).
  const unsigned types = H5F_OBJ_FILE | H5F_OBJ_GROUP | H5F_OBJ_DATASET | H5F_OBJ_ATTR;
  const auto open = H5Fget_obj_count(H5F_OBJ_ALL, types);
  ELASTON_FUZZ_ASSERT(open == 0, std::to_string(open) + " HDF5 objects left open by readStateFile");
  return 0;
}
