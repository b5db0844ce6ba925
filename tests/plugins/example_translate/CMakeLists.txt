# The SDK example (docs/plugin-sdk.md): one complete step plugin.
set(SF_TEST_PLUGIN_DIR "${CMAKE_BINARY_DIR}/test-plugins")
sf_add_plugin(example_translate
  SOURCES TranslateStep.h TranslateStep.cpp ExampleTranslatePlugin.h ExampleTranslatePlugin.cpp
  OUTPUT_DIR "${SF_TEST_PLUGIN_DIR}/good" NO_INSTALL)

# The same plugin twice in one folder: the manager keeps one, reports the other.
foreach(copy IN ITEMS a b)
  sf_add_plugin(example_translate_dup_${copy}
    SOURCES TranslateStep.h TranslateStep.cpp ExampleTranslatePlugin.h ExampleTranslatePlugin.cpp
    OUTPUT_DIR "${SF_TEST_PLUGIN_DIR}/dup" NO_INSTALL)
  add_dependencies(sf_test_plugins example_translate_dup_${copy})
endforeach()
add_dependencies(sf_test_plugins example_translate)
