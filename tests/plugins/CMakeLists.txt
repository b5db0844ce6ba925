# Test-only step plugins, built into ${CMAKE_BINARY_DIR}/test-plugins/<case>/ and
# never installed. Included from tests/unit/pipeline and tests/unit/cli (once).
# sf_test_plugins builds them all; tests add_dependencies on it.
add_custom_target(sf_test_plugins)
add_subdirectory(example_translate)
add_subdirectory(broken)
