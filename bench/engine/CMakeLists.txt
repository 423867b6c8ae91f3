# Timed headless benchmark of the engine (prints its figures; never a pass/fail on time).
add_executable(bench_engine bench_engine.cpp)
target_link_libraries(bench_engine PRIVATE elaston_engine elaston_parallel elaston_warnings)
if(ELASTON_BUILD_TESTS)
  # Smoke run: the benchmark itself must keep working (tiny sizes, no timing judged).
  add_test(NAME bench.engine.smoke COMMAND bench_engine --smoke)
  set_tests_properties(bench.engine.smoke PROPERTIES LABELS "engine;slow" TIMEOUT 600)
endif()
