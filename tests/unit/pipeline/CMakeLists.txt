# The test plugins are shared with tests/unit/cli; whichever comes first adds them.
if(NOT TARGET sf_test_plugins)
  add_subdirectory("${PROJECT_SOURCE_DIR}/tests/plugins" "${CMAKE_BINARY_DIR}/tests/plugins")
endif()
sf_add_test(test_pipeline
  SOURCES TestParameter.cpp TestStep.cpp TestStepRegistry.cpp TestPipeline.cpp
          TestStepArguments.cpp TestPluginManager.cpp TestOptionBindings.cpp FakeSteps.h
  DEPS sf::pipeline LABELS unit)
add_dependencies(test_pipeline sf_test_plugins)
