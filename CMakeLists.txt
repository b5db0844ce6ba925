cmake_minimum_required(VERSION 3.25)
# C is enabled because Debian's VTK config references MPI::MPI_C (docs/QT6-VTK.md).
project(ShapeFactor VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Personalised 3D body modelling from scans: shape factors for garment CAD")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SF_BUILD_GUI "Build the Qt6/VTK studio and VTK figure rendering" ON)
option(SF_BUILD_TESTS "Build the test suite" ON)
option(SF_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SF_BUILD_FUZZERS "Build libFuzzer harnesses (needs clang)" OFF)
option(SF_WARNINGS_AS_ERRORS "Fail the build on any compiler warning (CI)" OFF)

# Rebuilds (and other checkouts of the same tree) reuse compiled objects.
# Paths are hashed relative to the source tree, so clones share the cache.
find_program(SF_CCACHE ccache)
if(SF_CCACHE)
  set(SF_LAUNCHER "${CMAKE_COMMAND}" -E env "CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}" "${SF_CCACHE}")
  set(CMAKE_C_COMPILER_LAUNCHER ${SF_LAUNCHER})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SF_LAUNCHER})
endif()
set(SF_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Realistic scans with ground truth (population/, bench/); tests read them in place")

include(GNUInstallDirs)
# One layout in the build tree and the install tree, so plugins are found
# executable-relative in both: bin/, lib/, lib/shapefactor/plugins/.
set(SF_PLUGIN_SUBDIR "${CMAKE_INSTALL_LIBDIR}/shapefactor/plugins")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core)
set(CMAKE_AUTOMOC ON)

if(SF_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets OpenGL OpenGLWidgets Charts)
  # Explicit components: without them Debian's VTK config looks for Qt5.
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonTransforms CommonColor FiltersCore FiltersSources
    FiltersGeneral FiltersGeometry RenderingCore RenderingOpenGL2 RenderingFreeType
    RenderingAnnotation InteractionStyle InteractionWidgets IOImage IOPLY IOGeometry
    IOLegacy ImagingCore)
endif()

include(cmake/ShapeFactor.cmake)

# Every folder with a CMakeLists.txt is a part of the build, so adding a
# module or plugin never edits this file.
# `apps`: what a user runs (the CLI, the Studio, the step plugins), without the
# tests and benchmarks; scripts/demo.sh builds only this.
add_custom_target(apps)
sf_add_subdirectories(modules)
sf_add_subdirectories(plugins)
add_subdirectory(app)

if(SF_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
