sf_add_plugin(sf_step_resample SOURCES ResamplePlugin.h ResampleStep.cpp DEPS sf::resample)
