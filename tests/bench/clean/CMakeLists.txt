# bench_clean: the clean step's speed on the dense scan (clean, and with noise
# added so the noise reduction runs). clean_eval: every result of the clean
# step on degraded scans, saved or compared to a saved run (a speed change
# must keep them; docs/performance.md).
if(EXISTS "${SF_SHARED_DATA_DIR}/bench")
  sf_add_benchmark(bench_clean SOURCES BenchClean.cpp DEPS sf::clean sf::phantom sf::io sf_test_support)
  add_executable(clean_eval CleanEval.cpp)
  target_link_libraries(clean_eval PRIVATE sf::clean sf::phantom sf::io sf_test_support)
  target_compile_definitions(clean_eval PRIVATE SF_SHARED_DATA_DIR="${SF_SHARED_DATA_DIR}")
  set_target_properties(clean_eval PROPERTIES AUTOMOC OFF)
  sf_set_warnings(clean_eval)
endif()
