# libFuzzer targets, one per reader of outside input (docs/fuzzing.md), each a CTest entry labelled fuzz
# that runs a fixed number of inputs from the committed seed corpus (corpus/<target>/, regression-*
# included) with seed 1, so that a run does the same work on a fast machine as on a slow one.
# Built only with ELASTON_FUZZ=ON (preset "fuzz": clang, AddressSanitizer + UndefinedBehaviorSanitizer).
set(ELASTON_FUZZ_SECONDS 240 CACHE STRING "At most this many seconds per fuzz target's CTest entry")
set(ELASTON_FUZZ_SCALE 1 CACHE STRING "Multiplies the number of inputs each fuzz target's CTest entry runs")

add_custom_target(elaston_fuzz)
# name, -max_len (above the largest seed: a mutation may grow an input), runs (inputs to execute, about
# 50 s on a two-core machine of this project's kind; 0: replay the committed corpus only, no mutation),
# libraries. corpus/<name>_replay/, when
# there, is replayed (each input once, not mutated) before the run.
function(elaston_fuzz_target name max_len runs)
  math(EXPR runs "${runs} * ${ELASTON_FUZZ_SCALE}")
  set(replay "")
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}_replay)
    set(replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}_replay)
  endif()
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(elaston_fuzz fuzz_${name})
  add_test(NAME fuzz_${name}
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:fuzz_${name}>
                   -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name}
                   -DSECONDS=${ELASTON_FUZZ_SECONDS} -DMAX_LEN=${max_len} -DRUNS=${runs}
                   -DREPLAY=${replay}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  set_tests_properties(fuzz_${name} PROPERTIES
    LABELS fuzz
    TIMEOUT 300
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1:max_allocation_size_mb=1024;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
endfunction()

elaston_fuzz_target(experiment_json 4096 400000 elaston_pipeline)
elaston_fuzz_target(set 512 15000 elaston_pipeline)
elaston_fuzz_target(contacts_csv 8192 80000 elaston_pipeline)
# The state file: mutated from format_version 2 files only (checksummed object headers: a damaged header
# is refused before libhdf5 parses its messages). libhdf5 1.10.8 reads out of bounds on some damaged
# object headers of format_version 1 files (no checksums; known-crashes/state_file/, docs/state_h5.md
# "Damaged files"), which mutation finds within seconds: those files and the regression inputs made from
# them are in corpus/state_file_replay/, replayed only.
elaston_fuzz_target(state_file 40000 10000 elaston_statefile hdf5::hdf5)
