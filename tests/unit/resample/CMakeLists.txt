sf_add_test(test_resample SOURCES TestResample.cpp TestRingFilling.cpp DEPS sf::resample sf::slice LABELS unit)
