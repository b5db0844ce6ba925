sf_add_module(slice
  SOURCES Slice.cpp
  PUBLIC_DEPS sf::core)
