# Benchmarks print their figures; they are never timed unit tests (DEVELOPERS.md).
if(NOT ELASTON_STATS_ONLY)
  add_subdirectory(engine)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/stats/CMakeLists.txt) # TEMP: bench/stats is being written
  add_subdirectory(stats)
endif()
