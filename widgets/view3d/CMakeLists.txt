# elaston_view3d: the 3D force-network view (a Qt6 QOpenGLWidget hosting VTK), the headless PNG
# renderer and the display checks. VTK stays in src/ (public headers are Qt and plain C++ only).
# Debian's VTK Qt module is Qt5-only: it is never asked for (explicit components below), and tests
# check that nothing linking this library pulls in Qt5.
set(ELASTON_VTK_MODULES
    VTK::CommonCore VTK::CommonDataModel VTK::CommonColor VTK::FiltersSources VTK::RenderingCore
    VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingUI VTK::RenderingAnnotation
    VTK::InteractionStyle VTK::IOImage)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonColor FiltersSources RenderingCore
             RenderingOpenGL2 RenderingFreeType RenderingUI RenderingAnnotation InteractionStyle IOImage)
find_package(X11 REQUIRED)

add_library(elaston_view3d STATIC
  src/force_network.cpp
  src/scene.cpp
  src/scene_chains.cpp
  src/scene_camera.cpp
  src/offscreen.cpp
  src/render_png.cpp
  src/display.cpp
  src/force_network_view.cpp
  include/elaston/view3d/force_network_view.h)
add_library(elaston::view3d ALIAS elaston_view3d)
target_include_directories(elaston_view3d PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(elaston_view3d
  PUBLIC elaston_engine Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets
  PRIVATE ${ELASTON_VTK_MODULES} X11::X11 elaston_warnings)
set_target_properties(elaston_view3d PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The object factories (OpenGL2 render window, FreeType text, interactor styles) register themselves
# in whatever links the library.
vtk_module_autoinit(TARGETS elaston_view3d MODULES ${ELASTON_VTK_MODULES})

