sf_add_module(report SOURCES BodyReport.cpp PUBLIC_DEPS sf::pipeline PRIVATE_DEPS sf::io Qt6::Core)
