sf_add_plugin(sf_step_align SOURCES AlignPlugin.h AlignStep.cpp DEPS sf::align)
