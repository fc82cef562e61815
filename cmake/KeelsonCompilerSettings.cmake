# Warnings, ccache and sanitizer settings shared by every Keelson target.

find_program(KEELSON_CCACHE ccache)
if(KEELSON_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${KEELSON_CCACHE}")
  set(CMAKE_C_COMPILER_LAUNCHER "${KEELSON_CCACHE}")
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
