# `keelson-batch render` draws in the child keelson-figures (app/batch/FigureProcess.h).
# Its picture must be the one the in-process renderer (keelson-render-test, linked for
# OSMesa like keelson-figures) draws of the same results, pixel for pixel (1 - SSIM = 0),
# and match the image test's baseline within the image tests' threshold
# (tests/image/CMakeLists.txt). A specification the results cannot satisfy keeps its own
# exit status (1) and the child's reason.
function(run expected_status)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT status STREQUAL "${expected_status}")
    message(FATAL_ERROR "${ARGN}\nexit status ${status}, expected ${expected_status}:\n${out}${err}")
  endif()
  set(output "${out}${err}" PARENT_SCOPE)
endfunction()

set(dir "${WORKDIR}/renderInChild")
file(REMOVE_RECURSE "${dir}")
set(spec "kind=slice,field=alpha,time=0.1,size=400x250")
run(0 "${RENDER_TEST}" synthesize damBreak2D "${dir}/results")
run(0 "${BATCH}" render "${dir}/results" --figure "${spec}" --output "${dir}/batch")
if(NOT output MATCHES "figure: ([^\n]*/batch/[^\n]*\\.png)")
  message(FATAL_ERROR "no figure path printed:\n${output}")
endif()
set(drawn "${CMAKE_MATCH_1}")
run(0 "${RENDER_TEST}" render "${dir}/results" "${spec}" "${dir}/inProcess.png")
run(0 "${RENDER_TEST}" compare "${drawn}" "${dir}/inProcess.png" 0)
run(0 "${RENDER_TEST}" compare "${drawn}" "${BASELINE}" ${THRESHOLD})
run(1 "${BATCH}" render "${dir}/results" --figure "kind=slice,field=nonsense")
if(NOT output MATCHES "keelson-batch render: [^\n]*nonsense")
  message(FATAL_ERROR "the child's reason is not reported:\n${output}")
endif()
message(STATUS "keelson-batch render drew ${drawn} as the in-process renderer does")
