# bench_stats: figures for the statistics library (printed by Google Benchmark, never asserted).
# Target: the maximum-likelihood BE fit of 1e6 energies in under 1 s on one core.
if(benchmark_FOUND)
  add_executable(bench_stats bench_stats.cpp)
  target_link_libraries(bench_stats PRIVATE elaston_stats elaston_warnings benchmark::benchmark)
endif()
