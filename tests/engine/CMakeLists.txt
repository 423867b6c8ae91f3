# Engine tests: the physics of the DEM against closed forms and conservation laws, the sample builder,
# determinism, hard cases and input validation. Each executable is registered with CTest through
# gtest_discover_tests and labelled "engine"; executables whose tests take more than ~10 s (Release)
# are labelled "slow" as well. All randomness comes from fixed seeds.
function(elaston_engine_test name)
  cmake_parse_arguments(ARG "SLOW" "" "" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE elaston_engine elaston_parallel elaston_warnings GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(ARG_SLOW)
    set(labels "engine;slow")
  else()
    set(labels "engine")
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()

elaston_engine_test(test_sample)
elaston_engine_test(test_two_spheres)
elaston_engine_test(test_conservation)
elaston_engine_test(test_energy_drift SLOW)
elaston_engine_test(test_relaxation)
