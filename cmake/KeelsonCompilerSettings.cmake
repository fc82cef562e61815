# Warnings, ccache and sanitizer settings shared by every Keelson target.

find_program(KEELSON_CCACHE ccache)
find_program(KEELSON_ENV env)
if(KEELSON_CCACHE AND KEELSON_ENV)
  # Paths relative to the source tree in the cache keys, so that another clone of the
  # repository (CI's fresh clone) reuses the objects of this one.
  set(_keelson_launcher "${KEELSON_ENV}" "CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}"
      "CCACHE_NOHASHDIR=true" "${KEELSON_CCACHE}")
  set(CMAKE_CXX_COMPILER_LAUNCHER ${_keelson_launcher})
  set(CMAKE_C_COMPILER_LAUNCHER ${_keelson_launcher})
endif()

add_library(keelson_warnings INTERFACE)
target_compile_options(keelson_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(KEELSON_WARNINGS_AS_ERRORS)
  target_compile_options(keelson_warnings INTERFACE -Werror)
endif()

set(KEELSON_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address;undefined")
if(KEELSON_SANITIZE)
  string(REPLACE ";" "," _keelson_san "${KEELSON_SANITIZE}")
  add_compile_options(-fsanitize=${_keelson_san} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${_keelson_san})
endif()
