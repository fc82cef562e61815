# keelson_gui: Qt 5 Widgets workbench on top of io (DESIGN.md, Layers).
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
file(GLOB_RECURSE KEELSON_GUI_SOURCES CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
add_library(keelson_gui STATIC ${KEELSON_GUI_SOURCES})
target_include_directories(keelson_gui PUBLIC "${PROJECT_SOURCE_DIR}")
target_include_directories(keelson_gui SYSTEM PUBLIC "${QCUSTOMPLOT_INCLUDE_DIR}")
# The VTK modules the scene of io/render draws with, named here because the second
# find_package(VTK ... GUISupportQt) replaces VTK_LIBRARIES with the Qt module's own list.
set(KEELSON_GUI_VTK_MODULES
  VTK::GUISupportQt VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersGeometry VTK::FiltersSources
  VTK::FiltersExtraction VTK::FiltersModeling VTK::IOXML VTK::IOImage VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingAnnotation
  VTK::InteractionStyle VTK::ChartsCore VTK::ViewsContext2D VTK::RenderingContextOpenGL2)
target_link_libraries(keelson_gui
  PUBLIC keelson_io Qt5::Widgets Qt5::PrintSupport ${KEELSON_GUI_VTK_MODULES}
         ${QCUSTOMPLOT_LIBRARY}
  PRIVATE keelson_warnings)
vtk_module_autoinit(TARGETS keelson_gui MODULES ${KEELSON_GUI_VTK_MODULES})
