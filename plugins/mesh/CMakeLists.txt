sf_add_plugin(sf_step_mesh SOURCES MeshPlugin.h MeshStep.cpp DEPS sf::mesh)
