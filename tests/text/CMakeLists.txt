# The C-locale number texts (engine/text): formatting equals printf in the C locale, parsing refuses
# what is not a C number, and neither depends on the process's locale. Labelled "engine" (the bottom layer).
add_executable(test_text_numbers test_text_numbers.cpp)
target_link_libraries(test_text_numbers PRIVATE elaston_text elaston_warnings GTest::gtest_main)
gtest_discover_tests(test_text_numbers PROPERTIES LABELS "engine" DISCOVERY_TIMEOUT 60)
