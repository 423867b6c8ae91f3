// main() for render tests without widgets: gives the process an X server (re-executing it under
// xvfb-run when there is none), except when CTest only lists the tests.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include "elaston/view3d/display.h"

#include "support/qt_tsan_options.h"

int main(int argc, char** argv) {
  bool listing = false;
  for (int i = 1; i < argc; ++i) listing = listing || std::strncmp(argv[i], "--gtest_list_tests", 18) == 0;
  if (!listing && !elaston::view3d::reexecUnderXvfbIfNeeded(argc, argv)) {
    std::fprintf(stderr, "no X display and no working xvfb-run: these tests render with VTK and need one\n");
    return 1;
  }
  ::testing::InitGoogleTest(&argc, argv);
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  return RUN_ALL_TESTS();
}
