# statefile: the complete engine state <-> samples/<id>/state.h5 (layout: docs/state_h5.md).
# HDF5 stays PRIVATE: users include "statefile/state_file.h", which names no HDF5 type, and the engine
# never sees HDF5 (tests/layering).
add_library(elaston_statefile STATIC state_file.cpp)
target_include_directories(elaston_statefile PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(elaston_statefile
  PUBLIC elaston_engine
  PRIVATE hdf5::hdf5_cpp hdf5::hdf5 elaston_warnings)
target_compile_definitions(elaston_statefile PRIVATE ELASTON_VERSION="${PROJECT_VERSION}")
