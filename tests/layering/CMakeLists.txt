# The layering rules of layers.cmake, checked two ways: the include line of every source file
# (check_includes.cmake) and the link interface of every target of this build (check_links.cmake, over a
# list of the targets written here at configure time). Each check has tests of its own: fixtures with
# one fault each must fail, naming the fault (expect_failure.cmake).

# Every target defined outside tests/ and bench/, with its type, folder and links.
function(elaston_layering_collect dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${sub})
    if(NOT rel MATCHES "^(tests|bench)(/|$)")
      elaston_layering_collect(${sub} more)
      list(APPEND targets ${more})
    endif()
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()
elaston_layering_collect(${PROJECT_SOURCE_DIR} layering_targets)

set(layering_text "# Written by tests/layering/CMakeLists.txt at configure time: the build's targets and their links.\n")
string(APPEND layering_text "set(BUILD_TARGETS ${layering_targets})\n")
foreach(t IN LISTS layering_targets)
  get_target_property(type ${t} TYPE)
  get_target_property(dir ${t} SOURCE_DIR)
  file(RELATIVE_PATH dir ${PROJECT_SOURCE_DIR} ${dir})
  set(project_links "")
  set(outside_links "")
  set(unreadable "")
  get_target_property(direct ${t} LINK_LIBRARIES)
  get_target_property(iface ${t} INTERFACE_LINK_LIBRARIES)
  foreach(item IN LISTS direct iface)
    if(item MATCHES "-NOTFOUND$" OR item STREQUAL "")
      continue()
    endif()
    if(item MATCHES "^\\$<LINK_ONLY:([^$<>]+)>$")
      set(item ${CMAKE_MATCH_1})
    endif()
    if(item MATCHES "\\$<")
      string(REPLACE ";" "," item "${item}")
      list(APPEND unreadable "[${item}]")
    elseif(TARGET ${item})
      get_target_property(real ${item} ALIASED_TARGET)
      if(real)
        set(item ${real})
      endif()
      get_target_property(imported ${item} IMPORTED)
      if(imported)
        list(APPEND outside_links ${item})
      else()
        list(APPEND project_links ${item})
      endif()
    else()
      list(APPEND outside_links ${item})
    endif()
  endforeach()
  # Its source files in the source tree (generated ones, in the build tree, are left out).
  get_target_property(sources ${t} SOURCES)
  set(own_sources "")
  foreach(src IN LISTS sources)
    if(src MATCHES "-NOTFOUND$" OR src MATCHES "\\$<")
      continue()
    endif()
    get_filename_component(abs ${src} ABSOLUTE BASE_DIR ${PROJECT_SOURCE_DIR}/${dir})
    file(RELATIVE_PATH in_build ${PROJECT_BINARY_DIR} ${abs})
    file(RELATIVE_PATH in_source ${PROJECT_SOURCE_DIR} ${abs})
    if(in_build MATCHES "^\\.\\./" AND NOT in_source MATCHES "^\\.\\./")
      list(APPEND own_sources ${in_source})
    endif()
  endforeach()
  list(REMOVE_DUPLICATES project_links)
  list(REMOVE_DUPLICATES outside_links)
  string(APPEND layering_text "set(TYPE_${t} ${type})\nset(DIR_OF_${t} \"${dir}\")\n"
                              "set(LINKS_${t} ${project_links})\nset(OUTSIDE_${t} ${outside_links})\n"
                              "set(UNREADABLE_${t} \"${unreadable}\")\nset(SOURCES_${t} ${own_sources})\n")
endforeach()
set(layering_targets_file ${CMAKE_CURRENT_BINARY_DIR}/targets.cmake)
file(WRITE ${layering_targets_file} "${layering_text}")

# The class headers of QtWidgets and QtCharts, which the pipeline must not include.
foreach(module Widgets Charts)
  get_target_property(dirs Qt6::${module} INTERFACE_INCLUDE_DIRECTORIES)
  set(layering_qt_${module} "")
  foreach(d IN LISTS dirs)
    if(d MATCHES "/Qt${module}$")
      set(layering_qt_${module} ${d})
    endif()
  endforeach()
endforeach()
if(ELASTON_GUI)
  set(layering_gui ON)
else()
  set(layering_gui OFF)
endif()
set(layering_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(layering_qt_args -DQT_WIDGETS_DIR=${layering_qt_Widgets} -DQT_CHARTS_DIR=${layering_qt_Charts})

add_test(NAME layering.includes
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} ${layering_qt_args}
                 -P ${layering_dir}/check_includes.cmake)
add_test(NAME layering.links
         COMMAND ${CMAKE_COMMAND} -DTARGETS_FILE=${layering_targets_file} -DGUI=${layering_gui}
                 -P ${layering_dir}/check_links.cmake)

# elaston_layering_fault(<name> <expected message regex> <check script> <-D arguments...>): the check
# run on a fixture must fail with the message.
function(elaston_layering_fault name expect script)
  add_test(NAME layering.catches.${name}
           COMMAND ${CMAKE_COMMAND} -DEXPECT=${expect} -DSCRIPT=${layering_dir}/${script}
                   "-DARGS=${ARGN}" -P ${layering_dir}/expect_failure.cmake)
  set_tests_properties(layering.catches.${name} PROPERTIES LABELS "engine;stats;app")
endfunction()
set(fixtures ${layering_dir}/fixtures)
elaston_layering_fault(engine_includes_pipeline
  "engine/src/bad_engine.cpp: engine includes pipeline/experiment.h \\(pipeline/experiment.h, unit pipeline\\)"
  check_includes.cmake -DSOURCE_DIR=${fixtures}/engine_includes_pipeline ${layering_qt_args})
elaston_layering_fault(stats_includes_qt
  "stats/src/bad_stats.cpp: stats must not include QString \\(rule QT_ANY\\)"
  check_includes.cmake -DSOURCE_DIR=${fixtures}/stats_includes_qt ${layering_qt_args})
elaston_layering_fault(pipeline_includes_qtwidgets
  "pipeline/bad_pipeline.cpp: pipeline must not include QWidget \\(rule QT_WIDGETS\\)"
  check_includes.cmake -DSOURCE_DIR=${fixtures}/pipeline_includes_qtwidgets ${layering_qt_args})
elaston_layering_fault(charts_includes_window
  "widgets/charts/bad_chart.cpp: charts includes window/main_window.h \\(widgets/window/main_window.h, unit window\\)"
  check_includes.cmake -DSOURCE_DIR=${fixtures}/charts_includes_window ${layering_qt_args})
elaston_layering_fault(widgets_include_program
  "widgets/window/bad_window.cpp: window includes program/cli.h \\(app/program/cli.h, unit program\\)"
  check_includes.cmake -DSOURCE_DIR=${fixtures}/widgets_include_program ${layering_qt_args})
elaston_layering_fault(source_outside_layers
  "newlayer/orphan.cpp: not in the folder of a layer"
  check_includes.cmake -DSOURCE_DIR=${fixtures}/source_outside_layers ${layering_qt_args})
elaston_layering_fault(engine_links_pipeline
  "elaston_engine \\(engine\\): links elaston_pipeline \\(pipeline\\)"
  check_links.cmake -DTARGETS_FILE=${fixtures}/engine_links_pipeline.cmake -DGUI=OFF)
elaston_layering_fault(stats_links_hdf5
  "elaston_stats \\(stats\\): must not link hdf5::hdf5"
  check_links.cmake -DTARGETS_FILE=${fixtures}/stats_links_hdf5.cmake -DGUI=OFF)
elaston_layering_fault(target_outside_rules
  "elaston_extra \\(STATIC_LIBRARY, in pipeline/\\): not covered by the rules"
  check_links.cmake -DTARGETS_FILE=${fixtures}/target_outside_rules.cmake -DGUI=OFF)

elaston_layering_fault(source_of_another_unit
  "elaston_charts \\(charts\\): builds widgets/window/main_window.cpp, a source of unit 'window'"
  check_links.cmake -DTARGETS_FILE=${fixtures}/window_source_in_charts.cmake -DGUI=OFF)
# The fixture the link faults start from keeps the rules: each fault fixture fails for its own fault.
add_test(NAME layering.fixture_clean
         COMMAND ${CMAKE_COMMAND} -DTARGETS_FILE=${fixtures}/targets_clean.cmake -DGUI=ON
                 -P ${layering_dir}/check_links.cmake)

set_tests_properties(layering.includes layering.links layering.fixture_clean PROPERTIES LABELS "engine;stats;app")
