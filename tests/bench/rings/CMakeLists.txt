# bench_rings: slice + resample + mesh speed on one population body.
# rings_eval: the ground-truth figures behind docs/rings.md (not a test).
find_package(nlohmann_json 3.11 REQUIRED)
if(EXISTS "${SF_SHARED_DATA_DIR}/population")
  sf_add_benchmark(bench_rings SOURCES BenchRings.cpp
    DEPS sf::segment sf::slice sf::resample sf::mesh sf::measure nlohmann_json::nlohmann_json)
  if(TARGET bench_rings)
    target_include_directories(bench_rings PRIVATE "${PROJECT_SOURCE_DIR}/tests/unit/mesh")
  endif()
  add_executable(rings_eval RingsEval.cpp)
  target_link_libraries(rings_eval PRIVATE sf::slice sf::resample sf::mesh nlohmann_json::nlohmann_json)
  target_include_directories(rings_eval PRIVATE "${PROJECT_SOURCE_DIR}/tests/unit/mesh")
  target_compile_definitions(rings_eval PRIVATE SF_SHARED_DATA_DIR="${SF_SHARED_DATA_DIR}")
endif()
