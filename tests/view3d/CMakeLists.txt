# Tests of the 3D view (widgets/view3d). Labelled "gui;render". The ones that render need an X server:
# their main() re-executes them under xvfb-run when there is no DISPLAY (scripts/test.sh also runs all
# of ctest under xvfb-run when there is none), so they run the same from ctest, by hand or in CI.
# Listing the tests (--gtest_list_tests) touches no display either.
if(NOT TARGET elaston_view3d)
  return()
endif()

function(elaston_view3d_test name main)
  cmake_parse_arguments(ARG "RENDERS" "" "" ${ARGN})
  add_executable(${name} ${name}.cpp ${main})
  target_link_libraries(${name} PRIVATE elaston_view3d elaston_engine elaston_warnings Qt6::Gui Qt6::Widgets
                                        Qt6::Test GTest::gtest)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  # Under ThreadSanitizer: Qt's and Mesa's own hand-overs are not seen (tests/support/qt_tsan_options.h).
  target_compile_definitions(${name} PRIVATE ELASTON_TSAN_SUPPRESSIONS="${PROJECT_SOURCE_DIR}/tests/gui/tsan.supp")
  # Tests found in the source at configure time (gtest_add_tests): plain add_test calls, so the two
  # labels stay a list (gtest_discover_tests flattens "gui;render" on its way to the generated script).
  gtest_add_tests(TARGET ${name} SOURCES ${name}.cpp TEST_LIST cases)
  set_tests_properties(${cases} PROPERTIES LABELS "gui;render" TIMEOUT 300)
  # Under AddressSanitizer the GL driver (Mesa, unloaded at exit: frames of an "<unknown module>" that
  # no suppression can name) and D-Bus leak a few hundred bytes; leak checking is left to the tests
  # that do not render. Every other ASan and UBSan check stays on.
  if(ARG_RENDERS AND CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
    set_tests_properties(${cases} PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  endif()
endfunction()

elaston_view3d_test(test_view3d_network network_main.cpp)
elaston_view3d_test(test_view3d_headless headless_main.cpp RENDERS)
elaston_view3d_test(test_view3d_widget gui_main.cpp RENDERS)

# Debian's VTK Qt module is built against Qt5; nothing of ours may load Qt5 next to Qt6.
add_test(NAME view3d.no_qt5
         COMMAND sh -c "ldd \"$1\" \"$2\" | grep -i 'libQt5' && exit 1; ldd \"$1\" | grep -q 'libQt6Widgets' || exit 2"
                 sh $<TARGET_FILE:test_view3d_widget> $<TARGET_FILE:test_view3d_headless>)
set_tests_properties(view3d.no_qt5 PROPERTIES LABELS "gui;render")
