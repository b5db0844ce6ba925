sf_add_module(segment SOURCES Segmenter.cpp PUBLIC_DEPS sf::core)
