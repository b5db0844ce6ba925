sf_add_plugin(sf_step_landmarks SOURCES LandmarksPlugin.h LandmarksStep.cpp DEPS sf::landmarks Qt6::Core)
