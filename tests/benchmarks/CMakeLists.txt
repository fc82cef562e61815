# Comparisons with the peer, OpenFOAM v1912 (DESIGN.md, "Peers on this machine"). The
# benchmark damBreakVsInterFoam.sh is run by hand (README.md here); the agreement check is
# a validation test: not in CI, skipped (77) where OpenFOAM is not installed.
# The machine's memory bandwidth on one and on two threads (README.md here): the ceiling on
# the two-thread speed-up of loops limited by memory traffic. Run by hand.
add_executable(keelson-memory-scaling memory/MemoryScaling.cpp)
target_link_libraries(keelson-memory-scaling PRIVATE OpenMP::OpenMP_CXX)
target_include_directories(keelson-memory-scaling PRIVATE ${PROJECT_SOURCE_DIR})

# How fast each CPU computes, alone and with the others busy (README.md here): a static
# partition waits for the slowest. Linux only (thread affinity). Run by hand.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  find_package(Threads REQUIRED)
  add_executable(keelson-cpu-speeds cpu/CpuSpeeds.cpp)
  target_link_libraries(keelson-cpu-speeds PRIVATE Threads::Threads)
endif()

# Times of every OpenMP parallel region of a run, preloaded (regions/RegionTimes.c,
# README.md here). Linux with glibc and libgomp only.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux" AND CMAKE_C_COMPILER_ID STREQUAL "GNU")
  add_library(keelson-region-times SHARED regions/RegionTimes.c)
  target_link_libraries(keelson-region-times PRIVATE ${CMAKE_DL_LIBS})
  target_link_options(keelson-region-times PRIVATE
    -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/regions/exports.map)
endif()

if(NOT TARGET keelson-batch)
  return()
endif()

# A validation script NAME.sh of this folder, run with keelson-batch and a work folder of
# its own: labelled validation (not in CI), skipped (77) where OpenFOAM is not installed.
function(keelson_peer_validation name)
  add_test(NAME validation.benchmarks.${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh
            $<TARGET_FILE:keelson-batch> ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(validation.benchmarks.${name} PROPERTIES
    LABELS validation
    SKIP_RETURN_CODE 77
    TIMEOUT 3600
    ENVIRONMENT "OMP_NUM_THREADS=1")
endfunction()
keelson_peer_validation(damBreakAgainstInterFoam)
keelson_peer_validation(damBreakExportedToInterFoam)
keelson_peer_validation(damBreakRotated)
