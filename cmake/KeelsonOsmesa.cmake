# keelson_link_osmesa(<target>): makes an executable render off-screen through OSMesa with
# Debian's GLX-built VTK 9.1, with no display (DESIGN.md, "Headless rendering with OSMesa").
#
#  - links keelson_offscreen (io/render's OffscreenRenderer and renderFigure) and
#    keelson_render (the scene and figures);
#  - compiles the GLX stand-ins (app/figures/GlxStandIns.cpp) into the executable and
#    exports them (ENABLE_EXPORTS), so libGLEW's glXGetProcAddressARB/glXGetCurrentDisplay/
#    glXQueryVersion/glXGetClientString bind to them instead of libGLX;
#  - puts libOSMesa first among the executable's shared libraries, with --no-as-needed,
#    so the GL 1.x functions VTK calls directly bind to OSMesa rather than glvnd's
#    libOpenGL (the first DT_NEEDED library wins the symbol search).
#
# The link option goes before the objects on the command line: an earlier shared library
# still satisfies later references, and --no-as-needed keeps it although nothing before it
# needs it. Call it for every executable that uses keelson::render::OffscreenRenderer, and
# never for one that also shows Qt/VTK windows (both cannot share one process). Such an
# executable keeps libOSMesa (LLVM) and VTK's OpenGL libraries resident from its start,
# about 65 MB: keelson-batch therefore draws through keelson-figures (app/CMakeLists.txt).
function(keelson_link_osmesa target)
  if(NOT OSMESA_LIBRARY)
    message(FATAL_ERROR "keelson_link_osmesa(${target}): OSMESA_LIBRARY is not set; "
                        "KeelsonDependencies.cmake finds it (Debian package libosmesa6-dev)")
  endif()
  target_sources(${target} PRIVATE "${PROJECT_SOURCE_DIR}/app/figures/GlxStandIns.cpp")
  target_include_directories(${target} SYSTEM PRIVATE "${OSMESA_INCLUDE_DIR}")
  set_target_properties(${target} PROPERTIES ENABLE_EXPORTS ON)
  target_link_options(${target} BEFORE PRIVATE
    "LINKER:--no-as-needed" "${OSMESA_LIBRARY}")
  # Also as an ordinary library, for the references from keelson_offscreen's objects.
  target_link_libraries(${target} PRIVATE keelson_offscreen "${OSMESA_LIBRARY}")
endfunction()
