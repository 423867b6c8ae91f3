// main() for the widget tests: an X server (re-executing under xvfb-run when there is none), the
// surface format and GL integration VTK needs, then the QApplication. Listing tests touches none.
#include <gtest/gtest.h>

#include <QApplication>
#include <cstdio>
#include <cstring>

#include "elaston/view3d/display.h"
#include "elaston/view3d/force_network_view.h"

#include "support/qt_tsan_options.h"

int main(int argc, char** argv) {
  bool listing = false;
  for (int i = 1; i < argc; ++i) listing = listing || std::strncmp(argv[i], "--gtest_list_tests", 18) == 0;
  // Before InitGoogleTest, which strips the --gtest_ flags a re-executed process must see again.
  if (!listing && !elaston::view3d::reexecUnderXvfbIfNeeded(argc, argv)) {
    std::fprintf(stderr,
                 "no X display and no working xvfb-run: these tests show a VTK widget and need one\n");
    return 1;
  }
  ::testing::InitGoogleTest(&argc, argv);
  if (listing) return RUN_ALL_TESTS();
  elaston::view3d::ForceNetworkView::prepareApplication();
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}
