# The studio's project file format without the widgets, so the command-line
# builds (and the `fuzz` preset) can parse and test it.
sf_add_module(project
  SOURCES ProjectJson.cpp
  PUBLIC_DEPS sf::core sf::pipeline
  PRIVATE_DEPS Qt6::Core)
