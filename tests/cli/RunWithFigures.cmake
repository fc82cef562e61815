# `keelson-batch run --figures` draws its figures in the child keelson-figures
# (app/batch/FigureProcess.h): a slice "every" 0.01 s during the run and the time series at
# the end. The dam-break case with its alpha slice every 0.01 s at 400x250, run to 0.02 s,
# and a comparison of the surge front with reference points beside the case file (a
# missing reference file stops the run before it starts, naming it).
set(dir "${WORKDIR}/runWithFigures")
file(REMOVE_RECURSE "${dir}")
file(READ "${CASE}" document)
string(JSON document SET "${document}" figures 0 every 0.01)
string(JSON document SET "${document}" figures 0 size "[400, 250]")
string(JSON document SET "${document}" figures 3 [=[{"name": "frontVsPoints",
  "kind": "comparison", "series": ["surgeFront"], "size": [400, 250],
  "reference": {"file": "points/front.csv", "xColumn": "t", "yColumn": "x"}}]=])
file(WRITE "${dir}/damBreak.json" "${document}")
execute_process(COMMAND "${BATCH}" run "${dir}/damBreak.json" --end-time 0.02 --figures
                        --results "${dir}/results"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 12 OR NOT err MATCHES "damBreak.json: /figures/3/reference/file: no such file [^\n]*points/front.csv")
  message(FATAL_ERROR "exit status ${status}, expected 12 naming the missing reference:\n${out}${err}")
endif()
file(WRITE "${dir}/points/front.csv" "t,x\n0,0.146\n0.02,0.16\n")
execute_process(COMMAND "${BATCH}" run "${dir}/damBreak.json" --end-time 0.02 --figures
                        --results "${dir}/results"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "exit status ${status}, expected 0:\n${out}${err}")
endif()
foreach(name alpha_t0\\.01[0-9]*\\.png gauges\\.png surgeFront\\.png frontVsPoints\\.png)
  if(NOT out MATCHES "figure: +([^\n]*/figures/${name})")
    message(FATAL_ERROR "no figure ${name} printed:\n${out}${err}")
  endif()
  set(png "${CMAKE_MATCH_1}")
  file(READ "${png}" signature LIMIT 8 HEX)
  if(NOT signature STREQUAL "89504e470d0a1a0a")
    message(FATAL_ERROR "${png} is not a PNG file")
  endif()
endforeach()
message(STATUS "figures drawn:\n${out}")
