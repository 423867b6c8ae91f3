# `cmake --install` into a temporary prefix (label "install"): the program, its documentation, the desktop
# entry and the icon land in the GNUInstallDirs places and the installed program runs (check_install.sh).
find_program(ELASTON_BASH bash REQUIRED)
add_test(NAME install.tree
         COMMAND ${ELASTON_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/prefix ${ELASTON_GUI})
set_tests_properties(install.tree PROPERTIES LABELS "install" TIMEOUT 300)
