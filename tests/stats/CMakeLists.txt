# Stats tests: physics and statistics of the elaston laws and fits. Each executable is registered with
# CTest through gtest_discover_tests and labelled "stats"; executables whose tests take more than ~10 s
# are labelled "slow" as well. All randomness comes from fixed seeds (deterministic).
function(elaston_stats_test name)
  cmake_parse_arguments(ARG "SLOW" "" "" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE elaston_stats elaston_warnings GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(ARG_SLOW)
    set(labels "stats;slow")
  else()
    set(labels "stats")
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()

elaston_stats_test(test_polylog)
elaston_stats_test(test_distributions)
elaston_stats_test(test_sampling)
elaston_stats_test(test_be_likelihood)
# White-box test of an internal header.
target_include_directories(test_be_likelihood PRIVATE ${PROJECT_SOURCE_DIR}/stats/src)
elaston_stats_test(test_histogram)
elaston_stats_test(test_ml_fit)
# 100 repeats x 1e5 energies per parameter set (~3-5 s each): labelled slow.
elaston_stats_test(test_recovery SLOW)
elaston_stats_test(test_histogram_fit)
