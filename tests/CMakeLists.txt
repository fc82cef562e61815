# Tests. Every file tests/<label>/<layer>/NameTest.cpp becomes one GoogleTest executable
# linked against keelson_<layer>, with CTest label <label> (unit, verification, image,
# gui, validation). CI runs everything but `validation` (README).
include(GoogleTest)

set(KEELSON_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(KEELSON_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
  "The shared/ folder with validation data (beside the clone)")

function(keelson_add_gtests label layer)
  set(target_lib keelson_${layer})
  if(NOT TARGET ${target_lib})
    return()
  endif()
  file(GLOB sources CONFIGURE_DEPENDS
    "${CMAKE_CURRENT_SOURCE_DIR}/${label}/${layer}/*Test.cpp")
  foreach(source IN LISTS sources)
    get_filename_component(name "${source}" NAME_WE)
    set(exe "${label}_${layer}_${name}")
    add_executable(${exe} "${source}")
    # Solver tests trap floating-point exceptions; VTK, Mesa and Qt raise some on purpose.
    if(layer STREQUAL "solver")
      set(test_main keelson_test_main_fpe)
    else()
      set(test_main keelson_test_main)
    endif()
    target_link_libraries(${exe} PRIVATE ${target_lib} GTest::gtest GTest::gmock
      ${test_main} keelson_warnings)
    # io tests also cover io/render, which is its own library (io/CMakeLists.txt).
    if(layer STREQUAL "io")
      target_link_libraries(${exe} PRIVATE keelson_render)
    endif()
    target_compile_definitions(${exe} PRIVATE
      KEELSON_TEST_DATA_DIR="${KEELSON_TEST_DATA_DIR}"
      KEELSON_SHARED_DIR="${KEELSON_SHARED_DIR}"
      KEELSON_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      KEELSON_BINARY_DIR="${PROJECT_BINARY_DIR}")
    gtest_discover_tests(${exe}
      TEST_PREFIX "${label}.${layer}."
      PROPERTIES LABELS "${label}" ENVIRONMENT "OMP_NUM_THREADS=1"
      DISCOVERY_MODE PRE_TEST
      DISCOVERY_TIMEOUT 60)
  endforeach()
endfunction()

# A main() that traps floating-point exceptions so a NaN fails where it is made (STYLE.md).
add_library(keelson_test_main STATIC support/TestMain.cpp)
target_link_libraries(keelson_test_main PUBLIC GTest::gtest)
add_library(keelson_test_main_fpe STATIC support/TestMain.cpp)
target_link_libraries(keelson_test_main_fpe PUBLIC GTest::gtest)
target_compile_definitions(keelson_test_main_fpe PRIVATE KEELSON_TRAP_FPE=1)

foreach(label unit verification image gui validation)
  foreach(layer solver io gui)
    keelson_add_gtests(${label} ${layer})
  endforeach()
endforeach()

# The layering rule of DESIGN.md: solver/ includes no Qt, VTK, assimp or JSON header,
# and io/ includes no Qt header.
add_test(NAME unit.layering.solverIncludesNoForeignHeaders
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DLAYER=solver
          -P ${CMAKE_CURRENT_SOURCE_DIR}/support/CheckLayering.cmake)
add_test(NAME unit.layering.ioIncludesNoQt
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DLAYER=io
          -P ${CMAKE_CURRENT_SOURCE_DIR}/support/CheckLayering.cmake)
set_tests_properties(unit.layering.solverIncludesNoForeignHeaders unit.layering.ioIncludesNoQt
  PROPERTIES LABELS unit)

if(KEELSON_BUILD_IO)
  foreach(dir cli image benchmarks validation/MartinMoyce validation/WaterEntry)
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()
