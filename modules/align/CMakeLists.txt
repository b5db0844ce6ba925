sf_add_module(align SOURCES Align.cpp PUBLIC_DEPS sf::core)
