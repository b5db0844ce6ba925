# libFuzzer harnesses for the scan readers (built with -DSF_BUILD_FUZZERS=ON and
# clang; see the `fuzz` preset and scripts/fuzz.sh). The libraries carry
# -fsanitize=fuzzer-no-link,address,undefined from the preset; only the
# harness executables link libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SF_BUILD_FUZZERS needs clang (use the `fuzz` preset)")
endif()
foreach(reader IN ITEMS Ply Obj Stl Xyz Pcd)
  string(TOLOWER "${reader}" lower)
  add_executable(fuzz_${lower} Fuzz${reader}.cpp)
  target_link_libraries(fuzz_${lower} PRIVATE sf::io)
  target_compile_options(fuzz_${lower} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${lower} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${lower} PROPERTIES AUTOMOC OFF)
endforeach()
