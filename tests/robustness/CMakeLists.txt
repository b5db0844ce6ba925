# Robustness (issue 6): bad inputs, interrupted batches, memory bound, all
# through the real `shapefactor process` binary.
add_library(sf_bad_corpus STATIC BadCorpus.cpp)
target_link_libraries(sf_bad_corpus PUBLIC sf::phantom sf::core)
set_target_properties(sf_bad_corpus PROPERTIES AUTOMOC OFF)
sf_set_warnings(sf_bad_corpus)

add_executable(make_bad_corpus MakeBadCorpus.cpp)
target_link_libraries(make_bad_corpus PRIVATE sf_bad_corpus)
set_target_properties(make_bad_corpus PROPERTIES AUTOMOC OFF)

set(SF_PROCESS_TARGETS shapefactor sf_step_load sf_step_clean sf_step_align sf_step_landmarks sf_step_segment
    sf_step_slice sf_step_resample sf_step_mesh sf_step_measure)
foreach(test IN ITEMS BadCorpus InterruptedBatch MemoryBound)
  string(TOLOWER "${test}" lower)
  sf_add_test(test_robust_${lower} SOURCES Test${test}.cpp
    DEPS sf_bad_corpus sf_test_support sf::io Qt6::Core LABELS robustness TIMEOUT 900)
  target_compile_definitions(test_robust_${lower} PRIVATE SF_CLI_PATH="$<TARGET_FILE:shapefactor>")
  add_dependencies(test_robust_${lower} ${SF_PROCESS_TARGETS})
endforeach()
