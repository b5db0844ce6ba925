# Helpers shared by the tests that read the ground-truth population.
add_library(sf_test_support STATIC GroundTruth.cpp PipelineRunner.cpp CliRunner.cpp)
target_include_directories(sf_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(sf_test_support PUBLIC sf::io sf::core sf::pipeline Qt6::Core)
target_compile_definitions(sf_test_support PRIVATE SF_SHARED_DATA_DIR="${SF_SHARED_DATA_DIR}"
  SF_BINARY_DIR="${CMAKE_BINARY_DIR}" SF_CLI_PATH="$<TARGET_FILE:shapefactor>")
set_target_properties(sf_test_support PROPERTIES AUTOMOC OFF)
# degrade-scan: scans with floor, platform, stray points, objects or noise
# added, written to disk (scripts/degraded-scans.sh).
add_executable(degrade-scan DegradeScan.cpp)
target_link_libraries(degrade-scan PRIVATE sf::phantom sf::io)
sf_set_warnings(degrade-scan)
set_target_properties(degrade-scan PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
