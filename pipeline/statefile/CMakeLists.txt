# statefile: the complete engine state <-> samples/<id>/state.h5 (layout: docs/state_h5.md).
# HDF5 stays PRIVATE: users include "pipeline/statefile/state_file.h", which names no HDF5 type, and the engine
# never sees HDF5 (tests/layering).
# state_file.cpp: the state file; network_file.cpp: the network file; hdf5_io.cpp: the HDF5 plumbing both
# share (session, checked dataset layout, atomic write, reader); state_fields.h: the state's field lists;
# hdf5_guard.cpp: checks on a file's bytes before HDF5 reads it.
add_library(elaston_statefile STATIC state_file.cpp network_file.cpp hdf5_io.cpp hdf5_guard.cpp)
target_include_directories(elaston_statefile PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(elaston_statefile
  PUBLIC elaston_engine
  PRIVATE hdf5::hdf5_cpp hdf5::hdf5 elaston_warnings)
target_compile_definitions(elaston_statefile PRIVATE ELASTON_VERSION="${PROJECT_VERSION}")
