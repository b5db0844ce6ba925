sf_add_module(report SOURCES BodyReport.cpp PUBLIC_DEPS sf::pipeline PRIVATE_DEPS sf::bodyfile sf::io Qt6::Core)
