# The layers of the project and what each may use: the one table both checks read (check_includes.cmake
# for the include lines, check_links.cmake for the targets' link interfaces). docs/architecture.md draws it.
#
# Layers, bottom to top:   engine (engine/text, engine) < stats < pipeline (pipeline/parallel,
#                          pipeline/statefile, pipeline) < widgets (charts, view3d, window) < program (app/)
# A unit may use every unit of a lower layer, the units of its own layer listed in ALLOW_<unit>, and itself;
# nothing above it. FORBID_<unit> names the outside headers and link items it must not use.

set(LAYER_NAMES engine stats pipeline widgets program)
set(LAYER_engine text engine)
set(LAYER_stats stats)
set(LAYER_pipeline parallel statefile pipeline)
set(LAYER_widgets charts view3d window)
set(LAYER_program program demo)

# Source folders of each unit (relative to the source tree; the longest matching prefix wins).
set(DIR_text engine/text)
set(DIR_engine engine)
set(DIR_stats stats)
set(DIR_parallel pipeline/parallel)
set(DIR_statefile pipeline/statefile)
set(DIR_pipeline pipeline)
set(DIR_charts widgets/charts)
set(DIR_view3d widgets/view3d)
set(DIR_window widgets/window)
set(DIR_program app/program)
set(DIR_demo app/demo)

# Units of the same layer a unit may use.
set(ALLOW_engine text)
set(ALLOW_pipeline parallel statefile)
set(ALLOW_window charts view3d)

# Top-level folders that hold C++ but are no layer: the tests and benchmarks (they may use every layer)
# and build trees. Any other top-level folder with C++ sources fails the check.
set(NOT_A_LAYER tests bench build)

# Where the project's include lines resolve, after the including file's own folder (the targets'
# include directories).
set(INCLUDE_ROOTS engine/include engine/text/include stats/include . widgets widgets/view3d/include app)

# Outside headers a unit must not include: a regular expression on the included name, with the reason.
# QT_WIDGETS_HEADERS / QT_CHARTS_HEADERS (set by check_includes.cmake from the installed Qt) hold the
# class headers of QtWidgets and QtCharts (QWidget, QMainWindow, QChart, ...).
set(QT_ANY "^(Q[A-Z][A-Za-z]*|Qt[A-Za-z]*(/.*)?)$")
set(VTK_ANY "^vtk[A-Za-z0-9_]*\\.h$")
set(GSL_ANY "^gsl/")
set(HDF5_ANY "^(H5[A-Za-z0-9_]*\\.h|hdf5[A-Za-z0-9_]*\\.h)$")
set(FORBID_text QT_ANY VTK_ANY GSL_ANY HDF5_ANY)
set(FORBID_engine QT_ANY VTK_ANY GSL_ANY HDF5_ANY)
set(FORBID_stats QT_ANY VTK_ANY HDF5_ANY)
set(FORBID_parallel QT_WIDGETS QT_CHARTS VTK_ANY HDF5_ANY)
set(FORBID_statefile QT_WIDGETS QT_CHARTS VTK_ANY)
set(FORBID_pipeline QT_WIDGETS QT_CHARTS VTK_ANY HDF5_ANY)
# HDF5 is the state file's alone (pipeline/statefile): the layers above read state files through it.
foreach(u charts view3d window program demo)
  set(FORBID_${u} HDF5_ANY)
endforeach()

# The build's targets and the unit each belongs to. GUI_ONLY targets exist only with ELASTON_GUI;
# BUILD_SETTINGS carry compile flags only and may be linked by any target.
set(TARGETS_text elaston_text)
set(TARGETS_engine elaston_engine)
set(TARGETS_stats elaston_stats)
set(TARGETS_parallel elaston_parallel)
set(TARGETS_statefile elaston_statefile)
set(TARGETS_pipeline elaston_pipeline_spec elaston_pipeline)
set(TARGETS_charts elaston_charts)
set(TARGETS_view3d elaston_view3d)
set(TARGETS_window elaston_window)
set(TARGETS_program elaston_cli elaston)
set(TARGETS_demo elaston_demo)
set(GUI_ONLY_TARGETS elaston_view3d elaston_window)
set(BUILD_SETTINGS elaston_warnings elaston_fastmath)

# Outside link items a unit must not link (regular expressions on the item's name).
set(LINK_QT_ANY "^Qt[0-9]*::")
set(LINK_QT_WIDGETS "^Qt[0-9]*::(Widgets|Charts|Gui|OpenGL|OpenGLWidgets|Svg)$")
set(LINK_VTK_ANY "^(VTK::|vtk)")
set(LINK_GSL_ANY "^GSL::")
set(LINK_HDF5_ANY "^(hdf5::|HDF5::)")
set(LINK_FORBID_text LINK_QT_ANY LINK_VTK_ANY LINK_GSL_ANY LINK_HDF5_ANY)
set(LINK_FORBID_engine LINK_QT_ANY LINK_VTK_ANY LINK_GSL_ANY LINK_HDF5_ANY)
set(LINK_FORBID_stats LINK_QT_ANY LINK_VTK_ANY LINK_HDF5_ANY)
set(LINK_FORBID_parallel LINK_QT_WIDGETS LINK_VTK_ANY LINK_HDF5_ANY)
set(LINK_FORBID_statefile LINK_QT_WIDGETS LINK_VTK_ANY)
set(LINK_FORBID_pipeline LINK_QT_WIDGETS LINK_VTK_ANY LINK_HDF5_ANY)
foreach(u charts view3d window program demo)
  set(LINK_FORBID_${u} LINK_HDF5_ANY)
endforeach()

set(ALL_UNITS "")
foreach(layer IN LISTS LAYER_NAMES)
  list(APPEND ALL_UNITS ${LAYER_${layer}})
endforeach()

# layer_rank(<unit> <out>): 0 for the bottom layer.
function(layer_rank unit out)
  set(rank 0)
  foreach(layer IN LISTS LAYER_NAMES)
    if(unit IN_LIST LAYER_${layer})
      set(${out} ${rank} PARENT_SCOPE)
      return()
    endif()
    math(EXPR rank "${rank} + 1")
  endforeach()
  message(FATAL_ERROR "layers.cmake: unknown unit '${unit}'")
endfunction()

# may_use(<unit> <used> <out>): TRUE when <unit> may include or link <used>.
function(may_use unit used out)
  layer_rank(${unit} a)
  layer_rank(${used} b)
  if(unit STREQUAL used OR b LESS a OR used IN_LIST ALLOW_${unit})
    set(${out} TRUE PARENT_SCOPE)
  else()
    set(${out} FALSE PARENT_SCOPE)
  endif()
endfunction()

# unit_of_path(<path relative to the source tree> <out>): the unit whose folder is the longest prefix
# of the path, or "" when none.
function(unit_of_path rel out)
  set(best "")
  set(bestLen 0)
  foreach(u IN LISTS ALL_UNITS)
    set(d "${DIR_${u}}/")
    string(LENGTH "${d}" n)
    string(SUBSTRING "${rel}/" 0 ${n} head)
    if(head STREQUAL d AND n GREATER bestLen)
      set(best ${u})
      set(bestLen ${n})
    endif()
  endforeach()
  set(${out} "${best}" PARENT_SCOPE)
endfunction()
