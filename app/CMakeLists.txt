# Executables: main() only; everything else lives in the libraries.
if(KEELSON_BUILD_IO)
  include(KeelsonOsmesa)
  # keelson-batch links no rendering library, so a run maps neither libOSMesa nor VTK's
  # OpenGL libraries (issue 3: peak memory); its figures are drawn by keelson-figures, which
  # it runs from its own folder (batch/FigureProcess.h).
  add_executable(keelson-batch batch/main.cpp batch/BatchCommands.cpp batch/FigureProcess.cpp
                              batch/HydrostaticsCommand.cpp batch/DomainCommand.cpp
                              batch/OpenFoamCommands.cpp batch/CommandOptions.cpp)
  target_link_libraries(keelson-batch PRIVATE keelson_io keelson_warnings)
  # Off-screen rendering: GLX stand-ins exported, libOSMesa first (DESIGN.md).
  add_executable(keelson-figures figures/main.cpp)
  target_link_libraries(keelson-figures PRIVATE keelson_warnings)
  keelson_link_osmesa(keelson-figures)
  # Building keelson-batch builds what draws its figures.
  add_dependencies(keelson-batch keelson-figures)
  install(TARGETS keelson-batch keelson-figures RUNTIME DESTINATION bin)
endif()
if(KEELSON_BUILD_GUI)
  add_executable(keelson gui/main.cpp)
  target_link_libraries(keelson PRIVATE keelson_gui keelson_warnings)
  install(TARGETS keelson RUNTIME DESTINATION bin)
endif()
