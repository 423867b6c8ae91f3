# Benchmarks print their figures: speed targets are judged here, never by timed unit tests (a loaded
# machine would fail them).
if(NOT ELASTON_STATS_ONLY)
  add_subdirectory(engine)
  foreach(dir pipeline view3d gui peers)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()
add_subdirectory(stats)
