sf_add_module(resample
  SOURCES Resample.cpp RingFilling.cpp
  PUBLIC_DEPS sf::core)
