cmake_minimum_required(VERSION 3.25)
project(ElastonWorkbench VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ELASTON_WERROR "Treat warnings as errors" OFF)
option(ELASTON_BUILD_TESTS "Build the tests" ON)
option(ELASTON_BUILD_BENCH "Build the benchmarks" ON)
# OFF: no window and no 3D view, hence no VTK, OpenGL or X11 (cluster nodes). The engine, stats, the pipeline,
# the figures (Qt Widgets, Charts and Svg draw offscreen) and the `elaston` command stay.
option(ELASTON_GUI "Build the window and the 3D view (VTK, OpenGL, X11)" ON)
# Install layout (GNUInstallDirs): bin/, share/doc/elaston-workbench, share/applications, share/icons.
include(GNUInstallDirs)
# GNUInstallDirs names the documentation directory after the project (ElastonWorkbench) unless told
# otherwise; the package is elaston-workbench.
if(CMAKE_INSTALL_DOCDIR STREQUAL "${CMAKE_INSTALL_DATAROOTDIR}/doc/${PROJECT_NAME}")
  set(CMAKE_INSTALL_DOCDIR "${CMAKE_INSTALL_DATAROOTDIR}/doc/elaston-workbench")
endif()
# ELASTON_FUZZ (preset "fuzz", clang): only the libraries the readers of outside input need and their
# libFuzzer targets (tests/fuzz, CTest label fuzz); no widgets, program, tests or benchmarks.
option(ELASTON_FUZZ "Build the libFuzzer targets of the input readers (clang) and nothing else" OFF)
if(ELASTON_FUZZ)
  include(tests/fuzz/sanitizers.cmake)
endif()

# Warnings for our own targets only (never for third-party headers).
add_library(elaston_warnings INTERFACE)
target_compile_options(elaston_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                  -Wno-sign-conversion $<$<BOOL:${ELASTON_WERROR}>:-Werror>)

# -fno-math-errno keeps sqrt inline in the force loop (no errno path: the loop only takes roots of squared
# distances); it changes no result.
# -ffp-contract=off: no fused multiply-add, so -march flags do not change the trajectory.
add_library(elaston_fastmath INTERFACE)
target_compile_options(elaston_fastmath INTERFACE -fno-math-errno -ffp-contract=off)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GSL 2.7 REQUIRED)
find_package(Threads REQUIRED)

# The layers, bottom to top: engine/ (with engine/text), stats/, pipeline/, widgets/, app/ (the programs).
# Each target links only what lies below it; tests/layering checks every target's links and every source
# file's include lines (docs/architecture.md).
# ELASTON_STATS_ONLY builds stats/ alone (lets the statistics be developed while the engine is in flux).
option(ELASTON_STATS_ONLY "Build only the stats library, its tests and benchmarks" OFF)
add_subdirectory(engine/text)
if(NOT ELASTON_STATS_ONLY)
  add_subdirectory(engine)
endif()
add_subdirectory(stats)
if(NOT ELASTON_STATS_ONLY)
  # Qt6 (Core for the pipeline; Widgets, Charts, Svg for the figures; OpenGL, OpenGLWidgets for the 3D view),
  # HDF5 before VTK: found after it, the HDF5::HDF5 target lacks the C++ library.
  set(elaston_qt_components Core Gui Widgets Charts Svg Test)
  if(ELASTON_GUI)
    list(APPEND elaston_qt_components OpenGL OpenGLWidgets)
  endif()
  find_package(Qt6 6.4 REQUIRED COMPONENTS ${elaston_qt_components})
  find_package(HDF5 REQUIRED COMPONENTS C CXX)
  set(CMAKE_AUTOMOC ON)
  add_subdirectory(pipeline)
  if(NOT ELASTON_FUZZ)
    add_subdirectory(widgets)
    add_subdirectory(app)
  endif()
  # The icon, the desktop entry, the presets' experiment files and the .qrc files that compile them in;
  # `cmake --install` puts the program, these and the documentation in the GNUInstallDirs places.
  add_subdirectory(resources)
  install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
  install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md")
  if(ELASTON_FUZZ)
    enable_testing()
    add_subdirectory(tests/fuzz)
    return()
  endif()
endif()

if(ELASTON_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(ELASTON_BUILD_BENCH)
  find_package(benchmark QUIET)
  add_subdirectory(bench)
endif()
