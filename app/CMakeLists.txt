# The programs, on top of every other layer: `elaston` (program/: main and the command line) and the
# engine's demo (demo/).
add_executable(elaston_demo demo/engine_demo.cpp)
target_link_libraries(elaston_demo PRIVATE elaston_engine elaston_parallel elaston_warnings)

add_subdirectory(program)
