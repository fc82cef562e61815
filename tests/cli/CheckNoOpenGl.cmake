# keelson-batch must not load libOSMesa (LLVM), GL or VTK's rendering libraries: they kept
# ~65 MB resident in every run (issue 3, peak memory against interFoam); its figures are
# drawn by keelson-figures (app/batch/FigureProcess.h). `ldd` lists every library the
# loader maps at start. The same pattern must find libOSMesa in keelson-figures, so the
# check is seen to work.
set(rendering "libOSMesa|libGL[.X]|libOpenGL|libGLEW|libLLVM|libvtkRendering[A-Za-z0-9]*-|libX11")
foreach(program BATCH FIGURES)
  execute_process(COMMAND ldd "${${program}}" RESULT_VARIABLE status OUTPUT_VARIABLE libraries
                  ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "ldd ${${program}} failed (${status}): ${err}")
  endif()
  string(REGEX MATCHALL "[^ \t\n]*(${rendering})[^ \t\n]*" found "${libraries}")
  set(found_${program} "${found}")
endforeach()
if(found_BATCH)
  message(FATAL_ERROR "${BATCH} loads rendering libraries at start: ${found_BATCH}")
endif()
if(NOT found_FIGURES MATCHES "libOSMesa")
  message(FATAL_ERROR "the pattern finds no libOSMesa in ${FIGURES}: ${found_FIGURES}")
endif()
message(STATUS "keelson-batch maps no rendering library; keelson-figures maps ${found_FIGURES}")
