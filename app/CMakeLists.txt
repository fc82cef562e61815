# Executables: main() only; everything else lives in the libraries.
if(KEELSON_BUILD_IO)
  add_executable(keelson-batch batch/main.cpp)
  target_link_libraries(keelson-batch PRIVATE keelson_io keelson_warnings)
  # The headless renderer exports its GLX stand-ins so GLEW binds to them (DESIGN.md).
  set_target_properties(keelson-batch PROPERTIES ENABLE_EXPORTS ON)
  install(TARGETS keelson-batch RUNTIME DESTINATION bin)
endif()
if(KEELSON_BUILD_GUI)
  add_executable(keelson gui/main.cpp)
  target_link_libraries(keelson PRIVATE keelson_gui keelson_warnings)
  install(TARGETS keelson RUNTIME DESTINATION bin)
endif()
