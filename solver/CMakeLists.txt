# keelson_solver: the physics. Standard library, Eigen and OpenMP only (DESIGN.md, Layers).
file(GLOB_RECURSE KEELSON_SOLVER_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(keelson_solver STATIC ${KEELSON_SOLVER_SOURCES})
target_include_directories(keelson_solver PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(keelson_solver
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX Threads::Threads
  PRIVATE keelson_warnings)
target_compile_definitions(keelson_solver PUBLIC KEELSON_VERSION="${PROJECT_VERSION}")
