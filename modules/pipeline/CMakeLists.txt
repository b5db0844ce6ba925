sf_add_module(pipeline
  SOURCES Parameter.cpp Step.cpp StepRegistry.cpp PluginManager.cpp Pipeline.cpp
          StepArguments.cpp
  PUBLIC_DEPS sf::core Qt6::Core)
# The install tree's plugin folder, the last place the plugin manager looks.
target_compile_definitions(sf_pipeline PRIVATE
  SF_PLUGIN_INSTALL_DIR="${CMAKE_INSTALL_PREFIX}/${SF_PLUGIN_SUBDIR}")
