# Qt6 widgets: charts (QtCharts figures and live charts), view3d (the VTK view), window (main window).
foreach(dir charts view3d window)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
