sf_add_plugin(sf_step_clean SOURCES CleanPlugin.h CleanStep.cpp DEPS sf::clean)
