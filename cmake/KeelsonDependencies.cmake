# Finds Keelson's dependencies. Each failure names the Debian 12 package that provides
# what is missing, so `packaging/install-dependencies.sh` or one apt-get line fixes it.

macro(keelson_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR
      "Keelson needs ${what}, which was not found.\n"
      "Install the Debian package '${package}' (apt-get install ${package}), "
      "or run packaging/install-dependencies.sh as root to install everything.")
  endif()
endmacro()

find_package(Eigen3 3.3 QUIET NO_MODULE)
keelson_require(Eigen3_FOUND "Eigen 3" "libeigen3-dev")

find_package(OpenMP QUIET)
keelson_require(OpenMP_CXX_FOUND "OpenMP" "libgomp1 (with g++) or libomp-dev (with clang)")

find_package(Threads REQUIRED)

if(KEELSON_BUILD_IO)
  find_package(nlohmann_json 3.9 QUIET)
  keelson_require(nlohmann_json_FOUND "nlohmann-json" "nlohmann-json3-dev")

  find_path(VALIJSON_INCLUDE_DIR valijson/validator.hpp)
  keelson_require(VALIJSON_INCLUDE_DIR "valijson (JSON Schema validation)" "libvalijson-dev")

  find_package(assimp QUIET)
  keelson_require(assimp_FOUND "assimp" "libassimp-dev")

  find_package(ZLIB QUIET)
  keelson_require(ZLIB_FOUND "zlib" "zlib1g-dev")

  # One find_package for every VTK module of every layer: a second call would replace
  # VTK_LIBRARIES with its own components only.
  set(KEELSON_VTK_COMPONENTS
    CommonCore CommonDataModel CommonExecutionModel FiltersCore FiltersGeneral
    FiltersGeometry FiltersSources FiltersExtraction FiltersModeling IOXML IOImage
    RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
    InteractionStyle ChartsCore ViewsContext2D RenderingContextOpenGL2)
  find_package(VTK 9.1 QUIET COMPONENTS ${KEELSON_VTK_COMPONENTS})
  keelson_require(VTK_FOUND "VTK 9.1" "libvtk9-dev")
  set(KEELSON_VTK_IO_LIBRARIES ${VTK_LIBRARIES})

  find_library(OSMESA_LIBRARY OSMesa)
  find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
  if(NOT OSMESA_LIBRARY OR NOT OSMESA_INCLUDE_DIR)
    set(OSMESA_FOUND FALSE)
  else()
    set(OSMESA_FOUND TRUE)
  endif()
  keelson_require(OSMESA_FOUND "OSMesa (off-screen Mesa)" "libosmesa6-dev")

  find_package(GLEW QUIET)
  keelson_require(GLEW_FOUND "GLEW" "libglew-dev")
endif()

if(KEELSON_BUILD_GUI)
  find_package(Qt5 5.15 QUIET COMPONENTS Core Gui Widgets Test PrintSupport)
  keelson_require(Qt5_FOUND "Qt 5 Widgets" "qtbase5-dev")

  find_package(VTK 9.1 QUIET COMPONENTS ${KEELSON_VTK_COMPONENTS} GUISupportQt)
  keelson_require(VTK_GUISupportQt_FOUND "VTK's Qt module" "libvtk9-qt-dev")

  find_library(QCUSTOMPLOT_LIBRARY NAMES QCustomPlot qcustomplot)
  find_path(QCUSTOMPLOT_INCLUDE_DIR qcustomplot.h)
  if(NOT QCUSTOMPLOT_LIBRARY OR NOT QCUSTOMPLOT_INCLUDE_DIR)
    set(QCUSTOMPLOT_FOUND FALSE)
  else()
    set(QCUSTOMPLOT_FOUND TRUE)
  endif()
  keelson_require(QCUSTOMPLOT_FOUND "QCustomPlot" "libqcustomplot-dev")
endif()

if(KEELSON_BUILD_TESTS)
  find_package(GTest QUIET)
  keelson_require(GTest_FOUND "GoogleTest" "libgtest-dev")
endif()
