// GoogleTest main for the chart tests: a QApplication on the offscreen platform unless one is chosen.
#include <gtest/gtest.h>

#include <QApplication>
#include <cstdlib>

#include "support/qt_tsan_options.h"

int main(int argc, char** argv) {
  if (std::getenv("QT_QPA_PLATFORM") == nullptr) setenv("QT_QPA_PLATFORM", "offscreen", 1);
  QApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
