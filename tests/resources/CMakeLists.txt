# The presets read from resources/presets (compiled in) against the experiments the code-built presets gave
# (golden/, captured before the move), and the files of resources/presets/ against the compiled-in ones.
# Label "app".
add_executable(test_presets test_presets.cpp)
target_link_libraries(test_presets PRIVATE elaston_pipeline elaston_warnings GTest::gtest_main)
target_compile_definitions(test_presets PRIVATE ELASTON_PRESET_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
                                                ELASTON_PRESETS_SOURCE_DIR="${PROJECT_SOURCE_DIR}/resources/presets")
gtest_discover_tests(test_presets PROPERTIES LABELS "app" DISCOVERY_TIMEOUT 60)
