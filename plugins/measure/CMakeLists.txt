sf_add_plugin(sf_step_measure SOURCES MeasurePlugin.h MeasureStep.cpp DEPS sf::measure)
