# The pipeline and the programs (DEVELOPERS.md layering: engine <- stats <- app libraries <- widgets <-
# the `elaston` program in app/program).
add_library(elaston_parallel STATIC parallel/thread_pool.cpp)
target_include_directories(elaston_parallel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(elaston_parallel PUBLIC elaston_engine Threads::Threads PRIVATE elaston_warnings)

add_executable(elaston_demo demo/engine_demo.cpp)
target_link_libraries(elaston_demo PRIVATE elaston_engine elaston_parallel elaston_warnings)

# Plain-data contracts between the pipeline and the widgets that draw for it (figure_spec.h).
add_library(elaston_pipeline_spec INTERFACE)
target_include_directories(elaston_pipeline_spec INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# statefile: engine state <-> samples/<id>/state.h5 (HDF5). pipeline: experiments, runs, sweeps,
# exporters, the report (Qt Core only, no widgets).
foreach(dir statefile pipeline)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
