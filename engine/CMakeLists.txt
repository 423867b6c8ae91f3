# The DEM library: C++20 and Eigen only (no Qt, VTK, GSL or HDF5), owns no threads.
add_library(elaston_engine STATIC
  src/params.cpp
  src/sample.cpp
  src/neighbors.cpp
  src/forces.cpp
  src/simulation.cpp
  src/step.cpp
  src/walls.cpp
  src/fire.cpp
  src/run.cpp
  src/observables.cpp)
add_library(elaston::engine ALIAS elaston_engine)
target_include_directories(elaston_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(elaston_engine PUBLIC Eigen3::Eigen elaston_text PRIVATE elaston_warnings elaston_fastmath)
set_target_properties(elaston_engine PROPERTIES POSITION_INDEPENDENT_CODE ON)
