# Chart tests (widgets/charts): the QtCharts figure renderer and the live charts. They need a QApplication
# but no display: QT_QPA_PLATFORM=offscreen (set here for CTest, and by the test main when unset).
function(elaston_charts_test name)
  add_executable(${name} ${name}.cpp charts_test_main.cpp)
  target_link_libraries(${name} PRIVATE elaston_charts Qt6::Svg elaston_warnings GTest::gtest)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  # Under ThreadSanitizer: Qt's and Mesa's own hand-overs are not seen (tests/support/qt_tsan_options.h).
  target_compile_definitions(${name} PRIVATE ELASTON_TSAN_SUPPRESSIONS="${PROJECT_SOURCE_DIR}/tests/gui/tsan.supp")
  gtest_discover_tests(${name}
    PROPERTIES LABELS "gui" ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
    DISCOVERY_TIMEOUT 60)
endfunction()

elaston_charts_test(test_chart_style)
elaston_charts_test(test_figure_chart)
elaston_charts_test(test_figure_renderer)
elaston_charts_test(test_histogram_chart)
elaston_charts_test(test_fit_table)
elaston_charts_test(test_sweep_chart)
