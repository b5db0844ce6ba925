sf_add_test(test_project SOURCES TestProjectJson.cpp ProjectTestSteps.h DEPS sf::project LABELS unit)
