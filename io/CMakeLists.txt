# keelson_io: case files and their set-up, geometry import, OpenFOAM and VTK file formats.
# Uses solver and VTK's data model and XML files only; never Qt (DESIGN.md, Layers), and no
# VTK rendering library: keelson-batch links keelson_io alone, so a run maps no OpenGL.
#
# keelson_render (io/render): the VTK scene and the figures, on top of keelson_io; linked
# by the GUI. keelson_offscreen: its two files that call OSMesa (the OffscreenRenderer and
# renderFigure, which draws through it), linked only by executables made for OSMesa with
# keelson_link_osmesa() (cmake/KeelsonOsmesa.cmake). Apart, no accidental pull of an
# object from keelson_render (a test's libgtest.a pulls whichever member first defines
# the std::string functions it calls) can need OSMesa in the GUI or a test.
file(GLOB_RECURSE KEELSON_IO_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
file(GLOB_RECURSE KEELSON_RENDER_SOURCES CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp")
list(REMOVE_ITEM KEELSON_IO_SOURCES ${KEELSON_RENDER_SOURCES})
set(KEELSON_OFFSCREEN_SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/render/OffscreenRenderer.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/render/RenderFigure.cpp")
list(REMOVE_ITEM KEELSON_RENDER_SOURCES ${KEELSON_OFFSCREEN_SOURCES})
set(KEELSON_VTK_DATA_LIBRARIES VTK::CommonCore VTK::CommonDataModel
  VTK::CommonExecutionModel VTK::IOXML)

add_library(keelson_io STATIC ${KEELSON_IO_SOURCES})
target_include_directories(keelson_io PUBLIC "${PROJECT_SOURCE_DIR}")
target_include_directories(keelson_io SYSTEM PRIVATE "${VALIJSON_INCLUDE_DIR}")
target_link_libraries(keelson_io
  PUBLIC keelson_solver nlohmann_json::nlohmann_json ${KEELSON_VTK_DATA_LIBRARIES}
  PRIVATE keelson_warnings assimp::assimp ZLIB::ZLIB)
target_compile_definitions(keelson_io PUBLIC
  KEELSON_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
vtk_module_autoinit(TARGETS keelson_io MODULES ${KEELSON_VTK_DATA_LIBRARIES})

add_library(keelson_render STATIC ${KEELSON_RENDER_SOURCES})
target_link_libraries(keelson_render
  PUBLIC keelson_io ${KEELSON_VTK_IO_LIBRARIES}
  PRIVATE keelson_warnings)
add_library(keelson_offscreen STATIC ${KEELSON_OFFSCREEN_SOURCES})
target_include_directories(keelson_offscreen SYSTEM PRIVATE "${OSMESA_INCLUDE_DIR}")
target_link_libraries(keelson_offscreen PUBLIC keelson_render PRIVATE keelson_warnings)
# The rendering modules register their OpenGL implementations (vtkRenderWindow, vtkActor,
# ...) through these object factories.
vtk_module_autoinit(TARGETS keelson_render keelson_offscreen
  MODULES ${KEELSON_VTK_IO_LIBRARIES})
