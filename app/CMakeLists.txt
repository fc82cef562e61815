# Executables: main() only; everything else lives in the libraries.
if(KEELSON_BUILD_IO)
  include(KeelsonOsmesa)
  add_executable(keelson-batch batch/main.cpp batch/BatchCommands.cpp
                              batch/HydrostaticsCommand.cpp batch/DomainCommand.cpp)
  target_link_libraries(keelson-batch PRIVATE keelson_io keelson_warnings)
  # Off-screen rendering: GLX stand-ins exported, libOSMesa first (DESIGN.md).
  keelson_link_osmesa(keelson-batch)
  install(TARGETS keelson-batch RUNTIME DESTINATION bin)
endif()
if(KEELSON_BUILD_GUI)
  add_executable(keelson gui/main.cpp)
  target_link_libraries(keelson PRIVATE keelson_gui keelson_warnings)
  install(TARGETS keelson RUNTIME DESTINATION bin)
endif()
