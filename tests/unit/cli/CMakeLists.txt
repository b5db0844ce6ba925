if(NOT TARGET sf_test_plugins)
  add_subdirectory("${PROJECT_SOURCE_DIR}/tests/plugins" "${CMAKE_BINARY_DIR}/tests/plugins")
endif()
sf_add_test(test_cli SOURCES TestCli.cpp DEPS sf_test_support Qt6::Core LABELS unit)
target_compile_definitions(test_cli PRIVATE SF_CLI_PATH="$<TARGET_FILE:shapefactor>")
add_dependencies(test_cli shapefactor sf_test_plugins)
sf_add_test(test_process_command SOURCES TestProcessCommand.cpp
  DEPS sf_test_support sf::phantom sf::io Qt6::Core LABELS unit TIMEOUT 600)
add_dependencies(test_process_command shapefactor sf_step_load sf_step_clean sf_step_align sf_step_landmarks
  sf_step_segment sf_step_slice sf_step_resample sf_step_mesh sf_step_measure)
