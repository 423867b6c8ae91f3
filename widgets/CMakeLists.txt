# Qt6 widgets: charts (QtCharts figures and live charts), view3d (the VTK view), window (main window).
# With ELASTON_GUI=OFF only the charts (they draw offscreen, for the figures): no VTK, OpenGL or X11.
set(elaston_widget_dirs charts)
if(ELASTON_GUI)
  list(APPEND elaston_widget_dirs view3d window)
endif()
foreach(dir ${elaston_widget_dirs})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
