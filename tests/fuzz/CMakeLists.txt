# libFuzzer targets, one per reader of outside input (docs/fuzzing.md), each a CTest entry labelled fuzz
# that runs for a bounded time from the committed seed corpus (corpus/<target>/, regression-* included).
# Built only with ELASTON_FUZZ=ON (preset "fuzz": clang, AddressSanitizer + UndefinedBehaviorSanitizer).
set(ELASTON_FUZZ_SECONDS 50 CACHE STRING "Seconds each fuzz target runs in its CTest entry")

add_custom_target(elaston_fuzz)
# name, -max_len (above the largest seed: a mutation may grow an input), mutate (ON: fuzz for
# ELASTON_FUZZ_SECONDS; OFF: replay the committed corpus only), libraries.
function(elaston_fuzz_target name max_len mutate)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(elaston_fuzz fuzz_${name})
  add_test(NAME fuzz_${name}
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:fuzz_${name}>
                   -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name}
                   -DSECONDS=${ELASTON_FUZZ_SECONDS} -DMAX_LEN=${max_len} -DMUTATE=${mutate}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  set_tests_properties(fuzz_${name} PROPERTIES
    LABELS fuzz
    TIMEOUT 300
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1:max_allocation_size_mb=1024;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
endfunction()

elaston_fuzz_target(experiment_json 4096 ON elaston_pipeline)
elaston_fuzz_target(set 512 ON elaston_pipeline)
elaston_fuzz_target(contacts_csv 8192 ON elaston_pipeline)
# The state file: libhdf5 1.10.8 itself reads out of bounds on some damaged object headers, which the
# project cannot check before it (known-crashes/state_file/, docs/state_h5.md "Damaged files"); mutation
# finds that within seconds, so CTest replays the corpus (the real files and the regression inputs of
# what the project does guard) and longer runs are by hand (docs/fuzzing.md).
elaston_fuzz_target(state_file 40000 OFF elaston_statefile hdf5::hdf5)
