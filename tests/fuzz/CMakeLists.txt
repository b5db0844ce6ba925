# libFuzzer harnesses for the scan readers and the model and project file
# parsers (built with -DSF_BUILD_FUZZERS=ON and clang; see the `fuzz` preset
# and scripts/fuzz.sh). The libraries carry -fsanitize=fuzzer-no-link,address,
# undefined from the preset; only the harness executables link libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SF_BUILD_FUZZERS needs clang (use the `fuzz` preset)")
endif()

function(sf_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES AUTOMOC OFF)
endfunction()

foreach(reader IN ITEMS Ply Obj Stl Xyz Pcd)
  string(TOLOWER "${reader}" lower)
  sf_add_fuzzer(fuzz_${lower} Fuzz${reader}.cpp sf::io)
endforeach()
sf_add_fuzzer(fuzz_model FuzzModel.cpp sf::shapefactor)
sf_add_fuzzer(fuzz_shard FuzzShard.cpp sf::shapefactor)
sf_add_fuzzer(fuzz_bodymeta FuzzBodyMeta.cpp sf::bodyfile)
sf_add_fuzzer(fuzz_project FuzzProject.cpp sf::project)
# The steps the project is checked against are the project unit tests' own.
target_include_directories(fuzz_project PRIVATE "${PROJECT_SOURCE_DIR}/tests/unit/project")
