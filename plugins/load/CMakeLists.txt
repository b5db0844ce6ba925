sf_add_plugin(sf_step_load SOURCES LoadPlugin.h LoadStep.cpp DEPS sf::io)
