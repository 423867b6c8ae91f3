# Benchmarks print their figures; they are never timed unit tests (DEVELOPERS.md).
if(NOT ELASTON_STATS_ONLY)
  add_subdirectory(engine)
endif()
add_subdirectory(stats)
