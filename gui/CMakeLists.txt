# keelson_gui: Qt 5 Widgets workbench on top of io (DESIGN.md, Layers).
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
file(GLOB_RECURSE KEELSON_GUI_SOURCES CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
add_library(keelson_gui STATIC ${KEELSON_GUI_SOURCES})
target_include_directories(keelson_gui PUBLIC "${PROJECT_SOURCE_DIR}")
target_include_directories(keelson_gui SYSTEM PUBLIC "${QCUSTOMPLOT_INCLUDE_DIR}")
target_link_libraries(keelson_gui
  PUBLIC keelson_render keelson_io Qt5::Widgets Qt5::PrintSupport VTK::GUISupportQt ${QCUSTOMPLOT_LIBRARY}
  PRIVATE keelson_warnings)
# Every VTK module of the build (the scene's rendering modules and the Qt one) registers its
# object factories in the GUI, whose 3D view draws through io/render.
vtk_module_autoinit(TARGETS keelson_gui MODULES ${VTK_LIBRARIES})
