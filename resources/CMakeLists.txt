# What `cmake --install` puts beside the program for a desktop: the launcher entry and the icon (the window
# exists only with ELASTON_GUI). The presets (presets/*.json) are compiled into the pipeline library
# through presets.qrc (pipeline/CMakeLists.txt) and the icon into the window through icons.qrc.
if(ELASTON_GUI)
  install(FILES elaston-workbench.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES icons/elaston-workbench.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()
