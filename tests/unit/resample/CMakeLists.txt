sf_add_test(test_resample SOURCES TestResample.cpp DEPS sf::resample sf::slice LABELS unit)
