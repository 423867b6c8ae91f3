# Timed headless benchmark of the engine (prints its figures; never a pass/fail on time).
add_executable(bench_engine bench_engine.cpp)
target_link_libraries(bench_engine PRIVATE elaston_engine elaston_parallel elaston_warnings)
# Where the steps of a low-pressure relaxation go, and whether its states are minima (the target: 1000
# spheres at static equilibrium within 1 s down to p R / Kn = 1e-5; docs/performance.md).
add_executable(bench_low_pressure bench_low_pressure.cpp)
target_link_libraries(bench_low_pressure PRIVATE elaston_engine elaston_warnings)
if(ELASTON_BUILD_TESTS)
  # Smoke run: the benchmark itself must keep working (tiny sizes, no timing judged).
  add_test(NAME bench.engine.smoke COMMAND bench_engine --smoke)
  set_tests_properties(bench.engine.smoke PROPERTIES LABELS "engine;slow" TIMEOUT 600)
  add_test(NAME bench.engine.low_pressure_smoke COMMAND bench_low_pressure --smoke)
  set_tests_properties(bench.engine.low_pressure_smoke PROPERTIES LABELS "engine;slow" TIMEOUT 600)
endif()
