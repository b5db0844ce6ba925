# One helper per kind of target (docs/DESIGN.md convention 4).

# Adds every immediate sub-folder of DIR that has a CMakeLists.txt, in name order.
function(sf_add_subdirectories dir)
  file(GLOB children LIST_DIRECTORIES true RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}/${dir}"
       "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*")
  list(SORT children)
  foreach(child IN LISTS children)
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${child}/CMakeLists.txt")
      add_subdirectory("${dir}/${child}")
    endif()
  endforeach()
endfunction()

# sf_add_module(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Builds the shared library sf_<name> (alias sf::<name>); headers are included
# as "<name>/Header.h" from modules/.
function(sf_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(sf_${name} SHARED ${ARG_SOURCES})
  add_library(sf::${name} ALIAS sf_${name})
  # Modules hold no QObjects; skipping moc saves a compile per target.
  set_target_properties(sf_${name} PROPERTIES AUTOMOC OFF)
  target_include_directories(sf_${name} PUBLIC "${PROJECT_SOURCE_DIR}/modules")
  target_link_libraries(sf_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  sf_set_warnings(sf_${name})
  install(TARGETS sf_${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

# sf_add_plugin(<name> SOURCES ... [DEPS ...] [OUTPUT_DIR dir] [NO_INSTALL])
# A Qt step plugin (MODULE library) placed where the plugin manager looks.
# NO_INSTALL: test-only plugins that must not reach the install tree.
function(sf_add_plugin name)
  cmake_parse_arguments(ARG "NO_INSTALL" "OUTPUT_DIR" "SOURCES;DEPS" ${ARGN})
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR "${CMAKE_BINARY_DIR}/${SF_PLUGIN_SUBDIR}")
  endif()
  add_library(${name} MODULE ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE sf::pipeline ${ARG_DEPS})
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${ARG_OUTPUT_DIR}"
                                           PREFIX "" INSTALL_RPATH "$ORIGIN/../..")
  sf_set_warnings(${name})
  if(NOT ARG_NO_INSTALL)
    install(TARGETS ${name} LIBRARY DESTINATION ${SF_PLUGIN_SUBDIR})
    add_dependencies(apps ${name})
  endif()
endfunction()

# sf_add_test(<name> SOURCES ... [DEPS ...] [LABELS ...] [TIMEOUT s])
# A GoogleTest program; each TEST becomes a CTest test with the given labels.
function(sf_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  if(NOT "gui" IN_LIST ARG_LABELS)
    set_target_properties(${name} PROPERTIES AUTOMOC OFF)  # only GUI tests declare QObjects
  endif()
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main ${ARG_DEPS})
  target_compile_definitions(${name} PRIVATE
    SF_SHARED_DATA_DIR="${SF_SHARED_DATA_DIR}"
    SF_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}/tests"
    SF_BINARY_DIR="${CMAKE_BINARY_DIR}")
  sf_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
endfunction()

# sf_add_benchmark(<name> SOURCES ... [DEPS ...]): a Google Benchmark program.
function(sf_add_benchmark name)
  if(NOT SF_BUILD_BENCHMARKS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  find_package(benchmark REQUIRED)
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC OFF)
  target_link_libraries(${name} PRIVATE benchmark::benchmark ${ARG_DEPS})
  target_compile_definitions(${name} PRIVATE SF_SHARED_DATA_DIR="${SF_SHARED_DATA_DIR}")
  sf_set_warnings(${name})
endfunction()

function(sf_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-unused-parameter
                         $<$<BOOL:${SF_WARNINGS_AS_ERRORS}>:-Werror>)
endfunction()
