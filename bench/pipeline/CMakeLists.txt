# Pipeline benchmarks: a timed run of the paper study (paper_sweep.sh, by hand: minutes) and a smoke run of
# the speed-against-error study registered with CTest.
add_test(NAME bench.pipeline.speed_study.smoke
         COMMAND $<TARGET_FILE:elaston> speed-study --preset quick --samples 1 --jobs 2
                 --out ${CMAKE_CURRENT_BINARY_DIR}/speed_smoke)
set_tests_properties(bench.pipeline.speed_study.smoke PROPERTIES LABELS "app;slow" ENVIRONMENT
                     "QT_QPA_PLATFORM=offscreen" PASS_REGULAR_EXPRESSION "wrote .*speed_error.csv")
