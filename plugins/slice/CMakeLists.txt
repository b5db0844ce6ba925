sf_add_plugin(sf_step_slice SOURCES SlicePlugin.h SliceStep.cpp DEPS sf::slice)
