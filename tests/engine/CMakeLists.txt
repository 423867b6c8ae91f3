# Engine tests: the physics of the DEM against closed forms and conservation laws, the sample builder,
# determinism, hard cases and input validation. Each executable is registered with CTest through
# gtest_discover_tests and labelled "engine"; executables whose tests take more than ~10 s (Release)
# are labelled "slow" as well. All randomness comes from fixed seeds.
function(elaston_engine_test name)
  cmake_parse_arguments(ARG "SLOW" "" "" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE elaston_engine elaston_parallel elaston_warnings GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} PROPERTIES LABELS "engine" DISCOVERY_TIMEOUT 60)
  if(ARG_SLOW)
    # gtest_discover_tests re-splits its PROPERTIES, so a label list "engine;slow" cannot pass through it
    # (it became LABELS engine plus a property named slow). It records the discovered names in
    # ${name}_TESTS; this ctest include file, read after the discovery's own, sets both labels on them.
    set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
    file(WRITE ${labels_file}
         "if(DEFINED ${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"engine;slow\")\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
  endif()
endfunction()

elaston_engine_test(test_sample)
elaston_engine_test(test_two_spheres)
elaston_engine_test(test_conservation)
elaston_engine_test(test_energy_drift SLOW)
elaston_engine_test(test_relaxation)
elaston_engine_test(test_determinism)
elaston_engine_test(test_hard_cases)
elaston_engine_test(test_validation)
elaston_engine_test(test_friction)
elaston_engine_test(test_observables)
elaston_engine_test(test_contact_law)
# White-box: the pair kernels against the contact law (need the engine's private header forces.h). Their
# references are compiled with the engine's floating-point flags (no fused multiply-add), so that a
# bit-for-bit comparison compares the law and not the compiler's contractions.
foreach(kernel_test test_pair_kernel test_frictional_kernel)
  elaston_engine_test(${kernel_test})
  target_include_directories(${kernel_test} PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
  target_link_libraries(${kernel_test} PRIVATE elaston_fastmath)
endforeach()
elaston_engine_test(test_tangential_law)
# Golden reference files: the committed packings of golden/ with their forces, stress and energies
# (ELASTON_REGENERATE_GOLDEN=1 rewrites them there, see test_golden.cpp).
elaston_engine_test(test_golden)
target_compile_definitions(test_golden PRIVATE ELASTON_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
elaston_engine_test(test_triaxial)
