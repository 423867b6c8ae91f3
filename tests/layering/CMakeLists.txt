# The layering rules, checked two ways: include lines (a script over the sources) and link
# interfaces (each library target may link only the targets below it).
add_test(NAME layering.includes
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
set_tests_properties(layering.includes PROPERTIES LABELS "engine;stats;app")

function(elaston_check_links target)
  get_target_property(libs ${target} LINK_LIBRARIES)
  get_target_property(ilibs ${target} INTERFACE_LINK_LIBRARIES)
  set(all ${libs} ${ilibs})
  foreach(l IN LISTS all)
    foreach(bad IN LISTS ARGN)
      if(l MATCHES "${bad}")
        message(FATAL_ERROR "layering: ${target} links ${l}, which is not allowed (rule: ${bad})")
      endif()
    endforeach()
  endforeach()
endfunction()
elaston_check_links(elaston_engine "Qt" "VTK" "vtk" "GSL" "gsl" "hdf5" "HDF5" "elaston_stats" "elaston_app" "elaston_widgets")
elaston_check_links(elaston_stats "Qt" "VTK" "vtk" "hdf5" "HDF5" "elaston_app" "elaston_widgets")
