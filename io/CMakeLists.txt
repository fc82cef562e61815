# keelson_io: case files, geometry import, OpenFOAM and VTK file formats, the VTK scene
# and off-screen rendering. Uses solver; never Qt (DESIGN.md, Layers).
file(GLOB_RECURSE KEELSON_IO_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(keelson_io STATIC ${KEELSON_IO_SOURCES})
target_include_directories(keelson_io PUBLIC "${PROJECT_SOURCE_DIR}")
target_include_directories(keelson_io SYSTEM PRIVATE "${VALIJSON_INCLUDE_DIR}" "${OSMESA_INCLUDE_DIR}")
target_link_libraries(keelson_io
  PUBLIC keelson_solver nlohmann_json::nlohmann_json ${KEELSON_VTK_IO_LIBRARIES}
  PRIVATE keelson_warnings assimp::assimp ZLIB::ZLIB)
target_compile_definitions(keelson_io PUBLIC
  KEELSON_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
vtk_module_autoinit(TARGETS keelson_io MODULES ${KEELSON_VTK_IO_LIBRARIES})
