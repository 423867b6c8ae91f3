# What the ELASTON_GUI=OFF build is for (label "headless"):
#   headless.link_deps           the program links no VTK, OpenGL or X11 library (check_link_deps.sh)
#   headless.commands            keys, run, analyze and speed-study with no display (commands.sh)
# In the GUI build, headless.link_deps_catches_vtk runs the same check on the GUI program, which links VTK
# and X11: the check must say so (it can fail).
find_program(ELASTON_BASH bash REQUIRED)
find_program(ELASTON_READELF readelf REQUIRED)
set(check ${ELASTON_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/check_link_deps.sh $<TARGET_FILE:elaston>)
if(ELASTON_GUI)
  add_test(NAME headless.link_deps_catches_vtk COMMAND ${check})
  set_tests_properties(headless.link_deps_catches_vtk PROPERTIES LABELS "headless" PASS_REGULAR_EXPRESSION
                       "FAIL: the program itself links:.*libvtk.*libX11.*FAIL: [0-9]+ VTK libraries are loaded")
else()
  add_test(NAME headless.link_deps COMMAND ${check})
  set_tests_properties(headless.link_deps PROPERTIES LABELS "headless")
  add_test(NAME headless.commands
           COMMAND ${ELASTON_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/commands.sh $<TARGET_FILE:elaston>
                   ${PROJECT_SOURCE_DIR}/tests/app/data/quick_p10_contacts.csv ${CMAKE_CURRENT_BINARY_DIR}/commands)
  set_tests_properties(headless.commands PROPERTIES LABELS "headless;app" TIMEOUT 600)
endif()
