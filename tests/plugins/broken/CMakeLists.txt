# Files in test-plugins/broken/ that the plugin manager must report, not load.
set(SF_BROKEN_DIR "${CMAKE_BINARY_DIR}/test-plugins/broken")

# A shared library that is not a Qt plugin at all.
add_library(not_a_plugin MODULE NotAPlugin.cpp)
set_target_properties(not_a_plugin PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY "${SF_BROKEN_DIR}")

# A step plugin of an older interface version (IID .../0.9).
sf_add_plugin(wrong_iid_plugin SOURCES WrongIidPlugin.h WrongIidPlugin.cpp
  OUTPUT_DIR "${SF_BROKEN_DIR}" NO_INSTALL)

# Right IID and metadata, but it needs a symbol nothing defines: loading fails.
sf_add_plugin(missing_symbol_plugin SOURCES MissingSymbolPlugin.h MissingSymbolPlugin.cpp
  OUTPUT_DIR "${SF_BROKEN_DIR}" NO_INSTALL)

# Right IID, but info.json lacks the "kind" field.
sf_add_plugin(bad_metadata_plugin SOURCES BadMetadataPlugin.h BadMetadataPlugin.cpp
  OUTPUT_DIR "${SF_BROKEN_DIR}" NO_INSTALL)

add_dependencies(sf_test_plugins not_a_plugin wrong_iid_plugin missing_symbol_plugin
                 bad_metadata_plugin)
