# The workbench window timed under Xvfb (prints its figures; never a pass/fail on time, and no CTest entry:
# run by hand, docs/performance.md). It renders, so it needs an X server: it re-executes itself under
# xvfb-run when there is none.
if(NOT TARGET elaston_window)
  return()
endif()
add_executable(bench_gui bench_gui.cpp)
target_link_libraries(bench_gui PRIVATE elaston_window elaston_warnings Qt6::Widgets Qt6::Test)
# The synthetic energies of the chart tests (tests/charts/charts_test_data.h).
target_include_directories(bench_gui PRIVATE ${PROJECT_SOURCE_DIR}/tests/charts)
