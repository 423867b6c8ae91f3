# Stats tests: physics and statistics of the elaston laws and fits. Each executable is registered with
# CTest through gtest_discover_tests and labelled "stats"; executables whose tests take more than ~10 s
# are labelled "slow" as well. All randomness comes from fixed seeds (deterministic).
function(elaston_stats_test name)
  cmake_parse_arguments(ARG "SLOW" "" "" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE elaston_stats elaston_warnings GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} PROPERTIES LABELS "stats" DISCOVERY_TIMEOUT 60)
  if(ARG_SLOW)
    # gtest_discover_tests re-splits its PROPERTIES, so a label list "stats;slow" cannot pass through it.
    # It does record the discovered names in ${name}_TESTS; this ctest include file, read after the
    # discovery's own, sets both labels on them.
    set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
    file(WRITE ${labels_file}
         "if(DEFINED ${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"stats;slow\")\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
  endif()
endfunction()

elaston_stats_test(test_polylog)
elaston_stats_test(test_distributions)
elaston_stats_test(test_fitted_law)
elaston_stats_test(test_sampling)
elaston_stats_test(test_be_likelihood)
# White-box test of an internal header.
target_include_directories(test_be_likelihood PRIVATE ${PROJECT_SOURCE_DIR}/stats/src)
elaston_stats_test(test_histogram)
elaston_stats_test(test_ml_fit)
# 100 repeats x 1e5 energies per parameter set (~3-5 s each): labelled slow.
elaston_stats_test(test_recovery SLOW)
elaston_stats_test(test_histogram_fit)
elaston_stats_test(test_model_comparison)
elaston_stats_test(test_bootstrap)
elaston_stats_test(test_tail_fit)
elaston_stats_test(test_ensemble)
elaston_stats_test(test_bad_input)
# The rival force laws in f = F/<F> and their comparison with BE and MB.
elaston_stats_test(test_force_laws)
elaston_stats_test(test_force_law_sampling)
elaston_stats_test(test_force_law_fit)
elaston_stats_test(test_format)
elaston_stats_test(test_force_law_recovery)
elaston_stats_test(test_force_law_comparison)
