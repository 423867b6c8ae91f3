# Frames per second of the 3D view at 1280 x 800 (prints its figures; never a pass/fail on time).
# It renders, so it needs an X server: it re-executes itself under xvfb-run when there is none.
if(NOT TARGET elaston_view3d)
  return()
endif()
add_executable(bench_view3d bench_view3d.cpp)
target_link_libraries(bench_view3d PRIVATE elaston_view3d elaston_engine elaston_warnings Qt6::Widgets Qt6::Test)
# The synthetic lattice scenes are the tests' own (tests/view3d/scenes.h).
target_include_directories(bench_view3d PRIVATE ${PROJECT_SOURCE_DIR}/tests/view3d)
if(ELASTON_BUILD_TESTS)
  add_test(NAME bench.view3d.smoke COMMAND bench_view3d --smoke)
  set_tests_properties(bench.view3d.smoke PROPERTIES LABELS "render;slow" TIMEOUT 300)
endif()
